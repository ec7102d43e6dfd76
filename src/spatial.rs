//! Minimal spatial algebra in body coordinates (Featherstone's convention, Pinocchio's
//! ordering): motion = (angular w, linear v at the frame origin), force = (moment n about the
//! origin, force f). Written out with 3-vectors because the robot has only 10 bodies and
//! the 3x3 blocks are cheaper than 6x6 products.

use nalgebra::{Matrix3, Vector3};

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    pub w: Vector3<f64>,
    pub v: Vector3<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Force {
    pub n: Vector3<f64>,
    pub f: Vector3<f64>,
}

/// Pose of a child frame in its parent: `rot` maps child coordinates to parent coordinates,
/// `pos` is the child origin in parent coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub rot: Matrix3<f64>,
    pub pos: Vector3<f64>,
}

impl Placement {
    pub fn identity() -> Self {
        Self { rot: Matrix3::identity(), pos: Vector3::zeros() }
    }
    /// Parent motion expressed in the child frame.
    #[inline]
    pub fn motion_to_child(&self, m: &Motion) -> Motion {
        let rt = self.rot.transpose();
        Motion { w: rt * m.w, v: rt * (m.v + m.w.cross(&self.pos)) }
    }
    /// Child force expressed in the parent frame (moment about the parent origin).
    #[inline]
    pub fn force_to_parent(&self, f: &Force) -> Force {
        let ff = self.rot * f.f;
        Force { n: self.rot * f.n + self.pos.cross(&ff), f: ff }
    }
    /// Composition: self then child (child placement given in self's frame).
    #[inline]
    pub fn then(&self, child: &Placement) -> Placement {
        Placement { rot: self.rot * child.rot, pos: self.pos + self.rot * child.pos }
    }
    #[inline]
    pub fn point_to_parent(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.pos + self.rot * p
    }
}

impl Motion {
    pub fn new(w: Vector3<f64>, v: Vector3<f64>) -> Self {
        Self { w, v }
    }
    /// Motion cross product m x other.
    #[inline]
    pub fn cross_motion(&self, o: &Motion) -> Motion {
        Motion { w: self.w.cross(&o.w), v: self.w.cross(&o.v) + self.v.cross(&o.w) }
    }
    /// Force cross product m x* f.
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force { n: self.w.cross(&f.n) + self.v.cross(&f.f), f: self.w.cross(&f.f) }
    }
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
}

impl std::ops::Add for Motion {
    type Output = Motion;
    fn add(self, o: Motion) -> Motion {
        Motion { w: self.w + o.w, v: self.v + o.v }
    }
}

impl std::ops::Add for Force {
    type Output = Force;
    fn add(self, o: Force) -> Force {
        Force { n: self.n + o.n, f: self.f + o.f }
    }
}

impl std::ops::Sub for Force {
    type Output = Force;
    fn sub(self, o: Force) -> Force {
        Force { n: self.n - o.n, f: self.f - o.f }
    }
}

impl std::ops::AddAssign for Force {
    fn add_assign(&mut self, o: Force) {
        self.n += o.n;
        self.f += o.f;
    }
}

/// Rigid-body inertia about a frame origin: mass, first moment h = m c, rotational inertia
/// about the origin. Sums of these are again rigid-body inertias, which is what the
/// composite-rigid-body pass needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidInertia {
    pub mass: f64,
    pub h: Vector3<f64>,
    pub i_origin: Matrix3<f64>,
}

fn parallel_axis(m: f64, c: &Vector3<f64>) -> Matrix3<f64> {
    m * (Matrix3::identity() * c.norm_squared() - c * c.transpose())
}

