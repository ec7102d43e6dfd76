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

use crate::contact::{ContactForce, ContactMode, ground_force_in, lowest_rim_point};
use crate::ik::JointMotion;
use crate::model::Model;
use crate::spatial::{Force, JointTransform, Motion, Placement, RigidInertia};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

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
    /// Lowest rim point, world.
    pub point: Vector3<f64>,
    /// Velocity of the wheel's material point there, world.
    pub vel: Vector3<f64>,
    /// Contact point relative to the platform origin, platform axes (for contact Jacobians).
    pub point_in_base: Vector3<f64>,
    pub contact: ContactForce,
    /// Second time derivative of the rim point's height, m/s^2: computed where the sliding
    /// branch needs it (feet resting on the ground), NaN elsewhere.
    pub height_acc: f64,
}

/// Everything one evaluation yields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsResult {
    /// True platform spatial acceleration in body coordinates: (w', v' of body components).
    pub base_acc: Motion,
    /// Joint load torques `tau[leg][joint]`, N m (eq. 6).
    pub tau: [[f64; 3]; 3],
    pub feet: [FootResult; 3],
    /// Composite rigid-body inertia of the whole robot at the platform frame.
    pub composite: RigidInertia,
    pub kinetic_energy: f64,
    pub potential_energy: f64,
    pub contact_energy: f64,
    pub power_actuators: f64,
    pub power_contact: f64,
    pub com: Vector3<f64>,
    /// Linear momentum and angular momentum about the world origin, world axes.
    pub momentum_linear: Vector3<f64>,
    pub momentum_angular: Vector3<f64>,
}

impl DynamicsResult {
    /// A result whose energy, centre-of-mass and momentum fields are NaN (the integrators'
    /// evaluations skip that bookkeeping; [`Bookkeeping::report`] fills them in).
    pub(crate) fn without_bookkeeping(
        base_acc: Motion,
        tau: [[f64; 3]; 3],
        feet: [FootResult; 3],
        composite: RigidInertia,
        contact_energy: f64,
        power_actuators: f64,
        power_contact: f64,
    ) -> Self {
        let nan = Vector3::repeat(f64::NAN);
        DynamicsResult {
            base_acc,
            tau,
            feet,
            composite,
            kinetic_energy: f64::NAN,
            potential_energy: f64::NAN,
            contact_energy,
            power_actuators,
            power_contact,
            com: nan,
            momentum_linear: nan,
            momentum_angular: nan,
        }
    }
}

/// The outputs' bookkeeping as both sweeps sum it: kinetic and potential energy, the
/// mass-weighted centre and the world momenta, the platform's share first, then leg by leg and
/// link by link.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Bookkeeping {
    pub kinetic: f64,
    pub potential: f64,
    pub mass_com: Vector3<f64>,
    pub lin_mom: Vector3<f64>,
    pub ang_mom: Vector3<f64>,
}

impl Bookkeeping {
    /// The platform's share, at its world placement and body twist.
    pub(crate) fn platform(model: &Model, base_world: &Placement, v0: &Motion) -> Self {
        let i0 = &model.platform_inertia;
        let h0 = i0.apply(v0);
        let com0 = base_world.point_to_parent(&i0.com());
        let hw = base_world.force_to_parent(&h0);
        let mut b = Bookkeeping {
            kinetic: 0.5 * v0.dot(&h0),
            potential: -i0.mass * model.gravity.dot(&com0),
            mass_com: i0.mass * com0,
            ..Default::default()
        };
        b.lin_mom += hw.f;
        b.ang_mom += hw.n;
        b
    }

    pub(crate) fn report(&self, d: &mut DynamicsResult, total_mass: f64) {
        d.kinetic_energy = self.kinetic;
        d.potential_energy = self.potential;
        d.com = self.mass_com / total_mass;
        d.momentum_linear = self.lin_mom;
        d.momentum_angular = self.ang_mom;
    }
}

/// Per link, what the backward pass and the torque correction read: the placement in the
/// parent, the link force and the composite inertia (world poses and velocities are used only
/// on the way out and are not stored: copying them was a twentieth of an evaluation).
#[derive(Clone, Copy)]
struct LinkData {
    x: JointTransform,
    f: Force,
    ic: RigidInertia,
}

