//! The paper's walking algorithm as a time-parameterised plan: wheels braked; two feet stay
//! on the ground while the third lifts, is carried forward and lands; the body shifts
//! between swings so that its centre is over the line of the two feet that will carry it.
//!
//! Every profile is C2 (quintic blends with zero velocity and acceleration at both ends,
//! a 64 s^3 (1-s)^3 height bump), because the torques depend on joint accelerations and a
//! jump in q'' would show up as a torque step that the paper attributes to contact events only.

use crate::dh;
use crate::error::Result;
use crate::ik;
use crate::model::Model;
use crate::orientation::EulerZyx;
use crate::params::MOUNT_AZIMUTH;
use nalgebra::{Vector3, Vector4};

/// Position, velocity and acceleration of a point (world axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointMotion {
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub acc: Vector3<f64>,
}

/// Planned platform pose and its first two derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyMotion {
    pub origin: PointMotion,
    pub angles: EulerZyx,
    /// Euler-angle rates (yaw, pitch, roll) and their derivatives.
    pub rates: Vector3<f64>,
    pub accels: Vector3<f64>,
}

/// Everything the IK stage needs at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GaitSample {
    pub body: BodyMotion,
    /// Planned contact points (lowest rim points) of legs 1..3.
    pub feet: [PointMotion; 3],
    /// Fraction of the current cycle, 0..1.
    pub phase: f64,
    /// Leg in swing (1..3), 0 when all three stand.
    pub swing_leg: usize,
}

/// Quintic blend s(t) with s, s', s'' = 0 at 0 and s = 1, s', s'' = 0 at 1.
fn blend(t: f64) -> (f64, f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let t2 = t * t;
    let t3 = t2 * t;
    (t3 * (10.0 - 15.0 * t + 6.0 * t2), 30.0 * t2 * (1.0 - t) * (1.0 - t), 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t))
}

/// Height bump b(t) = 64 t^3 (1-t)^3: b(1/2) = 1, b, b', b'' = 0 at both ends.
fn bump(t: f64) -> (f64, f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let u = 1.0 - t;
    (64.0 * t.powi(3) * u.powi(3), 192.0 * t * t * u * u * (1.0 - 2.0 * t), 384.0 * t * u * (1.0 - 5.0 * t + 5.0 * t * t))
}

fn lerp_motion(from: &Vector3<f64>, to: &Vector3<f64>, t0: f64, t1: f64, t: f64) -> PointMotion {
    let dur = t1 - t0;
    let (s, sd, sdd) = blend((t - t0) / dur);
    let d = to - from;
    PointMotion { pos: from + d * s, vel: d * (sd / dur), acc: d * (sdd / (dur * dur)) }
}

/// Quintic Hermite segment: matches position, velocity and acceleration at both ends.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hermite {
    t0: f64,
    t1: f64,
    c: [Vector3<f64>; 6],
}

impl Hermite {
    fn new(t0: f64, t1: f64, a: &PointMotion, b: &PointMotion) -> Self {
        let dt = t1 - t0;
        let c0 = a.pos;
        let c1 = a.vel * dt;
        let c2 = a.acc * (0.5 * dt * dt);
        let p = b.pos - (c0 + c1 + c2);
        let v = b.vel * dt - (c1 + 2.0 * c2);
        let acc = b.acc * (dt * dt) - 2.0 * c2;
        Hermite {
            t0,
            t1,
            c: [c0, c1, c2, 10.0 * p - 4.0 * v + 0.5 * acc, -15.0 * p + 7.0 * v - acc, 6.0 * p - 3.0 * v + 0.5 * acc],
        }
    }
    fn eval(&self, t: f64) -> PointMotion {
        let dt = self.t1 - self.t0;
        let s = ((t - self.t0) / dt).clamp(0.0, 1.0);
        let c = &self.c;
        let pos = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
        let vel = c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
        let acc = 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
        PointMotion { pos, vel: vel / dt, acc: acc / (dt * dt) }
    }
}

