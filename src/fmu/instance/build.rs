//! The simulation an instance runs: built from its parameters and inputs at the start time
//! (reusing the last gait plan found reachable when the parameters allow,
//! [`PlanCache`](crate::simulation::PlanCache)), and the parameters or inputs a failure message
//! points to. Separate from `instance.rs` because it is the model
//! side of the instance, used by initialisation, the outputs, fmi2DoStep and a restored FMU
//! state alike; a child module, so it works on the instance's private fields.

use super::Instance;
use crate::Simulation;
use crate::error::Error as ModelError;

impl Instance {
    /// The simulation the current parameters and inputs describe, at the start time, its
    /// initial gait plan checked unless the instance's cache holds the same plan.
    pub(super) fn build_sim(&self) -> Result<Simulation, ModelError> {
        self.params.validate()?;
        let mut sim = self.plans.borrow_mut().simulation(&self.params, self.start_time)?;
        // The FMU's inputs are the simulation's channel list; the source takes its own part.
        for (k, &x) in self.inputs.iter().enumerate() {
            sim.set_target(k, x)?;
        }
        sim.request_mode(crate::fmu::variables::requested_mode(self.mode_input, self.params.mode))?;
        Ok(sim)
    }

    /// For a failure that names no parameter or input: the ones that can cause it
    /// ([`Params::culprits`]), so that the message a host logs says what to change.
    pub(super) fn culprits(&self, e: &ModelError) -> String {
        self.params.culprits(e)
    }
}
