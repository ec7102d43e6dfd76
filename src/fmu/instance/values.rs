//! Getting and setting variable values (fmi2Get*/fmi2Set* and fmi3Get*/fmi3Set* of every
//! type): the value-reference lookup, which variables may be set in which mode, the type checks, and the outputs computed
//! once per time point. Separate from `instance.rs`, which keeps the life cycle; a child module,
//! so it works on the instance's private fields.

use super::Instance;
use crate::fmu::logger::Status;
use crate::fmu::standard::Access;
use crate::fmu::state_machine::{Call, Mode};
use crate::fmu::variables::{Role, Variable};
use crate::params::Value;
use crate::simulation::OutputSet;

impl Instance {
    pub(super) fn variable(&self, access: Access, vr: u32, fname: &str) -> Result<&Variable, Status> {
        match self.table.variable(vr) {
            Some(v) if self.standard.accepts(access, v) => Ok(v),
            Some(v) => Err(self.refuse(format!(
                "{fname}: value reference {vr} is {} of type {}, not {}",
                v.name,
                self.standard.type_name(v.typed()),
                self.standard.access_name(access)
            ))),
            None => Err(self.refuse(format!("{fname}: no variable has value reference {vr}"))),
        }
    }

    /// The FMI 3.0 rule that `nValues` counts the values of all the value references (each of
    /// this FMU's variables is a scalar, so it must equal their number).
    pub fn check_n_values(&self, fname: &str, n_refs: usize, n_values: usize) -> Result<(), Status> {
        if n_refs == n_values {
            Ok(())
        } else {
            Err(self.refuse(format!(
                "{fname}: nValues = {n_values} but {n_refs} value references were given (every variable of this FMU is a scalar)"
            )))
        }
    }

    /// A typed getter or setter of a type this FMU has no variable of (fmi3GetFloat32,
    /// fmi3SetUInt8, fmi3GetBinary, ...): only the empty request succeeds, and a value
    /// reference is refused naming what it is.
    pub fn no_variables_of_type(&self, call: Call, fname: &str, type_name: &str, vrs: &[u32]) -> Status {
        if let Err(s) = self.check(call, fname) {
            return s;
        }
        match vrs.first().map(|&vr| (vr, self.table.variable(vr))) {
            None => Status::Ok,
            Some((vr, Some(v))) => self.refuse(format!(
                "{fname}: value reference {vr} is {} of type {}, not {type_name} (the FMU has no {type_name} variables)",
                v.name,
                self.standard.type_name(v.typed())
            )),
            Some((vr, None)) => self.refuse(format!("{fname}: no variable has value reference {vr}")),
        }
    }

    /// Output values at the current time (computed once per time point, the bookkeeping's when
    /// `books` asks for one of them).
    /// Output k at the current time: computed at the last step (or now, every output, when the
    /// step left it out or nothing is computed yet).
    fn output(&mut self, fname: &str, k: usize) -> Result<f64, Status> {
        if self.outputs_valid
            && let Some(Some(v)) = self.outputs.get(k)
        {
            return Ok(*v);
        }
        if self.sim.is_none() {
            match self.build_sim() {
                Ok(s) => self.sim = Some(s),
                Err(e) => return Err(self.refuse(format!("{fname}: outputs cannot be computed: {e}"))),
            }
        }
        let mut out = std::mem::take(&mut self.outputs);
        let r = self.sim.as_ref().map(|s| s.outputs(OutputSet::All, &mut out));
        self.outputs = out;
        match r {
            Some(Ok(())) => {
                self.outputs_valid = true;
                match self.outputs.get(k) {
                    Some(Some(v)) => Ok(*v),
                    _ => Err(self.refuse(format!("{fname}: output {k} was not computed"))),
                }
            }
            Some(Err(e)) => Err(self.refuse(format!("{fname}: {e}"))),
            None => Err(self.refuse(format!("{fname}: no simulation"))),
        }
    }

    fn param_value(&self, k: usize) -> Value {
        self.table.fields[k].get(&self.params)
    }