impl RigidInertia {
    pub fn zero() -> Self {
        Self { mass: 0.0, h: Vector3::zeros(), i_origin: Matrix3::zeros() }
    }
    /// From mass, COM and inertia about the COM, all in this frame.
    pub fn from_com(mass: f64, com: Vector3<f64>, i_com: Matrix3<f64>) -> Self {
        Self { mass, h: mass * com, i_origin: i_com + parallel_axis(mass, &com) }
    }
    pub fn com(&self) -> Vector3<f64> {
        self.h / self.mass
    }
    pub fn i_com(&self) -> Matrix3<f64> {
        self.i_origin - parallel_axis(self.mass, &self.com())
    }
    #[inline]
    pub fn apply(&self, m: &Motion) -> Force {
        Force { n: self.i_origin * m.w + self.h.cross(&m.v), f: self.mass * m.v - self.h.cross(&m.w) }
    }
    /// The same inertia seen from the parent of `x`. With h' = R h and p = x.pos:
    ///   `h_p = m p + h'`,  `I_p = R I_o R^T - [p]x [h']x - [h_p]x [p]x`
    /// (Featherstone, RBDA eq. 2.66, written for the moment about the origin), which needs no
    /// division and one rotation where going through the COM needed two parallel-axis terms.
    pub fn to_parent(&self, x: &Placement) -> RigidInertia {
        let hr = x.rot * self.h;
        let hp = x.pos * self.mass + hr;
        // -[p]x[h']x - [h_p]x[p]x = (p.h' + p.h_p) I - h' p^T - p h_p^T  ([a]x[b]x = b a^T - (a.b) I)
        let p = &x.pos;
        // R I R^T of a symmetric I: the upper triangle, mirrored.
        let ri = x.rot * self.i_origin;
        let r = &x.rot;
        let e = |a: usize, b: usize| ri[(a, 0)] * r[(b, 0)] + ri[(a, 1)] * r[(b, 1)] + ri[(a, 2)] * r[(b, 2)];
        let (e00, e01, e02, e11, e12, e22) = (e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2));
        let rot_i = Matrix3::new(e00, e01, e02, e01, e11, e12, e02, e12, e22);
        let i = rot_i + Matrix3::identity() * (p.dot(&hr) + p.dot(&hp)) - hr * p.transpose() - p * hp.transpose();
        RigidInertia { mass: self.mass, h: hp, i_origin: i }
    }
    /// Solves I a = f for the acceleration (the inertia must have positive mass).
    pub fn solve(&self, f: &Force) -> Motion {
        // m v - h x w = f  ->  v = (f + h x w)/m;  Io w + h x v = n  ->  I_com w = n - h x f / m.
        let i_com = self.i_com();
        let rhs = f.n - self.h.cross(&f.f) / self.mass;
        let w = cholesky3_solve(&i_com, &rhs).unwrap_or_else(|| i_com.lu().solve(&rhs).unwrap_or_default());
        Motion { w, v: (f.f + self.h.cross(&w)) / self.mass }
    }
    /// The 6x6 matrix in (w, v) ordering.
    pub fn matrix6(&self) -> nalgebra::Matrix6<f64> {
        let mut m = nalgebra::Matrix6::zeros();
        let hx = crate::orientation::skew(&self.h);
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.i_origin);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&hx);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-hx));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * self.mass));
        m
    }
}

/// Solves A x = b for a symmetric positive definite 3x3 A by its Cholesky factor, written out
/// (the generic factorisation was a sixteenth of a right-hand side); None if A is not positive
/// definite.
fn cholesky3_solve(a: &Matrix3<f64>, b: &Vector3<f64>) -> Option<Vector3<f64>> {
    let d0 = a[(0, 0)];
    if d0.is_nan() || d0 <= 0.0 {
        return None;
    }
    let l00 = d0.sqrt();
    let (l10, l20) = (a[(1, 0)] / l00, a[(2, 0)] / l00);
    let d1 = a[(1, 1)] - l10 * l10;
    if d1.is_nan() || d1 <= 0.0 {
        return None;
    }
    let l11 = d1.sqrt();
    let l21 = (a[(2, 1)] - l20 * l10) / l11;
    let d2 = a[(2, 2)] - l20 * l20 - l21 * l21;
    if d2.is_nan() || d2 <= 0.0 {
        return None;
    }
    let l22 = d2.sqrt();
    // L y = b, then L^T x = y.
    let y0 = b.x / l00;
    let y1 = (b.y - l10 * y0) / l11;
    let y2 = (b.z - l20 * y0 - l21 * y1) / l22;
    let x2 = y2 / l22;
    let x1 = (y1 - l21 * x2) / l11;
    let x0 = (y0 - l10 * x1 - l20 * x2) / l00;
    Some(Vector3::new(x0, x1, x2))
}

impl std::ops::AddAssign for RigidInertia {
    fn add_assign(&mut self, o: RigidInertia) {
        self.mass += o.mass;
        self.h += o.h;
        self.i_origin += o.i_origin;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The written-out Cholesky solve against nalgebra's, and its refusal of an indefinite matrix.
    #[test]
    fn cholesky3_matches_the_generic_solve() {
        let a = Matrix3::new(0.02, 0.001, -0.002, 0.001, 0.03, 0.0015, -0.002, 0.0015, 0.025);
        let b = Vector3::new(0.3, -1.2, 0.7);
        let x = cholesky3_solve(&a, &b).unwrap();
        let y = a.cholesky().unwrap().solve(&b);
        assert!((x - y).norm() < 1e-12 * y.norm(), "{x} vs {y}");
        assert!(cholesky3_solve(&Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0), &b).is_none());
    }

    /// The division-free transform against the textbook route through the centre of mass.
    #[test]
    fn to_parent_matches_the_parallel_axis_route() {
        let i_com = Matrix3::new(0.02, 0.001, -0.002, 0.001, 0.03, 0.0015, -0.002, 0.0015, 0.025);
        let body = RigidInertia::from_com(1.7, Vector3::new(0.03, -0.05, 0.11), i_com);
        let rot = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0).into_inner();
        let x = Placement { rot, pos: Vector3::new(-0.2, 0.15, 0.07) };
        let fast = body.to_parent(&x);
        let c_p = x.point_to_parent(&body.com());
        let slow = RigidInertia::from_com(body.mass, c_p, rot * i_com * rot.transpose());
        assert!((fast.h - slow.h).norm() < 1e-15, "{} vs {}", fast.h, slow.h);
        assert!((fast.i_origin - slow.i_origin).norm() < 1e-15, "{} vs {}", fast.i_origin, slow.i_origin);
    }
}
