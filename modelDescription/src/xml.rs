//! Serde mirror of the FMI 2.0 XML layout and the conversions to and from
//! the public types.
//!
//! The mirror exists so that XML concerns (attribute names with quick-xml's
//! `@` prefix, wrapper elements such as `<UnitDefinitions>`, omitted
//! defaults, `xs:double` and `xs:list` spelling) stay out of the public API.

use std::fmt::Write as _;

use quick_xml::events::Event;
use quick_xml::se::{QuoteLevel, Serializer};
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize};

use crate::{
    BaseUnit, Category, Causality, CoSimulation, DefaultExperiment, DependencyKind, DisplayUnit, Error, Initial,
    ModelDescription, ModelStructure, ScalarVariable, Unit, Unknown, Variability, VariableType,
};

const ROOT: &str = "fmiModelDescription";

pub(crate) fn write(md: &ModelDescription) -> Result<String, Error> {
    let raw = RawModelDescription::from(md);
    let mut body = String::new();
    let mut ser = Serializer::new(&mut body);
    ser.indent(' ', 2);
    // Full quoting escapes all five XML specials, so attribute text survives
    // any parser, not only quick-xml.
    ser.set_quote_level(QuoteLevel::Full);
    raw.serialize(ser)?;
    let body = escape_attribute_whitespace(&body)?;
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}

pub(crate) fn read(xml: &str) -> Result<ModelDescription, Error> {
    check_root(xml)?;
    let raw: RawModelDescription = quick_xml::de::from_str(xml)?;
    raw.try_into()
}

/// quick-xml's deserializer accepts any root name; an FMI 1.0 or unrelated
/// document should be reported as such rather than as a missing attribute.
fn check_root(xml: &str) -> Result<(), Error> {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event().map_err(quick_xml::DeError::from)? {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.local_name();
                return if name.as_ref() == ROOT.as_bytes() {
                    Ok(())
                } else {
                    Err(Error::Structure(format!(
                        "root element is <{}>, expected <{ROOT}>",
                        String::from_utf8_lossy(name.as_ref())
                    )))
                };
            }
            Event::Eof => return Err(Error::Structure(format!("no <{ROOT}> element found"))),
            _ => {}
        }
    }
}

/// Literal tabs and line breaks inside attribute values are turned into
/// spaces by every conforming XML parser (attribute-value normalization), so
/// they must be written as character references to survive. quick-xml does
/// not do that, hence this pass. It is exact because the serialized document
/// has no text content, comments or CDATA: every `"` inside a tag delimits an
/// attribute value (quotes inside values are already `&quot;`).
fn escape_attribute_whitespace(doc: &str) -> Result<String, Error> {
    let mut out = String::with_capacity(doc.len());
    let (mut in_tag, mut in_value) = (false, false);
    for c in doc.chars() {
        if in_value {
            match c {
                '"' => in_value = false,
                '\n' => {
                    out.push_str("&#10;");
                    continue;
                }
                '\r' => {
                    out.push_str("&#13;");
                    continue;
                }
                '\t' => {
                    out.push_str("&#9;");
                    continue;
                }
                c if is_forbidden_xml_char(c) => {
                    return Err(Error::Structure(format!(
                        "character U+{:04X} cannot be represented in XML 1.0",
                        c as u32
                    )));
                }
                _ => {}
            }
        } else if in_tag {
            match c {
                '"' => in_value = true,
                '>' => in_tag = false,
                _ => {}
            }
        } else if c == '<' {
            in_tag = true;
        }
        out.push(c);
    }
    Ok(out)
}

/// Characters XML 1.0 cannot carry at all, not even as a character reference.
fn is_forbidden_xml_char(c: char) -> bool {
    matches!(c, '\u{0}'..='\u{8}' | '\u{B}' | '\u{C}' | '\u{E}'..='\u{1F}' | '\u{FFFE}' | '\u{FFFF}')
}

// ---------------------------------------------------------------------------
// xs:double and xs:list helpers

