//! The number types that the dynamics sweep and the closed-form IK are written over, once:
//! `f64` for one leg and [`Ln`] for the three legs side by side in SIMD lanes (leg 1, 2, 3 and
//! an idle fourth lane). Every operation is one IEEE 754 operation lane by lane, nothing fused,
//! so an algorithm instantiated with either gives each leg the same bits, and there is no second
//! copy of the algorithm to keep equal to the first (the tests compare the two instances).
//!
//! A leaf module (only `nalgebra`, `wide` and the spatial types): the model caches its legs'
//! constants in these types and the sweep and the IK read them without importing back.
//! `lanes/algebra.rs` holds the vectors, motions, forces, inertias and joint transforms over a
//! number type.

use std::ops::{Add, Div, Mul, Neg, Sub};
use wide::f64x4;

pub mod algebra;

/// What the closed-form IK and the sweep compute with: the four operations, negation and the
/// square root, all correctly rounded, and constants.
pub trait Arith:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    fn splat(x: f64) -> Self;
    fn sqrt(self) -> Self;
}

impl Arith for f64 {
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
}

/// A number for each of `LEGS` consecutive legs: what the sweep's per-leg quantities are. The
/// sweep runs the robot as `PACKS` = 3 / `LEGS` such packs, each leg's arithmetic the same
/// whatever the pack, so that the packs' results are the same bits.
pub trait Legs: Arith + Default + PartialEq + std::fmt::Debug {
    /// How many legs one number holds: 1 for `f64`, 3 for the lanes.
    const LEGS: usize;
    /// How many such numbers make up the robot's three legs.
    const PACKS: usize = 3 / Self::LEGS;
    /// One `X` per pack: an array of three for `f64`, a plain `X` for the lanes (one pack, so
    /// the sweep's state is plain locals there, which LLVM keeps out of memcpy; an array of one
    /// was copied around with it).
    type Packs<X: Copy>: Copy;
    /// The packs' `f(p)`, p = 0, 1, .. in order.
    fn packs<X: Copy>(f: impl FnMut(usize) -> X) -> Self::Packs<X>;
    /// Pack p's `X` (p < `PACKS`).
    fn pack<X: Copy>(packs: &Self::Packs<X>, p: usize) -> &X;
    fn pack_mut<X: Copy>(packs: &mut Self::Packs<X>, p: usize) -> &mut X;
    /// The number whose leg k is `f(k)`, k < `LEGS` (`f` is called for those legs only).
    fn gather(f: impl Fn(usize) -> f64) -> Self;
    /// The legs' values: the first `LEGS` entries (the rest are zero).
    fn lanes(self) -> [f64; 3];
}

impl Legs for f64 {
    const LEGS: usize = 1;
    type Packs<X: Copy> = [X; 3];
    #[inline(always)]
    fn packs<X: Copy>(mut f: impl FnMut(usize) -> X) -> [X; 3] {
        [f(0), f(1), f(2)]
    }
    #[inline(always)]
    fn pack<X: Copy>(packs: &[X; 3], p: usize) -> &X {
        &packs[p]
    }
    #[inline(always)]
    fn pack_mut<X: Copy>(packs: &mut [X; 3], p: usize) -> &mut X {
        &mut packs[p]
    }
    #[inline(always)]
    fn gather(f: impl Fn(usize) -> f64) -> f64 {
        f(0)
    }
    #[inline(always)]
    fn lanes(self) -> [f64; 3] {
        [self, 0.0, 0.0]
    }
}

/// A number type whose values convert to `T`'s, leg by leg and exactly: `f64` to itself, a lane
/// backend to another (the model keeps its lanes in one, the AVX2 clone computes in another).
pub trait Cast<T>: Copy {
    fn to(self) -> T;
}

impl Cast<f64> for f64 {
    #[inline(always)]
    fn to(self) -> f64 {
        self
    }
}

impl<R: Lane, S: Lane> Cast<Ln<S>> for Ln<R> {
    #[inline(always)]
    fn to(self) -> Ln<S> {
        self.cast()
    }
}

/// What a lane vector of the four legs' numbers (lane 3 idle) must do: IEEE 754 arithmetic lane
/// by lane, nothing fused, so every backend gives the same bits.
pub trait Lane:
    Copy
    + Default
    + PartialEq
    + std::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn splat(x: f64) -> Self;
    fn from_array(a: [f64; 4]) -> Self;
    fn to_array(self) -> [f64; 4];
    fn sqrt(self) -> Self;
}

