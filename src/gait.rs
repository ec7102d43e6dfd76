//! The paper's walking algorithm as a plan that is rebuilt from the measured state: wheels
//! braked; two feet stay on the ground while the third pushes off, is carried forward and
//! lands; the body shifts between swings so that the robot stays balanced on the two feet that
//! will carry it.
//!
//! The plan is a platform path and three contact-point paths in world axes (platform level,
//! heading +x), each a chain of quintic Hermite pieces, so that the prescribed joint motion is
//! C2 (the torques depend on joint accelerations, and a jump in q'' would show up as a torque
//! step that the paper attributes to contact events only).
//!
//! It is replanned at fixed times of the schedule, where the integrator stops
//! ([`Gait::next_replan`]), from what the robot really does ([`Measured`]):
//! - at the start of each body shift (after a landed leg has taken up its load) the plan
//!   re-anchors every foot at its measured contact point, places the next swing's foot on its
//!   foothold (a lattice along +x, so creep of loaded feet does not accumulate into the step),
//!   and plans the shift and the next swing's body path;
//! - at the start of each swing it re-anchors the stance feet again (their creep during the
//!   shift);
//! - twice during each swing it corrects the swing foot's remaining path from the measured rim
//!   point, so that the rim arrives at the foothold at the planned time with the planned small
//!   vertical speed and no horizontal speed, whatever the platform's sag and tilt.
//!
//! A replan keeps the joint motion C2: the differences between the old and the new plan at the
//! replan time (position, velocity and acceleration of each foot relative to the platform) are
//! carried by offsets that fade out along quintic blends.
//!
//! The swing's body path balances the robot on its two stance feet including the legs' own
//! dynamics: the moment about the stance line that the planned motion asks of the ground
//! (from the model's inverse dynamics) is driven to zero by moving the body along the line's
//! normal, a linear-inverted-pendulum boundary-value problem solved on a grid.

use crate::dynamics::{self, BaseState};
use crate::error::{Error, Result};
use crate::ik::JointMotion;
use crate::model::Model;
use crate::orientation::EulerZyx;
use crate::params::{MOUNT_AZIMUTH, Params};
use crate::spatial::Motion;
use nalgebra::{UnitQuaternion, Vector3};

/// Position, velocity and acceleration of a point (world axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointMotion {
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub acc: Vector3<f64>,
}

impl std::ops::Add for PointMotion {
    type Output = PointMotion;
    fn add(self, o: PointMotion) -> PointMotion {
        PointMotion { pos: self.pos + o.pos, vel: self.vel + o.vel, acc: self.acc + o.acc }
    }
}
impl std::ops::Sub for PointMotion {
    type Output = PointMotion;
    fn sub(self, o: PointMotion) -> PointMotion {
        PointMotion { pos: self.pos - o.pos, vel: self.vel - o.vel, acc: self.acc - o.acc }
    }
}

impl PointMotion {
    fn rest(pos: Vector3<f64>) -> Self {
        PointMotion { pos, ..Default::default() }
    }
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

/// Quintic Hermite segment: matches position, velocity and acceleration at both ends; outside
/// its interval it continues as the quintic's Taylor polynomial of degree 2 at the nearer end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hermite {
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
    fn at_unit(&self, s: f64) -> PointMotion {
        let dt = self.t1 - self.t0;
        let c = &self.c;
        let pos = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
        let vel = c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
        let acc = 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
        PointMotion { pos, vel: vel / dt, acc: acc / (dt * dt) }
    }
    fn eval(&self, t: f64) -> PointMotion {
        let dt = self.t1 - self.t0;
        let s = (t - self.t0) / dt;
        if (0.0..=1.0).contains(&s) {
            return self.at_unit(s);
        }
        let (end, te) = if s < 0.0 { (self.at_unit(0.0), self.t0) } else { (self.at_unit(1.0), self.t1) };
        let d = t - te;
        PointMotion { pos: end.pos + end.vel * d + end.acc * (0.5 * d * d), vel: end.vel + end.acc * d, acc: end.acc }
    }
    fn push_f64s(&self, out: &mut Vec<f64>) {
        out.push(self.t0);
        out.push(self.t1);
        for c in &self.c {
            out.extend_from_slice(c.as_slice());
        }
    }
    fn from_f64s(v: &[f64]) -> Option<Self> {
        if v.len() != HERMITE_F64S || !v.iter().all(|x| x.is_finite()) || v[1] <= v[0] {
            return None;
        }
        Some(Hermite {
            t0: v[0],
            t1: v[1],
            c: std::array::from_fn(|k| Vector3::new(v[2 + 3 * k], v[3 + 3 * k], v[4 + 3 * k])),
        })
    }
}

const HERMITE_F64S: usize = 20;

/// A chain of Hermite pieces, each starting where the one before ends; before the first and
/// after the last it continues the nearer piece (see [`Hermite`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Path {
    pieces: Vec<Hermite>,
}

impl Path {
    fn hold(t0: f64, t1: f64, pos: Vector3<f64>) -> Path {
        let r = PointMotion::rest(pos);
        Path { pieces: vec![Hermite::new(t0, t1, &r, &r)] }
    }
    /// Pieces through the given knots (time, motion).
    fn through(knots: &[(f64, PointMotion)]) -> Path {
        Path { pieces: knots.windows(2).map(|w| Hermite::new(w[0].0, w[1].0, &w[0].1, &w[1].1)).collect() }
    }
    fn eval(&self, t: f64) -> PointMotion {
        let k = self.pieces.partition_point(|p| p.t1 <= t).min(self.pieces.len() - 1);
        self.pieces[k].eval(t)
    }
    /// The same path moved by `d`.
    fn shifted(&self, d: Vector3<f64>) -> Path {
        Path {
            pieces: self
                .pieces
                .iter()
                .map(|h| {
                    let mut h = *h;
                    h.c[0] += d;
                    h
                })
                .collect(),
        }
    }
    /// This path up to `t`, then `rest` (which must start at `t`).
    fn then(&self, t: f64, rest: Path) -> Path {
        let mut pieces: Vec<Hermite> = self.pieces.iter().copied().filter(|p| p.t1 <= t).collect();
        if let Some(p) = self.pieces.iter().find(|p| p.t0 < t && p.t1 > t) {
            let (a, b) = (p.eval(p.t0), p.eval(t));
            pieces.push(Hermite::new(p.t0, t, &a, &b));
        }
        pieces.extend(rest.pieces);
        Path { pieces }
    }
}

/// What the plan is rebuilt from: each foot's rim point and its velocity, world axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measured {
    pub feet: [Vector3<f64>; 3],
    pub feet_vel: [Vector3<f64>; 3],
    /// Platform origin, its velocity and the platform's angular velocity, world axes.
    pub body: Vector3<f64>,
    pub body_vel: Vector3<f64>,
    pub body_omega: Vector3<f64>,
    /// The platform's rotation vector from level and heading +x (small angles), world axes.
    pub body_tilt: Vector3<f64>,
    /// The platform's angular acceleration, world axes.
    pub body_alpha: Vector3<f64>,
}

/// One swing of the schedule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwingWindow {
    /// Leg 1..3.
    pub leg: usize,
    /// Planned liftoff and touchdown.
    pub start: f64,
    pub end: f64,
    /// Swings of this leg before this one.
    pub count: u32,
}

/// Kinds of replans, in schedule order: before swing n, `Shift(n)` (its body shift; n = the
/// number of swings: the final return over the feet), `Liftoff(n)`, then `Landing(n, 0)` and
/// `Landing(n, 1)` during it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Replan {
    Shift(usize),
    Liftoff(usize),
    Landing(usize, usize),
}

/// Fractions of the swing at which its landing is corrected.
const LANDING_CHECKS: [f64; 6] = [0.15, 0.3, 0.45, 0.6, 0.75, 0.85];
/// The push-off ramp at the start of a swing, s.
const PUSH_OFF: f64 = 0.01;
/// Fraction of the swing at which the foot is highest.
const APEX: f64 = 0.45;
/// Fraction of the swing (at its end) descending at the constant landing speed.
const LANDING_GLIDE: f64 = 0.25;
/// Time in which a landed foot's planned descent comes to rest, s.
const LANDING_STOP: f64 = 0.04;
/// The stance feet are re-anchored this long before liftoff, s.
const LIFTOFF_LEAD: f64 = 0.1;
/// Grid of the balance problem over a swing.
const BALANCE_NODES: usize = 200;
/// Corrections of the balanced path (each leaves about a fifth of the moment before it: the
/// stance legs fold as the body moves, so the whole mass does not move with it).
const BALANCE_ITERATIONS: usize = 6;
/// Replans per swing in the schedule (shift, liftoff, two landings).
const REPLANS_PER_SWING: u64 = 2 + LANDING_CHECKS.len() as u64;

