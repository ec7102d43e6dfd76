//! The built-in drive plan (`mode = drive`): the joint motion that drives the robot on its
//! wheels, as a pure function of time from `driving.*`.
//!
//! The legs hold the ride posture (q2, q3). The wheel plane is the leg plane (the axle is
//! parallel to the knee axes), so a wheel's heading is its leg's azimuth, and driving along the
//! platform's x axis turns the left and right legs by joint 1 until their legs point forward;
//! the rear leg points backward already and its wheel is passive. To turn, the steered wheels
//! are set by the Ackermann condition: every wheel's heading perpendicular to the line from the
//! turn centre C to its contact point, with C on the rear wheel's axle line. The contact point
//! of a steered leg moves as the leg turns (it is the wheel under a leg of reach u about the
//! joint-1 axis), so angle and contact are solved together: with h = (cos phi, sin phi) the
//! heading, P = M + u h - e n the contact (M the joint-1 axis, n = h turned by 90 degrees),
//! h . (P - C) = 0 is h . (M - C) + u = 0, which in the curvature k = 1/y_C of the centre
//! C = (x_rear, y_C) reads A cos phi + B sin phi = -k u, A = k (M_x - x_rear),
//! B = k M_y - 1: one closed form per leg, continuous through k = 0 (straight) and with its
//! derivatives in k by implicit differentiation. The wheels spin at the rolling speed of their
//! contact point about C, Omega |P - C| with Omega = v / |O - C| the yaw rate that moves the
//! platform origin O at the planned speed v.
//!
//! Speed and curvature each follow a quintic ramp (rate, acceleration and jerk continuous, so
//! the joint motion is C2 in time): the speed from rest at `driving.start`, the curvature from
//! 0 at `driving.turn_start`, over a time that keeps |qd1| within `driving.steer_rate`.

use crate::dh;
use crate::error::{Error, Result};
use crate::gait::{Hermite, PointMotion};
use crate::ik::{self, JointMotion, WheelMotion};
use crate::model::Model;
use crate::params::{Params, TurnSide};
use nalgebra::Vector3;

/// A quintic ramp from 0 to 1 over `rise` seconds from `start`: sigma(x) = 10x^3 - 15x^4 + 6x^5.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ramp {
    start: f64,
    rise: f64,
}

impl Ramp {
    /// (s, ds/dt, d2s/dt2, integral of s from `start` to t) at t.
    fn at(&self, t: f64) -> (f64, f64, f64, f64) {
        let tau = t - self.start;
        if tau <= 0.0 {
            return (0.0, 0.0, 0.0, 0.0);
        }
        if tau >= self.rise {
            return (1.0, 0.0, 0.0, tau - 0.5 * self.rise);
        }
        let x = tau / self.rise;
        let (x2, x3) = (x * x, x * x * x);
        (
            x3 * (10.0 - 15.0 * x + 6.0 * x2),
            30.0 * x2 * (1.0 - x) * (1.0 - x) / self.rise,
            60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (self.rise * self.rise),
            self.rise * x2 * x2 * (2.5 - 3.0 * x + x2),
        )
    }

    fn end(&self) -> f64 {
        self.start + self.rise
    }

    /// d3s/dt3 at t (0 outside the ramp).
    fn jerk(&self, t: f64) -> f64 {
        let tau = t - self.start;
        if tau <= 0.0 || tau >= self.rise {
            return 0.0;
        }
        let x = tau / self.rise;
        60.0 * (1.0 - 6.0 * x + 6.0 * x * x) / (self.rise * self.rise * self.rise)
    }
}

/// A braked stop (`driving.stop_time`): from the speed, acceleration and jerk the plan has at
/// its start to rest, a quintic in time (the joint motion stays C2), and each wheel's rolled
/// distance at its start.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Stop {
    speed: Hermite,
    rolled: [f64; 3],
}

