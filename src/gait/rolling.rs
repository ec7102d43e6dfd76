//! The feet's paths: the stance feet rolling with their braked wheels (plus their creep and
//! the ground's give under their load), and the swing foot's path from push-off to load
//! take-up with the rolling added where the rim may touch. Separate because these are the
//! paths of one foot at a time given the body's path, with the rolling kinematics they share.

use super::creep::CreepField;
use super::paths::{Hermite, Path, path_from_velocity, smooth_step};
use super::{BodyMotion, PointMotion, SwingWindow};
use crate::error::Result;
use crate::params::Params;
use crate::scene::Scene;
use nalgebra::{Matrix3, Vector3};

/// The push-off ramp at the start of a swing, s.
pub(super) const PUSH_OFF: f64 = 0.01;
/// Fraction of the swing at which the foot is highest.
const APEX: f64 = 0.45;
/// Fraction of the swing (at its end) descending at the constant landing speed.
const LANDING_GLIDE: f64 = 0.25;
/// Time in which a landed foot's planned descent comes to rest, s.
const LANDING_STOP: f64 = 0.04;

/// How long after liftoff the swing foot starts forward, s.
fn forward_delay(p: &Params) -> f64 {
    match p.gait.handover {
        crate::params::Handover::On => 2.0 * PUSH_OFF,
        crate::params::Handover::Off => 0.0,
    }
}