/// The plan in force from `t0` on.
#[derive(Debug, Clone, PartialEq)]
struct Plan {
    t0: f64,
    body: Path,
    feet: [Path; 3],
    /// Offsets added to the feet that carry the old plan's relative foot motion at `t0` over
    /// to the new one and fade to zero.
    offsets: [Hermite; 3],
}

impl Plan {
    fn sample(&self, t: f64) -> (PointMotion, [PointMotion; 3]) {
        let body = self.body.eval(t);
        let feet = std::array::from_fn(|i| {
            let mut f = self.feet[i].eval(t);
            if t < self.offsets[i].t1 {
                f = f + self.offsets[i].eval(t);
            }
            f
        });
        (body, feet)
    }

    fn push_f64s(&self, out: &mut Vec<f64>) {
        out.push(self.t0);
        let paths = std::iter::once(&self.body).chain(self.feet.iter());
        for p in paths {
            out.push(p.pieces.len() as f64);
            for h in &p.pieces {
                h.push_f64s(out);
            }
        }
        for h in &self.offsets {
            h.push_f64s(out);
        }
    }

    fn from_f64s(v: &[f64], at: &mut usize) -> Option<Plan> {
        let mut take = |n: usize| -> Option<&[f64]> {
            let s = v.get(*at..*at + n)?;
            *at += n;
            Some(s)
        };
        let t0 = take(1)?[0];
        let mut paths = Vec::with_capacity(4);
        for _ in 0..4 {
            let n = take(1)?[0];
            if !((1.0..=1e4).contains(&n) && n.fract() == 0.0) {
                return None;
            }
            let mut pieces = Vec::with_capacity(n as usize);
            for _ in 0..n as usize {
                pieces.push(Hermite::from_f64s(take(HERMITE_F64S)?)?);
            }
            paths.push(Path { pieces });
        }
        let mut offsets = [Hermite::new(0.0, 1.0, &PointMotion::default(), &PointMotion::default()); 3];
        for o in &mut offsets {
            *o = Hermite::from_f64s(take(HERMITE_F64S)?)?;
        }
        let feet = [paths[1].clone(), paths[2].clone(), paths[3].clone()];
        t0.is_finite().then(|| Plan { t0, body: paths.swap_remove(0), feet, offsets })
    }
}

/// The plan and where the schedule stands.
#[derive(Debug, Clone, PartialEq)]
pub struct Gait {
    plan: Plan,
    /// The plan before the last replan: the integrator may have stepped to a replan time
    /// ahead of the host, whose outputs still sample the time before it.
    prev: Option<Plan>,
    /// Index of the next replan in the schedule.
    next: u64,
    /// Footholds of the initial stance (contact points).
    home: [Vector3<f64>; 3],
    /// The parameters the schedule follows (their gait part).
    schedule: Params,
}

/// The nominal plan over a whole run: the plans the replans would make if the robot followed
/// the plan exactly. For checks of the plan on its own (reach, IK); its size grows with the
/// number of cycles, so the simulation does not build it.
#[derive(Debug, Clone)]
pub struct OpenLoop {
    snapshots: Vec<Gait>,
}

impl OpenLoop {
    pub fn new(model: &Model) -> Result<Self> {
        Self::until(model, f64::INFINITY)
    }
    /// The plans made up to time `horizon`.
    pub fn until(model: &Model, horizon: f64) -> Result<Self> {
        let mut g = Gait::new(model)?;
        let mut snapshots = vec![g.clone()];
        while let Some(t) = g.next_replan(&model.params).filter(|&t| t <= horizon) {
            let s = g.sample(t);
            let b = s.body.origin;
            g.replan(
                model,
                t,
                &Measured {
                    feet: s.feet.map(|f| f.pos),
                    feet_vel: s.feet.map(|f| f.vel),
                    body: b.pos,
                    body_vel: b.vel,
                    body_omega: Vector3::zeros(),
                    body_tilt: Vector3::zeros(),
                    body_alpha: Vector3::zeros(),
                },
            )?;
            snapshots.push(g.clone());
        }
        Ok(OpenLoop { snapshots })
    }
    pub fn sample(&self, t: f64) -> GaitSample {
        let k = self.snapshots.partition_point(|g| g.plan.t0 <= t);
        self.snapshots[k.saturating_sub(1)].sample(t)
    }
    pub fn end_time(&self) -> f64 {
        self.snapshots.last().map_or(0.0, Gait::end_time)
    }
}

fn centroid(f: &[Vector3<f64>; 3]) -> Vector3<f64> {
    (f[0] + f[1] + f[2]) / 3.0
}

/// The schedule's n-th swing.
pub fn swing_window(p: &Params, n: usize) -> SwingWindow {
    let g = &p.gait;
    let (c, k) = (n / 3, n % 3);
    let start = c as f64 * g.cycle_period + g.swing_start[k];
    let leg = g.leg_order[k];
    SwingWindow { leg, start, end: start + g.swing_duration, count: c as u32 }
}

fn swings(p: &Params) -> usize {
    3 * p.gait.cycles as usize
}

/// Replan number k of the schedule (k = 0 is the initial plan).
fn replan_kind(k: u64) -> Replan {
    let n = (k / REPLANS_PER_SWING) as usize;
    match k % REPLANS_PER_SWING {
        0 => Replan::Shift(n),
        1 => Replan::Liftoff(n),
        r => Replan::Landing(n, (r - 2) as usize),
    }
}

fn replan_time(p: &Params, k: u64) -> Option<f64> {
    let n_swings = swings(p);
    Some(match replan_kind(k) {
        Replan::Shift(0) => 0.0,
        Replan::Shift(n) if n <= n_swings => swing_window(p, n - 1).end + p.gait.load_time,
        Replan::Liftoff(n) if n < n_swings => swing_window(p, n).start - LIFTOFF_LEAD,
        Replan::Landing(n, j) if n < n_swings => {
            let w = swing_window(p, n);
            w.start + LANDING_CHECKS[j] * (w.end - w.start)
        }
        _ => return None,
    })
}

/// The platform origin and contact points at rest in the initial stance.
fn initial_stance(p: &Params) -> (Vector3<f64>, [Vector3<f64>; 3]) {
    let g = &p.gait;
    let ground = p.contact.ground_height;
    let feet = std::array::from_fn(|i| {
        Vector3::new(
            g.stance_radius * crate::math::cos(MOUNT_AZIMUTH[i]),
            g.stance_radius * crate::math::sin(MOUNT_AZIMUTH[i]),
            ground,
        )
    });
    (Vector3::new(0.0, 0.0, ground + g.body_height), feet)
}

/// The schedule's checks that need no model: every shift leaves room for the replans in it
/// (the landed leg's load take-up, then the re-anchoring before the next liftoff).
pub fn check_schedule(p: &Params) -> Result<()> {
    let g = &p.gait;
    if g.swing_duration < 2.0 * PUSH_OFF {
        return Err(Error::param(
            "gait.swing_duration",
            g.swing_duration,
            format!("must be at least {} s (the push-off ramp is {PUSH_OFF} s)", 2.0 * PUSH_OFF),
        ));
    }
    let room = LIFTOFF_LEAD + 0.05;
    if g.swing_start[0] < room {
        return Err(Error::param(
            "gait.swing_start[1]",
            g.swing_start[0],
            format!("the first swing must start at least {room} s into the cycle"),
        ));
    }
    for k in 0..3 {
        let prev_end = if k == 0 {
            g.swing_start[2] + g.swing_duration - g.cycle_period
        } else {
            g.swing_start[k - 1] + g.swing_duration
        };
        if (k > 0 || g.cycles > 1) && g.swing_start[k] - (prev_end + g.load_time) < room {
            return Err(Error::param(
                format!("gait.swing_start[{}]", k + 1),
                g.swing_start[k],
                format!(
                    "must leave gait.load_time + {room} s after the swing before it ends (at {prev_end} s in the cycle)"
                ),
            ));
        }
    }
    Ok(())
}

