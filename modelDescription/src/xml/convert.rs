//! The conversions between the public types and the XML mirror: writing drops the XSD's
//! default values, reading fills them in and enforces what the mirror's layout cannot (exactly
//! one type element per variable, no `Enumeration`). Separate from the mirror because they are
//! the long, field-by-field part; a child of `xml` so that they see the mirror's private fields.

use super::lexical::{IndexList, KindList, double, undouble};
use super::{
    RawBaseUnit, RawBoolean, RawCategory, RawCoSimulation, RawDefaultExperiment, RawDisplayUnit, RawInteger,
    RawLogCategories, RawModelDescription, RawModelStructure, RawModelVariables, RawReal, RawScalarVariable, RawString,
    RawUnit, RawUnitDefinitions, RawUnknown, RawUnknowns,
};
use crate::{
    BaseUnit, Category, CoSimulation, DefaultExperiment, DisplayUnit, Error, ModelDescription, ModelStructure,
    ScalarVariable, Unit, Unknown, VariableType,
};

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
