//! The gait's choice parameters that need more than a line of explanation. Separate from the
//! parameter structs so that the module root stays within its size.

use serde::{Deserialize, Serialize};

named_enum! {
    /// Whether the swing foot hands its load to the stance feet before it lifts.
    #[derive(Default)]
    pub enum Handover, names in HANDOVER_CHOICES {
        /// Default. The foot gives its share of the horizontal ground force to the stance feet
        /// over the 0.12 s before it lifts and starts forward only once the rim is clear of the
        /// ground (20 ms after the liftoff): the lifting leg's hip torque does not jump at the
        /// liftoff (a deliberate difference from the paper, docs/model.md).
        #[default]
        On = "on",
        /// The paper's walking algorithm: push-off, then liftoff under load, then carried
        /// forward. The foot keeps its share of the horizontal force to the liftoff and starts
        /// forward with the push-off, so the rim leaves the ground dragging and the lifting
        /// leg's three torques jump there as in the paper's Fig. 6.
        Off = "off",
    }
}
