//! Where and when a walk is laid down in the world: a walk that starts after a drive starts
//! wherever the drive stopped, heading wherever it turned to, at whatever time it got there.
//! The plan itself stays in its own frame (origin at the start stance's centre, heading +x,
//! time 0 at its start), exactly as the walk from the origin plans it; only what goes in (the
//! measured state) and what comes out (the samples) are moved. A walk from the origin has no
//! placement at all, so its arithmetic (and its bits) are those of before.

use super::{GaitSample, Measured, PointMotion};
use nalgebra::{UnitQuaternion, Vector3};

/// A rigid horizontal move of the walk's frame and a time shift: world = R_z(yaw) local +
/// origin, t_world = t_local + t0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub t0: f64,
    /// The frame's origin in the world (z = 0: heights stay the ground's).
    pub origin: Vector3<f64>,
    pub yaw: f64,
    cos: f64,
    sin: f64,
}

impl Placement {
    pub fn new(t0: f64, x: f64, y: f64, yaw: f64) -> Self {
        let (sin, cos) = crate::math::sin_cos(yaw);
        Placement { t0, origin: Vector3::new(x, y, 0.0), yaw, cos, sin }
    }

    fn rotate(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(self.cos * v.x - self.sin * v.y, self.sin * v.x + self.cos * v.y, v.z)
    }

    fn unrotate(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(self.cos * v.x + self.sin * v.y, -self.sin * v.x + self.cos * v.y, v.z)
    }

    fn point_to_world(&self, p: &PointMotion) -> PointMotion {
        PointMotion { pos: self.rotate(&p.pos) + self.origin, vel: self.rotate(&p.vel), acc: self.rotate(&p.acc) }
    }

    /// A sample of the plan (local) in world axes: points moved, the platform yawed.
    pub(super) fn sample_to_world(&self, s: &GaitSample) -> GaitSample {
        let mut out = *s;
        out.body.origin = self.point_to_world(&s.body.origin);
        out.body.angles.yaw += self.yaw;
        out.feet = s.feet.map(|f| self.point_to_world(&f));
        out
    }

    /// A world point in the walk's frame.
    pub fn point_to_local(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.unrotate(&(p - self.origin))
    }

    /// The measured state in the walk's frame. `rot` is the platform's world orientation: its
    /// tilt is taken from the frame's heading (the walk's small-angle balance reads a tilt
    /// from level and heading +x, which a yaw of the frame must not enter).
    pub(super) fn measured_to_local(&self, m: &Measured, rot: &UnitQuaternion<f64>) -> Measured {
        let heading = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.yaw);
        Measured {
            feet: m.feet.map(|f| self.point_to_local(&f)),
            feet_vel: m.feet_vel.map(|v| self.unrotate(&v)),
            body: self.point_to_local(&m.body),
            body_vel: self.unrotate(&m.body_vel),
            body_omega: self.unrotate(&m.body_omega),
            body_tilt: (heading.inverse() * rot).scaled_axis(),
            body_alpha: self.unrotate(&m.body_alpha),
        }
    }

    /// As numbers, for the FMU state: t0, x, y, yaw.
    pub fn to_f64s(&self) -> [f64; 4] {
        [self.t0, self.origin.x, self.origin.y, self.yaw]
    }

    pub fn from_f64s(v: &[f64]) -> Option<Self> {
        (v.len() == 4 && v.iter().all(|x| x.is_finite())).then(|| Placement::new(v[0], v[1], v[2], v[3]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_goes_to_the_world_and_back() {
        let p = Placement::new(3.0, 0.4, -1.2, 0.7);
        let x = Vector3::new(0.11, -0.23, 0.05);
        let w = p.point_to_world(&PointMotion::rest(x)).pos;
        assert!((p.point_to_local(&w) - x).norm() < 1e-15);
        // The rotation is by +yaw about z: local +x goes to (cos, sin).
        let ex = p.point_to_world(&PointMotion::rest(Vector3::x())).pos - p.origin;
        assert!((ex - Vector3::new(0.7f64.cos(), 0.7f64.sin(), 0.0)).norm() < 1e-15);
    }
}