/// `wide`'s f64x4: two SSE2 registers on the baseline x86-64 target (plain 4-element arrays
/// stay scalar code there: 10.6k instructions per evaluation against the leg-by-leg sweep's
/// 10.1k), NEON pairs on aarch64.
impl Lane for f64x4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        f64x4::splat(x)
    }
    #[inline(always)]
    fn from_array(a: [f64; 4]) -> Self {
        f64x4::new(a)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        f64x4::to_array(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64x4::sqrt(self)
    }
}

/// Four numbers as a plain aligned array, operated on element by element: what the AVX2 clone
/// of the sweep uses (see `dynamics::sweep`). Compiled with AVX2 enabled, LLVM keeps each in
/// one 256-bit register (`wide` picks its representation when the crate is compiled, so its
/// f64x4 stays two 128-bit halves there); the operations are the same IEEE ones, so the results
/// are `f64x4`'s to the bit (a test compares the two).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C, align(32))]
pub struct A4([f64; 4]);

macro_rules! a4_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for A4 {
            type Output = A4;
            #[inline(always)]
            fn $f(self, o: A4) -> A4 {
                let (a, b) = (self.0, o.0);
                A4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}
a4_op!(Add, add, +);
a4_op!(Sub, sub, -);
a4_op!(Mul, mul, *);
a4_op!(Div, div, /);

impl Neg for A4 {
    type Output = A4;
    #[inline(always)]
    fn neg(self) -> A4 {
        A4(self.0.map(|x| -x))
    }
}

impl Lane for A4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        A4([x; 4])
    }
    #[inline(always)]
    fn from_array(a: [f64; 4]) -> Self {
        A4(a)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        self.0
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        A4(self.0.map(f64::sqrt))
    }
}

/// One number per leg (lane 3 idle) in the lane backend `R`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Ln<R>(R);

/// The lanes as the model stores them and the input stage computes with.
pub type L = Ln<f64x4>;

impl<R: Lane> Ln<R> {
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Ln(R::splat(x))
    }
    #[inline(always)]
    pub fn from_legs(f: impl Fn(usize) -> f64) -> Self {
        Ln(R::from_array([f(0), f(1), f(2), 0.0]))
    }
    /// The legs' values (lane 3 dropped).
    #[inline(always)]
    pub fn legs(self) -> [f64; 3] {
        let a = self.0.to_array();
        [a[0], a[1], a[2]]
    }
    /// The same numbers in another backend (all four lanes as they are).
    #[inline(always)]
    pub fn cast<S: Lane>(self) -> Ln<S> {
        Ln(S::from_array(self.0.to_array()))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<R: Lane> $tr for Ln<R> {
            type Output = Ln<R>;
            #[inline(always)]
            fn $f(self, o: Ln<R>) -> Ln<R> {
                Ln(self.0 $op o.0)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<R: Lane> Neg for Ln<R> {
    type Output = Ln<R>;
    #[inline(always)]
    fn neg(self) -> Ln<R> {
        Ln(-self.0)
    }
}

impl<R: Lane> Arith for Ln<R> {
    #[inline(always)]
    fn splat(x: f64) -> Ln<R> {
        Ln::splat(x)
    }
    #[inline(always)]
    fn sqrt(self) -> Ln<R> {
        Ln(self.0.sqrt())
    }
}

impl<R: Lane> Legs for Ln<R> {
    const LEGS: usize = 3;
    type Packs<X: Copy> = X;
    #[inline(always)]
    fn packs<X: Copy>(mut f: impl FnMut(usize) -> X) -> X {
        f(0)
    }
    #[inline(always)]
    fn pack<X: Copy>(packs: &X, _: usize) -> &X {
        packs
    }
    #[inline(always)]
    fn pack_mut<X: Copy>(packs: &mut X, _: usize) -> &mut X {
        packs
    }
    #[inline(always)]
    fn gather(f: impl Fn(usize) -> f64) -> Self {
        Ln::from_legs(f)
    }
    #[inline(always)]
    fn lanes(self) -> [f64; 3] {
        self.legs()
    }
}
