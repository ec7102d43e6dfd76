//! One test per structural rule: start from the valid sample, break exactly
//! one thing, and require a message that names the culprit.

mod common;

use common::*;
use model_description::*;

#[track_caller]
fn rejected(md: &ModelDescription, needles: &[&str]) {
    let problems = md.check().expect_err("description should be rejected");
    assert!(
        problems.iter().any(|m| needles.iter().all(|n| m.contains(n))),
        "no message containing all of {needles:?} in {problems:#?}"
    );
}

#[track_caller]
fn accepted(md: &ModelDescription) {
    assert_eq!(md.check(), Ok(()));
}

fn set_start(v: &mut ScalarVariable, value: Option<f64>) {
    match &mut v.kind {
        VariableType::Real { start, .. } => *start = value,
        other => panic!("not Real: {other:?}"),
    }
}

#[test]
fn baseline_is_valid() {
    accepted(&sample());
}

// --- header and capabilities ----------------------------------------------

#[test]
fn guid_must_not_be_empty() {
    let mut md = sample();
    md.guid = "  ".into();
    rejected(&md, &["guid"]);
}

#[test]
fn fmi_version_must_be_2_0() {
    let mut md = sample();
    md.fmi_version = "3.0".into();
    rejected(&md, &["fmiVersion", "3.0"]);
}

#[test]
fn model_identifier_must_be_a_c_identifier() {
    let mut md = sample();
    md.co_simulation.model_identifier = "3wheel-robot".into();
    rejected(&md, &["modelIdentifier", "3wheel-robot"]);
}

#[test]
fn serialize_state_requires_get_and_set_state() {
    let mut md = sample();
    md.co_simulation.can_get_and_set_fmu_state = false;
    rejected(&md, &["canSerializeFMUstate", "canGetAndSetFMUstate"]);
    md.co_simulation.can_serialize_fmu_state = false;
    accepted(&md);
}

#[test]
fn naming_convention_is_flat_or_structured() {
    let mut md = sample();
    md.variable_naming_convention = Some("tree".into());
    rejected(&md, &["variableNamingConvention", "tree"]);
}

#[test]
fn default_experiment_must_be_sane() {
    let mut md = sample();
    md.default_experiment.as_mut().unwrap().stop_time = Some(-1.0);
    rejected(&md, &["stopTime"]);
    let mut md = sample();
    md.default_experiment.as_mut().unwrap().step_size = Some(0.0);
    rejected(&md, &["stepSize"]);
}

#[test]
fn log_category_names_are_unique() {
    let mut md = sample();
    md.log_categories[1].name = "logEvents".into();
    rejected(&md, &["category \"logEvents\"", "more than once"]);
}

// --- uniqueness -------------------------------------------------------------

#[test]
fn names_are_unique() {
    let mut md = sample();
    var_mut(&mut md, "k").name = "m".into();
    rejected(&md, &["variable \"m\"", "more than once"]);
}

#[test]
fn value_references_are_unique_per_base_type() {
    let mut md = sample();
    var_mut(&mut md, "k").value_reference = 1; // "m" is Real vr 1
    rejected(&md, &["variable \"k\"", "valueReference 1", "\"m\""]);

    // The same number in another base type is a different variable.
    let md = sample();
    assert_eq!(md.model_variables[1].value_reference, md.model_variables[8].value_reference);
    accepted(&md);
}

#[test]
fn only_one_independent_variable() {
    let mut md = sample();
    let mut t2 = md.model_variables[0].clone();
    t2.name = "time2".into();
    t2.value_reference = 99;
    md.model_variables.push(t2);
    rejected(&md, &["variable \"time2\"", "only one independent"]);
}

// --- causality / variability / initial ---------------------------------------

#[test]
fn illegal_causality_variability_combinations() {
    for (name, causality, variability) in [
        ("torque", Causality::Input, Variability::Constant),
        ("torque", Causality::Input, Variability::Fixed),
        ("speed", Causality::Output, Variability::Tunable),
        ("k", Causality::Parameter, Variability::Continuous),
        ("mass_total", Causality::CalculatedParameter, Variability::Discrete),
        ("time", Causality::Independent, Variability::Discrete),
    ] {
        let mut md = sample();
        let v = var_mut(&mut md, name);
        v.causality = Some(causality);
        v.variability = Some(variability);
        rejected(&md, &[&format!("variable \"{name}\""), "is not allowed"]);
    }
}

#[test]
fn input_must_not_have_initial() {
    let mut md = sample();
    var_mut(&mut md, "torque").initial = Some(Initial::Exact);
    rejected(&md, &["variable \"torque\"", "must not have an initial"]);
}

