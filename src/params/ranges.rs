//! The fixed ranges of the Real parameters, in one table. They go into the modelDescription as
//! `min`/`max`, are checked when a value is set and again by [`Params::validate`](super::Params::validate)
//! (a parameter file or an FMU state does not pass through the setter). Separate from the field
//! table because the ranges are matched by name pattern, not listed per field.

use crate::error::{Error, Result};

/// A closed interval a Real parameter must lie in, with the reason in words.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    pub why: &'static str,
}

impl Range {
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

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// The fixed ranges of the Real parameters, in one place: they go into the modelDescription as
/// `min`/`max` and are checked when a value is set. A pattern is matched against the name with
/// its indices removed (`leg[2].link[3].mass` -> `leg.link.mass`), as the whole name or as its
/// last dot-separated parts. Rules that relate two parameters (a link's centre of mass near the
/// link, the wheel smaller than the lower link) are in [`Params::validate`]. The ranges are wide
/// (a robot of grams to a tonne) and exclude only values no robot of this kind has.
const RANGES: &[(&str, f64, f64, &str)] = &[
    ("gravity", 0.0, 100.0, "0 (no gravity) to ten times the Earth's"),
    ("mass", 1e-3, 1e3, "a body of 1 g to 1 t"),
    ("com.x", -1.0, 1.0, "within 1 m of the body's frame"),
    ("com.y", -1.0, 1.0, "within 1 m of the body's frame"),
    ("com.z", -1.0, 1.0, "within 1 m of the body's frame"),
    ("inertia.xx", 0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m"),
    ("inertia.yy", 0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m"),
    ("inertia.zz", 0.0, 1e3, "a moment of inertia of a body of at most 1 t and 1 m"),
    ("inertia.xy", -1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m"),
    ("inertia.xz", -1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m"),
    ("inertia.yz", -1e3, 1e3, "a product of inertia of a body of at most 1 t and 1 m"),
    ("mount.x", -1.0, 1.0, "a mount within 1 m of the platform origin"),
    ("mount.y", -1.0, 1.0, "a mount within 1 m of the platform origin"),
    ("mount.z", -1.0, 1.0, "a mount within 1 m of the platform origin"),
    ("dh.theta_offset", -TWO_PI, TWO_PI, "an angle of at most one turn"),
    ("dh.d", -1.0, 1.0, "a link offset of at most 1 m"),
    ("dh.a", 0.0, 1.0, "a link length of at most 1 m"),
    ("dh.alpha", -TWO_PI, TWO_PI, "an angle of at most one turn"),
    ("wheel.radius", 0.0, 0.5, "0 (point foot) to 0.5 m, and below the lower links' length"),
    (
        "contact.k",
        0.0,
        1e12,
        "0 (no ground: warned at initialisation) up to 1e8 N/m for the paper's laws, the stiffest ground the integrators are built for (1e12 N/m^n for hunt_crossley, which needs k = k_paper^n F^(1-n) for the same sinkage)",
    ),
    ("contact.mu", 0.0, 1e6, "0 (no friction) to 1e6 (the bound never binds)"),
    ("contact.exponent", 1.0, 3.0, "1 (linear) to 3"),
    ("contact.hc_damping", 0.0, 1e4, "0 to 1e4 s/m"),
    ("contact.c1", 0.0, 1e5, "0 to 1e5 N.s/m, several times the critical damping of the stiffest ground"),
    ("contact.c2", 0.0, 1e5, "0 to 1e5 N.s/m, several times the critical damping of the stiffest ground"),
    ("contact.ground_height", -100.0, 100.0, "within 100 m of the world origin"),
    ("gait.cycle_period", 0.1, 1e3, "0.1 s to 1000 s"),
    ("gait.swing_duration", 0.01, 1e3, "0.01 s to 1000 s, and at most gait.cycle_period"),
    ("gait.swing_start", 0.0, 1e3, "a time in the cycle, 0 to 1000 s"),
    ("gait.step_length", -0.5, 0.5, "at most 0.5 m per swing"),
    ("gait.step_height", 0.0, 0.5, "0 to 0.5 m"),
    ("gait.body_height", 1e-3, 1.0, "1 mm to 1 m"),
    ("gait.stance_radius", 1e-3, 1.0, "1 mm to 1 m"),
    ("gait.body_shift", 0.0, 1.0, "a fraction, 0 to 1 (1 = centre of mass over the stance line)"),
    ("gait.liftoff_speed", 0.0, 0.5, "0 to 0.5 m/s"),
    ("gait.landing_speed", 0.0, 0.5, "0 to 0.5 m/s"),
    ("gait.load_time", 0.005, 0.5, "5 ms to 0.5 s"),
    ("input.filter_frequency", 1e-3, 1e3, "1 mHz to 1 kHz"),
    ("solver.rtol", 1e-14, 0.1, "above the rounding of doubles and at most 10 %"),
    ("solver.atol", 1e-15, 0.1, "above the rounding of doubles and at most 0.1 (m, rad, m/s, rad/s)"),
    ("solver.atol_velocity", 0.0, 0.1, "0 (solver.atol) or above the rounding of doubles, at most 0.1 (m/s, rad/s)"),
    ("solver.atol_force", 0.0, 1e3, "0 (solver.atol) to 1 kN"),
    ("solver.energy_tol", 0.0, 1e3, "0 (off) to 1 kW"),
    ("solver.max_step", 1e-7, 1.0, "0.1 us to 1 s"),
    ("solver.min_step", 1e-16, 1e-3, "1e-16 s to 1 ms, and below solver.max_step"),
    ("solver.switch_step", 0.0, 1.0, "0 (never) to 1 s, and at most solver.max_step"),
    (
        "solver.fixed_step",
        FIXED_STEP_MIN,
        1e-2,
        "0.1 us (a 1 ms communication step is then 10^4 steps) to 10 ms (far beyond RK4's stability on the default ground)",
    ),
];

/// The fixed range of the Real parameter `name` ([`RANGES`]).
pub fn range_of(name: &str) -> Option<Range> {
    let mut plain = String::with_capacity(name.len());
    let mut depth = 0;
    for c in name.chars() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            c if depth == 0 => plain.push(c),
            _ => {}
        }
    }
    RANGES
        .iter()
        .find(|(pat, ..)| plain == *pat || plain.strip_suffix(pat).is_some_and(|head| head.ends_with('.')))
        .map(|&(_, lo, hi, why)| Range { lo, hi, why })
}

/// Smallest step of RK4, s: below it a 1 ms communication step would be over 10^4 steps.
pub const FIXED_STEP_MIN: f64 = 1e-7;
