//! Serde mirror of the FMI 2.0 XML layout and the conversions to and from
//! the public types.
//!
//! The mirror exists so that XML concerns (attribute names with quick-xml's
//! `@` prefix, wrapper elements such as `<UnitDefinitions>`, omitted
//! defaults, `xs:double` and `xs:list` spelling) stay out of the public API.
//!
//! This file has the entry points ([`write`], [`read`]), the passes around quick-xml and the
//! mirror types; `lexical.rs` has the `xs:double` and `xs:list` spellings, `convert.rs` the
//! conversions between the mirror and the public types (a child module, so it reads and builds
//! the mirror's private fields).

use quick_xml::events::Event;
use quick_xml::se::{QuoteLevel, Serializer};
use serde::{Deserialize, Serialize};

use crate::{Causality, Error, Initial, ModelDescription, Variability};

mod convert;
mod lexical;

pub(crate) use lexical::kind_name;
use lexical::{Double, IndexList, KindList};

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribute_whitespace_becomes_character_references() {
        let doc = "<a x=\"l1\nl2\tt\" y=\"z\">\n  <b/>\n</a>";
        assert_eq!(escape_attribute_whitespace(doc).unwrap(), "<a x=\"l1&#10;l2&#9;t\" y=\"z\">\n  <b/>\n</a>");
        assert!(escape_attribute_whitespace("<a x=\"\u{1}\"/>").is_err());
    }
}