#[test]
fn independent_must_not_have_initial() {
    let mut md = sample();
    var_mut(&mut md, "time").initial = Some(Initial::Calculated);
    rejected(&md, &["variable \"time\"", "must not have an initial"]);
}

#[test]
fn parameter_initial_must_be_exact() {
    let mut md = sample();
    var_mut(&mut md, "k").initial = Some(Initial::Approx);
    rejected(&md, &["variable \"k\"", "initial=\"approx\" is not allowed"]);
}

#[test]
fn calculated_parameter_initial_cannot_be_exact() {
    let mut md = sample();
    let v = var_mut(&mut md, "mass_total");
    v.initial = Some(Initial::Exact);
    set_start(v, Some(2.0));
    rejected(&md, &["variable \"mass_total\"", "initial=\"exact\" is not allowed"]);
}

#[test]
fn constant_initial_must_be_exact() {
    let mut md = sample();
    let v = var_mut(&mut md, "g");
    v.initial = Some(Initial::Calculated);
    set_start(v, None);
    rejected(&md, &["variable \"g\"", "initial=\"calculated\" is not allowed"]);
}

// --- start values -------------------------------------------------------------

#[test]
fn parameter_needs_start() {
    let mut md = sample();
    set_start(var_mut(&mut md, "k"), None);
    rejected(&md, &["variable \"k\"", "start value is required", "initial=\"exact\""]);
}

#[test]
fn input_needs_start() {
    let mut md = sample();
    set_start(var_mut(&mut md, "torque"), None);
    rejected(&md, &["variable \"torque\"", "start value is required", "input"]);
    let mut md = sample();
    var_mut(&mut md, "enable").kind = VariableType::Boolean { start: None };
    rejected(&md, &["variable \"enable\"", "start value is required"]);
}

#[test]
fn approx_needs_start() {
    let mut md = sample();
    var_mut(&mut md, "body.angle").initial = Some(Initial::Approx);
    rejected(&md, &["variable \"body.angle\"", "start value is required", "approx"]);
}

#[test]
fn calculated_must_not_have_start() {
    let mut md = sample();
    set_start(var_mut(&mut md, "mass_total"), Some(3.0));
    rejected(&md, &["variable \"mass_total\"", "must not have a start value", "calculated"]);
    // The default of a discrete output is calculated, too.
    let mut md = sample();
    let v = var_mut(&mut md, "n_steps");
    v.initial = None;
    v.kind = VariableType::Integer { start: Some(0), min: Some(0), max: None };
    rejected(&md, &["variable \"n_steps\"", "must not have a start value"]);
}

#[test]
fn independent_must_not_have_start() {
    let mut md = sample();
    set_start(var_mut(&mut md, "time"), Some(0.0));
    rejected(&md, &["variable \"time\"", "independent variable must not have a start"]);
}

// --- types, bounds, units ---------------------------------------------------

#[test]
fn non_real_must_not_be_continuous() {
    let mut md = sample();
    var_mut(&mut md, "counter").variability = Some(Variability::Continuous);
    rejected(&md, &["variable \"counter\"", "only Real variables can be continuous"]);
    // Absent variability means continuous.
    let mut md = sample();
    var_mut(&mut md, "label").variability = None;
    var_mut(&mut md, "label").causality = Some(Causality::Local);
    var_mut(&mut md, "label").kind = VariableType::String { start: None };
    rejected(&md, &["variable \"label\"", "only Real variables can be continuous"]);
}

#[test]
fn independent_must_be_real() {
    let mut md = sample();
    var_mut(&mut md, "time").kind = VariableType::Integer { start: None, min: None, max: None };
    rejected(&md, &["variable \"time\"", "independent variable must be Real"]);
}

#[test]
fn bounds_are_consistent() {
    let mut md = sample();
    if let VariableType::Real { min, max, .. } = &mut var_mut(&mut md, "body.angle").kind {
        *min = Some(4.0);
        *max = Some(3.0);
    }
    rejected(&md, &["variable \"body.angle\"", "min 4 is greater than max 3"]);
    let mut md = sample();
    set_start(var_mut(&mut md, "m"), Some(-1.0));
    rejected(&md, &["variable \"m\"", "start -1 is below min 0"]);
    let mut md = sample();
    let v = var_mut(&mut md, "contact");
    v.initial = None;
    v.kind = VariableType::Boolean { start: None };
    let v = var_mut(&mut md, "n_steps");
    v.kind = VariableType::Integer { start: None, min: Some(5), max: Some(1) };
    rejected(&md, &["variable \"n_steps\"", "min 5 is greater than max 1"]);
}

