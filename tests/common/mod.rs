//! Helpers shared by more than one test binary (each `mod common;` compiles its own copy).
#![allow(dead_code)]

use nalgebra::{SMatrix, SVector};
use triwheel::integrator::System;
use triwheel::state::{State, StateRate};

/// Central differences of the right-hand side at `s` along each of the 12 tangent directions
/// (pose, then twist), with steps `eps_pose` and `eps_twist`: the reference the integrators'
/// contact Jacobian is checked against.
pub fn rhs_jacobian_by_differences(sys: &System, s: &State, eps_pose: f64, eps_twist: f64) -> SMatrix<f64, 12, 12> {
    let mut fd = SMatrix::<f64, 12, 12>::zeros();
    for col in 0..12 {
        let eps = if col < 6 { eps_pose } else { eps_twist };
        let mut dv = SVector::<f64, 12>::zeros();
        dv[col] = eps;
        let plus = sys
            .rate(&s.retract(&StateRate::from_vec12(&dv, 0.0, 0.0), 0.0), &triwheel::dynamics::Options::RATES)
            .unwrap()
            .0
            .to_vec12();
        let minus = sys
            .rate(&s.retract(&StateRate::from_vec12(&(-dv), 0.0, 0.0), 0.0), &triwheel::dynamics::Options::RATES)
            .unwrap()
            .0
            .to_vec12();
        fd.set_column(col, &((plus - minus) / (2.0 * eps)));
    }
    fd
}

/// The twist-rate rows (against the pose and against the twist) of `jac` within a relative
/// Frobenius distance `tol` of the differences `fd`.
pub fn assert_twist_rate_blocks_match(label: &str, jac: &SMatrix<f64, 12, 12>, fd: &SMatrix<f64, 12, 12>, tol: f64) {
    for (name, c0) in [("d twist rate / d pose", 0), ("d twist rate / d twist", 6)] {
        let a = jac.fixed_view::<6, 6>(6, c0);
        let b = fd.fixed_view::<6, 6>(6, c0);
        let rel = (a - b).norm() / b.norm();
        assert!(rel < tol, "{label}, {name}: relative difference {rel:.2e}\nJacobian {a}\nfinite differences {b}");
    }
}
