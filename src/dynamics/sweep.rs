//! The sweep of [`super`], written once over the number type `T` of [`crate::lanes`]: every
//! per-link quantity holds `T::LEGS` legs, and the robot is `T::PACKS` = 3 / `T::LEGS` such
//! packs, one after the other. With `f64` that is the sweep leg by leg; with the lanes the three
//! legs' identical arithmetic runs as one stream that the compiler issues as SIMD. Each leg's
//! arithmetic is the same operations in the same order either way, and the platform's sums
//! (forces, composite inertia, powers, bookkeeping) run leg by leg in both, so the two
//! instances give the same bits (a test compares them); the evaluations run the lanes.
//!
//! The outputs' bookkeeping and the rim heights' acceleration (for the sliding branch) are
//! compile-time switches: an evaluation without them does not carry their work or their
//! branches.

use super::bookkeeping::{LinkTerms, Sums};
use super::spin::{spin_bookkeeping, spin_force};
use super::{BaseState, Bookkeeping, DynamicsResult, FootResult};
use crate::ground::{Branch, Ground};
use crate::ik::JointMotion;
use crate::lanes::algebra::{LForce, LInertia, LJoint, LMotion, M3, V3, per_leg};
use crate::lanes::{Cast, L, Lane, Legs, Ln};
use crate::math;
use crate::model::{LinkConsts, Model};
use crate::spatial::{Force, Motion, Placement, RigidInertia};
use nalgebra::Vector3;

/// Each foot's branch of the contact law, where a sweep holds the feet on given branches (the
/// dispatch passes them through without reading them).
pub(super) type HeldBranches = [Branch; 3];

/// The sliding branch's sweeps in lanes in the backend `R` (see [`sliding_sweeps`]); which
/// backend, and compiled for which CPU, is `cpu_dispatch`'s choice.
#[inline(always)]
pub(super) fn sliding_in_lanes<R: Lane, const BOOKKEEPING: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    free: &[Branch; 3],
    sliding: &[usize],
) -> [DynamicsResult; 4] {
    sliding_sweeps::<L, Ln<R>, BOOKKEEPING>(model, ground, &model.lanes.links, base, joints, free, sliding)
}

/// The lanes instance in the backend `R`, with the model's cached lanes constants.
#[inline(always)]
pub(super) fn in_lanes<R: Lane, const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    held: Option<&[Branch; 3]>,
) -> DynamicsResult {
    sweep::<L, Ln<R>, BOOKKEEPING, HEIGHT_ACC>(model, ground, &model.lanes.links, base, joints, held)
}

/// The `f64` instance: one leg at a time, its constants read from the model's legs.
#[cfg(test)]
pub(super) fn leg_by_leg<const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    held: Option<&[Branch; 3]>,
) -> DynamicsResult {
    let links = std::array::from_fn(|p| std::array::from_fn(|j| LinkConsts::of(&model.legs[p..p + 1], j)));
    sweep::<f64, f64, BOOKKEEPING, HEIGHT_ACC>(model, ground, &links, base, joints, held)
}

/// What the torque correction reads of a link's composite inertia Ic: the joint axis's row of
/// I_o (c0.z, c1.z, c2.z) and h.x, h.y, for (Ic da).n.z = (I_o w + h x v).z.
#[derive(Debug, Clone, Copy, Default)]
struct AxisRow<T> {
    c: [T; 3],
    hx: T,
    hy: T,
}

/// Runs `body` for the packs `p` = 0, 1, .. of `T` in order, a single pack without a loop: the
/// pack index is then a constant from the start (behind a one-trip loop the lanes' state stayed
/// in memory and was copied around with memcpy).
macro_rules! each_pack {
    ($t:ty, $p:ident, $body:block) => {
        if <$t>::PACKS == 1 {
            let $p = 0;
            $body
        } else {
            for $p in 0..<$t>::PACKS $body
        }
    };
}

