//! Floating-base hybrid dynamics: the paper's recursive Newton–Euler (eqs. 2–6, a_{-1} = -g)
//! with a free platform and nine motion-driven joints, in one O(n) sweep (Featherstone,
//! RBDA Table 9.6; see `docs/dynamics.md` §1.2).
//!
//! 1. Forward pass: link velocities and accelerations from the prescribed (q, qd, qdd) with the
//!    platform's acceleration provisionally set to the gravity trick a_0 = -g (eq. 2), link
//!    forces f = I a + v x* I v (eq. 3), minus the ground forces on the wheels.
//! 2. Backward pass: joint forces (eqs. 4–5) and composite inertias, accumulated on the
//!    platform; the platform rows give its true acceleration a_b = -Ic_0^{-1} f_0.
//! 3. Correction: each joint torque tau = M . z (eq. 6) gains the share of Ic_j X_j a_b.
//!
//! One entry point, [`evaluate`], whose [`Options`] say what to compute besides what the
//! integrators need: the outputs' bookkeeping, and which branch of the contact law each foot is
//! on. The sweep is written once (`dynamics/sweep.rs`), over the number types of
//! [`crate::lanes`], with the bookkeeping and the rim heights' acceleration as compile-time
//! switches; every evaluation runs its three-legs-in-lanes instance. `dynamics/sliding.rs` holds
//! the sliding branch and the resting feet, which mix a few sweeps.

use crate::ground::{ContactForce, Feet, Ground};
use crate::ik::JointMotion;
use crate::model::Model;
use crate::spatial::{Motion, RigidInertia};
use nalgebra::{UnitQuaternion, Vector3};

mod bookkeeping;
pub mod cpu_dispatch;
mod rim;
mod sliding;
mod spin;
mod sweep;

pub use sliding::{RESTING_BAND, SLIDING_HOLD_TIME};
pub(crate) use sliding::{holds_within_band, resting_from};

/// The platform's state: pose in the world and body-frame twist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseState {
    pub pos: Vector3<f64>,
    pub rot: UnitQuaternion<f64>,
    /// Body-frame twist (angular w, linear v of the platform origin).
    pub twist: Motion,
}

/// Per-foot kinematics and contact.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FootResult {
    /// The rim's contact point (on flat ground its lowest point), world.
    pub point: Vector3<f64>,
    /// The ground's unit outward normal there, world (z on flat ground): the contact's height
    /// is measured along it and the law acts along it.
    pub normal: Vector3<f64>,
    /// Velocity of the wheel's material point there (with the wheel's spin), world.
    pub vel: Vector3<f64>,
    /// Velocity of the wheel centre (the hub), world: the speed the wheel travels at.
    pub hub_vel: Vector3<f64>,
    /// The wheel's axle (joint 4's axis), world, unit: the tangent axes of the wheel-axis law.
    pub axle: Vector3<f64>,
    /// Contact point relative to the platform origin, platform axes (for contact Jacobians).
    pub point_in_base: Vector3<f64>,
    pub contact: ContactForce,
    /// Second time derivative of the rim point's height, m/s^2: computed only where the sliding
    /// branch needs it (an evaluation with a foot held on the sliding branch), every foot then.
    pub height_acc: Option<f64>,
}

impl FootResult {
    /// The rate of the contact's height: the rim point's velocity along the normal (its
    /// vertical velocity on flat ground, read as it was). The rim point moves along the rim as
    /// the wheel turns, but at the deepest point that motion is tangent to the surface, so the
    /// material point's normal velocity is the height's rate.
    pub fn normal_speed(&self) -> f64 {
        if self.normal == Vector3::z() { self.vel.z } else { self.vel.dot(&self.normal) }
    }
}

/// The outputs' bookkeeping of one evaluation (see [`Options::bookkeeping`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bookkeeping {
    pub kinetic_energy: f64,
    pub potential_energy: f64,
    pub com: Vector3<f64>,
    /// Linear momentum and angular momentum about the world origin, world axes.
    pub momentum_linear: Vector3<f64>,
    pub momentum_angular: Vector3<f64>,
}

/// Everything one evaluation yields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsResult {
    /// True platform spatial acceleration in body coordinates: (w', v' of body components).
    pub base_acc: Motion,
    /// Joint load torques `tau[leg][joint]`, N m (eq. 6).
    pub tau: [[f64; 3]; 3],
    /// The wheels' load (drive) torques about their axles, joint 4, N m, from the same sweep.
    pub tau_wheel: [f64; 3],
    pub feet: [FootResult; 3],
    /// Composite rigid-body inertia of the whole robot at the platform frame.
    pub composite: RigidInertia,
    pub contact_energy: f64,
    pub power_actuators: f64,
    pub power_contact: f64,
    /// The energies, centre of mass and momenta, if [`Options::bookkeeping`] asked for them.
    pub bookkeeping: Option<Bookkeeping>,
}

/// What an evaluation computes besides what the integrators need (platform acceleration,
/// torques, feet, composite inertia, powers), and on which branches of the contact law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Options {
    /// The energies, centre of mass and momenta ([`DynamicsResult::bookkeeping`]): a fifth of
    /// the sweep, read only at output times, so the integrators go without.
    pub bookkeeping: bool,
    pub feet: Feet,
}

impl Options {
    /// What the outputs read: the bookkeeping, every foot on its natural branch.
    pub const OUTPUTS: Options = Options { bookkeeping: true, feet: Feet::Natural };
    /// What a right-hand side reads: no bookkeeping, every foot on its natural branch.
    pub const RATES: Options = Options { bookkeeping: false, feet: Feet::Natural };
}

/// One evaluation of the hybrid dynamics at the given state and prescribed joint motion.
pub fn evaluate(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    options: &Options,
) -> DynamicsResult {
    if options.bookkeeping {
        with::<true>(model, ground, base, joints, options.feet)
    } else {
        with::<false>(model, ground, base, joints, options.feet)
    }
}

/// [`evaluate`] with the bookkeeping decided at compile time, as the sweep takes it.
fn with<const BOOKKEEPING: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    feet: Feet,
) -> DynamicsResult {
    match feet {
        Feet::Natural => cpu_dispatch::lanes::<BOOKKEEPING, false>(model, ground, base, joints, None),
        Feet::Held(branches) if feet.holds_sliding() => {
            sliding::held::<BOOKKEEPING>(model, ground, base, joints, &branches)
        }
        Feet::Held(branches) => cpu_dispatch::lanes::<BOOKKEEPING, false>(model, ground, base, joints, Some(&branches)),
        Feet::Resting => {
            let natural = cpu_dispatch::lanes::<BOOKKEEPING, false>(model, ground, base, joints, None);
            sliding::resting::<BOOKKEEPING>(model, ground, base, joints, natural)
        }
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod sweep_tests;
