//! The joints' drives (issue 35 item 1, docs/drives.md), checked against values the test
//! computes itself from the joints' torque, speed and acceleration columns:
//! - a peak limit below the default cycle's peak |tau| flags exactly the joints whose |tau|
//!   exceeds it, from the time it first does, on a fine independent trace;
//! - the flag is latched over the integrator's accepted steps: with outputs far apart it is set
//!   although no output point is over the limit, on the dense path and on the stepping path;
//! - the motor torque and speed follow the gear, efficiency and rotor law, and the RMS margin an
//!   independent trapezoid RMS of that torque over the window;
//! - a drive changes no other output, and the default outputs are the joint's own, bit for bit;
//! - the log survives a saved and restored run (the FMU state) bit for bit.

use triwheel::byte_codec::Reader;
use triwheel::outputs::output_table;
use triwheel::simulation::OutputSet;
use triwheel::{Params, Simulation};

/// The default cycle's length (gait.cycle_period × gait.cycles).
fn stop(p: &Params) -> f64 {
    p.gait.cycle_period * p.gait.cycles.max(1) as f64
}

struct Trace {
    names: Vec<String>,
    time: Vec<f64>,
    rows: Vec<Vec<f64>>,
}

impl Trace {
    fn col(&self, name: &str) -> Vec<f64> {
        let k = self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no output {name}"));
        self.rows.iter().map(|r| r[k]).collect()
    }
}

/// Every output at 0, dt, 2 dt, ... up to the cycle's end.
fn run(p: &Params, dt: f64) -> Trace {
    let mut sim = Simulation::new(p).unwrap();
    let names = output_table().into_iter().map(|o| o.name).collect();
    let n = (stop(p) / dt + 1e-9).floor() as usize;
    let (mut time, mut rows) = (Vec::new(), Vec::new());
    let mut out = Vec::new();
    for k in 0..=n {
        let t = k as f64 * dt;
        sim.advance_to(t).unwrap();
        sim.outputs(OutputSet::All, &mut out).unwrap();
        time.push(t);
        rows.push(out.iter().map(|v| v.unwrap()).collect());
    }
    Trace { names, time, rows }
}

fn joint(i: usize, j: usize, what: &str) -> String {
    format!("leg[{i}].joint[{j}].{what}")
}

/// A peak limit on joint 2 between the legs' peaks: 5 N m against the default cycle's
/// 4.75 (rear), 5.58 (left) and 5.33 (right) N m at the middle joints.
const LIMIT: f64 = 5.0;

#[test]
fn a_peak_limit_flags_exactly_the_joints_and_times_over_it() {
    let mut p = Params::default();
    p.drive[1].peak_torque = LIMIT;
    let fine = run(&p, 5e-5);
    let coarse = run(&p, 1e-2);
    let mut flagged = Vec::new();
    for i in 1..=3 {
        for j in 1..=3 {
            let tau = fine.col(&joint(i, j, "tau"));
            // Independently: the first fine sample over the limit (joint 2 only has one).
            let first = if j == 2 { tau.iter().position(|x| x.abs() > LIMIT).map(|k| fine.time[k]) } else { None };
            let over = coarse.col(&joint(i, j, "motor.over_limit"));
            let margin = coarse.col(&joint(i, j, "motor.margin_peak"));
            let coarse_tau = coarse.col(&joint(i, j, "tau"));
            for (k, &t) in coarse.time.iter().enumerate() {
                let expected = first.is_some_and(|t0| t0 <= t);
                // Within one fine sample of the first crossing an accepted step may see it first.
                if first.is_some_and(|t0| (t - t0).abs() <= 5e-5) {
                    continue;
                }
                assert_eq!(over[k] == 1.0, expected, "leg {i} joint {j} at t = {t}: first over at {first:?}");
                let want = if j == 2 { LIMIT - coarse_tau[k].abs() } else { 0.0 };
                assert!((margin[k] - want).abs() <= 1e-12, "leg {i} joint {j} t = {t}: margin {} vs {want}", margin[k]);
            }
            if first.is_some() {
                flagged.push((i, j));
            }
        }
    }
    assert_eq!(flagged, vec![(2, 2), (3, 2)], "the default cycle's peaks moved: choose LIMIT again");
}