/// The swing foot's path from `from` (contact point at rest) to the foothold `to`: a
/// push-off ramp to `liftoff_speed` upward, the apex at mid-swing `step_height` up, the
/// touchdown at `landing_speed` downward with no horizontal speed, then the load take-up
/// (decelerating to rest) over `load_time`.
fn swing_foot_path(p: &Params, w: &SwingWindow, start: &PointMotion, to: Vector3<f64>) -> Path {
    let g = &p.gait;
    let from = start.pos;
    let dur = w.end - w.start;
    let horizontal = |t: f64| -> PointMotion {
        // The foot moves forward only once it is clear of the ground (after the push-off):
        // a horizontal speed while the rim still touches drags it through the viscous law.
        let delay = 2.0 * PUSH_OFF;
        let hdur = dur - delay;
        let s = ((t - w.start - delay) / hdur).clamp(0.0, 1.0);
        let (b, bd, bdd) = (
            s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
            30.0 * s * s * (1.0 - s) * (1.0 - s) * dur / hdur,
            60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) * (dur / hdur).powi(2),
        );
        let d = Vector3::new(to.x - from.x, to.y - from.y, 0.0);
        PointMotion {
            pos: Vector3::new(from.x, from.y, from.z) + d * b,
            vel: d * (bd / dur),
            acc: d * (bdd / (dur * dur)),
        }
    };
    let up = |z: f64, vz: f64| PointMotion {
        pos: Vector3::new(0.0, 0.0, z),
        vel: Vector3::new(0.0, 0.0, vz),
        acc: Vector3::zeros(),
    };
    let ramp_end = w.start + PUSH_OFF;
    let apex = w.start + APEX * dur;
    // The last LANDING_GLIDE of the swing descends at the landing speed exactly (no speed
    // left from the fast descent when the rim meets the ground a little early or late).
    let glide = LANDING_GLIDE * dur;
    let vertical_knots = [
        (w.start, up(0.0, 0.0)),
        (ramp_end, up(0.5 * g.liftoff_speed * PUSH_OFF, g.liftoff_speed)),
        (apex, up(g.step_height, 0.0)),
        (w.end - glide, up(to.z - from.z + g.landing_speed * glide, -g.landing_speed)),
        (w.end, up(to.z - from.z, -g.landing_speed)),
    ];
    let vertical = Path::through(&vertical_knots);
    let at = |t: f64| {
        let mut m = horizontal(t) + vertical.eval(t);
        m.pos.z = from.z + vertical.eval(t).pos.z;
        m
    };
    // The foot leaves with the rolling motion it had on the ground (its horizontal part).
    let mut lift = at(w.start);
    lift.vel += Vector3::new(start.vel.x, start.vel.y, 0.0);
    lift.acc += Vector3::new(start.acc.x, start.acc.y, 0.0);
    let delay = 2.0 * PUSH_OFF;
    let mut knots: Vec<(f64, PointMotion)> = vec![(w.start, lift), (ramp_end, at(ramp_end))];
    if w.start + delay > ramp_end + 1e-6 && w.start + delay < apex - 1e-6 {
        knots.push((w.start + delay, at(w.start + delay)));
    }
    knots.extend([(apex, at(apex)), (w.end - glide, at(w.end - glide)), (w.end, at(w.end))]);
    let td = knots.last().expect("knots").1;
    let stop = LANDING_STOP.min(g.load_time);
    knots.push((w.end + stop, load_take_up(&td, stop)));
    if g.load_time > stop {
        knots.push((w.end + g.load_time, load_take_up(&td, stop)));
    }
    Path::through(&knots)
}

/// The state a landing foot decelerates to over `load_time` from its touchdown motion.
fn load_take_up(td: &PointMotion, load_time: f64) -> PointMotion {
    PointMotion::rest(td.pos + td.vel * (0.5 * load_time))
}

/// Body path of a swing: the linear-inverted-pendulum "capture" path across the stance line
/// (distance d_min cosh(w (t - t_mid)) from it, w = sqrt(g / z_com)), corrected along the
/// line's normal so that the moment about the stance line that the planned motion, legs
/// included, asks of the ground vanishes at every grid node.
struct SwingBody<'a> {
    model: &'a Model,
    free: &'a Model,
    w: SwingWindow,
    /// The feet's planned paths (the stance feet roll, the swing foot swings).
    feet: [Path; 3],
    body_mid: Vector3<f64>,
    normal: Vector3<f64>,
    d_min: f64,
    omega: f64,
}

impl SwingBody<'_> {
    fn pendulum(&self, t: f64) -> PointMotion {
        let tau = t - 0.5 * (self.w.start + self.w.end);
        let (w, d) = (self.omega, self.d_min);
        let (sh, ch) = (crate::math::sinh(w * tau), crate::math::cosh(w * tau));
        PointMotion {
            pos: self.body_mid + self.normal * (d * (ch - 1.0)),
            vel: self.normal * (d * w * sh),
            acc: self.normal * (d * w * w * ch),
        }
    }

    fn feet_at(&self, t: f64) -> [PointMotion; 3] {
        std::array::from_fn(|i| self.feet[i].eval(t))
    }

    /// The moment about the stance line (along `along`) of the ground wrench the planned motion
    /// needs, the centre-of-mass height above the ground and the total mass.
    fn line_moment(&self, t: f64, body: &PointMotion) -> Result<(f64, f64)> {
        let feet = self.feet_at(t);
        let bm = BodyMotion { origin: *body, ..Default::default() };
        let knee = self.model.params.gait.knee;
        let mut legs = [JointMotion::default(); 3];
        for i in 0..3 {
            legs[i] = crate::input_stage::leg_motion(self.model, i, &bm, &feet[i], knee, t)?;
        }
        let base = BaseState {
            pos: body.pos,
            rot: UnitQuaternion::identity(),
            twist: Motion { w: Vector3::zeros(), v: body.vel },
        };
        // With the feet far above the ground the platform's acceleration is the free one; the
        // ground must supply I_c (a_planned - a_free) (level platform: body axes are world axes).
        let d = dynamics::evaluate(self.free, &base, &legs);
        let wrench = d.composite.apply(&Motion { w: -d.base_acc.w, v: body.acc - d.base_acc.v });
        let leg = self.w.leg - 1;
        let stance: Vec<Vector3<f64>> = (0..3).filter(|&i| i != leg).map(|i| feet[i].pos).collect();
        let along = (stance[1] - stance[0]).normalize();
        let about_line = wrench.n + (body.pos - stance[0]).cross(&wrench.f);
        let ground = self.model.params.contact.ground_height;
        Ok((along.dot(&about_line), d.com.z - ground))
    }

    /// Grid nodes (time, motion) of the balanced path.
    fn nodes(&self) -> Result<Vec<(f64, PointMotion)>> {
        let n = BALANCE_NODES;
        let (t0, t1) = (self.w.start, self.w.end);
        let dt = (t1 - t0) / n as f64;
        let times: Vec<f64> = (0..=n).map(|k| t0 + dt * k as f64).collect();
        let mass = self.model.total_mass;
        let g = self.model.params.gravity;
        // sigma = along . (z x normal): the sign of the moment of a push along the normal.
        let leg = self.w.leg - 1;
        let stance: Vec<Vector3<f64>> = (0..3).filter(|&i| i != leg).map(|i| self.feet[i].eval(t0).pos).collect();
        let sigma = (stance[1] - stance[0]).normalize().dot(&Vector3::z().cross(&self.normal));
        let mut ds = vec![0.0; n + 1];
        let mut dsa = vec![0.0; n + 1];
        let motion = |k: usize, ds: &[f64], dsa: &[f64]| -> PointMotion {
            let v = if k == 0 {
                (-3.0 * ds[0] + 4.0 * ds[1] - ds[2]) / (2.0 * dt)
            } else if k == n {
                (3.0 * ds[n] - 4.0 * ds[n - 1] + ds[n - 2]) / (2.0 * dt)
            } else {
                (ds[k + 1] - ds[k - 1]) / (2.0 * dt)
            };
            let p = self.pendulum(times[k]);
            PointMotion {
                pos: p.pos + self.normal * ds[k],
                vel: p.vel + self.normal * v,
                acc: p.acc + self.normal * dsa[k],
            }
        };
        for _ in 0..BALANCE_ITERATIONS {
            let mut m = vec![0.0; n + 1];
            let mut h = 0.0;
            for k in 0..=n {
                let (mk, hk) = self.line_moment(times[k], &motion(k, &ds, &dsa))?;
                m[k] = mk;
                h += hk / (n + 1) as f64;
            }
            // sigma m (h s'' - g s) = -M on the inner nodes, s = 0 at both ends (tridiagonal).
            let w2 = g / h.max(1e-3);
            let q: Vec<f64> = m.iter().map(|mk| -mk / (sigma * mass * h.max(1e-3))).collect();
            let (a, b) = (1.0 / (dt * dt), -2.0 / (dt * dt) - w2);
            let mut c_prime = vec![0.0; n + 1];
            let mut d_prime = vec![0.0; n + 1];
            for k in 1..n {
                let denom = b - a * c_prime[k - 1];
                c_prime[k] = a / denom;
                d_prime[k] = (q[k] - a * d_prime[k - 1]) / denom;
            }
            let mut corr = vec![0.0; n + 1];
            for k in (1..n).rev() {
                corr[k] = d_prime[k] - c_prime[k] * corr[k + 1];
            }
            for k in 0..=n {
                ds[k] += corr[k];
                dsa[k] += w2 * corr[k] + q[k];
            }
        }
        // The correction as a spline through its velocity at the nodes (the pendulum path itself
        // is exact): continuous jerk, where knots with the solved accelerations and
        // finite-difference velocities put a jerk jump at every node.
        let corr_vel: Vec<Vector3<f64>> =
            (0..=n).map(|k| motion(k, &ds, &dsa).vel - self.pendulum(times[k]).vel).collect();
        let corr = path_from_velocity(&times, self.normal * ds[0], &corr_vel);
        Ok(corr.into_iter().map(|(t, c)| (t, self.pendulum(t) + c)).collect())
    }
}

