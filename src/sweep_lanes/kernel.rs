//! The sweep of [`super`] with the legs in lanes: the forward pass, the backward pass and the
//! torque correction, generic over the lane backend and over whether to keep the outputs'
//! bookkeeping. Separate from the lane types so that it reads as the counterpart of
//! `dynamics::evaluate_with`, operation for operation; a child module, so it uses the lane
//! types' private fields and methods as before.

use super::{LForce, LInertia, LJoint, LMotion, Lane, Ln, M3, V3};
use crate::contact::{ContactMode, ground_force_in, lowest_rim_point};
use crate::dynamics::{BaseState, Bookkeeping, DynamicsResult, FootResult};
use crate::ik::JointMotion;
use crate::math;
use crate::model::Model;
use crate::spatial::Force;
use nalgebra::{Matrix3, Vector3};

/// One link's terms of the outputs' [`Bookkeeping`] per leg.
#[derive(Debug, Clone, Copy, Default)]
struct LinkTerms<R> {
    kinetic: Ln<R>,
    potential: Ln<R>,
    mass_com: V3<R>,
    lin_mom: V3<R>,
    ang_mom: V3<R>,
}

#[inline(always)]
pub(super) fn sweep<R: Lane, const BOOKKEEPING: bool>(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[ContactMode; 3]>,
) -> DynamicsResult {
    let rb = base.rot.to_rotation_matrix().into_inner();
    let v0 = base.twist;
    let a0v = rb.transpose() * (-model.gravity);
    let i0 = &model.platform_inertia;
    let mut f0 = Force { n: i0.h.cross(&a0v), f: a0v * i0.mass } + v0.cross_force(&i0.apply(&v0));
    let mut ic0 = *i0;
    let lanes = &model.lanes;
    let g = model.gravity;
    let mut book = if BOOKKEEPING {
        Bookkeeping::platform(model, &crate::spatial::Placement { rot: rb, pos: base.pos }, &v0)
    } else {
        Bookkeeping::default()
    };
    let mut terms = [LinkTerms::<R>::default(); 3];

    // Forward pass, all legs at once.
    let sc = |j: usize| {
        let pair = |i: usize| match joints[i].sin_cos {
            Some(sc) => sc[j],
            None => math::sin_cos(joints[i].q[j] + model.legs[i].links[j].theta_offset),
        };
        let p = [pair(0), pair(1), pair(2)];
        (Ln::<R>::from_legs(|i| p[i].0), Ln::<R>::from_legs(|i| p[i].1))
    };
    let mut x = [LJoint::<R>::default(); 3];
    let mut f = [LForce::<R>::default(); 3];
    let mut v_p = LMotion { w: V3::splat(&v0.w), v: V3::splat(&v0.v) };
    let mut a_p = LMotion { w: V3::default(), v: V3::splat(&a0v) };
    let mut w_rot =
        M3 { c: [V3::splat(&rb.column(0).into()), V3::splat(&rb.column(1).into()), V3::splat(&rb.column(2).into())] };
    let mut w_pos = V3::splat(&base.pos);
    for j in 0..3 {
        let lk = &lanes.links[j];
        let inertia: LInertia<R> = lk.inertia.cast();
        let (sn, cs) = sc(j);
        let xj = LJoint { ca: lk.ca.cast(), sa: lk.sa.cast(), plain: lk.plain, c: cs, s: sn, pos: lk.pos.cast() };
        let qd = Ln::<R>::from_legs(|i| joints[i].qd[j]);
        let qdd = Ln::<R>::from_legs(|i| joints[i].qdd[j]);
        let mut v = xj.motion_to_child(&v_p);
        v.w.z = v.w.z + qd;
        let mut a = if j == 0 { LMotion { w: V3::default(), v: xj.rot_t(&a_p.v) } } else { xj.motion_to_child(&a_p) };
        a.w = a.w + V3 { x: v.w.y * qd, y: -v.w.x * qd, z: qdd };
        a.v = a.v + V3 { x: v.v.y * qd, y: -v.v.x * qd, z: Ln::splat(0.0) };
        let pos = w_pos + w_rot.mul(&xj.pos);
        w_rot = xj.right_of(&w_rot);
        w_pos = pos;
        let iv = inertia.apply(&v);
        if BOOKKEEPING {
            // As the reference: 0.5 v.(I v), the centre h / m in world axes, I v in world axes.
            let dot = |a: &V3<R>, b: &V3<R>| a.x * b.x + a.y * b.y + a.z * b.z;
            let com =
                V3 { x: inertia.h.x / inertia.mass, y: inertia.h.y / inertia.mass, z: inertia.h.z / inertia.mass };
            let com_w = w_pos + w_rot.mul(&com);
            let ff = w_rot.mul(&iv.f);
            terms[j] = LinkTerms {
                kinetic: Ln::splat(0.5) * (dot(&v.w, &iv.n) + dot(&v.v, &iv.f)),
                potential: inertia.mass * dot(&V3::splat(&g), &com_w),
                mass_com: com_w.scale(inertia.mass),
                lin_mom: ff,
                ang_mom: w_rot.mul(&iv.n) + w_pos.cross(&ff),
            };
        }
        let fa = inertia.apply(&a);
        let cf = v.cross_force(&iv);
        f[j] = LForce { n: fa.n + cf.n, f: fa.f + cf.f };
        x[j] = xj;
        v_p = v;
        a_p = a;
    }

    // Ground forces, leg by leg as in the reference.
    let mut feet = [FootResult::default(); 3];
    let (mut contact_energy, mut power_contact) = (0.0, 0.0);
    let cols = [w_rot.c[0].legs(), w_rot.c[1].legs(), w_rot.c[2].legs()];
    let (positions, tw_w, tw_v) = (w_pos.legs(), v_p.w.legs(), v_p.v.legs());
    let mut wrench = [(Vector3::zeros(), Vector3::zeros()); 3];
    for (i, leg) in model.legs.iter().enumerate() {
        let rot = Matrix3::from_columns(&[cols[0][i], cols[1][i], cols[2][i]]);
        let pos = positions[i];
        let centre = pos + rot * leg.wheel_centre;
        let axis = rot * leg.wheel_axis;
        let point = lowest_rim_point(&centre, &axis, model.params.wheel_radius);
        let r_local = rot.transpose() * (point - pos);
        let vel = rot * (tw_v[i] + tw_w[i].cross(&r_local));
        let contact = ground_force_in(&model.params.contact, &point, &vel, modes.map(|m| m[i]));
        if contact.active {
            let f_local = rot.transpose() * contact.force;
            wrench[i] = (r_local.cross(&f_local), f_local);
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
    }
    // Subtracting a zero wrench leaves a lane as it is, bit for bit.
    f[2] = LForce { n: f[2].n - V3::from_legs(|i| wrench[i].0), f: f[2].f - V3::from_legs(|i| wrench[i].1) };

    // Backward pass with the composite inertias, all legs at once.
    let mut tau = [[0.0; 3]; 3];
    let mut ic: [LInertia<R>; 3] =
        [lanes.links[0].inertia.cast(), lanes.links[1].inertia.cast(), lanes.links[2].inertia.cast()];
    for j in (0..3).rev() {
        let nz = f[j].n.z.0.to_array();
        for (i, t) in tau.iter_mut().enumerate() {
            t[j] = nz[i];
        }
        let fp = x[j].force_to_parent(&f[j]);
        let icp = x[j].inertia_to_parent(&ic[j]);
        if j > 0 {
            f[j - 1] = LForce { n: f[j - 1].n + fp.n, f: f[j - 1].f + fp.f };
            ic[j - 1] = ic[j - 1].add(&icp);
        } else {
            let (n, ff, ics) = (fp.n.legs(), fp.f.legs(), icp.legs());
            for i in 0..3 {
                f0 += Force { n: n[i], f: ff[i] };
                ic0 += ics[i];
            }
        }
    }

    // Platform rows, then each torque's share of the platform's acceleration.
    let base_acc = ic0.solve(&Force { n: -f0.n, f: -f0.f });
    let mut da = LMotion { w: V3::splat(&base_acc.w), v: V3::splat(&base_acc.v) };
    let mut corr = [Ln::<R>::default(); 3];
    for j in 0..3 {
        da = x[j].motion_to_child(&da);
        let c = &ic[j].i.c;
        // Row 2 of the composite (the joint axis): (c0.z, c1.z, c2.z).
        corr[j] = (c[0].z * da.w.x + c[1].z * da.w.y + c[2].z * da.w.z) + ic[j].h.x * da.v.y - ic[j].h.y * da.v.x;
    }
    let mut power_act = 0.0;
    let corr = corr.map(|c| c.0.to_array());
    for i in 0..3 {
        for j in 0..3 {
            tau[i][j] += corr[j][i];
            power_act += tau[i][j] * joints[i].qd[j];
        }
    }
    let mut result =
        DynamicsResult::without_bookkeeping(base_acc, tau, feet, ic0, contact_energy, power_act, power_contact);
    if BOOKKEEPING {
        let kinetic = terms.map(|t| t.kinetic.legs());
        let potential = terms.map(|t| t.potential.legs());
        let (mass_com, lin_mom, ang_mom) =
            (terms.map(|t| t.mass_com.legs()), terms.map(|t| t.lin_mom.legs()), terms.map(|t| t.ang_mom.legs()));
        for i in 0..3 {
            for j in 0..3 {
                book.kinetic += kinetic[j][i];
                book.potential -= potential[j][i];
                book.mass_com += mass_com[j][i];
                book.lin_mom += lin_mom[j][i];
                book.ang_mom += ang_mom[j][i];
            }
        }
        book.report(&mut result, model.total_mass);
    }
    result
}
