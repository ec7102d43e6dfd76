//! What the drives' limits need of the run's past: the RMS motor torque over a sliding window
//! and a latch that remembers the first accepted integrator step at which a joint went over
//! one of its limits, so that a peak between two output points is seen. Fed at the start and
//! at the end of every accepted step (never at output points, which are interpolated: the log,
//! like the trajectory, does not depend on where the host reads), and part of the FMU state.
//! Empty and never fed when no limit is set (the default), so a default run pays nothing.

use std::collections::VecDeque;

use crate::byte_codec::{Reader, put_f64};
use crate::drives::{self, Margins, Motor};
use crate::ik::JointMotion;
use crate::params::Params;

/// The twelve joints, leg-major: joint `4 i + j` is joint j of leg i (0-based), j = 3 the
/// wheel's spin (joint 4), whose drive is `drive.j4`.
pub const JOINTS: usize = 4 * 3;

/// The drive (`Params::drive` index) of joint `k` of [`JOINTS`].
fn drive_of(k: usize) -> usize {
    k % 4
}

/// The twelve joints' motor points from the joints' motion and the inverse dynamics' torques
/// (`tau` of joints 1-3, `tau_wheel` of the wheels). By leg and joint rather than by index:
/// the index's division and remainder and the array built through a closure were most of this
/// call's work at every output point.
pub fn motors(p: &Params, legs: &[JointMotion; 3], tau: &[[f64; 3]; 3], tau_wheel: &[f64; 3]) -> [Motor; JOINTS] {
    let mut m = [Motor::default(); JOINTS];
    for i in 0..3 {
        for j in 0..3 {
            m[4 * i + j] = drives::motor(&p.drive[j], tau[i][j], legs[i].qd[j], legs[i].qdd[j]);
        }
        m[4 * i + 3] = drives::motor(&p.drive[3], tau_wheel[i], legs[i].wheel.qd, legs[i].wheel.qdd);
    }
    m
}

/// What the outputs show of one joint's drive at an output time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Readout {
    pub motor: Motor,
    pub margins: Margins,
    /// Over a limit now or at an accepted point before.
    pub over_limit: bool,
}

/// The twelve joints' readouts at the output time `t` (relative, the log's clock), leg-major.
pub fn readouts(
    p: &Params,
    log: &DriveLog,
    t: f64,
    legs: &[JointMotion; 3],
    tau: &[[f64; 3]; 3],
    tau_wheel: &[f64; 3],
) -> [Readout; JOINTS] {
    let motors = motors(p, legs, tau, tau_wheel);
    let mut out = [Readout::default(); JOINTS];
    // Without a limit on any drive (the default) every margin is 0 and nothing is over: what
    // the margins and the window's RMS would give, without their work. A latch is still read.
    if !p.drive.iter().any(|d| d.has_limits()) {
        for k in 0..JOINTS {
            out[k] = Readout { motor: motors[k], over_limit: log.latched(k, t), ..Readout::default() };
        }
        return out;
    }
    let rms = log.rms_at(p, t, &motors);
    for k in 0..JOINTS {
        let margins = drives::margins(&p.drive[drive_of(k)], motors[k], rms[k]);
        out[k] = Readout { motor: motors[k], margins, over_limit: margins.over || log.latched(k, t) };
    }
    out
}

/// One accepted point: its time, each joint's squared motor torque and the trapezoid integral
/// of it from the first sample on (so a window's integral is a difference, not a sum).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sample {
    t: f64,
    sq: [f64; JOINTS],
    cum: [f64; JOINTS],
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct DriveLog {
    /// Whether any limit is set (else the log stays empty).
    active: bool,
    /// Whether any RMS limit is set (else no samples are kept).
    rms: bool,
    /// Per joint, the time of the first accepted point over one of its limits.
    first_over: [Option<f64>; JOINTS],
    /// The samples that the windows still reach, oldest first.
    window: VecDeque<Sample>,
}

impl DriveLog {
    pub fn new(p: &Params) -> DriveLog {
        DriveLog {
            active: p.drive.iter().any(|d| d.has_limits()),
            rms: p.drive.iter().any(|d| d.rms_torque > 0.0),
            ..DriveLog::default()
        }
    }

    /// Whether the log wants the accepted points.
    pub fn active(&self) -> bool {
        self.active
    }

    /// Feeds one accepted point at time `t` (later than every point fed so far; a point at the
    /// same time as the last one is skipped) with the twelve joints' motor points.
    pub fn record(&mut self, p: &Params, t: f64, motors: &[Motor; JOINTS]) {
        if !self.active || self.window.back().is_some_and(|s| t <= s.t) {
            return;
        }
        let rms = if self.rms {
            let sq = motors.map(|m| m.tau * m.tau);
            let cum = match self.window.back() {
                Some(b) => std::array::from_fn(|k| b.cum[k] + 0.5 * (t - b.t) * (b.sq[k] + sq[k])),
                None => [0.0; JOINTS],
            };
            self.window.push_back(Sample { t, sq, cum });
            self.prune(p);
            let n = self.window.len() - 1;
            let last = self.window[n];
            std::array::from_fn(|k| self.rms_of(p, k, n, &last))
        } else {
            [0.0; JOINTS]
        };
        for k in 0..JOINTS {
            if self.first_over[k].is_none() && drives::margins(&p.drive[drive_of(k)], motors[k], rms[k]).over {
                self.first_over[k] = Some(t);
            }
        }
    }

