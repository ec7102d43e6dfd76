//! A representative, valid description shared by the integration tests, so
//! that every rejection test starts from something `check` accepts and the
//! rejection can only come from the one mutation the test makes.

#![allow(dead_code)]

use model_description::*;

pub const DEG: f64 = 57.29577951308232;

pub fn real(start: Option<f64>) -> VariableType {
    VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start,
        min: None,
        max: None,
        nominal: None,
    }
}

pub fn var(
    name: &str,
    vr: u32,
    causality: Option<Causality>,
    variability: Option<Variability>,
    initial: Option<Initial>,
    kind: VariableType,
) -> ScalarVariable {
    ScalarVariable {
        name: name.to_owned(),
        value_reference: vr,
        description: None,
        causality,
        variability,
        initial,
        kind,
    }
}

pub fn unknown(index: usize) -> Unknown {
    Unknown { index, dependencies: None, dependencies_kind: None }
}

/// Indices (1-based): 1 time, 2 m, 3 k, 4 torque, 5 angle, 6 mass_total,
/// 7 n_steps, 8 enable, 9 contact, 10 label, 11 g, 12 counter, 13 speed.
pub fn sample() -> ModelDescription {
    use Causality as C;
    use Variability as V;
    let mut m = var("m", 1, Some(C::Parameter), Some(V::Fixed), Some(Initial::Exact), real(Some(1.5)));
    if let VariableType::Real { unit, min, .. } = &mut m.kind {
        *unit = Some("kg".into());
        *min = Some(0.0);
    }
    m.description = Some("Body mass\nin kilograms & more".into());
    let angle = var(
        "body.angle",
        4,
        Some(C::Output),
        Some(V::Continuous),
        None,
        VariableType::Real {
            declared_type: None,
            unit: Some("rad".into()),
            display_unit: Some("deg".into()),
            start: None,
            min: Some(-3.5),
            max: Some(3.5),
            nominal: Some(1.0),
        },
    );
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "Triwheel <walking> & \"rolling\" 'robot'".into(),
        guid: "{8c4e810f-3df3-4a00-8276-176fa3c9f000}".into(),
        description: Some("Three-point wheel-legged robot".into()),
        author: Some("triwheel developers".into()),
        version: Some("0.1.0".into()),
        copyright: None,
        license: Some("MIT OR Apache-2.0".into()),
        generation_tool: Some("model_description".into()),
        generation_date_and_time: Some("2024-01-01T00:00:00Z".into()),
        variable_naming_convention: Some("structured".into()),
        number_of_event_indicators: Some(0),
        co_simulation: CoSimulation {
            model_identifier: "triwheel".into(),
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
        },
        unit_definitions: vec![
            Unit {
                name: "rad".into(),
                base_unit: Some(BaseUnit { rad: 1, ..BaseUnit::default() }),
                display_units: vec![DisplayUnit { name: "deg".into(), factor: DEG, offset: 0.0 }],
            },
            Unit {
                name: "kg".into(),
                base_unit: Some(BaseUnit { kg: 1, ..BaseUnit::default() }),
                display_units: vec![],
            },
            Unit {
                name: "degC".into(),
                base_unit: Some(BaseUnit { k: 1, offset: 273.15, ..BaseUnit::default() }),
                display_units: vec![DisplayUnit { name: "degF".into(), factor: 1.8, offset: 32.0 }],
            },
            Unit { name: "N.m".into(), base_unit: None, display_units: vec![] },
        ],
        log_categories: vec![
            Category { name: "logEvents".into(), description: Some("Log events".into()) },
            Category { name: "logAll".into(), description: None },
        ],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(10.0),
            tolerance: Some(1e-6),
            step_size: Some(1e-3),
        }),
        model_variables: vec![
            var("time", 0, Some(C::Independent), Some(V::Continuous), None, real(None)),
            m,
            var("k", 2, Some(C::Parameter), Some(V::Tunable), None, real(Some(0.1))),
            {
                let mut t = var("torque", 3, Some(C::Input), None, None, real(Some(0.0)));
                if let VariableType::Real { unit, .. } = &mut t.kind {
                    *unit = Some("N.m".into());
                }
                t
            },
            angle,
            var("mass_total", 5, Some(C::CalculatedParameter), Some(V::Fixed), None, real(None)),
            var(
                "n_steps",
                0,
                Some(C::Output),
                Some(V::Discrete),
                Some(Initial::Calculated),
                VariableType::Integer { start: None, min: Some(0), max: None },
            ),
            var("enable", 0, Some(C::Input), Some(V::Discrete), None, VariableType::Boolean { start: Some(true) }),
            var(
                "contact",
                1,
                Some(C::Output),
                Some(V::Discrete),
                Some(Initial::Exact),
                VariableType::Boolean { start: Some(false) },
            ),
            var(
                "label",
                0,
                Some(C::Parameter),
                Some(V::Fixed),
                None,
                VariableType::String { start: Some("a&b <\"x\"> 'y'".into()) },
            ),
            var("g", 6, None, Some(V::Constant), None, real(Some(9.81))),
            var(
                "counter",
                1,
                Some(C::Local),
                Some(V::Discrete),
                None,
                VariableType::Integer { start: None, min: None, max: None },
            ),
            var("speed", 7, Some(C::Output), None, Some(Initial::Exact), real(Some(0.0))),
        ],
        model_structure: ModelStructure {
            outputs: vec![
                Unknown {
                    index: 5,
                    dependencies: Some(vec![1, 4]),
                    dependencies_kind: Some(vec![DependencyKind::Dependent, DependencyKind::Discrete]),
                },
                Unknown { index: 7, dependencies: Some(vec![]), dependencies_kind: Some(vec![]) },
                unknown(9),
                Unknown { index: 13, dependencies: Some(vec![4]), dependencies_kind: None },
            ],
            derivatives: vec![],
            initial_unknowns: vec![
                Unknown {
                    index: 5,
                    dependencies: Some(vec![2, 4]),
                    dependencies_kind: Some(vec![DependencyKind::Dependent, DependencyKind::Constant]),
                },
                Unknown { index: 6, dependencies: Some(vec![2]), dependencies_kind: None },
                unknown(7),
            ],
        },
    }
}

/// Index (1-based) of the variable called `name` in `md`.
pub fn index_of(md: &ModelDescription, name: &str) -> usize {
    md.model_variables.iter().position(|v| v.name == name).expect("variable exists") + 1
}

pub fn var_mut<'a>(md: &'a mut ModelDescription, name: &str) -> &'a mut ScalarVariable {
    md.model_variables.iter_mut().find(|v| v.name == name).expect("variable exists")
}
