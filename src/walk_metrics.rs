//! What a robot engineer reads off a walk: each foot's liftoffs and touchdowns (from the
//! integrator's contact-switch log), the rim speed at touchdown, the slip of loaded feet, the
//! platform's tilt, progress and heading per cycle, and the peak and RMS joint torques.
//!
//! The figures come from the simulation's outputs and its [`ContactTrace`]; nothing here feeds
//! back into the trajectory. Tests, the `walk_report` example and the tables of docs/model.md use it.

use crate::error::Result;
use crate::ground::Branch;
use crate::outputs;
use crate::params::Params;
use crate::simulation::{ContactSwitch, Simulation};

/// Switches of one foot closer than this in time belong to one event (a bounce is part of the
/// landing it follows).
pub const EVENT_GAP: f64 = 0.03;

/// One liftoff or touchdown of one foot: a cluster of contact switches.
#[derive(Debug, Clone, PartialEq)]
pub struct FootEvent {
    pub leg: usize,
    pub touchdown: bool,
    /// Time of the cluster's first switch (touchdown: first contact; liftoff: first switch
    /// that ends with the wheel free or clamped).
    pub time: f64,
    /// Contact switches located in the cluster.
    pub switches: usize,
    /// Rim point velocity (world) at the first switch.
    pub vel: [f64; 3],
}

/// Torque statistics of one joint over the run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TorqueStats {
    pub peak: f64,
    /// Time of the peak |tau|.
    pub peak_time: f64,
    pub rms: f64,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct WalkReport {
    pub events: Vec<FootEvent>,
    /// Clusters that return to the branch they left (a hop or a micro-bounce off the ground).
    pub bounces: Vec<FootEvent>,
    /// Path length of each foot's rim point along the ground while in contact, per cycle
    /// (`slip[c][leg]`), m.
    pub slip: Vec<[f64; 3]>,
    /// Per cycle, the least total slip of the three feet that the viscous tangential law
    /// allows for the horizontal ground force the walk needs, m: under F_i = -C v_i (C =
    /// diag(c1, c2), world axes, the same for every foot) the feet's slip speeds sum to
    /// sum |C^-1 F_i| >= |C^-1 sum F_i|, and sum F_i is the total mass times the centre of
    /// mass's horizontal acceleration, which the gait's body motion sets. Zero when c1 or c2 is 0.
    pub slip_bound: Vec<f64>,
    /// Largest |roll| and |pitch| over the run, rad.
    pub max_tilt: f64,
    /// Platform x at the end of each cycle minus at its start, m.
    pub progress: Vec<f64>,
    /// Platform yaw at the end of the run, rad.
    pub final_yaw: f64,
    /// `torque[leg][joint]`.
    pub torque: [[TorqueStats; 3]; 3],
    /// Right-hand sides, accepted and rejected steps.
    pub evaluations: u64,
    pub accepted: u64,
    pub rejected: u64,
    /// Lowest platform origin height over the run, m (a fall shows here).
    pub min_body_z: f64,
    /// Output samples (time, then the outputs in table order) for further checks.
    pub samples: Vec<Vec<f64>>,
}