/// What the forward pass leaves for the other passes: the evaluation's workspace (as
/// Pinocchio's `Data`), per pack of legs. Nothing in it depends on the ground, so the sliding
/// branch computes it once and runs only the passes after it per mixture of ground forces.
///
/// The arrays are the caller's locals, borrowed (see `workspace!`): one struct owning them,
/// built and returned by value, was zeroed and copied whole (memset and memcpy of 3 kB an
/// evaluation, a fifth of a run's instructions); separate locals are kept in registers or
/// written once, as in a single function.
struct Data<'w, T: Legs> {
    /// The platform's world rotation.
    rb: nalgebra::Matrix3<f64>,
    /// The platform's own spatial force I0 a0 + v0 x* I0 v0 at the gravity trick's a0 = -g.
    f0: Force,
    /// Per pack and link: the joint transform. (The link forces of eq. (3) are apart, in
    /// [`LinkForces`]: the backward pass adds the ground's to them.)
    xs: &'w mut T::Packs<[LJoint<T>; 3]>,
    /// Per pack: link 3's twist, forward-pass acceleration (with a_0 = -g) and world pose,
    /// where the ground meets the wheel.
    ends: &'w mut T::Packs<LinkEnd<T>>,
    /// Per pack and link: the bookkeeping's terms (only with the bookkeeping).
    terms: &'w mut T::Packs<[LinkTerms<T>; 3]>,
    /// Per pack and link: what the torque correction reads of the composite inertia (the
    /// backward pass's inertia half, also independent of the ground), and the whole robot's
    /// composite at the platform.
    rows: &'w mut T::Packs<[AxisRow<T>; 3]>,
    composite: RigidInertia,
}

impl<'w, T: Legs> Data<'w, T> {
    /// The platform's terms at `base`, and the arrays of the passes to come (`Default` values:
    /// the passes write every entry before reading it).
    #[inline(always)]
    fn new(
        model: &Model,
        base: &BaseState,
        xs: &'w mut T::Packs<[LJoint<T>; 3]>,
        ends: &'w mut T::Packs<LinkEnd<T>>,
        terms: &'w mut T::Packs<[LinkTerms<T>; 3]>,
        rows: &'w mut T::Packs<[AxisRow<T>; 3]>,
    ) -> Self {
        let rb = base.rot.to_rotation_matrix().into_inner();
        let v0 = base.twist;
        // Gravity trick: a_{-1} = -g, expressed in platform axes.
        let a0v = rb.transpose() * (-model.gravity);
        let i0 = &model.platform_inertia;
        // I0 a0 with a0 = (0, v): (h x v, m v).
        let f0 = Force { n: i0.h.cross(&a0v), f: a0v * i0.mass } + v0.cross_force(&i0.apply(&v0));
        Data { rb, f0, xs, ends, terms, rows, composite: *i0 }
    }
}

/// Declares the locals a [`Data`] borrows, each on its own: one struct holding them all was
/// zeroed by one memset that the passes' writes could not cancel.
macro_rules! workspace {
    ($t:ty, $xs:ident, $ends:ident, $terms:ident, $rows:ident) => {
        let mut $xs = <$t>::packs(|_| [LJoint::<$t>::default(); 3]);
        let mut $ends = <$t>::packs(|_| LinkEnd::<$t>::default());
        let mut $terms = <$t>::packs(|_| [LinkTerms::<$t>::default(); 3]);
        let mut $rows = <$t>::packs(|_| [AxisRow::<$t>::default(); 3]);
    };
}

/// Per pack and link, the link force of eq. (3): the forward pass's (without the ground), which
/// the backward pass turns into the joint forces.
type LinkForces<T> = <T as Legs>::Packs<[LForce<T>; 3]>;

/// Link 3 of a pack of legs at the end of the forward pass.
#[derive(Debug, Clone, Copy, Default)]
struct LinkEnd<T> {
    twist: LMotion<T>,
    acc: LMotion<T>,
    rot: M3<T>,
    pos: V3<T>,
}

