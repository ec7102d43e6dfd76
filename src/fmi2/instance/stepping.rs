//! fmi2DoStep and what surrounds it: the evaluation cap, discarding a step that cannot be
//! taken, fmi2CancelStep, the status queries and the calls behind false capability flags.
//! Separate from `instance.rs`, which keeps the life cycle (get/set: `values.rs`), so that each file reads
//! as one part of the standard; a child module, so it works on the instance's private fields.

use super::Instance;
use crate::error::Error as ModelError;
use crate::fmi2::logger::Status;
use crate::fmi2::state_machine::{Call, Mode};
use crate::simulation::{OutputSet, time_tol};

/// The most evaluations of the dynamics one fmi2DoStep may take (a few seconds of work): a
/// step that needs more ends in fmi2Discard naming the cause, instead of not returning. The
/// default walking cycle takes 31,000 of them (a sixtieth) in one step.
pub const STEP_EVALUATIONS_MAX: u64 = 2_000_000;

impl Instance {
    pub fn do_step(&mut self, tc: f64, h: f64) -> Status {
        if let Err(s) = self.check(Call::DoStep, "fmi2DoStep") {
            return s;
        }
        let Some(t) = self.sim.as_ref().map(|s| s.time()) else {
            return self.refuse("fmi2DoStep: no simulation");
        };
        if !(h.is_finite() && h > 0.0) {
            return self.refuse(format!("fmi2DoStep: communicationStepSize = {h} must be positive and finite"));
        }
        if !tc.is_finite() || (tc - t).abs() > time_tol(t) {
            return self.refuse(format!("fmi2DoStep: expected currentCommunicationPoint = {t:.17} but was {tc:.17}"));
        }
        let mut t_end = (tc + h).max(t);
        if let Some(stop) = self.stop_time {
            if t_end > stop + time_tol(stop) {
                return self.refuse(format!(
                    "fmi2DoStep: step to {t_end:.17} goes past the stop time {stop:.17} given to fmi2SetupExperiment"
                ));
            }
            t_end = t_end.min(stop);
        }
        let Some(sim) = self.sim.as_mut() else { return Status::Error };
        // A fixed-step method's work is known before any of it is done.
        if let Some(w) = sim.known_work_to(t_end)
            && w.evaluations > STEP_EVALUATIONS_MAX as f64
        {
            let cause = format!(
                "the step from t = {t} s to {t_end} s needs {:e} {} steps of {} = {:e} s, over the cap of {STEP_EVALUATIONS_MAX} evaluations of the dynamics per fmi2DoStep; take shorter communication steps or a longer {}",
                w.steps, w.method, w.step_parameter, w.step, w.step_parameter
            );
            return self.discard(t, &cause);
        }
        sim.budget.arm(STEP_EVALUATIONS_MAX);
        let r = sim.advance_to(t_end);
        let capped = sim.budget.disarm();
        self.outputs_valid = false;
        match r.and_then(|()| {
            // The outputs at the step's end, now rather than at the next fmi2GetReal: a step can
            // end inside the continuous extension of one computed earlier (an FMU state carries
            // it) without evaluating anything, so a plan that cannot be followed at t_end (a
            // crafted state's) must fail here, not after this step has said OK.
            // Without the energies and centre of mass, which only a host that asks for them pays for.
            let mut out = std::mem::take(&mut self.outputs);
            let r = sim.outputs(OutputSet::WithoutBookkeeping, &mut out);
            self.outputs = out;
            r
        }) {
            Ok(()) => {
                self.outputs_valid = true;
                self.last_successful_time = t_end;
                Status::Ok
            }
            Err(e) if capped => {
                let cause = format!(
                    "the step from t = {t} s to {t_end} s took over the cap of {STEP_EVALUATIONS_MAX} evaluations of the dynamics per fmi2DoStep ({e}){}; take shorter communication steps or loosen the integrator",
                    self.culprits(&ModelError::Integration { time: t, cause: String::new() })
                );
                self.discard(t, &cause)
            }
            Err(
                e @ (ModelError::Unreachable { .. }
                | ModelError::InvalidInput { .. }
                | ModelError::InvalidParameter { .. }),
            ) => {
                self.last_successful_time = t;
                self.mode = Mode::Error;
                self.logger.log(Status::Error, &format!("fmi2DoStep: {e}{}", self.culprits(&e)));
                Status::Error
            }
            Err(e) => {
                let cause = format!("{e}{}", self.culprits(&e));
                self.discard(t, &cause)
            }
        }
    }

    /// A step that cannot be taken: the state is still the one at the start of the step; the
    /// run cannot go on (no rollback), so say so and let the master stop at the last good time.
    fn discard(&mut self, t: f64, cause: &str) -> Status {
        self.last_successful_time = t;
        self.terminated = true;
        self.mode = Mode::StepFailed;
        self.outputs_valid = false;
        self.logger.log(Status::Discard, &format!("fmi2DoStep: {cause}; the simulation ends at t = {t}"));
        Status::Discard
    }

    pub fn cancel_step(&mut self) -> Status {
        if let Err(s) = self.check(Call::CancelStep, "fmi2CancelStep") {
            return s;
        }
        self.refuse("fmi2CancelStep: fmi2DoStep is synchronous, there is nothing to cancel")
    }

    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.check(Call::GetStatus, "fmi2GetRealStatus")?;
        Ok(self.last_successful_time)
    }

    pub fn terminated_flag(&self) -> Result<bool, Status> {
        self.check(Call::GetStatus, "fmi2GetBooleanStatus")?;
        Ok(self.terminated)
    }

    /// Status kinds we do not provide: fmi2Discard, as the standard asks.
    pub fn unsupported_status(&self, fname: &str, kind: u32) -> Status {
        if let Err(s) = self.check(Call::GetStatus, fname) {
            return s;
        }
        self.logger.log(Status::Discard, &format!("{fname}: status kind {kind} is not provided by this FMU"));
        Status::Discard
    }

    /// Functions behind capability flags that are false.
    pub fn unsupported(&self, call: Call, fname: &str, flag: &str) -> Status {
        if let Err(s) = self.check(call, fname) {
            return s;
        }
        self.refuse(format!("{fname}: not supported ({flag} is false in modelDescription.xml)"))
    }
}
