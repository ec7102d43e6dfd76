//! The walk on soft ground: the plan puts each foot where the ground's law has it under the
//! load the plan asks of it, so that the real robot, whose platform is free, follows the plan
//! instead of being pushed around by it. The body height stays measured from the undeformed
//! surface (the platform origin `gait.body_height` above it); the legs reach down into the
//! sinkage.
//!
//! Without it, the plan starts with its feet on the undeformed surface while the settled
//! robot stands in its sinkage, m g / (3 k) (16.7 mm at k = 1e3 N/m), and the first replan
//! that re-anchors the feet where they really are lengthens the stance legs by that much
//! within its blend: at k = 1e3 N/m the platform rose 17 mm in 80 ms, tilted 5 deg and the
//! rear leg ran out of reach at 1.28 s. A landed foot was then held near the surface while
//! its share of the load needed it sunk, which tipped the robot onto it.
//!
//! What it changes, scaled with the three-foot static sinkage d3 through [`adaptation`]:
//! - the initial plan's feet stand d3 below the surface (the settled robot's sinkage; the
//!   footholds stay on the surface, where the rim touches down);
//! - a stance foot's planned sinking follows the law from its measured sinkage (not from the
//!   equilibrium under its first planned load), so a landed foot sinks in to take its load
//!   and a foot that is unloaded before liftoff climbs out of its sinkage, each on the law's
//!   own time scale c1 / k.
//!
//! On stiff ground (d3 below [`ADAPT_FROM`], the default ground's 0.167 mm included) the
//! adaptation is exactly zero and the plan keeps its code and bits of before; it is full from
//! [`ADAPT_FULL`] on, blended C2 between.

use super::paths::smooth_step;
use crate::params::Params;
use nalgebra::Vector3;

/// Three-foot static sinkage below which the plan does not adapt to it, m.
pub const ADAPT_FROM: f64 = 0.5e-3;
/// Three-foot static sinkage from which the plan adapts to it fully, m.
pub const ADAPT_FULL: f64 = 1e-3;

/// Each foot's static sinkage with the robot's weight on three feet, m: m g / (3 k) for the
/// paper's laws, (m g / (3 k))^(1/n) for Hunt–Crossley. Zero without gravity or stiffness.
pub fn three_foot_sinkage(p: &Params) -> f64 {
    if p.gravity <= 0.0 || p.contact.k <= 0.0 {
        return 0.0;
    }
    p.contact.static_sinkage(p.total_mass() * p.gravity / 3.0)
}

/// How much the plan adapts to the sinkage, 0..1: exactly 0 below [`ADAPT_FROM`].
pub fn adaptation(p: &Params) -> f64 {
    let d = three_foot_sinkage(p);
    if d <= ADAPT_FROM { 0.0 } else { smooth_step((d - ADAPT_FROM) / (ADAPT_FULL - ADAPT_FROM)).0 }
}

/// The initial stance's contact points (on the undeformed surface) lowered into the sinkage the
/// settled robot stands in; the same points where the plan does not adapt.
pub fn sunk_stance(p: &Params, feet: [Vector3<f64>; 3]) -> [Vector3<f64>; 3] {
    let s = adaptation(p);
    if s == 0.0 {
        return feet;
    }
    let d = s * three_foot_sinkage(p);
    feet.map(|f| Vector3::new(f.x, f.y, f.z - d))
}
