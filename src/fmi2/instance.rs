//! One FMU instance and all of its behaviour, in safe Rust. `ffi.rs` only converts pointers
//! into the slices and strings taken here.
//!
//! The instance owns its variable table, parameters, inputs and (after initialisation) a
//! [`Simulation`]; there is no state outside it, so instances in different threads are
//! independent and the library can be unloaded at any time.

use super::logger::{Logger, Status};
use super::state_machine::{Call, Mode, allowed};
use super::variables::{Base, N_INPUTS, Role, Start, Table, Variable, fnv1a_64};
use crate::Simulation;
use crate::error::Error as ModelError;
use crate::input_stage::POSE_CHANNELS;
use crate::params::{FieldKind, InputSource, Params, Value};
use std::path::PathBuf;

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

/// The most evaluations of the dynamics one fmi2DoStep may take (a few seconds of work): a
/// step that needs more ends in fmi2Discard naming the cause, instead of not returning. The
/// default walking cycle takes 31,000 of them (a sixtieth) in one step.
pub const STEP_EVALUATIONS_MAX: u64 = 2_000_000;

/// Serialized FMU state layout: magic, version, GUID, payload length, payload, FNV-1a 64.
const STATE_MAGIC: &[u8; 8] = b"TWFMUST\0";
const STATE_VERSION: u32 = 5;

fn percent_decode(s: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s.get(i + 1..i + 3).ok_or_else(|| format!("truncated percent escape in \"{s}\""))?;
            let v = u8::from_str_radix(hex, 16).map_err(|_| format!("bad percent escape %{hex} in \"{s}\""))?;
            if v == 0 {
                return Err(format!("percent escape %00 (a NUL byte) in \"{s}\": no file name holds one"));
            }
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("resource location \"{s}\" is not UTF-8 after percent-decoding"))
}