/// One leg in the ride posture, in platform axes: its joint-1 axis, the wheel centre's reach u
/// along the leg plane and lateral offset e (the centre is M + u h - e n), and the spin sign
/// that rolls the wheel along +h.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RideLeg {
    mount: [f64; 2],
    u: f64,
    e: f64,
    /// The joint-1 angle offset (the mount azimuth): q1 = phi - azimuth.
    azimuth: f64,
    /// qd4 = spin_sign * s / r rolls the wheel along +h at the speed s.
    spin_sign: f64,
}

impl RideLeg {
    /// Contact point (horizontal, platform axes) at the heading phi.
    fn contact(&self, phi: f64) -> [f64; 2] {
        let (s, c) = crate::math::sin_cos(phi);
        [self.mount[0] + self.u * c + self.e * s, self.mount[1] + self.u * s - self.e * c]
    }
}

/// The steering solution of one steered leg at the curvature k: heading phi and its first
/// two derivatives in k.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Steer {
    phi: f64,
    dphi: f64,
    ddphi: f64,
}

/// The Gauss–Legendre rule of 8 points on [-1, 1] (nodes, weights): the spin angle integrates
/// the rolling speed over the steering ramp, a smooth function of time.
const GAUSS8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

#[derive(Debug, Clone, PartialEq)]
pub struct DrivePlan {
    legs: [RideLeg; 3],
    ride: [f64; 2],
    /// The rear contact's x (platform axes): the turn centre is on the line x = x_rear.
    x_rear: f64,
    /// Signed curvature 1/y_C of the turn centre after the turn (0: straight).
    k_final: f64,
    speed: f64,
    speed_ramp: Ramp,
    steer_ramp: Ramp,
    radius: f64,
    /// Each steered leg's integral of the rolling-speed ratio over the whole steering ramp, s.
    ramp_weight: [f64; 3],
    /// The platform's start pose: origin and yaw.
    start: Vector3<f64>,
    heading: f64,
    wheel_radius: f64,
    /// The plan's time origin (world time of its t = 0): a drive resumed after a walk starts
    /// there; 0 for a drive from the run's start.
    t0: f64,
    /// The braked stop, once asked for (the switch to walking).
    stop: Option<Stop>,
    /// Each wheel's spin angle at the plan's start (a resumed drive continues the angles).
    spin0: [f64; 3],
}

/// What the plan gives at one instant: the joint motion, and the plan's platform speed and
/// yaw rate (the kinematic, rolling prediction).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveSample {
    pub legs: [JointMotion; 3],
    pub speed: f64,
    pub yaw_rate: f64,
}

/// Legs 2 (left) and 3 (right) steer; leg 1 (rear) is passive.
const STEERED: [usize; 2] = [1, 2];