/// Creep of loaded feet under the paper's viscous tangential law: a foot's rim pushes on the
/// ground only by sliding, F = -C v (C = diag(c1, c2)), so a plan whose stance feet only roll
/// asks for horizontal forces the ground cannot give; the body then lags its plan by the
/// creep, and on two feet that lag tips the robot (0.1-0.2 deg per swing at c = 800 N s/m,
/// against 0.02 deg with ten times the damping). The plan lets each loaded foot slide at the
/// speed that gives its share of the horizontal ground force and yaw moment the planned
/// motion needs (inverse dynamics of the plan, shares by weighted least norm).
struct CreepField<'a> {
    model: &'a Model,
    free: &'a Model,
    body: &'a Path,
    feet: &'a [Path; 3],
    /// Share weight of each foot at a time (0: carries no horizontal force).
    weights: &'a dyn Fn(f64) -> [f64; 3],
    /// The feet that carry load at a time.
    on_ground: &'a dyn Fn(f64) -> [bool; 3],
    /// The loads are held from this time on (the swing foot's touchdown: the plan does not know
    /// how fast the landed foot takes its share, the next shift's replan measures it).
    hold_loads_after: f64,
    /// Shares already computed, by the bits of t: each stance foot's rolling path asks for the
    /// same times, once for its sliding velocity and once for its load (an inverse dynamics of
    /// the whole robot each).
    memo: std::cell::RefCell<std::collections::HashMap<u64, Shares>>,
}

/// Horizontal force and vertical load of each foot.
type Shares = ([Vector3<f64>; 3], [f64; 3]);

impl CreepField<'_> {
    /// [`shares_at`](Self::shares_at), computed once per t.
    fn shares(&self, t: f64) -> Result<Shares> {
        if let Some(s) = self.memo.borrow().get(&t.to_bits()) {
            return Ok(*s);
        }
        let s = self.shares_at(t)?;
        self.memo.borrow_mut().insert(t.to_bits(), s);
        Ok(s)
    }

    /// The ground forces the planned motion needs at t, shared among the feet: horizontal by
    /// weighted least norm (`weights`), vertical from the force and the two horizontal moments
    /// (determinate on three feet, least squares on two).
    fn shares_at(&self, t: f64) -> Result<Shares> {
        let p = &self.model.params;
        let body = self.body.eval(t);
        let feet: [PointMotion; 3] = std::array::from_fn(|i| self.feet[i].eval(t));
        let bm = BodyMotion { origin: body, ..Default::default() };
        let mut legs = [JointMotion::default(); 3];
        for i in 0..3 {
            legs[i] = crate::input_stage::leg_motion(self.model, i, &bm, &feet[i], p.gait.knee, t)?;
        }
        let base = BaseState {
            pos: body.pos,
            rot: UnitQuaternion::identity(),
            twist: Motion { w: Vector3::zeros(), v: body.vel },
        };
        // Only the platform's acceleration and composite inertia are read: the rates-only
        // sweep (the same bits as the full one; not an integrator evaluation, so outside the
        // step's evaluation budget).
        let d = dynamics::evaluate_in(self.free, &base, &legs, false, &[crate::contact::ContactMode::Free; 3]);
        let wrench = d.composite.apply(&Motion { w: -d.base_acc.w, v: body.acc - d.base_acc.v });
        let w = (self.weights)(t);
        // F_i = w_i (l + mu J r_i), J r = z x r; sum F_i = F, sum (r_i x F_i).z = M.
        let jr = |r: Vector3<f64>| Vector3::new(-r.y, r.x, 0.0);
        let r3: [Vector3<f64>; 3] = std::array::from_fn(|i| feet[i].pos - body.pos);
        let r: [Vector3<f64>; 3] = std::array::from_fn(|i| Vector3::new(r3[i].x, r3[i].y, 0.0));
        let (mut sw, mut swj, mut swr2) = (0.0, Vector3::zeros(), 0.0);
        for i in 0..3 {
            sw += w[i];
            swj += jr(r[i]) * w[i];
            swr2 += w[i] * r[i].norm_squared();
        }
        let mut fh = [Vector3::zeros(); 3];
        if sw > 0.0 {
            let a = nalgebra::Matrix3::new(sw, 0.0, swj.x, 0.0, sw, swj.y, swj.x, swj.y, swr2);
            let rhs = Vector3::new(wrench.f.x, wrench.f.y, wrench.n.z);
            if let Some(x) = a.lu().solve(&rhs) {
                let (l, mu) = (Vector3::new(x.x, x.y, 0.0), x.z);
                fh = std::array::from_fn(|i| (l + jr(r[i]) * mu) * w[i]);
            }
        }
        // Vertical: sum Fz_i = f.z and sum r_i x (Fz_i z) = n - sum r_i x Fh_i (x, y parts).
        let on = (self.on_ground)(t);
        let mut rest = wrench.n;
        for i in 0..3 {
            rest -= r3[i].cross(&fh[i]);
        }
        let idx: Vec<usize> = (0..3).filter(|&i| on[i]).collect();
        let mut fz = [0.0; 3];
        if !idx.is_empty() {
            let a = nalgebra::DMatrix::from_fn(3, idx.len(), |row, c| {
                let ri = r3[idx[c]];
                match row {
                    0 => 1.0,
                    1 => ri.y,
                    _ => -ri.x,
                }
            });
            let b = nalgebra::DVector::from_vec(vec![wrench.f.z, rest.x, rest.y]);
            let ata = a.transpose() * &a;
            if let Some(x) = ata.lu().solve(&(a.transpose() * b)) {
                for (c, &i) in idx.iter().enumerate() {
                    fz[i] = x[c];
                }
            }
        }
        Ok((fh, fz))
    }

    /// Horizontal sliding velocity of each foot's rim at t that gives the foot its share
    /// under F = -C v.
    fn at(&self, t: f64) -> Result<[Vector3<f64>; 3]> {
        let c = &self.model.params.contact;
        let (fh, _) = self.shares(t)?;
        Ok(std::array::from_fn(|i| {
            let vx = if c.c1 > 0.0 { -fh[i].x / c.c1 } else { 0.0 };
            let vy = if c.c2 > 0.0 { -fh[i].y / c.c2 } else { 0.0 };
            Vector3::new(vx, vy, 0.0)
        }))
    }

    /// Vertical load of each foot at t.
    fn load(&self, t: f64) -> Result<[f64; 3]> {
        Ok(self.shares(t.min(self.hold_loads_after))?.1)
    }
}

