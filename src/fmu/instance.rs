//! One FMU instance and all of its behaviour, in safe Rust. The C ABI (`ffi.rs` and `ffi/`)
//! only converts pointers into the slices and strings taken here.
//!
//! The instance owns its variable table, parameters, inputs and (after initialisation) a
//! [`Simulation`]; there is no state outside it, so instances in different threads are
//! independent and the library can be unloaded at any time.
//!
//! This file has the instance and its life cycle. Child modules add the rest to
//! `impl Instance`, one part each: getting and setting values (`instance/values.rs`), building
//! the simulation and naming the parameters a failure points to (`instance/build.rs`), fmi2DoStep and the status queries (`instance/stepping.rs`)
//! and the FMU-state calls (`instance/fmu_state.rs`). The serialized state's layout is
//! `state_format.rs`, the resource URI `resource_uri.rs`.

use crate::fmu::Standard;
use crate::fmu::logger::{Logger, Status};
use crate::fmu::state_machine::{Call, Mode, allowed, exists};
use crate::fmu::variables::{N_INPUTS, Start, Table, Variable};
use crate::params::Params;
use crate::simulation::{PlanCache, Simulation};
use std::path::PathBuf;

mod build;
mod fmu_state;
mod stepping;
mod strings;
mod values;

pub use stepping::{STEP_EVALUATIONS_MAX, StepEnd};

pub struct Instance {
    /// The standard of the C ABI this instance was made by: its functions' names, its state
    /// table, its typed accessors.
    standard: Standard,
    table: Table,
    logger: Logger,
    mode: Mode,
    params: Params,
    inputs: [f64; N_INPUTS],
    /// `input.mode` ([`crate::fmu::variables::MODE_INPUT_CHOICES`]).
    mode_input: i64,
    start_time: f64,
    stop_time: Option<f64>,
    /// Present from fmi2ExitInitializationMode on; in initialisation mode a tentative one is
    /// built on demand to answer GetReal of outputs, and dropped when anything is set.
    sim: Option<Simulation>,
    last_successful_time: f64,
    terminated: bool,
    /// The outputs at the current time; a step computes all but the bookkeeping's (None), the
    /// first GetReal of one of those computes them all.
    outputs: Vec<Option<f64>>,
    outputs_valid: bool,
    resources: Option<PathBuf>,
    /// `terrain.file` as the host set it ("" for none); `params.terrain.map` is its map's
    /// content hash (`instance/strings.rs`).
    terrain_file: String,
    /// The strings the last fmi2GetString handed out, alive until the next one.
    strings: Vec<std::ffi::CString>,
    /// Addresses of the FMU states this instance handed out, so a foreign or freed pointer
    /// is refused instead of dereferenced.
    states: Vec<usize>,
    /// The last initial gait plan found reachable: a host that resets the instance and
    /// initialises it again with the very same parameters does not plan the walk again (about
    /// 10 ms, a seventh of the default run). A cache, not FMU state: it survives fmi2Reset.
    /// In a cell because the outputs of initialisation mode build a simulation behind `&self`.
    plans: std::cell::RefCell<PlanCache>,
}

impl Instance {
    /// fmi2Instantiate or fmi3InstantiateCoSimulation without the pointers: `token` is the
    /// GUID or instantiation token, `resources` the resource directory as the C ABI found it
    /// (a URI for FMI 2.0, a path for FMI 3.0; an error the reason it could not be used). On
    /// failure the reason has been logged.
    pub fn instantiate(
        standard: Standard,
        name: Option<&str>,
        token: Option<&str>,
        resources: Result<Option<PathBuf>, String>,
        logger: Logger,
    ) -> Option<Instance> {
        let table = Table::new();
        let fname = standard.name("fmi2Instantiate");
        let token_name = match standard {
            Standard::Fmi2 => "fmuGUID",
            Standard::Fmi3 => "instantiationToken",
        };
        let fail = |msg: String| {
            logger.log_always(Status::Error, &format!("{fname}: {msg}"));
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
        match token {
            Some(g) if g == table.guid => {}
            Some(g) => {
                fail(format!(
                    "{token_name} \"{g}\" does not match this binary's \"{}\" (modelDescription.xml and binary are from different builds)",
                    table.guid
                ));
                return None;
            }
            None => {
                fail(format!("{token_name} is NULL"));
                return None;
            }
        }
        let resources = match resources {
            Ok(r) => r,
            Err(e) => {
                // Only a relative terrain.file reads the resources, so a location we cannot use
                // is no reason to refuse the instance (such a name is refused when set).
                logger.log(
                    Status::Warning,
                    &format!("{fname}: {e}; ignored (a relative terrain.file cannot be resolved without it)"),
                );
                None
            }
        };
        let inputs = table.input_start;
        let inst = Instance {
            standard,
            table,
            logger,
            mode: Mode::Instantiated,
            params: Params::default(),
            inputs,
            mode_input: 0,
            start_time: 0.0,
            stop_time: None,
            sim: None,
            last_successful_time: 0.0,
            terminated: false,
            outputs: Vec::new(),
            outputs_valid: false,
            resources,
            terrain_file: String::new(),
            strings: Vec::new(),
            states: Vec::new(),
            plans: std::cell::RefCell::default(),
        };
        let res = inst
            .resources
            .as_ref()
            .map_or_else(|| "no resource directory".to_string(), |p| format!("resource directory {}", p.display()));
        inst.logger.log(Status::Ok, &format!("{fname}: instance \"{}\" ready, {res}", name.unwrap_or("")));
        Some(inst)
    }

    pub fn standard(&self) -> Standard {
        self.standard
    }

    /// The name of the FMI 2.0 function `fmi2_name` in this instance's standard, for messages.
    pub fn fname(&self, fmi2_name: &'static str) -> std::borrow::Cow<'static, str> {
        self.standard.name(fmi2_name)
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
        if allowed(self.standard, call, self.mode) {
            Ok(())
        } else if self.mode == Mode::Fatal {
            Err(Status::Error)
        } else if !exists(self.standard, call) {
            Err(self.refuse(format!(
                "{fname}: not available in this FMU (Co-Simulation without event mode, clocks or configuration)"
            )))
        } else {
            Err(self.refuse(format!("{fname}: not allowed in state {}", self.mode_name())))
        }
    }

    /// The current state's name in this instance's standard.
    pub fn mode_name(&self) -> &'static str {
        self.standard.mode_name(self.mode)
    }

    /// A panic was caught at the C boundary: nothing about the instance can be trusted now.
    pub fn poison(&mut self, fname: &str) {
        self.mode = Mode::Fatal;
        self.logger
            .log(Status::Fatal, &format!("{fname}: internal error (panic); the instance cannot be used any more"));
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.check(Call::SetDebugLogging, &self.fname("fmi2SetDebugLogging")) {
            return s;
        }
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.refuse(format!("{}: {e}", self.fname("fmi2SetDebugLogging"))),
        }
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        let fname = self.fname("fmi2SetupExperiment");
        if let Err(s) = self.check(Call::SetupExperiment, &fname) {
            return s;
        }
        self.experiment(&fname, tolerance, start, stop)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        let fname = self.fname("fmi2EnterInitializationMode");
        if let Err(s) = self.check(Call::EnterInitializationMode, &fname) {
            return s;
        }
        self.mode = Mode::InitializationMode;
        self.logger.log(Status::Ok, &fname);
        Status::Ok
    }

