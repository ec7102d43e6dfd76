//! The type of the Real parameters' fixed ranges. Each row of the parameter table (`table.rs`)
//! declares its own; they go into the modelDescription as `min`/`max`, are checked when a value
//! is set and again by [`Params::validate`](super::Params::validate) (a parameter file or an FMU
//! state does not pass through the setter).

use crate::error::{Error, Result};

/// A closed interval a Real parameter must lie in, with the reason in words.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    pub why: &'static str,
}

impl Range {
    /// For the table's rows, which are constants.
    pub const fn new(lo: f64, hi: f64, why: &'static str) -> Range {
        Range { lo, hi, why }
    }
    pub fn contains(&self, x: f64) -> bool {
        x >= self.lo && x <= self.hi
    }
    pub(super) fn check(&self, name: &str, x: f64) -> Result<()> {
        if self.contains(x) { Ok(()) } else { Err(Error::param(name, x, format!("must be in {self} ({})", self.why))) }
    }
}

/// `[lo, hi]`, each bound in the shorter of its plain and exponent forms (0, 0.1, 1e8).
impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let short = |x: f64| {
            let (plain, exp) = (format!("{x}"), format!("{x:e}"));
            if exp.len() < plain.len() { exp } else { plain }
        };
        write!(f, "[{}, {}]", short(self.lo), short(self.hi))
    }
}

/// Smallest step of RK4, s: below it a 1 ms communication step would be over 10^4 steps.
pub const FIXED_STEP_MIN: f64 = 1e-7;
