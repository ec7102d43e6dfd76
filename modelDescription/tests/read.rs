//! Reading a hand-written FMI 2.0 Co-Simulation description in the style of
//! the Modelica Association's Reference FMUs (BouncingBall), including parts
//! this crate does not model, which must be skipped rather than rejected.

use model_description::*;

const BOUNCING_BALL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- hand-written for this test -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BouncingBall"
  description="Ball dropped from 1 m &amp; bouncing&#10;until it rests"
  guid="{a7b3c2d1-0000-4e6f-9abc-123456789abc}"
  generationTool="by hand"
  numberOfEventIndicators="1">

  <CoSimulation
    modelIdentifier="BouncingBall"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="1"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true">
    <SourceFiles>
      <File name="all.c"/>
    </SourceFiles>
  </CoSimulation>

  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g_n" factor="0.10197162129779283"/>
    </Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Position">
      <Real quantity="Position" unit="m"/>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Log events"/>
    <Category name="logStatusError" description="Log error messages"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="3" stepSize="1E-2"/>

  <VendorAnnotations>
    <Tool name="someTool"><anything at="all"/></Tool>
  </VendorAnnotations>

  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" variability="continuous" initial="exact" description="Position of the ball">
      <Real quantity="Position" unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2" causality="local" variability="continuous" initial="calculated" description="Derivative of h">
      <Real unit="m/s" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="3" causality="output" variability="continuous" initial="exact" description="Velocity of the ball">
      <Real unit="m/s" start="0" reinit="true"/>
    </ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="4" causality="local" variability="continuous" initial="calculated" description="Derivative of v">
      <Real unit="m/s2" displayUnit="g_n" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="Gravity acting on the ball">
      <Real unit="m/s2" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="6" causality="parameter" variability="tunable" initial="exact" description="Coefficient of restitution">
      <Real min="0" max="1" start="0.7"/>
      <Annotations><Tool name="x"/></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_min" valueReference="7" variability="constant" initial="exact" description="Velocity below which the ball stops bouncing">
      <Real unit="m/s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="bounces" valueReference="0" causality="output" variability="discrete">
      <Integer min="0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="4"/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies=" "/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="5"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
"#;

fn bouncing_ball() -> ModelDescription {
    ModelDescription::from_xml(BOUNCING_BALL).expect("hand-written FMI 2.0 file must parse")
}

#[test]
fn header_attributes() {
    let md = bouncing_ball();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "BouncingBall");
    assert_eq!(md.guid, "{a7b3c2d1-0000-4e6f-9abc-123456789abc}");
    assert_eq!(md.description.as_deref(), Some("Ball dropped from 1 m & bouncing\nuntil it rests"));
    assert_eq!(md.generation_tool.as_deref(), Some("by hand"));
    assert_eq!(md.author, None);
    assert_eq!(md.variable_naming_convention, None);
    assert_eq!(md.number_of_event_indicators, Some(1));
}

#[test]
fn co_simulation_flags_and_defaults() {
    let cs = bouncing_ball().co_simulation;
    assert_eq!(
        cs,
        CoSimulation {
            model_identifier: "BouncingBall".into(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        }
    );
}

#[test]
fn units_categories_experiment() {
    let md = bouncing_ball();
    assert_eq!(md.unit_definitions.len(), 4);
    let acc = &md.unit_definitions[3];
    assert_eq!(acc.name, "m/s2");
    assert_eq!(acc.base_unit, Some(BaseUnit { m: 1, s: -2, ..BaseUnit::default() }));
    assert_eq!(acc.base_unit.as_ref().unwrap().factor, 1.0);
    assert_eq!(acc.display_units, vec![DisplayUnit { name: "g_n".into(), factor: 0.10197162129779283, offset: 0.0 }]);
    assert_eq!(
        md.log_categories,
        vec![
            Category { name: "logEvents".into(), description: Some("Log events".into()) },
            Category { name: "logStatusError".into(), description: Some("Log error messages".into()) },
        ]
    );
    assert_eq!(
        md.default_experiment,
        Some(DefaultExperiment { start_time: Some(0.0), stop_time: Some(3.0), tolerance: None, step_size: Some(0.01) })
    );
}

#[test]
fn variables() {
    let md = bouncing_ball();
    let names: Vec<&str> = md.model_variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["time", "h", "der(h)", "v", "der(v)", "g", "e", "v_min", "bounces"]);

    let h = &md.model_variables[1];
    assert_eq!(h.value_reference, 1);
    assert_eq!(h.description.as_deref(), Some("Position of the ball"));
    assert_eq!(h.causality, Some(Causality::Output));
    assert_eq!(h.variability, Some(Variability::Continuous));
    assert_eq!(h.initial, Some(Initial::Exact));
    assert_eq!(
        h.kind,
        VariableType::Real {
            declared_type: None,
            unit: Some("m".into()),
            display_unit: None,
            start: Some(1.0),
            min: None,
            max: None,
            nominal: None,
        }
    );

    let g = &md.model_variables[5];
    assert_eq!((g.causality, g.variability), (Some(Causality::Parameter), Some(Variability::Fixed)));
    assert!(matches!(g.kind, VariableType::Real { start: Some(s), .. } if s == -9.81));

    let e = &md.model_variables[6];
    assert!(matches!(
        e.kind,
        VariableType::Real { min: Some(0.0), max: Some(1.0), start: Some(s), .. } if s == 0.7
    ));

    let v_min = &md.model_variables[7];
    assert_eq!(v_min.causality, None);
    assert_eq!(v_min.variability, Some(Variability::Constant));

    assert_eq!(md.model_variables[8].kind, VariableType::Integer { start: None, min: Some(0), max: None });
}