/// One evaluation of the hybrid dynamics at the given state and prescribed joint motion, with
/// the energy, momentum and centre-of-mass bookkeeping that outputs and tests read.
pub fn evaluate(model: &Model, base: &BaseState, joints: &[JointMotion; 3]) -> DynamicsResult {
    evaluate_with(model, base, joints, true, None, false)
}

/// What the integrators need (platform acceleration, torques, feet, composite inertia, powers)
/// without the bookkeeping, which is a fifth of the sweep and is read only at output times.
/// The bookkeeping fields are NaN, so a reader that should have asked for them notices.
pub fn evaluate_rates(model: &Model, base: &BaseState, joints: &[JointMotion; 3]) -> DynamicsResult {
    within_budget(model, evaluate_with(model, base, joints, false, None, false))
}

/// As [`evaluate_rates`], with every foot held on the given branch of the contact law.
pub fn evaluate_rates_in(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: &[ContactMode; 3],
) -> DynamicsResult {
    within_budget(model, evaluate_in(model, base, joints, false, modes))
}

/// The integrators' evaluations count against the model's [`crate::model::EvaluationBudget`]:
/// past it the platform acceleration is NaN, a failed evaluation.
fn within_budget(model: &Model, mut d: DynamicsResult) -> DynamicsResult {
    if !model.budget.spend() {
        d.base_acc = Motion { w: Vector3::repeat(f64::NAN), v: Vector3::repeat(f64::NAN) };
    }
    d
}

/// As [`evaluate`] or [`evaluate_rates`] (by `bookkeeping`), with every foot held on the given
/// branch; feet on [`ContactMode::Sliding`] get the share lambda that keeps them on the ground.
pub fn evaluate_in(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    bookkeeping: bool,
    modes: &[ContactMode; 3],
) -> DynamicsResult {
    if modes.contains(&ContactMode::Sliding) {
        evaluate_sliding(model, base, joints, bookkeeping, modes)
    } else {
        evaluate_with(model, base, joints, bookkeeping, Some(modes), false)
    }
}

/// Time constant with which a sliding wheel's rim point is held on the ground: its target
/// vertical acceleration is -(2 zdot / T + z / T^2) (critically damped), so the height and rate
/// it enters with (at most [`crate::integrator`]'s resting band) die out instead of drifting.
/// Long against the steps so the correction stays a small part of lambda; short against the
/// sliding phases (tens of milliseconds).
pub const SLIDING_HOLD_TIME: f64 = 2e-3;

/// The sliding branch. Everything is linear in the tangential forces of the sliding feet
/// (joint motion is prescribed, the platform's acceleration solves a linear system), so the
/// dynamics with a share lambda_j of foot j's force is the mixture r0 + sum_j lambda_j (r_j - r0)
/// of the evaluation r0 without those forces and the evaluations r_j with foot j's full force,
/// and so is each sliding rim point's height acceleration. The shares solve the (at most 3x3)
/// system that puts those accelerations on their targets. Only resting feet pay for this.
fn evaluate_sliding(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    bookkeeping: bool,
    modes: &[ContactMode; 3],
) -> DynamicsResult {
    // The sliding feet (the first n entries), without a heap allocation per evaluation.
    let (mut slots, mut n) = ([0usize; 3], 0);
    for i in (0..3).filter(|&i| modes[i] == ContactMode::Sliding) {
        slots[n] = i;
        n += 1;
    }
    let sliding = &slots[..n];
    let mut free = *modes;
    for &j in sliding {
        free[j] = ContactMode::Free;
    }
    let r0 = evaluate_with(model, base, joints, bookkeeping, Some(&free), true);
    let mut evaluations = [r0; 3];
    for (e, &j) in evaluations.iter_mut().zip(sliding) {
        let mut m = free;
        m[j] = ContactMode::Sliding;
        *e = evaluate_with(model, base, joints, false, Some(&m), true);
    }
    let full = &evaluations[..n];
    let mut a = nalgebra::Matrix3::<f64>::identity();
    let mut b = Vector3::zeros();
    for (r, &i) in sliding.iter().enumerate() {
        let f = &r0.feet[i];
        let t = SLIDING_HOLD_TIME;
        b[r] = -(2.0 * f.vel.z / t + f.contact.height / (t * t)) - f.height_acc;
        for (c, rc) in full.iter().enumerate() {
            a[(r, c)] = rc.feet[i].height_acc - f.height_acc;
        }
    }
    // A foot whose force cannot move it (a singular system) takes no share.
    let lambda = a.lu().solve(&b).unwrap_or_default();
    let mut out = r0;
    for (c, rc) in full.iter().enumerate() {
        let l = lambda[c];
        out.base_acc.w += (rc.base_acc.w - r0.base_acc.w) * l;
        out.base_acc.v += (rc.base_acc.v - r0.base_acc.v) * l;
        for leg in 0..3 {
            for joint in 0..3 {
                out.tau[leg][joint] += l * (rc.tau[leg][joint] - r0.tau[leg][joint]);
            }
        }
        out.power_actuators += l * (rc.power_actuators - r0.power_actuators);
        out.power_contact += l * (rc.power_contact - r0.power_contact);
        let j = sliding[c];
        let mut contact = rc.feet[j].contact;
        contact.force *= l;
        contact.sliding = Some(l);
        out.feet[j].contact = contact;
    }
    for &i in sliding {
        let mut acc = r0.feet[i].height_acc;
        for (c, rc) in full.iter().enumerate() {
            acc += lambda[c] * (rc.feet[i].height_acc - r0.feet[i].height_acc);
        }
        out.feet[i].height_acc = acc;
    }
    out
}

