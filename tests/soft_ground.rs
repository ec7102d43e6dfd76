//! Issue 33 item 5, soft ground: the walk adapts to the ground's sinkage (the plan puts each
//! foot where the ground's law has it under the load it asks of it) and passes the clean-walk
//! checks of `walk_metrics.rs` on ground down to k = 3e3 N/m at critical damping; the platform
//! stays `gait.body_height` above the undeformed surface; the sinkage on three and on two feet
//! against the static closed form. About 0.5 s: `cargo test --release --test soft_ground`.

use triwheel::{Params, walk_metrics};

/// The default robot on ground of stiffness k at critical damping for a third of its mass,
/// c1 = c2 = 2 sqrt(1.7 k) (as the `walk_report` example).
fn on_ground(k: f64) -> Params {
    let mut p = Params::default();
    let c = 2.0 * (1.7 * k).sqrt();
    (p.contact.k, p.contact.c1, p.contact.c2) = (k, c, c);
    p
}

/// The robot's weight summed from its parts (not through the crate's helpers), N.
fn weight(p: &Params) -> f64 {
    let mut m = p.platform.mass;
    for leg in &p.leg {
        for link in &leg.link {
            m += link.body.mass;
        }
    }
    m * p.gravity
}

/// A little past the cycle: the rear touchdown is planned at its end and comes late on soft
/// ground.
fn walk(p: &Params) -> walk_metrics::WalkReport {
    walk_metrics::run(p, p.gait.cycle_period + 0.15, 1e-3).unwrap()
}

fn column(name: &str) -> usize {
    triwheel::outputs::output_table().iter().position(|o| o.name == name).unwrap() + 1
}

/// The clean-walk checks of `walk_metrics.rs`: no hop or micro-bounce, one liftoff and one
/// touchdown per swing in that order, every touchdown at most 0.05 m/s downward, the tilt
/// within `max_tilt_deg`, and the platform within 0.5 mm of `gait.body_height` above the
/// undeformed surface throughout (before the adaptation it stood in the sinkage: 1.7 mm low at
/// k = 1e4 N/m).
fn check_clean_walk(k: f64, max_tilt_deg: f64) {
    let p = on_ground(k);
    let r = walk(&p);
    let report = r.describe(&p);
    assert!(r.bounces.is_empty(), "k = {k}: hops or micro-bounces\n{report}");
    for (leg, _, _) in walk_metrics::planned_swings(&p) {
        let mine: Vec<_> = r.events.iter().filter(|e| e.leg == leg).collect();
        assert_eq!(mine.len(), 2, "k = {k}, leg {leg}: one liftoff and one touchdown\n{report}");
        assert!(!mine[0].touchdown && mine[1].touchdown, "k = {k}, leg {leg}\n{report}");
        assert!(-mine[1].vel[2] <= 0.05, "k = {k}, leg {leg}: touchdown speed\n{report}");
    }
    assert!(r.max_tilt.to_degrees() <= max_tilt_deg, "k = {k}: tilt\n{report}");
    let z = column("body.z");
    let height = p.contact.ground_height + p.gait.body_height;
    let worst = r.samples.iter().map(|s| (s[z] - height).abs()).fold(0.0, f64::max);
    assert!(worst <= 5e-4, "k = {k}: body {worst} m off its height above the undeformed surface\n{report}");
}

/// k = 1e4 N/m (1.7 mm of sinkage on three feet): tilt within 1.5 deg.
#[test]
fn the_walk_is_clean_on_ground_of_1e4() {
    check_clean_walk(1e4, 1.5);
}

/// k = 3e3 N/m (5.6 mm on three feet, 8.3 mm on two): tilt within 3 deg. Before the adaptation
/// it tilted 13 deg, hopped on two legs and landed at 0.8 m/s.
#[test]
fn the_walk_is_clean_on_ground_of_3e3() {
    check_clean_walk(3e3, 3.0);
}

