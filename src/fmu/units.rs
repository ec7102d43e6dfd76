//! The units variables use, with their SI decomposition, for both standards' UnitDefinitions.

use super::variables::Table;

/// SI decomposition of every unit a variable may use: (name, kg, m, s, rad).
pub const UNITS: &[(&str, i32, i32, i32, i32)] = &[
    ("m", 0, 1, 0, 0),
    ("rad", 0, 0, 0, 1),
    ("rad/s", 0, 0, -1, 1),
    ("rad/s2", 0, 0, -2, 1),
    ("N", 1, 1, -2, 0),
    ("N.m", 1, 2, -2, 0),
    ("W", 1, 2, -3, 0),
    ("J", 1, 2, -2, 0),
    ("kg", 1, 0, 0, 0),
    ("kg.m2", 1, 2, 0, 0),
    ("s", 0, 0, 1, 0),
    ("N/m", 1, 0, -2, 0),
    ("N.s/m", 1, 0, -1, 0),
    ("s/m", 0, -1, 1, 0),
    ("m/s", 0, 1, -1, 0),
    ("m/s2", 0, 1, -2, 0),
    ("Hz", 0, 0, -1, 0),
];

/// deg per rad, the display unit hosts offer for angles.
pub const DEG_PER_RAD: f64 = 57.29577951308232;

/// Names of units a variable uses but `UNITS` does not define (must stay empty; a test
/// checks it so that a new model unit cannot reach the XML undefined).
pub fn undefined_units(table: &Table) -> Vec<String> {
    let mut v: Vec<String> = table
        .vars
        .iter()
        .filter_map(|v| v.unit)
        .filter(|u| !UNITS.iter().any(|(n, ..)| n == u))
        .map(String::from)
        .collect();
    v.sort();
    v.dedup();
    v
}