/// Feet within this distance of the ground may be resting on it.
pub const RESTING_BAND: f64 = 1e-8;

/// Whether the hold keeps a foot within [`RESTING_BAND`]: under the critically damped target
/// the height's excursion from (z, zdot) is at most |z| + T |zdot| / e. A foot that the hold
/// cannot keep there is bouncing, not resting: captured anyway, it leaves the band, drops out of
/// the sliding branch at the next step and bounces on (and the hold's pull pumps the bounce).
pub fn holds_within_band(f: &FootResult) -> bool {
    f.contact.height.abs() + SLIDING_HOLD_TIME * f.vel.z.abs() / std::f64::consts::E <= RESTING_BAND
}

/// The law as a trajectory meets it: every foot on its own branch, except feet resting on the
/// ground, which are on the sliding branch ([`ContactMode::Sliding`]). A foot rests when the
/// hold keeps it within [`RESTING_BAND`] of the ground (see [`holds_within_band`]) and its share
/// lambda lies in [0, 1]; where the share leaves [0, 1] the foot leaves the ground (lambda < 0:
/// the wheel lifts off even without any force) or presses into it (lambda > 1).
pub fn evaluate_resting(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    bookkeeping: bool,
) -> DynamicsResult {
    let natural = evaluate_with(model, base, joints, bookkeeping, None, false);
    resting_from(model, base, joints, bookkeeping, natural)
}

