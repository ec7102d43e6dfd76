//! Ground contact at the lowest point of each wheel rim: the paper's viscoelastic law (after
//! Villumsen 2010) and two laws to compare it with (`contact.law`).
//!
//!   z > 0:  F = 0
//!   paper:          Ft = -C v_t (C = diag(c1, c2)),  Fz = -c1 zdot - k z
//!   paper_coulomb:  Fz as the paper's, Ft the paper's scaled back to |Ft| <= mu Fz
//!   hunt_crossley:  Fz = k delta^n (1 + 3/2 alpha delta_dot), delta = -z;  Ft as paper_coulomb
//!
//! in world axes, with (xdot, ydot, zdot) the velocity of the material point of the (braked)
//! wheel at the contact point and z its height above the ground. The no-adhesion switch (on
//! by default) clamps Fz >= 0; the paper's law leaves the tangential terms as the paper has them
//! (so the ground drags a wheel it no longer carries), the bounded laws' vanish with Fz.
//!
//! Why the bound is a scaling of the viscous force and not a smoothed one (mu Fz v/sqrt(v^2 +
//! eps^2), say): below the bound it is the paper's force to the bit, so with mu large enough to
//! never bind `paper_coulomb` is `paper` exactly, and at the bound it is continuous in the state
//! (a kink, not a jump: the integrator steps over it without locating it).

use crate::params::{ContactLaw, ContactParams};
use nalgebra::Matrix3;
use nalgebra::Vector3;

/// Lowest point of a wheel of radius r with centre `c` and unit axis `axis` (world): the rim
/// point whose in-plane direction points most downward. For a vertical axis every rim point is
/// equally low and the centre's projection is returned.
pub fn lowest_rim_point(c: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> Vector3<f64> {
    let down_in_plane = Vector3::z() - axis * axis.z;
    let n = down_in_plane.norm();
    if r == 0.0 || n < 1e-12 { *c } else { c - down_in_plane * (r / n) }
}

/// Result of the law at one foot.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    pub force: Vector3<f64>,
    /// Height above the ground (negative = penetration), m.
    pub height: f64,
    pub active: bool,
    /// The no-adhesion clamp removed a pulling normal force.
    pub clamped: bool,
    /// On the sliding branch: the share lambda of the tangential law that holds the rim point
    /// on the ground (see [`ContactMode::Sliding`]).
    pub sliding: Option<f64>,
}

/// The branch of the law a foot is on. The integrator may hold a foot on the branch it started
/// a step on (the law's smooth extension past its switching surface) and locate the switch
/// instead of stepping across the jump.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactMode {
    /// Above the ground: no force.
    #[default]
    Free,
    /// The full law.
    Pressing,
    /// Below the ground with the normal force clamped to zero (no adhesion).
    Clamped,
    /// Resting on the ground (height and its rate zero): Filippov's solution of the law on its
    /// switching surface z = 0. Above it the wheel feels nothing, below it the full tangential
    /// damping; where the first lets the rim point fall and the second lifts it, the motion
    /// stays on z = 0 under the convex combination lambda F_t, lambda in [0, 1] chosen so that
    /// the point's vertical acceleration vanishes. The normal force is zero there (the law's
    /// -c1 zdot - k z at z = zdot = 0). Integrating either side instead chatters: the wheel
    /// bounces at femtometre heights, thousands of steps per landing or liftoff.
    /// [`ground_force_in`] gives the full tangential force (lambda = 1); the dynamics scales it.
    Sliding,
}

impl ContactForce {
    pub fn mode(&self) -> ContactMode {
        if self.sliding.is_some() {
            return ContactMode::Sliding;
        }
        match (self.active, self.clamped) {
            (false, _) => ContactMode::Free,
            (true, false) => ContactMode::Pressing,
            (true, true) => ContactMode::Clamped,
        }
    }
}

pub fn ground_force(c: &ContactParams, point: &Vector3<f64>, vel: &Vector3<f64>) -> ContactForce {
    ground_force_in(c, point, vel, None)
}

/// The law on its own branch (`mode = None`) or held on a given one.
pub fn ground_force_in(
    c: &ContactParams,
    point: &Vector3<f64>,
    vel: &Vector3<f64>,
    mode: Option<ContactMode>,
) -> ContactForce {
    let z = point.z - c.ground_height;
    if mode == Some(ContactMode::Free) || (mode.is_none() && z > 0.0) {
        return ContactForce { height: z, ..Default::default() };
    }
    let mut fz = unclamped_normal(c, z, vel.z);
    let mut clamped = false;
    if matches!(mode, Some(ContactMode::Clamped | ContactMode::Sliding))
        || (mode.is_none() && c.no_adhesion && fz < 0.0)
    {
        fz = 0.0;
        clamped = true;
    }
    let mut force = Vector3::new(-c.c1 * vel.x, -c.c2 * vel.y, fz);
    if c.law != ContactLaw::Paper {
        let (t, bound) = (force.x.hypot(force.y), c.mu * fz.max(0.0));
        if t > bound {
            let s = bound / t;
            force.x *= s;
            force.y *= s;
        }
    }
    ContactForce { force, height: z, active: true, clamped, sliding: None }
}

