//! Localisation against a prior map (P3, docs/estimators.md#localisation-against-reference-scans): the reference-scan database,
//! its scan similarity with rotation search and per-step cache, Monte Carlo localisation (`mcl`)
//! and the dynamic PSO location tracker (`dpso_tracker`); and `amcl`, the AMCL-grade particle
//! filter on the occupancy map.

pub mod amcl;
mod dpso_config;
mod dpso_tracker;
mod kd_tree;
mod mcl;
mod reference_db;
mod similarity;
mod similarity_cache;

pub use amcl::{Amcl, AmclConfig};
pub use dpso_config::DpsoConfig;
pub use dpso_tracker::{DpsoTracker, TrackerMode};
pub use kd_tree::KdTree2;
pub use mcl::{MCL_WEIGHT_FLOOR, Mcl, MclConfig, MclMotion};
pub use reference_db::{
    M_BAD_FALLBACK, M_BAD_MAX_PAIRS, M_BAD_MIN_DISTANCE, M_BAD_MIN_PAIRS, ReferenceDb,
    SEARCH_MARGIN,
};
pub use similarity::{ScanMatcher, Similarity, SimilarityParams};
pub use similarity_cache::SimilarityCache;