    /// fmi3EnterInitializationMode: FMI 2.0's fmi2SetupExperiment and
    /// fmi2EnterInitializationMode in one call.
    pub fn enter_initialization_mode_with(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        let fname = self.fname("fmi2EnterInitializationMode");
        if let Err(s) = self.check(Call::EnterInitializationMode, &fname) {
            return s;
        }
        match self.experiment(&fname, tolerance, start, stop) {
            Status::Ok => {
                self.mode = Mode::InitializationMode;
                self.logger.log(Status::Ok, &format!("{fname}: start time {start}"));
                Status::Ok
            }
            refused => refused,
        }
    }

    /// The experiment's times (and the tolerance, which is only noted), checked.
    fn experiment(&mut self, fname: &str, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() {
            return self.refuse(format!("{fname}: startTime = {start} must be finite"));
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return self.refuse(format!("{fname}: stopTime = {stop} must be finite and >= startTime = {start}"));
        }
        if let Some(t) = tolerance {
            // The integrator's tolerances are parameters (solver.rtol, solver.atol) so that a
            // run is reproducible from its parameters alone; the master's is only noted.
            self.logger
                .log(Status::Ok, &format!("{fname}: tolerance {t} ignored; set solver.rtol/solver.atol instead"));
        }
        self.start_time = start;
        self.stop_time = stop;
        self.sim = None;
        self.outputs_valid = false;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::ExitInitializationMode, &self.fname("fmi2ExitInitializationMode")) {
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
                self.logger.log(
                    Status::Ok,
                    &format!("{}: start time {}", self.fname("fmi2ExitInitializationMode"), self.start_time),
                );
                let warnings = self.params.warnings();
                for w in &warnings {
                    self.logger.log(Status::Warning, &format!("{}: {w}", self.fname("fmi2ExitInitializationMode")));
                }
                if warnings.is_empty() { Status::Ok } else { Status::Warning }
            }
            Err(e) => {
                self.mode = Mode::Error;
                self.logger.log(
                    Status::Error,
                    &format!("{}: {e}{}", self.fname("fmi2ExitInitializationMode"), self.culprits(&e)),
                );
                Status::Error
            }
        }
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check(Call::Terminate, &self.fname("fmi2Terminate")) {
            return s;
        }
        self.mode = Mode::Terminated;
        self.logger.log(Status::Ok, &self.fname("fmi2Terminate"));
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check(Call::Reset, &self.fname("fmi2Reset")) {
            return s;
        }
        self.mode = Mode::Instantiated;
        self.params = Params::default();
        self.terrain_file.clear();
        self.inputs = self.table.input_start;
        self.mode_input = 0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.sim = None;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.outputs_valid = false;
        self.logger.reset();
        self.logger.log(
            Status::Ok,
            &format!("{}: back to the state after {}", self.fname("fmi2Reset"), self.fname("fmi2Instantiate")),
        );
        Status::Ok
    }

    /// Accepted in every state, Fatal and StepInProgress included (the standard's table has
    /// no FreeInstance there, but refusing leaks the instance: the host has no other way out).
    pub fn free_instance(&self) {
        self.logger.log(Status::Ok, &format!("{} (state {})", self.fname("fmi2FreeInstance"), self.mode_name()));
    }
}

/// Start value of a variable as the table declares it (used by tests and the docs).
pub fn start_text(v: &Variable) -> String {
    match v.start {
        Some(Start::Real(x)) => format!("{x:?}"),
        Some(Start::Integer(n)) => n.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        Some(Start::String(t)) => format!("{t:?}"),
        None => String::new(),
    }
}
