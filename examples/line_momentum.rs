//! Angular momentum about the stance line (actual) and the swing foot's load around a liftoff:
//! `line_momentum T0 T1 LEG [NAME=VALUE..]` (env DT, default 1 ms).
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).take(3).map(|s| s.parse().unwrap()).collect();
    let (t0, t1, leg) = (a[0], a[1], a[2] as usize - 1);
    let mut p = Params::default();
    for a in std::env::args().skip(4) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let dt: f64 = std::env::var("DT").ok().map(|s| s.parse().unwrap()).unwrap_or(1e-3);
    let mut sim = Simulation::with_plan_check(&p, 0.0, false).unwrap();
    let mut t = 0.0;
    let st: Vec<usize> = (0..3).filter(|&i| i != leg).collect();
    while t < t1 {
        t += dt;
        sim.advance_to(t).unwrap();
        if t >= t0 {
            let (pres, d) = sim.evaluate().unwrap();
            let pb0 = pres.plan.body.origin;
            let plan_base = triwheel::dynamics::BaseState { pos: pb0.pos, rot: nalgebra::UnitQuaternion::identity(), twist: triwheel::spatial::Motion { w: nalgebra::Vector3::zeros(), v: pb0.vel } };
            let dp = triwheel::dynamics::evaluate(sim.model(), &plan_base, &pres.legs);
            let (pa, pb) = (d.feet[st[0]].point, d.feet[st[1]].point);
            let axis = (pb - pa).normalize();
            let m = d.momentum_linear;
            let h_line = axis.dot(&(d.momentum_angular - pa.cross(&m)));
            let h_plan = axis.dot(&(dp.momentum_angular - pa.cross(&dp.momentum_linear)));
            let g_plan = axis.dot(&((dp.com - pa).cross(&nalgebra::Vector3::new(0.0, 0.0, -p.gravity * sim.model().total_mass))));
            print!("H_plan {h_plan:+.6} g_plan {g_plan:+.4} diff {:+.5} ", h_line - h_plan);
            let grav = axis.dot(&((d.com - pa).cross(&nalgebra::Vector3::new(0.0, 0.0, -p.gravity * 50.0 / 50.0))));
            let mt: f64 = (d.com - pa).dot(&axis);
            let _ = mt;
            let mass: f64 = d.momentum_linear.norm() * 0.0 + 5.1;
            let mut ext = (d.com - pa).cross(&nalgebra::Vector3::new(0.0, 0.0, -p.gravity * mass));
            for i in 0..3 {
                ext += (d.feet[i].point - pa).cross(&d.feet[i].contact.force);
            }
            let ext = axis.dot(&ext);
            print!("ext {ext:+.4} ");
            let f = d.feet[leg].contact.force;
            let mom_swing = axis.dot(&(d.feet[leg].point - pa).cross(&f));
            println!("{t:.4} H_line {:+.5} N m s  grav/m {:+.5}  swing foot z {:+.4} mm F ({:+.2},{:+.2},{:+.2}) N  moment {:+.4} N m", h_line, grav, d.feet[leg].point.z * 1e3, f.x, f.y, f.z, mom_swing);
        }
    }
}