/// Shortest text that parses back to the same `f64`, in a form `xs:double`
/// accepts. Rust's `{}` never uses an exponent (1e-300 would become 300
/// zeros), so very small and very large magnitudes use `{:e}`; both are
/// shortest-round-trip. Non-finite values use the XSD spellings.
pub(crate) fn format_double(v: f64) -> String {
    if v.is_nan() {
        "NaN".to_owned()
    } else if v.is_infinite() {
        if v > 0.0 { "INF" } else { "-INF" }.to_owned()
    } else {
        let a = v.abs();
        if a == 0.0 || (1e-5..1e16).contains(&a) { format!("{v}") } else { format!("{v:e}") }
    }
}

/// Accepts the `xs:double` lexical space (including `INF`, `-INF`, `NaN`,
/// surrounding whitespace, `E` exponents).
pub(crate) fn parse_double(s: &str) -> Option<f64> {
    match s.trim() {
        "INF" | "+INF" => Some(f64::INFINITY),
        "-INF" => Some(f64::NEG_INFINITY),
        "NaN" => Some(f64::NAN),
        t => t.parse().ok(),
    }
}

/// `f64` attribute in `xs:double` spelling.
#[derive(Debug, Clone, Copy)]
struct Double(f64);

impl Serialize for Double {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&format_double(self.0))
    }
}

impl<'de> Deserialize<'de> for Double {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        parse_double(&s).map(Double).ok_or_else(|| D::Error::custom(format!("\"{s}\" is not an xs:double")))
    }
}

fn double(v: Option<f64>) -> Option<Double> {
    v.map(Double)
}

fn undouble(v: Option<Double>) -> Option<f64> {
    v.map(|d| d.0)
}

/// `dependencies`: whitespace-separated 1-based indices; an empty list is
/// meaningful (depends on nothing) and is written as `""`.
#[derive(Debug, Clone)]
struct IndexList(Vec<usize>);

impl Serialize for IndexList {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut text = String::new();
        for (i, index) in self.0.iter().enumerate() {
            if i > 0 {
                text.push(' ');
            }
            write!(text, "{index}").expect("writing to a String cannot fail");
        }
        s.serialize_str(&text)
    }
}

impl<'de> Deserialize<'de> for IndexList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.split_whitespace()
            .map(|item| {
                item.parse().map_err(|_| D::Error::custom(format!("\"{item}\" in dependencies is not an index")))
            })
            .collect::<Result<_, _>>()
            .map(IndexList)
    }
}

/// `dependenciesKind`: whitespace-separated kind names.
#[derive(Debug, Clone)]
struct KindList(Vec<DependencyKind>);

pub(crate) fn kind_name(k: DependencyKind) -> &'static str {
    match k {
        DependencyKind::Dependent => "dependent",
        DependencyKind::Constant => "constant",
        DependencyKind::Fixed => "fixed",
        DependencyKind::Tunable => "tunable",
        DependencyKind::Discrete => "discrete",
    }
}

impl Serialize for KindList {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let names: Vec<&str> = self.0.iter().map(|&k| kind_name(k)).collect();
        s.serialize_str(&names.join(" "))
    }
}

impl<'de> Deserialize<'de> for KindList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.split_whitespace()
            .map(|item| match item {
                "dependent" => Ok(DependencyKind::Dependent),
                "constant" => Ok(DependencyKind::Constant),
                "fixed" => Ok(DependencyKind::Fixed),
                "tunable" => Ok(DependencyKind::Tunable),
                "discrete" => Ok(DependencyKind::Discrete),
                other => Err(D::Error::custom(format!("\"{other}\" is not a dependenciesKind"))),
            })
            .collect::<Result<_, _>>()
            .map(KindList)
    }
}

// ---------------------------------------------------------------------------
// The mirror. Field order = XSD order = write order.

#[derive(Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
struct RawModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    description: Option<String>,
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    author: Option<String>,
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    version: Option<String>,
    #[serde(rename = "@copyright", default, skip_serializing_if = "Option::is_none")]
    copyright: Option<String>,
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    license: Option<String>,
    #[serde(rename = "@generationTool", default, skip_serializing_if = "Option::is_none")]
    generation_tool: Option<String>,
    #[serde(rename = "@generationDateAndTime", default, skip_serializing_if = "Option::is_none")]
    generation_date_and_time: Option<String>,
    #[serde(rename = "@variableNamingConvention", default, skip_serializing_if = "Option::is_none")]
    variable_naming_convention: Option<String>,
    #[serde(rename = "@numberOfEventIndicators", default, skip_serializing_if = "Option::is_none")]
    number_of_event_indicators: Option<u32>,
    // Optional in the XSD, but a Co-Simulation description without it is
    // useless here, so its absence is a read error.
    #[serde(rename = "CoSimulation")]
    co_simulation: RawCoSimulation,
    #[serde(rename = "UnitDefinitions", default, skip_serializing_if = "Option::is_none")]
    unit_definitions: Option<RawUnitDefinitions>,
    #[serde(rename = "LogCategories", default, skip_serializing_if = "Option::is_none")]
    log_categories: Option<RawLogCategories>,
    #[serde(rename = "DefaultExperiment", default, skip_serializing_if = "Option::is_none")]
    default_experiment: Option<RawDefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: RawModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: RawModelStructure,
}

