//! The one variable table of the FMU.
//!
//! Everything a host can see or touch is derived from [`Table::new`]: value references, the
//! get/set dispatch, the start values, which state allows which set, the
//! `modelDescription.xml` and the GUID. Keeping them in one place is what makes a stale
//! XML/binary pair detectable (the GUID is a hash of this table) instead of silently wrong.

use crate::fmu::value_references;
use crate::outputs::OutputKind;
use crate::params::{self, Field, FieldKind, Params, Value};
use crate::simulation::{Simulation, TARGET_CHANNELS};
use model_description::{Causality, Initial, Variability};

/// Number of external input channels: every source's channels are always present so that the
/// variable table (and the GUID) does not depend on a parameter value.
pub const N_INPUTS: usize = TARGET_CHANNELS;

/// FMI 2.0 base type (FMI 3.0 maps each to its own typed element).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Base {
    Real,
    Integer,
    Boolean,
    String,
}

impl Base {
    /// The standard's name of the type (`Real`, `Integer`, ...), as the documentation the
    /// packager writes and the committed variable reference both show it.
    pub fn type_name(self) -> &'static str {
        match self {
            Base::Real => "Real",
            Base::Integer => "Integer",
            Base::Boolean => "Boolean",
            Base::String => "String",
        }
    }
}

/// What a variable is bound to in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Time,
    /// Index into [`Table::fields`].
    Param(usize),
    /// Index into the instance's inputs, the simulation's list of target channels (pose
    /// targets first, then joint angles; [`crate::simulation::TARGET_CHANNELS`]).
    Input(usize),
    /// Index into the output vector of [`crate::Simulation::outputs`].
    Output(usize),
    /// `terrain.file`, the String parameter naming the height map. The instance holds the
    /// name (and `Params` the loaded map's content hash): a String has no place in the `Copy`
    /// parameters ([`crate::height_map`] says where the map lives).
    TerrainFile,
    /// `input.mode`: the mode asked for at communication points ([`MODE_INPUT_CHOICES`]).
    ModeInput,
}

/// The values of `input.mode`: 0 keeps the parameter `mode` (its start value, so that a host
/// that never sets it runs the mode it configured), 1 asks for walking, 2 for driving.
pub const MODE_INPUT_CHOICES: &[&str] = &["as_parameter", "walk", "drive"];

/// The mode `input.mode = value` asks for, with the parameter `mode` for 0.
pub fn requested_mode(value: i64, parameter: crate::params::Mode) -> crate::params::Mode {
    match value {
        1 => crate::params::Mode::Walk,
        2 => crate::params::Mode::Drive,
        _ => parameter,
    }
}

/// A variable's type as FMI 3.0 distinguishes it (FMI 2.0 writes both integer kinds as
/// Integer).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Typed {
    Float64,
    Int32,
    /// A parameter with named values (`input.source`, `solver.method`, ...), 0-based.
    Enumeration,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// The description of `terrain.file` (also the docs').