/// fmuResourceLocation as a directory. Accepts `file:///abs`, `file:/abs`,
/// `file://localhost/abs`, the sloppy `file:////abs`, a trailing slash and percent-encoding.
pub fn parse_resource_location(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| format!("resource location \"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority form: empty or localhost, then an absolute path.
        let (authority, path) = match after.find('/') {
            Some(k) => (&after[..k], &after[k..]),
            None => (after, ""),
        };
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location \"{uri}\" names host \"{authority}\"; only local files are supported"
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location \"{uri}\" has no absolute path"));
    }
    let mut p = percent_decode(path)?;
    while p.starts_with("//") {
        p.remove(0);
    }
    while p.len() > 1 && p.ends_with('/') {
        p.pop();
    }
    Ok(PathBuf::from(p))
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

    /// A new simulation of `params` from `start_time`, its gait plan checked (when `check`)
    /// unless the cached plan is the same plan, in which case that plan is taken as is.
    fn simulation_for(&self, params: &Params, start_time: f64, check: bool) -> Result<Simulation, ModelError> {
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
    fn build_sim(&self) -> Result<Simulation, ModelError> {
        self.params.validate()?;
        let mut sim = self.simulation_for(&self.params, self.start_time, true)?;
        let offset = match self.params.input.source {
            InputSource::Gait => None,
            InputSource::PoseTargets => Some(0),
            InputSource::JointAngles => Some(POSE_CHANNELS),
        };
        if let Some(off) = offset {
            let n = sim.input.filter().map_or(0, |f| f.u.len());
            let t = sim.time();
            for k in 0..n {
                sim.input.set_target(k, self.inputs[off + k], t)?;
            }
        }
        Ok(sim)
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

    /// For a failure that names no parameter or input: the ones that can cause it, so that the
    /// message a host logs says what to change.
    fn culprits(&self, e: &ModelError) -> String {
        match e {
            ModelError::Unreachable { leg, .. } => match self.params.input.source {
                InputSource::PoseTargets => format!(
                    "; the target comes from the inputs input.body.{{x,y,z,roll,pitch,yaw}} and input.foot[{leg}].{{x,y,z}} (after the filter, input.filter_frequency); check them against leg {leg}'s reach"
                ),
                _ => format!(
                    "; the target comes from the gait plan: check gait.body_height, gait.stance_radius, gait.step_length, gait.step_height, gait.body_shift, wheel.radius and leg[{leg}].mount.*, leg[{leg}].link[*].dh.*"
                ),
            },
            ModelError::Integration { .. } => {
                let s = &self.params.solver;
                format!(
                    "; the integrator's settings: solver.method = {}, solver.rtol = {:e}, solver.atol = {:e}, solver.min_step = {:e}, solver.max_step = {:e}, solver.fixed_step = {:e}, solver.sliding = {}, solver.settle = {}; the ground: contact.k = {:e}, contact.c1 = {:e}, contact.c2 = {:e}",
                    crate::params::METHOD_CHOICES[s.method as usize],
                    s.rtol,
                    s.atol,
                    s.min_step,
                    s.max_step,
                    s.fixed_step,
                    s.sliding,
                    s.settle,
                    self.params.contact.k,
                    self.params.contact.c1,
                    self.params.contact.c2
                )
            }
            _ => String::new(),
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

    // ---- stepping ----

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
        let solver = self.params.solver;
        if solver.method == crate::params::Method::Rk4 {
            // RK4's work is known before any of it is done.
            let steps = ((t_end - t) / solver.fixed_step).ceil();
            if 4.0 * steps > STEP_EVALUATIONS_MAX as f64 {
                let cause = format!(
                    "the step from t = {t} s to {t_end} s needs {steps:e} RK4 steps of solver.fixed_step = {:e} s, over the cap of {STEP_EVALUATIONS_MAX} evaluations of the dynamics per fmi2DoStep; take shorter communication steps or a longer solver.fixed_step",
                    solver.fixed_step
                );
                return self.discard(t, &cause);
            }
        }
        let Some(sim) = self.sim.as_mut() else { return Status::Error };
        sim.model.budget.arm(STEP_EVALUATIONS_MAX);
        let r = sim.advance_to(t_end);
        let capped = sim.model.budget.disarm();
        self.outputs_valid = false;
        match r {
            Ok(()) => {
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

    // ---- FMU state ----

    pub fn snapshot(&self) -> Result<Snapshot, Status> {
        self.check(Call::GetFmuState, "fmi2GetFMUstate")?;
        Ok(Snapshot {
            mode: self.mode,
            params: self.params,
            inputs: self.inputs,
            start_time: self.start_time,
            stop_time: self.stop_time,
            sim: if matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
                None
            } else {
                self.sim.clone()
            },
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
        })
    }

    pub fn restore(&mut self, s: &Snapshot) -> Status {
        if let Err(st) = self.check(Call::UseFmuState, "fmi2SetFMUstate") {
            return st;
        }
        self.mode = s.mode;
        self.params = s.params;
        self.inputs = s.inputs;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.sim = s.sim.clone();
        self.last_successful_time = s.last_successful_time;
        self.terminated = s.terminated;
        self.outputs_valid = false;
        self.logger
            .log(Status::Ok, &format!("fmi2SetFMUstate: state {} at t = {}", s.mode.name(), self.current_time()));
        Status::Ok
    }

    pub fn register_state(&mut self, addr: usize) {
        self.states.push(addr);
    }
    pub fn owns_state(&self, addr: usize) -> bool {
        self.states.contains(&addr)
    }
    pub fn unregister_state(&mut self, addr: usize) -> bool {
        match self.states.iter().position(|&a| a == addr) {
            Some(i) => {
                self.states.swap_remove(i);
                true
            }
            None => false,
        }
    }
    /// States still alive when the instance is freed (the host forgot them).
    pub fn take_states(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.states)
    }

    pub fn check_use_state(&self, fname: &str) -> Result<(), Status> {
        self.check(Call::UseFmuState, fname)
    }

    pub fn refuse_pub(&self, msg: impl AsRef<str>) -> Status {
        self.refuse(msg)
    }

    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        let mut p = Vec::with_capacity(1024);
        p.push(s.mode.to_u8());
        put_f64(&mut p, s.start_time);
        p.push(s.stop_time.is_some() as u8);
        put_f64(&mut p, s.stop_time.unwrap_or(0.0));
        put_f64(&mut p, s.last_successful_time);
        p.push(s.terminated as u8);
        for x in s.inputs {
            put_f64(&mut p, x);
        }
        for f in &self.table.fields {
            match f.get(&s.params) {
                Value::Real(x) => {
                    p.push(0);
                    put_f64(&mut p, x);
                }
                Value::Int(n) => {
                    p.push(1);
                    p.extend_from_slice(&n.to_le_bytes());
                }
                Value::Bool(b) => {
                    p.push(2);
                    p.extend_from_slice(&(b as u64).to_le_bytes());
                }
            }
        }
        match &s.sim {
            None => p.push(0),
            Some(sim) => {
                p.push(1);
                put_state(&mut p, &sim.state);
                put_f64(&mut p, sim.integrator.next_step());
                match sim.input.filter() {
                    None => p.push(0),
                    Some(f) => {
                        p.push(1);
                        put_f64(&mut p, f.omega);
                        put_f64(&mut p, f.t0);
                        p.extend_from_slice(&(f.x.len() as u32).to_le_bytes());
                        for v in f.x.iter().chain(&f.xd).chain(&f.u) {
                            put_f64(&mut p, *v);
                        }
                    }
                }
                // Dense output: the integrator's last step (its cache is recomputed on demand).
                match &sim.dense {
                    None => p.push(0),
                    Some(d) => {
                        p.push(1);
                        put_state(&mut p, &d.step.y0);
                        put_state(&mut p, &d.step.y1);
                        put_rate(&mut p, &d.step.k1);
                        put_rate(&mut p, &d.step.k2);
                        put_rate(&mut p, &d.step.k3);
                        p.push(d.step.hermite as u8);
                        put_f64(&mut p, d.step.h);
                        p.push(d.step.seeds_secant as u8);
                    }
                }
                // The gait's plan as its replans left it (it depends on the states measured at
                // the replan times, so it cannot be rebuilt from the parameters alone).
                match sim.input.gait() {
                    None => p.push(0),
                    Some(g) => {
                        p.push(1);
                        let v = g.to_f64s();
                        p.extend_from_slice(&(v.len() as u64).to_le_bytes());
                        for x in v {
                            put_f64(&mut p, x);
                        }
                    }
                }
            }
        }
        let guid = self.table.guid.as_bytes();
        let mut out = Vec::with_capacity(p.len() + 64);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid);
        out.extend_from_slice(&(p.len() as u64).to_le_bytes());
        out.extend_from_slice(&p);
        let sum = fnv1a_64(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Inverse of [`serialize`](Self::serialize); any damage gives a message, never a
    /// half-built state.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        if bytes.len() < STATE_MAGIC.len() + 8 + 8 + 8 {
            return Err(format!("{} bytes are too few for an FMU state", bytes.len()));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader { b: body, at: 0 };
        if r.take(8)? != STATE_MAGIC {
            return Err("not a TriWheel FMU state (format tag missing)".into());
        }
        let version = r.u32()?;
        if version != STATE_VERSION {
            return Err(format!("FMU state format version {version}, this binary reads {STATE_VERSION}"));
        }
        let glen = r.u32()? as usize;
        let guid = r.take(glen)?;
        if guid != self.table.guid.as_bytes() {
            return Err(format!(
                "FMU state is from another build (GUID {}, this binary {})",
                String::from_utf8_lossy(guid),
                self.table.guid
            ));
        }
        let plen = r.u64()? as usize;
        if plen != body.len() - r.at {
            return Err(format!("FMU state payload is {} bytes, header says {plen}", body.len() - r.at));
        }
        if fnv1a_64(body).to_le_bytes() != sum {
            return Err("FMU state checksum mismatch (bytes altered)".into());
        }
        let mode = Mode::from_u8(r.u8()?).ok_or("bad state-machine state")?;
        let start_time = r.f64()?;
        let has_stop = r.flag("the stop-time flag")?;
        let stop = r.f64()?;
        let last_successful_time = r.f64()?;
        let terminated = r.flag("the terminated flag")?;
        let mut inputs = [0.0; N_INPUTS];
        for x in &mut inputs {
            *x = r.f64()?;
        }
        let mut params = Params::default();
        for f in &self.table.fields {
            let tag = r.u8()?;
            let raw = r.take(8)?;
            let raw: [u8; 8] = raw.try_into().map_err(|_| "short value")?;
            let v = match (tag, f.kind) {
                (0, FieldKind::Real) => Value::Real(f64::from_le_bytes(raw)),
                (1, FieldKind::Int { .. } | FieldKind::Choice(_)) => Value::Int(i64::from_le_bytes(raw)),
                (2, FieldKind::Bool) => match u64::from_le_bytes(raw) {
                    b @ (0 | 1) => Value::Bool(b == 1),
                    b => return Err(format!("parameter {} is the Boolean {b} in the FMU state", f.name)),
                },
                _ => return Err(format!("parameter {} has the wrong kind in the FMU state", f.name)),
            };
            f.set(&mut params, v).map_err(|e| e.to_string())?;
        }
        let sim = if r.flag("the simulation flag")? {
            let state = read_state(&mut r)?;
            let h_next = r.f64()?;
            // The plan was checked when the state's instance was initialised; a target out of
            // reach is found as a typed error when the run gets there.
            params.validate().map_err(|e| format!("refused: {e}"))?;
            let mut sim = self
                .simulation_for(&params, start_time, false)
                .map_err(|e| format!("rebuilding the simulation: {e}"))?;
            sim.state = state;
            sim.integrator.as_dyn().set_next_step(h_next);
            let has_filter = r.flag("the filter flag")?;
            match (has_filter, sim.input.filter_mut()) {
                (false, None) => {}
                (true, Some(f)) => {
                    let omega = r.f64()?;
                    if omega.to_bits() != f.omega.to_bits() {
                        return Err(format!(
                            "refused: the target filter's frequency {omega} rad/s is not input.filter_frequency's {} rad/s",
                            f.omega
                        ));
                    }
                    f.t0 = r.f64()?;
                    let n = r.u32()? as usize;
                    if n != f.x.len() {
                        return Err(format!("FMU state has {n} filter channels, the model {}", f.x.len()));
                    }
                    for k in 0..n {
                        f.x[k] = r.f64()?;
                    }
                    for k in 0..n {
                        f.xd[k] = r.f64()?;
                    }
                    for k in 0..n {
                        f.u[k] = r.f64()?;
                    }
                }
                _ => return Err("FMU state's input filter does not match input.source".into()),
            }
            if r.flag("the dense-output flag")? {
                let (y0, y1) = (read_state(&mut r)?, read_state(&mut r)?);
                let (k1, k2, k3) = (read_rate(&mut r)?, read_rate(&mut r)?, read_rate(&mut r)?);
                let hermite = r.flag("the Hermite flag")?;
                let h = r.f64()?;
                let seeds_secant = r.flag("the secant flag")?;
                sim.dense = Some(crate::simulation::DenseAhead {
                    step: crate::integrator::DenseStep { y0, y1, k1, k2, k3, h, hermite, seeds_secant },
                    cache: None,
                });
            }
            let has_gait = r.flag("the gait flag")?;
            let params_now = *sim.params();
            match (has_gait, sim.input.gait_mut()) {
                (false, None) => {}
                (true, Some(g)) => {
                    let n = r.u64()? as usize;
                    if n > (body.len() - r.at) / 8 {
                        return Err(format!("FMU state's gait plan claims {n} numbers, more than the state holds"));
                    }
                    let mut v = Vec::with_capacity(n);
                    for _ in 0..n {
                        v.push(r.f64()?);
                    }
                    g.restore_f64s(&params_now, &v)
                        .ok_or("refused: the FMU state's gait plan is not a plan of this gait")?;
                }
                _ => return Err("FMU state's gait plan does not match input.source".into()),
            }
            Some(sim)
        } else {
            None
        };
        if r.at != body.len() {
            return Err(format!("{} unexpected bytes at the end of the FMU state", body.len() - r.at));
        }
        if !has_stop && stop.to_bits() != 0 {
            return Err("refused: a stop time is stored but not flagged".into());
        }
        let snap = Snapshot {
            mode,
            params,
            inputs,
            start_time,
            stop_time: has_stop.then_some(stop),
            sim,
            last_successful_time,
            terminated,
        };
        super::state_checks::check_snapshot(&snap, &self.table)?;
        Ok(snap)
    }
}

fn put_f64(p: &mut Vec<u8>, x: f64) {
    p.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// time, position, quaternion (w x y z), twist (w, v), the two work integrals: 16 doubles.
fn put_state(p: &mut Vec<u8>, st: &crate::state::State) {
    let q = st.base.rot.quaternion();
    let (w, v) = (&st.base.twist.w, &st.base.twist.v);
    for x in [
        st.time,
        st.base.pos.x,
        st.base.pos.y,
        st.base.pos.z,
        q.w,
        q.i,
        q.j,
        q.k,
        w.x,
        w.y,
        w.z,
        v.x,
        v.y,
        v.z,
        st.work_actuators,
        st.work_contact,
    ] {
        put_f64(p, x);
    }
}

fn read_state(r: &mut Reader) -> Result<crate::state::State, String> {
    let mut v = [0.0; 16];
    for x in &mut v {
        *x = r.f64()?;
    }
    let st = crate::state::State {
        time: v[0],
        base: crate::dynamics::BaseState {
            pos: nalgebra::Vector3::new(v[1], v[2], v[3]),
            rot: nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(v[4], v[5], v[6], v[7])),
            twist: crate::spatial::Motion {
                w: nalgebra::Vector3::new(v[8], v[9], v[10]),
                v: nalgebra::Vector3::new(v[11], v[12], v[13]),
            },
        },
        work_actuators: v[14],
        work_contact: v[15],
    };
    Ok(st)
}

/// The 12 tangent components and the two powers of a state rate: 14 doubles.
fn put_rate(p: &mut Vec<u8>, k: &crate::state::StateRate) {
    for x in k.to_vec12().iter().chain([k.power_actuators, k.power_contact].iter()) {
        put_f64(p, *x);
    }
}

fn read_rate(r: &mut Reader) -> Result<crate::state::StateRate, String> {
    let mut v = nalgebra::SVector::<f64, 12>::zeros();
    for k in 0..12 {
        v[k] = r.f64()?;
    }
    let (pa, pc) = (r.f64()?, r.f64()?);
    Ok(crate::state::StateRate::from_vec12(&v, pa, pc))
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len()).ok_or("FMU state is truncated")?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// A Boolean byte: 0 or 1, anything else is damage.
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            b @ (0 | 1) => Ok(b == 1),
            b => Err(format!("refused: {what} is {b} in the FMU state, not 0 or 1")),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().map_err(|_| "short")?))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().map_err(|_| "short")?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations() {
        for (uri, want) in [
            ("file:///tmp/a/resources", "/tmp/a/resources"),
            ("file:///tmp/a/resources/", "/tmp/a/resources"),
            ("file:/tmp/a/resources", "/tmp/a/resources"),
            ("file://localhost/tmp/a/resources", "/tmp/a/resources"),
            ("file:////tmp/a/resources", "/tmp/a/resources"),
            ("file:///tmp/my%20fmu/res%25ources", "/tmp/my fmu/res%ources"),
        ] {
            assert_eq!(parse_resource_location(uri).unwrap(), PathBuf::from(want), "{uri}");
        }
        for bad in [
            "http://x/y",
            "file://server/share",
            "file:relative",
            "file:///a%zz",
            "/tmp/x",
            "file:///tmp/a%00b/resources",
        ] {
            assert!(parse_resource_location(bad).is_err(), "{bad}");
        }
    }
}
