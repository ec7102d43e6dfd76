//! Floating-base hybrid dynamics: the paper's recursive Newton–Euler (eqs. 2–6, a_{-1} = -g)
//! with a free platform and nine motion-driven joints, in one O(n) sweep (Featherstone,
//! RBDA Table 9.6; see `notes/dynamics.md` §1.2).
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
use crate::spatial::{Force, Motion, Placement, RigidInertia};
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
}

/// Everything one evaluation yields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsResult {
    /// True platform spatial acceleration in body coordinates: (w', v' of body components).
    pub base_acc: Motion,
    /// Joint load torques tau[leg][joint], N m (eq. 6).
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

/// Per link, what the backward pass and the torque correction read: the placement in the
/// parent, the link force and the composite inertia (world poses and velocities are used only
/// on the way out and are not stored: copying them was a twentieth of an evaluation).
#[derive(Clone, Copy)]
struct LinkData {
    x: Placement,
    f: Force,
    ic: RigidInertia,
}

/// One evaluation of the hybrid dynamics at the given state and prescribed joint motion, with
/// the energy, momentum and centre-of-mass bookkeeping that outputs and tests read.
pub fn evaluate(model: &Model, base: &BaseState, joints: &[JointMotion; 3]) -> DynamicsResult {
    evaluate_with(model, base, joints, true, None)
}

/// What the integrators need (platform acceleration, torques, feet, composite inertia, powers)
/// without the bookkeeping, which is a fifth of the sweep and is read only at output times.
/// The bookkeeping fields are NaN, so a reader that should have asked for them notices.
pub fn evaluate_rates(model: &Model, base: &BaseState, joints: &[JointMotion; 3]) -> DynamicsResult {
    evaluate_with(model, base, joints, false, None)
}

/// As [`evaluate_rates`], with every foot held on the given branch of the contact law.
pub fn evaluate_rates_in(model: &Model, base: &BaseState, joints: &[JointMotion; 3], modes: &[ContactMode; 3]) -> DynamicsResult {
    evaluate_with(model, base, joints, false, Some(modes))
}

fn evaluate_with(model: &Model, base: &BaseState, joints: &[JointMotion; 3], bookkeeping: bool, modes: Option<&[ContactMode; 3]>) -> DynamicsResult {
    let rb = base.rot.to_rotation_matrix().into_inner();
    let base_world = Placement { rot: rb, pos: base.pos };
    let v0 = base.twist;
    // Gravity trick: a_{-1} = -g, expressed in platform axes.
    let a0 = Motion { w: Vector3::zeros(), v: rb.transpose() * (-model.gravity) };
    let i0 = &model.platform_inertia;
    let mut f0 = i0.apply(&a0) + v0.cross_force(&i0.apply(&v0));
    let mut ic0 = *i0;
    let mut tau = [[0.0; 3]; 3];
    let mut feet = [FootResult::default(); 3];
    let blank = LinkData { x: Placement::identity(), f: Force::default(), ic: RigidInertia::zero() };
    let mut links = [[blank; 3]; 3];
    let g = model.gravity;
    let (mut kinetic, mut potential, mut mass_com) = (0.0, 0.0, Vector3::zeros());
    let (mut lin_mom, mut ang_mom) = (Vector3::zeros(), Vector3::zeros());
    let mut contact_energy = 0.0;
    let mut power_act = 0.0;
    let mut power_contact = 0.0;
    if bookkeeping {
        let h0 = i0.apply(&v0);
        kinetic = 0.5 * v0.dot(&h0);
        let com0 = base_world.point_to_parent(&i0.com());
        potential = -i0.mass * g.dot(&com0);
        mass_com = i0.mass * com0;
        let hw = base_world.force_to_parent(&h0);
        lin_mom += hw.f;
        ang_mom += hw.n;
    }

    for (i, leg) in model.legs.iter().enumerate() {
        let jm = &joints[i];
        let (mut v_p, mut a_p, mut w_p) = (v0, a0, base_world);
        for j in 0..3 {
            let lm = &leg.links[j];
            let (sn, cs) = match jm.sin_cos {
                Some(sc) => sc[j],
                None => (jm.q[j] + lm.theta_offset).sin_cos(),
            };
            // P Rz(th) by columns: (c P0 + s P1, -s P0 + c P1, P2).
            let pr = &lm.placement.rot;
            let (c0, c1) = (pr.column(0), pr.column(1));
            let rot = Matrix3::from_columns(&[c0 * cs + c1 * sn, c1 * cs - c0 * sn, pr.column(2).into()]);
            let x = Placement { rot, pos: lm.placement.pos };
            // The joint axis is local z: s qd = (0, 0, qd; 0, 0, 0), so adding it and v x s qd
            // touch only a few components (the generic 6-vector forms were 40 flops per link).
            let (qd, qdd) = (jm.qd[j], jm.qdd[j]);
            let mut v = x.motion_to_child(&v_p);
            v.w.z += qd;
            // eq. (2): a_i = X a_{i-1} + s qdd + v_i x s qd, with
            // v x (0, 0, qd; 0) = (w.y qd, -w.x qd, 0; v.y qd, -v.x qd, 0).
            let mut a = x.motion_to_child(&a_p);
            a.w += Vector3::new(v.w.y * qd, -v.w.x * qd, qdd);
            a.v += Vector3::new(v.v.y * qd, -v.v.x * qd, 0.0);
            let world = w_p.then(&x);
            let iv = lm.inertia.apply(&v);
            // eq. (3) in spatial form.
            let f = lm.inertia.apply(&a) + v.cross_force(&iv);
            if bookkeeping {
                kinetic += 0.5 * v.dot(&iv);
                let com_w = world.point_to_parent(&lm.inertia.com());
                potential -= lm.inertia.mass * g.dot(&com_w);
                mass_com += lm.inertia.mass * com_w;
                let hw = world.force_to_parent(&iv);
                lin_mom += hw.f;
                ang_mom += hw.n;
            }
            links[i][j] = LinkData { x, f, ic: lm.inertia };
            v_p = v;
            a_p = a;
            w_p = world;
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
        feet[i] = FootResult { point, vel, point_in_base: rb.transpose() * (point - base.pos), contact };

        // Backward pass, eqs. (4)–(6).
        for j in (0..3).rev() {
            tau[i][j] = links[i][j].f.n.z;
            let (fp, icp) = (links[i][j].x.force_to_parent(&links[i][j].f), links[i][j].ic.to_parent(&links[i][j].x));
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
    }
    DynamicsResult {
        base_acc,
        tau,
        feet,
        composite: ic0,
        kinetic_energy: if bookkeeping { kinetic } else { f64::NAN },
        potential_energy: if bookkeeping { potential } else { f64::NAN },
        contact_energy,
        power_actuators: power_act,
        power_contact,
        com: if bookkeeping { mass_com / model.total_mass } else { Vector3::repeat(f64::NAN) },
        momentum_linear: if bookkeeping { lin_mom } else { Vector3::repeat(f64::NAN) },
        momentum_angular: if bookkeeping { ang_mom } else { Vector3::repeat(f64::NAN) },
    }
}