impl DrivePlan {
    /// The plan of `params.driving` for the robot `model`; refuses a turn radius that puts the
    /// turn centre inside the steered wheels, a rear leg that does not point along -x, or a ride
    /// posture whose wheels are not upright.
    pub fn new(params: &Params, model: &Model) -> Result<DrivePlan> {
        let d = &params.driving;
        let ride = [d.ride_q2, d.ride_q3];
        let legs: [RideLeg; 3] = std::array::from_fn(|i| ride_leg(params, model, i, ride));
        for (i, l) in legs.iter().enumerate() {
            if !(l.spin_sign.abs() > 0.999 && l.spin_sign.abs() < 1.001) {
                return Err(Error::param(
                    "driving.ride_q2",
                    d.ride_q2,
                    format!("with driving.ride_q3 = {} the wheel of leg {} is not upright", d.ride_q3, i + 1),
                ));
            }
        }
        let rear = legs[0];
        if crate::math::sin(rear.azimuth).abs() > 1e-9 || crate::math::cos(rear.azimuth) > 0.0 {
            return Err(Error::param(
                "leg[1].link[1].dh.theta_offset",
                rear.azimuth,
                "the drive plan drives along the platform's x axis: the rear leg must point along -x (pi)",
            ));
        }
        let x_rear = rear.contact(rear.azimuth)[0];
        let mut plan = DrivePlan {
            legs,
            ride,
            x_rear,
            k_final: 0.0,
            speed: d.speed,
            speed_ramp: Ramp { start: d.start, rise: d.speed_rise() },
            steer_ramp: Ramp { start: d.turn_start, rise: 0.0 },
            radius: d.turn_radius,
            ramp_weight: [0.0; 3],
            start: Vector3::zeros(),
            heading: d.heading,
            wheel_radius: model.wheel_radius,
            t0: 0.0,
            stop: None,
            spin0: [0.0; 3],
        };
        if d.turn_radius > 0.0 {
            // The centre must clear the steered legs' wheels: beyond |M_y| + u + |e| sideways.
            let clear =
                STEERED.iter().map(|&i| legs[i].mount[1].abs() + legs[i].u + legs[i].e.abs()).fold(0.0, f64::max);
            let r_min = crate::math::hypot(x_rear, clear);
            if d.turn_radius <= r_min {
                return Err(Error::param(
                    "driving.turn_radius",
                    d.turn_radius,
                    format!(
                        "must exceed {r_min:.4} m: a smaller circle puts the turn centre (on the rear axle line x = {x_rear:.4} m) inside the track of the steered wheels"
                    ),
                ));
            }
            let y_c = (d.turn_radius * d.turn_radius - x_rear * x_rear).sqrt();
            plan.k_final = match d.turn_side {
                TurnSide::Left => 1.0 / y_c,
                TurnSide::Right => -1.0 / y_c,
            };
            // The ramp's length: |qd1| = |dphi/dk| |dk/dt| <= max |dphi/dk| 15/8 |K| / T.
            let mut slope = 0.0f64;
            for n in 0..=64 {
                let k = plan.k_final * n as f64 / 64.0;
                for &i in &STEERED {
                    slope = slope.max(plan.steer(i, k)?.dphi.abs());
                }
            }
            plan.steer_ramp.rise = 1.875 * plan.k_final.abs() * slope / d.steer_rate;
            for &i in &STEERED {
                plan.ramp_weight[i] = plan.weight_integral(i, plan.steer_ramp.end())?;
            }
        }
        // Level, with the lowest wheel on the undeformed ground (the settling sinks it in).
        let lowest = (0..3)
            .map(|i| {
                let leg = &model.legs[i];
                leg.mount.z + ik::forward(leg, &[-legs[i].azimuth, ride[0], ride[1]]).z
            })
            .fold(f64::INFINITY, f64::min);
        plan.start = Vector3::new(0.0, 0.0, params.contact.ground_height + model.wheel_radius - lowest);
        Ok(plan)
    }

    /// The platform's start position (world) and yaw.
    pub fn start_pose(&self) -> (Vector3<f64>, f64) {
        (self.start, self.heading)
    }

    /// The same plan started at world time `t0` from the platform pose (`pos`, `yaw`) with the
    /// wheels at the spin angles `spin0`: a drive resumed after a walk (its speed ramp starts
    /// `driving.start` after `t0`, its turn `driving.turn_start` after it).
    pub fn resumed(mut self, t0: f64, pos: Vector3<f64>, yaw: f64, spin0: [f64; 3]) -> DrivePlan {
        (self.t0, self.start, self.heading, self.spin0) = (t0, pos, yaw, spin0);
        self
    }