/// The whole sweep for the packs of `T`: the passes in order. `links` are each pack's joint
/// constants, in the number type `S` they are kept in, converted where they are used (converted
/// in one go and then read they were copied twice more).
#[inline(always)]
fn sweep<S: Cast<T>, T: Legs, const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
    model: &Model,
    ground: &Ground,
    links: &T::Packs<[LinkConsts<S>; 3]>,
    base: &BaseState,
    joints: &[JointMotion; 3],
    held: Option<&[Branch; 3]>,
) -> DynamicsResult {
    workspace!(T, xs, ends, terms, rows);
    let mut data = Data::new(model, base, &mut xs, &mut ends, &mut terms, &mut rows);
    let mut forces = T::packs(|_| [LForce::<T>::default(); 3]);
    forward::<S, T, BOOKKEEPING, HEIGHT_ACC>(model, links, base, joints, &mut data, &mut forces);
    composite_inertias::<S, T>(links, &mut data);
    let mut d = after_forward::<T, HEIGHT_ACC>(model, ground, base, joints, &data, &mut forces, held);
    if BOOKKEEPING {
        d.bookkeeping = Some(bookkeeping::<T>(model, base, joints, &data));
    }
    d
}
/// The sliding branch's evaluations ([`super::sliding`]): with the feet on `free` (the sliding
/// feet free), then each sliding foot `j` of `sliding` on its full force, every one with the rim
/// heights' acceleration and the first with the bookkeeping if asked. One forward pass and one
/// composite pass serve them all: only the ground, backward and correction passes see the
/// ground force. The same bits as separate sweeps (the passes are the same functions of the
/// same inputs).
#[inline(always)]
fn sliding_sweeps<S: Cast<T>, T: Legs, const BOOKKEEPING: bool>(
    model: &Model,
    ground: &Ground,
    links: &T::Packs<[LinkConsts<S>; 3]>,
    base: &BaseState,
    joints: &[JointMotion; 3],
    free: &[Branch; 3],
    sliding: &[usize],
) -> [DynamicsResult; 4] {
    workspace!(T, xs, ends, terms, rows);
    let mut data = Data::new(model, base, &mut xs, &mut ends, &mut terms, &mut rows);
    let mut forces = T::packs(|_| [LForce::<T>::default(); 3]);
    forward::<S, T, BOOKKEEPING, true>(model, links, base, joints, &mut data, &mut forces);
    composite_inertias::<S, T>(links, &mut data);
    let mut r0 = after_forward::<T, true>(model, ground, base, joints, &data, &mut forces.clone(), Some(free));
    if BOOKKEEPING {
        r0.bookkeeping = Some(bookkeeping::<T>(model, base, joints, &data));
    }
    let mut out = [r0; 4];
    for (e, &j) in out[1..].iter_mut().zip(sliding) {
        let mut m = *free;
        m[j] = Branch::Sliding;
        *e = after_forward::<T, true>(model, ground, base, joints, &data, &mut forces.clone(), Some(&m));
    }
    out
}

/// The passes that depend on the ground force: ground, backward (on `forces`, the forward
/// pass's link forces, which it uses up), the platform's acceleration, the torque correction
/// and the rim heights' acceleration.
#[inline(always)]
fn after_forward<T: Legs, const HEIGHT_ACC: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    data: &Data<'_, T>,
    forces: &mut LinkForces<T>,
    held: Option<&[Branch; 3]>,
) -> DynamicsResult {
    let mut feet = [FootResult::default(); 3];
    let contacts = ground_pass::<T>(model, ground, base, data, joints, held, &mut feet);
    let (mut tau, f0) = backward::<T>(data, forces, &contacts.wrench);
    // Platform rows: the base has no actuator, so its total spatial force must vanish.
    let base_acc = data.composite.solve(&Force { n: -f0.n, f: -f0.f });
    let mut tau_wheel = contacts.tau_wheel;
    let power_actuators =
        correction::<T, HEIGHT_ACC>(model, joints, data, &base_acc, &mut tau, &mut tau_wheel, &mut feet);
    DynamicsResult {
        base_acc,
        tau,
        tau_wheel,
        feet,
        composite: data.composite,
        contact_energy: contacts.energy,
        power_actuators,
        power_contact: contacts.power,
        bookkeeping: None,
    }
}

