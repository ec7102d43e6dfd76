//! The contact-switch log in a window: `switch_log T0 T1 [NAME=VALUE..]`.
use triwheel::{Params, Simulation};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).take(2).map(|s| s.parse().unwrap()).collect();
    let mut p = Params::default();
    for a in std::env::args().skip(3) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let mut sim = Simulation::new(&p).unwrap();
    sim.trace_contacts();
    sim.advance_to(a[1]).unwrap();
    for s in sim.contact_trace.take().unwrap().switches {
        if s.time >= a[0] {
            println!("{:.6} leg {} {:?} -> {:?}", s.time, s.leg, s.from, s.to);
        }
    }
}