/// k = 1e3 N/m (16.7 mm on three feet, 25 mm on two): the walk completes (it ran out of reach
/// at 1.28 s), every foot lands, the tilt stays within 3 deg and the platform at its height
/// above the undeformed surface to 1 mm. Not yet clean: the first swing's landing bounces
/// (the next test).
#[test]
fn the_walk_completes_on_ground_of_1e3() {
    let p = on_ground(1e3);
    let r = walk(&p);
    let report = r.describe(&p);
    for (leg, _, _) in walk_metrics::planned_swings(&p) {
        let mine: Vec<_> = r.events.iter().filter(|e| e.leg == leg).collect();
        assert_eq!(mine.len(), 2, "leg {leg}: one liftoff and one touchdown\n{report}");
    }
    assert!(r.max_tilt.to_degrees() <= 3.0, "tilt\n{report}");
    let z = column("body.z");
    let height = p.contact.ground_height + p.gait.body_height;
    assert!(r.samples.iter().all(|s| (s[z] - height).abs() <= 1e-3), "body height\n{report}");
}

/// The full goal at k = 1e3 N/m. Fails today: the first swing (leg 2) lifts with 5-8 N
/// still on its foot (the body's lead-in unloads it only in the last 10 ms), the soft stance
/// rocks, and the rim touches 10 ms early, leaves again and lands at 0.12 m/s.
#[test]
#[ignore = "issue 33 item 5: at k = 1e3 N/m the first landing still bounces"]
fn the_walk_is_clean_on_ground_of_1e3() {
    check_clean_walk(1e3, 3.0);
}

/// The sinkage against the static closed form. At rest on three feet (the settled start and
/// the end of the walk) the three loads carry the weight, so the feet's mean penetration is
/// m g / (3 k) (to the settling's tolerance at the start; 2 % at the end, where the body has
/// come to rest a few hundred ms before). On two feet, from liftoff to touchdown (T): the
/// stance forces carry the weight on average (the centre of mass's vertical speed is about the
/// same at both ends), k sum d + c1 sum d' = m g, so the two feet's mean penetration is
/// m g / (2 k) less the damper's share, c1 (sum d(touchdown) - sum d(liftoff)) / (2 k T), to
/// 2 %. (Over the middle of a swing alone it is 5-7 % below m g / (2 k) at every k: the swing
/// leg decelerating over its apex.)
#[test]
fn the_sinkage_on_three_and_on_two_feet_is_the_static_one() {
    for k in [1e3, 3e3, 1e4] {
        let p = on_ground(k);
        let r = walk(&p);
        let (three, two) = (weight(&p) / (3.0 * k), weight(&p) / (2.0 * k));
        let pen: [usize; 3] = std::array::from_fn(|i| column(&format!("leg[{}].contact.penetration", i + 1)));
        let mean = |s: &[f64], legs: &[usize]| legs.iter().map(|&i| s[pen[i]]).sum::<f64>() / legs.len() as f64;
        let start = mean(&r.samples[0], &[0, 1, 2]);
        assert!((start - three).abs() <= 1e-6 * three, "k = {k}: {start} m at rest, closed form {three} m");
        let end = mean(r.samples.last().unwrap(), &[0, 1, 2]);
        assert!((end - three).abs() <= 0.02 * three, "k = {k}: {end} m at the end, closed form {three} m");
        for leg in 1..=3 {
            let ev: Vec<_> = r.events.iter().filter(|e| e.leg == leg).collect();
            let (lift, land) = (ev[0].time, ev[1].time);
            let stance: Vec<usize> = (0..3).filter(|&i| i + 1 != leg).collect();
            let rows: Vec<&Vec<f64>> = r.samples.iter().filter(|s| s[0] >= lift && s[0] <= land).collect();
            let d = rows.iter().map(|s| mean(s, &stance)).sum::<f64>() / rows.len() as f64;
            let (first, last) = (rows[0], rows[rows.len() - 1]);
            let span = last[0] - first[0];
            let damper = p.contact.c1 * (mean(last, &stance) - mean(first, &stance)) / (k * span);
            let closed = two - damper;
            assert!(
                (d - closed).abs() <= 0.02 * closed,
                "k = {k}, leg {leg} swinging: stance feet sink {d} m, closed form {closed} m (m g / 2k = {two} m)"
            );
            eprintln!(
                "k = {k}, leg {leg}: {d:.6} m against {closed:.6} m ({:+.2} %), m g / 2k = {two:.6} m",
                100.0 * (d / closed - 1.0)
            );
        }
        eprintln!("k = {k}: at rest {start:.6} / end {end:.6} m against m g / 3k = {three:.6} m");
    }
}