/// The platform during a swing follows the linear-inverted-pendulum "capture" path across
/// the stance line: its distance from the line is d_m cosh(w (t - t_mid)), w = sqrt(g / z_com).
/// On two point feet the robot can only pivot about that line; moving the body along the
/// pendulum's own solution keeps the pivot angle at zero, so the swing foot lands where and
/// when planned instead of being slammed down by the robot tipping over.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Swing {
    start: f64,
    end: f64,
    /// Body position at mid-swing (closest to the line).
    body_mid: Vector3<f64>,
    /// Horizontal unit normal of the stance line, pointing inside the support triangle.
    normal: Vector3<f64>,
    d_min: f64,
    omega: f64,
    leg: usize,
    foot_from: Vector3<f64>,
    foot_to: Vector3<f64>,
}

impl Swing {
    fn body(&self, t: f64) -> PointMotion {
        let tau = t - 0.5 * (self.start + self.end);
        let (w, d) = (self.omega, self.d_min);
        let (sh, ch) = (crate::math::sinh(w * tau), crate::math::cosh(w * tau));
        PointMotion { pos: self.body_mid + self.normal * (d * (ch - 1.0)), vel: self.normal * (d * w * sh), acc: self.normal * (d * w * w * ch) }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    /// Body shift from the end of the previous swing to this swing's start.
    shift: Hermite,
    swing: Swing,
    /// All feet during this step's shift (before the swing).
    feet_before: [Vector3<f64>; 3],
}

impl Step {
    /// The same step `dt` later and `dx` further along x.
    fn moved(&self, dt: f64, dx: f64) -> Step {
        let d = Vector3::new(dx, 0.0, 0.0);
        let mut s = *self;
        s.shift.t0 += dt;
        s.shift.t1 += dt;
        s.shift.c[0] += d;
        s.swing.start += dt;
        s.swing.end += dt;
        s.swing.body_mid += d;
        s.swing.foot_from += d;
        s.swing.foot_to += d;
        s.feet_before = s.feet_before.map(|f| f + d);
        s
    }
}

/// Where the construction of the plan stands between two steps.
struct Builder {
    feet: [Vector3<f64>; 3],
    body: PointMotion,
    last_end: f64,
}

impl Builder {
    fn start(model: &Model) -> Builder {
        let p = &model.params;
        let g = &p.gait;
        let ground = p.contact.ground_height;
        let feet = std::array::from_fn(|i| Vector3::new(g.stance_radius * crate::math::cos(MOUNT_AZIMUTH[i]), g.stance_radius * crate::math::sin(MOUNT_AZIMUTH[i]), ground));
        Builder { feet, body: PointMotion { pos: Vector3::new(0.0, 0.0, ground + g.body_height), ..Default::default() }, last_end: 0.0 }
    }

    /// Swing k of cycle c, from where the plan stands; moves the plan on past it.
    fn step(&mut self, model: &Model, c: u32, k: usize) -> Result<Step> {
        let p = &model.params;
        let g = &p.gait;
        let ground = p.contact.ground_height;
        let body_z = ground + g.body_height;
        let feet = self.feet;
        let leg = g.leg_order[k] - 1;
        let start = c as f64 * g.cycle_period + g.swing_start[k];
        let end = start + g.swing_duration;
        let cen = centroid(&feet);
        let stance: Vec<usize> = (0..3).filter(|&i| i != leg).collect();
        let (pa, pb) = (feet[stance[0]], feet[stance[1]]);
        let mid = (pa + pb) / 2.0;
        let along = (pb - pa).normalize();
        let mut normal = Vector3::new(-along.y, along.x, 0.0);
        if normal.dot(&(cen - mid)) < 0.0 {
            normal = -normal;
        }
        let d_full = normal.dot(&(cen - mid));
        let mut com_goal = cen + (mid - cen) * g.body_shift;
        com_goal.z = body_z;
        let mut mid_swing = feet;
        mid_swing[leg] += Vector3::new(0.5 * g.step_length, 0.0, g.step_height);
        let mut target = com_goal;
        let mut com_z = body_z;
        for _ in 0..8 {
            let com = planned_com(model, &target, &mid_swing)?;
            target.x += com_goal.x - com.x;
            target.y += com_goal.y - com.y;
            com_z = com.z - ground;
        }
        let omega = (p.gravity.max(1e-9) / com_z.max(1e-3)).sqrt();
        let foot_to = feet[leg] + Vector3::new(g.step_length, 0.0, 0.0);
        let swing = Swing { start, end, body_mid: target, normal, d_min: (1.0 - g.body_shift) * d_full, omega, leg, foot_from: feet[leg], foot_to };
        let step = Step { shift: Hermite::new(self.last_end, start, &self.body, &swing.body(start)), swing, feet_before: feet };
        self.after(&step);
        Ok(step)
    }

