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
}
