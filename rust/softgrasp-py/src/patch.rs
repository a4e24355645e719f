//! Bindings of softgrasp_core::patch.
