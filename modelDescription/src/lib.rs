//! FMI 2.0 `modelDescription.xml` for a Co-Simulation-only FMU.
//!
//! The public types model what a Co-Simulation FMU actually has to declare, in
//! Rust terms (`Option` for optional attributes, `Vec` for lists, 1-based
//! indices exactly as the standard numbers them), so that the FMU build and
//! the FMU's own variable table can share one definition. The XML mapping
//! lives in a private mirror (`xml` module) because the standard's layout —
//! attributes mixed with wrapper elements, defaults that must be left out,
//! `xs:double` spelling — does not match a pleasant Rust API one-to-one.
//!
//! Reading and writing are deliberately lenient about *meaning*: [`ModelDescription::check`]
//! is the separate gate that applies the rules of FMI 2.0 sections 2.2.7 and
//! 2.2.8, so that a half-finished description can still be written out and
//! inspected, and a foreign one can be read and then diagnosed in full rather
//! than failing on the first problem.
//!
//! ```
//! use model_description::ModelDescription;
//!
//! let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{0}">
//!   <CoSimulation modelIdentifier="M"/>
//!   <ModelVariables>
//!     <ScalarVariable name="x" valueReference="0" causality="output" initial="exact">
//!       <Real start="0.1"/>
//!     </ScalarVariable>
//!   </ModelVariables>
//!   <ModelStructure><Outputs><Unknown index="1" dependencies=""/></Outputs></ModelStructure>
//! </fmiModelDescription>"#;
//! let md = ModelDescription::from_xml(xml).unwrap();
//! assert_eq!(md.check(), Ok(()));
//! assert_eq!(ModelDescription::from_xml(&md.to_xml().unwrap()).unwrap(), md);
//! ```
//!
//! Not modelled (not needed for this Co-Simulation FMU): `ModelExchange`,
//! `TypeDefinitions`, `Enumeration` variables, `VendorAnnotations`,
//! `Annotations`, and the `derivative`/`reinit`/`quantity` attributes. They
//! are skipped when reading (an `Enumeration` variable is an error, since the
//! variable could not be represented).

#![forbid(unsafe_code)]

mod check;
mod xml;

use serde::{Deserialize, Serialize};

/// Failures of [`ModelDescription::to_xml`] and [`ModelDescription::from_xml`].
///
/// Structural *validity* problems are not reported here but by
/// [`ModelDescription::check`], which collects all of them at once.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The document is not well-formed XML or does not fit the FMI 2.0 layout
    /// (missing required attribute, unparsable number, ...).
    #[error("cannot read modelDescription.xml: {0}")]
    Xml(#[from] quick_xml::DeError),
    /// quick-xml refused to serialize the description.
    #[error("cannot write modelDescription.xml: {0}")]
    Write(#[from] quick_xml::SeError),
    /// The content cannot be expressed in (or was not found in) FMI 2.0 XML,
    /// e.g. a control character in a name, or a variable without a type element.
    #[error("model description structure: {0}")]
    Structure(String),
}

/// Root of `modelDescription.xml` (`<fmiModelDescription>`).
///
/// Field order follows the attribute and element order of
/// `fmi2ModelDescription.xsd`, which is also the order they are written in.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// Always `"2.0"` for this crate; kept as a string because that is how
    /// the standard versions itself (`check` insists on `"2.0"`).
    pub fmi_version: String,
    pub model_name: String,
    /// Importers use it to make sure binary and XML belong together, so it
    /// must not be empty.
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    pub generation_date_and_time: Option<String>,
    /// `"flat"` or `"structured"`; absent means `"flat"`.
    pub variable_naming_convention: Option<String>,
    pub number_of_event_indicators: Option<u32>,
    /// Mandatory here because this crate only describes Co-Simulation FMUs.
    pub co_simulation: CoSimulation,
    pub unit_definitions: Vec<Unit>,
    pub log_categories: Vec<Category>,
    pub default_experiment: Option<DefaultExperiment>,
    /// Order matters: [`Unknown::index`] counts into this list from 1.
    pub model_variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>` capability flags.
///
/// All flags are written explicitly (even when `false`) so a reader of the
/// XML does not need to know the XSD defaults.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CoSimulation {
    /// Prefix of the exported C functions and name of the shared library, so
    /// it has to be a C identifier.
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    /// Spelled as in the standard's attribute `canRunAsynchronuously`.
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    /// Serializing a state presupposes being able to get it, hence `check`
    /// requires `can_get_and_set_fmu_state` whenever this is set.
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// `<Unit>` inside `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

/// SI decomposition of a unit: `value_SI = factor * value + offset` with the
/// given exponents. Zero exponents, `factor == 1` and `offset == 0` are the
/// XSD defaults and are left out when writing, so hand-written and generated
/// files look alike.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    /// Written as attribute `A` (ampere).
    pub a: i32,
    /// Written as attribute `K` (kelvin).
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    /// The dimensionless identity, i.e. what an empty `<BaseUnit/>` means.
    fn default() -> Self {
        BaseUnit { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0, factor: 1.0, offset: 0.0 }
    }
}