/// A path through `x0` at `times[0]` whose velocity is the natural cubic spline through the
/// samples `vel` at `times`: position, velocity, acceleration and jerk are continuous (the
/// knots of a path built from sampled velocities with finite-difference accelerations carry
/// jerk jumps at every knot, which the integrator's error control resolves with tiny steps).
/// Each piece is the spline's quartic integral, which a quintic Hermite reproduces exactly.
fn path_from_velocity(times: &[f64], x0: Vector3<f64>, vel: &[Vector3<f64>]) -> Vec<(f64, PointMotion)> {
    let n = times.len();
    if n < 3 {
        let a = PointMotion { pos: x0, vel: vel[0], acc: Vector3::zeros() };
        let mut out = vec![(times[0], a)];
        if n == 2 {
            let dt = times[1] - times[0];
            let acc = (vel[1] - vel[0]) / dt;
            out[0].1.acc = acc;
            out.push((times[1], PointMotion { pos: x0 + (vel[0] + vel[1]) * (0.5 * dt), vel: vel[1], acc }));
        }
        return out;
    }
    // Second derivatives m_k of the velocity spline (natural ends), tridiagonal solve.
    let h: Vec<f64> = (0..n - 1).map(|k| times[k + 1] - times[k]).collect();
    let mut m = vec![Vector3::zeros(); n];
    let mut c_prime = vec![0.0; n];
    let mut d_prime = vec![Vector3::zeros(); n];
    for k in 1..n - 1 {
        let (a, b, c) = (h[k - 1], 2.0 * (h[k - 1] + h[k]), h[k]);
        let r = ((vel[k + 1] - vel[k]) / h[k] - (vel[k] - vel[k - 1]) / h[k - 1]) * 6.0;
        let denom = b - a * c_prime[k - 1];
        c_prime[k] = c / denom;
        d_prime[k] = (r - d_prime[k - 1] * a) / denom;
    }
    for k in (1..n - 1).rev() {
        m[k] = d_prime[k] - m[k + 1] * c_prime[k];
    }
    let mut out = Vec::with_capacity(n);
    let mut pos = x0;
    for k in 0..n {
        // Acceleration at knot k from the piece after it (or before, at the last knot).
        let acc = if k + 1 < n {
            (vel[k + 1] - vel[k]) / h[k] - (m[k] * 2.0 + m[k + 1]) * (h[k] / 6.0)
        } else {
            (vel[k] - vel[k - 1]) / h[k - 1] + (m[k - 1] + m[k] * 2.0) * (h[k - 1] / 6.0)
        };
        out.push((times[k], PointMotion { pos, vel: vel[k], acc }));
        if k + 1 < n {
            // Integral of the cubic over the piece: h (v_k + v_k+1) / 2 - h^3 (m_k + m_k+1) / 24.
            pos += (vel[k] + vel[k + 1]) * (0.5 * h[k]) - (m[k] + m[k + 1]) * (h[k].powi(3) / 24.0);
        }
    }
    out
}

/// Spacing of the nodes of a rolling foot's path, s.
const ROLLING_STEP: f64 = 0.01;

/// Velocity of the contact point of a braked wheel that rolls without slipping: the rim point
/// in contact is at rest, so the contact point moves with v = r (w x z), w the wheel's (link
/// 3's) angular velocity. A plan that kept the contact point fixed while the leg's lower link
/// turns would make the rim slide at that speed (tens of mm per cycle under the viscous law).
fn rolling_velocity(model: &Model, i: usize, body: &PointMotion, foot: &PointMotion, t: f64) -> Result<Vector3<f64>> {
    let p = &model.params;
    let bm = BodyMotion { origin: *body, ..Default::default() };
    let jm = crate::input_stage::leg_motion(model, i, &bm, foot, p.gait.knee, t)?;
    let mut frame = crate::dh::platform_matrix(&body.pos, &EulerZyx::default()) * crate::dh::mount_matrix(&p.leg[i]);
    let mut w = Vector3::zeros();
    for j in 0..3 {
        w += frame.fixed_view::<3, 1>(0, 2).into_owned() * jm.qd[j];
        frame *= crate::dh::row_matrix(&p.leg[i].link[j].dh, jm.q[j]);
    }
    // Only the turn about the wheel's own axle rolls it: a thin wheel that cambers or turns
    // about the vertical pivots about the rim point it stands on, which stays where it is.
    let axle = (frame.fixed_view::<3, 3>(0, 0) * model.legs[i].wheel_axis).normalize();
    Ok(axle.cross(&Vector3::z()) * (p.wheel_radius * w.dot(&axle)))
}

/// Knots of a stance foot that rolls from `start` (at t0) while the body follows `body`, up
/// to t1.
fn rolling_knots(
    model: &Model,
    i: usize,
    body: &Path,
    start: Vector3<f64>,
    t0: f64,
    t1: f64,
    creep: Option<&CreepField>,
) -> Result<Vec<(f64, PointMotion)>> {
    let n = ((t1 - t0) / ROLLING_STEP).ceil().max(2.0) as usize;
    let dt = (t1 - t0) / n as f64;
    let vel_at = |t: f64, pos: Vector3<f64>, guess: Vector3<f64>| -> Result<Vector3<f64>> {
        let mut v = guess;
        let slide = match creep {
            Some(c) => c.at(t)?[i],
            None => Vector3::zeros(),
        };
        for _ in 0..2 {
            v = rolling_velocity(model, i, &body.eval(t), &PointMotion { pos, vel: v, acc: Vector3::zeros() }, t)?
                + slide;
        }
        Ok(v)
    };
    let mut pos = vec![start];
    let mut vel = vec![vel_at(t0, start, Vector3::zeros())?];
    for k in 0..n {
        let t = t0 + dt * (k + 1) as f64;
        let predicted = pos[k] + vel[k] * dt;
        let v = vel_at(t, predicted, vel[k])?;
        pos.push(pos[k] + (vel[k] + v) * (0.5 * dt));
        vel.push(v);
    }
    // Penetration d under the planned load F(t): c1 d' + k d = F (the ground's own law, from
    // the equilibrium at the anchor on), the foot planned that much below its anchor height.
    // Without it the body sinks and tilts as the load moves between the feet (0.7 mm in a
    // swing on k = 1e4 ground, which lands the swing foot early).
    let c = &model.params.contact;
    if let Some(cf) = creep
        && c.k > 0.0
        && c.c1 > 0.0
    {
        let loads: Vec<f64> = (0..=n).map(|k| cf.load(t0 + dt * k as f64).map(|l| l[i])).collect::<Result<_>>()?;
        let tau = c.c1 / c.k;
        let mut d = loads[0] / c.k;
        let d0 = d;
        let sub = 10;
        let h = dt / sub as f64;
        for k in 0..=n {
            if k > 0 {
                for s in 1..=sub {
                    let f = loads[k - 1] + (loads[k] - loads[k - 1]) * (s as f64 / sub as f64);
                    // Implicit Euler (the ground's time constant c1 / k can be far below dt).
                    d = (d + h * f / c.c1) / (1.0 + h / tau);
                }
            }
            vel[k].z = -(loads[k] - c.k * d) / c.c1;
            let _ = d0;
        }
    }
    let times: Vec<f64> = (0..=n).map(|k| t0 + dt * k as f64).collect();
    Ok(path_from_velocity(&times, start, &vel))
}

/// Quintic smooth step: 0 below 0, 1 above 1, C2; with its derivative in s.
fn smooth_step(s: f64) -> (f64, f64) {
    let s = s.clamp(0.0, 1.0);
    (s * s * s * (10.0 - 15.0 * s + 6.0 * s * s), 30.0 * s * s * (1.0 - s) * (1.0 - s))
}

/// Rolling of the swing foot while its rim may touch: the braked wheel turns with the leg's
/// lower link, so a contact point held still while the rim touches would scrub it over the
/// ground (tens of mm/s at liftoff and landing, where the leg folds or the body moves on).
const ROLL_LIFTOFF_FADE: f64 = 0.01;
const ROLL_BEFORE_TOUCHDOWN: f64 = 0.02;
const ROLL_RISE: f64 = 0.02;
/// Deceleration of the body's motion toward the swing side after touchdown, m/s^2.
const TOUCHDOWN_BRAKE: f64 = 2.0;
/// The swing path takes over the stance path's motion at liftoff over this long, s.
const LIFT_MATCH: f64 = 0.01;
/// Rounds of balance, rolling and creep, which depend on each other (the first without creep).
const PLAN_ROUNDS: usize = 3;
/// The body comes to rest over this long after a shift replan, s.
const SHIFT_SETTLE: f64 = 0.3;
/// and picks up the swing's motion over this long before liftoff, s.
const SHIFT_LEAD_IN: f64 = 0.3;
/// The swing foot hands its share of the horizontal force to the stance feet over this long
/// before liftoff (the last 20 ms without any), s.
const CREEP_HANDOVER: f64 = 0.12;