/// Runs `params` from t = 0 to `stop` with outputs every `dt` and the contact trace on.
pub fn run(params: &Params, stop: f64, dt: f64) -> Result<WalkReport> {
    let mut sim = Simulation::new(params)?;
    sim.trace_contacts();
    let table = outputs::output_table();
    let col = |name: &str| table.iter().position(|o| o.name == name).expect("output exists") + 1;
    let n = (stop / dt).round() as usize;
    let mut samples = Vec::with_capacity(n + 1);
    let mut values = Vec::new();
    for k in 0..=n {
        sim.advance_to(if k == n { stop } else { k as f64 * dt })?;
        sim.outputs(crate::outputs::OutputSet::All, &mut values)?;
        let mut row = Vec::with_capacity(values.len() + 1);
        row.push(sim.time());
        // Every value is there with OutputSet::All (Simulation::outputs checks it).
        row.extend(values.iter().flatten());
        samples.push(row);
    }
    let stats = sim.integrator.stats();
    let switches = sim.contact_trace.take().map(|t| t.switches).unwrap_or_default();
    let (events, bounces) = cluster(&switches);

    let period = params.gait.cycle_period;
    let cycles = params.gait.cycles.max(1) as usize;
    let mut slip = vec![[0.0; 3]; cycles];
    let mut slip_bound = vec![0.0; cycles];
    let forces: [(usize, usize); 3] = std::array::from_fn(|i| {
        (col(&format!("leg[{}].contact.fx", i + 1)), col(&format!("leg[{}].contact.fy", i + 1)))
    });
    let (c1, c2) = (params.contact.c1, params.contact.c2);
    let net_slip_speed = |r: &[f64]| -> f64 {
        let (fx, fy) = forces.iter().fold((0.0, 0.0), |(x, y), &(cx, cy)| (x + r[cx], y + r[cy]));
        if c1 > 0.0 && c2 > 0.0 { (fx / c1).hypot(fy / c2) } else { 0.0 }
    };
    let mut progress = Vec::with_capacity(cycles);
    let (x, z, roll, pitch, yaw) = (col("body.x"), col("body.z"), col("body.roll"), col("body.pitch"), col("body.yaw"));
    // (contact.active, foot.x, foot.y) of each leg.
    let feet: [(usize, usize); 3] = std::array::from_fn(|i| {
        (col(&format!("leg[{}].contact.active", i + 1)), col(&format!("leg[{}].contact.slip", i + 1)))
    });
    let mut max_tilt: f64 = 0.0;
    let mut min_body_z = f64::INFINITY;
    for w in samples.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let c = ((a[0] / period) as usize).min(cycles - 1);
        for (i, &(active, slip_col)) in feet.iter().enumerate() {
            if a[active] > 0.5 && b[active] > 0.5 {
                // The rim's material point, not the contact point: a braked wheel that rolls
                // as its leg turns moves the contact point without sliding.
                slip[c][i] += 0.5 * (a[slip_col] + b[slip_col]) * (b[0] - a[0]);
            }
        }
        slip_bound[c] += 0.5 * (net_slip_speed(a) + net_slip_speed(b)) * (b[0] - a[0]);
    }
    for r in &samples {
        max_tilt = max_tilt.max(r[roll].abs()).max(r[pitch].abs());
        min_body_z = min_body_z.min(r[z]);
    }
    // The samples are k dt: the one nearest t is its index rounded.
    let at = |t: f64| samples[((t / dt).round() as usize).min(n)][x];
    for c in 0..cycles {
        progress.push(at(((c + 1) as f64 * period).min(stop)) - at(c as f64 * period));
    }
    let mut torque = [[TorqueStats::default(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let k = col(&format!("leg[{}].joint[{}].tau", i + 1, j + 1));
            let ts = &mut torque[i][j];
            let mut sq = 0.0;
            for r in &samples {
                if r[k].abs() > ts.peak {
                    ts.peak = r[k].abs();
                    ts.peak_time = r[0];
                }
                sq += r[k] * r[k];
            }
            ts.rms = (sq / samples.len() as f64).sqrt();
        }
    }
    let final_yaw = samples.last().expect("samples")[yaw];
    Ok(WalkReport {
        events,
        bounces,
        slip,
        slip_bound,
        max_tilt,
        progress,
        final_yaw,
        torque,
        evaluations: stats.evaluations,
        accepted: stats.accepted,
        rejected: stats.rejected,
        min_body_z,
        samples,
    })
}

/// The power balance from the outputs: kinetic + potential energy change minus the integrated
/// work of actuators and ground, at every output time, with the integral of |P| it is judged
/// against (trapezoids on the output grid).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EnergyBalance {
    pub times: Vec<f64>,
    /// ΔE − W at each time, J.
    pub errors: Vec<f64>,
    /// ∫ (|P_actuators| + |P_contact|) dt to the end, J.
    pub abs_work: f64,
}

