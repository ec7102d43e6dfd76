//! The paper's Denavit–Hartenberg transform A_ij (standard DH) and the world pose of a foot,
//! T_gl^i = A_pl A_i prod_j A_ij, written as 4x4 homogeneous matrices exactly as in the
//! paper. The dynamics uses the equivalent joint-frame placements of [`crate::model`]; this
//! module is the plain reference they are tested against.

use crate::math;
use crate::orientation::EulerZyx;
use crate::params::{DhRow, LegParams};
use nalgebra::{Matrix3, Matrix4, Vector3};

/// A_ij(theta) = Rz(theta) Tz(d) Tx(a) Rx(alpha).
pub fn dh_matrix(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = math::sin_cos(theta);
    let (sa, ca) = math::sin_cos(alpha);
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct, //
        st,
        ct * ca,
        -ct * sa,
        a * st, //
        0.0,
        sa,
        ca,
        d, //
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

pub fn row_matrix(row: &DhRow, q: f64) -> Matrix4<f64> {
    dh_matrix(q + row.theta_offset, row.d, row.a, row.alpha)
}

/// The rotation block of [`row_matrix`]: the same entries, without the translation.
pub fn row_rotation(row: &DhRow, q: f64) -> Matrix3<f64> {
    row_rotation_with(row, q, math::sin_cos(row.alpha))
}

/// [`row_rotation`] with the twist's (sin, cos) given (constant per row: the model keeps them).
pub fn row_rotation_with(row: &DhRow, q: f64, (sa, ca): (f64, f64)) -> Matrix3<f64> {
    let (st, ct) = math::sin_cos(q + row.theta_offset);
    Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca)
}

/// A_pl: platform pose in the world.
pub fn platform_matrix(pos: &Vector3<f64>, angles: &EulerZyx) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&angles.to_matrix());
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(pos);
    m
}

/// A_i: translation to the mount O_i0.
pub fn mount_matrix(leg: &LegParams) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m[(0, 3)] = leg.mount[0];
    m[(1, 3)] = leg.mount[1];
    m[(2, 3)] = leg.mount[2];
    m
}

/// T_gl^i for joint angles q: the pose of the distal frame of link 3 (the wheel centre).
pub fn foot_matrix(a_pl: &Matrix4<f64>, leg: &LegParams, q: &[f64; 3]) -> Matrix4<f64> {
    a_pl * mount_matrix(leg)
        * row_matrix(&leg.link[0].dh, q[0])
        * row_matrix(&leg.link[1].dh, q[1])
        * row_matrix(&leg.link[2].dh, q[2])
}
