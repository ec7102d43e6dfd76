//! The integrators' evaluation with the three legs side by side: every per-link quantity is a
//! lane vector `L` (legs 1, 2, 3 and an idle fourth lane), so the legs' identical arithmetic
//! runs as one stream that the compiler issues as 2-wide SIMD. It is the same sweep as
//! [`crate::dynamics`]'s, operation for operation and in the same order (so the results are
//! the same to the bit, which a test checks); that one stays the readable reference and does
//! the energy, momentum and rim-acceleration bookkeeping this one leaves out.
//!
//! This file has the lane types and the entry points; the sweep itself, written once for both
//! lane backends, is `sweep_lanes/kernel.rs`.

use crate::contact::ContactMode;
use crate::dynamics::{BaseState, DynamicsResult};
use crate::ik::JointMotion;
use crate::model::Model;
use crate::spatial::RigidInertia;
use nalgebra::{Matrix3, Vector3};
use std::ops::{Add, Div, Mul, Neg, Sub};
use wide::f64x4;

mod kernel;

use kernel::sweep;

/// What a lane vector of the four legs' numbers (lane 3 idle) must do: IEEE 754 arithmetic lane
/// by lane, nothing fused, so every backend gives the same bits.
pub trait Lane:
    Copy
    + Default
    + PartialEq
    + std::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn splat(x: f64) -> Self;
    fn from_array(a: [f64; 4]) -> Self;
    fn to_array(self) -> [f64; 4];
    fn sqrt(self) -> Self;
}

/// `wide`'s f64x4: two SSE2 registers on the baseline x86-64 target (plain 4-element arrays
/// stay scalar code there: 10.6k instructions per evaluation against the leg-by-leg sweep's
/// 10.1k), NEON pairs on aarch64.
impl Lane for f64x4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        f64x4::splat(x)
    }
    #[inline(always)]
    fn from_array(a: [f64; 4]) -> Self {
        f64x4::new(a)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        f64x4::to_array(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64x4::sqrt(self)
    }
}

/// Four numbers as a plain aligned array, operated on element by element: what the AVX2 clone
/// of the sweep uses (see [`evaluate_rates`]). Compiled with AVX2 enabled, LLVM keeps each
/// in one 256-bit register (`wide` picks its representation when the crate is compiled, so
/// its f64x4 stays two 128-bit halves there); the operations are the same IEEE ones, so the
/// results are `f64x4`'s to the bit (a test compares the two).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C, align(32))]
pub struct A4([f64; 4]);

macro_rules! a4_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for A4 {
            type Output = A4;
            #[inline(always)]
            fn $f(self, o: A4) -> A4 {
                let (a, b) = (self.0, o.0);
                A4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}
a4_op!(Add, add, +);
a4_op!(Sub, sub, -);
a4_op!(Mul, mul, *);
a4_op!(Div, div, /);

impl Neg for A4 {
    type Output = A4;
    #[inline(always)]
    fn neg(self) -> A4 {
        A4(self.0.map(|x| -x))
    }
}

impl Lane for A4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        A4([x; 4])
    }
    #[inline(always)]
    fn from_array(a: [f64; 4]) -> Self {
        A4(a)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        self.0
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        A4(self.0.map(f64::sqrt))
    }
}

/// One number per leg (lane 3 idle) in the lane backend `R`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Ln<R>(R);

/// The lanes as the model stores them and the input stage computes with.
pub type L = Ln<f64x4>;

