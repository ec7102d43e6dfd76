//! The rim contact point's height acceleration, for the sliding branch: apart from the sweep,
//! which is at its length limit.

use crate::model::LegModel;
use crate::spatial::Motion;
use nalgebra::Vector3;

/// Second derivative of the height of the lowest rim point h = c_z - r sqrt(1 - a_z^2) (c the
/// wheel centre, a its unit axis, world z), from link 3's twist (w, v) and true spatial
/// acceleration `acc` in its own axes, and the world vertical `up` in those axes:
///   h'' = c''_z + r ((a_z'^2 + a_z a_z'') / s + a_z^2 a_z'^2 / s^3),  s = sqrt(1 - a_z^2),
/// with a' = w x a and a'' = w' x a + w x (w x a) (the axis is fixed in the link). On a terrain
/// `up` is the contact's normal: exact on a plane (a slope, a terrain's straight pieces), where
/// the height is n . c - r sqrt(1 - (n . a)^2) less a constant; over a rounded edge the arc's
/// curvature is left out (the sliding hold's feedback on the height corrects the drift).
pub(super) fn rim_height_acc(leg: &LegModel, radius: f64, twist: &Motion, acc: &Motion, up: &Vector3<f64>) -> f64 {
    let (w, v, rc, ax) = (&twist.w, &twist.v, &leg.wheel_centre, &leg.wheel_axis);
    let centre_acc = acc.v + acc.w.cross(rc) + w.cross(&(v + w.cross(rc)));
    let cz = up.dot(&centre_acc);
    let wa = w.cross(ax);
    let (az, azd, azdd) = (up.dot(ax), up.dot(&wa), up.dot(&(acc.w.cross(ax) + w.cross(&wa))));
    let s2 = 1.0 - az * az;
    // The same threshold as `lowest_rim_point`: a level wheel rests on its centre's projection.
    if radius == 0.0 || s2 < 1e-24 {
        return cz;
    }
    let s = s2.sqrt();
    cz + radius * ((azd * azd + az * azdd) / s + az * az * azd * azd / (s * s2))
}
