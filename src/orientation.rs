//! Z-Y'-X'' Euler angles (the paper's R = Rz(phi) Ry'(theta) Rx''(psi)), rotation matrices and
//! unit quaternions. The simulation keeps a quaternion (no gimbal lock); Euler angles are only
//! an output and an input convenience.

use crate::math;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Yaw (phi, about z), pitch (theta, about y'), roll (psi, about x''), radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EulerZyx {
    pub yaw: f64,
    pub pitch: f64,
    pub roll: f64,
}

pub fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = math::sin_cos(a);
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

pub fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = math::sin_cos(a);
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

pub fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = math::sin_cos(a);
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

impl EulerZyx {
    pub fn new(yaw: f64, pitch: f64, roll: f64) -> Self {
        Self { yaw, pitch, roll }
    }

    /// The paper's R(phi, theta, psi) = Rz(phi) Ry'(theta) Rx''(psi).
    pub fn to_matrix(&self) -> Matrix3<f64> {
        rot_z(self.yaw) * rot_y(self.pitch) * rot_x(self.roll)
    }

    pub fn to_quaternion(&self) -> UnitQuaternion<f64> {
        let (sy, cy) = math::sin_cos(0.5 * self.yaw);
        let (sp, cp) = math::sin_cos(0.5 * self.pitch);
        let (sr, cr) = math::sin_cos(0.5 * self.roll);
        UnitQuaternion::new_unchecked(Quaternion::new(
            cy * cp * cr + sy * sp * sr,
            cy * cp * sr - sy * sp * cr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
        ))
    }

    /// Inverse of [`to_matrix`](Self::to_matrix). Pitch in [-pi/2, pi/2]. At pitch = +-90 deg
    /// only yaw -+ roll is defined; we then put everything into yaw (roll = 0), which still
    /// reproduces the matrix exactly.
    pub fn from_matrix(r: &Matrix3<f64>) -> Self {
        let sp = (-r[(2, 0)]).clamp(-1.0, 1.0);
        let cp = math::hypot(r[(2, 1)], r[(2, 2)]);
        if cp > 1e-9 {
            Self {
                yaw: math::atan2(r[(1, 0)], r[(0, 0)]),
                pitch: math::atan2(sp, cp),
                roll: math::atan2(r[(2, 1)], r[(2, 2)]),
            }
        } else {
            // Gimbal lock: R = Rz(yaw -+ roll) Ry(+-90).
            let pitch = if sp > 0.0 { std::f64::consts::FRAC_PI_2 } else { -std::f64::consts::FRAC_PI_2 };
            Self { yaw: math::atan2(-r[(0, 1)], r[(1, 1)]), pitch, roll: 0.0 }
        }
    }

    pub fn from_quaternion(q: &UnitQuaternion<f64>) -> Self {
        Self::from_matrix(&q.to_rotation_matrix().into_inner())
    }

    /// Body-frame angular velocity from Euler rates and its time derivative from the Euler
    /// accelerations: omega = E(angles) rates, omega_dot = E rates_dot + E_dot rates.
    pub fn body_rates(&self, rates: &Vector3<f64>, accels: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let (yd, pd, rd) = (rates.x, rates.y, rates.z);
        let (ydd, pdd, rdd) = (accels.x, accels.y, accels.z);
        let (sp, cp) = math::sin_cos(self.pitch);
        let (sr, cr) = math::sin_cos(self.roll);
        let w = Vector3::new(rd - yd * sp, pd * cr + yd * cp * sr, -pd * sr + yd * cp * cr);
        let wd = Vector3::new(
            rdd - ydd * sp - yd * cp * pd,
            pdd * cr - pd * sr * rd + ydd * cp * sr - yd * sp * pd * sr + yd * cp * cr * rd,
            -pdd * sr - pd * cr * rd + ydd * cp * cr - yd * sp * pd * cr - yd * cp * sr * rd,
        );
        (w, wd)
    }
}

/// Skew-symmetric matrix `[v]x` with `[v]x u = v x u`.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}