impl<R: Lane> Ln<R> {
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Ln(R::splat(x))
    }
    #[inline(always)]
    pub fn from_legs(f: impl Fn(usize) -> f64) -> Self {
        Ln(R::from_array([f(0), f(1), f(2), 0.0]))
    }
    /// The legs' values (lane 3 dropped).
    #[inline(always)]
    pub fn legs(self) -> [f64; 3] {
        let a = self.0.to_array();
        [a[0], a[1], a[2]]
    }
    /// The same numbers in another backend.
    #[inline(always)]
    fn cast<S: Lane>(self) -> Ln<S> {
        Ln(S::from_array(self.0.to_array()))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<R: Lane> $tr for Ln<R> {
            type Output = Ln<R>;
            #[inline(always)]
            fn $f(self, o: Ln<R>) -> Ln<R> {
                Ln(self.0 $op o.0)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<R: Lane> crate::ik::Arith for Ln<R> {
    #[inline(always)]
    fn splat(x: f64) -> Ln<R> {
        Ln::splat(x)
    }
    #[inline(always)]
    fn sqrt(self) -> Ln<R> {
        Ln(self.0.sqrt())
    }
}

impl<R: Lane> Neg for Ln<R> {
    type Output = Ln<R>;
    #[inline(always)]
    fn neg(self) -> Ln<R> {
        Ln(-self.0)
    }
}

/// A 3-vector per leg.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct V3<R = f64x4> {
    pub x: Ln<R>,
    pub y: Ln<R>,
    pub z: Ln<R>,
}

impl<R: Lane> V3<R> {
    #[inline(always)]
    fn splat(v: &Vector3<f64>) -> Self {
        V3 { x: Ln::splat(v.x), y: Ln::splat(v.y), z: Ln::splat(v.z) }
    }
    #[inline(always)]
    fn from_legs(f: impl Fn(usize) -> Vector3<f64>) -> Self {
        let (a, b, c) = (f(0), f(1), f(2));
        V3 {
            x: Ln::from_legs(|i| [a.x, b.x, c.x][i]),
            y: Ln::from_legs(|i| [a.y, b.y, c.y][i]),
            z: Ln::from_legs(|i| [a.z, b.z, c.z][i]),
        }
    }
    /// The three legs' vectors (one unpacking per component).
    #[inline(always)]
    fn legs(&self) -> [Vector3<f64>; 3] {
        let (x, y, z) = (self.x.0.to_array(), self.y.0.to_array(), self.z.0.to_array());
        std::array::from_fn(|i| Vector3::new(x[i], y[i], z[i]))
    }
    #[inline(always)]
    fn cross(&self, b: &Self) -> Self {
        V3 { x: self.y * b.z - self.z * b.y, y: self.z * b.x - self.x * b.z, z: self.x * b.y - self.y * b.x }
    }
    #[inline(always)]
    fn scale(&self, s: Ln<R>) -> Self {
        V3 { x: self.x * s, y: self.y * s, z: self.z * s }
    }
    #[inline(always)]
    fn cast<S: Lane>(&self) -> V3<S> {
        V3 { x: self.x.cast(), y: self.y.cast(), z: self.z.cast() }
    }
}

impl<R: Lane> Add for V3<R> {
    type Output = V3<R>;
    #[inline(always)]
    fn add(self, o: V3<R>) -> V3<R> {
        V3 { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl<R: Lane> Sub for V3<R> {
    type Output = V3<R>;
    #[inline(always)]
    fn sub(self, o: V3<R>) -> V3<R> {
        V3 { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

/// A 3x3 matrix per leg, by columns.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct M3<R> {
    c: [V3<R>; 3],
}

impl<R: Lane> M3<R> {
    /// M u, summed ((m0 u0 + m1 u1) + m2 u2) per row like nalgebra's product.
    #[inline(always)]
    fn mul(&self, u: &V3<R>) -> V3<R> {
        let [c0, c1, c2] = &self.c;
        V3 {
            x: c0.x * u.x + c1.x * u.y + c2.x * u.z,
            y: c0.y * u.x + c1.y * u.y + c2.y * u.z,
            z: c0.z * u.x + c1.z * u.y + c2.z * u.z,
        }
    }
    #[inline(always)]
    fn cast<S: Lane>(&self) -> M3<S> {
        M3 { c: [self.c[0].cast(), self.c[1].cast(), self.c[2].cast()] }
    }
}

#[derive(Debug, Clone, Copy, Default)]
struct LMotion<R> {
    w: V3<R>,
    v: V3<R>,
}

#[derive(Debug, Clone, Copy, Default)]
struct LForce<R> {
    n: V3<R>,
    f: V3<R>,
}

impl<R: Lane> LMotion<R> {
    #[inline(always)]
    fn cross_force(&self, f: &LForce<R>) -> LForce<R> {
        LForce { n: self.w.cross(&f.n) + self.v.cross(&f.f), f: self.w.cross(&f.f) }
    }
}

/// A rigid-body inertia per leg (mass, first moment, the full 3x3 about the origin: composites
/// are symmetric only to round-off, and the reference sweep uses all nine entries).
#[derive(Debug, Clone, Copy, Default)]
pub struct LInertia<R = f64x4> {
    mass: Ln<R>,
    h: V3<R>,
    i: M3<R>,
}

impl<R: Lane> LInertia<R> {
    fn from_legs(f: impl Fn(usize) -> RigidInertia) -> Self {
        let r = [f(0), f(1), f(2)];
        let col = |k: usize| V3::from_legs(|leg| r[leg].i_origin.column(k).into());
        LInertia {
            mass: Ln::from_legs(|leg| r[leg].mass),
            h: V3::from_legs(|leg| r[leg].h),
            i: M3 { c: [col(0), col(1), col(2)] },
        }
    }
    #[inline(always)]
    fn apply(&self, m: &LMotion<R>) -> LForce<R> {
        LForce { n: self.i.mul(&m.w) + self.h.cross(&m.v), f: m.v.scale(self.mass) - self.h.cross(&m.w) }
    }
    #[inline(always)]
    fn add(&self, o: &Self) -> Self {
        let c = |k: usize| self.i.c[k] + o.i.c[k];
        LInertia { mass: self.mass + o.mass, h: self.h + o.h, i: M3 { c: [c(0), c(1), c(2)] } }
    }
    #[inline(always)]
    fn cast<S: Lane>(&self) -> LInertia<S> {
        LInertia { mass: self.mass.cast(), h: self.h.cast(), i: self.i.cast() }
    }
    fn legs(&self) -> [RigidInertia; 3] {
        let (m, h) = (self.mass.0.to_array(), self.h.legs());
        let c = [self.i.c[0].legs(), self.i.c[1].legs(), self.i.c[2].legs()];
        std::array::from_fn(|i| RigidInertia {
            mass: m[i],
            h: h[i],
            i_origin: Matrix3::from_columns(&[c[0][i], c[1][i], c[2][i]]),
        })
    }
}

/// Joint j of every leg: the constant part (twist, offset, link inertia) from the model.
#[derive(Debug, Clone, Copy, Default)]
pub struct LinkLanes {
    ca: L,
    sa: L,
    /// No leg has a twist at this joint (the mount, and the DH rows with alpha = 0): the x
    /// rotation is skipped (its products with 1 and 0 are exact, so nothing changes).
    plain: bool,
    pos: V3,
    inertia: LInertia,
}

/// The model's legs as lanes, built once with the model.
#[derive(Debug, Clone, Default)]
pub struct LegLanes {
    links: [LinkLanes; 3],
    /// The closed-form IK's leg constants (see [`crate::ik::rates_core`]).
    pub ik: crate::ik::LegConsts<L>,
}

impl LegLanes {
    /// Whether no leg has a twist at joint j.
    pub fn plain(&self, j: usize) -> bool {
        self.links[j].plain
    }
    pub fn new(legs: &[crate::model::LegModel; 3]) -> LegLanes {
        LegLanes {
            links: std::array::from_fn(|j| LinkLanes {
                ca: L::from_legs(|i| legs[i].links[j].twist_cos),
                sa: L::from_legs(|i| legs[i].links[j].twist_sin),
                plain: legs.iter().all(|l| l.links[j].twist_sin == 0.0 && l.links[j].twist_cos == 1.0),
                pos: V3::from_legs(|i| legs[i].links[j].placement.pos),
                inertia: LInertia::from_legs(|i| legs[i].links[j].inertia),
            }),
            ik: crate::ik::LegConsts {
                a: std::array::from_fn(|k| L::from_legs(|i| legs[i].a[k])),
                d1: L::from_legs(|i| legs[i].d[0]),
                e: L::from_legs(|i| legs[i].d[1] + legs[i].d[2]),
            },
        }
    }
}

/// A joint transform per leg (see [`crate::spatial::JointTransform`], same formulas).
#[derive(Debug, Clone, Copy, Default)]
struct LJoint<R> {
    ca: Ln<R>,
    sa: Ln<R>,
    plain: bool,
    c: Ln<R>,
    s: Ln<R>,
    pos: V3<R>,
}

impl<R: Lane> LJoint<R> {
    #[inline(always)]
    fn rot_t(&self, u: &V3<R>) -> V3<R> {
        let (y, z) =
            if self.plain { (u.y, u.z) } else { (self.ca * u.y + self.sa * u.z, self.ca * u.z - self.sa * u.y) };
        V3 { x: self.c * u.x + self.s * y, y: self.c * y - self.s * u.x, z }
    }
    #[inline(always)]
    fn rot(&self, u: &V3<R>) -> V3<R> {
        let x = self.c * u.x - self.s * u.y;
        let y = self.s * u.x + self.c * u.y;
        if self.plain {
            return V3 { x, y, z: u.z };
        }
        V3 { x, y: self.ca * y - self.sa * u.z, z: self.sa * y + self.ca * u.z }
    }
    #[inline(always)]
    fn motion_to_child(&self, m: &LMotion<R>) -> LMotion<R> {
        LMotion { w: self.rot_t(&m.w), v: self.rot_t(&(m.v + m.w.cross(&self.pos))) }
    }
    #[inline(always)]
    fn force_to_parent(&self, f: &LForce<R>) -> LForce<R> {
        let ff = self.rot(&f.f);
        LForce { n: self.rot(&f.n) + self.pos.cross(&ff), f: ff }
    }
    #[inline(always)]
    fn right_of(&self, m: &M3<R>) -> M3<R> {
        let [c0, c1, c2] = m.c;
        let (d1, d2) = if self.plain {
            (c1, c2)
        } else {
            (c1.scale(self.ca) + c2.scale(self.sa), c2.scale(self.ca) - c1.scale(self.sa))
        };
        M3 { c: [c0.scale(self.c) + d1.scale(self.s), d1.scale(self.c) - c0.scale(self.s), d2] }
    }
    /// As `JointTransform::inertia_to_parent` (which skips an untwisted x rotation: its
    /// formulas with cos = 1, sin = 0 give back their inputs exactly, so a lane without twist
    /// among twisted ones comes out the same).
    #[inline(always)]
    fn inertia_to_parent(&self, ri: &LInertia<R>) -> LInertia<R> {
        let i = &ri.i;
        let (xx, xy, xz, yy, yz, zz) = (i.c[0].x, i.c[1].x, i.c[2].x, i.c[1].y, i.c[2].y, i.c[2].z);
        let planar = |c: Ln<R>, s: Ln<R>, aa: Ln<R>, ab: Ln<R>, bb: Ln<R>| {
            let (cc, ss, cs) = (c * c, s * s, c * s);
            let t = Ln::splat(2.0) * cs * ab;
            (cc * aa + ss * bb - t, cs * (aa - bb) + (cc - ss) * ab, ss * aa + cc * bb + t)
        };
        let (xx, xy, yy) = planar(self.c, self.s, xx, xy, yy);
        let (xz, yz) = (self.c * xz - self.s * yz, self.s * xz + self.c * yz);
        let (yy, yz, zz, xy, xz) = if self.plain {
            (yy, yz, zz, xy, xz)
        } else {
            let (yy, yz, zz) = planar(self.ca, self.sa, yy, yz, zz);
            (yy, yz, zz, self.ca * xy - self.sa * xz, self.sa * xy + self.ca * xz)
        };
        let hr = self.rot(&ri.h);
        let p = &self.pos;
        let hp = p.scale(ri.mass) + hr;
        let d = (p.x * hr.x + p.y * hr.y + p.z * hr.z) + (p.x * hp.x + p.y * hp.y + p.z * hp.z);
        let (hr, hp) = ([hr.x, hr.y, hr.z], [hp.x, hp.y, hp.z]);
        let pp = [p.x, p.y, p.z];
        let e = |a: usize, b: usize| hr[a] * pp[b] + pp[a] * hp[b];
        let col = |x: Ln<R>, y: Ln<R>, z: Ln<R>| V3 { x, y, z };
        let m = M3 {
            c: [
                col(xx + d - e(0, 0), xy - e(1, 0), xz - e(2, 0)),
                col(xy - e(0, 1), yy + d - e(1, 1), yz - e(2, 1)),
                col(xz - e(0, 2), yz - e(1, 2), zz + d - e(2, 2)),
            ],
        };
        LInertia { mass: ri.mass, h: V3 { x: hp[0], y: hp[1], z: hp[2] }, i: m }
    }
}

/// The integrators' evaluation (as `dynamics::evaluate_rates`/`evaluate_rates_in`): the
/// bookkeeping fields are NaN, as there.
///
/// On x86-64 CPUs with AVX2 (detected at run time, once) this runs a clone of the sweep
/// compiled for AVX2 with the [`A4`] lanes, one 256-bit register each: the baseline build's
/// two-register f64x4 runs out of the 16 SSE registers and spills (1,374 of the 4,091
/// instructions of the baseline sweep move lanes to and from the stack). FMA is not enabled
/// in the clone, and Rust never contracts a * b + c, so both give the same bits (tested).
pub fn evaluate_rates(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[ContactMode; 3]>,
) -> DynamicsResult {
    dispatch::<false>(model, base, joints, modes)
}

/// The outputs' evaluation (as `dynamics::evaluate`/`evaluate_in`): with the energies, the
/// centre of mass and the momenta, summed in the reference's order (platform, then leg by leg
/// and link by link).
pub fn evaluate_with_bookkeeping(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[ContactMode; 3]>,
) -> DynamicsResult {
    dispatch::<true>(model, base, joints, modes)
}

/// The sweep for this CPU: the AVX2 clone with [`A4`] lanes, or the baseline with `wide`'s.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn dispatch<const BOOKKEEPING: bool>(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[ContactMode; 3]>,
) -> DynamicsResult {
    if multiversion::target::target_cfg_f!(target_feature = "avx2") {
        sweep::<A4, BOOKKEEPING>(model, base, joints, modes)
    } else {
        sweep::<f64x4, BOOKKEEPING>(model, base, joints, modes)
    }
}

/// Both backends, whatever the CPU (for the test that they agree to the bit).
#[doc(hidden)]
pub fn evaluate_both_backends(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[ContactMode; 3]>,
    bookkeeping: bool,
) -> [DynamicsResult; 2] {
    if bookkeeping {
        [sweep::<f64x4, true>(model, base, joints, modes), sweep::<A4, true>(model, base, joints, modes)]
    } else {
        [sweep::<f64x4, false>(model, base, joints, modes), sweep::<A4, false>(model, base, joints, modes)]
    }
}
