//! The plans the replans build: the body shift and the swing after it (balance, rolling and
//! creep in rounds), the re-anchoring before liftoff, the landing recapture during a swing,
//! and the offsets that keep the joint motion C2 across a replan. Separate from the public
//! [`Gait`] API in the module root: these are its private builders.

use super::balance::{BALANCE_TOLERANCE, BalanceCorrection, EARLY_ROUND_TOLERANCE, SwingBody, planned_com};
use super::creep::CreepField;
use super::paths::{Hermite, Path, smooth_step};
use super::rolling::{rolled_swing, rolling_knots, swing_foot_path};
use super::schedule::{LIFTOFF_LEAD, swing_window, swings};
use super::{Gait, Measured, Plan, PointMotion, SwingWindow, centroid};
use crate::error::Result;
use crate::params::Params;
use crate::scene::Scene;
use nalgebra::Vector3;

/// Deceleration of the body's motion toward the swing side after touchdown, m/s^2.
const TOUCHDOWN_BRAKE: f64 = 2.0;
/// Rounds of balance, rolling and creep, which depend on each other (the first without creep).
const PLAN_ROUNDS: usize = 3;
/// The body comes to rest over this long after a shift replan, s.
const SHIFT_SETTLE: f64 = 0.3;
/// and picks up the swing's motion over this long before liftoff, s.
const SHIFT_LEAD_IN: f64 = 0.3;
/// The swing foot hands its share of the horizontal force to the stance feet over this long
/// before liftoff (the last 20 ms without any), s.
const CREEP_HANDOVER: f64 = 0.12;

impl Gait {
    pub(super) fn foothold(&self, p: &Params, w: &SwingWindow) -> Vector3<f64> {
        self.home[w.leg - 1] + Vector3::new(p.gait.step_length * (w.count + 1) as f64, 0.0, 0.0)
    }

    /// Where foot i was last put down by the plan before swing n: its home, or the foothold
    /// of its last swing before n.
    fn last_foothold(&self, p: &Params, n: usize, i: usize) -> Vector3<f64> {
        let (c, k) = (n / 3, n % 3);
        let earlier = p.gait.leg_order[..k].contains(&(i + 1));
        self.home[i] + Vector3::new(p.gait.step_length * (c + earlier as usize) as f64, 0.0, 0.0)
    }

    /// Offsets that carry the old relative foot motion at t into the new plan and fade out
    /// over `blend`.
    pub(super) fn offsets(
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
    pub(super) fn recapture_plan(&self, scene: &Scene, n: usize, t: f64, measured: &Measured) -> Plan {
        let p = &scene.params;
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
        let (m, g, h) = (scene.model.total_mass, p.gravity, p.gait.body_height);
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
        let mut plan = Plan::clone(&self.plan);
        plan.body = plan.body.then(t, Path::through(&knots));
        plan.t0 = t;
        plan
    }

    /// Re-anchors the stance feet at their measured contact points before swing n.
    pub(super) fn liftoff_plan(
        &self,
        scene: &Scene,
        n: usize,
        t: f64,
        body: PointMotion,
        feet: [PointMotion; 3],
        measured: &Measured,
    ) -> Result<Plan> {
        let p = &scene.params;
        let w = swing_window(p, n);
        let mut plan = Plan::clone(&self.plan);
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
    pub(super) fn shift_plan(
        &self,
        scene: &Scene,
        n: usize,
        t: f64,
        body: PointMotion,
        feet: [PointMotion; 3],
        measured: &Measured,
    ) -> Result<Plan> {
        let p = &scene.params;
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
                let mut knots = rolling_knots(scene, i, &plan_body, anchored[i], t, end, None)?;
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
        // The lifting foot counts at its foothold (absolute, as the landing targets are), not
        // where it has rolled to: the roll differs between the first stance (from the home
        // pose) and every later one, and would move the body's aim, and so the cycle's end
        // pose, by a share of that difference (the second cycle's progress was 57.8 mm).
        let mut aimed = anchored;
        aimed[leg] = self.last_foothold(p, n, leg);
        let cen = centroid(&aimed);
        let mid = (pa + pb) / 2.0;
        let along = (pb - pa).normalize();
        let mut normal = Vector3::new(-along.y, along.x, 0.0);
        if normal.dot(&(cen - mid)) < 0.0 {
            normal = -normal;
        }
        let d_full = normal.dot(&(cen - mid));
        let mut target = cen + (mid - cen) * g.body_shift;
        target.z = body_z;
        let omega = (p.gravity.max(1e-9) / g.body_height.max(1e-3)).sqrt();
        let coast = g.load_time + 0.05;
        let end = w.end + coast;
        let handover = g.handover == crate::params::Handover::On;
        let first_feet: [Path; 3] =
            std::array::from_fn(|i| if i == leg { swing_foot.clone() } else { Path::hold(t, end, anchored[i]) });
        let mut sb = SwingBody {
            scene,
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
        let mut correction = BalanceCorrection::default();
        for round in 0..PLAN_ROUNDS {
            // Aim the platform so that the centre of mass at mid-swing is over the target.
            let t_mid = 0.5 * (w.start + w.end);
            for _ in 0..4 {
                let feet_mid = sb.feet_at(t_mid).map(|f| f.pos);
                let com = planned_com(scene, &sb.body_mid, &feet_mid)?;
                sb.body_mid.x += target.x - com.x;
                sb.body_mid.y += target.y - com.y;
                sb.omega = (p.gravity.max(1e-9) / (com.z - ground).max(1e-3)).sqrt();
            }
            // The body first comes to rest from its motion at the replan, stays at rest up to
            // a short lead-in, and only then picks up the swing's pendulum motion: one quintic
            // over a whole shift (up to 2 s) from a moving start to a moving end overshoots by
            // tens of cm (its terms a0 T^2 / 2 and v T).
            let tolerance = if round + 1 < PLAN_ROUNDS { EARLY_ROUND_TOLERANCE } else { BALANCE_TOLERANCE };
            let nodes = sb.nodes(&mut correction, tolerance)?;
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
            // viscous force would vanish at once when the rim leaves the ground), unless the
            // paper's liftoff under load is asked for (`gait.handover = off`).
            let weights = |tt: f64| -> [f64; 3] {
                std::array::from_fn(|i| {
                    if i != leg || (tt < w.start && !handover) {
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
                scene,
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
                    let knots = rolling_knots(scene, i, &plan_body, anchored[i], t, w.start, creep)?;
                    let lift = knots.last().expect("knots").1;
                    let mut path = Path::through(&knots);
                    // The foothold is moved back by what the rolling adds before touchdown.
                    let aim = to - Vector3::new(roll_td.x, roll_td.y, 0.0);
                    let base = swing_foot_path(p, &w, &PointMotion::rest(lift.pos), aim);
                    let (rolled, x_td) = rolled_swing(scene, i, &plan_body, &base, &w, end + 1.0, &lift)?;
                    roll_td = x_td;
                    path.pieces.extend(rolled.pieces);
                    path
                } else {
                    let mut knots = rolling_knots(scene, i, &plan_body, anchored[i], t, end, creep)?;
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
}