#[derive(Serialize, Deserialize)]
struct RawCoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously", default)]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    provides_directional_derivative: bool,
}

#[derive(Serialize, Deserialize)]
struct RawUnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<RawUnit>,
}

#[derive(Serialize, Deserialize)]
struct RawUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    base_unit: Option<RawBaseUnit>,
    #[serde(rename = "DisplayUnit", default)]
    display_units: Vec<RawDisplayUnit>,
}

#[derive(Serialize, Deserialize)]
struct RawBaseUnit {
    #[serde(rename = "@kg", default, skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", default, skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", default, skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", default, skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@K", default, skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@mol", default, skip_serializing_if = "Option::is_none")]
    mol: Option<i32>,
    #[serde(rename = "@cd", default, skip_serializing_if = "Option::is_none")]
    cd: Option<i32>,
    #[serde(rename = "@rad", default, skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    factor: Option<Double>,
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    offset: Option<Double>,
}

#[derive(Serialize, Deserialize)]
struct RawDisplayUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    factor: Option<Double>,
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    offset: Option<Double>,
}

#[derive(Serialize, Deserialize)]
struct RawLogCategories {
    #[serde(rename = "Category", default)]
    categories: Vec<RawCategory>,
}

#[derive(Serialize, Deserialize)]
struct RawCategory {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    description: Option<String>,
}

#[derive(Serialize, Deserialize)]
struct RawDefaultExperiment {
    #[serde(rename = "@startTime", default, skip_serializing_if = "Option::is_none")]
    start_time: Option<Double>,
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    stop_time: Option<Double>,
    #[serde(rename = "@tolerance", default, skip_serializing_if = "Option::is_none")]
    tolerance: Option<Double>,
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    step_size: Option<Double>,
}

#[derive(Serialize, Deserialize)]
struct RawModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<RawScalarVariable>,
}

/// The type element is modelled as four optional children instead of an
/// enum so that unmodelled siblings (`<Annotations>`) are skipped instead of
/// being mistaken for a type; exactly-one is enforced in the conversion.
#[derive(Serialize, Deserialize)]
struct RawScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    description: Option<String>,
    #[serde(rename = "@causality", default, skip_serializing_if = "Option::is_none")]
    causality: Option<Causality>,
    #[serde(rename = "@variability", default, skip_serializing_if = "Option::is_none")]
    variability: Option<Variability>,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    initial: Option<Initial>,
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    real: Option<RawReal>,
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    integer: Option<RawInteger>,
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    boolean: Option<RawBoolean>,
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    string: Option<RawString>,
    /// Only read, to give a precise error instead of "no type element".
    #[serde(rename = "Enumeration", default, skip_serializing)]
    enumeration: Option<serde::de::IgnoredAny>,
}

#[derive(Serialize, Deserialize)]
struct RawReal {
    #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
    declared_type: Option<String>,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit", default, skip_serializing_if = "Option::is_none")]
    display_unit: Option<String>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    min: Option<Double>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    max: Option<Double>,
    #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
    nominal: Option<Double>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    start: Option<Double>,
}

#[derive(Serialize, Deserialize)]
struct RawInteger {
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize, Deserialize)]
struct RawBoolean {
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize, Deserialize)]
struct RawString {
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize, Deserialize)]
struct RawModelStructure {
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    outputs: Option<RawUnknowns>,
    #[serde(rename = "Derivatives", default, skip_serializing_if = "Option::is_none")]
    derivatives: Option<RawUnknowns>,
    #[serde(rename = "InitialUnknowns", default, skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<RawUnknowns>,
}

