//! Where a wheel's rim meets a height map ([`crate::height_map`]): the surface z = base +
//! f(x, y), f the map's C1 bicubic interpolation.
//!
//! The profile terrains measure the exact distance to a surface of lines and arcs; for a map
//! the exact distance is a nonlinear search of its own at every rim point, so the depth is
//! measured vertically instead, and turned to the normal:
//!
//! - the contact point is the rim point q(theta) of least vertical gap phi = q.z - base -
//!   f(q.x, q.y) (the deepest vertically), found by Newton on theta with phi's analytic first
//!   and second derivatives along the rim (f's gradient and Hessian), bisecting its bracket
//!   when a step leaves it, and restarted from any of [`super::RIM_SAMPLES`] rim points deeper
//!   than its minimum, as on the profiles;
//! - the height is phi n_z, n the unit normal (-f_x, -f_y, 1) / |.| at (q.x, q.y).
//!
//! On a plane both are exact (phi n_z is the distance to the plane, and the rim point of least
//! vertical gap is the one of least distance), which is why a map sampled from a slope gives
//! the slope's contact. On a curved map the height differs from the distance to the surface by
//! about kappa (phi sin(a))^2 / 2 (kappa the curvature, a the slope there), second order in the
//! penetration: 1e-9 m at 3 mm of penetration into a bump of 5 cm radius on a 20 degree flank
//! (`tests/terrain_map.rs` bounds it). The height's gradient is n + phi grad(n_z), so the
//! normal the law acts along is the height's gradient up to the same order, which is what the
//! integrator's contact Jacobian (built on the normal) assumes.

use super::RimContact;
use super::rim::{AngleBracket, Rim};
use crate::height_map::{HeightMap, Sample};
use nalgebra::Vector3;

/// The vertical gap of `q` above the map and the map's sample under it.
fn gap(map: &HeightMap, base: f64, q: &Vector3<f64>) -> (f64, Sample) {
    let s = map.sample(q.x, q.y);
    (q.z - base - s.z, s)
}

/// The unit outward normal of the sampled surface.
fn normal(s: &Sample) -> Vector3<f64> {
    let n = Vector3::new(-s.zx, -s.zy, 1.0);
    n / n.norm()
}

fn contact(q: Vector3<f64>, phi: f64, s: &Sample) -> RimContact {
    let n = normal(s);
    RimContact { point: q, normal: n, height: phi * n.z }
}

/// The contact of a wheel of radius r, centre `c` and unit axle `axis` with the map at `base`.
pub(super) fn rim_contact(map: &HeightMap, base: f64, c: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> RimContact {
    let (phi_c, at_centre) = gap(map, base, c);
    let n0 = normal(&at_centre);
    let down = n0 - axis * axis.dot(&n0);
    let m = down.norm();
    if r == 0.0 || m < 1e-12 {
        return contact(*c, phi_c, &at_centre);
    }
    let e1 = -down / m;
    let rim = Rim { c, r, e1, e2: axis.cross(&e1) };
    // The start as the plane's closed form writes it (`lowest_rim_point_along`), not as the rim
    // at angle 0 (c + e1 r rounds otherwise): on a plane, where Newton stops at once, the map
    // then gives the plane's bits (a level map walks as the flat ground to 1e-12).
    let start = c - down * (r / m);
    let mut best = newton(map, base, &rim, 0.0, Some(start));
    for j in 1..super::RIM_SAMPLES {
        let theta = j as f64 * (std::f64::consts::TAU / super::RIM_SAMPLES as f64);
        let (phi, _) = gap(map, base, &rim.at(theta).0);
        if phi < best.0 {
            let other = newton(map, base, &rim, theta, None);
            if other.0 < best.0 {
                best = other;
            }
        }
    }
    let (phi, q, s) = best;
    contact(q, phi, &s)
}

/// Newton on the rim angle from `theta` (where the rim point is `first` when given) to the
/// nearest minimum of the vertical gap along the rim: the gap, the rim point and the map's
/// sample there.
fn newton(
    map: &HeightMap,
    base: f64,
    rim: &Rim<'_>,
    mut theta: f64,
    first: Option<Vector3<f64>>,
) -> (f64, Vector3<f64>, Sample) {
    let start = theta;
    let at_angle = |theta: f64| {
        let (q, dq) = rim.at(theta);
        (if theta == start { first.unwrap_or(q) } else { q }, dq)
    };
    let (q, _) = at_angle(theta);
    let (phi, s) = gap(map, base, &q);
    let mut at = (phi, q, s);
    let mut deepest = at;
    let mut bracket = AngleBracket::default();
    for _ in 0..super::NEWTON_MAX {
        let (q, dq) = at_angle(theta);
        let (phi, s) = gap(map, base, &q);
        at = (phi, q, s);
        if phi < deepest.0 {
            deepest = at;
        }
        // phi' = grad(phi) . q', phi'' = q'^T H q' + grad(phi) . q'' with q'' = c - q.
        let grad = Vector3::new(-s.zx, -s.zy, 1.0);
        let g1 = grad.dot(&dq);
        let hess = -(s.zxx * dq.x * dq.x + 2.0 * s.zxy * dq.x * dq.y + s.zyy * dq.y * dq.y);
        let g2 = hess + grad.dot(&(rim.c - q));
        let step = bracket.step(theta, g1, g2);
        if step.abs() < super::THETA_TOL {
            break;
        }
        theta += step;
    }
    if deepest.0 < at.0 - 1e-12 { deepest } else { at }
}
