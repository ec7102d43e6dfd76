//! The settling's start on a terrain that is not flat: the flat ground's start (the planned
//! pose lowered by the static sinkage, level) leaves feet in the air on a slope or beside a
//! step, where the force residual is flat in their direction and its Newton stalls. So the
//! platform's height, roll and pitch are first solved for the three contacts to sink the
//! static sinkage each, a smooth problem of geometry alone; the force balance then starts
//! from there.

use nalgebra::{Matrix3, Vector3};

/// Newton (finite-difference Jacobian, steps of 1e-7) on the unknowns `x` (height, roll,
/// pitch) for `heights(x) = -sink` at each foot, from `x`; the last iterate if it stalls (the
/// force balance that follows checks its own residual).
pub(super) fn feet_on_surface(
    heights: impl Fn(&Vector3<f64>) -> Vector3<f64>,
    mut x: Vector3<f64>,
    sink: f64,
) -> Vector3<f64> {
    let residual = |x: &Vector3<f64>| heights(x) + Vector3::repeat(sink);
    for _ in 0..30 {
        let r = residual(&x);
        if r.norm() < 1e-13 {
            break;
        }
        let mut jac = Matrix3::zeros();
        for c in 0..3 {
            let mut xp = x;
            xp[c] += 1e-7;
            jac.set_column(c, &((residual(&xp) - r) / 1e-7));
        }
        let Some(dx) = jac.lu().solve(&(-r)) else { break };
        x += dx;
    }
    x
}
