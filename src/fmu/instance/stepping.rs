//! fmi2DoStep and what surrounds it: the evaluation cap, discarding a step that cannot be
//! taken, fmi2CancelStep, the status queries and the calls behind false capability flags.
//! Separate from `instance.rs`, which keeps the life cycle (get/set: `values.rs`), so that each file reads
//! as one part of the standard; a child module, so it works on the instance's private fields.

use super::Instance;
use crate::error::Error as ModelError;
use crate::fmu::logger::Status;
use crate::fmu::state_machine::{Call, Mode};
use crate::simulation::{OutputSet, time_tol};

/// The most evaluations of the dynamics one fmi2DoStep may take (a few seconds of work): a
/// step that needs more ends in fmi2Discard naming the cause, instead of not returning. The
/// default walking cycle takes 31,000 of them (a sixtieth) in one step.
pub const STEP_EVALUATIONS_MAX: u64 = 2_000_000;

/// How an FMI 3.0 step ended, for fmi3DoStep's output arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepEnd {
    pub status: Status,
    /// The run cannot go on from here (the host should call fmi3Terminate).
    pub terminate: bool,
    pub last_successful_time: f64,
}

/// Why a step was not taken.
enum Failure {
    /// A bad argument or call: refused and logged, nothing changed.
    Refused(Status),
    /// The integrator could not take the step (or hit the evaluation cap, `capped`): the run
    /// can go no further from this state with this step.
    Discard { cause: String, capped: bool },
    /// The model refuses to go on (a target out of reach, an invalid input).
    Model(String),
}

impl Instance {
    /// fmi2DoStep: a step that cannot be taken ends the run (StepFailed, fmi2Discard, the
    /// state at its start), a model failure is fmi2Error.
    pub fn do_step(&mut self, tc: f64, h: f64) -> Status {
        let t = self.sim.as_ref().map_or(self.start_time, |s| s.time());
        match self.advance(tc, h) {
            Ok(()) => Status::Ok,
            Err(Failure::Refused(s)) => s,
            Err(Failure::Discard { cause, .. }) => self.discard(t, &cause),
            Err(Failure::Model(cause)) => {
                self.last_successful_time = t;
                self.mode = Mode::Error;
                self.logger.log(Status::Error, &format!("{}: {cause}", self.fname("fmi2DoStep")));
                Status::Error
            }
        }
    }

    /// fmi3DoStep: a step that is not taken is rolled back (fmi3Discard means "the FMU is in
    /// the same state as before the call"), from a copy of the simulation kept before the step;
    /// it asks the host to terminate unless a shorter step can succeed (the evaluation cap).
    pub fn do_step_rollback(&mut self, tc: f64, h: f64) -> StepEnd {
        let fname = self.fname("fmi2DoStep");
        let t = self.sim.as_ref().map_or(self.start_time, |s| s.time());
        let before = if self.mode == Mode::StepComplete { self.sim.clone() } else { None };
        let end = |status, terminate, last_successful_time| StepEnd { status, terminate, last_successful_time };
        match self.advance(tc, h) {
            Ok(()) => end(Status::Ok, false, self.last_successful_time),
            Err(Failure::Refused(s)) => end(s, false, t),
            Err(Failure::Discard { cause, capped }) => {
                self.roll_back(before, t);
                let next = if capped {
                    "a shorter communication step can succeed"
                } else {
                    "the run cannot go on; call fmi3Terminate"
                };
                self.logger.log(Status::Discard, &format!("{fname}: {cause}; rolled back to t = {t}; {next}"));
                end(Status::Discard, !capped, t)
            }
            Err(Failure::Model(cause)) => {
                self.roll_back(before, t);
                self.logger.log(
                    Status::Discard,
                    &format!("{fname}: {cause}; rolled back to t = {t}; the run cannot go on; call fmi3Terminate"),
                );
                end(Status::Discard, true, t)
            }
        }
    }

    fn roll_back(&mut self, before: Option<crate::Simulation>, t: f64) {
        self.sim = before;
        self.last_successful_time = t;
        self.outputs_valid = false;
    }