    /// Brakes to rest from world time `t` over `duration` seconds: the speed goes from the
    /// plan's (with its acceleration and jerk) to zero along a quintic. A turn that has not
    /// begun is dropped (the robot stops straight); one under way runs on (its steering ramp
    /// is rate-limited, and may end after the stop). A second call changes nothing.
    pub fn stop_at(&mut self, t: f64, duration: f64) -> Result<()> {
        if self.stop.is_some() {
            return Ok(());
        }
        let ts = t - self.t0;
        if ts < self.steer_ramp.start {
            self.k_final = 0.0;
            self.ramp_weight = [0.0; 3];
        }
        let (sv, sv_d, _, sv_int) = self.speed_ramp.at(ts);
        let mut rolled = [0.0; 3];
        for (i, r) in rolled.iter_mut().enumerate() {
            if STEERED.contains(&i) {
                *r = self.distance(i, ts, sv_int)?;
            }
        }
        let x = |v: f64| Vector3::new(v, 0.0, 0.0);
        let from = PointMotion {
            pos: x(self.speed * sv),
            vel: x(self.speed * sv_d),
            acc: x(self.speed * self.speed_ramp.jerk(ts)),
        };
        self.stop = Some(Stop { speed: Hermite::new(ts, ts + duration, &from, &PointMotion::default()), rolled });
        Ok(())
    }

    /// When the stop asked for is over (world time), if one was.
    pub fn stop_end(&self) -> Option<f64> {
        self.stop.map(|s| s.speed.t1 + self.t0)
    }

    /// The plan's state beyond its parameters, for the FMU state: t0, start pose (x, y, z,
    /// yaw), the spin angles, and whether a stop was asked for (1 or 0), its start and length.
    pub fn to_f64s(&self) -> Vec<f64> {
        let mut v = vec![self.t0, self.start.x, self.start.y, self.start.z, self.heading];
        v.extend_from_slice(&self.spin0);
        match &self.stop {
            None => v.extend_from_slice(&[0.0, 0.0, 0.0]),
            Some(s) => v.extend_from_slice(&[1.0, s.speed.t0 + self.t0, s.speed.t1 - s.speed.t0]),
        }
        v
    }

    /// The plan of the same parameters put into the state [`to_f64s`](Self::to_f64s) wrote;
    /// None when the numbers cannot be one.
    pub fn restored(self, v: &[f64]) -> Option<DrivePlan> {
        if v.len() != 11 || !v.iter().all(|x| x.is_finite()) {
            return None;
        }
        let mut plan = self.resumed(v[0], Vector3::new(v[1], v[2], v[3]), v[4], [v[5], v[6], v[7]]);
        match v[8] {
            0.0 => {}
            1.0 if v[10] > 0.0 => plan.stop_at(v[9], v[10]).ok()?,
            _ => return None,
        }
        Some(plan)
    }

    /// (speed, acceleration) at local time t, and the speed ramp's integral (for the rolled
    /// distance before any stop).
    fn speed_at(&self, t: f64) -> (f64, f64, f64) {
        let (sv, sv_d, _, sv_int) = self.speed_ramp.at(t);
        match &self.stop {
            Some(s) if t > s.speed.t0 => {
                let m = s.speed.eval(t.min(s.speed.t1));
                if t >= s.speed.t1 { (0.0, 0.0, sv_int) } else { (m.pos.x, m.vel.x, sv_int) }
            }
            _ => (self.speed * sv, self.speed * sv_d, sv_int),
        }
    }

    /// The drive targets' start values ([`crate::input_stage::DRIVE_CHANNELS`]): the wheels at
    /// rest and the steered legs straight ahead (q1 = -azimuth).
    pub fn start_targets(&self) -> [f64; 4] {
        [0.0, 0.0, -self.legs[1].azimuth, -self.legs[2].azimuth]
    }

