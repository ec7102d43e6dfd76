//! The height map (`terrain.kind = height_map`, issue 33 item 1) against terrains whose contact
//! is known independently: a map sampled from a 3 degree plane against the slope terrain (the
//! contact forces at the same wheel states, and a robot standing on it), a map of a rounded
//! (S-shaped) step against the step terrain within the interpolation error derived below, the
//! vertical-gap approximation of the depth against the true distance over a bump, the contact
//! point and force continuous as a wheel rolls slowly over a bump, and malformed files refused
//! naming the file and the line.

mod common;

use nalgebra::Vector3;
use std::path::{Path, PathBuf};
use triwheel::Simulation;
use triwheel::ground::Ground;
use triwheel::params::{Params, TerrainKind};

/// A fresh file `name` with `text` in this test binary's scratch directory.
fn write_map(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("triwheel-terrain-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// The map text of heights `f(x, y)` on nx x ny points from (x0, y0) at spacing h.
fn map_text(x0: f64, y0: f64, h: f64, nx: usize, ny: usize, f: impl Fn(f64, f64) -> f64) -> String {
    let mut s = format!("# sampled for tests/terrain_map.rs\n{x0}, {y0}, {h}\n");
    for j in 0..ny {
        let row: Vec<String> = (0..nx).map(|i| format!("{:?}", f(x0 + i as f64 * h, y0 + j as f64 * h))).collect();
        s += &row.join(",");
        s.push('\n');
    }
    s
}

/// The default parameter file (TOML) with `terrain.kind = height_map` and `terrain.file = file`.
fn param_file_text(file: &str) -> String {
    Params::default()
        .to_toml()
        .replace("[terrain]\nkind = \"flat\"", &format!("[terrain]\nkind = \"height_map\"\nfile = {file:?}"))
}

/// Default parameters on the map in `path`.
fn on_map(path: &Path) -> Params {
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::HeightMap;
    p.use_height_map(path).unwrap();
    p.validate().unwrap();
    p
}

const ALPHA_DEG: f64 = 3.0;

/// The 3 degree slope rising along x through z = 0 at x = 0, as the slope terrain and as a map
/// of 1 cm spacing over +-0.5 m.
fn slope_and_map() -> (Params, Params) {
    let alpha = ALPHA_DEG.to_radians();
    let mut slope = Params::default();
    slope.terrain.kind = TerrainKind::Slope;
    slope.terrain.slope = alpha;
    let path = write_map("plane.csv", &map_text(-0.5, -0.5, 0.01, 101, 101, |x, _| alpha.tan() * x));
    (slope, on_map(&path))
}

/// At the same wheel states (centres at several penetrations, axles tilted, speeds) the map
/// sampled from a plane gives the slope terrain's contact point, normal, height and force: the
/// bicubic reproduces a plane, the vertical gap times n_z is the plane's distance, and the
/// rim point of least vertical gap is its deepest.
#[test]
fn a_map_of_a_plane_gives_the_slopes_contact_forces() {
    let (slope, map) = slope_and_map();
    let (gs, gm) =
        (Ground::with_terrain(&slope.contact, &slope.terrain), Ground::with_terrain(&map.contact, &map.terrain));
    let r = slope.wheel_radius;
    let alpha = ALPHA_DEG.to_radians();
    let (mut worst_f, mut worst_p, mut n) = (0.0f64, 0.0f64, 0);
    for (k, x) in [-0.31, -0.12, 0.0, 0.057, 0.2, 0.33].into_iter().enumerate() {
        for (m, tilt) in [0.0f64, 0.2, -0.35].into_iter().enumerate() {
            let axle = Vector3::new(0.1 * m as f64, tilt.cos(), tilt.sin()).normalize();
            let y = 0.1 * k as f64 - 0.25;
            let c = Vector3::new(x, y, alpha.tan() * x + r / alpha.cos() - 1e-3 * (m + 1) as f64);
            let vel = Vector3::new(0.01 * k as f64, -0.02, 0.003 * m as f64 - 0.004);
            let (a, b) = (gs.rim_contact(&c, &axle, r), gm.rim_contact(&c, &axle, r));
            let (fa, fb) = (gs.force_at(&a, &vel, &axle, None), gm.force_at(&b, &vel, &axle, None));
            assert!(fa.active && a.height < 0.0, "x {x}: in contact");
            assert!((a.normal - b.normal).norm() < 1e-14, "x {x}: normal {} vs {}", a.normal, b.normal);
            assert!((a.height - b.height).abs() < 1e-15, "x {x}: height {} vs {}", a.height, b.height);
            worst_p = worst_p.max((a.point - b.point).norm());
            worst_f = worst_f.max((fa.force - fb.force).norm());
            n += 1;
        }
    }
    println!("{n} wheel states: contact points within {worst_p:.1e} m, forces within {worst_f:.1e} N");
    assert!(worst_p < 1e-14 && worst_f < 1e-9, "{worst_p} {worst_f}");
}

/// A robot standing on the plane (gait.cycles = 0) for 1.5 s, creeping down it: on the map the
/// same run as on the slope terrain, the feet's forces to 1e-9 N.
#[test]
fn a_robot_standing_on_a_map_of_a_plane_feels_the_slopes_forces() {
    let (mut slope, mut map) = slope_and_map();
    slope.gait.cycles = 0;
    map.gait.cycles = 0;
    let forces = |p: &Params| {
        let mut sim = Simulation::new(p).unwrap();
        let mut out = Vec::new();
        for k in 1..=15 {
            sim.advance_to(0.1 * k as f64).unwrap();
            let (_, d) = sim.evaluate().unwrap();
            out.push(d.feet.iter().map(|f| f.contact.force).collect::<Vec<_>>());
        }
        out
    };
    let (a, b) = (forces(&slope), forces(&map));
    let mut worst = 0.0f64;
    for (fa, fb) in a.iter().zip(&b) {
        for (x, y) in fa.iter().zip(fb) {
            worst = worst.max((x - y).norm());
        }
    }
    println!(
        "standing 1.5 s on the map of a {ALPHA_DEG} degree plane: feet's forces within {worst:.2e} N of the slope's"
    );
    assert!(worst < 1e-9, "{worst}");
}

/// The S-shaped step of 20 mm (edge radius 30 mm, foot 40 mm: steepest 44 degrees) as the
/// step terrain and as a map of it at 1 mm spacing (two rows: outside a map its edge height,
/// so a profile constant along y needs no more).
///
/// The interpolation error: for a C1 profile f with |f''| <= M, the linear interpolant is
/// within h^2 M / 8, and the cubic Hermite differs from it by h (h10(u) (m0 - s) + h11(u)
/// (m1 - s)), s the cell's secant slope, where a Catmull-Rom slope is within h M of s and
/// |h10| + |h11| <= u (1 - u) <= 1/4: |f - p| <= 3 h^2 M / 8. On the step M = 1 / (e cos^3 a)
/// at the steepest point a of the edge's arc.
#[test]
fn a_map_of_a_rounded_step_is_the_step_within_the_interpolation_error() {
    let (height, e, k, h) = (0.02f64, 0.03, 0.04, 1e-3);
    let mut step = Params::default();
    step.terrain.kind = TerrainKind::Step;
    step.terrain.height = height;
    step.terrain.edge_radius = e;
    step.terrain.corner_radius = k;
    step.validate().unwrap();
    let gs = Ground::with_terrain(&step.contact, &step.terrain);
    let surface = |x: f64| gs.terrain().surface(x, 0.0, 0.0).0;
    let path = write_map("step.csv", &map_text(-0.15, 0.0, h, 301, 2, |x, _| surface(x)));
    let map = on_map(&path);
    let gm = Ground::with_terrain(&map.contact, &map.terrain);
    let steepest = (1.0 - (1.0 - height / (k + e)).powi(2)).sqrt().asin();
    let m2 = 1.0 / (e * steepest.cos().powi(3));
    let bound = 3.0 * h * h * m2 / 8.0;
    let mut worst_z = 0.0f64;
    for i in 0..=20_000 {
        let x = -0.1 + i as f64 * 1e-5;
        worst_z = worst_z.max((gm.terrain().surface(x, 0.3, 0.0).0 - surface(x)).abs());
    }
    // A wheel rolled over it 1 mm into the surface: the contact heights differ by the surface's
    // error (|d height / d z| <= 1) and the vertical-gap approximation (kappa phi^2 / 2).
    let r = step.wheel_radius;
    let (mut worst_h, mut worst_f) = (0.0f64, 0.0f64);
    let mut gap = 0.0f64;
    for i in 0..=2_000 {
        let x = -0.1 + i as f64 * 1e-4;
        // The centre r - 1 mm from the surface along its normal: 1 mm into it.
        let (z, n) = gs.terrain().surface(x, 0.0, 0.0);
        let c = Vector3::new(x, 0.0, z) + n * (r - 1e-3);
        let (a, b) = (gs.rim_contact(&c, &Vector3::y(), r), gm.rim_contact(&c, &Vector3::y(), r));
        let (fa, fb) = (
            gs.force_at(&a, &Vector3::zeros(), &Vector3::y(), None),
            gm.force_at(&b, &Vector3::zeros(), &Vector3::y(), None),
        );
        let phi = b.height / b.normal.z;
        let here = m2 * phi * phi / 2.0;
        gap = gap.max(here);
        assert!((a.height - b.height).abs() <= bound + here, "x {x}: {} vs {} (phi {phi})", a.height, b.height);
        worst_h = worst_h.max((a.height - b.height).abs());
        worst_f = worst_f.max((fa.force - fb.force).norm());
    }
    println!(
        "map of the step at h = {h} m: surface within {worst_z:.2e} m (bound 3 h^2 M / 8 = {bound:.2e} m, M = {m2:.1} 1/m); contact height within {worst_h:.2e} m (bound {:.2e} m), force within {worst_f:.2e} N",
        bound + gap
    );
    assert!(worst_z <= bound, "surface {worst_z} > {bound}");
    assert!(worst_h <= bound + gap, "contact height {worst_h}");
    assert!(worst_f <= step.contact.k * (bound + gap) * 1.01, "force {worst_f}");
}

/// A ridge along y, z = A (1 + cos(pi x / R)) / 2 for |x| < R (A 10 mm, R 50 mm: curvature at
/// most A pi^2 / (2 R^2) = 19.7 1/m), as a map of 2 mm spacing.
fn bump(tag: &str) -> (Params, Ground, f64) {
    let (a, big_r) = (0.01f64, 0.05);
    let f =
        move |x: f64| if x.abs() < big_r { a * (1.0 + (std::f64::consts::PI * x / big_r).cos()) / 2.0 } else { 0.0 };
    let path = write_map(&format!("bump-{tag}.csv"), &map_text(-0.2, -0.01, 0.002, 201, 11, |x, _| f(x)));
    let p = on_map(&path);
    let kappa = a * std::f64::consts::PI.powi(2) / (2.0 * big_r * big_r);
    (p, Ground::with_terrain(&p.contact, &p.terrain), kappa)
}

/// C1: as a wheel rolls slowly (10 um steps) over the bump 1 mm into it, its contact point moves
/// at most (1 + r kappa) as far as the centre over the convex top, 1 / (1 - r kappa) over the
/// concave foot (the rim turning about the surface's curvature centre), and the normal force
/// changes at most 0.01 k per m of the centre's travel.
#[test]
fn the_contact_point_and_force_are_continuous_over_a_bump() {
    let (p, g, kappa) = bump("rolled");
    let r = p.wheel_radius;
    let ds = 1e-5;
    let (mut last, mut jump, mut force_jump, mut in_contact) = (None::<(Vector3<f64>, f64)>, 0.0f64, 0.0f64, 0);
    let (mut jump_at, mut last_c, mut path_step) = (0.0, None::<Vector3<f64>>, 0.0f64);
    for i in 0..=12_000 {
        let x = -0.06 + i as f64 * ds;
        // Rolled: the centre r - 1 mm from the surface along its normal.
        let (z, n) = g.terrain().surface(x, 0.0, 0.0);
        let c = Vector3::new(x, 0.0, z) + n * (r - 1e-3);
        if let Some(c0) = last_c {
            path_step = path_step.max((c - c0).norm());
        }
        last_c = Some(c);
        let rim = g.rim_contact(&c, &Vector3::y(), r);
        let f = g.force_at(&rim, &Vector3::zeros(), &Vector3::y(), None);
        assert!(f.active, "x {x}: in contact");
        in_contact += 1;
        if let Some((q, fz)) = last {
            if (rim.point - q).norm() > jump {
                jump_at = x;
            }
            jump = jump.max((rim.point - q).norm());
            // Along the centre's path the centre itself rises with the surface: the force moves
            // with the height's difference between the two positions.
            force_jump = force_jump.max((f.force.norm() - fz).abs());
        }
        last = Some((rim.point, f.force.norm()));
    }
    // The centre moves at most `path_step` per step; the rim point over a convex part at most
    // (1 + r kappa) as fast, over a concave one 1 / (1 - r kappa) (the rim turning about the
    // surface's curvature centre), kappa the map's own curvature (the interpolation's, which
    // overshoots the cosine's where its f'' jumps at |x| = R), measured on its normals.
    let (mut convex, mut concave) = (0.0f64, 0.0f64);
    for i in 0..12_000 {
        let x = -0.06 + i as f64 * ds;
        let (a, b) = (g.terrain().surface(x, 0.0, 0.0), g.terrain().surface(x + ds, 0.0, 0.0));
        let turn = b.1.x - a.1.x;
        let len = ds * (1.0 + ((b.0 - a.0) / ds).powi(2)).sqrt();
        // The normal turns towards +x over a concave part (walking +x), -x over a convex one.
        let k = turn / len;
        concave = concave.max(k);
        convex = convex.max(-k);
    }
    assert!(r * concave < 1.0, "the wheel fits the map's hollows: r kappa = {}", r * concave);
    let factor = (1.0 + r * convex).max(1.0 / (1.0 - r * concave));
    println!(
        "{in_contact} positions over the bump: contact point steps at most {jump:.3e} m at x = {jump_at:.4} (bound {:.3e}: curvature {convex:.1} convex, {concave:.1} concave, cosine's {kappa:.1}), force {force_jump:.3e} N (bound {:.3e}) per {ds} m",
        path_step * factor,
        p.contact.k * 0.01 * path_step
    );
    assert!(jump <= path_step * factor * 1.01, "contact point jumps {jump}");
    // Rolled at a constant 1 mm the depth changes only through the map's curvature (the
    // second-order gap term): far less than the centre's step pressed straight in.
    assert!(force_jump <= p.contact.k * 0.01 * path_step, "force jumps {force_jump}");
}

/// The true distance from `q` to the ridge's profile z = f(x) (the map at y = 0), by Newton on
/// x from a dense scan.
fn distance_to_profile(g: &Ground, q: &Vector3<f64>) -> f64 {
    let f = |x: f64| g.terrain().surface(x, 0.0, 0.0).0;
    let d2 = |x: f64| (x - q.x).powi(2) + (f(x) - q.z).powi(2);
    let (mut best, mut bx) = (f64::INFINITY, q.x);
    for i in 0..=4000 {
        let x = q.x - 0.02 + i as f64 * 1e-5;
        if d2(x) < best {
            (best, bx) = (d2(x), x);
        }
    }
    // Golden-section refinement in the bracket of the scan's best.
    let (mut lo, mut hi) = (bx - 1e-5, bx + 1e-5);
    for _ in 0..80 {
        let (m1, m2) = (lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo));
        if d2(m1) < d2(m2) { hi = m2 } else { lo = m1 }
    }
    let d = d2(0.5 * (lo + hi)).sqrt();
    if q.z < f(q.x) { -d } else { d }
}

/// The depth the map's contact reports (the vertical gap times n_z) against the true distance
/// of its rim point to the surface, and against the deepest true distance along the rim (a
/// dense search): within kappa phi^2 / 2, the approximation's bound (`ground/map_contact.rs`).
#[test]
fn the_vertical_gap_depth_is_the_true_distance_to_second_order() {
    let (p, g, kappa) = bump("depth");
    let r = p.wheel_radius;
    let (mut worst_point, mut worst_rim, mut worst_bound) = (0.0f64, 0.0f64, 0.0f64);
    for x in [-0.045, -0.03, -0.02, -0.01, 0.0, 0.015, 0.025, 0.04] {
        let z = g.terrain().surface(x, 0.0, 0.0).0;
        let c = Vector3::new(x, 0.0, z + r - 2e-3);
        let rim = g.rim_contact(&c, &Vector3::y(), r);
        let phi = rim.height / rim.normal.z;
        let bound = kappa * phi * phi / 2.0 + 1e-10;
        let d = distance_to_profile(&g, &rim.point);
        let mut deepest = f64::INFINITY;
        for j in 0..=4000 {
            let theta = -std::f64::consts::PI * (0.1 + 0.8 * j as f64 / 4000.0);
            let q = c + Vector3::new(theta.cos(), 0.0, theta.sin()) * r;
            deepest = deepest.min(distance_to_profile(&g, &q));
        }
        worst_point = worst_point.max((rim.height - d).abs());
        worst_rim = worst_rim.max((rim.height - deepest).abs());
        worst_bound = worst_bound.max(bound);
        assert!(
            (rim.height - d).abs() <= bound && (rim.height - deepest).abs() <= bound,
            "x {x}: {} {d} {deepest} ({bound})",
            rim.height
        );
    }
    println!(
        "over the bump 2 mm deep: the depth is within {worst_point:.2e} m of its point's true distance, {worst_rim:.2e} m of the rim's deepest (bound kappa phi^2 / 2 <= {worst_bound:.2e} m)"
    );
}

/// Files that cannot be read or are malformed are refused naming the file and the line, by
/// the library, from a parameter file and by the CLI's loader alike.
#[test]
fn malformed_maps_are_refused_naming_the_file_and_line() {
    for (k, (text, line, what)) in [
        ("", "line 1", "no header"),
        ("0, 0\n0, 0\n0, 0\n", "line 1", "three numbers"),
        ("0, 0, 0\n0, 0\n0, 0\n", "line 1", "must be positive"),
        ("0, 0, 0.1\n0, 0\n0, 0, 0\n", "line 3", "3 heights where the rows above have 2"),
        ("0, 0, 0.1\n0, 0\n# gap\n\n0, NaN\n", "line 5", "not finite"),
        ("0, 0, 0.1\n0, 0\n0, 1e999\n", "line 3", "not finite"),
        ("0, 0, 0.1\n0, 0\n0, 0.1.2\n", "line 3", "not a number"),
        ("0, 0, 0.1\n0, 0, 0, 0\n", "line 2", "at least 2 x 2"),
        ("x0, y0, h\n0, 0\n0, 0\n", "line 1", "not a number"),
    ]
    .into_iter()
    .enumerate()
    {
        let path = write_map(&format!("bad-{k}.csv"), text);
        let mut p = Params::default();
        let e = p.use_height_map(&path).unwrap_err().to_string();
        println!("{e}");
        assert!(e.contains(&path.display().to_string()) && e.contains(line) && e.contains(what), "{text:?}: {e}");
        // From a parameter file, the map named relative to it.
        let toml = write_map(&format!("bad-{k}.toml"), &param_file_text(&format!("bad-{k}.csv")));
        let e = Params::load(&toml).unwrap_err().to_string();
        assert!(e.contains(&format!("bad-{k}.csv")) && e.contains(line), "{e}");
    }
    let e = Params::default().use_height_map(&PathBuf::from("/nonexistent/map.csv")).unwrap_err().to_string();
    assert!(e.contains("/nonexistent/map.csv"), "{e}");
    // height_map without a map, by name.
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::HeightMap;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("terrain.kind") && e.contains("terrain.file"), "{e}");
}

