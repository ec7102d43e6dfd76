//! Floats must survive write -> read bit for bit and be written in their
//! shortest form, because parameters such as the deg factor are compared
//! exactly by importers and by the FMU's own consistency test.

mod common;

use common::*;
use model_description::*;

/// Writes `value` as the start value of a parameter and returns the written
/// attribute text and the value read back.
fn through_xml(value: f64) -> (String, f64) {
    let mut md = sample();
    var_mut(&mut md, "k").kind = real(Some(value));
    let xml = md.to_xml().unwrap();
    let line = xml
        .lines()
        .skip_while(|l| !l.contains(r#"name="k""#))
        .nth(1)
        .expect("Real element follows the ScalarVariable line")
        .trim()
        .to_owned();
    let back = ModelDescription::from_xml(&xml).unwrap();
    let VariableType::Real { start: Some(read), .. } = back.model_variables[index_of(&back, "k") - 1].kind else {
        panic!("k lost its start value");
    };
    (line, read)
}

#[test]
fn awkward_values_are_shortest_and_exact() {
    for (value, text) in [
        (0.1, "0.1"),
        (1.0 / 3.0, "0.3333333333333333"),
        (2.0 / 3.0, "0.6666666666666666"),
        (1e-300, "1e-300"),
        (1e-12, "1e-12"),
        (DEG, "57.29577951308232"),
        (0.1 + 0.2, "0.30000000000000004"),
        (5e-324, "5e-324"),
        (f64::MAX, "1.7976931348623157e308"),
        (f64::MIN_POSITIVE, "2.2250738585072014e-308"),
        (-0.0, "-0"),
        (123456.789, "123456.789"),
        (1e16, "1e16"),
        (9007199254740993.0, "9007199254740992"),
        (-2.5, "-2.5"),
    ] {
        let (line, read) = through_xml(value);
        assert_eq!(line, format!(r#"<Real start="{text}"/>"#), "for {value:e}");
        assert_eq!(read.to_bits(), value.to_bits(), "{value:e} read back as {read:e}");
    }
}

#[test]
fn non_finite_values_use_xsd_spelling() {
    let (line, read) = through_xml(f64::INFINITY);
    assert_eq!(line, r#"<Real start="INF"/>"#);
    assert_eq!(read, f64::INFINITY);
    let (line, read) = through_xml(f64::NEG_INFINITY);
    assert_eq!(line, r#"<Real start="-INF"/>"#);
    assert_eq!(read, f64::NEG_INFINITY);
    let (line, read) = through_xml(f64::NAN);
    assert_eq!(line, r#"<Real start="NaN"/>"#);
    assert!(read.is_nan());
}

#[test]
fn every_float_attribute_round_trips() {
    let awkward = [0.1, 1.0 / 3.0, 1e-300, DEG];
    let mut md = sample();
    md.default_experiment = Some(DefaultExperiment {
        start_time: Some(awkward[0]),
        stop_time: Some(awkward[1]),
        tolerance: Some(awkward[2]),
        step_size: Some(awkward[3]),
    });
    md.unit_definitions[0].base_unit.as_mut().unwrap().factor = awkward[1];
    md.unit_definitions[0].base_unit.as_mut().unwrap().offset = awkward[2];
    md.unit_definitions[0].display_units[0].offset = awkward[0];
    if let VariableType::Real { min, max, nominal, .. } = &mut var_mut(&mut md, "body.angle").kind {
        *min = Some(-awkward[3]);
        *max = Some(awkward[3]);
        *nominal = Some(awkward[1]);
    }
    let xml = md.to_xml().unwrap();
    assert!(xml.contains(r#"<DefaultExperiment startTime="0.1" stopTime="0.3333333333333333" tolerance="1e-300" stepSize="57.29577951308232"/>"#), "{xml}");
    assert!(xml.contains(r#"<BaseUnit rad="1" factor="0.3333333333333333" offset="1e-300"/>"#), "{xml}");
    assert_eq!(ModelDescription::from_xml(&xml).unwrap(), md);
}

#[test]
fn xsd_spellings_are_read() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <CoSimulation modelIdentifier="M"/>
  <DefaultExperiment startTime=" 0.0 " stopTime="1.5E3" tolerance="+1e-4" stepSize=".5"/>
  <ModelVariables/>
  <ModelStructure/>
</fmiModelDescription>"#;
    let e = ModelDescription::from_xml(xml).unwrap().default_experiment.unwrap();
    assert_eq!(
        e,
        DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(1500.0),
            tolerance: Some(1e-4),
            step_size: Some(0.5)
        }
    );
}
