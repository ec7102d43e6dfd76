//! One FMU instance and all of its behaviour, in safe Rust. `ffi.rs` only converts pointers
//! into the slices and strings taken here.
//!
//! The instance owns its variable table, parameters, inputs and (after initialisation) a
//! [`Simulation`]; there is no state outside it, so instances in different threads are
//! independent and the library can be unloaded at any time.
//!
//! This file has the instance, its life cycle and get/set. Child modules add the rest to
//! `impl Instance`, one part each: building the simulation and naming the parameters a failure
//! points to (`instance/build.rs`), fmi2DoStep and the status queries (`instance/stepping.rs`)
//! and the FMU-state calls (`instance/fmu_state.rs`). The serialized state's layout is
//! `state_format.rs`, the resource URI `resource_uri.rs`.

use super::logger::{Logger, Status};
use super::state_machine::{Call, Mode, allowed};
use super::variables::{Base, N_INPUTS, Role, Start, Table, Variable};
use crate::Simulation;
use crate::input_stage::POSE_CHANNELS;
use crate::params::{InputSource, Params, Value};
use std::path::PathBuf;

mod build;
mod fmu_state;
mod stepping;

pub use super::resource_uri::parse_resource_location;
pub use stepping::STEP_EVALUATIONS_MAX;

/// Relative tolerance for comparing times given by the host with ours: masters accumulate
/// step sizes and drift by a few ulps (fmpy at 60 Hz), which must not fail a step, while a
/// real mismatch (a skipped or repeated step) is many orders larger.
pub(super) fn time_tol(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Everything the next step depends on: restoring it and stepping gives bit-identical
/// results (the simulation itself is a complete snapshot by construction).
#[derive(Clone)]
pub struct Snapshot {
    pub(super) mode: Mode,
    pub(super) params: Params,
    pub(super) inputs: [f64; N_INPUTS],
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) sim: Option<Simulation>,
    pub(super) last_successful_time: f64,
    pub(super) terminated: bool,
}

pub struct Instance {
    table: Table,
    logger: Logger,
    mode: Mode,
    params: Params,
    inputs: [f64; N_INPUTS],
    start_time: f64,
    stop_time: Option<f64>,
    /// Present from fmi2ExitInitializationMode on; in initialisation mode a tentative one is
    /// built on demand to answer GetReal of outputs, and dropped when anything is set.
    sim: Option<Simulation>,
    last_successful_time: f64,
    terminated: bool,
    outputs: Vec<f64>,
    outputs_valid: bool,
    resources: Option<PathBuf>,
    /// Addresses of the FMU states this instance handed out, so a foreign or freed pointer
    /// is refused instead of dereferenced.
    states: Vec<usize>,
    /// Parameters and start time of the last gait plan found reachable, and that initial
    /// plan: a host that resets the instance, or restores a state, with the very same
    /// parameters does not plan the walk again (about 10 ms, a seventh of the default run);
    /// with parameters that differ only in the solver or the clamp it plans but skips the
    /// check. A cache, not FMU state: it survives fmi2Reset.
    plan_checked: std::cell::RefCell<Option<(Params, f64, Option<crate::gait::Gait>)>>,
}

impl Instance {
    /// fmi2Instantiate without the pointers. On failure the reason has been logged.
    pub fn instantiate(
        name: Option<&str>,
        co_simulation: bool,
        guid: Option<&str>,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> Option<Instance> {
        let table = Table::new();
        let fail = |msg: String| {
            logger.log_always(Status::Error, &format!("fmi2Instantiate: {msg}"));
        };
        match name {
            None => {
                fail("instanceName is NULL or not UTF-8".into());
                return None;
            }
            Some(n) if n.trim().is_empty() => {
                fail("instanceName is empty".into());
                return None;
            }
            _ => {}
        }
        if !co_simulation {
            fail("fmuType is not fmi2CoSimulation; this FMU implements Co-Simulation only".into());
            return None;
        }
        match guid {
            Some(g) if g == table.guid => {}
            Some(g) => {
                fail(format!(
                    "fmuGUID \"{g}\" does not match this binary's \"{}\" (modelDescription.xml and binary are from different builds)",
                    table.guid
                ));
                return None;
            }
            None => {
                fail("fmuGUID is NULL".into());
                return None;
            }
        }
        let resources = match resource_location {
            None => None,
            Some(uri) => match parse_resource_location(uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    // The model reads no resources, so a location we cannot parse is no
                    // reason to refuse the instance.
                    logger
                        .log(Status::Warning, &format!("fmi2Instantiate: {e}; ignored (the model uses no resources)"));
                    None
                }
            },
        };
        let inputs = table.input_start;
        let inst = Instance {
            table,
            logger,
            mode: Mode::Instantiated,
            params: Params::default(),
            inputs,
            start_time: 0.0,
            stop_time: None,
            sim: None,
            last_successful_time: 0.0,
            terminated: false,
            outputs: Vec::new(),
            outputs_valid: false,
            resources,
            states: Vec::new(),
            plan_checked: std::cell::RefCell::new(None),
        };
        let res = inst
            .resources
            .as_ref()
            .map_or_else(|| "no resource directory".to_string(), |p| format!("resource directory {}", p.display()));
        inst.logger.log(Status::Ok, &format!("fmi2Instantiate: instance \"{}\" ready, {res}", name.unwrap_or("")));
        Some(inst)
    }