/// What the ground pass gives besides the feet: per pack the wrench on link 3 (the ground's,
/// less what a spinning wheel adds to the link's force), the wheels' torques from the ground
/// (the part of tau4 the correction does not add), and the sums.
struct Contacts<T: Legs> {
    wrench: T::Packs<LForce<T>>,
    tau_wheel: [f64; 3],
    energy: f64,
    power: f64,
}

/// Forward pass, eqs. (2)–(3): each link's velocity and acceleration from the prescribed joint
/// motion, with the platform's acceleration provisionally the gravity trick's a_0 = -g, and its
/// force I a + v x* I v into `forces`; the bookkeeping's terms on the way. The forces are the
/// caller's local, written here: returned by value they were copied once more per evaluation.
#[inline(always)]
fn forward<S: Cast<T>, T: Legs, const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
    model: &Model,
    links: &T::Packs<[LinkConsts<S>; 3]>,
    base: &BaseState,
    joints: &[JointMotion; 3],
    data: &mut Data<'_, T>,
    forces: &mut LinkForces<T>,
) {
    let (rb, v0, g) = (data.rb, base.twist, model.gravity);
    let a0v = rb.transpose() * (-g);
    each_pack!(T, p, {
        let first = p * T::LEGS;
        let links = T::pack(links, p);
        let sin_cos = |j: usize| {
            let pair = |k: usize| {
                let i = first + k;
                match joints[i].sin_cos {
                    Some(sc) => sc[j],
                    None => math::sin_cos(joints[i].angles()[j] + model.legs[i].links[j].theta_offset),
                }
            };
            let p = per_leg::<T, _>(pair);
            (T::gather(|k| p[k].0), T::gather(|k| p[k].1))
        };
        let x: &mut [LJoint<T>; 3] = T::pack_mut(data.xs, p);
        let f: &mut [LForce<T>; 3] = T::pack_mut(forces, p);
        let mut v_p = LMotion::splat(&v0);
        let mut a_p = LMotion { w: V3::default(), v: V3::splat(&a0v) };
        let mut w_rot = M3::splat(&rb);
        let mut w_pos = V3::splat(&base.pos);
        for j in 0..3 {
            let lk = &links[j];
            let inertia: LInertia<T> = lk.inertia.to();
            let (sn, cs) = sin_cos(j);
            let plain = model.lanes.plain[j];
            let xj = LJoint { ca: lk.ca.to(), sa: lk.sa.to(), plain, c: cs, s: sn, pos: lk.pos.to() };
            // The joint axis is local z: s qd = (0, 0, qd; 0, 0, 0), so adding it and v x s qd
            // touch only a few components (the generic 6-vector forms were 40 flops per link).
            let qd = T::gather(|k| joints[first + k].qd[j]);
            let qdd = T::gather(|k| joints[first + k].qdd[j]);
            let mut v = xj.motion_to_child(&v_p);
            v.w.z = v.w.z + qd;
            // eq. (2): a_i = X a_{i-1} + s qdd + v_i x s qd, with
            // v x (0, 0, qd; 0) = (w.y qd, -w.x qd, 0; v.y qd, -v.x qd, 0).
            // At the mount the parent's acceleration is the gravity trick's pure translation.
            let mut a =
                if j == 0 { LMotion { w: V3::default(), v: xj.rot_t(&a_p.v) } } else { xj.motion_to_child(&a_p) };
            a.w = a.w + V3 { x: v.w.y * qd, y: -v.w.x * qd, z: qdd };
            a.v = a.v + V3 { x: v.v.y * qd, y: -v.v.x * qd, z: T::splat(0.0) };
            let pos = w_pos + w_rot.mul(&xj.pos);
            w_rot = xj.right_of(&w_rot);
            w_pos = pos;
            let iv = inertia.apply(&v);
            if BOOKKEEPING {
                T::pack_mut::<[LinkTerms<T>; 3]>(data.terms, p)[j] =
                    LinkTerms::of(&inertia, &v, &iv, &w_rot, &w_pos, &g);
            }
            // eq. (3) in spatial form.
            f[j] = inertia.apply(&a) + v.cross_force(&iv);
            x[j] = xj;
            v_p = v;
            a_p = a;
        }
        // Link 3's acceleration: the wheel torque's inertia term reads its angular part.
        *T::pack_mut(data.ends, p) = LinkEnd { twist: v_p, acc: a_p, rot: w_rot, pos: w_pos };
    });
}

