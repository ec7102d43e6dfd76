//! The law on a terrain that is not flat: the paper's law with the world's vertical replaced by
//! the surface normal at the contact point and its world x, y by the surface's tangent axes
//! (world x and y projected on the tangent plane), or the wheel's axes on that plane. Each
//! function here hands the flat ground to the Ground's own code of before, so that the flat
//! plane keeps its exact operations; on a level plane the general code gives the same forces
//! (tested to 1e-12 on a walk in `tests/terrain.rs`).

use super::{ContactForce, Ground, RimContact, lowest_rim_point};
use nalgebra::{Matrix3, Vector3};

impl Ground {
    /// Where a wheel of radius r with centre `c` and unit axle `axis` (world) meets the ground:
    /// on flat ground its lowest rim point, the vertical, and its height above the plane.
    pub fn rim_contact(&self, c: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> RimContact {
        if self.is_flat() {
            let point = lowest_rim_point(c, axis, r);
            return RimContact { point, normal: Vector3::z(), height: point.z - self.law.ground_height };
        }
        self.terrain.rim_contact(c, axis, r)
    }

    /// The law of [`Ground::force_at`] on a terrain for a foot that presses or is held on a
    /// branch below the surface: `held_clamped` a foot held on the clamped or sliding branch,
    /// `natural` one on its own branch (which the no-adhesion clamp may then take).
    pub(super) fn force_on_surface(
        &self,
        free: bool,
        rim: &RimContact,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        held_clamped: bool,
        natural: bool,
    ) -> ContactForce {
        let c = &self.law;
        let (z, n) = (rim.height, rim.normal);
        let mut fz = self.unclamped_normal(z, vel.dot(&n));
        let mut clamped = false;
        if held_clamped || (natural && c.no_adhesion && fz < 0.0) {
            fz = 0.0;
            clamped = true;
        }
        let (t1, t2, c_long) = self.axes_of(free, &n, axle);
        let mut ft = [-c_long * vel.dot(&t1), -c.c2 * vel.dot(&t2)];
        if self.bounded() {
            let (t, bound) = (ft[0].hypot(ft[1]), c.mu * fz.max(0.0));
            if t > bound {
                let s = bound / t;
                ft = [ft[0] * s, ft[1] * s];
            }
        }
        let force = t1 * ft[0] + t2 * ft[1] + n * fz;
        ContactForce { force, height: z, active: true, clamped, sliding: None }
    }

    /// The tangent axes on the surface with normal `n` and the damping along the first: a
    /// freely rolling wheel's (`free`) law is in its own axes on the plane, with none along its
    /// rolling direction (see [`Ground::free_rolling`]); any other foot's the law's
    /// ([`Ground::surface_axes`]) with c1.
    fn axes_of(&self, free: bool, n: &Vector3<f64>, axle: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, f64) {
        if free {
            let lat = axle - n * n.dot(axle);
            let m = hypot3(&lat);
            if m >= 1e-12 {
                let lat = lat / m;
                return (lat.cross(n), lat, 0.0);
            }
        }
        let (t1, t2) = self.surface_axes(n, axle);
        (t1, t2, self.law.c1)
    }

    /// The tangent axes of the law on the surface with unit normal `n` for a wheel with the
    /// (world, unit) axle `axle`. The paper's world axes: world x projected on the tangent
    /// plane, and n x that (world y when n = z); where the plane is nearly normal to x (a
    /// wall facing x), world y projected, and that x n. The wheel's axes: the rolling
    /// direction lat x n (the axle x up on flat ground) and the lateral lat, the axle
    /// projected on the plane; a wheel whose axle is along n keeps the world's.
    pub fn surface_axes(&self, n: &Vector3<f64>, axle: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let project = |v: Vector3<f64>| v - n * n.dot(&v);
        if self.law.tangent_axes == crate::params::TangentAxes::Wheel {
            let lat = project(*axle);
            let m = hypot3(&lat);
            if m >= 1e-12 {
                let lat = lat / m;
                return (lat.cross(n), lat);
            }
        }
        let x = project(Vector3::x());
        let m = x.norm();
        if m >= 1e-6 {
            let t1 = x / m;
            (t1, n.cross(&t1))
        } else {
            let y = project(Vector3::y());
            let t2 = y / y.norm();
            (t2.cross(n), t2)
        }
    }

    /// [`Ground::force_jacobian`] on the surface with normal `n` (the same on flat ground):
    /// D = -dF/dv and kz = -dF/dh in world axes, h the height along n, from the law's
    /// Jacobian in the axes (t1, t2, n) turned to the world's (the axes' own turning with the
    /// contact point is left out, as a W-method allows).
    pub fn force_jacobian_at(
        &self,
        f: &ContactForce,
        n: &Vector3<f64>,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        share: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        self.surface_jacobian(false, f, n, vel, axle, share)
    }

    /// [`Ground::force_jacobian_at`] of foot `i` (0-based), which may roll freely.
    pub fn foot_force_jacobian(
        &self,
        i: usize,
        f: &ContactForce,
        n: &Vector3<f64>,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        share: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        self.surface_jacobian(self.free_rolling[i], f, n, vel, axle, share)
    }

    fn surface_jacobian(
        &self,
        free: bool,
        f: &ContactForce,
        n: &Vector3<f64>,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        share: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        if self.is_flat() {
            return self.flat_jacobian(free, f, vel, axle, share);
        }
        let (t1, t2, c_long) = self.axes_of(free, n, axle);
        let r = Matrix3::from_columns(&[t1, t2, *n]);
        let mut local = *f;
        local.force = r.transpose() * f.force;
        let (d, kz) = self.force_jacobian_in(&local, &(r.transpose() * vel), share, c_long);
        (r * d * r.transpose(), r * kz)
    }

    /// [`Ground::rolling_resistance`] on the surface with normal `n` under the normal force
    /// `fn_` (the same on flat ground, with fn_ the force's z): along the rolling direction
    /// lat x n, lat the axle projected on the tangent plane.
    pub fn rolling_resistance_at(
        &self,
        n: &Vector3<f64>,
        axle: &Vector3<f64>,
        hub_vel: &Vector3<f64>,
        fn_: f64,
    ) -> Vector3<f64> {
        if self.is_flat() {
            return self.rolling_resistance(axle, hub_vel, fn_);
        }
        let crr = self.law.rolling_resistance;
        let lat = axle - n * n.dot(axle);
        let m = hypot3(&lat);
        if crr == 0.0 || fn_ <= 0.0 || m < 1e-12 {
            return Vector3::zeros();
        }
        let e = (lat / m).cross(n);
        let v = hub_vel.dot(&e);
        e * (-crr * fn_ * v / (v * v + super::ROLLING_EPS * super::ROLLING_EPS).sqrt())
    }
}

/// |v| by `hypot` (as the flat ground's wheel axes take the axle's horizontal length), so that
/// a level surface gives the flat ground's axes to the bit.
fn hypot3(v: &Vector3<f64>) -> f64 {
    crate::math::hypot(crate::math::hypot(v.x, v.y), v.z)
}
