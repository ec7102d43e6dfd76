//! modelDescription.xml for FMI 3.0, rendered from the same variable table as FMI 2.0's (same
//! names, value references, units, start values, ranges and dependencies), so that the two
//! archives cannot drift apart. Written as text: the FMI 3.0 schema differs from 2.0's in
//! element names (`<Float64>`, `<Int32>`, `<Enumeration>`, `<Boolean>` instead of
//! `<ScalarVariable>` with a type child), in the model structure (by value reference instead of
//! by index) and in the capability flags, and a direct writer keeps each of those visible.
//! fmpy's `validate_fmu` checks the result against the standard's XSD in the Python suite.

use crate::fmu::logger::CATEGORIES;
use crate::fmu::units::{DEG_PER_RAD, UNITS, undefined_units};
use crate::fmu::variables::{Start, Table, Typed, Variable};
use crate::fmu::{DESCRIPTION, MODEL_IDENTIFIER, MODEL_NAME};
use model_description::{Causality, Initial, Variability};
use std::fmt::Write;

/// Text as an XML attribute value.
fn attr(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\n' => o.push_str("&#10;"),
            c => o.push(c),
        }
    }
    o
}

/// A double as the XSD reads it back to the same bits (Rust's shortest round-trip form).
fn real(x: f64) -> String {
    format!("{x:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The enumeration type of a variable with named values: one per parameter, named after it.
fn enumeration_type(v: &Variable) -> Option<String> {
    let items = v.items?;
    let mut s = format!("    <EnumerationType name=\"{}\">\n", attr(&v.name));
    for (k, item) in items.iter().enumerate() {
        let _ = writeln!(s, "      <Item name=\"{}\" value=\"{k}\"/>", attr(item));
    }
    s.push_str("    </EnumerationType>\n");
    Some(s)
}

fn variable(v: &Variable) -> String {
    let element = match v.typed() {
        Typed::Float64 => "Float64",
        Typed::Int32 => "Int32",
        Typed::Enumeration => "Enumeration",
        Typed::Boolean => "Boolean",
        Typed::String => "String",
    };
    let mut s = format!(
        "    <{element} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        attr(&v.name),
        v.vr,
        attr(&v.description),
        causality(v.causality),
        variability(v.variability)
    );
    if let Some(i) = v.initial {
        let _ = write!(s, " initial=\"{}\"", initial(i));
    }
    if v.typed() == Typed::Enumeration {
        let _ = write!(s, " declaredType=\"{}\"", attr(&v.name));
    }
    if let Some(u) = v.unit {
        let _ = write!(s, " unit=\"{}\"", attr(u));
    }
    match v.typed() {
        Typed::Float64 => {
            if let Some(r) = v.range {
                if r.lo.is_finite() {
                    let _ = write!(s, " min=\"{}\"", real(r.lo));
                }
                if r.hi.is_finite() {
                    let _ = write!(s, " max=\"{}\"", real(r.hi));
                }
            }
        }
        Typed::Int32 => {
            if let (Some(lo), Some(hi)) = (v.min, v.max) {
                let _ = write!(s, " min=\"{lo}\" max=\"{hi}\"");
            }
        }
        _ => {}
    }
    match v.start {
        Some(Start::Real(x)) => {
            let _ = write!(s, " start=\"{}\"", real(x));
        }
        Some(Start::Integer(n)) => {
            let _ = write!(s, " start=\"{n}\"");
        }
        Some(Start::Boolean(b)) => {
            let _ = write!(s, " start=\"{b}\"");
        }
        // FMI 3.0 gives a String's start as a child element.
        Some(Start::String(t)) => {
            let _ = write!(s, ">\n      <Start value=\"{}\"/>\n    </String>\n", attr(t));
            return s;
        }
        None => {}
    }
    s.push_str("/>\n");
    s
}

/// The complete FMI 3.0 modelDescription.xml of this build.
pub fn model_description_xml() -> Result<String, String> {
    let table = Table::new();
    let undefined = undefined_units(&table);
    if !undefined.is_empty() {
        return Err(format!("units without a definition: {}", undefined.join(", ")));
    }
    if !table.unlisted.is_empty() {
        return Err(format!("variables without a committed value reference: {:?}", table.unlisted));
    }
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{MODEL_NAME}\" instantiationToken=\"{}\" description=\"{}\" version=\"{}\" license=\"{}\" generationTool=\"triwheel {} (src/fmi3)\" variableNamingConvention=\"structured\">",
        attr(&table.guid),
        attr(DESCRIPTION),
        env!("CARGO_PKG_VERSION"),
        attr(env!("CARGO_PKG_LICENSE")),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" canHandleVariableCommunicationStepSize=\"true\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>"
    );
    x.push_str("  <UnitDefinitions>\n");
    for &(name, kg, m, s, rad) in UNITS.iter().filter(|(n, ..)| table.vars.iter().any(|v| v.unit == Some(*n))) {
        let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit", attr(name));
        for (k, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if e != 0 {
                let _ = write!(x, " {k}=\"{e}\"");
            }
        }
        x.push_str("/>\n");
        if name.starts_with("rad") {
            let _ = writeln!(
                x,
                "      <DisplayUnit name=\"{}\" factor=\"{}\" offset=\"0.0\"/>",
                attr(&name.replacen("rad", "deg", 1)),
                real(DEG_PER_RAD)
            );
        }
        x.push_str("    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");
    let types: Vec<String> = table.vars.iter().filter_map(enumeration_type).collect();
    if !types.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        types.iter().for_each(|t| x.push_str(t));
        x.push_str("  </TypeDefinitions>\n");
    }
    x.push_str("  <LogCategories>\n");
    for (n, d) in CATEGORIES {
        let _ = writeln!(x, "    <Category name=\"{}\" description=\"{}\"/>", attr(n), attr(d));
    }
    x.push_str("  </LogCategories>\n");
    x.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"4.6\" stepSize=\"0.001\"/>\n");
    x.push_str("  <ModelVariables>\n");
    table.vars.iter().for_each(|v| x.push_str(&variable(v)));
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for v in table.outputs() {
        let deps = v
            .dependencies
            .as_ref()
            .map(|d| d.iter().map(|&i| table.vars[i].vr.to_string()).collect::<Vec<_>>().join(" "));
        match deps {
            Some(d) => {
                let _ = writeln!(x, "    <Output valueReference=\"{}\" dependencies=\"{d}\"/>", v.vr);
            }
            None => {
                let _ = writeln!(x, "    <Output valueReference=\"{}\"/>", v.vr);
            }
        }
    }
    // At initialisation every output depends on the parameters (the robot settles on the
    // ground), so no dependencies are given: "depends on all knowns" is the true statement.
    for v in table.outputs() {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", v.vr);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FMI 3.0 description names every variable of the table once, with its value
    /// reference, and FMI 3.0's element for its type (the full XSD check is fmpy's, in the
    /// Python suite).
    #[test]
    fn every_variable_once_with_its_type_and_number() {
        let xml = model_description_xml().unwrap();
        let t = Table::new();
        for v in &t.vars {
            let needle = format!(" name=\"{}\" valueReference=\"{}\"", attr(&v.name), v.vr);
            assert_eq!(xml.matches(&needle).count(), 1, "{}", v.name);
        }
        assert!(xml.contains("<Enumeration name=\"input.source\""));
        assert!(xml.contains("<Int32 name=\"gait.swing_leg\""));
        assert_eq!(xml.matches("<Output ").count(), t.outputs().count());
        assert_eq!(xml.matches(" causality=\"independent\"").count(), 1);
    }
}
