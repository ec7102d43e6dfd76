//! Writing then reading must be lossless and writing must be deterministic,
//! because the FMU build regenerates the XML and compares it with what the
//! binary reports.

mod common;

use common::*;
use model_description::*;

#[test]
fn sample_is_valid() {
    assert_eq!(sample().check(), Ok(()));
}

#[test]
fn write_read_write_is_lossless_and_stable() {
    let md = sample();
    let xml = md.to_xml().unwrap();
    let back = ModelDescription::from_xml(&xml).unwrap();
    assert_eq!(back, md);
    assert_eq!(back.to_xml().unwrap(), xml);
    assert_eq!(md.to_xml().unwrap(), xml, "same input must give the same bytes");
}

#[test]
fn document_starts_with_declaration_and_root() {
    let xml = sample().to_xml().unwrap();
    let mut lines = xml.lines();
    assert_eq!(lines.next(), Some(r#"<?xml version="1.0" encoding="UTF-8"?>"#));
    assert!(lines.next().unwrap().starts_with(r#"<fmiModelDescription fmiVersion="2.0" modelName="#));
    assert!(xml.trim_end().ends_with("</fmiModelDescription>"));
}

#[test]
fn elements_follow_xsd_order() {
    let xml = sample().to_xml().unwrap();
    let order = [
        "<CoSimulation ",
        "<UnitDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment ",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let positions: Vec<usize> =
        order.iter().map(|tag| xml.find(tag).unwrap_or_else(|| panic!("{tag} missing in\n{xml}"))).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "order wrong in\n{xml}");
    assert!(!xml.contains("Derivatives"), "empty Derivatives must be omitted");
    assert!(!xml.contains("TypeDefinitions"));
}

#[test]
fn attributes_are_spelled_as_in_the_standard() {
    let xml = sample().to_xml().unwrap();
    for expected in [
        r#"guid="{8c4e810f-3df3-4a00-8276-176fa3c9f000}""#,
        r#"variableNamingConvention="structured""#,
        r#"numberOfEventIndicators="0""#,
        r#"generationDateAndTime="2024-01-01T00:00:00Z""#,
        r#"<CoSimulation modelIdentifier="triwheel" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true""#,
        r#"canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        r#"<BaseUnit rad="1"/>"#,
        r#"<DisplayUnit name="deg" factor="57.29577951308232"/>"#,
        r#"<BaseUnit K="1" offset="273.15"/>"#,
        r#"<DisplayUnit name="degF" factor="1.8" offset="32"/>"#,
        r#"<Unit name="N.m"/>"#,
        r#"<Category name="logAll"/>"#,
        r#"<DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.001"/>"#,
        r#"<ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">"#,
        r#"<Real unit="rad" displayUnit="deg" min="-3.5" max="3.5" nominal="1"/>"#,
        r#"causality="calculatedParameter" variability="fixed">"#,
        r#"<Integer min="0"/>"#,
        r#"<Boolean start="true"/>"#,
        r#"<Boolean start="false"/>"#,
        r#"<Unknown index="5" dependencies="1 4" dependenciesKind="dependent discrete"/>"#,
        r#"<Unknown index="7" dependencies="" dependenciesKind=""/>"#,
        r#"<Unknown index="9"/>"#,
        r#"<Unknown index="13" dependencies="4"/>"#,
    ] {
        assert!(xml.contains(expected), "missing {expected} in\n{xml}");
    }
}

#[test]
fn special_characters_are_escaped_in_attributes() {
    let xml = sample().to_xml().unwrap();
    assert!(xml.contains(r#"modelName="Triwheel &lt;walking&gt; &amp; &quot;rolling&quot; &apos;robot&apos;""#));
    assert!(xml.contains(r#"start="a&amp;b &lt;&quot;x&quot;&gt; &apos;y&apos;""#));
    // A literal line break would be normalized to a space by other parsers.
    assert!(xml.contains(r#"description="Body mass&#10;in kilograms &amp; more""#), "{xml}");
}

#[test]
fn empty_model_structure_is_still_written() {
    let mut md = sample();
    md.model_variables.clear();
    md.model_structure = ModelStructure::default();
    md.unit_definitions.clear();
    md.log_categories.clear();
    md.default_experiment = None;
    let xml = md.to_xml().unwrap();
    assert!(xml.contains("<ModelStructure/>"), "{xml}");
    assert!(xml.contains("<ModelVariables/>"), "{xml}");
    assert!(!xml.contains("UnitDefinitions") && !xml.contains("LogCategories"));
    assert!(!xml.contains("DefaultExperiment"));
    assert_eq!(ModelDescription::from_xml(&xml).unwrap(), md);
}

#[test]
fn unrepresentable_control_character_is_an_error() {
    let mut md = sample();
    md.description = Some("bell\u{7}".into());
    assert!(matches!(md.to_xml(), Err(Error::Structure(_))));
}
