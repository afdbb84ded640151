//! envs crate (being built).