    /// Steering of leg i at the curvature k (see the module's doc).
    fn steer(&self, i: usize, k: f64) -> Result<Steer> {
        let l = &self.legs[i];
        let (dx, dy) = (l.mount[0] - self.x_rear, l.mount[1]);
        // Straight: phi = 0 exactly (the closed form's atan2 and acos would give it to a rounding).
        let phi = if k == 0.0 {
            0.0
        } else {
            let (a, b) = (k * dx, k * dy - 1.0);
            let c = -k * l.u / crate::math::hypot(a, b);
            if !(-1.0..=1.0).contains(&c) {
                return Err(Error::param(
                    "driving.turn_radius",
                    self.radius,
                    format!("leg {} cannot be steered onto the Ackermann condition at this curvature", i + 1),
                ));
            }
            crate::math::atan2(b, a) + crate::math::acos(c)
        };
        let (s, co) = crate::math::sin_cos(phi);
        let f_k = dx * co + dy * s + l.u;
        let f_phi = k * (-dx * s + dy * co) - co;
        let f_kphi = -dx * s + dy * co;
        let f_phiphi = -k * (dx * co + dy * s) + s;
        let dphi = -f_k / f_phi;
        let ddphi = -(2.0 * f_kphi * dphi + f_phiphi * dphi * dphi) / f_phi;
        Ok(Steer { phi, dphi, ddphi })
    }

    /// The rolling speed of leg i's contact over the platform origin's at the curvature k, and
    /// its derivative in k (1 and a slope when straight).
    fn weight(&self, i: usize, k: f64, st: &Steer) -> (f64, f64) {
        let l = &self.legs[i];
        let p = l.contact(st.phi);
        let (s, c) = crate::math::sin_cos(st.phi);
        // dP/dk = (u n + e h) dphi/dk.
        let pk = [(-l.u * s + l.e * c) * st.dphi, (l.u * c + l.e * s) * st.dphi];
        let g = [k * (p[0] - self.x_rear), k * p[1] - 1.0];
        let gk = [p[0] - self.x_rear + k * pk[0], p[1] + k * pk[1]];
        let gn = crate::math::hypot(g[0], g[1]);
        let gn_k = (g[0] * gk[0] + g[1] * gk[1]) / gn;
        let x2 = self.x_rear * self.x_rear;
        let sq = (1.0 + k * k * x2).sqrt();
        let sq_k = k * x2 / sq;
        (gn / sq, gn_k / sq - gn * sq_k / (sq * sq))
    }

    /// The integral of leg i's rolling-speed ratio over the steering ramp up to `t`, s.
    fn weight_integral(&self, i: usize, t: f64) -> Result<f64> {
        let (a, b) = (self.steer_ramp.start, t.min(self.steer_ramp.end()));
        if b <= a {
            return Ok(0.0);
        }
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut sum = 0.0;
        for (x, w) in GAUSS8 {
            for tau in [mid - half * x, mid + half * x] {
                let k = self.k_final * self.steer_ramp.at(tau).0;
                sum += w * self.weight(i, k, &self.steer(i, k)?).0;
            }
        }
        Ok(sum * half)
    }

    /// The legs at rest in the ride posture, the steered ones straight ahead (q1 = -azimuth)
    /// and the rear one along its azimuth (q1 = 0: it points along -x); the wheels braked.
    pub fn ride_legs(&self) -> [JointMotion; 3] {
        std::array::from_fn(|i| {
            let q1 = if STEERED.contains(&i) { -self.legs[i].azimuth } else { 0.0 };
            JointMotion { q: Some([q1, self.ride[0], self.ride[1]]), ..Default::default() }
        })
    }

