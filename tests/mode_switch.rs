//! Switching between driving and walking at communication points (issue 32, item 5), checked
//! against what the walk and the drive do on their own: a drive -> walk -> drive run stays up
//! (tilt within 1.5 degrees), its walk is a clean walk (one liftoff and one touchdown per swing
//! at the planned times, soft touchdowns, no bounce), its stop is smooth (no force jump beyond
//! the walk's own landing jump), the joint motion is continuous across every boundary, the
//! power balance holds, and the drive after the walk is the drive plan again.

use triwheel::Simulation;
use triwheel::input_stage::InputStage;
use triwheel::outputs::output_table;
use triwheel::params::{Mode, Params};
use triwheel::walk_metrics::{cluster, planned_swings};

fn col(name: &str) -> usize {
    output_table().iter().position(|o| o.name == name).unwrap_or_else(|| panic!("no output {name}"))
}

/// One output point: time, the outputs, the stage's kind, ΔE − W and ∫|P| so far.
struct Point {
    t: f64,
    v: Vec<f64>,
    stage: &'static str,
    defect: f64,
    abs_work: f64,
}

fn stage(sim: &Simulation) -> &'static str {
    match sim.input {
        InputStage::Drive(_) => "drive",
        InputStage::Turn(_) => "turn",
        InputStage::Gait(_) => "walk",
        _ => "other",
    }
}

/// Drives 2 s, is asked to walk at 2 s and to drive again at 6 s (during the turn: honoured
/// after the walk), to 28 s, with outputs every millisecond.
fn drive_walk_drive() -> (Params, Simulation, Vec<Point>) {
    let p = Params { mode: Mode::Drive, ..Default::default() };
    let mut sim = Simulation::new(&p).unwrap();
    sim.trace_contacts();
    let energy = |sim: &Simulation| {
        let (_, d) = sim.evaluate().unwrap();
        let b = d.bookkeeping.unwrap();
        (b.kinetic_energy + b.potential_energy, d.power_actuators.abs() + d.power_contact.abs())
    };
    let (e0, mut p_prev) = energy(&sim);
    let (dt, n) = (1e-3, 28_000);
    let mut points = Vec::with_capacity(n + 1);
    let mut abs_work = 0.0;
    for k in 0..=n {
        let t = k as f64 * dt;
        if k > 0 {
            sim.advance_to(t).unwrap_or_else(|e| panic!("at {t}: {e}"));
        }
        let (e, p_now) = energy(&sim);
        if k > 0 {
            abs_work += 0.5 * (p_prev + p_now) * dt;
        }
        p_prev = p_now;
        let mut v = Vec::new();
        sim.outputs(triwheel::simulation::OutputSet::All, &mut v).unwrap();
        let defect = e - e0 - sim.state.work_actuators - sim.state.work_contact;
        points.push(Point { t, v: v.into_iter().map(Option::unwrap).collect(), stage: stage(&sim), defect, abs_work });
        if k == 2000 {
            sim.request_mode(Mode::Walk).unwrap();
        }
        if k == 6000 {
            sim.request_mode(Mode::Drive).unwrap();
        }
    }
    (p, sim, points)
}