pub const TERRAIN_FILE_DESCRIPTION: &str = "Height map file for terrain.kind = height_map (CSV: a header x0, y0, spacing in m, then rows of heights in m, row j at y = y0 + j*spacing, column i at x = x0 + i*spacing); absolute or relative to the FMU's resources directory; empty for none";

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub base: Base,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` where the standard forbids the attribute (inputs, independent) or its default
    /// is what we mean.
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    /// `None` for dimensionless values (the model's "" and "1").
    pub unit: Option<&'static str>,
    /// Integer bounds (`min`/`max` of an Integer).
    pub min: Option<i32>,
    pub max: Option<i32>,
    /// The names of an enumeration's values, 0-based (`None` for every other variable).
    pub items: Option<&'static [&'static str]>,
    /// The fixed range of a Real (its `min`/`max`), refused outside at set time.
    pub range: Option<params::Range>,
    pub description: String,
    pub role: Role,
    /// Output dependencies at communication points as 0-based indices into
    /// [`Table::vars`]; `Some(vec![])` = depends on no input (only on states and time).
    pub dependencies: Option<Vec<usize>>,
}

impl Variable {
    pub fn tunable(&self) -> bool {
        self.variability == Variability::Tunable
    }

    pub fn typed(&self) -> Typed {
        match (self.base, self.items) {
            (Base::Real, _) => Typed::Float64,
            (Base::Integer, Some(_)) => Typed::Enumeration,
            (Base::Integer, None) => Typed::Int32,
            (Base::Boolean, _) => Typed::Boolean,
            (Base::String, _) => Typed::String,
        }
    }
}

pub struct Table {
    pub vars: Vec<Variable>,
    /// The model's parameter accessors, in the order of [`Role::Param`] indices.
    pub fields: Vec<Field>,
    /// Start values of the inputs (what the model itself would use with default parameters).
    pub input_start: [f64; N_INPUTS],
    by_vr: Vec<Option<usize>>,
    /// Variables the committed list of value references does not have yet (a test fails on
    /// any; see [`value_references`]).
    pub unlisted: Vec<(u32, String)>,
    pub guid: String,
}

const LEG: [&str; 3] = ["rear", "left", "right"];

/// Ranges of the input channels: targets within 10 km of the world origin and angles of at
/// most two turns, so that a wild value is refused at fmi2SetReal, naming the input, rather
/// than failing the next step.
const INPUT_POSITION: params::Range =
    params::Range { lo: -1e4, hi: 1e4, why: "a target within 10 km of the world origin" };
const INPUT_ANGLE: params::Range = params::Range {
    lo: -4.0 * std::f64::consts::PI,
    hi: 4.0 * std::f64::consts::PI,
    why: "an angle of at most two turns",
};

/// A spin rate within what a 0.03 m wheel at 5 m/s (the drive plan's speed limit) turns at,
/// with room: 1000 rad/s.
const INPUT_SPIN: params::Range = params::Range { lo: -1e3, hi: 1e3, why: "a spin rate of at most 1000 rad/s" };

fn input_range(unit: &str) -> params::Range {
    match unit {
        "rad" => INPUT_ANGLE,
        "rad/s" => INPUT_SPIN,
        _ => INPUT_POSITION,
    }
}

/// Names and units of the input channels, in the instance's input order.
fn input_channels() -> Vec<(String, &'static str, String)> {
    let pose_note = "; used only when input.source = 1 (pose_targets), through the target filter and the IK";
    let joint_note = "; used only when input.source = 2 (joint_angles), through the target filter";
    let mut v = Vec::with_capacity(N_INPUTS);
    for (n, u, d) in [
        ("x", "m", "Target platform origin x, world"),
        ("y", "m", "Target platform origin y, world"),
        ("z", "m", "Target platform origin z, world"),
        ("roll", "rad", "Target platform roll (Z-Y'-X'' Euler angles)"),
        ("pitch", "rad", "Target platform pitch (Z-Y'-X'' Euler angles)"),
        ("yaw", "rad", "Target platform yaw (Z-Y'-X'' Euler angles)"),
    ] {
        v.push((format!("input.body.{n}"), u, format!("{d}{pose_note}")));
    }
    for i in 0..3 {
        for a in ["x", "y", "z"] {
            v.push((
                format!("input.foot[{}].{a}", i + 1),
                "m",
                format!("Target contact point of the {} foot, {a}, world{pose_note}", LEG[i]),
            ));
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            v.push((
                format!("input.leg[{}].q[{}]", i + 1, j + 1),
                "rad",
                format!("Target angle of joint {} of the {} leg{joint_note}", j + 1, LEG[i]),
            ));
        }
    }
    // The drive targets, after the older inputs (append-only).
    let drive_note = "; used only when input.source = 3 (drive_targets, with mode = drive), through the target filter";
    for i in [1, 2] {
        v.push((
            format!("input.leg[{}].wheel.rate", i + 1),
            "rad/s",
            format!("Target spin rate (joint 4) of the {} wheel{drive_note}", LEG[i]),
        ));
    }
    for i in [1, 2] {
        v.push((
            format!("input.leg[{}].steer", i + 1),
            "rad",
            format!("Target steering angle (joint 1, q1) of the {} leg{drive_note}", LEG[i]),
        ));
    }
    v
}

/// The model's own start targets for default parameters, so that an FMU run whose inputs
/// were never set is the same run as the library's.
fn default_input_start() -> [f64; N_INPUTS] {
    // Without planning the walk: fmi2Instantiate builds this table.
    Simulation::start_targets(&Params::default()).channels()
}

fn unit(u: &'static str) -> Option<&'static str> {
    match u {
        "" | "1" => None,
        u => Some(u),
    }
}

impl Table {
    pub fn new() -> Table {
        let fields = params::fields();
        let defaults = Params::default();
        let input_start = default_input_start();
        let mut vars = Vec::with_capacity(300);
        let push = |vars: &mut Vec<Variable>, v: Variable| vars.push(v);
        push(
            &mut vars,
            Variable {
                name: "time".into(),
                vr: 0,
                base: Base::Real,
                causality: Causality::Independent,
                variability: Variability::Continuous,
                initial: None,
                start: None,
                unit: Some("s"),
                min: None,
                max: None,
                items: None,
                range: None,
                description: "Simulation time".into(),
                role: Role::Time,
                dependencies: None,
            },
        );
        for (k, f) in fields.iter().enumerate() {
            let items = match f.kind {
                FieldKind::Choice(c) => Some(c),
                _ => None,
            };
            let (base, start, min, max) = match (f.kind, f.get(&defaults)) {
                (FieldKind::Real, Value::Real(x)) => (Base::Real, Start::Real(x), None, None),
                (FieldKind::Int { min, max }, Value::Int(x)) => (
                    Base::Integer,
                    Start::Integer(x as i32),
                    Some(min.clamp(i32::MIN as i64, i32::MAX as i64) as i32),
                    Some(max.clamp(i32::MIN as i64, i32::MAX as i64) as i32),
                ),
                (FieldKind::Choice(c), Value::Int(x)) => {
                    (Base::Integer, Start::Integer(x as i32), Some(0), Some(c.len() as i32 - 1))
                }
                (FieldKind::Bool, Value::Bool(b)) => (Base::Boolean, Start::Boolean(b), None, None),
                // A field whose getter disagrees with its kind is a model bug; expose it as
                // Real so the table stays complete and the test on start values catches it.
                (_, v) => (
                    Base::Real,
                    Start::Real(match v {
                        Value::Real(x) => x,
                        Value::Int(i) => i as f64,
                        Value::Bool(b) => b as u8 as f64,
                    }),
                    None,
                    None,
                ),
            };
            push(
                &mut vars,
                Variable {
                    name: f.name.clone(),
                    vr: 0,
                    base,
                    causality: Causality::Parameter,
                    variability: if f.tunable { Variability::Tunable } else { Variability::Fixed },
                    initial: Some(Initial::Exact),
                    start: Some(start),
                    unit: unit(f.unit),
                    min,
                    max,
                    items,
                    range: f.range,
                    description: f.description.clone(),
                    role: Role::Param(k),
                    dependencies: None,
                },
            );
        }
        let mut input_vars = Vec::with_capacity(N_INPUTS);
        for (k, (name, u, description)) in input_channels().into_iter().enumerate() {
            input_vars.push(vars.len());
            push(
                &mut vars,
                Variable {
                    name,
                    vr: 0,
                    base: Base::Real,
                    causality: Causality::Input,
                    variability: Variability::Continuous,
                    initial: None,
                    start: Some(Start::Real(input_start[k])),
                    unit: unit(u),
                    min: None,
                    max: None,
                    items: None,
                    range: Some(input_range(u)),
                    description,
                    role: Role::Input(k),
                    dependencies: None,
                },
            );
        }
        push(
            &mut vars,
            Variable {
                name: "input.mode".into(),
                vr: 0,
                base: Base::Integer,
                causality: Causality::Input,
                variability: Variability::Discrete,
                initial: None,
                start: Some(Start::Integer(0)),
                unit: None,
                min: Some(0),
                max: Some(MODE_INPUT_CHOICES.len() as i32 - 1),
                items: Some(MODE_INPUT_CHOICES),
                range: None,
                description: "The mode asked for, honoured at communication points: 0 (as_parameter) keeps the parameter mode, 1 walk, 2 drive. A drive asked to walk brakes (driving.stop_time), turns its legs to the walk's stance and walks gait.cycles cycles; a walk asked to drive does so after its last landing; input.source = gait only".into(),
                role: Role::ModeInput,
                dependencies: None,
            },
        );
        for (k, o) in crate::outputs::output_table().into_iter().enumerate() {
            // The output's own input channels as variables; ascending, as the channels and
            // `input_vars` are.
            let deps = o.feedthrough.channels().into_iter().map(|c| input_vars[c]).collect();
            push(
                &mut vars,
                Variable {
                    name: o.name,
                    vr: 0,
                    base: match o.kind {
                        OutputKind::Real => Base::Real,
                        OutputKind::Integer => Base::Integer,
                        OutputKind::Boolean => Base::Boolean,
                    },
                    causality: Causality::Output,
                    variability: if o.kind == OutputKind::Real {
                        Variability::Continuous
                    } else {
                        Variability::Discrete
                    },
                    initial: Some(Initial::Calculated),
                    start: None,
                    unit: unit(o.unit),
                    min: None,
                    max: None,
                    items: None,
                    range: None,
                    description: o.description,
                    role: Role::Output(k),
                    dependencies: Some(deps),
                },
            );
        }
        // After the outputs, so that the variables before it keep their places (the
        // ModelStructure's indices).
        push(
            &mut vars,
            Variable {
                name: "terrain.file".into(),
                vr: 0,
                base: Base::String,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: Some(Initial::Exact),
                start: Some(Start::String("")),
                unit: None,
                min: None,
                max: None,
                items: None,
                range: None,
                description: TERRAIN_FILE_DESCRIPTION.into(),
                role: Role::TerrainFile,
                dependencies: None,
            },
        );
        let value_references::Assignment { numbers, by_vr, unlisted } =
            value_references::assign(vars.iter().map(|v| v.name.as_str()));
        for (v, vr) in vars.iter_mut().zip(numbers) {
            v.vr = vr;
        }
        let guid = guid_of(&vars);
        Table { vars, fields, input_start, by_vr, unlisted, guid }
    }

    /// The variable of base type `base` with value reference `vr`.
    pub fn lookup(&self, base: Base, vr: u32) -> Option<&Variable> {
        self.variable(vr).filter(|v| v.base == base)
    }

    /// The variable with value reference `vr`, of any type.
    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.by_vr.get(vr as usize).copied().flatten().map(|i| &self.vars[i])
    }

    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.vars.iter().filter(|v| v.causality == Causality::Output)
    }
}

impl Default for Table {
    fn default() -> Self {
        Self::new()
    }
}

/// 128-bit FNV-1a: deterministic across builds and platforms (unlike std's SipHash keys) and
/// small enough to write here rather than pull a crypto crate in for a non-secret tag.
pub fn fnv1a_128(data: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for &b in data {
        h ^= b as u128;
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// 64-bit FNV-1a, the checksum of serialized FMU states.
pub fn fnv1a_64(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for &b in data {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

fn guid_of(vars: &[Variable]) -> String {
    let mut text = format!("triwheel {}\n", env!("CARGO_PKG_VERSION"));
    for v in vars {
        text.push_str(&format!(
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{:?}\n",
            v.name,
            v.vr,
            v.base,
            v.causality,
            v.variability,
            v.initial,
            v.start,
            v.unit,
            v.min,
            v.max,
            v.range.map(|r| (r.lo, r.hi)),
            v.description,
            v.dependencies
        ));
    }
    let h = fnv1a_128(text.as_bytes());
    let hex = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The inputs start where the library's run starts (the pose channels, then each leg's
    /// joint angles, then the drive targets, in the order of the input variables): an FMU run whose inputs a host never
    /// sets is then the library's run. That the start targets are the planned gait's pose to
    /// the bit is `simulation/targets.rs`'s test.
    #[test]
    fn input_start_values_are_the_simulations_start_targets() {
        let s = Simulation::start_targets(&Params::default());
        let mut want = s.pose.to_vec();
        want.extend(s.joints.iter().flat_map(|q| q.unwrap()));
        want.extend(s.drive);
        let t = Table::new();
        let got: Vec<f64> = t
            .vars
            .iter()
            .filter(|v| matches!(v.role, Role::Input(_)))
            .map(|v| match v.start {
                Some(Start::Real(x)) => x,
                s => panic!("{}: start {s:?}", v.name),
            })
            .collect();
        assert_eq!(
            got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            want.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!(t.vars.iter().find(|v| v.role == Role::Input(s.pose.len())).unwrap().name, "input.leg[1].q[1]");
    }

    /// Unique across types (FMI 3.0), dense apart from retired numbers, and looked up by
    /// type as FMI 2.0's typed getters do: a Real's number is no Integer.
    #[test]
    fn value_references_are_unique_across_types_and_every_variable_is_listed() {
        let t = Table::new();
        assert!(t.unlisted.is_empty(), "not in value_references.txt: {:?}", t.unlisted);
        let mut seen = std::collections::HashSet::new();
        for v in &t.vars {
            assert!(seen.insert(v.vr), "{} shares value reference {}", v.name, v.vr);
            assert_eq!(t.variable(v.vr).map(|w| &w.name), Some(&v.name));
            assert_eq!(t.lookup(v.base, v.vr).map(|w| &w.name), Some(&v.name));
            let other = if v.base == Base::Real { Base::Integer } else { Base::Real };
            assert!(t.lookup(other, v.vr).is_none(), "{}", v.name);
        }
        let retired = value_references::parse(value_references::LIST).unwrap().iter().filter(|e| e.retired).count();
        assert_eq!(seen.len() + retired, *seen.iter().max().unwrap() as usize + 1);
        assert!(t.lookup(Base::String, 0).is_none());
        let file = t.vars.iter().find(|v| v.role == Role::TerrainFile).unwrap();
        assert_eq!((file.name.as_str(), file.base), ("terrain.file", Base::String));
    }

    #[test]
    fn guid_is_stable() {
        assert_eq!(Table::new().guid, Table::new().guid);
    }

    #[test]
    fn every_input_and_output_is_there() {
        let t = Table::new();
        // The target channels (Real) and input.mode.
        assert_eq!(t.vars.iter().filter(|v| v.causality == Causality::Input && v.base == Base::Real).count(), N_INPUTS);
        let inputs: Vec<&str> = t
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Input && v.base != Base::Real)
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(inputs, ["input.mode"]);
        assert_eq!(t.outputs().count(), crate::outputs::output_table().len());
        let tau = t.vars.iter().find(|v| v.name == "leg[2].joint[3].tau").unwrap();
        assert_eq!(tau.dependencies.as_ref().unwrap().len(), N_INPUTS);
        let qdd = t.vars.iter().find(|v| v.name == "leg[2].joint[3].qdd").unwrap();
        let names: Vec<&str> = qdd.dependencies.as_ref().unwrap().iter().map(|&i| t.vars[i].name.as_str()).collect();
        assert!(
            names.contains(&"input.leg[2].q[3]")
                && names.contains(&"input.foot[2].z")
                && names.contains(&"input.body.yaw"),
            "{names:?}"
        );
        assert!(!names.contains(&"input.foot[1].z"));
        let roll = t.vars.iter().find(|v| v.name == "body.roll").unwrap();
        assert_eq!(roll.dependencies, Some(vec![]));
        for o in t.outputs() {
            let d = o.dependencies.as_ref().unwrap();
            assert!(d.windows(2).all(|w| w[0] < w[1]), "{}: {d:?}", o.name);
            assert!(d.iter().all(|&i| t.vars[i].causality == Causality::Input), "{}: {d:?}", o.name);
        }
    }
}