/// Runs `params` from t = 0 to `stop` with outputs every `dt` and tracks the power balance.
pub fn energy_balance(params: &Params, stop: f64, dt: f64) -> Result<EnergyBalance> {
    let mut sim = Simulation::new(params)?;
    let (_, d0) = sim.evaluate()?;
    let mut b = BalanceTracker::new(&d0, dt);
    let n = (stop / dt).round() as usize;
    for k in 1..=n {
        sim.advance_to(if k == n { stop } else { k as f64 * dt })?;
        let (_, d) = sim.evaluate()?;
        b.record(&sim, &d);
    }
    Ok(b.finish())
}

/// The power balance of [`energy_balance`], fed by a loop that already evaluates the run at
/// each output (`Simulation::evaluate`, which has the bookkeeping), so that a tool measuring
/// something else along the same run need not run it a second time.
pub struct BalanceTracker {
    e0: f64,
    prev: f64,
    dt: f64,
    out: EnergyBalance,
}

impl BalanceTracker {
    /// From the evaluation at the run's start, with outputs every `dt`.
    pub fn new(d0: &crate::dynamics::DynamicsResult, dt: f64) -> Self {
        BalanceTracker { e0: Self::energy(d0), prev: Self::power(d0), dt, out: EnergyBalance::default() }
    }

    /// The output at the simulation's current time, `d` its evaluation there.
    pub fn record(&mut self, sim: &Simulation, d: &crate::dynamics::DynamicsResult) {
        let now = Self::power(d);
        self.out.abs_work += 0.5 * (self.prev + now) * self.dt;
        self.prev = now;
        self.out.times.push(sim.time());
        self.out.errors.push(Self::energy(d) - self.e0 - sim.state.work_actuators - sim.state.work_contact);
    }

    pub fn finish(self) -> EnergyBalance {
        self.out
    }

    fn energy(d: &crate::dynamics::DynamicsResult) -> f64 {
        let b = d.bookkeeping.expect("Simulation::evaluate has the bookkeeping");
        b.kinetic_energy + b.potential_energy
    }

    fn power(d: &crate::dynamics::DynamicsResult) -> f64 {
        d.power_actuators.abs() + d.power_contact.abs()
    }
}

fn on_ground(m: Branch) -> bool {
    m == Branch::Pressing
}

/// Groups each foot's switches into events: a cluster ends where the next switch is more than
/// [`EVENT_GAP`] later. A cluster that ends on the ground having started off it is a
/// touchdown, the reverse a liftoff; one that ends where it started is a bounce.
pub fn cluster(switches: &[ContactSwitch]) -> (Vec<FootEvent>, Vec<FootEvent>) {
    let (mut events, mut bounces) = (Vec::new(), Vec::new());
    for leg in 1..=3 {
        let s: Vec<&ContactSwitch> = switches.iter().filter(|s| s.leg == leg).collect();
        let mut k = 0;
        while k < s.len() {
            let mut e = k;
            while e + 1 < s.len() && s[e + 1].time - s[e].time <= EVENT_GAP {
                e += 1;
            }
            let (first, last) = (s[k], s[e]);
            let ev = FootEvent {
                leg,
                touchdown: on_ground(last.to),
                time: first.time,
                switches: e - k + 1,
                vel: [first.vel.x, first.vel.y, first.vel.z],
            };
            if on_ground(first.from) == on_ground(last.to) {
                bounces.push(ev);
            } else {
                events.push(ev);
            }
            k = e + 1;
        }
    }
    events.sort_by(|a, b| a.time.total_cmp(&b.time));
    bounces.sort_by(|a, b| a.time.total_cmp(&b.time));
    (events, bounces)
}

/// The plan's liftoff and touchdown times of every swing: (leg 1..3, liftoff, touchdown).
pub fn planned_swings(params: &Params) -> Vec<(usize, f64, f64)> {
    let g = &params.gait;
    let mut v = Vec::new();
    for c in 0..g.cycles {
        for k in 0..3 {
            let start = c as f64 * g.cycle_period + g.swing_start[k];
            v.push((g.leg_order[k], start, start + g.swing_duration));
        }
    }
    v
}