#[derive(Serialize, Deserialize)]
struct RawUnknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<RawUnknown>,
}

#[derive(Serialize, Deserialize)]
struct RawUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", default, skip_serializing_if = "Option::is_none")]
    dependencies: Option<IndexList>,
    #[serde(rename = "@dependenciesKind", default, skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<KindList>,
}

// ---------------------------------------------------------------------------
// public -> mirror (writing)

/// XSD default values are dropped so that writing what was read from a
/// minimal hand-written file reproduces it.
fn unless<T: PartialEq>(value: T, default: T) -> Option<T> {
    (value != default).then_some(value)
}

impl From<&ModelDescription> for RawModelDescription {
    fn from(md: &ModelDescription) -> Self {
        let cs = &md.co_simulation;
        RawModelDescription {
            fmi_version: md.fmi_version.clone(),
            model_name: md.model_name.clone(),
            guid: md.guid.clone(),
            description: md.description.clone(),
            author: md.author.clone(),
            version: md.version.clone(),
            copyright: md.copyright.clone(),
            license: md.license.clone(),
            generation_tool: md.generation_tool.clone(),
            generation_date_and_time: md.generation_date_and_time.clone(),
            variable_naming_convention: md.variable_naming_convention.clone(),
            number_of_event_indicators: md.number_of_event_indicators,
            co_simulation: RawCoSimulation {
                model_identifier: cs.model_identifier.clone(),
                needs_execution_tool: cs.needs_execution_tool,
                can_handle_variable_communication_step_size: cs.can_handle_variable_communication_step_size,
                can_interpolate_inputs: cs.can_interpolate_inputs,
                max_output_derivative_order: cs.max_output_derivative_order,
                can_run_asynchronuously: cs.can_run_asynchronuously,
                can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
                can_not_use_memory_management_functions: cs.can_not_use_memory_management_functions,
                can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
                can_serialize_fmu_state: cs.can_serialize_fmu_state,
                provides_directional_derivative: cs.provides_directional_derivative,
            },
            unit_definitions: (!md.unit_definitions.is_empty())
                .then(|| RawUnitDefinitions { units: md.unit_definitions.iter().map(RawUnit::from).collect() }),
            log_categories: (!md.log_categories.is_empty()).then(|| RawLogCategories {
                categories: md
                    .log_categories
                    .iter()
                    .map(|c| RawCategory { name: c.name.clone(), description: c.description.clone() })
                    .collect(),
            }),
            default_experiment: md.default_experiment.as_ref().map(|e| RawDefaultExperiment {
                start_time: double(e.start_time),
                stop_time: double(e.stop_time),
                tolerance: double(e.tolerance),
                step_size: double(e.step_size),
            }),
            model_variables: RawModelVariables {
                variables: md.model_variables.iter().map(RawScalarVariable::from).collect(),
            },
            model_structure: RawModelStructure::from(&md.model_structure),
        }
    }
}

impl From<&Unit> for RawUnit {
    fn from(u: &Unit) -> Self {
        RawUnit {
            name: u.name.clone(),
            base_unit: u.base_unit.as_ref().map(|b| RawBaseUnit {
                kg: unless(b.kg, 0),
                m: unless(b.m, 0),
                s: unless(b.s, 0),
                a: unless(b.a, 0),
                k: unless(b.k, 0),
                mol: unless(b.mol, 0),
                cd: unless(b.cd, 0),
                rad: unless(b.rad, 0),
                factor: double(unless(b.factor, 1.0)),
                offset: double(unless(b.offset, 0.0)),
            }),
            display_units: u
                .display_units
                .iter()
                .map(|d| RawDisplayUnit {
                    name: d.name.clone(),
                    factor: double(unless(d.factor, 1.0)),
                    offset: double(unless(d.offset, 0.0)),
                })
                .collect(),
        }
    }
}

