use triwheel::{Params, model::Model, gait::OpenLoop};
fn main() {
    let p = Params::default();
    let m = Model::new(&p).unwrap();
    let g = OpenLoop::new(&m).unwrap();
    let mut t = 0.0;
    while t <= 4.8 {
        let s = g.sample(t);
        let b = s.body.origin;
        println!("{t:.3} body ({:.5},{:.5},{:.5}) v ({:.4},{:.4},{:.4}) a ({:.3},{:.3},{:.3}) f2 ({:.4},{:.4},{:.5}) f1z {:.5} f3z {:.5} sw {}", b.pos.x, b.pos.y, b.pos.z, b.vel.x, b.vel.y, b.vel.z, b.acc.x, b.acc.y, b.acc.z, s.feet[1].pos.x, s.feet[1].pos.y, s.feet[1].pos.z, s.feet[0].pos.z, s.feet[2].pos.z, s.swing_leg);
        t += 0.01;
    }
}