/// The flag of a joint whose only excursion over the limit falls between two output points.
fn latched_between_outputs(mut p: Params, dt: f64) {
    let fine = run(&p, 5e-4);
    let peak = fine.col(&joint(2, 2, "tau")).iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    // Just below the peak: over it only for a moment.
    p.drive[1].peak_torque = 0.99 * peak;
    let coarse = run(&p, dt);
    let margin = coarse.col(&joint(2, 2, "motor.margin_peak"));
    let over = coarse.col(&joint(2, 2, "motor.over_limit"));
    assert!(margin.iter().all(|&m| m > 0.0), "an output point is over the limit: take another dt");
    assert_eq!(over.last(), Some(&1.0), "the latch missed the peak between output points (peak {peak})");
    // Latched: once set, it stays.
    let first = over.iter().position(|&x| x == 1.0).unwrap();
    assert!(over[first..].iter().all(|&x| x == 1.0));
    // And not before the fine trace is over the limit.
    let fine_first = fine.col(&joint(2, 2, "tau")).iter().position(|x| x.abs() > 0.99 * peak).unwrap();
    assert!(coarse.time[first] >= fine.time[fine_first] - 5e-4, "flagged at {} before the peak", coarse.time[first]);
}

#[test]
fn the_latch_catches_a_peak_between_output_points_on_the_dense_path() {
    latched_between_outputs(Params::default(), 0.23);
}

#[test]
fn the_latch_catches_a_peak_between_output_points_on_the_stepping_path() {
    let mut p = Params::default();
    p.solver.dense_output = false;
    latched_between_outputs(p, 0.23);
}

#[test]
fn the_latch_catches_a_peak_between_output_points_with_fixed_step_rk4() {
    let mut p = Params::default();
    p.solver.method = triwheel::params::Method::Rk4;
    latched_between_outputs(p, 0.23);
}

#[test]
fn motor_torque_speed_and_rms_follow_the_law_and_an_independent_rms() {
    let mut p = Params::default();
    let (n, eta, jr, w, rms_limit) = (12.0, 0.85, 3e-5, 0.5, 1.0);
    for d in &mut p.drive {
        d.gear_ratio = n;
        d.efficiency = eta;
        d.rotor_inertia = jr;
        d.rms_torque = rms_limit;
        d.rms_window = w;
    }
    let dt = 1e-4;
    let tr = run(&p, dt);
    let mut worst = 0.0_f64;
    for i in 1..=3 {
        for j in 1..=3 {
            let (tau, qd, qdd) = (tr.col(&joint(i, j, "tau")), tr.col(&joint(i, j, "qd")), tr.col(&joint(i, j, "qdd")));
            let tau_m: Vec<f64> = (0..tau.len())
                .map(|k| {
                    let g = if tau[k] * qd[k] >= 0.0 { tau[k] / (n * eta) } else { tau[k] * eta / n };
                    g + jr * n * qdd[k]
                })
                .collect();
            let (out_tau, out_speed) = (tr.col(&joint(i, j, "motor.tau")), tr.col(&joint(i, j, "motor.speed")));
            let margin = tr.col(&joint(i, j, "motor.margin_rms"));
            for k in 0..tau.len() {
                assert!((out_tau[k] - tau_m[k]).abs() <= 1e-12 * tau_m[k].abs().max(1.0), "motor.tau {i} {j} {k}");
                assert!((out_speed[k] - n * qd[k]).abs() <= 1e-12 * (n * qd[k]).abs().max(1.0));
            }
            // The RMS over [t - w, t] (from 0 before a window has passed), trapezoid on the 0.1 ms
            // output grid (the accepted steps are 1.2 ms on average), every 0.1 s.
            for k in (1000..tau.len()).step_by(1000) {
                let k0 = k.saturating_sub((w / dt).round() as usize);
                let integral: f64 = (k0..k).map(|m| 0.5 * dt * (tau_m[m].powi(2) + tau_m[m + 1].powi(2))).sum();
                let rms = (integral / (tr.time[k] - tr.time[k0])).sqrt();
                let got = rms_limit - margin[k];
                let rel = (got - rms).abs() / rms;
                worst = worst.max(rel);
                assert!(rel < 5e-3, "RMS leg {i} joint {j} at t = {}: {got} vs independent {rms}", tr.time[k]);
            }
        }
    }
    eprintln!("largest relative difference of the RMS to the independent one: {worst:e}");
    // The RMS limit of 1 N m on the motor side is over the default cycle's: every joint whose
    // RMS stays below it is not flagged, and the flag is consistent with the margins.
    for i in 1..=3 {
        for j in 1..=3 {
            let (margin, over) = (tr.col(&joint(i, j, "motor.margin_rms")), tr.col(&joint(i, j, "motor.over_limit")));
            let first_neg = margin.iter().position(|&m| m < 0.0);
            let first_over = over.iter().position(|&x| x == 1.0);
            if let Some(k) = first_neg {
                assert!(
                    first_over.is_some_and(|f| f <= k),
                    "leg {i} joint {j}: margin negative at {k}, flag {first_over:?}"
                );
            }
        }
    }
}