#[test]
fn unit_must_be_defined() {
    let mut md = sample();
    if let VariableType::Real { unit, .. } = &mut var_mut(&mut md, "m").kind {
        *unit = Some("lb".into());
    }
    rejected(&md, &["variable \"m\"", "unit \"lb\" is not defined"]);
}

#[test]
fn display_unit_must_belong_to_the_unit() {
    let mut md = sample();
    if let VariableType::Real { display_unit, .. } = &mut var_mut(&mut md, "body.angle").kind {
        *display_unit = Some("degF".into()); // defined, but in degC
    }
    rejected(&md, &["variable \"body.angle\"", "displayUnit \"degF\" is not defined in unit \"rad\""]);
}

#[test]
fn display_unit_needs_a_unit() {
    let mut md = sample();
    if let VariableType::Real { display_unit, .. } = &mut var_mut(&mut md, "k").kind {
        *display_unit = Some("deg".into());
    }
    rejected(&md, &["variable \"k\"", "displayUnit \"deg\" is given without a unit"]);
}

#[test]
fn unit_names_are_unique() {
    let mut md = sample();
    md.unit_definitions[1].name = "rad".into();
    rejected(&md, &["unit \"rad\"", "more than once"]);
}

#[test]
fn declared_type_cannot_be_resolved() {
    let mut md = sample();
    if let VariableType::Real { declared_type, .. } = &mut var_mut(&mut md, "k").kind {
        *declared_type = Some("Stiffness".into());
    }
    rejected(&md, &["variable \"k\"", "declaredType \"Stiffness\""]);
}

// --- ModelStructure: Outputs ------------------------------------------------

#[test]
fn every_output_is_listed() {
    let mut md = sample();
    md.model_structure.outputs.remove(1); // n_steps
    rejected(&md, &["ModelStructure/Outputs", "variable \"n_steps\" (index 7) is missing"]);
}

#[test]
fn only_outputs_are_listed() {
    let mut md = sample();
    md.model_structure.outputs.push(unknown(index_of(&md, "counter")));
    rejected(&md, &["ModelStructure/Outputs", "variable \"counter\"", "must not be listed"]);
}

#[test]
fn outputs_are_in_variable_order() {
    let mut md = sample();
    md.model_structure.outputs.swap(0, 1);
    rejected(&md, &["ModelStructure/Outputs", "\"body.angle\" (index 5) is out of order"]);
}

#[test]
fn outputs_are_not_duplicated() {
    let mut md = sample();
    md.model_structure.outputs.push(unknown(13));
    rejected(&md, &["ModelStructure/Outputs", "\"speed\" (index 13) is listed more than once"]);
}

#[test]
fn unknown_index_in_range() {
    let mut md = sample();
    md.model_structure.outputs.push(unknown(99));
    rejected(&md, &["ModelStructure/Outputs", "index 99 (out of range 1..=13)"]);
    let mut md = sample();
    md.model_structure.outputs.insert(0, unknown(0));
    rejected(&md, &["index 0 (out of range"]);
}

// --- ModelStructure: InitialUnknowns ----------------------------------------

#[test]
fn calculated_parameter_is_an_initial_unknown() {
    let mut md = sample();
    md.model_structure.initial_unknowns.remove(1); // mass_total
    rejected(&md, &["ModelStructure/InitialUnknowns", "variable \"mass_total\" (index 6) is missing"]);
}

#[test]
fn calculated_output_is_an_initial_unknown() {
    let mut md = sample();
    md.model_structure.initial_unknowns.remove(0); // body.angle
    rejected(&md, &["ModelStructure/InitialUnknowns", "variable \"body.angle\" (index 5) is missing"]);
}

#[test]
fn exact_output_is_not_an_initial_unknown() {
    let mut md = sample();
    md.model_structure.initial_unknowns.push(unknown(index_of(&md, "speed")));
    rejected(&md, &["ModelStructure/InitialUnknowns", "variable \"speed\" (index 13) must not be listed"]);
}

#[test]
fn approx_output_becomes_an_initial_unknown() {
    // Making "speed" approx keeps its start but makes it an initial unknown.
    let mut md = sample();
    var_mut(&mut md, "speed").initial = Some(Initial::Approx);
    rejected(&md, &["variable \"speed\" (index 13) is missing"]);
    md.model_structure.initial_unknowns.push(unknown(13));
    accepted(&md);
}

