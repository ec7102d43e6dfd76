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
//!
//! The module root holds the plan's types and the public API; the pieces live in
//! `paths` (Hermite pieces and paths), `schedule` (swing windows, replan times),
//! `balance` (the swing's balanced body path), `creep` (the loaded feet's creep),
//! `rolling` (the feet's rolling and swing paths) and `replan` (the plans the replans build).

mod balance;
mod creep;
mod footholds;
mod paths;
mod placement;
mod replan;
mod rolling;
mod schedule;
mod sinkage;

pub use crate::leg_motion::{BodyMotion, PointMotion};
pub use footholds::check_ditch_footholds;
pub use paths::{Hermite, Path};
pub use placement::Placement;
pub use schedule::{Replan, SwingWindow, check_schedule, swing_window};
pub use sinkage::{ADAPT_FROM, ADAPT_FULL, adaptation, sunk_stance, three_foot_sinkage};

use crate::error::Result;
use crate::params::Params;
use crate::scene::Scene;
use nalgebra::Vector3;
use paths::HERMITE_F64S;
use schedule::{REPLANS_PER_SWING, initial_stance, replan_kind, replan_time, swings};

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
    /// Shared, not copied, by clones of the gait: a plan is never changed once made (a replan
    /// makes a new one), and the FMI 3.0 FMU copies the simulation before every step to roll a
    /// discarded one back, which copied the plans' grids each time (a third of a step).
    plan: std::sync::Arc<Plan>,
    /// The plan before the last replan: the integrator may have stepped to a replan time
    /// ahead of the host, whose outputs still sample the time before it.
    prev: Option<std::sync::Arc<Plan>>,
    /// Index of the next replan in the schedule.
    next: u64,
    /// Footholds of the initial stance (contact points).
    home: [Vector3<f64>; 3],
    /// The parameters the schedule follows (their gait part).
    schedule: Params,
    /// Where and when the walk is laid down, when it does not start at the origin at t = 0
    /// (a walk after a drive): None keeps the walk's own frame and its bits.
    placement: Option<Placement>,
}

/// The nominal plan over a whole run: the plans the replans would make if the robot followed
/// the plan exactly. For checks of the plan on its own (reach, IK); its size grows with the
/// number of cycles, so the simulation does not build it.
#[derive(Debug, Clone)]
pub struct OpenLoop {
    snapshots: Vec<Gait>,
}

