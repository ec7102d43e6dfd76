//! The rim of a wheel as a curve in its angle, which the rim searches of the profile terrains
//! (`terrain.rs`) and of the height map (`map_contact.rs`) both walk: its own module so that
//! neither of them imports the other.

use nalgebra::Vector3;

/// The rim of a wheel: centre, radius and the unit in-plane axes its angle is measured from.
pub(super) struct Rim<'a> {
    pub c: &'a Vector3<f64>,
    pub r: f64,
    pub e1: Vector3<f64>,
    pub e2: Vector3<f64>,
}

impl Rim<'_> {
    /// The rim point at angle theta and its derivative in theta.
    pub fn at(&self, theta: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (s, co) = crate::math::sin_cos(theta);
        (self.c + (self.e1 * co + self.e2 * s) * self.r, (self.e2 * co - self.e1 * s) * self.r)
    }
}

/// The safeguarded Newton iteration both rim searches take on the rim angle: the minimum of the
/// distance is above an angle where its derivative g1 < 0 and below one where g1 > 0, and once
/// both are seen a step out of that bracket is a bisection of it instead (the distance's second
/// derivative jumps where the nearest piece of the surface changes, between a straight piece
/// and an arc or between map cells, and plain Newton can cycle across the change).
#[derive(Debug, Default)]
pub(super) struct AngleBracket {
    below: Option<f64>,
    above: Option<f64>,
}

impl AngleBracket {
    /// The step from theta where the distance's first and second derivatives in theta are g1
    /// and g2: Newton's, clamped to 0.5 rad; a nudge downhill where g2 is not positive; the
    /// bracket's midpoint where Newton would leave the bracket.
    pub fn step(&mut self, theta: f64, g1: f64, g2: f64) -> f64 {
        if g1 < 0.0 {
            self.below = Some(theta);
        } else if g1 > 0.0 {
            self.above = Some(theta);
        }
        let mut step = if g2 > 0.0 { (-g1 / g2).clamp(-0.5, 0.5) } else { -0.1 * g1.signum() };
        if let (Some(b), Some(a)) = (self.below, self.above) {
            let next = theta + step;
            if !(next > b.min(a) && next < b.max(a)) {
                step = 0.5 * (b + a) - theta;
            }
        }
        step
    }
}