/// A parameter file names its map relative to itself; the run on it is the run of the
/// parameters given the map directly.
#[test]
fn a_parameter_file_names_its_map_relative_to_itself() {
    let path = write_map("rel-plane.csv", &map_text(-0.5, -0.5, 0.05, 21, 21, |x, y| 0.01 * x - 0.02 * y));
    let toml = write_map("rel.toml", &param_file_text("rel-plane.csv"));
    let p = Params::load(&toml).unwrap();
    assert_eq!(p, on_map(&path));
    let mut v = serde_json::to_value(Params::default()).unwrap();
    v["terrain"]["kind"] = "height_map".into();
    v["terrain"]["file"] = "rel-plane.csv".into();
    let json = write_map("rel.json", &v.to_string());
    assert_eq!(Params::load(&json).unwrap(), p);
}

/// The CLI: `--set terrain.file=...` is relative to the working directory and runs the map (the
/// same CSV as the parameters given the map directly); a malformed map ends it with status 2 and
/// one line naming the file and the line.
#[test]
fn the_cli_sets_the_map_by_name_relative_to_the_working_directory() {
    let path = write_map("cli-plane.csv", &map_text(-0.5, -0.5, 0.05, 21, 21, |x, _| 0.02 * x));
    let bad = write_map("cli-bad.csv", "0, 0, 0.1\n0, 0\n0\n");
    let dir = path.parent().unwrap();
    let run = |file: &str| {
        std::process::Command::new(env!("CARGO_BIN_EXE_triwheel"))
            .current_dir(dir)
            .args(["simulate", "--set", "terrain.kind=height_map", "--set", &format!("terrain.file={file}")])
            .args(["--set", "gait.cycles=0", "--stop", "0.05", "--dt", "0.01", "--out", "-"])
            .output()
            .unwrap()
    };
    let ok = run("cli-plane.csv");
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let mut want = Vec::new();
    let mut p = on_map(&path);
    p.gait.cycles = 0;
    triwheel::simulate_to_csv(&p, 0.05, 0.01, &mut want).unwrap();
    assert!(ok.stdout == want, "the CLI's run on the map is not the library's");
    let no = run("cli-bad.csv");
    let err = String::from_utf8_lossy(&no.stderr);
    assert_eq!(no.status.code(), Some(2));
    assert!(err.contains("cli-bad.csv, line 3: 1 heights where the rows above have 2"), "{err}");
    let _ = bad;
}