#[test]
fn initial_unknowns_sorted_and_unique() {
    let mut md = sample();
    md.model_structure.initial_unknowns.swap(1, 2);
    rejected(&md, &["ModelStructure/InitialUnknowns", "\"mass_total\" (index 6) is out of order"]);
    let mut md = sample();
    md.model_structure.initial_unknowns.push(unknown(7));
    rejected(&md, &["ModelStructure/InitialUnknowns", "\"n_steps\" (index 7) is listed more than once"]);
}

// --- ModelStructure: Derivatives -----------------------------------------------

#[test]
fn derivative_must_be_continuous_real() {
    let mut md = sample();
    md.model_structure.derivatives.push(unknown(index_of(&md, "counter")));
    rejected(&md, &["ModelStructure/Derivatives", "variable \"counter\" (index 12) must be a continuous Real"]);
}

#[test]
fn derivative_with_calculated_initial_is_an_initial_unknown() {
    let mut md = sample();
    let mut der = var("der(body.angle)", 20, Some(Causality::Local), None, None, real(None));
    der.description = Some("angular velocity".into());
    md.model_variables.push(der);
    md.model_structure.derivatives.push(unknown(14));
    rejected(&md, &["ModelStructure/InitialUnknowns", "variable \"der(body.angle)\" (index 14) is missing"]);
    md.model_structure.initial_unknowns.push(unknown(14));
    accepted(&md);
}

// --- ModelStructure: dependencies ---------------------------------------------

#[test]
fn dependencies_and_kinds_have_equal_length() {
    let mut md = sample();
    md.model_structure.outputs[0].dependencies_kind = Some(vec![DependencyKind::Dependent]);
    rejected(&md, &["Outputs: Unknown \"body.angle\" (index 5)", "2 entries but dependenciesKind has 1"]);
}

#[test]
fn kinds_need_dependencies() {
    let mut md = sample();
    md.model_structure.outputs[2].dependencies_kind = Some(vec![]);
    rejected(&md, &["Unknown \"contact\" (index 9)", "dependenciesKind is given without dependencies"]);
}

#[test]
fn dependency_index_in_range() {
    let mut md = sample();
    md.model_structure.outputs[3].dependencies = Some(vec![42]);
    rejected(&md, &["Unknown \"speed\" (index 13)", "dependency index 42 (out of range"]);
}

#[test]
fn dependency_not_on_itself() {
    let mut md = sample();
    md.model_structure.outputs[3].dependencies = Some(vec![13]);
    rejected(&md, &["Unknown \"speed\" (index 13)", "depends on itself"]);
}

#[test]
fn dependency_not_duplicated() {
    let mut md = sample();
    md.model_structure.outputs[3].dependencies = Some(vec![4, 4]);
    rejected(&md, &["Unknown \"speed\" (index 13)", "\"torque\" (index 4) is listed more than once"]);
}

#[test]
fn output_depends_only_on_runtime_knowns() {
    // A parameter is not a known of an output during simulation.
    let mut md = sample();
    md.model_structure.outputs[3].dependencies = Some(vec![index_of(&md, "m")]);
    rejected(&md, &["Outputs: Unknown \"speed\" (index 13)", "dependency \"m\" (index 2) is not a known"]);
    // Another output is not a known either (no states without Derivatives).
    let mut md = sample();
    md.model_structure.outputs[3].dependencies = Some(vec![5]);
    rejected(&md, &["Unknown \"speed\" (index 13)", "dependency \"body.angle\" (index 5) is not a known"]);
}

#[test]
fn initial_unknown_depends_only_on_initial_knowns() {
    let mut md = sample();
    md.model_structure.initial_unknowns[1].dependencies = Some(vec![index_of(&md, "n_steps")]);
    rejected(
        &md,
        &["InitialUnknowns: Unknown \"mass_total\" (index 6)", "dependency \"n_steps\" (index 7) is not a known"],
    );
}

#[test]
fn initial_unknown_kinds_are_dependent_or_constant() {
    let mut md = sample();
    md.model_structure.initial_unknowns[1].dependencies_kind = Some(vec![DependencyKind::Tunable]);
    rejected(&md, &["Unknown \"mass_total\" (index 6)", "dependenciesKind \"tunable\" is not allowed"]);
}

#[test]
fn all_problems_are_reported_at_once() {
    let mut md = sample();
    md.guid.clear();
    set_start(var_mut(&mut md, "k"), None);
    md.model_structure.outputs.clear();
    let problems = md.check().unwrap_err();
    assert!(problems.len() >= 2 + 4, "{problems:#?}");
}
