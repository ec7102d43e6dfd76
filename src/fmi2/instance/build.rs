//! The simulation an instance runs: built from its parameters and inputs at the start time
//! (reusing the last gait plan found reachable when the parameters allow), and the parameters
//! or inputs a failure message points to. Separate from `instance.rs` because it is the model
//! side of the instance, used by initialisation, the outputs, fmi2DoStep and a restored FMU
//! state alike; a child module, so it works on the instance's private fields.

use super::Instance;
use crate::Simulation;
use crate::error::Error as ModelError;
use crate::params::Params;

impl Instance {
    /// A new simulation of `params` from `start_time`, its gait plan checked (when `check`)
    /// unless the cached plan is the same plan, in which case that plan is taken as is.
    pub(super) fn simulation_for(
        &self,
        params: &Params,
        start_time: f64,
        check: bool,
    ) -> Result<Simulation, ModelError> {
        // The plan itself is reused only for the very same parameters (it keeps a copy of
        // them); a plan that differs only in the solver is made again but not checked again.
        let (same_plan, gait) = match &*self.plan_checked.borrow() {
            Some((p, t, gait)) if *t == start_time && p.same_gait_plan(params) => {
                (true, gait.as_ref().filter(|_| p == params).cloned())
            }
            _ => (false, None),
        };
        let sim = match gait {
            Some(gait) => Simulation::with_initial_gait(params, start_time, gait)?,
            None => Simulation::with_plan_check(params, start_time, check && !same_plan)?,
        };
        if check && !same_plan {
            *self.plan_checked.borrow_mut() = Some((*params, start_time, sim.input.gait().cloned()));
        }
        Ok(sim)
    }

    /// The simulation the current parameters and inputs describe, at the start time.
    pub(super) fn build_sim(&self) -> Result<Simulation, ModelError> {
        self.params.validate()?;
        let mut sim = self.simulation_for(&self.params, self.start_time, true)?;
        let offset = super::filtered_inputs_offset(self.params.input.source);
        if let Some(off) = offset {
            let n = sim.input.filter().map_or(0, |f| f.u.len());
            let t = sim.time();
            for k in 0..n {
                sim.input.set_target(k, self.inputs[off + k], t)?;
            }
        }
        Ok(sim)
    }

    /// For a failure that names no parameter or input: the ones that can cause it
    /// ([`Params::culprits`]), so that the message a host logs says what to change.
    pub(super) fn culprits(&self, e: &ModelError) -> String {
        self.params.culprits(e)
    }
}