    /// The step itself, common to both standards.
    fn advance(&mut self, tc: f64, h: f64) -> Result<(), Failure> {
        let fname = self.fname("fmi2DoStep");
        let refuse = |inst: &Self, msg: String| Failure::Refused(inst.refuse(msg));
        self.check(Call::DoStep, &fname).map_err(Failure::Refused)?;
        let Some(t) = self.sim.as_ref().map(|s| s.time()) else {
            return Err(refuse(self, format!("{fname}: no simulation")));
        };
        if !(h.is_finite() && h > 0.0) {
            return Err(refuse(self, format!("{fname}: communicationStepSize = {h} must be positive and finite")));
        }
        if !tc.is_finite() || (tc - t).abs() > time_tol(t) {
            return Err(refuse(
                self,
                format!("{fname}: expected currentCommunicationPoint = {t:.17} but was {tc:.17}"),
            ));
        }
        let mut t_end = (tc + h).max(t);
        if let Some(stop) = self.stop_time {
            if t_end > stop + time_tol(stop) {
                let given = self.fname("fmi2SetupExperiment");
                return Err(refuse(
                    self,
                    format!("{fname}: step to {t_end:.17} goes past the stop time {stop:.17} given to {given}"),
                ));
            }
            t_end = t_end.min(stop);
        }
        let culprits = self.culprits(&ModelError::Integration { time: t, cause: String::new() });
        let Some(sim) = self.sim.as_mut() else { return Err(Failure::Refused(Status::Error)) };
        // A fixed-step method's work is known before any of it is done.
        if let Some(w) = sim.known_work_to(t_end)
            && w.evaluations > STEP_EVALUATIONS_MAX as f64
        {
            let cause = format!(
                "the step from t = {t} s to {t_end} s needs {:e} {} steps of {} = {:e} s, over the cap of {STEP_EVALUATIONS_MAX} evaluations of the dynamics per {fname}; take shorter communication steps or a longer {}",
                w.steps, w.method, w.step_parameter, w.step, w.step_parameter
            );
            return Err(Failure::Discard { cause, capped: true });
        }
        sim.budget.arm(STEP_EVALUATIONS_MAX);
        let r = sim.advance_to(t_end);
        let capped = sim.budget.disarm();
        self.outputs_valid = false;
        match r.and_then(|()| {
            // The outputs at the step's end, now rather than at the next GetReal: a step can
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
                Ok(())
            }
            Err(e) if capped => Err(Failure::Discard {
                cause: format!(
                    "the step from t = {t} s to {t_end} s took over the cap of {STEP_EVALUATIONS_MAX} evaluations of the dynamics per {fname} ({e}){culprits}; take shorter communication steps or loosen the integrator"
                ),
                capped: true,
            }),
            Err(
                e @ (ModelError::Unreachable { .. }
                | ModelError::InvalidInput { .. }
                | ModelError::InvalidParameter { .. }),
            ) => Err(Failure::Model(format!("{e}{}", self.culprits(&e)))),
            Err(e) => Err(Failure::Discard { cause: format!("{e}{}", self.culprits(&e)), capped: false }),
        }
    }

    /// A step that cannot be taken: the state is still the one at the start of the step; the
    /// run cannot go on (no rollback), so say so and let the master stop at the last good time.
    fn discard(&mut self, t: f64, cause: &str) -> Status {
        self.last_successful_time = t;
        self.terminated = true;
        self.mode = Mode::StepFailed;
        self.outputs_valid = false;
        self.logger
            .log(Status::Discard, &format!("{}: {cause}; the simulation ends at t = {t}", self.fname("fmi2DoStep")));
        Status::Discard
    }

    pub fn cancel_step(&mut self) -> Status {
        if let Err(s) = self.check(Call::CancelStep, &self.fname("fmi2CancelStep")) {
            return s;
        }
        self.refuse(format!("{}: fmi2DoStep is synchronous, there is nothing to cancel", self.fname("fmi2CancelStep")))
    }

    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.check(Call::GetStatus, &self.fname("fmi2GetRealStatus"))?;
        Ok(self.last_successful_time)
    }

    pub fn terminated_flag(&self) -> Result<bool, Status> {
        self.check(Call::GetStatus, &self.fname("fmi2GetBooleanStatus"))?;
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

    /// A function of an interface or feature this FMU does not offer (FMI 3.0's Model
    /// Exchange, Scheduled Execution, clocks, event mode, configuration): Error with the
    /// reason, in any state.
    pub fn not_offered(&self, fname: &str, why: &str) -> Status {
        if self.mode == Mode::Fatal {
            return Status::Error;
        }
        self.refuse(format!("{fname}: {why}"))
    }

    /// Functions behind capability flags that are false.
    pub fn unsupported(&self, call: Call, fname: &str, flag: &str) -> Status {
        if let Err(s) = self.check(call, fname) {
            return s;
        }
        self.refuse(format!("{fname}: not supported ({flag} is false in modelDescription.xml)"))
    }
}