#[test]
fn a_drive_walks_and_drives_on() {
    let (p, sim, pts) = drive_walk_drive();
    // The stages in their order, each once.
    let mut order: Vec<(&str, f64)> = Vec::new();
    for q in &pts {
        if order.last().map(|o| o.0) != Some(q.stage) {
            order.push((q.stage, q.t));
        }
    }
    eprintln!("stages {order:?}");
    let names: Vec<&str> = order.iter().map(|o| o.0).collect();
    assert_eq!(names, ["drive", "turn", "walk", "turn", "drive"]);
    let (turn1, walk, turn2, drive2) = (order[1].1, order[2].1, order[3].1, order[4].1);
    // The stop takes driving.stop_time from the request.
    assert!((turn1 - 2.0 - p.driving.stop_time).abs() < 1.5e-3, "turn 1 at {turn1}");

    // Up all the way: tilt within 1.5 degrees, the platform never lower than 5 mm under its start.
    let (roll, pitch, z) = (col("body.roll"), col("body.pitch"), col("body.z"));
    let tilt = pts.iter().map(|q| q.v[roll].abs().max(q.v[pitch].abs())).fold(0.0, f64::max);
    let z_min = pts.iter().map(|q| q.v[z]).fold(f64::INFINITY, f64::min);
    eprintln!("tilt {:.3} deg, lowest z {z_min:.4} (start {:.4})", tilt.to_degrees(), pts[0].v[z]);
    assert!(tilt < 1.5f64.to_radians());
    assert!(z_min > pts[0].v[z] - 5e-3);

    // The walk is clean: one liftoff and one touchdown per planned swing, at the planned times
    // (shifted to the walk's start), touchdowns under 0.05 m/s, no bounce.
    let trace = sim.contact_trace.as_ref().unwrap();
    let (events, bounces) = cluster(&trace.switches);
    assert!(bounces.is_empty(), "bounces {bounces:?}");
    let swings = planned_swings(&p);
    assert_eq!(events.len(), 2 * swings.len(), "events {events:?}");
    for (leg, up, down) in swings {
        let near = |td: bool, at: f64| {
            events.iter().filter(|e| e.leg == leg && e.touchdown == td && (e.time - at).abs() < 0.06).count()
        };
        assert_eq!(near(false, walk + up), 1, "leg {leg} liftoff near {}", walk + up);
        assert_eq!(near(true, walk + down), 1, "leg {leg} touchdown near {}", walk + down);
    }
    for e in events.iter().filter(|e| e.touchdown) {
        assert!(e.vel[2].abs() <= 0.05, "touchdown of leg {} at {:.3} s at {:.3} m/s", e.leg, e.time, e.vel[2]);
    }

    // The stop and the turns are smooth: the largest change of a normal force between two
    // output points is within the walk's own (a landing).
    let fz: Vec<usize> = (1..=3).map(|i| col(&format!("leg[{i}].contact.fz"))).collect();
    let jump = |from: f64, to: f64| {
        pts.windows(2)
            .filter(|w| w[0].t >= from && w[1].t <= to)
            .map(|w| fz.iter().map(|&c| (w[1].v[c] - w[0].v[c]).abs()).fold(0.0, f64::max))
            .fold(0.0, f64::max)
    };
    let (j_stop, j_walk, j_turns) = (jump(1.9, walk), jump(walk, turn2), jump(turn2, drive2 + 0.5));
    eprintln!(
        "largest fz step per ms: stop and turn {j_stop:.4} N, walk {j_walk:.4} N, turn and restart {j_turns:.4} N"
    );
    assert!(j_stop < j_walk && j_turns < j_walk);

    // The joint motion is C2 across every boundary: the change of any joint's acceleration
    // (the wheels' included) over the millisecond that crosses it is no more than twice the
    // change over the millisecond before or after it (a jump would stand out of the smooth
    // plans' own slopes).
    let mut qdd: Vec<usize> =
        (1..=3).flat_map(|i| (1..=3).map(move |j| col(&format!("leg[{i}].joint[{j}].qdd")))).collect();
    qdd.extend((1..=3).map(|i| col(&format!("leg[{i}].wheel.qdd"))));
    let change = |k: usize| qdd.iter().map(|&c| (pts[k + 1].v[c] - pts[k].v[c]).abs()).fold(0.0, f64::max);
    for (name, t) in [("stop", 2.0), ("turn", turn1), ("walk", walk), ("turn", turn2), ("drive", drive2)] {
        let k = pts.iter().position(|q| q.t >= t - 1e-9).unwrap() - 1;
        let (across, next) = (change(k), change(k + 1).max(change(k - 1)));
        eprintln!("qdd change across the {name} boundary ({t:.3} s): {across:.3e}, beside it {next:.3e} rad/s2");
        assert!(
            across <= 2.0 * next + 1e-6,
            "a step of {across} rad/s2 in a joint acceleration at the {name} boundary ({t} s)"
        );
    }

    // The power balance over the whole run.
    let last = pts.last().unwrap();
    let worst = pts.iter().map(|q| q.defect.abs()).fold(0.0, f64::max);
    eprintln!("power balance {:.3e} of the integral of |P| ({:.3} J)", worst / last.abs_work, last.abs_work);
    assert!(worst <= 1e-6 * last.abs_work);

    // Driving again: at the plan's speed, in the mode, along the heading it stood at.
    let (speed, yaw) = (col("body.speed"), col("body.yaw"));
    assert_eq!(sim.mode(), Mode::Drive);
    assert!((last.v[speed] - p.driving.speed).abs() < 1e-3, "speed {}", last.v[speed]);
    let at_restart = pts.iter().find(|q| q.t >= drive2).unwrap();
    assert!((last.v[yaw] - at_restart.v[yaw]).abs() < 0.1f64.to_radians());
}