impl WalkReport {
    /// A human-readable table of the events, the bounces and the figures.
    pub fn describe(&self, params: &Params) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let plan = planned_swings(params);
        let _ = writeln!(s, "events (leg, kind, time, switches, rim velocity, plan):");
        for e in &self.events {
            let planned = plan
                .iter()
                .filter(|p| p.0 == e.leg)
                .map(|p| if e.touchdown { p.2 } else { p.1 })
                .min_by(|a, b| (a - e.time).abs().total_cmp(&(b - e.time).abs()));
            let _ = writeln!(
                s,
                "  leg {} {:9} t {:.4} s  switches {:3}  v ({:+.4}, {:+.4}, {:+.4}) m/s  plan {}",
                e.leg,
                if e.touchdown { "touchdown" } else { "liftoff" },
                e.time,
                e.switches,
                e.vel[0],
                e.vel[1],
                e.vel[2],
                planned.map(|p| format!("{p:.3} s ({:+.1} ms)", (e.time - p) * 1e3)).unwrap_or_default()
            );
        }
        for b in &self.bounces {
            let _ = writeln!(s, "  BOUNCE leg {} at {:.4} s ({} switches)", b.leg, b.time, b.switches);
        }
        let _ = writeln!(
            s,
            "slip per cycle (mm): {:?}",
            self.slip.iter().map(|c| c.map(|x| (x * 1e4).round() / 10.0)).collect::<Vec<_>>()
        );
        let _ = writeln!(
            s,
            "least total slip the viscous law allows for the walk's horizontal force, per cycle (mm): {:?}",
            self.slip_bound.iter().map(|x| (x * 1e4).round() / 10.0).collect::<Vec<_>>()
        );
        let _ = writeln!(
            s,
            "progress per cycle (mm): {:?}",
            self.progress.iter().map(|x| (x * 1e4).round() / 10.0).collect::<Vec<_>>()
        );
        let _ = writeln!(
            s,
            "max tilt {:.3} deg, final yaw {:.3} deg, min body z {:.4} m",
            self.max_tilt.to_degrees(),
            self.final_yaw.to_degrees(),
            self.min_body_z
        );
        for i in 0..3 {
            let t = &self.torque[i];
            let _ = writeln!(
                s,
                "  leg {} torque peak/rms (N m): {}",
                i + 1,
                t.iter()
                    .map(|x| format!("{:.2}@{:.3}/{:.2}", x.peak, x.peak_time, x.rms))
                    .collect::<Vec<_>>()
                    .join("  ")
            );
        }
        let _ = writeln!(
            s,
            "right-hand sides {}, steps {} accepted, {} rejected",
            self.evaluations, self.accepted, self.rejected
        );
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn sw(time: f64, leg: usize, from: Branch, to: Branch) -> ContactSwitch {
        ContactSwitch { time, leg, from, to, point: Vector3::zeros(), vel: Vector3::zeros() }
    }

    /// A clean liftoff (pressing -> clamped -> free), a touchdown, a hop (free -> pressing ->
    /// free within the gap) and a micro-bounce train on another leg are told apart.
    #[test]
    fn switches_cluster_into_liftoffs_touchdowns_and_bounces() {
        use Branch::*;
        let s = [
            sw(0.800, 2, Pressing, Clamped),
            sw(0.802, 2, Clamped, Free),
            sw(1.000, 2, Free, Pressing),
            sw(1.500, 2, Pressing, Free),
            sw(1.510, 2, Free, Pressing),
            sw(2.000, 1, Pressing, Free),
            sw(2.001, 1, Free, Pressing),
            sw(2.002, 1, Pressing, Free),
        ];
        let (events, bounces) = cluster(&s);
        let kinds: Vec<(usize, bool, usize)> = events.iter().map(|e| (e.leg, e.touchdown, e.switches)).collect();
        assert_eq!(kinds, vec![(2, false, 2), (2, true, 1), (1, false, 3)]);
        assert_eq!(bounces.len(), 1);
        assert_eq!((bounces[0].leg, bounces[0].switches), (2, 2));
        assert!((bounces[0].time - 1.5).abs() < 1e-12);
    }
}