/// The normal force before the no-adhesion clamp, and the clamp's switching function (its
/// zero is where the clamp engages or releases). Hunt–Crossley's extension above the ground
/// (a foot held on the pressing branch over a step that lifts it) is zero: the law is
/// continuous there.
pub fn unclamped_normal(c: &ContactParams, z: f64, zdot: f64) -> f64 {
    match c.law {
        ContactLaw::Paper | ContactLaw::PaperCoulomb => -c.c1 * zdot - c.k * z,
        ContactLaw::HuntCrossley => {
            let delta = (-z).max(0.0);
            c.k * delta.powf(c.exponent) * (1.0 - 1.5 * c.hc_damping * zdot)
        }
    }
}

/// Whether an active foot's unclamped normal force is within `margin` (m) of the clamp's
/// switching surface, measured as a penetration: |Fz| / k for the paper's laws, and for
/// Hunt–Crossley over its stiffness scale k delta^(n-1), which is delta |1 + 3/2 alpha
/// delta_dot| (|Fz| against k alone would call every foot under a few newtons grazing on a
/// stiff Hunt–Crossley ground, k in N/m^1.5, and hand its steps to the lower-order method).
pub fn near_clamp(c: &ContactParams, z: f64, zdot: f64, margin: f64) -> bool {
    let f = unclamped_normal(c, z, zdot).abs();
    match c.law {
        ContactLaw::Paper | ContactLaw::PaperCoulomb => f < c.k * margin,
        ContactLaw::HuntCrossley => {
            let delta = (-z).max(0.0);
            let scale = if c.exponent == 1.0 { c.k } else { c.k * delta.powf(c.exponent - 1.0) };
            f < scale * margin
        }
    }
}

/// Energy stored in the ground under a foot at height z (< 0 pressing): the potential of the
/// law's elastic part, k z^2 / 2 or k delta^(n+1) / (n+1).
pub fn stored_energy(c: &ContactParams, z: f64) -> f64 {
    match c.law {
        ContactLaw::Paper | ContactLaw::PaperCoulomb => 0.5 * c.k * z * z,
        ContactLaw::HuntCrossley => {
            let delta = (-z).max(0.0);
            c.k * delta.powf(c.exponent + 1.0) / (c.exponent + 1.0)
        }
    }
}

/// The static penetration under a vertical load (k delta^n = load), m.
pub fn static_penetration(c: &ContactParams, load: f64) -> f64 {
    if c.k <= 0.0 || load <= 0.0 {
        return 0.0;
    }
    match c.law {
        ContactLaw::Paper | ContactLaw::PaperCoulomb => load / c.k,
        ContactLaw::HuntCrossley => (load / c.k).powf(1.0 / c.exponent),
    }
}

/// How the force of an active foot responds to the rim point's velocity and height, for the
/// integrator's Jacobian: D = -dF/dv (world, 3x3) and kz = -dF/dz. The paper's law gives
/// D = diag(c1, c2, c1) and kz = (0, 0, k), the clamp removing the z terms; the bound, where it
/// binds, makes Ft = -mu Fz u with u = C v_t / |C v_t|, whose derivative is the bound times the
/// projection off u (d u / dv_t = (I - u u^T) C / |C v_t|) plus mu u times Fz's own.
/// `share` scales the tangential damping (a sliding foot's lambda).
pub fn force_jacobian(
    c: &ContactParams,
    f: &ContactForce,
    vel: &Vector3<f64>,
    share: f64,
) -> (Matrix3<f64>, Vector3<f64>) {
    let zscale = if f.clamped { 0.0 } else { 1.0 };
    let (dzz, kzz) = match c.law {
        ContactLaw::Paper | ContactLaw::PaperCoulomb => (c.c1 * zscale, c.k * zscale),
        ContactLaw::HuntCrossley => {
            let delta = (-f.height).max(0.0);
            let n = c.exponent;
            let dn = delta.powf(n);
            let dn1 = if n == 1.0 { 1.0 } else { delta.powf(n - 1.0) };
            (zscale * 1.5 * c.hc_damping * c.k * dn, zscale * n * c.k * dn1 * (1.0 - 1.5 * c.hc_damping * vel.z))
        }
    };
    let mut d = Matrix3::zeros();
    let mut kz = Vector3::zeros();
    d[(0, 0)] = c.c1 * share;
    d[(1, 1)] = c.c2 * share;
    d[(2, 2)] = dzz;
    kz[2] = kzz;
    if c.law != ContactLaw::Paper {
        let (cx, cy) = (c.c1 * vel.x, c.c2 * vel.y);
        let t = cx.hypot(cy);
        let fz = f.force.z.max(0.0);
        let bound = c.mu * fz;
        if t > bound {
            // Bound binding: Ft = -bound u.
            let (ux, uy) = (cx / t, cy / t);
            let p = [[1.0 - ux * ux, -ux * uy], [-uy * ux, 1.0 - uy * uy]];
            let s = bound / t;
            d[(0, 0)] = s * p[0][0] * c.c1;
            d[(0, 1)] = s * p[0][1] * c.c2;
            d[(1, 0)] = s * p[1][0] * c.c1;
            d[(1, 1)] = s * p[1][1] * c.c2;
            if fz > 0.0 {
                // dFt/dvz = -mu u dFz/dvz = mu u dzz, so D_tz = -mu u dzz; likewise for z.
                d[(0, 2)] = -c.mu * ux * dzz;
                d[(1, 2)] = -c.mu * uy * dzz;
                kz[0] = -c.mu * ux * kzz;
                kz[1] = -c.mu * uy * kzz;
            }
        }
    }
    (d, kz)
}
