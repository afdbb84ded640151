//! No code. This crate exists for its `Cargo.toml`: it depends on the packages that the workspace
//! build and the Python extension's build would otherwise compile with different features, naming
//! the workspace's features, so that `maturin develop` reuses the artifacts of `cargo nextest run`.
//! See `scripts/check_features.sh`.
