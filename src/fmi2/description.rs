//! modelDescription.xml, rendered from the variable table so that it cannot drift from what
//! the binary does (the packager writes exactly this string into the FMU).

use crate::fmu::logger::CATEGORIES;
use crate::fmu::units::{DEG_PER_RAD, UNITS};
use crate::fmu::variables::{Base, Start, Table};
use model_description::{
    BaseUnit, Category, CoSimulation, DefaultExperiment, DisplayUnit, ModelDescription, ModelStructure, ScalarVariable,
    Unit, Unknown, VariableType,
};

pub use crate::fmu::{MODEL_IDENTIFIER, MODEL_NAME};

fn units(table: &Table) -> Vec<Unit> {
    UNITS
        .iter()
        .filter(|(name, ..)| table.vars.iter().any(|v| v.unit == Some(*name)))
        .map(|&(name, kg, m, s, rad)| Unit {
            name: name.into(),
            base_unit: Some(BaseUnit { kg, m, s, rad, ..BaseUnit::default() }),
            display_units: if name.starts_with("rad") {
                let dn = name.replacen("rad", "deg", 1);
                vec![DisplayUnit { name: dn, factor: DEG_PER_RAD, offset: 0.0 }]
            } else {
                Vec::new()
            },
        })
        .collect()
}

pub fn model_description(table: &Table) -> ModelDescription {
    let model_variables = table
        .vars
        .iter()
        .map(|v| ScalarVariable {
            name: v.name.clone(),
            value_reference: v.vr,
            description: Some(v.description.clone()),
            causality: Some(v.causality),
            variability: Some(v.variability),
            initial: v.initial,
            kind: match v.base {
                Base::Real => VariableType::Real {
                    declared_type: None,
                    unit: v.unit.map(String::from),
                    display_unit: None,
                    start: match v.start {
                        Some(Start::Real(x)) => Some(x),
                        _ => None,
                    },
                    min: v.range.map(|r| r.lo),
                    max: v.range.map(|r| r.hi),
                    nominal: None,
                },
                Base::Integer => VariableType::Integer {
                    start: match v.start {
                        Some(Start::Integer(x)) => Some(x),
                        _ => None,
                    },
                    min: v.min,
                    max: v.max,
                },
                Base::Boolean => VariableType::Boolean {
                    start: match v.start {
                        Some(Start::Boolean(x)) => Some(x),
                        _ => None,
                    },
                },
                Base::String => VariableType::String {
                    start: match v.start {
                        Some(Start::String(x)) => Some(x.to_string()),
                        _ => None,
                    },
                },
            },
        })
        .collect();
    let outputs: Vec<Unknown> = table
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == model_description::Causality::Output)
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: v.dependencies.as_ref().map(|d| d.iter().map(|k| k + 1).collect()),
            dependencies_kind: None,
        })
        .collect();
    // At initialisation every output depends on the parameters (the robot settles on the
    // ground), so the attribute is left out: "depends on all knowns" is the true statement.
    let initial_unknowns =
        outputs.iter().map(|u| Unknown { index: u.index, dependencies: None, dependencies_kind: None }).collect();
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: MODEL_NAME.into(),
        guid: table.guid.clone(),
        description: Some(crate::fmu::DESCRIPTION.into()),
        author: None,
        version: Some(env!("CARGO_PKG_VERSION").into()),
        copyright: None,
        license: Some(env!("CARGO_PKG_LICENSE").into()),
        generation_tool: Some(format!("triwheel {} (src/fmi2)", env!("CARGO_PKG_VERSION"))),
        generation_date_and_time: None,
        variable_naming_convention: Some("structured".into()),
        number_of_event_indicators: Some(0),
        co_simulation: CoSimulation {
            model_identifier: MODEL_IDENTIFIER.into(),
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
        unit_definitions: units(table),
        log_categories: CATEGORIES
            .iter()
            .map(|(n, d)| Category { name: (*n).into(), description: Some((*d).into()) })
            .collect(),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(4.6),
            tolerance: None,
            step_size: Some(1e-3),
        }),
        model_variables,
        model_structure: ModelStructure { outputs, derivatives: Vec::new(), initial_unknowns },
    }
}

/// The complete modelDescription.xml of this build.
pub fn model_description_xml() -> Result<String, String> {
    let table = Table::new();
    let md = model_description(&table);
    md.check().map_err(|p| p.join("\n"))?;
    md.to_xml().map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::units::undefined_units;

    #[test]
    fn description_is_valid_and_round_trips() {
        let table = Table::new();
        assert!(undefined_units(&table).is_empty(), "{:?}", undefined_units(&table));
        let md = model_description(&table);
        assert_eq!(md.check(), Ok(()));
        let xml = md.to_xml().unwrap();
        assert_eq!(ModelDescription::from_xml(&xml).unwrap(), md);
    }
}
