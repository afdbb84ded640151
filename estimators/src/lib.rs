//! estimators crate (being built).