    /// Moves the plan on past `step`.
    fn after(&mut self, step: &Step) {
        self.feet = step.feet_before;
        self.feet[step.swing.leg] = step.swing.foot_to;
        self.body = step.swing.body(step.swing.end);
        self.last_end = step.swing.end;
    }
}

/// The plan of all cycles, stored as its first two: the first cycle starts from rest, and every
/// later one is the second moved on by a cycle period and a step length (all three feet have
/// advanced by one step), so the plan's size and cost do not grow with `gait.cycles`.
#[derive(Debug, Clone)]
pub struct Gait {
    first: Vec<Step>,
    /// The second cycle's steps (empty for a walk of one cycle).
    repeat: Vec<Step>,
    /// Final return of the body over the feet's centroid after the last swing.
    final_shift: Hermite,
    final_feet: [Vector3<f64>; 3],
    cycle_period: f64,
    cycles: u32,
    step_height: f64,
    step_length: f64,
}

fn centroid(f: &[Vector3<f64>; 3]) -> Vector3<f64> {
    (f[0] + f[1] + f[2]) / 3.0
}

/// Centre of mass of the whole robot with a level platform at `body` and the wheel centres
/// over the planned contact points `feet` (closed-form IK, then the paper's DH chain).
fn planned_com(model: &Model, body: &Vector3<f64>, feet: &[Vector3<f64>; 3]) -> Result<Vector3<f64>> {
    let p = &model.params;
    let a_pl = dh::platform_matrix(body, &EulerZyx::default());
    let mut sum = p.platform.mass * (body + Vector3::from(p.platform.com));
    for i in 0..3 {
        let leg = &model.legs[i];
        let target = feet[i] + Vector3::new(0.0, 0.0, p.wheel_radius) - body - leg.mount;
        let q = ik::solve_position(leg, i + 1, &target, p.gait.knee, 0.0)?;
        let mut frame = a_pl * dh::mount_matrix(&p.leg[i]);
        for j in 0..3 {
            let link = &p.leg[i].link[j];
            frame *= dh::row_matrix(&link.dh, q[j]);
            let c = frame * Vector4::new(link.body.com[0], link.body.com[1], link.body.com[2], 1.0);
            sum += link.body.mass * c.xyz();
        }
    }
    Ok(sum / model.total_mass)
}

impl Gait {
    /// Builds the plan. The body shift is placed so that the robot's planned centre of mass
    /// (legs included, swing leg at mid-swing) reaches the requested point over the support,
    /// by a fixed-point iteration on the platform position.
    pub fn new(model: &Model) -> Result<Gait> {
        let p = &model.params;
        let g = &p.gait;
        let mut b = Builder::start(model);
        let mut cycle = |c: u32| (0..3).map(|k| b.step(model, c, k)).collect::<Result<Vec<Step>>>();
        let first = if g.cycles >= 1 { cycle(0)? } else { Vec::new() };
        let repeat = if g.cycles >= 2 { cycle(1)? } else { Vec::new() };
        let mut gait = Gait {
            first,
            repeat,
            final_shift: Hermite::new(0.0, 1.0, &PointMotion::default(), &PointMotion::default()),
            final_feet: [Vector3::zeros(); 3],
            cycle_period: g.cycle_period,
            cycles: g.cycles,
            step_height: g.step_height,
            step_length: g.step_length,
        };
        // The plan after the last swing, from that swing (moved into the last cycle).
        let mut end = Builder::start(model);
        if let Some(last) = gait.step(3 * g.cycles as usize - (g.cycles > 0) as usize) {
            end.after(&last);
        }
        let mut home = centroid(&end.feet);
        home.z = p.contact.ground_height + g.body_height;
        let final_duration = g.swing_start[0].max(0.1 * g.cycle_period);
        gait.final_shift = Hermite::new(end.last_end, end.last_end + final_duration, &end.body, &PointMotion { pos: home, ..Default::default() });
        gait.final_feet = end.feet;
        Ok(gait)
    }

