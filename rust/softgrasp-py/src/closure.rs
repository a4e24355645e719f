//! Bindings of softgrasp_core::closure.
