//! What is integrated: time, the platform's pose and twist, and the work done by the actuators
//! and the ground (integrated alongside so that energy bookkeeping is exact to the solver's
//! accuracy). The prescribed joint motion is a function of time and is not part of it.

use crate::dynamics::BaseState;
use crate::spatial::Motion;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub time: f64,
    pub base: BaseState,
    /// Integral of power.actuators, J.
    pub work_actuators: f64,
    /// Integral of power.contact, J.
    pub work_contact: f64,
}

/// Tangent of the state (what the integrators combine): world linear velocity of the platform
/// origin, body angular velocity (orientation rate), body twist rate, powers.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StateRate {
    pub pos: Vector3<f64>,
    pub ang: Vector3<f64>,
    pub twist: Motion,
    pub power_actuators: f64,
    pub power_contact: f64,
}

impl StateRate {
    pub fn scaled(&self, h: f64) -> StateRate {
        StateRate {
            pos: self.pos * h,
            ang: self.ang * h,
            twist: Motion { w: self.twist.w * h, v: self.twist.v * h },
            power_actuators: self.power_actuators * h,
            power_contact: self.power_contact * h,
        }
    }
    pub fn add_scaled(&self, o: &StateRate, h: f64) -> StateRate {
        StateRate {
            pos: self.pos + o.pos * h,
            ang: self.ang + o.ang * h,
            twist: Motion { w: self.twist.w + o.twist.w * h, v: self.twist.v + o.twist.v * h },
            power_actuators: self.power_actuators + o.power_actuators * h,
            power_contact: self.power_contact + o.power_contact * h,
        }
    }
    /// 12 tangent components (pos, ang, w, v) for linear algebra.
    pub fn to_vec12(&self) -> nalgebra::SVector<f64, 12> {
        let mut v = nalgebra::SVector::<f64, 12>::zeros();
        v.fixed_rows_mut::<3>(0).copy_from(&self.pos);
        v.fixed_rows_mut::<3>(3).copy_from(&self.ang);
        v.fixed_rows_mut::<3>(6).copy_from(&self.twist.w);
        v.fixed_rows_mut::<3>(9).copy_from(&self.twist.v);
        v
    }
    pub fn from_vec12(v: &nalgebra::SVector<f64, 12>, power_actuators: f64, power_contact: f64) -> StateRate {
        StateRate {
            pos: v.fixed_rows::<3>(0).into(),
            ang: v.fixed_rows::<3>(3).into(),
            twist: Motion { w: v.fixed_rows::<3>(6).into(), v: v.fixed_rows::<3>(9).into() },
            power_actuators,
            power_contact,
        }
    }
}

impl State {
    /// Retraction: the state moved by a tangent increment (orientation by the exponential map
    /// of a body-frame rotation vector), time advanced by dt.
    pub fn retract(&self, d: &StateRate, dt: f64) -> State {
        State {
            time: self.time + dt,
            base: BaseState {
                pos: self.base.pos + d.pos,
                rot: self.base.rot * crate::math::quat_from_scaled_axis(d.ang),
                twist: Motion { w: self.base.twist.w + d.twist.w, v: self.base.twist.v + d.twist.v },
            },
            work_actuators: self.work_actuators + d.power_actuators,
            work_contact: self.work_contact + d.power_contact,
        }
    }

    /// Flat vector [pos(3), quat w x y z (4), w(3), v(3), work_act, work_contact] used by the
    /// explicit Runge–Kutta methods, which treat the quaternion as a vector in R^4.
    pub fn to_flat(&self) -> [f64; 15] {
        let q = self.base.rot.quaternion();
        let b = &self.base;
        [
            b.pos.x,
            b.pos.y,
            b.pos.z,
            q.w,
            q.i,
            q.j,
            q.k,
            b.twist.w.x,
            b.twist.w.y,
            b.twist.w.z,
            b.twist.v.x,
            b.twist.v.y,
            b.twist.v.z,
            self.work_actuators,
            self.work_contact,
        ]
    }

    /// Inverse of [`to_flat`](Self::to_flat); the quaternion is normalised (the exact flow keeps
    /// it unit; the explicit methods drift by their local error only).
    pub fn from_flat(time: f64, y: &[f64; 15]) -> State {
        State {
            time,
            base: BaseState {
                pos: Vector3::new(y[0], y[1], y[2]),
                rot: UnitQuaternion::from_quaternion(Quaternion::new(y[3], y[4], y[5], y[6])),
                twist: Motion { w: Vector3::new(y[7], y[8], y[9]), v: Vector3::new(y[10], y[11], y[12]) },
            },
            work_actuators: y[13],
            work_contact: y[14],
        }
    }

    pub fn is_finite(&self) -> bool {
        self.to_flat().iter().all(|v| v.is_finite()) && self.time.is_finite()
    }
}

/// d/dt of the flat vector for a rate (q' = 1/2 q (0, w), with the unnormalised q of `y`).
pub fn flat_rate(y: &[f64; 15], r: &StateRate) -> [f64; 15] {
    let (qw, qx, qy, qz) = (y[3], y[4], y[5], y[6]);
    let (wx, wy, wz) = (r.ang.x, r.ang.y, r.ang.z);
    [
        r.pos.x,
        r.pos.y,
        r.pos.z,
        0.5 * (-qx * wx - qy * wy - qz * wz),
        0.5 * (qw * wx + qy * wz - qz * wy),
        0.5 * (qw * wy - qx * wz + qz * wx),
        0.5 * (qw * wz + qx * wy - qy * wx),
        r.twist.w.x,
        r.twist.w.y,
        r.twist.w.z,
        r.twist.v.x,
        r.twist.v.y,
        r.twist.v.z,
        r.power_actuators,
        r.power_contact,
    ]
}