    /// Swing i of the whole walk (3 per cycle), None past the last.
    fn step(&self, i: usize) -> Option<Step> {
        if self.cycles == 0 || i >= 3 * self.cycles as usize {
            return None;
        }
        let (c, k) = (i / 3, i % 3);
        Some(if c == 0 {
            self.first[k]
        } else {
            let later = (c - 1) as f64;
            let s = self.repeat[k];
            if c == 1 { s } else { s.moved(later * self.cycle_period, later * self.step_length) }
        })
    }

    /// End of swing i, as [`step`](Self::step) would give it, without building the step.
    fn swing_end(&self, i: usize) -> f64 {
        let (c, k) = (i / 3, i % 3);
        if c == 0 {
            self.first[k].swing.end
        } else if c == 1 {
            self.repeat[k].swing.end
        } else {
            self.repeat[k].swing.end + (c - 1) as f64 * self.cycle_period
        }
    }

    /// The steps the plan keeps (at most six, whatever `gait.cycles`).
    pub fn stored_steps(&self) -> usize {
        self.first.len() + self.repeat.len()
    }

    /// Time windows that hold every distinct shape of the plan (the first two cycles, the last
    /// one and the return after it): checking them checks the whole walk, the other cycles
    /// being the second one moved on.
    pub fn distinct_windows(&self) -> Vec<(f64, f64)> {
        let p = self.cycle_period;
        let n = self.cycles as f64;
        if self.cycles <= 3 {
            return vec![(0.0, self.end_time())];
        }
        vec![(0.0, 2.0 * p), ((n - 1.0) * p, self.end_time())]
    }

    /// Time after which the plan is at rest.
    pub fn end_time(&self) -> f64 {
        self.final_shift.t1
    }

    pub fn sample(&self, t: f64) -> GaitSample {
        let still = |p: Vector3<f64>| PointMotion { pos: p, ..Default::default() };
        let phase = if (t / self.cycle_period) < self.cycles as f64 { (t / self.cycle_period).fract() } else { 0.0 };
        // The first swing that ends after t (the swings' ends increase; a cycle's last swing may
        // end a rounding unit into the next cycle, so the search starts a cycle earlier).
        let n = 3 * self.cycles as usize;
        let c0 = if t.is_finite() && t > 0.0 { ((t / self.cycle_period).floor() as usize).min(self.cycles as usize) } else { 0 };
        let from = 3 * c0.saturating_sub(1);
        let step = (from..n.min(from + 9)).find(|&i| self.swing_end(i) > t).and_then(|i| self.step(i));
        let (body, feet, swing_leg) = if let Some(s) = step.as_ref() {
            if t < s.swing.start {
                (s.shift.eval(t), s.feet_before.map(still), 0)
            } else {
                let sw = &s.swing;
                let mut feet = s.feet_before.map(still);
                let dur = sw.end - sw.start;
                let mut f = lerp_motion(&sw.foot_from, &sw.foot_to, sw.start, sw.end, t);
                let (b, bd, bdd) = bump((t - sw.start) / dur);
                f.pos.z += self.step_height * b;
                f.vel.z += self.step_height * bd / dur;
                f.acc.z += self.step_height * bdd / (dur * dur);
                feet[sw.leg] = f;
                (sw.body(t), feet, sw.leg + 1)
            }
        } else {
            (self.final_shift.eval(t), self.final_feet.map(still), 0)
        };
        // The walk is over at cycles x period, where the phase drops to 0; the last swing's end,
        // computed as start + duration, can fall a rounding unit later (4.4 + 0.2 =
        // 4.6000000000000005), so the output must not report that leg at the walk's end.
        let walking = (t / self.cycle_period) < self.cycles as f64;
        GaitSample { body: BodyMotion { origin: body, ..Default::default() }, feet, phase, swing_leg: if walking { swing_leg } else { 0 } }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;

    /// At the walk's end (t = cycles x period) the phase is 0 and no leg is reported in swing,
    /// though the last swing's end, 4.4 + 0.2, is a rounding unit past 4.6 (issue 17, defect 8).
    #[test]
    fn no_leg_in_swing_when_the_walk_is_over() {
        let p = Params::default();
        let model = Model::new(&p).unwrap();
        let gait = Gait::new(&model).unwrap();
        let end = p.gait.cycles as f64 * p.gait.cycle_period;
        assert!(p.gait.swing_start[2] + p.gait.swing_duration > end, "the case this test is about");
        let at_end = gait.sample(end);
        assert_eq!((at_end.phase, at_end.swing_leg), (0.0, 0));
        let before = gait.sample(end - 1e-9);
        assert_eq!(before.swing_leg, p.gait.leg_order[2], "just before, the rear leg is in its swing");
    }
}

#[cfg(test)]
mod lazy_plan_tests {
    use super::*;
    use crate::Params;

