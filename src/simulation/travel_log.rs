//! What the travel outputs need of the run's past: the platform origin's path length (for the
//! cost of transport) and the spin angle of each wheel whose rate has no angle with it: a
//! freely rolling one (the driving mode's rear wheel, whose spin follows the ground), and with
//! drive targets the driven ones (the filter gives the host's rate and its derivatives). Both are time integrals of values
//! at the accepted integrator steps (the trapezoid between them, and from the last one to an
//! output time with the output's own values), fed like the drives' log at the start and the end
//! of every accepted step and never at output points, and part of the FMU state.
//!
//! Why not integrated states: the integrators' state (pose, twist, the two work integrals) is
//! under their error control and in their Jacobian; these two integrals feed nothing back, and
//! the trapezoid on accepted steps is within 1e-6 relative of the exact path on the runs the
//! tests measure (a speed smooth over a step).

use crate::byte_codec::{Reader, put_f64};
use crate::dynamics::FootResult;
use crate::ik::JointMotion;
use crate::state::State;

/// One accepted point: time, the integrands there and the integrals up to it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Sample {
    t: f64,
    speed: f64,
    rates: [f64; 3],
    path: f64,
    angles: [f64; 3],
}

/// The integrands at one instant: the platform origin's horizontal speed and each logged
/// wheel's spin rate (0 for the others).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TravelRates {
    pub speed: f64,
    pub rates: [f64; 3],
}

impl TravelRates {
    /// The rates at the state `s` with the evaluation's feet and joint motion: a freely rolling
    /// wheel's (`free[i]`) from its rolling, a `logged` one's from its prescribed rate.
    pub fn of(
        s: &State,
        feet: &[FootResult; 3],
        legs: &[JointMotion; 3],
        (free, logged): ([bool; 3], [bool; 3]),
        wheel_radius: f64,
    ) -> TravelRates {
        let v = s.base.rot * s.base.twist.v;
        TravelRates {
            speed: crate::math::hypot(v.x, v.y),
            rates: std::array::from_fn(|i| {
                if free[i] {
                    crate::ground::free_rolling_rate(&feet[i].axle, &feet[i].vel, wheel_radius)
                } else if logged[i] {
                    legs[i].wheel.qd
                } else {
                    0.0
                }
            }),
        }
    }
}

/// The integrals at an output time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TravelReadout {
    pub path: f64,
    /// Each logged wheel's spin angle and rate (0 for the others).
    pub angles: [f64; 3],
    pub rates: [f64; 3],
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct TravelLog {
    /// The accepted points from the newest at or before the current time on, oldest first.
    samples: Vec<Sample>,
}

impl TravelLog {
    /// Feeds one accepted point (later than every point so far; one at the same time as the
    /// last is skipped).
    pub fn record(&mut self, t: f64, r: &TravelRates) {
        let next = match self.samples.last() {
            Some(b) if t <= b.t => return,
            Some(b) => {
                let h = 0.5 * (t - b.t);
                Sample {
                    t,
                    speed: r.speed,
                    rates: r.rates,
                    path: b.path + h * (b.speed + r.speed),
                    angles: std::array::from_fn(|i| b.angles[i] + h * (b.rates[i] + r.rates[i])),
                }
            }
            None => Sample { t, speed: r.speed, rates: r.rates, ..Default::default() },
        };
        self.samples.push(next);
    }

    /// The integrals at the output time `t` with the rates `r` there: from the newest sample at
    /// or before `t`, the trapezoid to `t`.
    pub fn at(&self, t: f64, r: &TravelRates) -> TravelReadout {
        let n = self.samples.partition_point(|s| s.t <= t);
        let Some(b) = n.checked_sub(1).map(|k| self.samples[k]) else {
            return TravelReadout { rates: r.rates, ..Default::default() };
        };
        let h = 0.5 * (t - b.t);
        TravelReadout {
            path: b.path + h * (b.speed + r.speed),
            angles: std::array::from_fn(|i| b.angles[i] + h * (b.rates[i] + r.rates[i])),
            rates: r.rates,
        }
    }

    /// Drops the samples that no output can need: those before the newest at or before the
    /// current time `t` (outputs and restarts are at or after it).
    pub fn prune_before(&mut self, t: f64) {
        let n = self.samples.partition_point(|s| s.t <= t);
        if n > 1 {
            self.samples.drain(..n - 1);
        }
    }

    /// Forgets the points after `t` (steps beyond the current time that a failed step or a
    /// retune throws away).
    pub fn forget_after(&mut self, t: f64) {
        while self.samples.last().is_some_and(|s| s.t > t) {
            self.samples.pop();
        }
    }

    /// Appends the log to `p`, in the order [`read`](Self::read) reads it.
    pub fn write(&self, p: &mut Vec<u8>) {
        p.extend_from_slice(&(self.samples.len() as u64).to_le_bytes());
        for s in &self.samples {
            for v in [s.t, s.speed, s.path].iter().chain(&s.rates).chain(&s.angles) {
                put_f64(p, *v);
            }
        }
    }

    /// Reads a log written by [`write`](Self::write); a crafted one (times out of order, values
    /// not finite, a negative path or speed) is refused.
    pub fn read(&mut self, r: &mut Reader) -> Result<(), String> {
        let n = r.u64()?;
        if n > (r.remaining() / (8 * 9)) as u64 {
            return Err(format!("FMU state's travel log claims {n} samples, more than the state holds"));
        }
        self.samples.clear();
        for _ in 0..n {
            let (t, speed, path) = (r.f64()?, r.f64()?, r.f64()?);
            let mut rates = [0.0; 3];
            let mut angles = [0.0; 3];
            for v in rates.iter_mut().chain(angles.iter_mut()) {
                *v = r.f64()?;
            }
            let ordered = self.samples.last().is_none_or(|b| t > b.t);
            let finite = [t, speed, path].iter().chain(&rates).chain(&angles).all(|v| v.is_finite());
            if !(finite && ordered && speed >= 0.0 && path >= 0.0) {
                return Err("refused: the FMU state's travel log is not one a run makes".into());
            }
            self.samples.push(Sample { t, speed, rates, path, angles });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The trapezoid of a speed linear in time is exact: s = v0 t + a t^2 / 2.
    #[test]
    fn a_linear_speed_integrates_exactly_and_forgetting_restores_the_past() {
        let (v0, a) = (0.2, 0.5);
        let rates = |t: f64| TravelRates { speed: v0 + a * t, rates: [3.0 * t, 0.0, 0.0] };
        let mut log = TravelLog::default();
        for k in 0..=10 {
            let t = 0.1 * k as f64;
            log.record(t, &rates(t));
        }
        let t = 0.73;
        let r = log.at(t, &rates(t));
        assert!((r.path - (v0 * t + 0.5 * a * t * t)).abs() < 1e-15);
        assert!((r.angles[0] - 1.5 * t * t).abs() < 1e-15);
        log.forget_after(0.5);
        log.prune_before(0.45);
        assert_eq!(log.samples.len(), 2);
        let r2 = log.at(t, &rates(t));
        // From the sample at 0.5, one trapezoid to 0.73: still exact for a linear speed.
        assert!((r2.path - r.path).abs() < 1e-15);
        let mut bytes = Vec::new();
        log.write(&mut bytes);
        let mut back = TravelLog::default();
        back.read(&mut Reader::new(&bytes)).unwrap();
        assert_eq!(back, log);
    }
}