    pub(super) fn current_time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, |s| s.time())
    }

    /// Common part of the typed getters: `put` stores one value, or refuses a value of the
    /// wrong kind (a model field whose kind disagrees with the table).
    fn get_values(
        &mut self,
        access: Access,
        fname: &str,
        vrs: &[u32],
        mut put: impl FnMut(usize, Value) -> bool,
    ) -> Status {
        if let Err(s) = self.check(Call::GetVariables, fname) {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let role = match self.variable(access, vr, fname) {
                Ok(v) => v.role,
                Err(s) => return s,
            };
            let value = match role {
                Role::Time => Value::Real(self.current_time()),
                Role::Param(k) => self.param_value(k),
                Role::Input(k) => Value::Real(self.inputs[k]),
                Role::ModeInput => Value::Int(self.mode_input),
                Role::Output(k) => match self.output(fname, k) {
                    Ok(v) => Value::Real(v),
                    Err(s) => return s,
                },
                // A String: `self.variable` let no other accessor through.
                Role::TerrainFile => return self.refuse(format!("{fname}: value reference {vr} is a String")),
            };
            if !put(i, value) {
                let name = self.table.variable(vr).map_or("?", |v| v.name.as_str());
                let ty = self.standard.access_name(access);
                return self.refuse(format!("{fname}: {name} has the value {value}, which is not of type {ty}"));
            }
        }
        Status::Ok
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values(Access::Real, &self.fname("fmi2GetReal"), vrs, |i, v| match v {
            Value::Real(r) => {
                out[i] = r;
                true
            }
            _ => false,
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(Access::Integer, &self.fname("fmi2GetInteger"), vrs, |i, v| match v {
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
        self.get_values(Access::Boolean, &self.fname("fmi2GetBoolean"), vrs, |i, v| match v {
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

    /// fmi3GetInt64 of enumerations.
    pub fn get_enumeration(&mut self, vrs: &[u32], out: &mut [i64]) -> Status {
        self.get_values(Access::Enumeration, "fmi3GetInt64", vrs, |i, v| match v {
            Value::Int(n) => {
                out[i] = n;
                true
            }
            _ => false,
        })
    }

    /// Whether `var` may be set now (standard section 4.2.4, conditions 1, 3 and 6).
    fn settable(&self, var: &Variable) -> Result<(), String> {
        match (var.role, self.mode) {
            (Role::Time, _) => Err(format!("{} is the independent variable and cannot be set", var.name)),
            (Role::Output(_), _) => Err(format!("{} is an output and cannot be set", var.name)),
            (Role::Input(_) | Role::ModeInput, _) => Ok(()),
            (Role::TerrainFile, _) => Err(format!("{} is a String, set by fmi2SetString", var.name)),
            (Role::Param(_), Mode::Instantiated | Mode::InitializationMode) => Ok(()),
            (Role::Param(_), _) if var.tunable() => Ok(()),
            (Role::Param(_), m) => Err(format!(
                "{} is a fixed parameter: it can only be set before {} (state is {})",
                var.name,
                self.fname("fmi2ExitInitializationMode"),
                self.standard.mode_name(m)
            )),
        }
    }

    /// Common part of the typed setters. All values are checked on copies first and taken
    /// together, so a refused call leaves the instance exactly as it was.
    fn set_values(
        &mut self,
        access: Access,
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
        let mut mode_input = self.mode_input;
        let mut params_changed = false;
        let mut inputs_changed: Vec<usize> = Vec::new();
        for (i, &vr) in vrs.iter().enumerate() {
            let var = match self.variable(access, vr, fname) {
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
                Role::ModeInput => {
                    let Value::Int(x) = v else {
                        return self.refuse(format!("{fname}: {} takes an Integer", var.name));
                    };
                    mode_input = x;
                }
                Role::Time | Role::Output(_) | Role::TerrainFile => {
                    return self.refuse(format!("{fname}: {} cannot be set", var.name));
                }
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
            for &k in &inputs_changed {
                if let Err(e) = sim.set_target(k, inputs[k]) {
                    return self.refuse(format!("{fname}: {e}"));
                }
            }
            if let Err(e) = sim.request_mode(crate::fmu::variables::requested_mode(mode_input, params.mode)) {
                return self.refuse(format!("{fname}: {e}"));
            }
            self.sim = Some(sim);
        } else {
            self.sim = None;
        }
        self.params = params;
        self.inputs = inputs;
        self.mode_input = mode_input;
        self.outputs_valid = false;
        Status::Ok
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        self.set_values(Access::Real, &self.fname("fmi2SetReal"), vrs, |i, var| {
            let x = values[i];
            match var.range {
                _ if !x.is_finite() => Err(format!("{x}: must be finite")),
                Some(r) if !r.contains(x) => Err(format!("{x:?}: must be in {r} ({})", r.why)),
                _ => Ok(Value::Real(x)),
            }
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values(Access::Integer, &self.fname("fmi2SetInteger"), vrs, |i, var| {
            let x = values[i];
            match (var.min, var.max) {
                (Some(lo), Some(hi)) if !(lo..=hi).contains(&x) => Err(format!("{x}: must be in {lo}..={hi}")),
                _ => Ok(Value::Int(x as i64)),
            }
        })
    }

    /// fmi3SetInt64 of enumerations (the values are the items' 0-based indices).
    pub fn set_enumeration(&mut self, vrs: &[u32], values: &[i64]) -> Status {
        self.set_values(Access::Enumeration, "fmi3SetInt64", vrs, |i, var| {
            let x = values[i];
            let items = var.items.unwrap_or(&[]);
            if (0..items.len() as i64).contains(&x) {
                Ok(Value::Int(x))
            } else {
                let listed: Vec<String> = items.iter().enumerate().map(|(k, n)| format!("{k} = {n}")).collect();
                Err(format!("{x}: must be one of {}", listed.join(", ")))
            }
        })
    }

    /// Booleans as the C ABI holds them (an int in FMI 2.0, a byte in FMI 3.0): 0 or 1, and
    /// anything else refused rather than read as true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let what = match self.standard {
            crate::fmu::Standard::Fmi2 => "an fmi2Boolean must be 0 (fmi2False) or 1 (fmi2True)",
            crate::fmu::Standard::Fmi3 => "an fmi3Boolean must be 0 (false) or 1 (true)",
        };
        self.set_values(Access::Boolean, &self.fname("fmi2SetBoolean"), vrs, |i, _| match values[i] {
            0 | 1 => Ok(Value::Bool(values[i] == 1)),
            x => Err(format!("{x}: {what}")),
        })
    }
}
