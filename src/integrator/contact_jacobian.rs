//! The integrators' approximate Jacobian (contact stiffness and damping through the composite
//! inertia) and the Rosenbrock matrix W = I - a J factored through its Schur complement.

use crate::dynamics;
use crate::ground::Ground;
use crate::orientation::skew;
use crate::state::State;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Approximate Jacobian of the 12 tangent rates (d pos, d ang, d w, d v) w.r.t. the tangent
/// state (x = (pos, ang), nu = (w, v)): platform kinematics plus the active feet's stiffness and
/// damping through the composite inertia (`docs/dynamics.md` §2.3), kept in its blocks:
///   `Jxx = [[0, -R [v]x], [0, 0]]`,  `Jxnu = [[0, R], [I, 0]]`,
///   Jnux = -M^-1 S_x,  Jnunu = -M^-1 S_nu.
/// With C = diag(c1, c2, c1) and K = diag(0, 0, k) per foot (the z terms off while the
/// no-adhesion clamp holds), S_nu = sum Jv^T C Jv and S_x = sum Jv^T K Jp are sums of rank-one
/// terms g g^T: for the world axis e_r, f = R^T e_r and g = (r x f, f) (the generalized force of
/// a unit world force at the contact point r). So M^-1 S needs M^-1 of nine 6-vectors, which the
/// rigid-body inertia gives in closed form, instead of a 6x6 Cholesky with twelve right-hand
/// sides and the 12x12 matrix it was copied into (a tenth of the integrator's time).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactJacobian {
    /// R: world from platform axes (d pos / d v).
    rot: Matrix3<f64>,
    /// -R [v]x (d pos / d ang).
    rot_skew_v: Matrix3<f64>,
    jnx: SMatrix<f64, 6, 6>,
    jnn: SMatrix<f64, 6, 6>,
}

impl ContactJacobian {
    pub fn new(
        ground: &Ground,
        s: &State,
        feet: &[dynamics::FootResult; 3],
        composite: &crate::spatial::RigidInertia,
    ) -> Self {
        let rot = s.base.rot.to_rotation_matrix().into_inner();
        let mut jac = ContactJacobian {
            rot,
            rot_skew_v: -rot * skew(&s.base.twist.v),
            jnx: SMatrix::zeros(),
            jnn: SMatrix::zeros(),
        };
        if !feet.iter().any(|f| f.contact.active) || composite.mass <= 0.0 {
            return jac;
        }
        // M^-1 (n, f): w = Ic^-1 (n - h x f / m), v = (f + h x w) / m (see RigidInertia::solve).
        let (m, h) = (composite.mass, composite.h);
        let Some(ic_inv) = composite.i_com().try_inverse() else { return jac };
        let m_inv = |n: &Vector3<f64>, f: &Vector3<f64>| -> SVector<f64, 6> {
            let w = ic_inv * (n - h.cross(f) / m);
            let v = (f + h.cross(&w)) / m;
            SVector::<f64, 6>::new(w.x, w.y, w.z, v.x, v.y, v.z)
        };
        for (i, foot) in feet.iter().enumerate().filter(|(_, f)| f.contact.active) {
            let r = &foot.point_in_base;
            // A sliding foot feels its share of the tangential damping (lambda's own response
            // to the state is left out: ROS34PW2 keeps its order with any matrix here).
            let share = foot.contact.sliding.map_or(1.0, |l| l.clamp(0.0, 1.0));
            let (damping, stiffness) =
                ground.foot_force_jacobian(i, &foot.contact, &foot.normal, &foot.vel, &foot.axle, share);
            // Per world axis e_r: g_r = (r x f, f) with f = R^T e_r, and u_r = M^-1 g_r.
            let axes: [(SVector<f64, 6>, SVector<f64, 6>, Vector3<f64>); 3] = std::array::from_fn(|axis| {
                let f: Vector3<f64> = rot.row(axis).transpose();
                let n = r.cross(&f);
                (m_inv(&n, &f), SVector::<f64, 6>::new(n.x, n.y, n.z, f.x, f.y, f.z), n)
            });
            // Jp row z = (e_z for pos, r x f_z for ang): the height's response to the state; on
            // a terrain the height is along the normal n: (n for pos, r x R^T n for ang).
            let gp = if ground.is_flat() {
                let nz = axes[2].2;
                SVector::<f64, 6>::new(0.0, 0.0, 1.0, nz.x, nz.y, nz.z)
            } else {
                let (n, m) = (foot.normal, r.cross(&(rot.transpose() * foot.normal)));
                SVector::<f64, 6>::new(n.x, n.y, n.z, m.x, m.y, m.z)
            };
            // S_nu = sum_rs D_rs g_r g_s^T and S_x = sum_r kz_r g_r gp^T (the paper's law: D
            // diagonal, kz along z only; zero terms are skipped, which keeps its sums as they were).
            for (row, (u, _, _)) in axes.iter().enumerate() {
                for (col, (_, g, _)) in axes.iter().enumerate() {
                    let cr = damping[(row, col)];
                    if cr != 0.0 {
                        jac.jnn -= u * (g.transpose() * cr);
                    }
                }
                let kr = stiffness[row];
                if kr != 0.0 {
                    jac.jnx -= u * (gp.transpose() * kr);
                }
            }
        }
        jac
    }

