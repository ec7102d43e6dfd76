//! FMI 2.0 Co-Simulation export (the only `unsafe` code of the crate lives in [`ffi`]:
//! `ffi.rs` and its submodules in `ffi/`).
//!
//! - [`variables`]: the one table of variables everything else is derived from.
//! - [`state_machine`]: which call is legal in which state.
//! - [`logger`]: messages to the host, by category.
//! - [`instance`]: the behaviour of one instance, safe Rust; [`resource_uri`]: the resource
//!   location it is given, as a directory.
//! - [`snapshot`]: an FMU state in memory; [`state_format`]: its bytes; [`state_checks`]: what a
//!   deserialized FMU state must satisfy before it is used (the simulation's part is
//!   [`Simulation::check_saved`](crate::Simulation::check_saved)).
//! - [`description`]: modelDescription.xml from the table.
//! - [`abi`]: the C types, checked against the standard headers; [`ffi`]: the exported C functions
//!   (the FMU-state and the Co-Simulation ones in its submodules).

pub mod abi;
pub mod description;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod resource_uri;
pub mod snapshot;
pub mod state_checks;
pub mod state_format;
pub mod state_machine;
pub mod variables;

pub use description::{MODEL_IDENTIFIER, model_description_xml};