/// The swing foot's path from `from` (contact point at rest) to the foothold `to`: a
/// push-off ramp to `liftoff_speed` upward, the apex at mid-swing `step_height` up, the
/// touchdown at `landing_speed` downward with no horizontal speed, then the load take-up
/// (decelerating to rest) over `load_time`.
pub(super) fn swing_foot_path(p: &Params, w: &SwingWindow, start: &PointMotion, to: Vector3<f64>) -> Path {
    let g = &p.gait;
    let from = start.pos;
    let dur = w.end - w.start;
    let horizontal = |t: f64| -> PointMotion {
        // The foot moves forward only once it is clear of the ground (after the push-off):
        // a horizontal speed while the rim still touches drags it through the viscous law.
        // The paper's liftoff (`gait.handover = off`) starts forward with the push-off, and
        // the rim leaves the ground dragging: the jump of its Fig. 6 in all three joints.
        let delay = forward_delay(p);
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
    let delay = forward_delay(p);
    let mut knots: Vec<(f64, PointMotion)> = vec![(w.start, lift), (ramp_end, at(ramp_end))];
    if w.start + delay > ramp_end + 1e-6 && w.start + delay < apex - 1e-6 {
        knots.push((w.start + delay, at(w.start + delay)));
    }
    knots.extend([(apex, at(apex)), (w.end - glide, at(w.end - glide)), (w.end, at(w.end))]);
    let td = knots.last().expect("knots").1;
    let stop = LANDING_STOP.min(g.load_time);
    if super::sinkage::adaptation(p) > 0.0 {
        // Soft ground: the foot goes on down at the landing speed through the load take-up,
        // so that it sinks in to take its load and a rim that arrives a little late (the
        // stance feet sank more than planned) still meets the ground at the landing speed; the
        // shift replan at the take-up's end takes over from where it is (super::sinkage).
        let on = PointMotion { pos: td.pos + td.vel * g.load_time, vel: td.vel, acc: Vector3::zeros() };
        knots.push((w.end + g.load_time, on));
        knots.push((w.end + g.load_time + stop, load_take_up(&on, stop)));
        return Path::through(&knots);
    }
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

/// Spacing of the nodes of a rolling foot's path, s.
const ROLLING_STEP: f64 = 0.01;

/// Velocity of the contact point of a braked wheel that rolls without slipping: the rim point
/// in contact is at rest, so the contact point moves with v = r (w x z), w the wheel's (link
/// 3's) angular velocity. A plan that kept the contact point fixed while the leg's lower link
/// turns would make the rim slide at that speed (tens of mm per cycle under the viscous law).
fn rolling_velocity(scene: &Scene, i: usize, body: &PointMotion, foot: &PointMotion, t: f64) -> Result<Vector3<f64>> {
    let p = &scene.params;
    let bm = BodyMotion { origin: *body, ..Default::default() };
    let jm = crate::leg_motion::leg_motion(&scene.model, i, &bm, foot, p.gait.knee, t)?;
    // The plan's platform is level and a mount only translates, so the joint frames' rotations
    // are the DH rows' alone: the translations never enter an angular velocity (the same bits
    // as the rotation blocks of the 4x4 chain A_pl A_i prod A_ij, for a sixth of the work).
    let mut rot = Matrix3::identity();
    let mut w = Vector3::zeros();
    for j in 0..3 {
        w += rot.column(2) * jm.qd[j];
        rot *= crate::dh::row_rotation_with(&p.leg[i].link[j].dh, jm.angles()[j], scene.model.legs[i].row_twists[j]);
    }
    // Only the turn about the wheel's own axle rolls it: a thin wheel that cambers or turns
    // about the vertical pivots about the rim point it stands on, which stays where it is.
    let axle = (rot * scene.model.legs[i].wheel_axis).normalize();
    Ok(axle.cross(&Vector3::z()) * (p.wheel_radius * w.dot(&axle)))
}

/// Knots of a stance foot that rolls from `start` (at t0) while the body follows `body`, up
/// to t1.
pub(super) fn rolling_knots(
    scene: &Scene,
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
            v = rolling_velocity(scene, i, &body.eval(t), &PointMotion { pos, vel: v, acc: Vector3::zeros() }, t)?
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
    // The foot sinks under its planned load as the ground's own law has it, planned that much
    // below its anchor height ([`crate::ground::Ground::sinking_velocities`]).
    if let Some(cf) = creep
        && scene.ground.sinks()
    {
        let loads: Vec<f64> = (0..=n).map(|k| cf.load(t0 + dt * k as f64).map(|l| l[i])).collect::<Result<_>>()?;
        // On soft ground from the sinkage the foot was anchored at, measured from the
        // undeformed surface: a landed foot sinks in to take its load, an unloaded one climbs
        // out (super::sinkage).
        let s = super::sinkage::adaptation(&scene.params);
        let start_sinkage = (s > 0.0).then(|| {
            let surface = scene.ground.terrain().surface(start.x, start.y, scene.ground.height()).0;
            let equilibrium = loads[0] / scene.ground.coefficients().k;
            // A foot anchored above the surface (a late touchdown) starts from none.
            (1.0 - s) * equilibrium + s * (surface - start.z).max(0.0)
        });
        for (v, z) in vel.iter_mut().zip(scene.ground.sinking_velocities(&loads, dt, start_sinkage)) {
            v.z = z;
        }
    }
    let times: Vec<f64> = (0..=n).map(|k| t0 + dt * k as f64).collect();
    Ok(path_from_velocity(&times, start, &vel))
}

/// Rolling of the swing foot while its rim may touch: the braked wheel turns with the leg's
/// lower link, so a contact point held still while the rim touches would scrub it over the
/// ground (tens of mm/s at liftoff and landing, where the leg folds or the body moves on).
const ROLL_LIFTOFF_FADE: f64 = 0.01;
const ROLL_BEFORE_TOUCHDOWN: f64 = 0.02;
const ROLL_RISE: f64 = 0.02;
/// The swing path takes over the stance path's motion at liftoff over this long, s.
const LIFT_MATCH: f64 = 0.01;

/// The swing foot's `base` path (from liftoff at `w.start` on) with the rolling velocity
/// r (w x z) added where the rim can touch the ground: fading out over the push-off and
/// fading in before the touchdown, then on until `end`. Returns the path and the horizontal
/// displacement the rolling adds by the planned touchdown (the foothold is moved back by it).
pub(super) fn rolled_swing(
    scene: &Scene,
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
            v = rolling_velocity(scene, leg, &body.eval(t), &probe, t)?;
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