#[test]
fn model_structure() {
    let ms = bouncing_ball().model_structure;
    let idx = |l: &[Unknown]| l.iter().map(|u| u.index).collect::<Vec<_>>();
    assert_eq!(idx(&ms.outputs), [2, 4, 9]);
    assert_eq!(ms.outputs[0].dependencies, None);
    assert_eq!(ms.outputs[2].dependencies, Some(vec![]));
    assert_eq!(
        ms.derivatives,
        vec![
            Unknown { index: 3, dependencies: Some(vec![4]), dependencies_kind: Some(vec![DependencyKind::Dependent]) },
            Unknown { index: 5, dependencies: Some(vec![]), dependencies_kind: None },
        ]
    );
    assert_eq!(idx(&ms.initial_unknowns), [3, 5, 9]);
}

#[test]
fn hand_written_file_passes_check() {
    assert_eq!(bouncing_ball().check(), Ok(()));
}

#[test]
fn reading_what_was_written_from_the_hand_written_file_is_stable() {
    let md = bouncing_ball();
    let xml = md.to_xml().unwrap();
    assert_eq!(ModelDescription::from_xml(&xml).unwrap(), md);
}

fn minimal(body: &str) -> String {
    format!(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>{body}</ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
    )
}

#[test]
fn minimal_document_reads_with_defaults() {
    let md = ModelDescription::from_xml(&minimal("")).unwrap();
    assert!(md.model_variables.is_empty());
    assert!(md.unit_definitions.is_empty() && md.log_categories.is_empty());
    assert_eq!(md.default_experiment, None);
    assert_eq!(md.model_structure, ModelStructure::default());
    assert!(!md.co_simulation.can_get_and_set_fmu_state);
}

#[test]
fn wrong_root_is_rejected() {
    let err = ModelDescription::from_xml(r#"<fmiModelDescriptionX fmiVersion="2.0"/>"#).unwrap_err();
    assert!(matches!(&err, Error::Structure(m) if m.contains("fmiModelDescriptionX")), "{err}");
}

#[test]
fn missing_co_simulation_is_rejected() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <ModelExchange modelIdentifier="M"/>
  <ModelVariables/>
  <ModelStructure/>
</fmiModelDescription>"#;
    assert!(matches!(ModelDescription::from_xml(xml), Err(Error::Xml(_))));
}

#[test]
fn malformed_values_are_rejected() {
    let bad_float = minimal(r#"<ScalarVariable name="x" valueReference="0"><Real start="1,5"/></ScalarVariable>"#);
    assert!(matches!(ModelDescription::from_xml(&bad_float), Err(Error::Xml(_))));
    let bad_enum =
        minimal(r#"<ScalarVariable name="x" valueReference="0" causality="sideways"><Real/></ScalarVariable>"#);
    assert!(matches!(ModelDescription::from_xml(&bad_enum), Err(Error::Xml(_))));
    let unclosed = "<fmiModelDescription fmiVersion=\"2.0\"><CoSimulation";
    assert!(ModelDescription::from_xml(unclosed).is_err());
}

#[test]
fn variable_without_or_with_unsupported_type_is_rejected() {
    let none = minimal(r#"<ScalarVariable name="lonely" valueReference="0"/>"#);
    assert!(matches!(ModelDescription::from_xml(&none), Err(Error::Structure(m)) if m.contains("\"lonely\"")));
    let enumeration = minimal(
        r#"<ScalarVariable name="mode" valueReference="0"><Enumeration declaredType="T" start="1"/></ScalarVariable>"#,
    );
    assert!(matches!(
        ModelDescription::from_xml(&enumeration),
        Err(Error::Structure(m)) if m.contains("\"mode\"") && m.contains("Enumeration")
    ));
    let two = minimal(r#"<ScalarVariable name="both" valueReference="0"><Real/><Integer/></ScalarVariable>"#);
    assert!(matches!(ModelDescription::from_xml(&two), Err(Error::Structure(m)) if m.contains("\"both\"")));
}
