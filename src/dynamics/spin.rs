//! A wheel spinning relative to its link 3 (joint 4): what the spin adds to the sweep of
//! [`super::sweep`], which takes the disc as part of the rigid link 3 (its inertia is in
//! link 3's, so the braked robot is the rigid one to the bit). The disc's centre is on its axle
//! and it is symmetric about it, so its inertia in link 3's frame does not depend on the spin
//! angle and the spin's terms are these few.

use super::bookkeeping::Sums;
use crate::model::LegModel;
use crate::spatial::{Force, Motion};
use nalgebra::{Matrix3, Vector3};

/// What a wheel spinning relative to link 3 (rate `qd`, acceleration `qdd` about the axle s)
/// adds to the force of link 3 with its disc, whose inertia the forward pass took as rigid with
/// the link (`tw` link 3's twist, J_3 axes): the disc's I (s qdd + v x s qd) + v_d x* I v_d
/// less the rigid v x* I v, with v_d = v + s qd. Zero for a braked wheel, which the sweep
/// therefore skips (and keeps the rigid link's bits).
pub(super) fn spin_force(leg: &LegModel, tw: &Motion, qd: f64, qdd: f64) -> Force {
    let (u, rc, disc) = (&leg.wheel_axis, &leg.wheel_centre, &leg.disc);
    let s = Motion { w: *u, v: rc.cross(u) };
    let sqd = Motion { w: s.w * qd, v: s.v * qd };
    let sqdd = Motion { w: s.w * qdd, v: s.v * qdd };
    disc.apply(&(sqdd + tw.cross_motion(&sqd)))
        + tw.cross_force(&disc.apply(&sqd))
        + sqd.cross_force(&disc.apply(&(*tw + sqd)))
}

/// A spinning wheel's share of the bookkeeping beyond the rigid link's, from link 3's angular
/// velocity `w` (J_3 axes) and world rotation `rot`: with v_d = v + s qd and I s = (I_axial u, 0)
/// (the disc's centre on its axle), 1/2 v_d.I v_d gains qd I_axial u.w + 1/2 I_axial qd^2, and
/// the momentum the couple I_axial qd u (world axes). Nothing for a braked wheel.
pub(super) fn spin_bookkeeping(leg: &LegModel, qd: f64, w: &Vector3<f64>, rot: &Matrix3<f64>, book: &mut Sums) {
    if qd != 0.0 {
        let h = leg.disc_axial * qd;
        book.kinetic += h * leg.wheel_axis.dot(w) + 0.5 * h * qd;
        book.ang_mom += rot * (leg.wheel_axis * h);
    }
}
