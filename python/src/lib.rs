//! # swarmslam_py — the native module `swarmslam._swarmslam`
//!
//! PyO3 0.30 bindings of `swarmslam_envs`, built by maturin into the Python package
//! `swarmslam` (`python/python/swarmslam/`), which is the public API: `SwarmslamEnv`,
//! `SwarmslamVectorEnv`, `run_scenario`, `sweep`. This crate stays mechanical: argument
//! conversion, GIL release around simulation (`Python::detach`), observations written into
//! NumPy arrays the Python side preallocates, and Rust errors mapped onto the exception tree of
//! `swarmslam.errors` (the table is in `src/errors.rs`).
//!
//! Nothing a Python caller passes can panic: shapes, lengths, types and values are checked and
//! reported as exceptions before any Rust code that would assert on them runs.
//!
//! Build and test: `cd python && maturin develop --release && pytest tests` (or
//! `scripts/test.sh`). The crate is a workspace member but not a default member, so plain
//! `cargo test` needs no Python.

mod action;
mod env;
mod errors;
mod export;
mod info;
mod obs;
mod options;
mod overrides;
mod py_estimator;
mod records;
mod replay;
mod reset_options;
mod run;
mod tasks;
mod vec_env;

use pyo3::prelude::*;

/// The native module. Its classes and functions are documented in `_swarmslam.pyi`.
#[pymodule]
fn _swarmslam(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<tasks::TaskInfo>()?;
    m.add_class::<tasks::TaskParam>()?;
    m.add_class::<tasks::ObsField>()?;
    m.add_function(wrap_pyfunction!(tasks::registered_tasks, m)?)?;
    m.add_class::<env::Env>()?;
    m.add_class::<vec_env::VecEnv>()?;
    m.add_class::<py_estimator::Context>()?;
    m.add_class::<py_estimator::Frame>()?;
    m.add_function(wrap_pyfunction!(run::scenario_info, m)?)?;
    m.add_function(wrap_pyfunction!(run::run_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(run::run_trial, m)?)?;
    m.add_function(wrap_pyfunction!(run::summarize, m)?)?;
    m.add_function(wrap_pyfunction!(export::export, m)?)?;
    m.add_function(wrap_pyfunction!(replay::replay, m)?)?;
    Ok(())
}