/// `value_display = factor * value_unit + offset`, e.g. `deg` for a `rad` unit.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<Category>` in `<LogCategories>`: what `fmi2SetDebugLogging` may enable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Category {
    pub name: String,
    pub description: Option<String>,
}

/// `<DefaultExperiment>`: the simulation an importer should run by default.
#[derive(Debug, Clone, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// `causality` attribute; absent means [`Causality::Local`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` attribute; absent means [`Variability::Continuous`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` attribute; absent means the default of the (causality,
/// variability) combination, see FMI 2.0 section 2.2.7.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type child element of `<ScalarVariable>` with its attributes.
///
/// An enum rather than a struct with optional parts, because a variable has
/// exactly one base type and the allowed attributes differ per type.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableType {
    Real {
        /// Would reference `TypeDefinitions`, which this crate does not
        /// write, so `check` rejects it; kept so foreign files can be read.
        declared_type: Option<String>,
        unit: Option<String>,
        display_unit: Option<String>,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<String>,
    },
}

impl VariableType {
    /// Name of the XML element, which is also the base type whose value
    /// references live in one namespace.
    pub fn type_name(&self) -> &'static str {
        match self {
            VariableType::Real { .. } => "Real",
            VariableType::Integer { .. } => "Integer",
            VariableType::Boolean { .. } => "Boolean",
            VariableType::String { .. } => "String",
        }
    }

    /// Whether a `start` attribute is present; the start rules do not care
    /// about its type.
    pub fn has_start(&self) -> bool {
        match self {
            VariableType::Real { start, .. } => start.is_some(),
            VariableType::Integer { start, .. } => start.is_some(),
            VariableType::Boolean { start } => start.is_some(),
            VariableType::String { start } => start.is_some(),
        }
    }
}

/// `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    /// Handle used by the C API; unique per base type (aliases, i.e. shared
    /// value references, are not supported by `check`).
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Option<Causality>,
    pub variability: Option<Variability>,
    pub initial: Option<Initial>,
    pub kind: VariableType,
}

/// `<Unknown>` in `<Outputs>`, `<Derivatives>` or `<InitialUnknowns>`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unknown {
    /// 1-based index into [`ModelDescription::model_variables`], as in the XML.
    pub index: usize,
    /// `None`: attribute absent, the unknown may depend on every known.
    /// `Some(vec![])`: written as `dependencies=""`, depends on no known.
    pub dependencies: Option<Vec<usize>>,
    /// One entry per entry of `dependencies`.
    pub dependencies_kind: Option<Vec<DependencyKind>>,
}

/// How an unknown depends on a known (`dependenciesKind` list items).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

/// `<ModelStructure>`: always written, children only when non-empty.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

impl ModelDescription {
    /// Serializes to a complete, pretty-printed `modelDescription.xml`.
    ///
    /// The output is a pure function of `self` (no timestamps, no hash-map
    /// ordering), so a generated FMU is reproducible and can be diffed.
    /// It does not run [`check`](Self::check); call that first if the result
    /// must be a valid FMU.
    pub fn to_xml(&self) -> Result<String, Error> {
        xml::write(self)
    }

    /// Parses a `modelDescription.xml`. Unmodelled parts (see the crate
    /// documentation) are skipped; the result is not validated.
    pub fn from_xml(xml: &str) -> Result<Self, Error> {
        xml::read(xml)
    }

    /// Applies the structural rules of FMI 2.0 (sections 2.2.7, 2.2.8) and
    /// returns every violation found, each message naming the offending
    /// variable, unit or element.
    pub fn check(&self) -> Result<(), Vec<String>> {
        let problems = check::problems(self);
        if problems.is_empty() { Ok(()) } else { Err(problems) }
    }
}
