//! The Rosenbrock integrator: ROS34PW2 (the default, `ros34pw2.rs`) and the modified triple
//! (`ros23.rs`), which also takes the steps of ROS34PW2 that start with a foot grazing a
//! switching surface. Here: the choice between them, one step-size controller and the dense
//! steps. What their steps share (start cache, df/dt, the energy balance) is `stepper.rs`, where
//! the switches are `switches.rs`, the coefficients `tableaus.rs`, the continuous extension
//! `dense.rs`.

use super::dense::DenseStep;
use super::stepper::{Attempt, PreviousStep, Slopes, StartCache, Stepper, end_rate, energy_balance};
use super::{Integrator, StepStats, System, adaptive_loop, adaptive_single, ros23, ros34pw2};
use crate::dynamics::Options;
use crate::error::Result;
use crate::params::{Method, SolverParams};
use crate::state::State;
use std::cell::Cell;

/// ROS34PW2 or the modified triple (`Method::Ros34pw2`, `Method::Rosenbrock`), adaptive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rosenbrock {
    pub params: SolverParams,
    pub h_next: f64,
    pub stats: StepStats,
}

/// The step-size controller. k = 3 (order + 1 of the error it controls): both methods estimate
/// the error of a second-order solution, so the steps of one follow on those of the other.
/// Safety 0.85, growth at most twofold, no growth after a rejection: with the textbook 0.9 and
/// fourfold a sixth of the default cycle's attempts were rejected (725 of 4,416; the error of
/// a contact-driven trajectory does not follow h^k closely, so a step grown fourfold often
/// overshoots), each wasting four right-hand sides; now 358 of 4,245. Right-hand sides per
/// cycle (critical damping, `law_cost`): 18,412 -> 17,452 at the default (-5 %), -1 % at
/// k = 1e4, -8 % at 1e6, -14 % at 1e7, +1 % at 1e8, with the same tolerances. Safety 0.8 saved
/// 8 % at the default, but the worst torque error, which on stiff ground moves at random with
/// the step sequence (2.5e-4 to 1.2e-3 N m over the settings scanned), put Hunt-Crossley at
/// 1e8 N/m over the 1e-3 N m gate (1.1e-3); at 0.85 every law stays under it from 1e4 to 1e8
/// (worst 9.1e-4) and the power balance within 1.3e-6 of the integral of |P| (docs/integrators.md).
const CONTROL: super::Control = super::Control { k: 3.0, safety: 0.85, growth: 2.0, hold_after_reject: true };

/// One attempt of the configured method from s with step h, ending at time t1: ROS34PW2
/// unless a foot starts it grazing a switching surface, and the triple then.
fn attempt(st: &mut Stepper, s: &State, h: f64, t1: f64) -> Result<Attempt> {
    if st.sp.method == Method::Ros34pw2 && !st.grazing_at(s)? {
        return ros34pw2::attempt(st, s, h, t1);
    }
    ros23::attempt(st, s, h, t1)
}

impl Rosenbrock {
    /// One accepted step from `from` for dense output. `cache` carries F0 (and df/dt, J) from
    /// one call to the next; `before` is the step that ended at `from`, if any. The cache is a
    /// function of `from` and `before`, rebuilt when missing (an FMU state restored from
    /// bytes), so dropping it changes no bit of the result.
    pub fn step_dense(
        &mut self,
        sys: &System,
        from: &State,
        before: Option<&DenseStep>,
        cache: &mut Option<StartCache>,
        limit: f64,
    ) -> Result<DenseStep> {
        let sp = self.params;
        let e0 = sys.evaluations.get();
        if cache.is_none()
            && let Some(b) = before
            && b.seeds_secant
            && b.y1 == *from
        {
            let (f0, d0) = end_rate(sys, &sp, from)?;
            let balance0 = energy_balance(from, &d0);
            let prev = PreviousStep::seeding(sys.rate(&b.y0, &Options::RATES)?.0.to_vec12(), b.k2.to_vec12(), b.h);
            *cache = Some(StartCache::new(*from, f0, &d0, Some(prev), balance0));
        }
        let hint = Cell::new(None);
        let mut stepper = Stepper::new(sys, sp, cache, &hint);
        let mut last = None;
        let mut y = *from;
        let out =
            adaptive_single(&sp, CONTROL, &mut self.h_next, &mut self.stats, &mut y, limit, Some(&hint), |s, h, t1| {
                let a = attempt(&mut stepper, s, h, t1)?;
                last = Some(a.slopes);
                Ok((a.end, a.error))
            });
        self.stats.evaluations += sys.evaluations.get() - e0;
        let h = out?;
        let Slopes { k1, k2, k3, hermite } = last.expect("an accepted step made an attempt");
        let seeds_secant = stepper.seeds_secant();
        Ok(DenseStep { y0: *from, y1: y, k1, k2, k3, h, hermite, seeds_secant })
    }
}

impl Integrator for Rosenbrock {
    /// Steps of ROS34PW2 or the triple (see `ros34pw2.rs`, `ros23.rs`) to t_end.
    fn advance(&mut self, sys: &System, state: &mut State, t_end: f64, on_step: super::OnStep) -> Result<()> {
        let sp = self.params;
        let mut cache = None;
        let hint = Cell::new(None);
        let mut stepper = Stepper::new(sys, sp, &mut cache, &hint);
        let e0 = sys.evaluations.get();
        let out = adaptive_loop(
            &sp,
            CONTROL,
            &mut self.h_next,
            &mut self.stats,
            state,
            t_end,
            Some(&hint),
            on_step,
            |s, h, t1| attempt(&mut stepper, s, h, t1).map(|a| (a.end, a.error)),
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
