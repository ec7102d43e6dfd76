//! The coefficients of the two Rosenbrock methods: the modified triple's d and e32 and the
//! ROS34PW2 tableau as published. Separate so that the steppers in `ros23.rs` and
//! `ros34pw2.rs` read as the schemes and the digits can be checked against the papers on
//! their own.

/// d = 1/(2 + sqrt 2) and e32 = 6 + sqrt 2 of the modified Rosenbrock triple.
pub(super) const ROS23_D: f64 = 1.0 / (2.0 + std::f64::consts::SQRT_2);
pub(super) const ROS23_E32: f64 = 6.0 + std::f64::consts::SQRT_2;

/// ROS34PW2 of Rang & Angermann (BIT 45, 2005): four stages, order 3 with an embedded order 2,
/// L-stable and stiffly accurate, and a W-method: the order holds for any matrix in place of
/// the Jacobian and any df/dt, which matters here because
/// [`ContactJacobian`](super::ContactJacobian) sees only the contact terms. In slope form, with
/// Y_i = y0 ⊕ h sum_j alpha_ij k_j at t0 + alpha_i h:
///   (I - h g J) k_i = F(Y_i) + h J sum_j g_ij k_j + g_i h T,  y1 = y0 ⊕ h sum b_i k_i,
/// error h sum (b_i - b^_i) k_i. Rows and columns by stage; strictly lower triangular.
#[allow(clippy::excessive_precision)] // the digits as published
pub(super) mod ros34pw2 {
    pub const GAMMA_DIAG: f64 = 0.435_866_521_508_459;
    pub const ALPHA: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [0.871_733_043_016_918_01, 0.0, 0.0],
        [0.844_570_600_153_694_23, -0.112_990_642_364_841_85, 0.0],
        [0.0, 0.0, 1.0],
    ];
    pub const GAMMA: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [-0.871_733_043_016_918_01, 0.0, 0.0],
        [-0.903_380_570_130_440_82, 0.054_180_672_388_095_326, 0.0],
        [0.242_123_807_060_953_46, -1.223_250_583_904_514_7, 0.545_260_255_335_102_14],
    ];
    /// g_i = g + sum_j g_ij.
    pub const GAMMA_SUM: [f64; 4] = [
        GAMMA_DIAG,
        GAMMA_DIAG + GAMMA[1][0],
        GAMMA_DIAG + GAMMA[2][0] + GAMMA[2][1],
        GAMMA_DIAG + GAMMA[3][0] + GAMMA[3][1] + GAMMA[3][2],
    ];
    pub const B: [f64; 4] = [0.242_123_807_060_953_46, -1.223_250_583_904_514_7, 1.545_260_255_335_102_0, GAMMA_DIAG];
    pub const B_EMBEDDED: [f64; 4] =
        [0.378_109_031_458_193_69, -0.096_042_292_212_423_178, 0.5, 0.217_933_260_754_229_5];
    /// The continuous extension y(t0 + θ h) = y0 ⊕ h Σ_i b_i(θ) k_i with
    /// b_i(θ) = Σ_m DENSE[i][m] θ^(m+1), as PETSc registers it for this scheme (TSROSWRA34PW2,
    /// interpolation order 3). Checked in the tests below: b_i(1) = b_i, and for every θ
    /// Σ b_i = θ, Σ b_i α_i = θ²/2, Σ b_i α_i² = θ³/3 and the W-method's Σ b_i g_i = 0; its
    /// stiff limit 1 − Σ b_i(θ) ((A + Γ)⁻¹ 1)_i stays within [−0.72, 0] over the step, where a
    /// cubic Hermite from F(y0) grows with h λ.
    pub const DENSE: [[f64; 3]; 4] = [
        [1.056_429_845_579_409_4, -1.386_488_269_975_957_3, 0.572_182_231_457_501_6],
        [2.296_429_974_281_067, -8.262_611_700_275_677, 4.742_931_142_090_097],
        [-1.307_599_564_525_376, 7.250_979_895_056_055, -4.398_120_075_195_578],
        [-1.045_260_255_335_102, 2.398_120_075_195_581, -0.916_993_298_352_019_9],
    ];
}

#[cfg(test)]
mod tests {
    use super::ros34pw2::*;

    /// The continuous extension's weights against the conditions they are meant to satisfy, at
    /// a few points of the step, and its stiff limit (the linear test equation as h λ → −∞:
    /// the stages give k = −(A + Γ)⁻¹ 1 y0 / h, A + Γ lower triangular).
    #[test]
    fn the_continuous_extension_meets_its_order_conditions() {
        let alpha: [f64; 4] = std::array::from_fn(|i| ALPHA[i].iter().sum());
        let mut w = [0.0; 4];
        for i in 0..4 {
            let mut r = 1.0;
            for j in 0..i {
                r -= (ALPHA[i][j] + GAMMA[i][j]) * w[j];
            }
            w[i] = r / GAMMA_DIAG;
        }
        for &th in &[0.25f64, 0.5, 0.75, 1.0] {
            let b: [f64; 4] = std::array::from_fn(|i| (0..3).map(|m| DENSE[i][m] * th.powi(m as i32 + 1)).sum());
            let dot = |v: &[f64; 4]| -> f64 { (0..4).map(|i| b[i] * v[i]).sum() };
            let a2: [f64; 4] = std::array::from_fn(|i| alpha[i] * alpha[i]);
            assert!((dot(&[1.0; 4]) - th).abs() < 1e-14, "θ = {th}: Σ b_i");
            assert!((dot(&alpha) - th * th / 2.0).abs() < 1e-14, "θ = {th}: Σ b_i α_i");
            assert!((dot(&a2) - th.powi(3) / 3.0).abs() < 1e-14, "θ = {th}: Σ b_i α_i²");
            assert!(dot(&GAMMA_SUM).abs() < 1e-14, "θ = {th}: Σ b_i g_i");
            let stiff = 1.0 - dot(&w);
            assert!((-0.75..=1e-12).contains(&stiff), "θ = {th}: stiff limit {stiff}");
        }
        for i in 0..4 {
            let at_end: f64 = DENSE[i].iter().sum();
            assert!((at_end - B[i]).abs() < 1e-14, "b_{i}(1) = {at_end} against {}", B[i]);
        }
    }
}