    /// J v by blocks, each row summed in column order as the 12x12 product does (so that the
    /// result is the same to the bit), without building the matrix on every step.
    pub fn apply(&self, v: &SVector<f64, 12>) -> SVector<f64, 12> {
        let mut out = SVector::<f64, 12>::zeros();
        for i in 0..3 {
            let mut acc = self.rot_skew_v[(i, 0)] * v[3];
            acc += self.rot_skew_v[(i, 1)] * v[4];
            acc += self.rot_skew_v[(i, 2)] * v[5];
            for j in 0..3 {
                acc += self.rot[(i, j)] * v[9 + j];
            }
            out[i] = acc;
            out[3 + i] = v[6 + i];
        }
        for i in 0..6 {
            let mut acc = self.jnx[(i, 0)] * v[0];
            for j in 1..6 {
                acc += self.jnx[(i, j)] * v[j];
            }
            for j in 0..6 {
                acc += self.jnn[(i, j)] * v[6 + j];
            }
            out[6 + i] = acc;
        }
        out
    }

    /// The full 12x12 matrix (for tests and diagnostics).
    pub fn matrix12(&self) -> SMatrix<f64, 12, 12> {
        let mut j = SMatrix::<f64, 12, 12>::zeros();
        j.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.rot_skew_v);
        j.fixed_view_mut::<3, 3>(0, 9).copy_from(&self.rot);
        j.fixed_view_mut::<3, 3>(3, 6).copy_from(&Matrix3::identity());
        j.fixed_view_mut::<6, 6>(6, 0).copy_from(&self.jnx);
        j.fixed_view_mut::<6, 6>(6, 6).copy_from(&self.jnn);
        j
    }
}

/// W = I - a J for the 12 tangent components, factored through its 6x6 Schur complement.
///
/// With the blocks of [`ContactJacobian`] (Jxx nilpotent: Jxx^2 = 0), eliminating
/// dx = (I + a Jxx)(bx + a Jxnu dnu) leaves
///   S dnu = bnu + a P bx,  S = I - a Jnunu - a^2 P Jxnu,  P = Jnux (I + a Jxx),
/// a 6x6 LU instead of a 12x12 one (the 12x12 factorisation and its three solves were a sixth
/// of the integrator's time). The products with Jxx and Jxnu are written out by blocks, as
/// they are rotations, identities and zeros.
pub(super) struct RosenbrockMatrix {
    a: f64,
    rot: Matrix3<f64>,
    rot_skew_v: Matrix3<f64>,
    p: SMatrix<f64, 6, 6>,
    lu: nalgebra::LU<f64, nalgebra::U6, nalgebra::U6>,
}

impl RosenbrockMatrix {
    pub(super) fn new(jac: &ContactJacobian, a: f64) -> Self {
        // P = Jnux + a Jnux Jxx: Jxx only has the (pos, ang) block -R [v]x.
        let mut p = jac.jnx;
        let jnx_pos: SMatrix<f64, 6, 3> = jac.jnx.fixed_view::<6, 3>(0, 0).into();
        let ang_cols: SMatrix<f64, 6, 3> = jac.jnx.fixed_view::<6, 3>(0, 3) + jnx_pos * jac.rot_skew_v * a;
        p.fixed_view_mut::<6, 3>(0, 3).copy_from(&ang_cols);
        // P Jxnu = [P_ang | P_pos R] (Jxnu: d ang / d w = I, d pos / d v = R).
        let mut pj = SMatrix::<f64, 6, 6>::zeros();
        pj.fixed_view_mut::<6, 3>(0, 0).copy_from(&ang_cols);
        pj.fixed_view_mut::<6, 3>(0, 3).copy_from(&(jnx_pos * jac.rot));
        let schur = SMatrix::<f64, 6, 6>::identity() - jac.jnn * a - pj * (a * a);
        RosenbrockMatrix { a, rot: jac.rot, rot_skew_v: jac.rot_skew_v, p, lu: schur.lu() }
    }

    pub(super) fn solve(&self, b: &SVector<f64, 12>) -> Option<SVector<f64, 12>> {
        let bx: SVector<f64, 6> = b.fixed_rows::<6>(0).into();
        let bn: SVector<f64, 6> = b.fixed_rows::<6>(6).into();
        let dn = self.lu.solve(&(bn + self.p * bx * self.a))?;
        // y = bx + a Jxnu dn,  dx = y + a Jxx y.
        let dn_w: Vector3<f64> = dn.fixed_rows::<3>(0).into();
        let dn_v: Vector3<f64> = dn.fixed_rows::<3>(3).into();
        let y_ang = Vector3::new(bx[3], bx[4], bx[5]) + dn_w * self.a;
        let y_pos = Vector3::new(bx[0], bx[1], bx[2]) + self.rot * dn_v * self.a;
        let dx_pos = y_pos + self.rot_skew_v * y_ang * self.a;
        let mut out = SVector::<f64, 12>::zeros();
        out.fixed_rows_mut::<3>(0).copy_from(&dx_pos);
        out.fixed_rows_mut::<3>(3).copy_from(&y_ang);
        out.fixed_rows_mut::<6>(6).copy_from(&dn);
        Some(out)
    }
}
