//! Actual against planned swing: `swing_trace T0 T1 LEG`.
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).take(3).map(|s| s.parse().unwrap()).collect();
    let (t0, t1, leg) = (a[0], a[1], a[2] as usize - 1);
    let mut p = Params::default();
    p.gait.cycles = std::env::var("CYCLES").ok().map(|s| s.parse().unwrap()).unwrap_or(1);
    for a in std::env::args().skip(4) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let mut sim = Simulation::with_plan_check(&p, 0.0, false).unwrap();
    let mut t = 0.0;
    while t < t1 {
        t += std::env::var("DT").ok().map(|s| s.parse().unwrap()).unwrap_or(2e-3);
        sim.advance_to(t).unwrap();
        if t >= t0 {
            let (pres, d) = sim.evaluate().unwrap();
            let e = triwheel::orientation::EulerZyx::from_quaternion(&sim.state.base.rot);
            let pb = pres.plan.body.origin.pos;
            let b = sim.state.base.pos;
            let f = d.feet[leg].point;
            let pf = pres.plan.feet[leg].pos;
            println!("{t:.3} z {:+.3} mm foot err ({:+.2},{:+.2},{:+.2}) mm body err ({:+.2},{:+.2},{:+.2}) mm roll {:+.3} pitch {:+.3} deg fz {:.1} {:.1} {:.1}",
                f.z*1e3, (f.x-pf.x)*1e3, (f.y-pf.y)*1e3, (f.z-pf.z)*1e3, (b.x-pb.x)*1e3, (b.y-pb.y)*1e3, (b.z-pb.z)*1e3, e.roll.to_degrees(), e.pitch.to_degrees(),
                d.feet[0].contact.force.z, d.feet[1].contact.force.z, d.feet[2].contact.force.z);
        }
    }
}