    pub fn guid(&self) -> &str {
        &self.table.guid
    }
    pub fn mode(&self) -> Mode {
        self.mode
    }
    pub fn resources(&self) -> Option<&PathBuf> {
        self.resources.as_ref()
    }
    pub fn table(&self) -> &Table {
        &self.table
    }

    pub fn log(&self, status: Status, msg: &str) {
        self.logger.log(status, msg);
    }

    /// Logs and returns fmi2Error (mode unchanged: a refused call does not break the instance).
    fn refuse(&self, msg: impl AsRef<str>) -> Status {
        self.logger.log(Status::Error, msg.as_ref());
        Status::Error
    }

    pub fn refuse_pub(&self, msg: impl AsRef<str>) -> Status {
        self.refuse(msg)
    }

    /// The state-table check every entry point starts with.
    pub fn check(&self, call: Call, fname: &str) -> Result<(), Status> {
        if allowed(call, self.mode) {
            Ok(())
        } else if self.mode == Mode::Fatal {
            Err(Status::Error)
        } else {
            Err(self.refuse(format!("{fname}: not allowed in state {}", self.mode.name())))
        }
    }

    /// A panic was caught at the C boundary: nothing about the instance can be trusted now.
    pub fn poison(&mut self, fname: &str) {
        self.mode = Mode::Fatal;
        self.logger
            .log(Status::Fatal, &format!("{fname}: internal error (panic); the instance cannot be used any more"));
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.check(Call::SetDebugLogging, "fmi2SetDebugLogging") {
            return s;
        }
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.refuse(e),
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if let Err(s) = self.check(Call::SetupExperiment, "fmi2SetupExperiment") {
            return s;
        }
        if !start.is_finite() {
            return self.refuse(format!("fmi2SetupExperiment: startTime = {start} must be finite"));
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return self
                .refuse(format!("fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = {start}"));
        }
        if let Some(t) = tolerance {
            // The integrator's tolerances are parameters (solver.rtol, solver.atol) so that a
            // run is reproducible from its parameters alone; the master's is only noted.
            self.logger.log(
                Status::Ok,
                &format!("fmi2SetupExperiment: tolerance {t} ignored; set solver.rtol/solver.atol instead"),
            );
        }
        self.start_time = start;
        self.stop_time = stop;
        self.sim = None;
        self.outputs_valid = false;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::EnterInitializationMode, "fmi2EnterInitializationMode") {
            return s;
        }
        self.mode = Mode::InitializationMode;
        self.logger.log(Status::Ok, "fmi2EnterInitializationMode");
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::ExitInitializationMode, "fmi2ExitInitializationMode") {
            return s;
        }
        let sim = match self.sim.take() {
            Some(s) => Ok(s),
            None => self.build_sim(),
        };
        match sim {
            Ok(s) => {
                self.last_successful_time = s.time();
                self.sim = Some(s);
                self.outputs_valid = false;
                self.mode = Mode::StepComplete;
                self.logger.log(Status::Ok, &format!("fmi2ExitInitializationMode: start time {}", self.start_time));
                let warnings = self.params.warnings();
                for w in &warnings {
                    self.logger.log(Status::Warning, &format!("fmi2ExitInitializationMode: {w}"));
                }
                if warnings.is_empty() { Status::Ok } else { Status::Warning }
            }
            Err(e) => {
                self.mode = Mode::Error;
                self.logger.log(Status::Error, &format!("fmi2ExitInitializationMode: {e}{}", self.culprits(&e)));
                Status::Error
            }
        }
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check(Call::Terminate, "fmi2Terminate") {
            return s;
        }
        self.mode = Mode::Terminated;
        self.logger.log(Status::Ok, "fmi2Terminate");
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check(Call::Reset, "fmi2Reset") {
            return s;
        }
        self.mode = Mode::Instantiated;
        self.params = Params::default();
        self.inputs = self.table.input_start;
        self.start_time = 0.0;
        self.stop_time = None;
        self.sim = None;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.outputs_valid = false;
        self.logger.reset();
        self.logger.log(Status::Ok, "fmi2Reset: back to the state after fmi2Instantiate");
        Status::Ok
    }

    /// Accepted in every state, Fatal and StepInProgress included (the standard's table has
    /// no FreeInstance there, but refusing leaks the instance: the host has no other way out).
    pub fn free_instance(&self) {
        self.logger.log(Status::Ok, &format!("fmi2FreeInstance (state {})", self.mode.name()));
    }

    // ---- variables ----

    fn variable(&self, base: Base, vr: u32, fname: &str) -> Result<&Variable, Status> {
        self.table
            .lookup(base, vr)
            .ok_or_else(|| self.refuse(format!("{fname}: no {base:?} variable has value reference {vr}")))
    }

    /// Output values at the current time (computed once per time point).
    fn ensure_outputs(&mut self, fname: &str) -> Result<(), Status> {
        if self.outputs_valid {
            return Ok(());
        }
        if self.sim.is_none() {
            match self.build_sim() {
                Ok(s) => self.sim = Some(s),
                Err(e) => return Err(self.refuse(format!("{fname}: outputs cannot be computed: {e}"))),
            }
        }
        let mut out = std::mem::take(&mut self.outputs);
        let r = self.sim.as_ref().map(|s| s.outputs(&mut out));
        self.outputs = out;
        match r {
            Some(Ok(())) => {
                self.outputs_valid = true;
                Ok(())
            }
            Some(Err(e)) => Err(self.refuse(format!("{fname}: {e}"))),
            None => Err(self.refuse(format!("{fname}: no simulation"))),
        }
    }

    fn param_value(&self, k: usize) -> Value {
        self.table.fields[k].get(&self.params)
    }

    fn current_time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, |s| s.time())
    }

    /// Common part of the typed getters: `put` stores one value, or refuses a value of the
    /// wrong kind (a model field whose kind disagrees with the table).
    fn get_values(
        &mut self,
        base: Base,
        fname: &str,
        vrs: &[u32],
        mut put: impl FnMut(usize, Value) -> bool,
    ) -> Status {
        if let Err(s) = self.check(Call::GetVariables, fname) {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let role = match self.variable(base, vr, fname) {
                Ok(v) => v.role,
                Err(s) => return s,
            };
            let value = match role {
                Role::Time => Value::Real(self.current_time()),
                Role::Param(k) => self.param_value(k),
                Role::Input(k) => Value::Real(self.inputs[k]),
                Role::Output(k) => {
                    if let Err(s) = self.ensure_outputs(fname) {
                        return s;
                    }
                    Value::Real(self.outputs[k])
                }
            };
            if !put(i, value) {
                let name = self.table.lookup(base, vr).map_or("?", |v| v.name.as_str());
                return self.refuse(format!("{fname}: {name} has the value {value}, which is not of type {base:?}"));
            }
        }
        Status::Ok
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values(Base::Real, "fmi2GetReal", vrs, |i, v| match v {
            Value::Real(r) => {
                out[i] = r;
                true
            }
            _ => false,
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(Base::Integer, "fmi2GetInteger", vrs, |i, v| match v {
            Value::Int(n) => {
                out[i] = n as i32;
                true
            }
            // Integer outputs come from the model's output vector as whole numbers.
            Value::Real(x) if x.fract() == 0.0 && x.abs() <= i32::MAX as f64 => {
                out[i] = x as i32;
                true
            }
            _ => false,
        })
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(Base::Boolean, "fmi2GetBoolean", vrs, |i, v| match v {
            Value::Bool(b) => {
                out[i] = b as i32;
                true
            }
            // Boolean outputs come from the model's output vector as 0.0 / 1.0.
            Value::Real(x) => {
                out[i] = (x != 0.0) as i32;
                true
            }
            Value::Int(_) => false,
        })
    }

    /// The FMU has no String variables: only the empty request succeeds.
    pub fn get_string(&mut self, vrs: &[u32]) -> Status {
        if let Err(s) = self.check(Call::GetVariables, "fmi2GetString") {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => {
                self.refuse(format!("fmi2GetString: no String variable has value reference {vr} (the FMU has none)"))
            }
        }
    }

    pub fn set_string(&mut self, vrs: &[u32]) -> Status {
        if let Err(s) = self.check(Call::SetVariables, "fmi2SetString") {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => {
                self.refuse(format!("fmi2SetString: no String variable has value reference {vr} (the FMU has none)"))
            }
        }
    }

    /// Whether `var` may be set now (standard section 4.2.4, conditions 1, 3 and 6).
    fn settable(&self, var: &Variable) -> Result<(), String> {
        match (var.role, self.mode) {
            (Role::Time, _) => Err(format!("{} is the independent variable and cannot be set", var.name)),
            (Role::Output(_), _) => Err(format!("{} is an output and cannot be set", var.name)),
            (Role::Input(_), _) => Ok(()),
            (Role::Param(_), Mode::Instantiated | Mode::InitializationMode) => Ok(()),
            (Role::Param(_), _) if var.tunable() => Ok(()),
            (Role::Param(_), m) => Err(format!(
                "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode (state is {})",
                var.name,
                m.name()
            )),
        }
    }

    /// Common part of the typed setters. All values are checked on copies first and taken
    /// together, so a refused call leaves the instance exactly as it was.
    fn set_values(
        &mut self,
        base: Base,
        fname: &str,
        vrs: &[u32],
        value: impl Fn(usize, &Variable) -> Result<Value, String>,
    ) -> Status {
        if let Err(s) = self.check(Call::SetVariables, fname) {
            return s;
        }
        if vrs.is_empty() {
            return Status::Ok;
        }
        let mut params = self.params;
        let mut inputs = self.inputs;
        let mut params_changed = false;
        let mut inputs_changed: Vec<usize> = Vec::new();
        for (i, &vr) in vrs.iter().enumerate() {
            let var = match self.variable(base, vr, fname) {
                Ok(v) => v.clone(),
                Err(s) => return s,
            };
            if let Err(e) = self.settable(&var) {
                return self.refuse(format!("{fname}: {e}"));
            }
            let v = match value(i, &var) {
                Ok(v) => v,
                Err(e) => return self.refuse(format!("{fname}: {} = {e}", var.name)),
            };
            match var.role {
                Role::Param(k) => {
                    if let Err(e) = self.table.fields[k].set(&mut params, v) {
                        return self.refuse(format!("{fname}: {e}"));
                    }
                    params_changed = true;
                }
                Role::Input(k) => {
                    let Value::Real(x) = v else { return self.refuse(format!("{fname}: {} takes a Real", var.name)) };
                    inputs[k] = x;
                    inputs_changed.push(k);
                }
                Role::Time | Role::Output(_) => return self.refuse(format!("{fname}: {} cannot be set", var.name)),
            }
        }
        if self.mode == Mode::StepComplete {
            // Mid-run: tunable parameters must form a valid set now, and targets go straight
            // into the filter at the current time.
            let mut sim = match &self.sim {
                Some(s) => s.clone(),
                None => return self.refuse(format!("{fname}: no simulation")),
            };
            if params_changed && let Err(e) = params.validate().and_then(|_| sim.retune(&params)) {
                return self.refuse(format!("{fname}: {e}"));
            }
            let offset = match params.input.source {
                InputSource::Gait => None,
                InputSource::PoseTargets => Some(0),
                InputSource::JointAngles => Some(POSE_CHANNELS),
            };
            if let Some(off) = offset {
                let n = sim.input.filter().map_or(0, |f| f.u.len());
                let t = sim.time();
                for &k in &inputs_changed {
                    if k >= off
                        && k < off + n
                        && let Err(e) = sim.input.set_target(k - off, inputs[k], t)
                    {
                        return self.refuse(format!("{fname}: {e}"));
                    }
                }
            }
            self.sim = Some(sim);
        } else {
            self.sim = None;
        }
        self.params = params;
        self.inputs = inputs;
        self.outputs_valid = false;
        Status::Ok
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        self.set_values(Base::Real, "fmi2SetReal", vrs, |i, var| {
            let x = values[i];
            match var.range {
                _ if !x.is_finite() => Err(format!("{x}: must be finite")),
                Some(r) if !r.contains(x) => Err(format!("{x:?}: must be in {r} ({})", r.why)),
                _ => Ok(Value::Real(x)),
            }
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values(Base::Integer, "fmi2SetInteger", vrs, |i, var| {
            let x = values[i];
            match (var.min, var.max) {
                (Some(lo), Some(hi)) if !(lo..=hi).contains(&x) => Err(format!("{x}: must be in {lo}..={hi}")),
                _ => Ok(Value::Int(x as i64)),
            }
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values(Base::Boolean, "fmi2SetBoolean", vrs, |i, _| match values[i] {
            0 | 1 => Ok(Value::Bool(values[i] == 1)),
            x => Err(format!("{x}: an fmi2Boolean must be 0 (fmi2False) or 1 (fmi2True)")),
        })
    }
}

/// Start value of a variable as the table declares it (used by tests and the docs).
pub fn start_text(v: &Variable) -> String {
    match v.start {
        Some(Start::Real(x)) => format!("{x:?}"),
        Some(Start::Integer(n)) => n.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        None => String::new(),
    }
}