#[test]
fn drives_change_no_other_output_and_the_default_is_the_joint_bit_for_bit() {
    let base = run(&Params::default(), 1e-2);
    for i in 1..=3 {
        for j in 1..=3 {
            for (a, b) in [("motor.tau", "tau"), ("motor.speed", "qd")] {
                let (x, y) = (base.col(&joint(i, j, a)), base.col(&joint(i, j, b)));
                assert!(
                    x.iter().zip(&y).all(|(x, y)| x.to_bits() == y.to_bits()),
                    "{a} is not {b} at leg {i} joint {j}"
                );
            }
            for m in ["margin_peak", "margin_rms", "margin_speed", "margin_line", "over_limit"] {
                assert!(
                    base.col(&joint(i, j, &format!("motor.{m}"))).iter().all(|&x| x == 0.0),
                    "{m} at leg {i} joint {j}"
                );
            }
        }
    }
    let mut p = Params::default();
    for d in &mut p.drive {
        *d = triwheel::params::DriveParams {
            gear_ratio: 30.0,
            efficiency: 0.7,
            rotor_inertia: 1e-5,
            peak_torque: 0.1,
            rms_torque: 0.05,
            rms_window: 0.3,
            max_speed: 200.0,
            stall_torque: 0.2,
            no_load_speed: 400.0,
        };
    }
    let driven = run(&p, 1e-2);
    for (k, name) in base.names.iter().enumerate() {
        if name.contains(".motor.") {
            continue;
        }
        for (r, (a, b)) in base.rows.iter().zip(&driven.rows).enumerate() {
            assert_eq!(a[k].to_bits(), b[k].to_bits(), "{name} changed with drives at t = {}", base.time[r]);
        }
    }
}

#[test]
fn the_log_survives_a_saved_and_restored_run_bit_for_bit() {
    let mut p = Params::default();
    p.drive[1].peak_torque = LIMIT;
    p.drive[2].rms_torque = 1.0;
    p.drive[2].rms_window = 0.4;
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(2.0).unwrap();
    let mut bytes = Vec::new();
    sim.write_saved(&mut bytes);
    let mut copy = Simulation::for_saved_run(&p, 0.0).unwrap();
    copy.read_saved(&mut Reader::new(&bytes)).unwrap();
    assert_eq!(copy.drives, sim.drives);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for t in [2.0, 2.5, 3.3, stop(&p)] {
        sim.advance_to(t).unwrap();
        copy.advance_to(t).unwrap();
        sim.outputs(OutputSet::All, &mut a).unwrap();
        copy.outputs(OutputSet::All, &mut b).unwrap();
        assert_eq!(a, b, "at t = {t}");
    }
    // A saved log refused by parameters that keep no RMS window.
    let mut other = p;
    other.drive[2].rms_torque = 0.0;
    let mut wrong = Simulation::for_saved_run(&other, 0.0).unwrap();
    assert!(wrong.read_saved(&mut Reader::new(&bytes)).is_err());
}