impl From<&ScalarVariable> for RawScalarVariable {
    fn from(v: &ScalarVariable) -> Self {
        let mut raw = RawScalarVariable {
            name: v.name.clone(),
            value_reference: v.value_reference,
            description: v.description.clone(),
            causality: v.causality,
            variability: v.variability,
            initial: v.initial,
            real: None,
            integer: None,
            boolean: None,
            string: None,
            enumeration: None,
        };
        match &v.kind {
            VariableType::Real { declared_type, unit, display_unit, start, min, max, nominal } => {
                raw.real = Some(RawReal {
                    declared_type: declared_type.clone(),
                    unit: unit.clone(),
                    display_unit: display_unit.clone(),
                    min: double(*min),
                    max: double(*max),
                    nominal: double(*nominal),
                    start: double(*start),
                })
            }
            VariableType::Integer { start, min, max } => {
                raw.integer = Some(RawInteger { min: *min, max: *max, start: *start })
            }
            VariableType::Boolean { start } => raw.boolean = Some(RawBoolean { start: *start }),
            VariableType::String { start } => raw.string = Some(RawString { start: start.clone() }),
        }
        raw
    }
}

fn raw_unknowns(list: &[Unknown]) -> Option<RawUnknowns> {
    (!list.is_empty()).then(|| RawUnknowns {
        unknowns: list
            .iter()
            .map(|u| RawUnknown {
                index: u.index,
                dependencies: u.dependencies.clone().map(IndexList),
                dependencies_kind: u.dependencies_kind.clone().map(KindList),
            })
            .collect(),
    })
}

impl From<&ModelStructure> for RawModelStructure {
    fn from(s: &ModelStructure) -> Self {
        RawModelStructure {
            outputs: raw_unknowns(&s.outputs),
            derivatives: raw_unknowns(&s.derivatives),
            initial_unknowns: raw_unknowns(&s.initial_unknowns),
        }
    }
}

// ---------------------------------------------------------------------------
// mirror -> public (reading)

impl TryFrom<RawModelDescription> for ModelDescription {
    type Error = Error;

    fn try_from(raw: RawModelDescription) -> Result<Self, Error> {
        let cs = raw.co_simulation;
        Ok(ModelDescription {
            fmi_version: raw.fmi_version,
            model_name: raw.model_name,
            guid: raw.guid,
            description: raw.description,
            author: raw.author,
            version: raw.version,
            copyright: raw.copyright,
            license: raw.license,
            generation_tool: raw.generation_tool,
            generation_date_and_time: raw.generation_date_and_time,
            variable_naming_convention: raw.variable_naming_convention,
            number_of_event_indicators: raw.number_of_event_indicators,
            co_simulation: CoSimulation {
                model_identifier: cs.model_identifier,
                needs_execution_tool: cs.needs_execution_tool,
                can_handle_variable_communication_step_size: cs.can_handle_variable_communication_step_size,
                can_interpolate_inputs: cs.can_interpolate_inputs,
                max_output_derivative_order: cs.max_output_derivative_order,
                can_run_asynchronuously: cs.can_run_asynchronuously,
                can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
                can_not_use_memory_management_functions: cs.can_not_use_memory_management_functions,
                can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
                can_serialize_fmu_state: cs.can_serialize_fmu_state,
                provides_directional_derivative: cs.provides_directional_derivative,
            },
            unit_definitions: raw
                .unit_definitions
                .map(|d| d.units.into_iter().map(Unit::from).collect())
                .unwrap_or_default(),
            log_categories: raw
                .log_categories
                .map(|c| {
                    c.categories.into_iter().map(|c| Category { name: c.name, description: c.description }).collect()
                })
                .unwrap_or_default(),
            default_experiment: raw.default_experiment.map(|e| DefaultExperiment {
                start_time: undouble(e.start_time),
                stop_time: undouble(e.stop_time),
                tolerance: undouble(e.tolerance),
                step_size: undouble(e.step_size),
            }),
            model_variables: raw
                .model_variables
                .variables
                .into_iter()
                .map(ScalarVariable::try_from)
                .collect::<Result<_, _>>()?,
            model_structure: ModelStructure {
                outputs: public_unknowns(raw.model_structure.outputs),
                derivatives: public_unknowns(raw.model_structure.derivatives),
                initial_unknowns: public_unknowns(raw.model_structure.initial_unknowns),
            },
        })
    }
}

