use triwheel::{Params, dynamics, model::Model, gait::OpenLoop, input_stage};
fn main() {
    let p = Params::default();
    let m = Model::new(&p).unwrap();
    let g = OpenLoop::until(&m, 3.0).unwrap();
    for &t in &[0.3, 0.6, 1.5, 2.0, 2.8] {
        let s = g.sample(t);
        let legs = input_stage::legs_for_plan(&m, &s.body, &s.feet, t).unwrap();
        let b = s.body.origin;
        let base = dynamics::BaseState { pos: b.pos, rot: nalgebra::UnitQuaternion::identity(), twist: triwheel::spatial::Motion { w: nalgebra::Vector3::zeros(), v: b.vel } };
        let d = dynamics::evaluate(&m, &base, &legs);
        for i in 0..3 {
            println!("t {t} leg {} planned foot vel {:.5?} material rim vel {:.5?}", i + 1, s.feet[i].vel.as_slice(), d.feet[i].vel.as_slice());
        }
    }
}