/// [`evaluate_resting`] from the natural evaluation at the same state (which is returned as it
/// is unless a foot rests).
pub fn resting_from(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    bookkeeping: bool,
    natural: DynamicsResult,
) -> DynamicsResult {
    let mut modes = natural.feet.map(|f| f.contact.mode());
    for (m, f) in modes.iter_mut().zip(&natural.feet) {
        // The band is a matter of kinematics, the same on every branch: only the share needs
        // the sliding evaluation.
        if holds_within_band(f) {
            *m = ContactMode::Sliding;
        }
    }
    for _ in 0..3 {
        if !modes.contains(&ContactMode::Sliding) {
            break;
        }
        let d = evaluate_sliding(model, base, joints, bookkeeping, &modes);
        let mut all = true;
        for i in 0..3 {
            let f = &d.feet[i];
            if modes[i] == ContactMode::Sliding {
                let lambda = f.contact.sliding.unwrap_or(f64::NAN);
                if !((0.0..=1.0).contains(&lambda) && holds_within_band(f)) {
                    modes[i] = natural.feet[i].contact.mode();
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

/// Second derivative of the height of the lowest rim point h = c_z - r sqrt(1 - a_z^2) (c the
/// wheel centre, a its unit axis, world z), from link 3's twist (w, v) and true spatial
/// acceleration `acc` in its own axes, and the world vertical `up` in those axes:
///   h'' = c''_z + r ((a_z'^2 + a_z a_z'') / s + a_z^2 a_z'^2 / s^3),  s = sqrt(1 - a_z^2),
/// with a' = w x a and a'' = w' x a + w x (w x a) (the axis is fixed in the link).
fn rim_height_acc(leg: &crate::model::LegModel, radius: f64, twist: &Motion, acc: &Motion, up: &Vector3<f64>) -> f64 {
    let (w, v, rc, ax) = (&twist.w, &twist.v, &leg.wheel_centre, &leg.wheel_axis);
    let centre_acc = acc.v + acc.w.cross(rc) + w.cross(&(v + w.cross(rc)));
    let cz = up.dot(&centre_acc);
    let wa = w.cross(ax);
    let (az, azd, azdd) = (up.dot(ax), up.dot(&wa), up.dot(&(acc.w.cross(ax) + w.cross(&wa))));
    let s2 = 1.0 - az * az;
    // The same threshold as `lowest_rim_point`: a level wheel rests on its centre's projection.
    if radius == 0.0 || s2 < 1e-24 {
        return cz;
    }
    let s = s2.sqrt();
    cz + radius * ((azd * azd + az * azdd) / s + az * az * azd * azd / (s * s2))
}

fn evaluate_with(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    bookkeeping: bool,
    modes: Option<&[ContactMode; 3]>,
    height_acc: bool,
) -> DynamicsResult {
    if !height_acc {
        return if bookkeeping {
            crate::sweep_lanes::evaluate_with_bookkeeping(model, base, joints, modes)
        } else {
            crate::sweep_lanes::evaluate_rates(model, base, joints, modes)
        };
    }
    evaluate_reference(model, base, joints, bookkeeping, modes, height_acc)
}

/// The sweep leg by leg: the reference that [`crate::sweep_lanes`] reproduces to the bit, and
/// the one that does the bookkeeping and the rim points' height accelerations.
fn evaluate_reference(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    bookkeeping: bool,
    modes: Option<&[ContactMode; 3]>,
    height_acc: bool,
) -> DynamicsResult {
    let rb = base.rot.to_rotation_matrix().into_inner();
    let base_world = Placement { rot: rb, pos: base.pos };
    let v0 = base.twist;
    // Gravity trick: a_{-1} = -g, expressed in platform axes.
    let a0 = Motion { w: Vector3::zeros(), v: rb.transpose() * (-model.gravity) };
    let i0 = &model.platform_inertia;
    // I0 a0 with a0 = (0, v): (h x v, m v).
    let mut f0 = Force { n: i0.h.cross(&a0.v), f: a0.v * i0.mass } + v0.cross_force(&i0.apply(&v0));
    let mut ic0 = *i0;
    let mut tau = [[0.0; 3]; 3];
    let mut feet = [FootResult::default(); 3];
    let blank = LinkData {
        x: JointTransform { ca: 1.0, sa: 0.0, c: 1.0, s: 0.0, pos: Vector3::zeros() },
        f: Force::default(),
        ic: RigidInertia::zero(),
    };
    let mut links = [[blank; 3]; 3];
    // Link 3's twist, forward-pass acceleration and world rotation, for the rim height's
    // acceleration (only when asked).
    let mut ends: [Option<(Motion, Motion, Matrix3<f64>)>; 3] = [None; 3];
    let g = model.gravity;
    let mut book = if bookkeeping { Bookkeeping::platform(model, &base_world, &v0) } else { Bookkeeping::default() };
    let mut contact_energy = 0.0;
    let mut power_act = 0.0;
    let mut power_contact = 0.0;

    for (i, leg) in model.legs.iter().enumerate() {
        let jm = &joints[i];
        let (mut v_p, mut a_p, mut w_p) = (v0, a0, base_world);
        for j in 0..3 {
            let lm = &leg.links[j];
            let (sn, cs) = match jm.sin_cos {
                Some(sc) => sc[j],
                None => crate::math::sin_cos(jm.q[j] + lm.theta_offset),
            };
            let x = JointTransform { ca: lm.twist_cos, sa: lm.twist_sin, c: cs, s: sn, pos: lm.placement.pos };
            // The joint axis is local z: s qd = (0, 0, qd; 0, 0, 0), so adding it and v x s qd
            // touch only a few components (the generic 6-vector forms were 40 flops per link).
            let (qd, qdd) = (jm.qd[j], jm.qdd[j]);
            let mut v = x.motion_to_child(&v_p);
            v.w.z += qd;
            // eq. (2): a_i = X a_{i-1} + s qdd + v_i x s qd, with
            // v x (0, 0, qd; 0) = (w.y qd, -w.x qd, 0; v.y qd, -v.x qd, 0).
            // At the mount the parent's acceleration is the gravity trick's pure translation.
            let mut a =
                if j == 0 { Motion { w: Vector3::zeros(), v: x.rot_t(&a_p.v) } } else { x.motion_to_child(&a_p) };
            a.w += Vector3::new(v.w.y * qd, -v.w.x * qd, qdd);
            a.v += Vector3::new(v.v.y * qd, -v.v.x * qd, 0.0);
            let world = Placement { rot: x.right_of(&w_p.rot), pos: w_p.point_to_parent(&x.pos) };
            let iv = lm.inertia.apply(&v);
            // eq. (3) in spatial form.
            let f = lm.inertia.apply(&a) + v.cross_force(&iv);
            if bookkeeping {
                book.kinetic += 0.5 * v.dot(&iv);
                let com_w = world.point_to_parent(&lm.inertia.com());
                book.potential -= lm.inertia.mass * g.dot(&com_w);
                book.mass_com += lm.inertia.mass * com_w;
                let hw = world.force_to_parent(&iv);
                book.lin_mom += hw.f;
                book.ang_mom += hw.n;
            }
            links[i][j] = LinkData { x, f, ic: lm.inertia };
            v_p = v;
            a_p = a;
            w_p = world;
        }
        if height_acc {
            ends[i] = Some((v_p, a_p, w_p.rot));
        }
        // Ground force on the wheel (rigid with link 3 while braked); w_p and v_p are link 3's
        // world pose and velocity now.
        let centre = w_p.point_to_parent(&leg.wheel_centre);
        let axis = w_p.rot * leg.wheel_axis;
        let point = lowest_rim_point(&centre, &axis, model.params.wheel_radius);
        let r_local = w_p.rot.transpose() * (point - w_p.pos);
        let vel = w_p.rot * (v_p.v + v_p.w.cross(&r_local));
        let contact = ground_force_in(&model.params.contact, &point, &vel, modes.map(|m| m[i]));
        if contact.active {
            let f_local = w_p.rot.transpose() * contact.force;
            links[i][2].f = links[i][2].f - Force { n: r_local.cross(&f_local), f: f_local };
            contact_energy += 0.5 * model.params.contact.k * contact.height * contact.height;
            power_contact += contact.force.dot(&vel);
        }
        feet[i] = FootResult {
            point,
            vel,
            point_in_base: rb.transpose() * (point - base.pos),
            contact,
            height_acc: f64::NAN,
        };

        // Backward pass, eqs. (4)–(6).
        for j in (0..3).rev() {
            tau[i][j] = links[i][j].f.n.z;
            let (fp, icp) =
                (links[i][j].x.force_to_parent(&links[i][j].f), links[i][j].x.inertia_to_parent(&links[i][j].ic));
            if j > 0 {
                links[i][j - 1].f += fp;
                links[i][j - 1].ic += icp;
            } else {
                f0 += fp;
                ic0 += icp;
            }
        }
    }

    // Platform rows: the base has no actuator, so its total spatial force must vanish.
    let base_acc = ic0.solve(&Force { n: -f0.n, f: -f0.f });
    for i in 0..3 {
        let mut da = base_acc;
        for j in 0..3 {
            da = links[i][j].x.motion_to_child(&da);
            // (Ic da).n.z = (I_o w + h x v).z: only the joint axis row is needed.
            let ic = &links[i][j].ic;
            tau[i][j] += ic.i_origin.row(2).transpose().dot(&da.w) + ic.h.x * da.v.y - ic.h.y * da.v.x;
            power_act += tau[i][j] * joints[i].qd[j];
        }
        if let Some((twist, a_fwd, rot)) = &ends[i] {
            // The true acceleration: the forward pass's (with a_0 = -g) plus the platform's,
            // less the gravity trick's uniform -g.
            let up = rot.row(2).transpose();
            let acc = Motion { w: a_fwd.w + da.w, v: a_fwd.v + da.v + rot.transpose() * g };
            feet[i].height_acc = rim_height_acc(&model.legs[i], model.params.wheel_radius, twist, &acc, &up);
        }
    }
    let mut result =
        DynamicsResult::without_bookkeeping(base_acc, tau, feet, ic0, contact_energy, power_act, power_contact);
    if bookkeeping {
        book.report(&mut result, model.total_mass);
    }
    result
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod lanes_tests;
