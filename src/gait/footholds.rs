//! The walk's footholds against a ditch, checked before the walk starts. Separate because it
//! needs the parameters only (the schedule's home stance and step), like the schedule's own
//! checks, and is the one place that knows what the walk cannot do over a ditch yet.
//!
//! The gait puts each foot down `gait.step_length` ahead of its last foothold, whatever the
//! ground; it does not yet choose footholds around a ditch, lengthen the steps that must span
//! it or change the posture (issue 33 item 3). So a walk whose footholds put a wheel's rim over
//! a ditch would step into it and fail later on reach, naming no terrain parameter: it is
//! refused here instead, naming the ditch's width, the foothold and the step a crossing needs.
//! What this does not bound: while a foot stands, its braked wheel rolls with the leg's lower
//! link as the body shifts (10-45 mm measured over a cycle), so a foothold just outside the
//! band can still roll over the edge.

use super::schedule::initial_stance;
use crate::error::{Error, Result};
use crate::params::{MOUNT_AZIMUTH, Mode, Params, TerrainKind};

/// The walk's feet over a `terrain.kind = ditch`: every foothold the built-in walk from the
/// origin steps to (each swing's; the home stance is where the robot is put, and standing on a
/// ditch's edge is a case the contact handles, tests/terrain.rs), with its rim's extent along the ditch's
/// direction (the rim lies in the leg's vertical plane, so a side leg's wheel at 60 deg to the
/// walk spans half its diameter along x), must stay off the ditch and its rounded edges.
pub fn check_ditch_footholds(p: &Params) -> Result<()> {
    let t = &p.terrain;
    if t.kind != TerrainKind::Ditch || p.mode != Mode::Walk {
        return Ok(());
    }
    let dir = (crate::math::cos(t.direction), crate::math::sin(t.direction));
    let along = |x: f64, y: f64| x * dir.0 + y * dir.1;
    let (lo, hi) = (t.position - t.edge_radius, t.position + t.width + t.edge_radius);
    let (_, home) = initial_stance(p);
    let advance = along(p.gait.step_length, 0.0);
    for (i, foot) in home.iter().enumerate() {
        // The rim's half extent along the ditch's direction (the leg's plane at its azimuth).
        let half = p.wheel_radius * along(crate::math::cos(MOUNT_AZIMUTH[i]), crate::math::sin(MOUNT_AZIMUTH[i])).abs();
        let s0 = along(foot.x, foot.y);
        // The footholds after swings k = 1 ..= cycles, `advance` apart: only those near the band.
        let last = p.gait.cycles as f64;
        let (k_from, k_to) = if advance.abs() < 1e-12 {
            (1.0, last.min(1.0))
        } else {
            let (a, b) = ((lo - half - s0) / advance, (hi + half - s0) / advance);
            (a.min(b).floor().max(1.0), a.max(b).ceil().min(last))
        };
        let mut k = k_from;
        while k <= k_to {
            let s = s0 + advance * k;
            if s + half > lo && s - half < hi {
                let needed = t.width + 2.0 * (t.edge_radius + half);
                return Err(Error::param(
                    "terrain.width",
                    t.width,
                    format!(
                        "the walk would put leg {}'s wheel over the ditch: its foothold after swing {k} is at {s:.4} m along terrain.direction, its rim \
                         spanning {:.4}..{:.4} m, and the ditch with its rounded edges spans {lo:.4}..{hi:.4} m \
                         (terrain.position = {} m, terrain.edge_radius = {} m). The gait does not yet place its feet around \
                         a ditch: steps of gait.step_length = {} m cannot span it, a crossing needs steps of at least \
                         {needed:.4} m for this leg (the ditch and the rim on both sides), and with the default stance the legs \
                         reach about 0.07-0.10 m; move the ditch (terrain.position) or the footholds (gait.step_length, \
                         gait.stance_radius)",
                        i + 1,
                        s - half,
                        s + half,
                        t.position,
                        t.edge_radius,
                        p.gait.step_length
                    ),
                ));
            }
            k += 1.0;
        }
    }
    Ok(())
}