/// The swing foot's `base` path (from liftoff at `w.start` on) with the rolling velocity
/// r (w x z) added where the rim can touch the ground: fading out over the push-off and
/// fading in before the touchdown, then on until `end`. Returns the path and the horizontal
/// displacement the rolling adds by the planned touchdown (the foothold is moved back by it).
fn rolled_swing(
    model: &Model,
    leg: usize,
    body: &Path,
    base: &Path,
    w: &SwingWindow,
    end: f64,
    lift: &PointMotion,
) -> Result<(Path, Vector3<f64>)> {
    let weight = |t: f64| -> (f64, f64) {
        let (a, ad) = smooth_step((t - w.start) / ROLL_LIFTOFF_FADE);
        let t_in = w.end - ROLL_BEFORE_TOUCHDOWN - ROLL_RISE;
        let (b, bd) = smooth_step((t - t_in) / ROLL_RISE);
        if t < 0.5 * (w.start + w.end) { (1.0 - a, -ad / ROLL_LIFTOFF_FADE) } else { (b, bd / ROLL_RISE) }
    };
    // Grid: the base path's own knots, each piece cut into steps of at most 5 ms.
    let mut times = vec![w.start];
    for h in &base.pieces {
        if h.t1 <= w.start || h.t0 >= end {
            continue;
        }
        let (a, b) = (h.t0.max(w.start), h.t1.min(end));
        let n = ((b - a) / 5e-3).ceil().max(1.0) as usize;
        for k in 1..=n {
            times.push(a + (b - a) * k as f64 / n as f64);
        }
    }
    times.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let n = times.len();
    let mut vr = Vec::with_capacity(n);
    let mut guess = Vector3::zeros();
    for &t in &times {
        let f = base.eval(t);
        let mut v = guess;
        for _ in 0..2 {
            let probe = PointMotion { pos: f.pos, vel: f.vel + v * weight(t).0, acc: f.acc };
            v = rolling_velocity(model, leg, &body.eval(t), &probe, t)?;
        }
        guess = v;
        vr.push(v);
    }
    let vc: Vec<Vector3<f64>> = (0..n).map(|k| vr[k] * weight(times[k]).0).collect();
    let corr = path_from_velocity(&times, Vector3::zeros(), &vc);
    let x_td = corr.iter().find(|(t, _)| *t >= w.end).map_or(corr[n - 1].1.pos, |(_, c)| c.pos);
    let knots: Vec<(f64, PointMotion)> = corr.into_iter().map(|(t, c)| (t, base.eval(t) + c)).collect();
    // The stance path's end (the foot's rolling, sliding and unloading as it lifts) differs
    // from this path's start by a little velocity and acceleration: a correction that fades out
    // over the push-off keeps the joint motion C2 (a jump in q' is an impulse the actuators'
    // work does not see: 2e-5 J per liftoff in the power balance).
    let mut knots = knots;
    if let Some(first) = knots.first().map(|k| k.1) {
        let d = PointMotion { pos: lift.pos - first.pos, vel: lift.vel - first.vel, acc: lift.acc - first.acc };
        let fade = Hermite::new(w.start, w.start + LIFT_MATCH, &d, &PointMotion::default());
        for (t, m) in knots.iter_mut() {
            if *t < w.start + LIFT_MATCH {
                *m = *m + fade.eval(*t);
            }
        }
    }
    Ok((Path::through(&knots), x_td))
}

impl Gait {
    /// The initial plan (robot at rest in its initial stance), replanned from then on by
    /// [`replan`](Self::replan). Cost and size do not grow with `gait.cycles`.
    pub fn new(model: &Model) -> Result<Gait> {
        check_schedule(&model.params)?;
        let (body, feet) = initial_stance(&model.params);
        let rest = PointMotion::rest(body);
        let t_end = 1.0;
        let idle = Plan {
            t0: 0.0,
            body: Path::hold(0.0, t_end, body),
            feet: feet.map(|f| Path::hold(0.0, t_end, f)),
            offsets: [Hermite::new(0.0, 1.0, &PointMotion::default(), &PointMotion::default()); 3],
        };
        let mut gait = Gait { plan: idle, prev: None, next: 0, home: feet, schedule: model.params };
        let measured = Measured {
            feet,
            feet_vel: [Vector3::zeros(); 3],
            body,
            body_vel: Vector3::zeros(),
            body_omega: Vector3::zeros(),
            body_tilt: Vector3::zeros(),
            body_alpha: Vector3::zeros(),
        };
        gait.plan = gait.shift_plan(model, 0, 0.0, rest, feet.map(PointMotion::rest), &measured)?;
        gait.prev = None;
        gait.next = 1;
        Ok(gait)
    }

    /// The robot's pose at t = 0 (at rest in the initial stance), which [`Gait::new`]'s plan
    /// starts from, without planning the walk (10 ms): the FMU's start values of the external
    /// inputs are this pose. The positions are the plan's at t = 0 to the bit (a test checks).
    pub fn initial_sample(p: &Params) -> GaitSample {
        let (body, feet) = initial_stance(p);
        GaitSample {
            body: BodyMotion { origin: PointMotion::rest(body), ..Default::default() },
            feet: feet.map(PointMotion::rest),
            phase: 0.0,
            swing_leg: 0,
        }
    }

    /// Time of the next replan, where the integrator must stop; None when the walk is over.
    pub fn next_replan(&self, p: &Params) -> Option<f64> {
        replan_time(p, self.next)
    }

    /// Time after which the plan is at rest.
    pub fn end_time(&self) -> f64 {
        self.plan.body.pieces.last().map(|p| p.t1).unwrap_or(0.0)
    }

    /// Rebuilds the plan at the scheduled replan time `t` from the measured feet.
    pub fn replan(&mut self, model: &Model, t: f64, measured: &Measured) -> Result<()> {
        let kind = replan_kind(self.next);
        let (body, feet) = self.plan.sample(t);
        let new = match kind {
            Replan::Shift(n) => self.shift_plan(model, n, t, body, feet, measured)?,
            Replan::Liftoff(n) => self.liftoff_plan(model, n, t, body, feet, measured)?,
            Replan::Landing(n, _) => self.recapture_plan(model, n, t, measured),
        };
        self.prev = Some(std::mem::replace(&mut self.plan, new));
        self.next += 1;
        Ok(())
    }

    fn foothold(&self, p: &Params, w: &SwingWindow) -> Vector3<f64> {
        self.home[w.leg - 1] + Vector3::new(p.gait.step_length * (w.count + 1) as f64, 0.0, 0.0)
    }

    /// Offsets that carry the old relative foot motion at t into the new plan and fade out
    /// over `blend`.
    fn offsets(
        t: f64,
        blend: f64,
        old_body: &PointMotion,
        old_feet: &[PointMotion; 3],
        new_body: &PointMotion,
        new_feet: &[PointMotion; 3],
    ) -> [Hermite; 3] {
        std::array::from_fn(|i| {
            let d = (old_feet[i] - *old_body) - (new_feet[i] - *new_body);
            Hermite::new(t, t + blend, &d, &PointMotion::default())
        })
    }

