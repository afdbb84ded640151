//! [`ARRAYS`]: every array of a trial's `.npz`, with its type, shape, unit and meaning. The one
//! description of the format: `log.json` carries it, and docs/log_format.md must name each array
//! (a test checks).

/// One array of a trial file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArraySpec {
    /// Its name in the `.npz` (`z["name"]` in numpy).
    pub name: &'static str,
    /// numpy dtype.
    pub dtype: &'static str,
    /// Shape in terms of `S` (control steps), `L` (landmark observation steps), `M` (landmark
    /// observations), `K` (scans), `B` (beams), `Q` (methane samples), `R` (reference scans), `H`,
    /// `W` (occupancy rows and columns).
    pub shape: &'static str,
    /// Unit of the values.
    pub unit: &'static str,
    /// What it holds, and whether an estimator may read it.
    pub meaning: &'static str,
}

const fn spec(
    name: &'static str,
    dtype: &'static str,
    shape: &'static str,
    unit: &'static str,
    meaning: &'static str,
) -> ArraySpec {
    ArraySpec {
        name,
        dtype,
        shape,
        unit,
        meaning,
    }
}

/// The arrays of `trial-NNN.npz`, in the order they are written. The last three exist only when
/// the scenario has what they hold.
pub const ARRAYS: &[ArraySpec] = &[
    spec("step", "uint64", "(S,)", "-", "control-step index, from 0"),
    spec("t", "float64", "(S,)", "s", "time at the end of the step"),
    spec("dt", "float64", "(S,)", "s", "length of the step"),
    spec(
        "control",
        "float64",
        "(S, 2)",
        "m/s, rad/s (bicycle: m/s, rad)",
        "the noisy odometry / control reading (v, w) of the step, what estimators predict with",
    ),
    spec(
        "truth",
        "float64",
        "(S, 3)",
        "m, m, rad",
        "TRUTH: the true robot pose (x, y, theta) after the step; for evaluation only",
    ),
    spec(
        "truth_initial",
        "float64",
        "(3,)",
        "m, m, rad",
        "TRUTH: the true pose before step 0",
    ),
    spec(
        "landmark_frames",
        "uint64",
        "(L,)",
        "-",
        "indices of the steps that carry a landmark observation set (possibly empty)",
    ),
    spec(
        "landmark_frame",
        "uint64",
        "(M,)",
        "-",
        "step index of each landmark observation",
    ),
    spec(
        "landmark_range",
        "float64",
        "(M,)",
        "m",
        "measured range from the sensor",
    ),
    spec(
        "landmark_bearing",
        "float64",
        "(M,)",
        "rad",
        "measured bearing in the sensor frame",
    ),
    spec(
        "landmark_id",
        "int64",
        "(M,)",
        "-",
        "the true landmark id (-1 for clutter); known-association estimators only",
    ),
    spec(
        "scan_frame",
        "uint64",
        "(K,)",
        "-",
        "step index of each lidar scan",
    ),
    spec(
        "scan_ranges",
        "float64",
        "(K, B)",
        "m",
        "ranges per beam (inf: no return, dropout or out of range); beam j at angle_min + j * angle_increment",
    ),
    spec(
        "methane_frame",
        "uint64",
        "(Q,)",
        "-",
        "step index of each methane sample",
    ),
    spec(
        "methane",
        "float64",
        "(Q,)",
        "mg/m^3",
        "measured methane concentration",
    ),
    spec(
        "reference_pose",
        "float64",
        "(R, 3)",
        "m, m, rad",
        "the reference-scan database (P3's prior map, when an estimator needs one): pose of each reference scan",
    ),
    spec(
        "reference_ranges",
        "float64",
        "(R, B)",
        "m",
        "the reference scans (inf: invalid)",
    ),
    spec(
        "occupancy",
        "uint8",
        "(H, W)",
        "-",
        "the floor plan (amcl's prior map): 0 free, 1 surface, 2 inside a solid; row j is y, column i is x",
    ),
];
