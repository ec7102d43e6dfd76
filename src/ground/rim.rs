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
