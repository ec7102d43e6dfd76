//! The piecewise-polynomial machinery of the plan: quintic Hermite pieces, chains of them
//! (paths), a path through sampled velocities with continuous jerk, and the quintic smooth step.
//! Separate because it knows nothing of the robot: every path of the plan (body, feet, offsets)
//! is built from these, and the FMU state stores them as numbers.

use super::PointMotion;
use nalgebra::Vector3;

/// Quintic Hermite segment: matches position, velocity and acceleration at both ends; outside
/// its interval it continues as the quintic's Taylor polynomial of degree 2 at the nearer end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hermite {
    pub(crate) t0: f64,
    pub(crate) t1: f64,
    pub(super) c: [Vector3<f64>; 6],
}

impl Hermite {
    pub(crate) fn new(t0: f64, t1: f64, a: &PointMotion, b: &PointMotion) -> Self {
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
    pub(crate) fn eval(&self, t: f64) -> PointMotion {
        let dt = self.t1 - self.t0;
        let s = (t - self.t0) / dt;
        if (0.0..=1.0).contains(&s) {
            return self.at_unit(s);
        }
        let (end, te) = if s < 0.0 { (self.at_unit(0.0), self.t0) } else { (self.at_unit(1.0), self.t1) };
        let d = t - te;
        PointMotion { pos: end.pos + end.vel * d + end.acc * (0.5 * d * d), vel: end.vel + end.acc * d, acc: end.acc }
    }
    pub(super) fn push_f64s(&self, out: &mut Vec<f64>) {
        out.push(self.t0);
        out.push(self.t1);
        for c in &self.c {
            out.extend_from_slice(c.as_slice());
        }
    }
    pub(super) fn from_f64s(v: &[f64]) -> Option<Self> {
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

pub(super) const HERMITE_F64S: usize = 20;

/// A chain of Hermite pieces, each starting where the one before ends; before the first and
/// after the last it continues the nearer piece (see [`Hermite`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Path {
    pub(super) pieces: Vec<Hermite>,
}

impl Path {
    pub(super) fn hold(t0: f64, t1: f64, pos: Vector3<f64>) -> Path {
        let r = PointMotion::rest(pos);
        Path { pieces: vec![Hermite::new(t0, t1, &r, &r)] }
    }
    /// Pieces through the given knots (time, motion).
    pub(super) fn through(knots: &[(f64, PointMotion)]) -> Path {
        Path { pieces: knots.windows(2).map(|w| Hermite::new(w[0].0, w[1].0, &w[0].1, &w[1].1)).collect() }
    }
    pub(super) fn eval(&self, t: f64) -> PointMotion {
        let k = self.pieces.partition_point(|p| p.t1 <= t).min(self.pieces.len() - 1);
        self.pieces[k].eval(t)
    }
    /// The same path moved by `d`.
    pub(super) fn shifted(&self, d: Vector3<f64>) -> Path {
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
    pub(super) fn then(&self, t: f64, rest: Path) -> Path {
        let mut pieces: Vec<Hermite> = self.pieces.iter().copied().filter(|p| p.t1 <= t).collect();
        if let Some(p) = self.pieces.iter().find(|p| p.t0 < t && p.t1 > t) {
            let (a, b) = (p.eval(p.t0), p.eval(t));
            pieces.push(Hermite::new(p.t0, t, &a, &b));
        }
        pieces.extend(rest.pieces);
        Path { pieces }
    }
}

/// A path through `x0` at `times[0]` whose velocity is the natural cubic spline through the
/// samples `vel` at `times`: position, velocity, acceleration and jerk are continuous (the
/// knots of a path built from sampled velocities with finite-difference accelerations carry
/// jerk jumps at every knot, which the integrator's error control resolves with tiny steps).
/// Each piece is the spline's quartic integral, which a quintic Hermite reproduces exactly.
pub(super) fn path_from_velocity(times: &[f64], x0: Vector3<f64>, vel: &[Vector3<f64>]) -> Vec<(f64, PointMotion)> {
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

/// Quintic smooth step: 0 below 0, 1 above 1, C2; with its derivative in s.
pub(super) fn smooth_step(s: f64) -> (f64, f64) {
    let s = s.clamp(0.0, 1.0);
    (s * s * s * (10.0 - 15.0 * s + 6.0 * s * s), 30.0 * s * s * (1.0 - s) * (1.0 - s))
}
