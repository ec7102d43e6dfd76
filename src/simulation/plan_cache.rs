//! Reusing an initial gait plan across runs of the same parameters. Planning the walk and
//! checking its reach is about 10 ms, a seventh of the default run; a host that resets an FMU
//! and initialises it again with the very same parameters, as a study does between runs, would
//! pay it every time for the same plan.

use super::Simulation;
use crate::error::Result;
use crate::params::Params;

/// The parameters and start time of the last initial plan found reachable, and that plan (None
/// for a run without the built-in gait). A cache, not a run's state: what it holds changes no
/// bit of any run built through it.
#[derive(Debug, Clone, Default)]
pub struct PlanCache {
    last: Option<(Params, Option<crate::gait::Gait>)>,
}

impl PlanCache {
    /// A new simulation of `params` from `t0`, its initial plan's reach checked, unless the
    /// plan kept is the same plan ([`Params::same_gait_plan`]): for the very same parameters
    /// that plan is taken as is (it keeps a copy of them), for parameters that differ only in
    /// what the plan does not read (the solver, the clamp) it is made again but not checked
    /// again. A plan checked here is kept. The start time is not part of the key: a plan counts
    /// time from the run's start ([`Simulation::origin`]), so it is the same plan at any `t0`.
    pub fn simulation(&mut self, params: &Params, t0: f64) -> Result<Simulation> {
        let (same_plan, gait) = match &self.last {
            Some((p, gait)) if p.same_gait_plan(params) => (true, gait.as_ref().filter(|_| p == params).cloned()),
            _ => (false, None),
        };
        let sim = match gait {
            Some(gait) => Simulation::with_initial_gait(params, t0, gait)?,
            None => Simulation::with_plan_check(params, t0, !same_plan)?,
        };
        if !same_plan {
            self.last = Some((*params, sim.input.gait().cloned()));
        }
        Ok(sim)
    }
}