    /// Drops the samples no window can reach any more: an output time is at or after the
    /// second-newest sample (the newest may be a dense step's end, ahead of the output).
    fn prune(&mut self, p: &Params) {
        let w = p.drive.iter().map(|d| d.rms_window).fold(0.0, f64::max);
        while self.window.len() > 2 {
            let before_last = self.window[self.window.len() - 2].t;
            if self.window[1].t <= before_last - w {
                self.window.pop_front();
            } else {
                break;
            }
        }
    }

    /// The RMS motor torque of joint `k` over the window ending at `end`, from the first `n`
    /// samples and `end` (a sample after them, or an output's own point), the squared torque
    /// linear between them; before a window has passed, over the time run.
    fn rms_of(&self, p: &Params, k: usize, n: usize, end: &Sample) -> f64 {
        let from_start = if n > 0 { self.window[0].t } else { end.t };
        let start = (end.t - p.drive[drive_of(k)].rms_window).max(from_start);
        let span = end.t - start;
        if span <= 0.0 {
            return end.sq[k].sqrt();
        }
        // The integral from the first sample to `start`, inside the segment that holds it.
        let sample = |m: usize| if m < n { &self.window[m] } else { end };
        let m = self.window.partition_point(|s| s.t <= start).min(n).max(1);
        let (a, b) = (sample(m - 1), sample(m));
        let y = a.sq[k] + (b.sq[k] - a.sq[k]) * ((start - a.t) / (b.t - a.t));
        let to_start = a.cum[k] + 0.5 * (start - a.t) * (a.sq[k] + y);
        ((end.cum[k] - to_start) / span).max(0.0).sqrt()
    }

    /// The RMS motor torque of each joint over the window ending at the output time `t`, with
    /// `motors` the motor points there: the samples before `t` and the point itself. 0 for a
    /// joint without an RMS limit.
    pub fn rms_at(&self, p: &Params, t: f64, motors: &[Motor; JOINTS]) -> [f64; JOINTS] {
        if !self.rms {
            return [0.0; JOINTS];
        }
        let sq = motors.map(|m| m.tau * m.tau);
        let n = self.window.partition_point(|s| s.t < t);
        let cum = match n {
            0 => [0.0; JOINTS],
            _ => {
                let b = &self.window[n - 1];
                std::array::from_fn(|k| b.cum[k] + 0.5 * (t - b.t) * (b.sq[k] + sq[k]))
            }
        };
        let end = Sample { t, sq, cum };
        std::array::from_fn(|k| if p.drive[drive_of(k)].rms_torque > 0.0 { self.rms_of(p, k, n, &end) } else { 0.0 })
    }

    /// Whether joint `k` went over a limit at an accepted point at or before `t`.
    pub fn latched(&self, k: usize, t: f64) -> bool {
        self.first_over[k].is_some_and(|t0| t0 <= t)
    }

    /// Forgets the points after `t`: the steps ahead of the current time when the run goes on
    /// from it afresh (a failed step, a retune), which the next steps replace.
    pub fn forget_after(&mut self, t: f64) {
        for f in &mut self.first_over {
            if f.is_some_and(|t0| t0 > t) {
                *f = None;
            }
        }
        while self.window.back().is_some_and(|s| s.t > t) {
            self.window.pop_back();
        }
    }

    /// Appends the log to `p`, in the order [`read`](Self::read) reads it.
    pub fn write(&self, p: &mut Vec<u8>) {
        for f in &self.first_over {
            match f {
                None => p.push(0),
                Some(t) => {
                    p.push(1);
                    put_f64(p, *t);
                }
            }
        }
        p.extend_from_slice(&(self.window.len() as u64).to_le_bytes());
        for s in &self.window {
            put_f64(p, s.t);
            for v in s.sq.iter().chain(&s.cum) {
                put_f64(p, *v);
            }
        }
    }

    /// Reads a log written by [`write`](Self::write) into this one (built from the same
    /// parameters, which say whether it is active).
    pub fn read(&mut self, r: &mut Reader) -> Result<(), String> {
        for f in &mut self.first_over {
            *f = if r.flag("a drive latch flag")? { Some(r.f64()?) } else { None };
            if f.is_some_and(|t| !t.is_finite()) || f.is_some() && !self.active {
                return Err("refused: the FMU state's drive latch is not one these parameters can hold".into());
            }
        }
        let n = r.u64()?;
        if n > 0 && !self.rms {
            return Err(format!("FMU state has {n} samples of the drives' RMS window, the parameters keep none"));
        }
        if n > (r.remaining() / (8 * (1 + 2 * JOINTS))) as u64 {
            return Err(format!("FMU state's drive log claims {n} samples, more than the state holds"));
        }
        self.window.clear();
        for _ in 0..n {
            let t = r.f64()?;
            let mut sq = [0.0; JOINTS];
            let mut cum = [0.0; JOINTS];
            for v in sq.iter_mut().chain(cum.iter_mut()) {
                *v = r.f64()?;
            }
            // A crafted state could hold what no run makes: times out of order, negative or
            // non-finite squares; refused rather than turned into NaN outputs.
            let ordered = self.window.back().is_none_or(|b| t > b.t);
            if !(t.is_finite() && ordered && sq.iter().chain(&cum).all(|v| v.is_finite() && *v >= 0.0)) {
                return Err("refused: the FMU state's drive RMS window is not one a run makes".into());
            }
            self.window.push_back(Sample { t, sq, cum });
        }
        Ok(())
    }
}