/// The inertia half of the backward pass: link j's composite is its own inertia plus its
/// child's composite seen from it; the legs' composites at the mounts add to the platform's.
#[inline(always)]
fn composite_inertias<S: Cast<T>, T: Legs>(links: &T::Packs<[LinkConsts<S>; 3]>, data: &mut Data<'_, T>) {
    each_pack!(T, p, {
        let (links, x) = (T::pack(links, p), T::pack(data.xs, p));
        let rows: &mut [AxisRow<T>; 3] = T::pack_mut(data.rows, p);
        let mut ic: LInertia<T> = links[2].inertia.to();
        for j in (0..3).rev() {
            rows[j] = AxisRow { c: [ic.i.c[0].z, ic.i.c[1].z, ic.i.c[2].z], hx: ic.h.x, hy: ic.h.y };
            let icp = x[j].inertia_to_parent(&ic);
            if j > 0 {
                ic = links[j - 1].inertia.to().add(&icp);
            } else {
                for ics in icp.legs().iter().take(T::LEGS) {
                    data.composite += *ics;
                }
            }
        }
    });
}

/// Ground pass: the law at each wheel's lowest rim point, on the rim's material velocity (link
/// 3's plus the spin's), leg by leg in f64, and the wrench it puts on link 3; with the rolling
/// resistance at the wheel centre; and a spinning wheel's own terms (see [`spin_force`]). (Each column unpacked once and the legs'
/// rotations put together in the loop: unpacked as whole matrices before it, the loop's scalar
/// code vectorized worse, 80 instructions an evaluation.)
#[inline(always)]
fn ground_pass<T: Legs>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    data: &Data<'_, T>,
    joints: &[JointMotion; 3],
    held: Option<&[Branch; 3]>,
    feet: &mut [FootResult; 3],
) -> Contacts<T> {
    let mut c = Contacts { wrench: T::packs(|_| LForce::default()), tau_wheel: [0.0; 3], energy: 0.0, power: 0.0 };
    let rolling = ground.coefficients().rolling_resistance != 0.0;
    each_pack!(T, p, {
        let first = p * T::LEGS;
        let end = T::pack(data.ends, p);
        let cols = [end.rot.c[0].legs(), end.rot.c[1].legs(), end.rot.c[2].legs()];
        let (positions, tw_w, tw_v) = (end.pos.legs(), end.twist.w.legs(), end.twist.v.legs());
        let mut wrench = [(Vector3::zeros(), Vector3::zeros()); 3];
        for k in 0..T::LEGS {
            let (i, pos) = (first + k, positions[k]);
            let rot = &nalgebra::Matrix3::from_columns(&[cols[0][k], cols[1][k], cols[2][k]]);
            let tw = Motion { w: tw_w[k], v: tw_v[k] };
            let leg = &model.legs[i];
            let spin = joints[i].wheel;
            let (rc, u) = (&leg.wheel_centre, &leg.wheel_axis);
            let centre = pos + rot * rc;
            let axis = rot * u;
            let rim = ground.rim_contact(&centre, &axis, model.wheel_radius);
            let point = rim.point;
            let r_local = rot.transpose() * (point - pos);
            let mut vel_local = tw.v + tw.w.cross(&r_local);
            if spin.qd != 0.0 {
                vel_local += u.cross(&(r_local - rc)) * spin.qd;
            }
            let vel = rot * vel_local;
            let hub_vel = rot * (tw.v + tw.w.cross(rc));
            let contact = ground.foot_force(i, &rim, &vel, &axis, held.map(|m| m[i]));
            if contact.active {
                let f_local = rot.transpose() * contact.force;
                wrench[k] = (r_local.cross(&f_local), f_local);
                c.energy += ground.stored_energy(contact.height);
                c.power += contact.force.dot(&vel);
                // The rim point is on the disc: the ground's moment about the axle loads joint 4.
                c.tau_wheel[i] = -u.dot(&(r_local - rc).cross(&f_local));
                if rolling {
                    let f_n = if ground.is_flat() { contact.force.z } else { contact.force.dot(&rim.normal) };
                    let f_rr = ground.rolling_resistance_at(&rim.normal, &axis, &hub_vel, f_n);
                    let f_rr_local = rot.transpose() * f_rr;
                    wrench[k].0 += rc.cross(&f_rr_local);
                    wrench[k].1 += f_rr_local;
                    c.power += f_rr.dot(&hub_vel);
                }
            }
            if spin.moves() {
                let df = spin_force(leg, &tw, spin.qd, spin.qdd);
                wrench[k] = (wrench[k].0 - df.n, wrench[k].1 - df.f);
            }
            let point_in_base = data.rb.transpose() * (point - base.pos);
            feet[i] = FootResult {
                point,
                normal: rim.normal,
                vel,
                hub_vel,
                axle: axis,
                point_in_base,
                contact,
                height_acc: None,
            };
        }
        *T::pack_mut(&mut c.wrench, p) = LForce { n: V3::gather(|k| wrench[k].0), f: V3::gather(|k| wrench[k].1) };
    });
    c
}