impl From<RawUnit> for Unit {
    fn from(u: RawUnit) -> Self {
        Unit {
            name: u.name,
            base_unit: u.base_unit.map(|b| BaseUnit {
                kg: b.kg.unwrap_or(0),
                m: b.m.unwrap_or(0),
                s: b.s.unwrap_or(0),
                a: b.a.unwrap_or(0),
                k: b.k.unwrap_or(0),
                mol: b.mol.unwrap_or(0),
                cd: b.cd.unwrap_or(0),
                rad: b.rad.unwrap_or(0),
                factor: undouble(b.factor).unwrap_or(1.0),
                offset: undouble(b.offset).unwrap_or(0.0),
            }),
            display_units: u
                .display_units
                .into_iter()
                .map(|d| DisplayUnit {
                    name: d.name,
                    factor: undouble(d.factor).unwrap_or(1.0),
                    offset: undouble(d.offset).unwrap_or(0.0),
                })
                .collect(),
        }
    }
}

impl TryFrom<RawScalarVariable> for ScalarVariable {
    type Error = Error;

    fn try_from(raw: RawScalarVariable) -> Result<Self, Error> {
        let mut kinds = Vec::new();
        if let Some(r) = raw.real {
            kinds.push(VariableType::Real {
                declared_type: r.declared_type,
                unit: r.unit,
                display_unit: r.display_unit,
                start: undouble(r.start),
                min: undouble(r.min),
                max: undouble(r.max),
                nominal: undouble(r.nominal),
            });
        }
        if let Some(i) = raw.integer {
            kinds.push(VariableType::Integer { start: i.start, min: i.min, max: i.max });
        }
        if let Some(b) = raw.boolean {
            kinds.push(VariableType::Boolean { start: b.start });
        }
        if let Some(s) = raw.string {
            kinds.push(VariableType::String { start: s.start });
        }
        let name = raw.name;
        if raw.enumeration.is_some() {
            return Err(Error::Structure(format!("variable \"{name}\": Enumeration variables are not supported")));
        }
        let kind = match kinds.len() {
            1 => kinds.pop().expect("length checked"),
            0 => {
                return Err(Error::Structure(format!(
                    "variable \"{name}\" has no <Real>, <Integer>, <Boolean> or <String> element"
                )));
            }
            _ => {
                return Err(Error::Structure(format!("variable \"{name}\" has more than one type element")));
            }
        };
        Ok(ScalarVariable {
            name,
            value_reference: raw.value_reference,
            description: raw.description,
            causality: raw.causality,
            variability: raw.variability,
            initial: raw.initial,
            kind,
        })
    }
}

fn public_unknowns(raw: Option<RawUnknowns>) -> Vec<Unknown> {
    raw.map(|list| {
        list.unknowns
            .into_iter()
            .map(|u| Unknown {
                index: u.index,
                dependencies: u.dependencies.map(|d| d.0),
                dependencies_kind: u.dependencies_kind.map(|k| k.0),
            })
            .collect()
    })
    .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_use_exponent_only_for_extreme_magnitudes() {
        assert_eq!(format_double(0.1), "0.1");
        assert_eq!(format_double(1.0), "1");
        assert_eq!(format_double(-0.0), "-0");
        assert_eq!(format_double(1e-12), "1e-12");
        assert_eq!(format_double(1e-300), "1e-300");
        assert_eq!(format_double(2.5e20), "2.5e20");
        assert_eq!(format_double(0.00001), "0.00001");
        assert_eq!(format_double(f64::INFINITY), "INF");
        assert_eq!(format_double(f64::NEG_INFINITY), "-INF");
        assert_eq!(format_double(f64::NAN), "NaN");
    }

    #[test]
    fn doubles_parse_xsd_spellings() {
        assert_eq!(parse_double(" 1.5E3 "), Some(1500.0));
        assert_eq!(parse_double("-INF"), Some(f64::NEG_INFINITY));
        assert!(parse_double("NaN").is_some_and(f64::is_nan));
        assert_eq!(parse_double("1,5"), None);
    }

    #[test]
    fn attribute_whitespace_becomes_character_references() {
        let doc = "<a x=\"l1\nl2\tt\" y=\"z\">\n  <b/>\n</a>";
        assert_eq!(escape_attribute_whitespace(doc).unwrap(), "<a x=\"l1&#10;l2&#9;t\" y=\"z\">\n  <b/>\n</a>");
        assert!(escape_attribute_whitespace("<a x=\"\u{1}\"/>").is_err());
    }
}