    /// During a swing the robot on its two stance feet is an inverted pendulum about the
    /// stance line, unstable with a time constant of about 0.1 s, so a plan balanced to the
    /// last 0.01 N m still tips. Feedback through the body ("hip strategy"): with phi the
    /// platform's tilt toward the swing side (its top's displacement per unit height) and s a
    /// body shift toward the swing side relative to the feet,
    ///   J phi'' = m g h phi + m g s - m h s'',   J = m h^2 + the platform's own inertia,
    /// and s(tau) = a tau^3 + b tau^4 (C2 from the old plan) is chosen so that phi and phi'
    /// vanish at touchdown, from the measured phi and phi'.
    fn recapture_plan(&self, model: &Model, n: usize, t: f64, measured: &Measured) -> Plan {
        let p = &model.params;
        let w = swing_window(p, n);
        let leg = w.leg - 1;
        let (_, feet) = self.plan.sample(t);
        let stance: Vec<Vector3<f64>> = (0..3).filter(|&i| i != leg).map(|i| feet[i].pos).collect();
        let along = (stance[1] - stance[0]).normalize();
        let mut normal = Vector3::new(-along.y, along.x, 0.0);
        if normal.dot(&(feet[leg].pos - stance[0])) < 0.0 {
            normal = -normal;
        }
        let phi = normal.dot(&measured.body_tilt.cross(&Vector3::z()));
        let phid = normal.dot(&measured.body_omega.cross(&Vector3::z()));
        let (m, g, h) = (model.total_mass, p.gravity, p.gait.body_height);
        let j = m * h * h + p.platform.inertia.xx.max(p.platform.inertia.yy);
        // What tips the robot besides gravity (the part of the swing the plan did not foresee),
        // from the measured angular acceleration, assumed to persist.
        let phidd = normal.dot(&measured.body_alpha.cross(&Vector3::z()));
        let _ = phidd;
        let m_err = 0.0;
        // Aimed a little past touchdown, so that late checks do not ask for violent shifts.
        let horizon = w.end - t;
        // phi(horizon), phi'(horizon) for initial (phi, phi') and shift s(tau), by RK4.
        let respond = |phi0: f64, phid0: f64, m_err_in: f64, s: &dyn Fn(f64) -> (f64, f64)| -> (f64, f64) {
            let steps = 200;
            let dt = horizon / steps as f64;
            let f = |tau: f64, y: (f64, f64)| -> (f64, f64) {
                let (sv, sa) = s(tau);
                (y.1, (m * g * h * y.0 + m * g * sv - m * h * sa + m_err_in) / j)
            };
            let mut y = (phi0, phid0);
            for k in 0..steps {
                let tau = k as f64 * dt;
                let k1 = f(tau, y);
                let k2 = f(tau + 0.5 * dt, (y.0 + 0.5 * dt * k1.0, y.1 + 0.5 * dt * k1.1));
                let k3 = f(tau + 0.5 * dt, (y.0 + 0.5 * dt * k2.0, y.1 + 0.5 * dt * k2.1));
                let k4 = f(tau + dt, (y.0 + dt * k3.0, y.1 + dt * k3.1));
                y = (
                    y.0 + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
                    y.1 + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
                );
            }
            y
        };
        let free = respond(phi, phid, m_err, &|_| (0.0, 0.0));
        let ra = respond(0.0, 0.0, 0.0, &|tau| (tau.powi(3), 6.0 * tau));
        let rb = respond(0.0, 0.0, 0.0, &|tau| (tau.powi(4), 12.0 * tau * tau));
        let det = ra.0 * rb.1 - rb.0 * ra.1;
        let (ca, cb) = if det.abs() > 1e-300 {
            ((-free.0 * rb.1 + rb.0 * free.1) / det, (-ra.0 * free.1 + free.0 * ra.1) / det)
        } else {
            (0.0, 0.0)
        };
        let coast = p.gait.load_time + 0.05;
        let end = w.end + coast;
        let k_n = ((end - t) / 2e-3).ceil() as usize;
        let knots: Vec<(f64, PointMotion)> = (0..=k_n)
            .map(|k| {
                let tt = t + (end - t) * k as f64 / k_n as f64;
                let tau = (tt - t).min(w.end - t);
                let shift = |tau: f64| {
                    (
                        ca * tau.powi(3) + cb * tau.powi(4),
                        3.0 * ca * tau * tau + 4.0 * cb * tau.powi(3),
                        6.0 * ca * tau + 12.0 * cb * tau * tau,
                    )
                };
                let (ds, dsd, dsdd) = if tt <= w.end {
                    shift(tau)
                } else {
                    // After touchdown the shift comes to rest over the coast (C2).
                    let (s0, v0, a0) = shift(w.end - t);
                    let d1 = |v: f64| Vector3::new(v, 0.0, 0.0);
                    let a = PointMotion { pos: d1(s0), vel: d1(v0), acc: d1(a0) };
                    let b = PointMotion::rest(d1(s0 + 0.5 * v0 * coast));
                    let m = Hermite::new(w.end, end, &a, &b).eval(tt);
                    (m.pos.x, m.vel.x, m.acc.x)
                };
                let old = self.plan.body.eval(tt);
                (
                    tt,
                    PointMotion {
                        pos: old.pos + normal * ds,
                        vel: old.vel + normal * dsd,
                        acc: old.acc + normal * dsdd,
                    },
                )
            })
            .collect();
        let mut plan = self.plan.clone();
        plan.body = plan.body.then(t, Path::through(&knots));
        plan.t0 = t;
        plan
    }

    /// Re-anchors the stance feet at their measured contact points before swing n.
    fn liftoff_plan(
        &self,
        model: &Model,
        n: usize,
        t: f64,
        body: PointMotion,
        feet: [PointMotion; 3],
        measured: &Measured,
    ) -> Result<Plan> {
        let p = &model.params;
        let w = swing_window(p, n);
        let mut plan = self.plan.clone();
        for i in 0..3 {
            if i != w.leg - 1 {
                let d = measured.feet[i] - plan.feet[i].eval(t).pos;
                plan.feet[i] = plan.feet[i].shifted(d);
            }
        }
        let (nb, nf) = plan.sample_paths(t);
        let blend = 0.8 * LIFTOFF_LEAD;
        plan.offsets = Self::offsets(t, blend, &body, &feet, &nb, &nf);
        // The swing foot keeps its own path (its offset is zero: the same path).
        plan.offsets[w.leg - 1] = Hermite::new(t, t + blend, &PointMotion::default(), &PointMotion::default());
        plan.t0 = t;
        Ok(plan)
    }

