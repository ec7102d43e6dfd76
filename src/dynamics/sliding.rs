//! The sliding branch of the contact law ([`Branch::Sliding`]) and the feet resting on the
//! ground: mixtures of a few sweeps with the rim heights' acceleration, solved for the shares
//! that hold the sliding rim points on the ground.

use super::{BaseState, DynamicsResult, FootResult};
use crate::ground::{Branch, Ground};
use crate::ik::JointMotion;
use crate::model::Model;
use nalgebra::Vector3;

/// Time constant with which a sliding wheel's rim point is held on the ground: its target
/// vertical acceleration is -(2 zdot / T + z / T^2) (critically damped), so the height and rate
/// it enters with (at most [`crate::integrator`]'s resting band) die out instead of drifting.
/// Long against the steps so the correction stays a small part of lambda; short against the
/// sliding phases (tens of milliseconds).
pub const SLIDING_HOLD_TIME: f64 = 2e-3;

/// Feet within this distance of the ground may be resting on it.
pub const RESTING_BAND: f64 = 1e-8;

/// Foot i's rim-height acceleration in an evaluation of this module's (each asks the sweep for
/// them, so it is there).
fn height_acc(d: &DynamicsResult, i: usize) -> f64 {
    d.feet[i].height_acc.expect("the sliding branch's sweeps compute the rim heights' acceleration")
}

/// The sliding branch, with every foot held on `modes` (some on [`Branch::Sliding`]).
/// Everything is linear in the tangential forces of the sliding feet (joint motion is
/// prescribed, the platform's acceleration solves a linear system), so the dynamics with a share
/// lambda_j of foot j's force is the mixture r0 + sum_j lambda_j (r_j - r0) of the evaluation r0
/// without those forces and the evaluations r_j with foot j's full force, and so is each sliding
/// rim point's height acceleration. The shares solve the (at most 3x3) system that puts those
/// accelerations on their targets. Only resting feet pay for this.
pub(super) fn held<const BOOKKEEPING: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: &[Branch; 3],
) -> DynamicsResult {
    // The sliding feet (the first n entries), without a heap allocation per evaluation.
    let (mut slots, mut n) = ([0usize; 3], 0);
    for i in (0..3).filter(|&i| modes[i] == Branch::Sliding) {
        slots[n] = i;
        n += 1;
    }
    let sliding = &slots[..n];
    let mut free = *modes;
    for &j in sliding {
        free[j] = Branch::Free;
    }
    // One forward pass for them all: only the ground force differs between them.
    let [r0, evaluations @ ..] =
        super::cpu_dispatch::sliding_lanes::<BOOKKEEPING>(model, ground, base, joints, &free, sliding);
    let full = &evaluations[..n];
    let mut a = nalgebra::Matrix3::<f64>::identity();
    let mut b = Vector3::zeros();
    for (r, &i) in sliding.iter().enumerate() {
        let f = &r0.feet[i];
        let t = SLIDING_HOLD_TIME;
        b[r] = -(2.0 * f.normal_speed() / t + f.contact.height / (t * t)) - height_acc(&r0, i);
        for (c, rc) in full.iter().enumerate() {
            a[(r, c)] = height_acc(rc, i) - height_acc(&r0, i);
        }
    }
    // A foot whose force cannot move it (an unloaded wheel at the surface, whose full force is
    // zero) makes the system singular. Then no foot takes a share, and every one is marked so
    // (`sliding` None) that `resting` puts them back on their own branches instead of holding
    // them with nothing (before, all were held at lambda = 0).
    let solved = a.lu().solve(&b);
    let singular = solved.is_none();
    let lambda = solved.unwrap_or_default();
    let mut out = r0;
    for (c, rc) in full.iter().enumerate() {
        let l = lambda[c];
        out.base_acc.w += (rc.base_acc.w - r0.base_acc.w) * l;
        out.base_acc.v += (rc.base_acc.v - r0.base_acc.v) * l;
        for leg in 0..3 {
            for joint in 0..3 {
                out.tau[leg][joint] += l * (rc.tau[leg][joint] - r0.tau[leg][joint]);
            }
            out.tau_wheel[leg] += l * (rc.tau_wheel[leg] - r0.tau_wheel[leg]);
        }
        out.power_actuators += l * (rc.power_actuators - r0.power_actuators);
        out.power_contact += l * (rc.power_contact - r0.power_contact);
        let j = sliding[c];
        let mut contact = rc.feet[j].contact;
        contact.force *= l;
        contact.sliding = if singular { None } else { Some(l) };
        out.feet[j].contact = contact;
    }
    for &i in sliding {
        let mut acc = height_acc(&r0, i);
        for (c, rc) in full.iter().enumerate() {
            acc += lambda[c] * (height_acc(rc, i) - height_acc(&r0, i));
        }
        out.feet[i].height_acc = Some(acc);
    }
    out
}

/// Whether the hold keeps a foot within [`RESTING_BAND`]: under the critically damped target
/// the height's excursion from (z, zdot) is at most |z| + T |zdot| / e. A foot that the hold
/// cannot keep there is bouncing, not resting: captured anyway, it leaves the band, drops out of
/// the sliding branch at the next step and bounces on (and the hold's pull pumps the bounce).
pub(crate) fn holds_within_band(f: &FootResult) -> bool {
    f.contact.height.abs() + SLIDING_HOLD_TIME * f.normal_speed().abs() / std::f64::consts::E <= RESTING_BAND
}

/// The law as a trajectory meets it ([`crate::ground::Feet::Resting`]), from the natural evaluation
/// at the same state, which is returned as it is unless a foot rests (ROS34PW2 has it already
/// when it asks); with the bookkeeping if `natural` has it. Every foot is on its own branch,
/// except feet resting on the ground, which are on the sliding branch. A foot rests when the
/// hold keeps it within [`RESTING_BAND`] of the ground (see [`holds_within_band`]) and its share
/// lambda lies in [0, 1]; where the share leaves [0, 1] the foot leaves the ground (lambda < 0:
/// the wheel lifts off even without any force) or presses into it (lambda > 1).
pub(crate) fn resting_from(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    natural: DynamicsResult,
) -> DynamicsResult {
    if natural.bookkeeping.is_some() {
        resting::<true>(model, ground, base, joints, natural)
    } else {
        resting::<false>(model, ground, base, joints, natural)
    }
}

/// [`resting_from`] with the bookkeeping decided at compile time.
pub(super) fn resting<const BOOKKEEPING: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    natural: DynamicsResult,
) -> DynamicsResult {
    let mut modes = natural.feet.map(|f| f.contact.branch());
    for (m, f) in modes.iter_mut().zip(&natural.feet) {
        // The band is a matter of kinematics, the same on every branch: only the share needs
        // the sliding evaluation.
        if holds_within_band(f) {
            *m = Branch::Sliding;
        }
    }
    for _ in 0..3 {
        if !modes.contains(&Branch::Sliding) {
            break;
        }
        let d = held::<BOOKKEEPING>(model, ground, base, joints, &modes);
        let mut all = true;
        for i in 0..3 {
            let f = &d.feet[i];
            if modes[i] == Branch::Sliding {
                let share_in_range = f.contact.sliding.is_some_and(|l| (0.0..=1.0).contains(&l));
                if !(share_in_range && holds_within_band(f)) {
                    modes[i] = natural.feet[i].contact.branch();
                    all = false;
                }
            }
        }
        if all {
            return d;
        }
    }
    natural
}