#[test]
fn bad_drive_values_are_refused_naming_the_parameter() {
    type Case = (&'static str, fn(&mut Params));
    let cases: [Case; 6] = [
        ("drive.j1.efficiency", |p| p.drive[0].efficiency = 0.0),
        ("drive.j2.efficiency", |p| p.drive[1].efficiency = 1.2),
        ("drive.j3.gear_ratio", |p| p.drive[2].gear_ratio = -5.0),
        ("drive.j1.rotor_inertia", |p| p.drive[0].rotor_inertia = -1e-6),
        ("drive.j2.rms_window", |p| {
            p.drive[1].rms_torque = 1.0;
            p.drive[1].rms_window = 0.0
        }),
        ("drive.j3.no_load_speed", |p| p.drive[2].stall_torque = 1.0),
    ];
    for (name, set) in cases {
        let mut p = Params::default();
        set(&mut p);
        let e = p.validate().expect_err(name).to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
}

/// The CLI: `--set` takes the drive parameters and the CSV carries the motor columns, with the
/// same flags as the library's run; a bad efficiency exits 2 naming the parameter.
#[test]
fn the_cli_sets_drives_and_writes_the_motor_columns() {
    let dir = std::env::temp_dir().join(format!("triwheel-drives-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let st = std::process::Command::new(env!("CARGO_BIN_EXE_triwheel"))
        .args(["simulate", "--set", &format!("drive.j2.peak_torque={LIMIT}"), "--dt", "0.1", "--out"])
        .arg(&csv)
        .status()
        .unwrap();
    assert!(st.success());
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    for i in 1..=3 {
        for j in 1..=3 {
            let k = header.iter().position(|h| *h == joint(i, j, "motor.over_limit")).unwrap();
            let want = if (i, j) == (2, 2) || (i, j) == (3, 2) { 1.0 } else { 0.0 };
            assert_eq!(last[k], want, "CLI flag of leg {i} joint {j}");
        }
    }
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_triwheel"))
        .args(["simulate", "--set", "drive.j1.efficiency=0", "--out"])
        .arg(dir.join("bad.csv"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("drive.j1.efficiency"));
    std::fs::remove_dir_all(&dir).ok();
}

/// A crafted log (a latch without limits, samples out of order) is refused, not turned into
/// NaN outputs.
#[test]
fn a_crafted_drive_log_is_refused() {
    let mut p = Params::default();
    p.drive[0].rms_torque = 100.0; // never reached: no latch, so the log's layout is known
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(0.5).unwrap();
    let mut bytes = Vec::new();
    sim.write_saved(&mut bytes);
    // The log is last but the travel log: 12 latch flags (0, no time), the sample count, then 25
    // numbers a sample (the time, then the twelve joints' squared torques and their integrals).
    let mut log = Vec::new();
    sim.drives.write(&mut log);
    let travel_len = |s: &Simulation| {
        let mut t = Vec::new();
        s.travel.write(&mut t);
        t.len()
    };
    let at = bytes.len() - log.len() - travel_len(&sim);
    assert!(log[..12].iter().all(|&f| f == 0));
    let count = u64::from_le_bytes(log[12..20].try_into().unwrap()) as usize;
    assert_eq!(log.len(), 20 + 25 * 8 * count);
    assert!(count > 2);
    // The second sample's time set to the first's: out of order.
    let mut bad = bytes.clone();
    let (t0, t1) = (at + 20, at + 20 + 25 * 8);
    let first: [u8; 8] = bad[t0..t0 + 8].try_into().unwrap();
    bad[t1..t1 + 8].copy_from_slice(&first);
    let mut copy = Simulation::for_saved_run(&p, 0.0).unwrap();
    let e = copy.read_saved(&mut Reader::new(&bad)).unwrap_err();
    assert!(e.contains("RMS window"), "{e}");
    // A latch in a run without limits.
    let mut none = Simulation::new(&Params::default()).unwrap();
    none.advance_to(0.1).unwrap();
    let mut bytes = Vec::new();
    none.write_saved(&mut bytes);
    let at = bytes.len() - (12 + 8) - travel_len(&none);
    bytes[at] = 1;
    bytes.splice(at + 1..at + 1, 0.05f64.to_le_bytes());
    let mut copy = Simulation::for_saved_run(&Params::default(), 0.0).unwrap();
    let e = copy.read_saved(&mut Reader::new(&bytes)).unwrap_err();
    assert!(e.contains("latch"), "{e}");
    // The untouched bytes are read.
    let mut ok = Vec::new();
    none.write_saved(&mut ok);
    assert!(Simulation::for_saved_run(&Params::default(), 0.0).unwrap().read_saved(&mut Reader::new(&ok)).is_ok());
}

/// The wheels' drives (`drive.j4`, joint 4) follow the same law on the wheel's torque, rate and
/// acceleration columns (here spun up on the ground while the robot walks, so τ4 carries the
/// rim's force and the spin's inertia), and a peak limit between the wheels' peaks flags
/// exactly the wheels whose motor torque exceeds it, no earlier than an output first shows it
/// over. The leg joints' drives stay off and unflagged.
#[test]
fn the_wheels_drives_follow_the_law_and_flag_exactly_the_wheels_over_a_limit() {
    use triwheel::wheel_plan::WheelPlan;
    let mut p = Params::default();
    let (n, eta, jr) = (20.0, 0.9, 2e-6);
    p.drive[3].gear_ratio = n;
    p.drive[3].efficiency = eta;
    p.drive[3].rotor_inertia = jr;
    let (dt, steps) = (1e-3, 1500);
    let trace = |p: &Params| {
        let mut sim = Simulation::new(p).unwrap();
        sim.set_wheel_plan(WheelPlan::SpinUp { rate: [1.0, -0.6, 0.8], start: 0.2, rise: 0.5 });
        let names: Vec<String> = output_table().into_iter().map(|o| o.name).collect();
        let mut rows = Vec::new();
        let mut out = Vec::new();
        for k in 0..=steps {
            sim.advance_to(k as f64 * dt).unwrap();
            sim.outputs(OutputSet::All, &mut out).unwrap();
            rows.push(out.iter().map(|v| v.unwrap()).collect::<Vec<f64>>());
        }
        Trace { names, time: (0..=steps).map(|k| k as f64 * dt).collect(), rows }
    };
    let tr = trace(&p);
    let wheel = |i: usize, what: &str| tr.col(&format!("leg[{i}].wheel.{what}"));
    let mut peaks = [0.0_f64; 3];
    for i in 1..=3 {
        let (tau, qd, qdd) = (wheel(i, "tau"), wheel(i, "qd"), wheel(i, "qdd"));
        let (out_tau, out_speed) = (wheel(i, "motor.tau"), wheel(i, "motor.speed"));
        assert!(qd.iter().any(|w| w.abs() > 0.5) && tau.iter().any(|t| t.abs() > 1e-3), "wheel {i} does not work");
        for k in 0..tau.len() {
            let g = if tau[k] * qd[k] >= 0.0 { tau[k] / (n * eta) } else { tau[k] * eta / n };
            let want = g + jr * n * qdd[k];
            assert!(
                (out_tau[k] - want).abs() <= 1e-12 * want.abs().max(1.0),
                "wheel {i} at {}: {} vs {want}",
                tr.time[k],
                out_tau[k]
            );
            assert!((out_speed[k] - n * qd[k]).abs() <= 1e-12 * (n * qd[k]).abs().max(1.0));
            peaks[i - 1] = peaks[i - 1].max(want.abs());
        }
    }
    // A limit between the smallest and the largest wheel peak.
    let mut sorted = peaks;
    sorted.sort_by(f64::total_cmp);
    let limit = 0.5 * (sorted[0] + sorted[2]);
    let mut q = p;
    q.drive[3].peak_torque = limit;
    let tr2 = trace(&q);
    for i in 1..=3 {
        let (m, over) =
            (tr2.col(&format!("leg[{i}].wheel.motor.tau")), tr2.col(&format!("leg[{i}].wheel.motor.over_limit")));
        let first_over_output = m.iter().position(|t| t.abs() > limit);
        let first_flag = over.iter().position(|&x| x == 1.0);
        assert_eq!(first_over_output.is_some(), peaks[i - 1] > limit, "wheel {i}: peak {} limit {limit}", peaks[i - 1]);
        match (first_over_output, first_flag) {
            (Some(k), Some(f)) => assert!(f <= k, "wheel {i}: over at output {k}, flagged only at {f}"),
            (None, None) => {}
            other => panic!("wheel {i}: over at / flagged at {other:?} (peak {}, limit {limit})", peaks[i - 1]),
        }
        if let Some(f) = first_flag {
            assert!(over[f..].iter().all(|&x| x == 1.0), "wheel {i}: the flag dropped after {f}");
        }
        for j in 1..=3 {
            assert!(tr2.col(&joint(i, j, "motor.over_limit")).iter().all(|&x| x == 0.0), "leg {i} joint {j} flagged");
        }
    }
    assert!(peaks.iter().any(|&x| x > limit) && peaks.iter().any(|&x| x < limit));
}
