//! Bindings of softgrasp_core::sweep.