    /// The stored plan (first cycle, second cycle moved on) against the plan built swing by
    /// swing for all cycles, as the plan was built before it was stored by its first two
    /// cycles: the same body and feet to 10 nm over a 7-cycle walk (the centre-of-mass
    /// fixed point each swing solves is converged to about 1e-9 m, so the two constructions
    /// agree to that, not to rounding).
    #[test]
    fn later_cycles_are_the_second_moved_on() {
        let mut p = Params::default();
        p.gait.cycles = 7;
        let model = Model::new(&p).unwrap();
        let gait = Gait::new(&model).unwrap();
        assert_eq!(gait.stored_steps(), 6);
        let mut b = Builder::start(&model);
        let full: Vec<Step> = (0..7).flat_map(|c| (0..3).map(move |k| (c, k))).map(|(c, k)| b.step(&model, c, k).unwrap()).collect();
        let mut worst: f64 = 0.0;
        for (i, s) in full.iter().enumerate() {
            let lazy = gait.step(i).unwrap();
            assert_eq!(lazy.swing.leg, s.swing.leg);
            for k in 0..=200 {
                let t = s.shift.t0 + (s.swing.end - s.shift.t0) * k as f64 / 200.0;
                let (a, b) = (lazy.shift.eval(t.min(lazy.swing.start)), s.shift.eval(t.min(s.swing.start)));
                worst = worst.max((a.pos - b.pos).norm()).max((a.vel - b.vel).norm() * 1e-1).max((a.acc - b.acc).norm() * 1e-2);
                let (a, b) = (lazy.swing.body(t), s.swing.body(t));
                worst = worst.max((a.pos - b.pos).norm()).max((lazy.swing.foot_to - s.swing.foot_to).norm());
            }
            assert!((lazy.swing.start - s.swing.start).abs() < 1e-12 && (lazy.swing.end - s.swing.end).abs() < 1e-12);
        }
        assert!(worst < 1e-8, "largest difference {worst:e}");
        // The return after the last swing starts where the last swing ends.
        let last = full.last().unwrap();
        let e = last.swing.body(last.swing.end);
        let f = gait.final_shift.eval(gait.final_shift.t0);
        assert!((e.pos - f.pos).norm() < 1e-12 && (e.vel - f.vel).norm() < 1e-12);
    }

    /// A walk of a million cycles keeps six steps and samples anywhere at once.
    #[test]
    fn a_million_cycles_cost_what_two_do() {
        let mut p = Params::default();
        p.gait.cycles = 1_000_000;
        let model = Model::new(&p).unwrap();
        let gait = Gait::new(&model).unwrap();
        assert_eq!(gait.stored_steps(), 6);
        let t = 999_998.0 * p.gait.cycle_period + p.gait.swing_start[1] + 0.5 * p.gait.swing_duration;
        let s = gait.sample(t);
        assert_eq!(s.swing_leg, p.gait.leg_order[1]);
        // By then the rear foot, last in each cycle, has advanced 999,998 steps.
        let x1 = gait.sample(0.0).feet[0].pos.x + 999_998.0 * p.gait.step_length;
        assert!((s.feet[0].pos.x - x1).abs() < 1e-6, "{} vs {x1}", s.feet[0].pos.x);
    }
}
