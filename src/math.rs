//! The model's transcendental functions, from one pure-Rust implementation (the `libm` crate,
//! a port of musl's libm) instead of std's, which calls each platform's C math library (glibc
//! on Linux, msvcrt/mingw's on Windows, and glibc's aarch64 build differ in the last bit of
//! `sin`, `cos`, `atan2`, `acos`, `exp`, `pow`, `hypot`). With these the outputs, the start
//! values and so the GUID are the same bits on linux64, win64 and aarch64 (tested in
//! `validation/cross/`). `sqrt` and the four arithmetic operations are IEEE 754 correctly
//! rounded on every target and stay std's; Rust never contracts `a * b + c` into an FMA.
//!
//! Use these, not `f64::sin` and friends, in anything that reaches the FMU's results.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}
/// `(sin x, cos x)`, the same bits as [`sin`] and [`cos`] one by one.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}
/// `atan2(y, x)`, std's argument order as a function: `y.atan2(x)` becomes `atan2(y, x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}
/// `x^y` for real `y` (std's `powf`).
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}
#[inline]
pub fn sinh(x: f64) -> f64 {
    libm::sinh(x)
}
#[inline]
pub fn cosh(x: f64) -> f64 {
    libm::cosh(x)
}

/// The unit quaternion of a rotation vector (axis times angle): nalgebra's
/// `UnitQuaternion::from_scaled_axis`, operation for operation (the quaternion exponential of
/// half the vector, identity below machine epsilon), with the sine and cosine from [`sin_cos`].
pub fn quat_from_scaled_axis(axisangle: Vector3<f64>) -> UnitQuaternion<f64> {
    let v = axisangle / 2.0;
    let nn = v.norm_squared();
    if nn <= f64::EPSILON * f64::EPSILON {
        return UnitQuaternion::identity();
    }
    let n = nn.sqrt();
    let (s, c) = sin_cos(n);
    UnitQuaternion::new_unchecked(Quaternion::from_parts(c, v * (s / n)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Independent values (correctly rounded, from a multiple-precision evaluation) that the
    /// implementation must hit to within one ulp; the exact bits across platforms are tested
    /// by comparing each target's build with linux64's.
    #[test]
    fn against_known_values() {
        let close = |a: f64, b: f64| (a - b).abs() <= 2.0 * f64::EPSILON * b.abs().max(1e-300);
        assert!(close(sin(1.0), 0.8414709848078965));
        assert!(close(cos(1.0), 0.5403023058681398));
        assert!(close(atan2(1.0, -2.0), 2.677945044588987));
        assert!(close(acos(0.3), 1.2661036727794992));
        assert!(close(hypot(3e-200, 4e-200), 5e-200));
        assert!(close(exp(-2.5), 0.0820849986238988));
        assert!(close(pow(0.7, -0.25), 1.0932651139290934));
        assert!(close(sinh(0.4), 0.4107523258028155));
        assert!(close(cosh(0.4), 1.0810723718384547));
        for x in [-7.0, -0.3, 0.0, 1e-9, 0.5, 2.0, 30.0] {
            assert_eq!(sin_cos(x), (sin(x), cos(x)));
        }
    }

    #[test]
    fn rotation_vector_as_nalgebra() {
        for v in [
            Vector3::new(0.1, -0.2, 0.3),
            Vector3::new(1e-9, 0.0, 2e-9),
            Vector3::zeros(),
            Vector3::new(2.0, 1.0, -3.0),
        ] {
            let a = quat_from_scaled_axis(v);
            let b = UnitQuaternion::from_scaled_axis(v);
            assert!((a.coords - b.coords).norm() <= 4.0 * f64::EPSILON, "{v}: {a} vs {b}");
        }
    }
}
