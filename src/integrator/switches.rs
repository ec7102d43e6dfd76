//! Where a step meets the contact law's switching surfaces: whether a foot changed branch
//! between two evaluations, whether it starts a step grazing a surface (ROS34PW2 then hands
//! the step to the triple), and where along a step it crossed (ROS34PW2's retries end there).
//! Functions of the feet's evaluations alone, so both Rosenbrock methods read them alike.

use crate::dynamics::FootResult;
use crate::ground::{ContactForce, Ground};

/// Whether a foot's contact changed between two evaluations (touchdown, liftoff, the
/// no-adhesion clamp engaging or releasing).
pub(super) fn switched(a: &ContactForce, b: &ContactForce) -> bool {
    a.active != b.active || a.clamped != b.clamped
}

/// Whether a foot that started a step on branch `a` ends it elsewhere: a sliding foot when it
/// no longer rests (`resting`: the end as the next step starts from it), any other when the
/// law's own branch at the end (`natural`) differs. Coming to rest is not located: it is a
/// band around the surface, not a surface, and the next step starts on the sliding branch.
pub(super) fn left_branch(a: &ContactForce, natural: &ContactForce, resting: &ContactForce) -> bool {
    if a.sliding.is_some() { resting.sliding.is_none() } else { switched(a, natural) }
}

/// Whether ROS34PW2 hands a step that starts with these feet to the triple: some foot grazes a
/// switching surface and none slides (a sliding foot is on its surface by design; ROS34PW2
/// holds it there).
pub(super) fn hands_to_triple(feet: &[FootResult; 3], ground: &Ground) -> bool {
    !feet.iter().any(|f| f.contact.sliding.is_some()) && feet.iter().any(|f| grazing(f, ground))
}

/// Whether a foot starts a step within [`GRAZING_MARGIN`] of a switching surface (its height,
/// or the clamp's, measured as a penetration: [`Ground::near_clamp`]).
fn grazing(f: &FootResult, ground: &Ground) -> bool {
    let z = f.contact.height;
    z.abs() < GRAZING_MARGIN || (f.contact.active && ground.near_clamp(z, f.normal_speed(), GRAZING_MARGIN))
}

/// Within this distance of a switching surface ROS34PW2 hands the step to the triple.
///
/// A grazing foot (a wheel lifting off with micrometres per second, a sliding wheel skimming
/// the ground) switches by the hundred at femtometre heights. Locating each of those switches,
/// or letting ROS34PW2's error control step across the jumps, costs many times what the
/// triple, which copes with jumps best, takes there (the figures in `docs/decisions.md`,
/// Integrators). Both control a second-order error, so they share one step-size controller.
const GRAZING_MARGIN: f64 = 1e-9;

/// Where in a step (0..1) the first foot that changed branch crossed its switching surface:
/// the root of its switching function between the step's ends, the height for touchdown and
/// liftoff (cubic Hermite with the rim point's normal velocity, Newton from the chord's
/// root), the unclamped normal force -c1 zdot - k z for the no-adhesion clamp (the chord).
/// Both are functions of the state alone and smooth along a step held on one branch, so the
/// estimate improves as the retries close in. (The chord alone lands short of the root when
/// the foot accelerates, and the retries then creep up on it geometrically.)
/// A sliding foot leaves its branch when its share lambda (`held`: the end evaluated on the
/// step's branches) leaves [0, 1]; the chord of lambda - bound locates that.
pub(super) fn switch_fraction(
    ground: &Ground,
    before: &[FootResult; 3],
    after: &[FootResult; 3],
    held: &[FootResult; 3],
    h: f64,
) -> f64 {
    let g = |f: &FootResult, by_height: bool| {
        if by_height { f.contact.height } else { ground.unclamped_normal(f.contact.height, f.normal_speed()) }
    };
    let mut theta = 1.0f64;
    for ((a, b), held) in before.iter().zip(after).zip(held) {
        if let (Some(l0), Some(l1)) = (a.contact.sliding, held.contact.sliding) {
            let bound = if l1 > 1.0 { 1.0 } else { 0.0 };
            if !(0.0..=1.0).contains(&l1) {
                theta = theta.min(((l0 - bound) / (l0 - l1)).clamp(0.0, 1.0));
            }
            continue;
        }
        if !switched(&a.contact, &b.contact) {
            continue;
        }
        let by_height = a.contact.active != b.contact.active;
        let (g0, g1) = (g(a, by_height), g(b, by_height));
        if !(g0 != g1 && g0 * g1 <= 0.0) {
            continue;
        }
        let mut s = g0 / (g0 - g1);
        if by_height {
            s = hermite_root(g0, g1, a.normal_speed() * h, b.normal_speed() * h, s);
        }
        theta = theta.min(s);
    }
    theta.clamp(0.0, 1.0)
}

/// The root in [0, 1] of the cubic Hermite interpolant of the height (ends g0, g1, their rates
/// over the step d0, d1: the rim point's vertical velocity times h), by Newton from `s`, the
/// chord's root.
fn hermite_root(g0: f64, g1: f64, d0: f64, d1: f64, mut s: f64) -> f64 {
    for _ in 0..8 {
        let (s2, s3) = (s * s, s * s * s);
        let p =
            g0 * (2.0 * s3 - 3.0 * s2 + 1.0) + d0 * (s3 - 2.0 * s2 + s) + g1 * (3.0 * s2 - 2.0 * s3) + d1 * (s3 - s2);
        let dp = g0 * (6.0 * s2 - 6.0 * s)
            + d0 * (3.0 * s2 - 4.0 * s + 1.0)
            + g1 * (6.0 * s - 6.0 * s2)
            + d1 * (3.0 * s2 - 2.0 * s);
        if dp == 0.0 {
            break;
        }
        let next = (s - p / dp).clamp(0.0, 1.0);
        if (next - s).abs() < 1e-15 {
            s = next;
            break;
        }
        s = next;
    }
    s
}