    /// The joint motion at t, with the spin angles when `angles` (a right-hand side reads only
    /// rates and accelerations: the angles' quadrature is for the outputs).
    pub fn sample(&self, t: f64, angles: bool) -> Result<DriveSample> {
        let t = t - self.t0;
        let (v, a, sv_int) = self.speed_at(t);
        let (sk, sk_d, sk_dd, _) = self.steer_ramp.at(t);
        let (k, kd, kdd) = (self.k_final * sk, self.k_final * sk_d, self.k_final * sk_dd);
        let r = self.wheel_radius();
        let mut legs = self.ride_legs();
        for (i, leg) in legs.iter_mut().enumerate() {
            let l = &self.legs[i];
            if !STEERED.contains(&i) {
                continue;
            }
            let st = self.steer(i, k)?;
            let q1 = st.phi - l.azimuth;
            leg.q = Some([q1, self.ride[0], self.ride[1]]);
            leg.qd[0] = st.dphi * kd;
            leg.qdd[0] = st.ddphi * kd * kd + st.dphi * kdd;
            let (w, w_k) = self.weight(i, k, &st);
            let rate = v * w;
            let rate_d = a * w + v * w_k * kd;
            let q4 = if angles { self.rolled(i, t, sv_int)? * l.spin_sign / r + self.spin0[i] } else { 0.0 };
            leg.wheel = WheelMotion { q: q4, qd: l.spin_sign * rate / r, qdd: l.spin_sign * rate_d / r };
        }
        let x2 = self.x_rear * self.x_rear;
        Ok(DriveSample { legs, speed: v, yaw_rate: v * k / (1.0 + k * k * x2).sqrt() })
    }

    /// The distance leg i's contact has rolled by local time t, m, the stop included: after its
    /// start, the rolled distance then and the quadrature of the rolling speed (the stop's
    /// speed, a quintic, times the contact's speed ratio, smooth in the curvature).
    fn rolled(&self, i: usize, t: f64, speed_int: f64) -> Result<f64> {
        let Some(s) = &self.stop else { return self.distance(i, t, speed_int) };
        let (a, b) = (s.speed.t0, t.min(s.speed.t1));
        if b <= a {
            return self.distance(i, t, speed_int);
        }
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut sum = 0.0;
        for (x, w) in GAUSS8 {
            for tau in [mid - half * x, mid + half * x] {
                let k = self.k_final * self.steer_ramp.at(tau).0;
                sum += w * s.speed.eval(tau).pos.x * self.weight(i, k, &self.steer(i, k)?).0;
            }
        }
        Ok(s.rolled[i] + sum * half)
    }

    /// The distance leg i's contact has rolled by t without a stop, m (`speed_int`: the speed
    /// ramp's integral).
    fn distance(&self, i: usize, t: f64, speed_int: f64) -> Result<f64> {
        if self.k_final == 0.0 || t <= self.steer_ramp.start {
            return Ok(self.speed * speed_int);
        }
        // The steering starts after the speed ramp (a rule of the parameters): v is the cruise.
        let before = self.speed * self.speed_ramp.at(self.steer_ramp.start).3;
        if t <= self.steer_ramp.end() {
            return Ok(before + self.speed * self.weight_integral(i, t)?);
        }
        let st = self.steer(i, self.k_final)?;
        let w_final = self.weight(i, self.k_final, &st).0;
        Ok(before + self.speed * (self.ramp_weight[i] + w_final * (t - self.steer_ramp.end())))
    }

    fn wheel_radius(&self) -> f64 {
        self.wheel_radius
    }
}

/// Leg i in the ride posture `ride` (q2, q3), from the model's forward kinematics: the wheel
/// centre at q1 = -azimuth (the leg along +x) is M + (u, -e, z), and the axle (z of link 3's
/// distal frame) gives the spin sign.
fn ride_leg(params: &Params, model: &Model, i: usize, ride: [f64; 2]) -> RideLeg {
    let leg = &model.legs[i];
    let azimuth = leg.links[0].theta_offset;
    let q = [-azimuth, ride[0], ride[1]];
    let c = ik::forward(leg, &q);
    let dh_rows = &params.leg[i].link;
    let rot = dh::row_rotation(&dh_rows[0].dh, q[0])
        * dh::row_rotation(&dh_rows[1].dh, q[1])
        * dh::row_rotation(&dh_rows[2].dh, q[2]);
    let axle = rot * Vector3::z();
    // Pure rolling along +x: the hub's speed s x + qd4 axle x (-r z) = 0, so qd4 = s / (r axle_y).
    RideLeg { mount: [leg.mount.x, leg.mount.y], u: c.x, e: -c.y, azimuth, spin_sign: 1.0 / axle.y }
}
