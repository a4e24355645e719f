//! Bindings of softgrasp_core::forces.
