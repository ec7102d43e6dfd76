//! The schedule the plan follows: the swing windows, the replan times and kinds in their
//! order, the initial stance and the checks of the schedule that need no model. Separate
//! because it depends on the parameters only, not on any plan or measurement (the FMU's
//! stepping and state restore ask it where the walk stands).

use super::rolling::PUSH_OFF;
use crate::error::{Error, Result};
use crate::params::{MOUNT_AZIMUTH, Params};
use nalgebra::Vector3;

/// One swing of the schedule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwingWindow {
    /// Leg 1..3.
    pub leg: usize,
    /// Planned liftoff and touchdown.
    pub start: f64,
    pub end: f64,
    /// Swings of this leg before this one.
    pub count: u32,
}

/// Kinds of replans, in schedule order: before swing n, `Shift(n)` (its body shift; n = the
/// number of swings: the final return over the feet), `Liftoff(n)`, then `Landing(n, 0)` and
/// `Landing(n, 1)` during it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Replan {
    Shift(usize),
    Liftoff(usize),
    Landing(usize, usize),
}

/// Fractions of the swing at which its landing is corrected.
const LANDING_CHECKS: [f64; 6] = [0.15, 0.3, 0.45, 0.6, 0.75, 0.85];
/// The stance feet are re-anchored this long before liftoff, s.
pub(super) const LIFTOFF_LEAD: f64 = 0.1;
/// Replans per swing in the schedule (shift, liftoff, two landings).
pub(super) const REPLANS_PER_SWING: u64 = 2 + LANDING_CHECKS.len() as u64;

/// The schedule's n-th swing.
pub fn swing_window(p: &Params, n: usize) -> SwingWindow {
    let g = &p.gait;
    let (c, k) = (n / 3, n % 3);
    let start = c as f64 * g.cycle_period + g.swing_start[k];
    let leg = g.leg_order[k];
    SwingWindow { leg, start, end: start + g.swing_duration, count: c as u32 }
}

pub(super) fn swings(p: &Params) -> usize {
    3 * p.gait.cycles as usize
}

/// Replan number k of the schedule (k = 0 is the initial plan).
pub(super) fn replan_kind(k: u64) -> Replan {
    let n = (k / REPLANS_PER_SWING) as usize;
    match k % REPLANS_PER_SWING {
        0 => Replan::Shift(n),
        1 => Replan::Liftoff(n),
        r => Replan::Landing(n, (r - 2) as usize),
    }
}

pub(super) fn replan_time(p: &Params, k: u64) -> Option<f64> {
    let n_swings = swings(p);
    Some(match replan_kind(k) {
        Replan::Shift(0) => 0.0,
        Replan::Shift(n) if n <= n_swings => swing_window(p, n - 1).end + p.gait.load_time,
        Replan::Liftoff(n) if n < n_swings => swing_window(p, n).start - LIFTOFF_LEAD,
        Replan::Landing(n, j) if n < n_swings => {
            let w = swing_window(p, n);
            w.start + LANDING_CHECKS[j] * (w.end - w.start)
        }
        _ => return None,
    })
}

/// The platform origin and contact points at rest in the initial stance.
pub(super) fn initial_stance(p: &Params) -> (Vector3<f64>, [Vector3<f64>; 3]) {
    let g = &p.gait;
    let ground = p.contact.ground_height;
    let feet = std::array::from_fn(|i| {
        Vector3::new(
            g.stance_radius * crate::math::cos(MOUNT_AZIMUTH[i]),
            g.stance_radius * crate::math::sin(MOUNT_AZIMUTH[i]),
            ground,
        )
    });
    (Vector3::new(0.0, 0.0, ground + g.body_height), feet)
}

/// The schedule's checks that need no model: every shift leaves room for the replans in it
/// (the landed leg's load take-up, then the re-anchoring before the next liftoff).
pub fn check_schedule(p: &Params) -> Result<()> {
    let g = &p.gait;
    if g.swing_duration < 2.0 * PUSH_OFF {
        return Err(Error::param(
            "gait.swing_duration",
            g.swing_duration,
            format!("must be at least {} s (the push-off ramp is {PUSH_OFF} s)", 2.0 * PUSH_OFF),
        ));
    }
    let room = LIFTOFF_LEAD + 0.05;
    if g.swing_start[0] < room {
        return Err(Error::param(
            "gait.swing_start[1]",
            g.swing_start[0],
            format!("the first swing must start at least {room} s into the cycle"),
        ));
    }
    for k in 0..3 {
        let prev_end = if k == 0 {
            g.swing_start[2] + g.swing_duration - g.cycle_period
        } else {
            g.swing_start[k - 1] + g.swing_duration
        };
        if (k > 0 || g.cycles > 1) && g.swing_start[k] - (prev_end + g.load_time) < room {
            return Err(Error::param(
                format!("gait.swing_start[{}]", k + 1),
                g.swing_start[k],
                format!(
                    "must leave gait.load_time + {room} s after the swing before it ends (at {prev_end} s in the cycle)"
                ),
            ));
        }
    }
    Ok(())
}