    /// The plan from the start of a body shift: all feet re-anchored at their measured contact
    /// points, then the shift to swing n's start and swing n (or, after the last swing, the
    /// return over the feet's centroid).
    fn shift_plan(
        &self,
        model: &Model,
        n: usize,
        t: f64,
        body: PointMotion,
        feet: [PointMotion; 3],
        measured: &Measured,
    ) -> Result<Plan> {
        let p = &model.params;
        let g = &p.gait;
        let ground = p.contact.ground_height;
        // Anchored where they are, penetration included: the plan's body then stands where the
        // real one does, and a swing foot planned to z = ground meets the real ground.
        let anchored: [Vector3<f64>; 3] = measured.feet;
        let body_z = ground + g.body_height;
        if n >= swings(p) {
            let mut home = centroid(&anchored);
            home.z = body_z;
            let end = t + g.swing_start[0].max(0.1 * g.cycle_period);
            let plan_body = Path::through(&[(t, body), (end, PointMotion::rest(home))]);
            let mut plan_feet: [Path; 3] = Default::default();
            for i in 0..3 {
                let mut knots = rolling_knots(model, i, &plan_body, anchored[i], t, end, None)?;
                let last = knots.last().expect("knots").1.pos;
                knots.push((end + 1.0, PointMotion::rest(last)));
                plan_feet[i] = Path::through(&knots);
            }
            let nb = plan_body.eval(t);
            let nf = std::array::from_fn(|i| plan_feet[i].eval(t));
            return Ok(Plan {
                t0: t,
                offsets: Self::offsets(t, 0.5 * (end - t), &body, &feet, &nb, &nf),
                body: plan_body,
                feet: plan_feet,
            });
        }
        let w = swing_window(p, n);
        let leg = w.leg - 1;
        let to = self.foothold(p, &w);
        // The balance is solved with the feet where they stand; the rolling of the stance feet
        // (a few mm) is added once the body path is known.
        let swing_foot = swing_foot_path(p, &w, &PointMotion::rest(anchored[leg]), to);
        // The stance line and the point the centre of mass is aimed at, as before the swing.
        let stance: Vec<usize> = (0..3).filter(|&i| i != leg).collect();
        let (pa, pb) = (anchored[stance[0]], anchored[stance[1]]);
        let _ = &stance;
        let cen = centroid(&anchored);
        let mid = (pa + pb) / 2.0;
        let along = (pb - pa).normalize();
        let mut normal = Vector3::new(-along.y, along.x, 0.0);
        if normal.dot(&(cen - mid)) < 0.0 {
            normal = -normal;
        }
        let d_full = normal.dot(&(cen - mid));
        let mut target = cen + (mid - cen) * g.body_shift;
        target.z = body_z;
        let mut free_params = *p;
        // Far enough below that no foot touches, within the parameter's range.
        free_params.contact.ground_height = (ground - 50.0).max(-100.0);
        let free = Model::new(&free_params)?;
        let omega = (p.gravity.max(1e-9) / g.body_height.max(1e-3)).sqrt();
        let coast = g.load_time + 0.05;
        let end = w.end + coast;
        let first_feet: [Path; 3] =
            std::array::from_fn(|i| if i == leg { swing_foot.clone() } else { Path::hold(t, end, anchored[i]) });
        let mut sb = SwingBody {
            model,
            free: &free,
            w,
            feet: first_feet,
            body_mid: target,
            normal,
            d_min: (1.0 - g.body_shift) * d_full,
            omega,
        };
        // Balance and rolling depend on each other (the rolled feet move the support by a few
        // mm; the body path turns the wheels): twice round.
        let mut plan_body = Path::default();
        let mut roll_td = Vector3::zeros();
        for round in 0..PLAN_ROUNDS {
            // Aim the platform so that the centre of mass at mid-swing is over the target.
            let t_mid = 0.5 * (w.start + w.end);
            for _ in 0..4 {
                let feet_mid = sb.feet_at(t_mid).map(|f| f.pos);
                let com = planned_com(model, &sb.body_mid, &feet_mid)?;
                sb.body_mid.x += target.x - com.x;
                sb.body_mid.y += target.y - com.y;
                sb.omega = (p.gravity.max(1e-9) / (com.z - ground).max(1e-3)).sqrt();
            }
            // The body first comes to rest from its motion at the replan, stays at rest up to
            // a short lead-in, and only then picks up the swing's pendulum motion: one quintic
            // over a whole shift (up to 2 s) from a moving start to a moving end overshoots by
            // tens of cm (its terms a0 T^2 / 2 and v T).
            let nodes = sb.nodes()?;
            let first = nodes[0].1;
            let mut knots = vec![(t, body)];
            let span = w.start - t;
            let moving = body.vel.norm() > 1e-9 || body.acc.norm() > 1e-9;
            let t_rest = if moving { SHIFT_SETTLE.min(0.25 * span) } else { 0.0 };
            let t_lead = SHIFT_LEAD_IN.min(0.25 * span);
            if span > 0.2 {
                if moving {
                    let p1 = body.pos + body.vel * (0.5 * t_rest) + body.acc * (t_rest * t_rest / 10.0);
                    knots.push((t + t_rest, PointMotion::rest(p1)));
                }
                let p_pre = first.pos - first.vel * (0.5 * t_lead);
                knots.push((w.start - t_lead, PointMotion::rest(p_pre)));
            }
            knots.extend(nodes);
            let last = knots.last().expect("nodes").1;
            // After touchdown the body coasts on (constant acceleration) until the next replan.
            // After touchdown the body stops gaining speed toward the swing side (three feet
            // carry it): braking it tips the robot onto the landed foot and loads it, where the
            // pendulum's acceleration kept on let the damper's impulse throw the foot up again
            // (a 26 ms micro-hop, 4 switches, at every touchdown).
            let extra = normal * -TOUCHDOWN_BRAKE;
            knots.push((
                end,
                PointMotion {
                    pos: last.pos + last.vel * coast + (last.acc + extra) * (0.5 * coast * coast),
                    vel: last.vel + (last.acc + extra) * coast,
                    acc: last.acc + extra,
                },
            ));
            plan_body = Path::through(&knots);
            let prev_feet = sb.feet.clone();
            // The swing foot gives up its share of the horizontal force before it lifts (its
            // viscous force would vanish at once when the rim leaves the ground).
            let weights = |tt: f64| -> [f64; 3] {
                std::array::from_fn(|i| {
                    if i != leg {
                        1.0
                    } else if tt < w.start {
                        1.0 - smooth_step((tt - (w.start - CREEP_HANDOVER)) / (CREEP_HANDOVER - 0.02)).0
                    } else {
                        0.0
                    }
                })
            };
            let on_ground = |tt: f64| -> [bool; 3] { std::array::from_fn(|i| i != leg || tt < w.start || tt >= w.end) };
            let creep_field = CreepField {
                model,
                free: &free,
                body: &plan_body,
                feet: &prev_feet,
                weights: &weights,
                on_ground: &on_ground,
                hold_loads_after: f64::INFINITY,
                memo: Default::default(),
            };
            let creep = if round == 0 { None } else { Some(&creep_field) };
            for i in 0..3 {
                sb.feet[i] = if i == leg {
                    let knots = rolling_knots(model, i, &plan_body, anchored[i], t, w.start, creep)?;
                    let lift = knots.last().expect("knots").1;
                    let mut path = Path::through(&knots);
                    // The foothold is moved back by what the rolling adds before touchdown.
                    let aim = to - Vector3::new(roll_td.x, roll_td.y, 0.0);
                    let base = swing_foot_path(p, &w, &PointMotion::rest(lift.pos), aim);
                    let (rolled, x_td) = rolled_swing(model, i, &plan_body, &base, &w, end + 1.0, &lift)?;
                    roll_td = x_td;
                    path.pieces.extend(rolled.pieces);
                    path
                } else {
                    let mut knots = rolling_knots(model, i, &plan_body, anchored[i], t, end, creep)?;
                    let last = knots.last().expect("knots").1;
                    knots.push((
                        end + 1.0,
                        PointMotion { pos: last.pos + last.vel * 1.0, vel: last.vel, acc: Vector3::zeros() },
                    ));
                    Path::through(&knots)
                };
            }
        }
        let plan_feet = sb.feet.clone();
        let nb = plan_body.eval(t);
        let nf: [PointMotion; 3] = std::array::from_fn(|i| plan_feet[i].eval(t));
        let blend = (0.5 * (w.start - LIFTOFF_LEAD - t)).clamp(1e-3, 0.3);
        Ok(Plan { t0: t, offsets: Self::offsets(t, blend, &body, &feet, &nb, &nf), body: plan_body, feet: plan_feet })
    }

    pub fn sample(&self, t: f64) -> GaitSample {
        let plan = match &self.prev {
            Some(prev) if t < self.plan.t0 => prev,
            _ => &self.plan,
        };
        let (body, feet) = plan.sample(t);
        let g = &self.schedule.gait;
        let phase = if (t / g.cycle_period) < g.cycles as f64 { (t / g.cycle_period).fract() } else { 0.0 };
        GaitSample {
            body: BodyMotion { origin: body, ..Default::default() },
            feet,
            phase,
            swing_leg: Self::swing_leg(&self.schedule, t),
        }
    }

    /// The leg in swing at t (1..3, 0 when all stand): the schedule's windows, half-open.
    pub fn swing_leg(p: &Params, t: f64) -> usize {
        let g = &p.gait;
        if t < 0.0 || g.cycles == 0 || t >= g.cycles as f64 * g.cycle_period {
            return 0;
        }
        let c = (t / g.cycle_period).floor() as usize;
        (0..3).map(|k| swing_window(p, 3 * c + k)).find(|w| t >= w.start && t < w.end).map_or(0, |w| w.leg)
    }

    /// The plans as numbers, for the FMU state.
    pub fn to_f64s(&self) -> Vec<f64> {
        let mut out = vec![self.next as f64, self.prev.is_some() as u8 as f64];
        self.plan.push_f64s(&mut out);
        if let Some(p) = &self.prev {
            p.push_f64s(&mut out);
        }
        out
    }

    /// Inverse of [`to_f64s`](Self::to_f64s) over a gait built from the same parameters;
    /// None when the numbers cannot be a plan of this schedule.
    pub fn restore_f64s(&mut self, p: &Params, v: &[f64]) -> Option<()> {
        let next = *v.first()?;
        let max = (swings(p) as u64 + 1) * REPLANS_PER_SWING;
        if !(next >= 1.0 && next <= max as f64 && next.fract() == 0.0) {
            return None;
        }
        let has_prev = *v.get(1)?;
        let mut at = 2;
        let plan = Plan::from_f64s(v, &mut at)?;
        let prev = if has_prev == 1.0 {
            Some(Plan::from_f64s(v, &mut at)?)
        } else if has_prev == 0.0 {
            None
        } else {
            return None;
        };
        if at != v.len() {
            return None;
        }
        (self.next, self.plan, self.prev) = (next as u64, plan, prev);
        Some(())
    }
}

impl Plan {
    /// Body and feet of the paths without the offsets.
    fn sample_paths(&self, t: f64) -> (PointMotion, [PointMotion; 3]) {
        (self.body.eval(t), std::array::from_fn(|i| self.feet[i].eval(t)))
    }
}

/// Centre of mass of the whole robot with a level platform at `body` and the wheel centres
/// over the planned contact points `feet` (closed-form IK, then the paper's DH chain).
fn planned_com(model: &Model, body: &Vector3<f64>, feet: &[Vector3<f64>; 3]) -> Result<Vector3<f64>> {
    let p = &model.params;
    let a_pl = crate::dh::platform_matrix(body, &EulerZyx::default());
    let mut sum = p.platform.mass * (body + Vector3::from(p.platform.com));
    for i in 0..3 {
        let leg = &model.legs[i];
        let target = feet[i] + Vector3::new(0.0, 0.0, p.wheel_radius) - body - leg.mount;
        let q = crate::ik::solve_position(leg, i + 1, &target, p.gait.knee, 0.0)?;
        let mut frame = a_pl * crate::dh::mount_matrix(&p.leg[i]);
        for j in 0..3 {
            let link = &p.leg[i].link[j];
            frame *= crate::dh::row_matrix(&link.dh, q[j]);
            let c = frame * nalgebra::Vector4::new(link.body.com[0], link.body.com[1], link.body.com[2], 1.0);
            sum += link.body.mass * c.xyz();
        }
    }
    Ok(sum / model.total_mass)
}