/// The force half of the backward pass, eqs. (4)–(6): each joint's force with the ground's
/// wrench on link 3, the torques before the correction, and the platform's total force.
#[inline(always)]
fn backward<T: Legs>(
    data: &Data<'_, T>,
    forces: &mut LinkForces<T>,
    wrench: &T::Packs<LForce<T>>,
) -> ([[f64; 3]; 3], Force) {
    let mut tau = [[0.0; 3]; 3];
    let mut f0 = data.f0;
    each_pack!(T, p, {
        let first = p * T::LEGS;
        let (x, w) = (T::pack(data.xs, p), T::pack(wrench, p));
        let f: &mut [LForce<T>; 3] = T::pack_mut(forces, p);
        // Subtracting a zero wrench leaves a leg as it is, bit for bit.
        f[2] = LForce { n: f[2].n - w.n, f: f[2].f - w.f };
        for j in (0..3).rev() {
            let nz = f[j].n.z.lanes();
            for k in 0..T::LEGS {
                tau[first + k][j] = nz[k];
            }
            let fp = x[j].force_to_parent(&f[j]);
            if j > 0 {
                f[j - 1] = f[j - 1] + fp;
            } else {
                let (n, ff) = (fp.n.legs(), fp.f.legs());
                for k in 0..T::LEGS {
                    f0 += Force { n: n[k], f: ff[k] };
                }
            }
        }
    });
    (tau, f0)
}

