//! The spatial algebra of [`crate::spatial`] over a number type `T` of [`Legs`]: each 3-vector,
//! matrix, motion, force, inertia and joint transform is one per leg of a pack. The formulas and
//! their order of operations are `spatial`'s (sums as nalgebra's products form them), so that
//! the f64 and the lanes instances of the sweep do the same arithmetic for a leg.

use super::{Cast, Legs};
use crate::spatial::RigidInertia;
use nalgebra::{Matrix3, Vector3};
use std::ops::{Add, Sub};

/// One value per leg of a pack, `f(k)` for the pack's legs k < `T::LEGS`, called for those legs
/// only (the entries past them repeat the last, and no number reads them).
#[inline(always)]
pub fn per_leg<T: Legs, X>(f: impl Fn(usize) -> X) -> [X; 3] {
    std::array::from_fn(|k| f(k.min(T::LEGS - 1)))
}

/// A 3-vector per leg.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct V3<T> {
    pub x: T,
    pub y: T,
    pub z: T,
}

impl<T: Legs> V3<T> {
    /// The same vector for every leg.
    #[inline(always)]
    pub fn splat(v: &Vector3<f64>) -> Self {
        V3 { x: T::splat(v.x), y: T::splat(v.y), z: T::splat(v.z) }
    }
    /// Leg k's vector is `f(k)` (one call per leg).
    #[inline(always)]
    pub fn gather(f: impl Fn(usize) -> Vector3<f64>) -> Self {
        let v = per_leg::<T, Vector3<f64>>(f);
        V3 { x: T::gather(|k| v[k].x), y: T::gather(|k| v[k].y), z: T::gather(|k| v[k].z) }
    }
    /// The legs' vectors, the first `T::LEGS` (one unpacking per component).
    #[inline(always)]
    pub fn legs(&self) -> [Vector3<f64>; 3] {
        let (x, y, z) = (self.x.lanes(), self.y.lanes(), self.z.lanes());
        std::array::from_fn(|i| Vector3::new(x[i], y[i], z[i]))
    }
    #[inline(always)]
    pub fn cross(&self, b: &Self) -> Self {
        V3 { x: self.y * b.z - self.z * b.y, y: self.z * b.x - self.x * b.z, z: self.x * b.y - self.y * b.x }
    }
    #[inline(always)]
    pub fn scale(&self, s: T) -> Self {
        V3 { x: self.x * s, y: self.y * s, z: self.z * s }
    }
    /// The dot product, summed ((x + y) + z) like nalgebra's.
    #[inline(always)]
    pub fn dot(&self, b: &Self) -> T {
        self.x * b.x + self.y * b.y + self.z * b.z
    }
}

impl<S> V3<S> {
    /// The same numbers in another number type (see [`Cast`]).
    #[inline(always)]
    pub fn to<T>(&self) -> V3<T>
    where
        S: Cast<T>,
    {
        V3 { x: self.x.to(), y: self.y.to(), z: self.z.to() }
    }
}