impl OpenLoop {
    pub fn new(scene: &Scene) -> Result<Self> {
        Self::until(scene, f64::INFINITY)
    }
    /// The plans made up to time `horizon`.
    pub fn until(scene: &Scene, horizon: f64) -> Result<Self> {
        let mut g = Gait::new(scene)?;
        let mut snapshots = vec![g.clone()];
        while let Some(t) = g.next_replan(&scene.params).filter(|&t| t <= horizon) {
            let s = g.sample(t);
            let b = s.body.origin;
            g.replan(
                scene,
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

impl Gait {
    /// The initial plan (robot at rest in its initial stance), replanned from then on by
    /// [`replan`](Self::replan). Cost and size do not grow with `gait.cycles`.
    pub fn new(scene: &Scene) -> Result<Gait> {
        let mut gait = Self::unplanned(scene)?;
        let (body, feet) = initial_stance(&scene.params);
        let feet = sinkage::sunk_stance(&scene.params, feet);
        let rest = PointMotion::rest(body);
        let measured = Measured {
            feet,
            feet_vel: [Vector3::zeros(); 3],
            body,
            body_vel: Vector3::zeros(),
            body_omega: Vector3::zeros(),
            body_tilt: Vector3::zeros(),
            body_alpha: Vector3::zeros(),
        };
        gait.plan = gait.shift_plan(scene, 0, 0.0, rest, feet.map(PointMotion::rest), &measured)?.into();
        gait.prev = None;
        gait.next = 1;
        Ok(gait)
    }

    /// The walk of [`new`](Self::new) laid down at `placement` (a walk after a drive), its
    /// initial plan made from the robot's measured state (world axes; `rot` the platform's
    /// orientation), as a shift replan makes it: every foot re-anchored where it stands, the
    /// body shifted from the start stance it is in (its joint angles are the start stance's:
    /// the legs were turned to it) to the first swing's balance.
    pub fn placed(
        scene: &Scene,
        placement: Placement,
        measured: &Measured,
        rot: &nalgebra::UnitQuaternion<f64>,
    ) -> Result<Gait> {
        let mut gait = Self::unplanned(scene)?;
        let (body, feet) = initial_stance(&scene.params);
        let local = placement.measured_to_local(measured, rot);
        gait.plan =
            gait.shift_plan(scene, 0, 0.0, PointMotion::rest(body), feet.map(PointMotion::rest), &local)?.into();
        gait.prev = None;
        gait.next = 1;
        gait.placement = Some(placement);
        Ok(gait)
    }

    /// Where the walk is laid down (None: at the origin, from t = 0).
    pub fn placement(&self) -> Option<Placement> {
        self.placement
    }

    /// Sets where a restored walk is laid down (the FMU state keeps it beside the plan).
    pub fn set_placement(&mut self, placement: Option<Placement>) {
        self.placement = placement;
    }

    /// The schedule and the home stance of [`new`](Self::new) with the robot held in that
    /// stance instead of the initial plan: what a saved plan is put into
    /// ([`restore_f64s`](Self::restore_f64s)) when an FMU state is restored, without planning
    /// the walk first (6 ms, as long as restoring everything else).
    pub fn unplanned(scene: &Scene) -> Result<Gait> {
        check_schedule(&scene.params)?;
        check_ditch_footholds(&scene.params)?;
        let (body, feet) = initial_stance(&scene.params);
        let t_end = 1.0;
        let idle = Plan {
            t0: 0.0,
            body: Path::hold(0.0, t_end, body),
            feet: feet.map(|f| Path::hold(0.0, t_end, f)),
            offsets: [Hermite::new(0.0, 1.0, &PointMotion::default(), &PointMotion::default()); 3],
        };
        Ok(Gait { plan: idle.into(), prev: None, next: 0, home: feet, schedule: scene.params, placement: None })
    }

    /// The robot's pose at t = 0 (at rest in the initial stance), which [`Gait::new`]'s plan
    /// starts from, without planning the walk (10 ms): the FMU's start values of the external
    /// inputs are this pose. The positions are the plan's at t = 0 to the bit (a test checks).
    pub fn initial_sample(p: &Params) -> GaitSample {
        let (body, feet) = initial_stance(p);
        let feet = sinkage::sunk_stance(p, feet);
        GaitSample {
            body: BodyMotion { origin: PointMotion::rest(body), ..Default::default() },
            feet: feet.map(PointMotion::rest),
            phase: 0.0,
            swing_leg: 0,
        }
    }

    /// Time of the next replan, where the integrator must stop; None when the walk is over.
    pub fn next_replan(&self, p: &Params) -> Option<f64> {
        let t = replan_time(p, self.next)?;
        Some(match self.placement {
            None => t,
            Some(pl) => t + pl.t0,
        })
    }

    /// Time after which the plan is at rest.
    pub fn end_time(&self) -> f64 {
        let t = self.plan.body.pieces.last().map(|p| p.t1).unwrap_or(0.0);
        match self.placement {
            None => t,
            Some(pl) => t + pl.t0,
        }
    }

    /// Rebuilds the plan at the scheduled replan time `t` from the measured state (world
    /// axes; `rot` the platform's orientation, which a placed walk reads its tilt from).
    pub fn replan_measured(
        &mut self,
        scene: &Scene,
        t: f64,
        measured: &Measured,
        rot: &nalgebra::UnitQuaternion<f64>,
    ) -> Result<()> {
        match self.placement {
            None => self.replan(scene, t, measured),
            Some(pl) => self.replan(scene, t - pl.t0, &pl.measured_to_local(measured, rot)),
        }
    }

    /// Rebuilds the plan at the scheduled replan time `t` from the measured feet (the walk's
    /// own frame and time).
    pub fn replan(&mut self, scene: &Scene, t: f64, measured: &Measured) -> Result<()> {
        let kind = replan_kind(self.next);
        let (body, feet) = self.plan.sample(t);
        let new = match kind {
            Replan::Shift(n) => self.shift_plan(scene, n, t, body, feet, measured)?,
            Replan::Liftoff(n) => self.liftoff_plan(scene, n, t, body, feet, measured)?,
            Replan::Landing(n, _) => self.recapture_plan(scene, n, t, measured),
        };
        self.prev = Some(std::mem::replace(&mut self.plan, std::sync::Arc::new(new)));
        self.next += 1;
        Ok(())
    }

    pub fn sample(&self, t: f64) -> GaitSample {
        match &self.placement {
            None => self.sample_local(t),
            Some(pl) => pl.sample_to_world(&self.sample_local(t - pl.t0)),
        }
    }

    /// A sample in the walk's own frame and time.
    fn sample_local(&self, t: f64) -> GaitSample {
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
        (self.next, self.plan, self.prev) = (next as u64, plan.into(), prev.map(std::sync::Arc::new));
        Some(())
    }
}

impl Plan {
    /// Body and feet of the paths without the offsets.
    fn sample_paths(&self, t: f64) -> (PointMotion, [PointMotion; 3]) {
        (self.body.eval(t), std::array::from_fn(|i| self.feet[i].eval(t)))
    }
}
