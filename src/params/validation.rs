//! What a parameter set must satisfy before a model is built from it ([`Params::validate`]: the
//! fixed ranges again, since a parameter file or an FMU state does not pass through the setters,
//! then the physical rules and those between parameters) and what is legal but probably not
//! meant ([`Params::warnings`]). Separate from the types and the field table because each rule
//! comes with a message naming the parameter, its value and the rule.

use super::fields::check_ranges;
use super::ranges::FIXED_STEP_MIN;
use super::{ContactLaw, DhRow, InputSource, LAW_CHOICES, METHOD_CHOICES, MassProps, Params};
use crate::error::{Error, Result};
use nalgebra::SymmetricEigen;
use std::f64::consts::FRAC_PI_2;

/// Largest distance of a link's centre of mass from the link (the segment from its proximal
/// joint to its distal frame), m: a rod, a motor or a wheel hangs on the link, not beside it.
pub const COM_DISTANCE_MAX: f64 = 0.1;

fn check_positive(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 { Ok(()) } else { Err(Error::param(name, v, "must be positive")) }
}

fn check_nonneg(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 { Ok(()) } else { Err(Error::param(name, v, "must not be negative")) }
}

impl Params {
    /// The wheel disc split off each link 3: a physical disc (inertias not negative, the axial
    /// at most twice the diametral, as for any body symmetric about an axis), and no more than
    /// the link it is split from, whose rest must stay a body (mass and principal inertias not
    /// negative, to rounding).
    fn check_wheel(&self) -> Result<()> {
        let w = &self.wheel;
        check_nonneg("wheel.mass", w.mass)?;
        check_nonneg("wheel.inertia.axial", w.axial)?;
        check_nonneg("wheel.inertia.diametral", w.diametral)?;
        if w.axial > 2.0 * w.diametral * (1.0 + 1e-12) {
            return Err(Error::param(
                "wheel.inertia.axial",
                w.axial,
                format!(
                    "must be at most twice wheel.inertia.diametral = {} kg.m2 (a disc's I_axial <= 2 I_diametral)",
                    w.diametral
                ),
            ));
        }
        for i in 0..3 {
            let link = &self.leg[i].link[2].body;
            if w.mass > link.mass {
                return Err(Error::param(
                    "wheel.mass",
                    w.mass,
                    format!(
                        "must not exceed the mass of the lower link it is split from, leg[{}].link[3].mass = {} kg",
                        i + 1,
                        link.mass
                    ),
                ));
            }
            let rest = self.link3_without_wheel(i);
            let m = rest.inertia.matrix();
            let scale = link.inertia.matrix().trace().abs().max(f64::MIN_POSITIVE);
            let smallest = SymmetricEigen::new(m).eigenvalues.min();
            if smallest < -1e-9 * scale {
                return Err(Error::param(
                    "wheel.inertia.{axial,diametral}",
                    format!("({}, {})", w.axial, w.diametral),
                    format!(
                        "exceed the inertia of leg[{}].link[3] they are split from: what stays of the link would have a principal inertia of {smallest:e} kg.m2",
                        i + 1
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Distance of a link's centre of mass (in its distal DH frame) from the link: the segment
/// from the distal frame's origin to the proximal joint, at Rx(-alpha) (-a, 0, -d).
fn com_distance_from_link(dh: &DhRow, com: &[f64; 3]) -> f64 {
    let (s, c) = crate::math::sin_cos(dh.alpha);
    let p = nalgebra::Vector3::new(-dh.a, -dh.d * s, -dh.d * c);
    let x = nalgebra::Vector3::from(*com);
    let len2 = p.norm_squared();
    let u = if len2 > 0.0 { (x.dot(&p) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (x - p * u).norm()
}

fn check_body(prefix: &str, b: &MassProps) -> Result<()> {
    check_positive(&format!("{prefix}.mass"), b.mass)?;
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        if !b.com[k].is_finite() {
            return Err(Error::param(format!("{prefix}.com.{axis}"), b.com[k], "must be finite"));
        }
    }
    let m = b.inertia.matrix();
    if m.iter().any(|v| !v.is_finite()) {
        return Err(Error::param(
            format!("{prefix}.inertia.{{xx,yy,zz,xy,xz,yz}}"),
            b.inertia.listed(),
            "must be finite",
        ));
    }
    let eig = SymmetricEigen::new(m).eigenvalues;
    let (mut e0, mut e1, mut e2) = (eig[0], eig[1], eig[2]);
    if e0 > e1 {
        std::mem::swap(&mut e0, &mut e1)
    }
    if e1 > e2 {
        std::mem::swap(&mut e1, &mut e2)
    }
    if e0 > e1 {
        std::mem::swap(&mut e0, &mut e1)
    }
    if e0 <= 0.0 {
        return Err(Error::param(
            format!("{prefix}.inertia.{{xx,yy,zz,xy,xz,yz}}"),
            b.inertia.listed(),
            format!("must be positive definite (smallest principal moment {e0:e})"),
        ));
    }
    if e0 + e1 < e2 * (1.0 - 1e-9) {
        return Err(Error::param(
            format!("{prefix}.inertia.{{xx,yy,zz,xy,xz,yz}}"),
            b.inertia.listed(),
            format!("principal moments {e0:e}, {e1:e}, {e2:e} break the triangle inequality I1 + I2 >= I3"),
        ));
    }
    Ok(())
}

impl Params {
    /// What is legal but probably not meant, for the host's log at initialisation.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        if self.contact.k == 0.0 {
            w.push("parameter `contact.k` = 0: there is no ground force, the robot floats freely".to_string());
        } else if self.contact.k < 1e3 {
            w.push(format!("parameter `contact.k` = {:?}: below 1e3 N/m the feet sink by centimetres", self.contact.k));
        }
        w
    }

    /// Ground that cannot carry the robot is refused here, before the walk starts, naming the
    /// parameter and the sinkage it gives: otherwise it is accepted and the walk fails a second
    /// or more later with a reach error that names no parameter (k = 0: the robot falls through
    /// the ground; c1 = 0: nothing damps the bounce of the paper's laws, and no law can push the
    /// body along x). The limit is the static sinkage on two feet, the load of a swing, of at
    /// most the wheel's radius: deeper, the rim's whole lower half is under the surface, which the
    /// point contact no longer describes. With no gravity there is nothing to carry and any
    /// ground, none included, is legal (the free-floating checks use it).
    fn check_ground_carries_the_robot(&self) -> Result<()> {
        if self.gravity == 0.0 {
            return Ok(());
        }
        let c = &self.contact;
        let why = |what: &str| {
            format!(
                "the ground cannot carry the robot: {what} (gravity = {} m/s^2; only a robot without gravity may have no ground)",
                self.gravity
            )
        };
        if c.k == 0.0 {
            return Err(Error::param("contact.k", c.k, why("no stiffness, the robot falls through it")));
        }
        if c.c1 == 0.0 {
            let what = match c.law {
                ContactLaw::HuntCrossley => "no damping on x, so no foot can push the body along x",
                _ => "no damping on x and z, so nothing damps the feet's bounce and no foot can push the body along x",
            };
            return Err(Error::param("contact.c1", c.c1, why(what)));
        }
        if c.law == ContactLaw::HuntCrossley && c.hc_damping == 0.0 {
            return Err(Error::param(
                "contact.hc_damping",
                c.hc_damping,
                why("hunt_crossley without damping, nothing damps the feet's bounce"),
            ));
        }
        let sinkage = c.static_sinkage(self.total_mass() * self.gravity / 2.0);
        if sinkage > self.wheel_radius {
            return Err(Error::param(
                "contact.k",
                c.k,
                why(&format!(
                    "on two feet (a swing) each sinks {:.4} m statically, deeper than the wheel's radius wheel.radius = {} m",
                    sinkage, self.wheel_radius
                )),
            ));
        }
        Ok(())
    }

    /// Checks every rule the model relies on. The message names the parameter, the value and
    /// the rule. Reachability of the whole gait is checked when the gait is built.
    pub fn validate(&self) -> Result<()> {
        // The fixed ranges first (a parameter file or an FMU state does not pass Field::set's
        // check), then the rules between parameters.
        check_ranges(self)?;
        super::drive_rows::check_drives(self)?;
        super::terrain_rows::check_terrain(self)?;
        check_driving(self)?;
        check_positive("gravity", self.gravity).or_else(|e| if self.gravity == 0.0 { Ok(()) } else { Err(e) })?;
        check_body("platform", &self.platform)?;
        for (i, leg) in self.leg.iter().enumerate() {
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                if !leg.mount[k].is_finite() {
                    return Err(Error::param(format!("leg[{}].mount.{axis}", i + 1), leg.mount[k], "must be finite"));
                }
            }
            for (j, link) in leg.link.iter().enumerate() {
                let p = format!("leg[{}].link[{}]", i + 1, j + 1);
                for (n, v) in [("theta_offset", link.dh.theta_offset), ("d", link.dh.d), ("alpha", link.dh.alpha)] {
                    if !v.is_finite() {
                        return Err(Error::param(format!("{p}.dh.{n}"), v, "must be finite"));
                    }
                }
                if j > 0 {
                    check_positive(&format!("{p}.dh.a"), link.dh.a)?;
                } else {
                    check_nonneg(&format!("{p}.dh.a"), link.dh.a)?;
                }
                // The closed-form IK needs the paper's structure: joint 1 about the platform
                // vertical, joints 2 and 3 parallel and horizontal.
                let want = if j == 0 { FRAC_PI_2 } else { 0.0 };
                if (link.dh.alpha - want).abs() > 1e-12 {
                    return Err(Error::param(
                        format!("{p}.dh.alpha"),
                        link.dh.alpha,
                        format!("the closed-form leg IK needs alpha = {want} rad for this link"),
                    ));
                }
                check_body(&p, &link.body)?;
                let dist = com_distance_from_link(&link.dh, &link.body.com);
                if dist > COM_DISTANCE_MAX {
                    return Err(Error::param(
                        format!("{p}.com"),
                        format!("{:?}", link.body.com),
                        format!(
                            "is {dist:.3} m from the link (the segment from its proximal joint to its distal frame); at most {COM_DISTANCE_MAX} m"
                        ),
                    ));
                }
            }
            let a3 = leg.link[2].dh.a;
            if self.wheel_radius >= a3 {
                return Err(Error::param(
                    "wheel.radius",
                    self.wheel_radius,
                    format!("must be below the lower link's length leg[{}].link[3].dh.a = {a3} m", i + 1),
                ));
            }
        }
        check_nonneg("wheel.radius", self.wheel_radius)?;
        self.check_wheel()?;
        check_nonneg("contact.rolling_resistance", self.contact.rolling_resistance)?;
        check_nonneg("contact.k", self.contact.k)?;
        check_nonneg("contact.c1", self.contact.c1)?;
        check_nonneg("contact.c2", self.contact.c2)?;
        if self.contact.law != ContactLaw::HuntCrossley && self.contact.k > 1e8 {
            return Err(Error::param(
                "contact.k",
                self.contact.k,
                format!(
                    "at most 1e8 N/m for contact.law = {} (the stiffest ground the integrators are built for; above 1e8 only for hunt_crossley, in N/m^n)",
                    LAW_CHOICES[self.contact.law as usize]
                ),
            ));
        }
        if self.solver.sliding && self.contact.law != ContactLaw::Paper {
            return Err(Error::param(
                "solver.sliding",
                "true",
                format!(
                    "applies to contact.law = paper only (the bounded laws' tangential force vanishes with the load: nothing to slide on at z = 0; here contact.law = {})",
                    LAW_CHOICES[self.contact.law as usize]
                ),
            ));
        }
        self.check_ground_carries_the_robot()?;
        if !self.contact.ground_height.is_finite() {
            return Err(Error::param("contact.ground_height", self.contact.ground_height, "must be finite"));
        }
        let g = &self.gait;
        check_positive("gait.cycle_period", g.cycle_period)?;
        check_positive("gait.swing_duration", g.swing_duration)?;
        if g.swing_duration > g.cycle_period {
            return Err(Error::param(
                "gait.swing_duration",
                g.swing_duration,
                format!("a swing cannot be longer than the cycle (gait.cycle_period = {})", g.cycle_period),
            ));
        }
        let mut prev_end = 0.0;
        for k in 0..3 {
            let s = g.swing_start[k];
            let name = format!("gait.swing_start[{}]", k + 1);
            if !s.is_finite() || s < prev_end {
                return Err(Error::param(
                    name,
                    s,
                    format!("swings must not overlap and must start in order (previous swing ends at {prev_end} s)"),
                ));
            }
            prev_end = s + g.swing_duration;
            if prev_end > g.cycle_period * (1.0 + 1e-12) {
                return Err(Error::param(
                    name,
                    s,
                    format!(
                        "swing ends at {prev_end} s, after the end of the cycle (gait.cycle_period = {})",
                        g.cycle_period
                    ),
                ));
            }
        }
        let mut seen = [false; 3];
        for (k, &l) in g.leg_order.iter().enumerate() {
            if !(1..=3).contains(&l) || seen[l - 1] {
                return Err(Error::param(format!("gait.leg_order[{}]", k + 1), l, "must be a permutation of 1, 2, 3"));
            }
            seen[l - 1] = true;
        }
        check_nonneg("gait.step_length", g.step_length.abs())?;
        check_nonneg("gait.step_height", g.step_height)?;
        check_positive("gait.body_height", g.body_height)?;
        if !(g.liftoff_speed >= 0.0 && g.liftoff_speed <= 0.5) {
            return Err(Error::param("gait.liftoff_speed", g.liftoff_speed, "must be in 0..=0.5 m/s"));
        }
        if !(g.landing_speed >= 0.0 && g.landing_speed <= 0.5) {
            return Err(Error::param("gait.landing_speed", g.landing_speed, "must be in 0..=0.5 m/s"));
        }
        if !(g.load_time >= 0.005 && g.load_time <= 0.5) {
            return Err(Error::param("gait.load_time", g.load_time, "must be in 0.005..=0.5 s"));
        }
        check_positive("gait.stance_radius", g.stance_radius)?;
        if !g.body_shift.is_finite() || !(0.0..=1.0).contains(&g.body_shift) {
            return Err(Error::param(
                "gait.body_shift",
                g.body_shift,
                "must be in 0..=1 (1 = centre of mass over the stance line)",
            ));
        }
        check_positive("input.filter_frequency", self.input.filter_frequency)?;
        let s = &self.solver;
        check_positive("solver.rtol", s.rtol)?;
        check_positive("solver.atol", s.atol)?;
        check_nonneg("solver.atol_velocity", s.atol_velocity)?;
        if s.atol_velocity > 0.0 && s.atol_velocity < 1e-15 {
            return Err(Error::param(
                "solver.atol_velocity",
                s.atol_velocity,
                "must be 0 (solver.atol) or at least 1e-15 (above the rounding of doubles)",
            ));
        }
        check_nonneg("solver.atol_force", s.atol_force)?;
        check_nonneg("solver.energy_tol", s.energy_tol)?;
        check_positive("solver.max_step", s.max_step)?;
        check_positive("solver.min_step", s.min_step)?;
        check_positive("solver.fixed_step", s.fixed_step)?;
        if s.fixed_step < FIXED_STEP_MIN {
            return Err(Error::param(
                "solver.fixed_step",
                s.fixed_step,
                format!("must be at least {FIXED_STEP_MIN:e} s"),
            ));
        }
        check_nonneg("solver.switch_step", s.switch_step)?;
        if s.switch_step > s.max_step {
            return Err(Error::param(
                "solver.switch_step",
                s.switch_step,
                format!("must not exceed solver.max_step = {}", s.max_step),
            ));
        }
        if s.min_step >= s.max_step {
            return Err(Error::param(
                "solver.min_step",
                s.min_step,
                format!("must be below solver.max_step = {}", s.max_step),
            ));
        }
        Ok(())
    }
}

impl Params {
    /// For a failure that names no parameter or input (a target out of reach, an integration
    /// that gives up): the parameters and inputs that can cause it, with their values, as a
    /// suffix to the error's message. The FMU's log and the CLI both append it, so the message
    /// says what to change. Empty for errors that name their culprit already.
    pub fn culprits(&self, e: &Error) -> String {
        match e {
            Error::Unreachable { leg, .. } => match self.input.source {
                InputSource::PoseTargets => format!(
                    "; the target comes from the inputs input.body.{{x,y,z,roll,pitch,yaw}} and input.foot[{leg}].{{x,y,z}} (after the filter, input.filter_frequency); check them against leg {leg}'s reach"
                ),
                _ => {
                    // On soft ground the plan's targets are not what moves out of reach: the feet
                    // sink and the body with them, so the ground is named with its sinkage.
                    let c = &self.contact;
                    let weight = self.total_mass() * self.gravity;
                    format!(
                        "; the target comes from the gait plan: check gait.body_height, gait.stance_radius, gait.step_length, gait.step_height, gait.body_shift, wheel.radius and leg[{leg}].mount.*, leg[{leg}].link[*].dh.*; and the ground: contact.law = {}, contact.k = {:e}, contact.c1 = {:e}, under which a foot sinks {:.4} m on three feet and {:.4} m on two (static)",
                        LAW_CHOICES[c.law as usize],
                        c.k,
                        c.c1,
                        c.static_sinkage(weight / 3.0),
                        c.static_sinkage(weight / 2.0)
                    )
                }
            },
            Error::Integration { .. } => {
                let s = &self.solver;
                let c = &self.contact;
                format!(
                    "; the integrator's settings: solver.method = {}, solver.rtol = {:e}, solver.atol = {:e}, solver.atol_velocity = {:e}, solver.atol_force = {:e}, solver.energy_tol = {:e}, solver.min_step = {:e}, solver.max_step = {:e}, solver.fixed_step = {:e}, solver.sliding = {}, solver.settle = {}; the ground: contact.law = {}, contact.k = {:e}, contact.c1 = {:e}, contact.c2 = {:e}",
                    METHOD_CHOICES[s.method as usize],
                    s.rtol,
                    s.atol,
                    s.atol_velocity,
                    s.atol_force,
                    s.energy_tol,
                    s.min_step,
                    s.max_step,
                    s.fixed_step,
                    s.sliding,
                    s.settle,
                    LAW_CHOICES[c.law as usize],
                    c.k,
                    c.c1,
                    c.c2
                )
            }
            _ => String::new(),
        }
    }
}

/// The driving mode's rules between parameters (the turn radius against the robot's geometry
/// is the drive plan's to check, `crate::drive_plan`, which solves that geometry).
fn check_driving(p: &Params) -> Result<()> {
    if p.mode != super::Mode::Drive {
        if p.input.source == InputSource::DriveTargets {
            return Err(Error::param("input.source", "drive_targets", "drive targets need mode = drive"));
        }
        return Ok(());
    }
    if !matches!(p.input.source, InputSource::Gait | InputSource::DriveTargets) {
        return Err(Error::param(
            "input.source",
            super::SOURCE_CHOICES[p.input.source as usize],
            "mode = drive takes its motion from the built-in drive plan (gait) or from the host's drive targets (drive_targets)",
        ));
    }
    let d = &p.driving;
    if d.speed > 0.0 && d.turn_radius > 0.0 && d.turn_start < d.start + d.speed_rise() {
        return Err(Error::param(
            "driving.turn_start",
            d.turn_start,
            format!(
                "must not be before the speed ramp ends at driving.start + 15/8 driving.speed / driving.acceleration = {} s",
                d.start + d.speed_rise()
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod range_tests {
    use super::*;
    use crate::params::{Value, fields, range_of};

    #[test]
    fn every_real_parameter_has_a_range_that_holds_its_default() {
        let d = Params::default();
        for f in fields() {
            if let Value::Real(x) = f.get(&d) {
                let r = f.range.unwrap_or_else(|| panic!("{} has no range in its row", f.name));
                assert!(r.contains(x), "{} = {x} outside [{}, {}]", f.name, r.lo, r.hi);
            } else {
                assert!(f.range.is_none(), "{}", f.name);
            }
        }
        assert!(d.validate().is_ok());
    }

    #[test]
    fn range_of_finds_a_rows_range_by_the_full_name() {
        assert_eq!(range_of("leg[2].link[3].mass").map(|r| r.lo), Some(1e-3));
        assert_eq!(range_of("gait.swing_start[2]").map(|r| r.hi), Some(1e3));
        assert!(range_of("leg[1].link[1].dh.a").is_some());
        assert!(range_of("nomass").is_none());
        assert!(range_of("solver.atol").is_some_and(|r| r.hi == 0.1));
    }

    fn refusal(p: &Params) -> String {
        match p.validate() {
            Err(Error::InvalidParameter { name, .. }) => name,
            other => panic!("expected a refusal naming a parameter, got {other:?}"),
        }
    }

    #[test]
    fn absurd_values_are_refused_naming_the_parameter() {
        let mut p = Params::default();
        for (name, v) in [
            ("platform.mass", 1e-30),
            ("leg[2].link[1].mass", 1e30),
            ("contact.k", 1e13),
            ("platform.com.z", 1e30),
            ("leg[1].link[1].dh.theta_offset", 1e30),
            ("solver.rtol", 1.0),
            ("solver.max_step", 1e30),
            ("input.filter_frequency", 1e30),
            ("solver.fixed_step", 1e-9),
        ] {
            let f = fields().into_iter().find(|f| f.name == name).unwrap();
            let e = f.set(&mut p, Value::Real(v)).unwrap_err();
            assert!(matches!(&e, Error::InvalidParameter { name: n, .. } if n == name), "{e}");
        }
        // The same ranges when the values come from a file or a state, not through the setter.
        let mut q = Params::default();
        q.leg[1].link[2].body.inertia.xz = 1e30;
        assert_eq!(refusal(&q), "leg[2].link[3].inertia.xz");
        q.leg[1].link[2].body.inertia.xz = 0.0;
        q.gait.swing_start[2] = f64::NAN;
        assert_eq!(refusal(&q), "gait.swing_start[3]");
        // Rules between parameters: at validation.
        let q = Params { wheel_radius: 0.2, ..Params::default() };
        assert_eq!(refusal(&q), "wheel.radius");
        let mut q = Params::default();
        q.leg[1].link[0].body.com = [0.0, 0.5, 0.0];
        assert_eq!(refusal(&q), "leg[2].link[1].com");
        // The distance rule by an independent value: 0.05 m beyond the middle link's proximal
        // end (x = -a) is 0.05 m off, accepted; 0.15 m beyond is refused.
        let mut q = Params::default();
        let a = q.leg[0].link[1].dh.a;
        q.leg[0].link[1].body.com = [-a - 0.05, 0.0, 0.0];
        assert!(q.validate().is_ok());
        q.leg[0].link[1].body.com = [-a - 0.15, 0.0, 0.0];
        assert_eq!(refusal(&q), "leg[1].link[2].com");
    }
}