/// Correction, eq. (6): each joint torque gains the share Ic_j X_j a_b of the platform's true
/// acceleration; each wheel's torque its inertia term I_axial (u . alpha_3 + qdd_4) (the disc's
/// centre is on its axle and its inertia symmetric about it, so neither the disc's weight nor
/// its gyroscopic term loads the axle); then the actuators' power, the wheels' included, and (with `HEIGHT_ACC`) the rim heights'
/// acceleration from link 3's true acceleration.
#[inline(always)]
fn correction<T: Legs, const HEIGHT_ACC: bool>(
    model: &Model,
    joints: &[JointMotion; 3],
    data: &Data<'_, T>,
    base_acc: &Motion,
    tau: &mut [[f64; 3]; 3],
    tau_wheel: &mut [f64; 3],
    feet: &mut [FootResult; 3],
) -> f64 {
    // The wheels' power apart, added last: both instances sum each in leg order.
    let (mut power, mut wheel_power) = (0.0, 0.0);
    each_pack!(T, p, {
        let first = p * T::LEGS;
        let (x, rows) = (T::pack(data.xs, p), T::pack(data.rows, p));
        let mut da = LMotion::<T>::splat(base_acc);
        let mut corr = [T::default(); 3];
        for j in 0..3 {
            da = x[j].motion_to_child(&da);
            // (Ic da).n.z = (I_o w + h x v).z: only the joint axis row (c0.z, c1.z, c2.z).
            let AxisRow { c, hx, hy } = rows[j];
            corr[j] = (c[0] * da.w.x + c[1] * da.w.y + c[2] * da.w.z) + hx * da.v.y - hy * da.v.x;
        }
        let corr = corr.map(|c| c.lanes());
        for k in 0..T::LEGS {
            let i = first + k;
            for j in 0..3 {
                tau[i][j] += corr[j][k];
                power += tau[i][j] * joints[i].qd[j];
            }
        }
        let (end, da3) = (T::pack(data.ends, p), da.legs());
        let alpha = end.acc.w.legs();
        for k in 0..T::LEGS {
            let (i, leg) = (first + k, &model.legs[first + k]);
            let spin = joints[i].wheel;
            tau_wheel[i] += leg.disc_axial * (leg.wheel_axis.dot(&(alpha[k] + da3[k].w)) + spin.qdd);
            wheel_power += tau_wheel[i] * spin.qd;
        }
        if HEIGHT_ACC {
            let end = T::pack(data.ends, p);
            let (twist, a_fwd, rot, da) = (end.twist.legs(), end.acc.legs(), end.rot.legs(), da.legs());
            for k in 0..T::LEGS {
                let i = first + k;
                // The true acceleration: the forward pass's (with a_0 = -g) plus the platform's,
                // less the gravity trick's uniform -g.
                let up = rot[k].transpose() * feet[i].normal;
                let acc =
                    Motion { w: a_fwd[k].w + da[k].w, v: a_fwd[k].v + da[k].v + rot[k].transpose() * model.gravity };
                feet[i].height_acc =
                    Some(super::rim::rim_height_acc(&model.legs[i], model.wheel_radius, &twist[k], &acc, &up));
            }
        }
    });
    power + wheel_power
}

/// The outputs' bookkeeping: the platform's share, then leg by leg and link by link.
#[inline(always)]
fn bookkeeping<T: Legs>(model: &Model, base: &BaseState, joints: &[JointMotion; 3], data: &Data<'_, T>) -> Bookkeeping {
    let mut book = Sums::platform(model, &Placement { rot: data.rb, pos: base.pos }, &base.twist);
    // The wheels' spin apart, added last: both instances sum it in leg order.
    let mut spin = Sums::default();
    each_pack!(T, p, {
        let first = p * T::LEGS;
        let t = T::pack(data.terms, p);
        let (kinetic, potential) = (t.map(|t| t.kinetic.lanes()), t.map(|t| t.potential.lanes()));
        let (mass_com, lin_mom, ang_mom) =
            (t.map(|t| t.mass_com.legs()), t.map(|t| t.lin_mom.legs()), t.map(|t| t.ang_mom.legs()));
        for k in 0..T::LEGS {
            for j in 0..3 {
                book.kinetic += kinetic[j][k];
                book.potential -= potential[j][k];
                book.mass_com += mass_com[j][k];
                book.lin_mom += lin_mom[j][k];
                book.ang_mom += ang_mom[j][k];
            }
        }
        // A spinning wheel's share beyond the rigid link's.
        let end = T::pack(data.ends, p);
        let (tw, rot) = (end.twist.w.legs(), end.rot.legs());
        for k in 0..T::LEGS {
            let i = first + k;
            spin_bookkeeping(&model.legs[i], joints[i].wheel.qd, &tw[k], &rot[k], &mut spin);
        }
    });
    book.kinetic += spin.kinetic;
    book.ang_mom += spin.ang_mom;
    book.report(model.total_mass)
}
