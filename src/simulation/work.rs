//! The work of advancing, where it is known before any of it is done: a caller that bounds the
//! work of one call (the FMU caps one fmi2DoStep's evaluations) can then refuse a call that
//! would exceed the bound up front, naming the parameter to change, instead of stopping it part
//! way. Only the fixed-step method's work is known; the adaptive methods' depends on the
//! trajectory, and their calls are stopped by [`EvaluationBudget`](crate::integrator::EvaluationBudget).

use super::Simulation;
use crate::integrator::{AnyIntegrator, Rk4};

/// What advancing to a time will cost, as a message to the user names it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KnownWork {
    /// Steps of the method: the span over the step, rounded up (at most one more than the
    /// method takes, which lands on the end within a round-off tolerance).
    pub steps: f64,
    /// Evaluations of the dynamics those steps take.
    pub evaluations: f64,
    /// The method's name and the parameter that sets its step, and that step (s).
    pub method: &'static str,
    pub step_parameter: &'static str,
    pub step: f64,
}

impl Simulation {
    /// The work of [`advance_to`](Self::advance_to)`(t_end)` when the method's steps are fixed;
    /// None for the adaptive methods.
    pub fn known_work_to(&self, t_end: f64) -> Option<KnownWork> {
        let AnyIntegrator::Rk4(rk4) = &self.integrator else { return None };
        let step = rk4.params.fixed_step;
        let steps = ((t_end - self.time()) / step).ceil();
        Some(KnownWork {
            steps,
            evaluations: Rk4::EVALUATIONS_PER_STEP as f64 * steps,
            method: "RK4",
            step_parameter: "solver.fixed_step",
            step,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::Simulation;
    use crate::params::{Method, Params};

    /// The count must be the one the integrator then takes (its own statistics), or a cap on
    /// it refuses steps it could take and lets through steps it cannot.
    #[test]
    fn rk4s_known_work_is_what_it_takes_and_adaptive_work_is_unknown() {
        let mut p = Params::default();
        p.solver.method = Method::Rk4;
        let mut sim = Simulation::new(&p).unwrap();
        // Half a step past a whole number of steps, so that rounding cannot decide it.
        let t_end = 100.5 * p.solver.fixed_step;
        let w = sim.known_work_to(t_end).unwrap();
        sim.advance_to(t_end).unwrap();
        assert_eq!((w.steps, w.evaluations), (101.0, sim.integrator.stats().evaluations as f64));
        assert!(Simulation::new(&Params::default()).unwrap().known_work_to(0.01).is_none());
    }
}
