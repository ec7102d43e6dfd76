//! The FMU instance, common to both standards: everything an FMI 2.0 or FMI 3.0 host reaches
//! through the C ABI, in safe Rust, with the standard's differences named in [`Standard`].
//! `src/fmi2/` and `src/fmi3/` are the two C ABIs over it (pointers in, statuses out) and
//! their modelDescription writers; neither knows the model, only [`Instance`] and the
//! [`variables`] table (the instance knows only [`Simulation`](crate::Simulation)).
//!
//! - [`variables`]: the one table of variables everything else is derived from;
//!   [`value_references`]: their committed, append-only numbers.
//! - [`state_machine`]: which call is legal in which state, one table per standard.
//! - [`logger`]: messages to the host, by category.
//! - [`instance`]: the behaviour of one instance.
//! - [`snapshot`]: an FMU state in memory; [`state_format`]: its bytes; [`state_checks`]: what a
//!   deserialized FMU state must satisfy before it is used (the simulation's part is
//!   [`Simulation::check_saved`](crate::Simulation::check_saved)).

pub mod instance;
pub mod logger;
pub mod snapshot;
pub mod standard;
pub mod state_checks;
pub mod state_format;
pub mod state_machine;
pub mod units;
pub mod value_references;
pub mod variables;

pub use instance::Instance;
pub use standard::Standard;

/// The model identifier: the binaries' file name, in both archives.
pub const MODEL_IDENTIFIER: &str = "TriWheel";
pub const MODEL_NAME: &str = "TriWheel";
/// The model's description in both modelDescription.xml files.
pub const DESCRIPTION: &str = "Walking-mode dynamics of a three-point wheel-legged robot (Antonov & Vorotnikov 2017): prescribed joint motion from a built-in gait, \
             body/foot pose targets or joint-angle targets, floating-base Newton-Euler dynamics with penalty ground contact; outputs joint load torques, \
             platform motion, contact forces and energies.";
