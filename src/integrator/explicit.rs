//! The explicit methods: adaptive Dormand–Prince 5(4), the accuracy reference, and fixed-step
//! classical Runge–Kutta 4.

use super::{Integrator, StepStats, System, adaptive_loop, check_state, time_eps};
use crate::dynamics::Options;
use crate::error::Result;
use crate::params::SolverParams;
use crate::state::{State, flat_rate};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dopri5 {
    pub params: SolverParams,
    pub h_next: f64,
    pub stats: StepStats,
}

// Dormand–Prince 5(4) tableau.
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// b (5th order) minus b-hat (4th order).
const DP_E: [f64; 7] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

fn flat_rate_of(sys: &System, t: f64, y: &[f64; 15]) -> Result<[f64; 15]> {
    let s = State::from_flat(t, y);
    let (r, _) = sys.rate(&s, &Options::RATES)?;
    Ok(flat_rate(y, &r))
}

impl Integrator for Dopri5 {
    fn advance(&mut self, sys: &System, state: &mut State, t_end: f64, on_step: super::OnStep) -> Result<()> {
        let sp = self.params;
        let e0 = sys.evaluations.get();
        let out = adaptive_loop(
            &sp,
            super::Control::textbook(5.0),
            &mut self.h_next,
            &mut self.stats,
            state,
            t_end,
            None,
            on_step,
            |s, h, t1| {
                let y0 = s.to_flat();
                let mut k = [[0.0; 15]; 7];
                k[0] = flat_rate_of(sys, s.time, &y0)?;
                let mut y = y0;
                for st in 1..7 {
                    y = y0;
                    for (m, km) in k.iter().enumerate().take(st) {
                        let a = DP_A[st][m];
                        if a != 0.0 {
                            for n in 0..15 {
                                y[n] += h * a * km[n];
                            }
                        }
                    }
                    k[st] = flat_rate_of(sys, s.time + DP_C[st] * h, &y)?;
                }
                // Stage 7 is evaluated at y_{n+1} (FSAL); its error over the 13 physical components:
                let mut sum = 0.0;
                // Components 0..7 are the position and the quaternion, 7..13 the twist.
                let atol_v = sys.velocity_atol(&sp);
                for n in 0..13 {
                    let e: f64 = (0..7).map(|m| DP_E[m] * k[m][n]).sum::<f64>() * h;
                    let atol = if n < 7 { sp.atol } else { atol_v };
                    let sc = atol + sp.rtol * y0[n].abs().max(y[n].abs());
                    sum += (e / sc).powi(2);
                }
                let err = (sum / 13.0).sqrt();
                Ok((State::from_flat(t1, &y), err))
            },
        );
        self.stats.evaluations += sys.evaluations.get() - e0;
        out
    }
    fn next_step(&self) -> f64 {
        self.h_next
    }
    fn set_next_step(&mut self, h: f64) {
        self.h_next = h;
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk4 {
    pub params: SolverParams,
    pub stats: StepStats,
}

impl Rk4 {
    /// Evaluations of the dynamics per step: fixed, so the work of a span is known before any
    /// of it is done (a host's cap on one call's work can refuse the call up front).
    pub const EVALUATIONS_PER_STEP: u64 = 4;
}

impl Integrator for Rk4 {
    fn advance(&mut self, sys: &System, state: &mut State, t_end: f64, on_step: super::OnStep) -> Result<()> {
        let span = t_end - state.time;
        if span <= time_eps(t_end) {
            state.time = t_end.max(state.time);
            return Ok(());
        }
        let n = (span / self.params.fixed_step - 1e-9).ceil().max(1.0) as u64;
        let t0 = state.time;
        let h = span / n as f64;
        let mut y = state.to_flat();
        for i in 0..n {
            let t = t0 + i as f64 * h;
            let k1 = flat_rate_of(sys, t, &y)?;
            let y2: [f64; 15] = std::array::from_fn(|m| y[m] + 0.5 * h * k1[m]);
            let k2 = flat_rate_of(sys, t + 0.5 * h, &y2)?;
            let y3: [f64; 15] = std::array::from_fn(|m| y[m] + 0.5 * h * k2[m]);
            let k3 = flat_rate_of(sys, t + 0.5 * h, &y3)?;
            let y4: [f64; 15] = std::array::from_fn(|m| y[m] + h * k3[m]);
            let k4 = flat_rate_of(sys, t + h, &y4)?;
            for m in 0..15 {
                y[m] += h / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]);
            }
            let s = State::from_flat(if i + 1 == n { t_end } else { t + h }, &y);
            check_state(&s)?;
            y = s.to_flat();
            on_step(&s)?;
        }
        *state = State::from_flat(t_end, &y);
        self.stats.accepted += n;
        self.stats.evaluations += Self::EVALUATIONS_PER_STEP * n;
        Ok(())
    }
    fn next_step(&self) -> f64 {
        self.params.fixed_step
    }
    fn set_next_step(&mut self, _h: f64) {}
}