impl<T: Legs> Add for V3<T> {
    type Output = V3<T>;
    #[inline(always)]
    fn add(self, o: V3<T>) -> V3<T> {
        V3 { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl<T: Legs> Sub for V3<T> {
    type Output = V3<T>;
    #[inline(always)]
    fn sub(self, o: V3<T>) -> V3<T> {
        V3 { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

/// A 3x3 matrix per leg, by columns.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct M3<T> {
    pub c: [V3<T>; 3],
}

impl<T: Legs> M3<T> {
    /// The same matrix for every leg.
    #[inline(always)]
    pub fn splat(m: &Matrix3<f64>) -> Self {
        M3 { c: [V3::splat(&m.column(0).into()), V3::splat(&m.column(1).into()), V3::splat(&m.column(2).into())] }
    }
    /// M u, summed ((m0 u0 + m1 u1) + m2 u2) per row like nalgebra's product.
    #[inline(always)]
    pub fn mul(&self, u: &V3<T>) -> V3<T> {
        let [c0, c1, c2] = &self.c;
        V3 {
            x: c0.x * u.x + c1.x * u.y + c2.x * u.z,
            y: c0.y * u.x + c1.y * u.y + c2.y * u.z,
            z: c0.z * u.x + c1.z * u.y + c2.z * u.z,
        }
    }
    /// The legs' matrices, the first `T::LEGS`.
    #[inline(always)]
    pub fn legs(&self) -> [Matrix3<f64>; 3] {
        let cols = [self.c[0].legs(), self.c[1].legs(), self.c[2].legs()];
        std::array::from_fn(|i| Matrix3::from_columns(&[cols[0][i], cols[1][i], cols[2][i]]))
    }
}

impl<S> M3<S> {
    #[inline(always)]
    pub fn to<T>(&self) -> M3<T>
    where
        S: Cast<T>,
    {
        M3 { c: [self.c[0].to(), self.c[1].to(), self.c[2].to()] }
    }
}

/// A spatial motion per leg (see [`crate::spatial::Motion`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct LMotion<T> {
    pub w: V3<T>,
    pub v: V3<T>,
}

/// A spatial force per leg (see [`crate::spatial::Force`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct LForce<T> {
    pub n: V3<T>,
    pub f: V3<T>,
}

impl<T: Legs> LMotion<T> {
    /// The same motion for every leg.
    #[inline(always)]
    pub fn splat(m: &crate::spatial::Motion) -> Self {
        LMotion { w: V3::splat(&m.w), v: V3::splat(&m.v) }
    }
    /// The legs' motions, the first `T::LEGS`.
    #[inline(always)]
    pub fn legs(&self) -> [crate::spatial::Motion; 3] {
        let (w, v) = (self.w.legs(), self.v.legs());
        std::array::from_fn(|i| crate::spatial::Motion { w: w[i], v: v[i] })
    }
    /// Force cross product m x* f.
    #[inline(always)]
    pub fn cross_force(&self, f: &LForce<T>) -> LForce<T> {
        LForce { n: self.w.cross(&f.n) + self.v.cross(&f.f), f: self.w.cross(&f.f) }
    }
}

impl<T: Legs> Add for LForce<T> {
    type Output = LForce<T>;
    #[inline(always)]
    fn add(self, o: LForce<T>) -> LForce<T> {
        LForce { n: self.n + o.n, f: self.f + o.f }
    }
}

/// A rigid-body inertia per leg (mass, first moment, the full 3x3 about the origin: composites
/// are symmetric only to round-off, and [`RigidInertia`] keeps all nine entries).
#[derive(Debug, Clone, Copy, Default)]
pub struct LInertia<T> {
    pub mass: T,
    pub h: V3<T>,
    pub i: M3<T>,
}

impl<T: Legs> LInertia<T> {
    /// Leg k's inertia is `f(k)`.
    pub fn gather(f: impl Fn(usize) -> RigidInertia) -> Self {
        let r = per_leg::<T, RigidInertia>(f);
        let col = |c: usize| V3::gather(|k| r[k].i_origin.column(c).into());
        LInertia { mass: T::gather(|k| r[k].mass), h: V3::gather(|k| r[k].h), i: M3 { c: [col(0), col(1), col(2)] } }
    }
    #[inline(always)]
    pub fn apply(&self, m: &LMotion<T>) -> LForce<T> {
        LForce { n: self.i.mul(&m.w) + self.h.cross(&m.v), f: m.v.scale(self.mass) - self.h.cross(&m.w) }
    }
    #[inline(always)]
    pub fn add(&self, o: &Self) -> Self {
        let c = |k: usize| self.i.c[k] + o.i.c[k];
        LInertia { mass: self.mass + o.mass, h: self.h + o.h, i: M3 { c: [c(0), c(1), c(2)] } }
    }
    /// The legs' inertias, the first `T::LEGS`.
    #[inline(always)]
    pub fn legs(&self) -> [RigidInertia; 3] {
        let (m, h, i) = (self.mass.lanes(), self.h.legs(), self.i.legs());
        std::array::from_fn(|k| RigidInertia { mass: m[k], h: h[k], i_origin: i[k] })
    }
}

impl<S> LInertia<S> {
    #[inline(always)]
    pub fn to<T>(&self) -> LInertia<T>
    where
        S: Cast<T>,
    {
        LInertia { mass: self.mass.to(), h: self.h.to(), i: self.i.to() }
    }
}

/// A joint frame in its parent per leg, as the DH chain builds it: translation `pos`, the
/// parent's DH twist Rx(alpha), then the joint's rotation Rz(theta), so R = Rx(alpha) Rz(theta)
/// (the general form is [`crate::spatial::Placement`]). Kept as the two planar rotations'
/// cosines and sines: applying R or R^T is then 12 flops instead of the 15 of a 3x3 product and
/// the 18 of building it, and the inertia transform rotates a symmetric matrix in two planes
/// instead of two full products (the sweep does all this 9 to 27 times). It is the only joint
/// transform: `LJoint<f64>` is the one-leg instance.
#[derive(Debug, Clone, Copy, Default)]
pub struct LJoint<T> {
    pub ca: T,
    pub sa: T,
    /// No leg of the robot has a twist at this joint: the x rotation is skipped (its products
    /// with 1 and 0 give back their inputs, up to the sign of a zero), in every instance alike.
    pub plain: bool,
    pub c: T,
    pub s: T,
    pub pos: V3<T>,
}

impl<T: Legs> LJoint<T> {
    /// R^T u = Rz^T (Rx^T u).
    #[inline(always)]
    pub fn rot_t(&self, u: &V3<T>) -> V3<T> {
        let (y, z) =
            if self.plain { (u.y, u.z) } else { (self.ca * u.y + self.sa * u.z, self.ca * u.z - self.sa * u.y) };
        V3 { x: self.c * u.x + self.s * y, y: self.c * y - self.s * u.x, z }
    }
    /// R u = Rx (Rz u).
    #[inline(always)]
    pub fn rot(&self, u: &V3<T>) -> V3<T> {
        let x = self.c * u.x - self.s * u.y;
        let y = self.s * u.x + self.c * u.y;
        if self.plain {
            return V3 { x, y, z: u.z };
        }
        V3 { x, y: self.ca * y - self.sa * u.z, z: self.sa * y + self.ca * u.z }
    }
    /// Parent motion expressed in the child frame.
    #[inline(always)]
    pub fn motion_to_child(&self, m: &LMotion<T>) -> LMotion<T> {
        LMotion { w: self.rot_t(&m.w), v: self.rot_t(&(m.v + m.w.cross(&self.pos))) }
    }
    /// Child force expressed in the parent frame (moment about the parent origin).
    #[inline(always)]
    pub fn force_to_parent(&self, f: &LForce<T>) -> LForce<T> {
        let ff = self.rot(&f.f);
        LForce { n: self.rot(&f.n) + self.pos.cross(&ff), f: ff }
    }
    /// M R by columns: a world rotation carried down the chain.
    #[inline(always)]
    pub fn right_of(&self, m: &M3<T>) -> M3<T> {
        let [c0, c1, c2] = m.c;
        let (d1, d2) = if self.plain {
            (c1, c2)
        } else {
            (c1.scale(self.ca) + c2.scale(self.sa), c2.scale(self.ca) - c1.scale(self.sa))
        };
        M3 { c: [c0.scale(self.c) + d1.scale(self.s), d1.scale(self.c) - c0.scale(self.s), d2] }
    }
    /// A child-frame inertia seen from the parent: as [`RigidInertia::to_parent`], with
    /// R I R^T as a rotation about z by theta, then about x by alpha, of the symmetric I (the
    /// upper triangle, mirrored). An untwisted x rotation is skipped: its formulas with cos = 1,
    /// sin = 0 give back their inputs exactly, so a lane without twist among twisted ones comes
    /// out the same.
    #[inline(always)]
    pub fn inertia_to_parent(&self, ri: &LInertia<T>) -> LInertia<T> {
        let i = &ri.i;
        let (xx, xy, xz, yy, yz, zz) = (i.c[0].x, i.c[1].x, i.c[2].x, i.c[1].y, i.c[2].y, i.c[2].z);
        let planar = |c: T, s: T, aa: T, ab: T, bb: T| {
            // The (a, b) block of R I R^T for a rotation by (c, s) in the a-b plane.
            let (cc, ss, cs) = (c * c, s * s, c * s);
            let t = T::splat(2.0) * cs * ab;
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
        // + (p.h' + p.h_p) I - h' p^T - p h_p^T, symmetric (h_p = m p + h').
        let d = (p.x * hr.x + p.y * hr.y + p.z * hr.z) + (p.x * hp.x + p.y * hp.y + p.z * hp.z);
        let (hr, hp) = ([hr.x, hr.y, hr.z], [hp.x, hp.y, hp.z]);
        let pp = [p.x, p.y, p.z];
        let e = |a: usize, b: usize| hr[a] * pp[b] + pp[a] * hp[b];
        let col = |x: T, y: T, z: T| V3 { x, y, z };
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::{Force, Motion, Placement};

    /// The one-leg joint transform against the general placement it stands for, twisted and
    /// untwisted (the skipped x rotation).
    #[test]
    fn joint_transform_matches_its_placement() {
        let i_com = Matrix3::new(0.02, 0.001, -0.002, 0.001, 0.03, 0.0015, -0.002, 0.0015, 0.025);
        let body = RigidInertia::from_com(1.7, Vector3::new(0.03, -0.05, 0.11), i_com);
        let pos = Vector3::new(-0.2, 0.15, 0.07);
        let (s, c) = (-0.7f64).sin_cos();
        for alpha in [1.2, 0.0] {
            let (sa, ca) = f64::sin_cos(alpha);
            let jt = LJoint::<f64> { ca, sa, plain: alpha == 0.0, c, s, pos: V3::splat(&pos) };
            let rot = crate::orientation::rot_x(alpha)
                * nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), -0.7).into_inner();
            let x = Placement { rot, pos };
            let own_rot = jt.right_of(&M3::splat(&Matrix3::identity())).legs()[0];
            assert!((own_rot - rot).norm() < 1e-15, "alpha {alpha}");
            let a = jt.inertia_to_parent(&LInertia::gather(|_| body)).legs()[0];
            let b = body.to_parent(&x);
            assert!((a.h - b.h).norm() < 1e-15 && (a.i_origin - b.i_origin).norm() < 1e-15, "{a:?} vs {b:?}");
            let m = Motion { w: Vector3::new(0.3, -1.1, 0.4), v: Vector3::new(-0.5, 0.2, 0.9) };
            let (u, w) = (jt.motion_to_child(&LMotion::splat(&m)).legs()[0], x.motion_to_child(&m));
            assert!((u.w - w.w).norm() < 1e-15 && (u.v - w.v).norm() < 1e-15, "alpha {alpha}");
            let f = Force { n: m.w, f: m.v };
            let u = jt.force_to_parent(&LForce { n: V3::splat(&f.n), f: V3::splat(&f.f) });
            let w = x.force_to_parent(&f);
            assert!((u.n.legs()[0] - w.n).norm() < 1e-15 && (u.f.legs()[0] - w.f).norm() < 1e-15, "alpha {alpha}");
            let base = nalgebra::Rotation3::from_euler_angles(0.1, 0.2, 0.3).into_inner();
            assert!((jt.right_of(&M3::splat(&base)).legs()[0] - base * rot).norm() < 1e-15, "alpha {alpha}");
        }
    }
}
