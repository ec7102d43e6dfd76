//! Ground contact: the paper's viscoelastic law (after Villumsen 2010) at the lowest point of
//! each wheel rim.
//!
//!   z > 0:  F = 0
//!   else:   Fx = -c1 xdot,  Fy = -c2 ydot,  Fz = -c1 zdot - k z
//!
//! in world axes, with (xdot, ydot, zdot) the velocity of the material point of the (braked)
//! wheel at the contact point and z its height above the ground. The no-adhesion switch (on
//! by default) clamps Fz >= 0 and leaves the tangential terms as the paper has them.

use crate::params::ContactParams;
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
    let mut fz = -c.c1 * vel.z - c.k * z;
    let mut clamped = false;
    if matches!(mode, Some(ContactMode::Clamped | ContactMode::Sliding))
        || (mode.is_none() && c.no_adhesion && fz < 0.0)
    {
        fz = 0.0;
        clamped = true;
    }
    ContactForce {
        force: Vector3::new(-c.c1 * vel.x, -c.c2 * vel.y, fz),
        height: z,
        active: true,
        clamped,
        sliding: None,
    }
}