/// A level map (zeros) walks the default cycle as the flat ground, through the map's general
/// path (the rim search, the law along the normal, the Jacobian on it), to 1e-12 relative, and
/// what the map's contact costs: the right-hand sides are the flat run's, the time is printed.
#[test]
fn a_level_map_walks_the_default_cycle_as_the_flat_ground() {
    let path = write_map("level.csv", &map_text(-1.0, -1.0, 0.05, 41, 41, |_, _| 0.0));
    let run = |p: &Params| {
        let t = std::time::Instant::now();
        let mut sim = Simulation::new(p).unwrap();
        let mut rows = Vec::new();
        for k in 0..=460 {
            sim.advance_to(k as f64 * 0.01).unwrap();
            let mut out = Vec::new();
            sim.outputs(triwheel::outputs::OutputSet::All, &mut out).unwrap();
            rows.push(out);
        }
        (rows, t.elapsed().as_secs_f64())
    };
    let ((flat, t_flat), (map, t_map)) = (run(&Params::default()), run(&on_map(&path)));
    let mut worst = 0.0f64;
    for (a, b) in flat.iter().zip(&map) {
        for (x, y) in a.iter().zip(b) {
            if let (Some(x), Some(y)) = (x, y) {
                worst = worst.max((x - y).abs() / x.abs().max(1.0));
            }
        }
    }
    println!(
        "level map against flat over 4.6 s: largest relative difference {worst:.2e}; {t_flat:.3} s flat, {t_map:.3} s on the map"
    );
    assert!(worst <= 1e-12, "{worst:e}");
}
