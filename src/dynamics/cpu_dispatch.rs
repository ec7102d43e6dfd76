//! Runtime CPU dispatch of the dynamics sweep, written out: the one place that checks the CPU's
//! features and the one place (with the FFI modules) allowed `unsafe`, for the calls into the
//! clones compiled with `#[target_feature]`.
//!
//! Why a clone at all: the sweep runs the three legs as lanes of four f64. In the baseline
//! x86-64 build (SSE2) each lane vector takes two registers and the sweep runs out of the 16
//! SSE registers and spills (1,374 of the baseline sweep's 4,091 instructions moved lanes to and
//! from the stack); compiled for AVX2 each lane is one 256-bit register. FMA is not enabled in
//! the clone, and Rust never contracts `a * b + c`, so every clone gives the baseline's bits
//! (`sweep_tests.rs` runs each path on the same inputs and compares them to the bit).
//!
//! Which path runs is decided once per process: the CPU's best unless the environment variable
//! [`PATH_VARIABLE`] names one. That is for measurements: instruction counts depend on the
//! path, and the cost guard (`validation/cost_guard.py`) counts each path it can run under
//! callgrind against its own committed figure. A forced path the CPU lacks is not taken (that
//! would be undefined behaviour): the baseline runs instead, and [`path`] says so.

#![allow(unsafe_code)]

use super::sweep::{HeldBranches, in_lanes, sliding_in_lanes};
use super::{BaseState, DynamicsResult};
use crate::ground::Ground;
use crate::ik::JointMotion;
use crate::model::Model;
use std::sync::OnceLock;
use wide::f64x4;

/// The environment variable that forces a path: `baseline` or `avx2` (anything else, or unset:
/// the CPU's best).
pub const PATH_VARIABLE: &str = "TRIWHEEL_CPU_PATH";

/// A compiled instance of the sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CpuPath {
    /// The target's baseline (x86-64: SSE2; every other target) with wide's f64x4 lanes.
    Baseline,
    /// x86-64 with AVX2 (no FMA): the [`A4`] lanes, one register each.
    Avx2,
}

impl CpuPath {
    /// The name [`PATH_VARIABLE`] takes.
    pub fn name(self) -> &'static str {
        match self {
            CpuPath::Baseline => "baseline",
            CpuPath::Avx2 => "avx2",
        }
    }

    /// Whether this CPU can run the path.
    pub fn available(self) -> bool {
        match self {
            CpuPath::Baseline => true,
            CpuPath::Avx2 => avx2_detected(),
        }
    }

    /// Every path this CPU can run, the baseline first.
    pub fn all_available() -> Vec<CpuPath> {
        [CpuPath::Baseline, CpuPath::Avx2].into_iter().filter(|p| p.available()).collect()
    }
}

#[cfg(target_arch = "x86_64")]
fn avx2_detected() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

#[cfg(not(target_arch = "x86_64"))]
fn avx2_detected() -> bool {
    false
}

/// The path this process runs: [`PATH_VARIABLE`]'s if the CPU has it, otherwise the best the
/// CPU has (decided at the first call and kept).
pub fn path() -> CpuPath {
    static CHOSEN: OnceLock<CpuPath> = OnceLock::new();
    *CHOSEN.get_or_init(|| {
        let forced = match std::env::var(PATH_VARIABLE).as_deref() {
            Ok("baseline") => Some(CpuPath::Baseline),
            Ok("avx2") => Some(CpuPath::Avx2),
            _ => None,
        };
        match forced {
            Some(p) if p.available() => p,
            Some(_) => CpuPath::Baseline,
            None if CpuPath::Avx2.available() => CpuPath::Avx2,
            None => CpuPath::Baseline,
        }
    })
}

/// The sweep with the three legs in lanes, on this process's [`path`].
pub(super) fn lanes<const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    held: Option<&HeldBranches>,
) -> DynamicsResult {
    lanes_on::<BOOKKEEPING, HEIGHT_ACC>(path(), model, ground, base, joints, held)
}

/// The sweep on a given path; a path the CPU lacks runs the baseline (see [`path`]).
pub(super) fn lanes_on<const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
    on: CpuPath,
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    held: Option<&HeldBranches>,
) -> DynamicsResult {
    #[cfg(target_arch = "x86_64")]
    if on == CpuPath::Avx2 && CpuPath::Avx2.available() {
        // SAFETY: the clone only needs AVX2, and the CPU has it (checked just above; the
        // detection caches its answer, so this costs a load).
        return unsafe { avx2::lanes::<BOOKKEEPING, HEIGHT_ACC>(model, ground, base, joints, held) };
    }
    let _ = on;
    in_lanes::<f64x4, BOOKKEEPING, HEIGHT_ACC>(model, ground, base, joints, held)
}

/// The sliding branch's sweeps in lanes (the forward pass shared), on this process's [`path`].
pub(super) fn sliding_lanes<const BOOKKEEPING: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    free: &HeldBranches,
    sliding: &[usize],
) -> [DynamicsResult; 4] {
    sliding_lanes_on::<BOOKKEEPING>(path(), model, ground, base, joints, free, sliding)
}

/// [`sliding_lanes`] on a given path; a path the CPU lacks runs the baseline.
pub(super) fn sliding_lanes_on<const BOOKKEEPING: bool>(
    on: CpuPath,
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    free: &HeldBranches,
    sliding: &[usize],
) -> [DynamicsResult; 4] {
    #[cfg(target_arch = "x86_64")]
    if on == CpuPath::Avx2 && CpuPath::Avx2.available() {
        // SAFETY: as in `lanes_on`, the CPU has AVX2, all the clone needs.
        return unsafe { avx2::sliding_lanes::<BOOKKEEPING>(model, ground, base, joints, free, sliding) };
    }
    let _ = on;
    sliding_in_lanes::<f64x4, BOOKKEEPING>(model, ground, base, joints, free, sliding)
}

/// The AVX2 clones: the sweep inlined (`#[inline(always)]` all the way down to the lane
/// arithmetic) into functions compiled with AVX2 enabled, with the one-register lanes.
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;
    use crate::lanes::A4;

    #[target_feature(enable = "avx2")]
    pub(super) fn lanes<const BOOKKEEPING: bool, const HEIGHT_ACC: bool>(
        model: &Model,
        ground: &Ground,
        base: &BaseState,
        joints: &[JointMotion; 3],
        held: Option<&HeldBranches>,
    ) -> DynamicsResult {
        in_lanes::<A4, BOOKKEEPING, HEIGHT_ACC>(model, ground, base, joints, held)
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn sliding_lanes<const BOOKKEEPING: bool>(
        model: &Model,
        ground: &Ground,
        base: &BaseState,
        joints: &[JointMotion; 3],
        free: &HeldBranches,
        sliding: &[usize],
    ) -> [DynamicsResult; 4] {
        sliding_in_lanes::<A4, BOOKKEEPING>(model, ground, base, joints, free, sliding)
    }
}
