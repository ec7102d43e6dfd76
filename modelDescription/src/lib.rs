//! placeholder replaced by the model-description work
