//! [`read_trial`]: one `trial-NNN.npz` back into the frames, truth and reference-scan database
//! it was written from ([`super::trial_file::write_trial`]'s inverse), bit for bit.

use super::LogError;
use super::npz_read::{Array, NpzReader};
use std::io::{Read, Seek};
use std::path::Path;
use std::sync::Arc;
use swarmslam_core::{
    Control, LandmarkObservations, LidarScan, Pose2, RangeBearing, ScanLayout, SensorFrame, TrueIds,
};
use swarmslam_estimators::localisation::ReferenceDb;

/// One trial of an export, read back.
#[derive(Clone, Debug)]
pub struct TrialLog {
    /// The frames, in step order: what the estimators of the live trial were stepped on.
    pub frames: Vec<SensorFrame>,
    /// TRUTH: the true pose after each frame.
    pub truth: Vec<Pose2>,
    /// TRUTH: the true pose before the first frame.
    pub truth_initial: Pose2,
    /// The reference-scan database, if the archive holds one.
    pub reference_db: Option<ReferenceDb>,
}

/// Reads the archive at `path`; `lidar` is the beam layout of the scenario's lidar (`None`
/// without one), which every scan of the archive must fit.
///
/// # Errors
/// [`LogError::Io`] if it cannot be opened, [`LogError::Malformed`] for anything that does not
/// match the format (a missing or mis-shaped array, an index past the last step, scans without a
/// lidar, ...).
pub fn read_trial(path: &Path, lidar: Option<&Arc<ScanLayout>>) -> Result<TrialLog, LogError> {
    let mut z = NpzReader::open(path)?;
    decode_trial(&mut z, path, lidar)
}

/// [`read_trial`] on an open archive.
pub(crate) fn decode_trial<R: Read + Seek>(
    z: &mut NpzReader<R>,
    path: &Path,
    lidar: Option<&Arc<ScanLayout>>,
) -> Result<TrialLog, LogError> {
    let bad = |message: String| LogError::Malformed {
        path: path.to_owned(),
        message,
    };
    let step = z.read::<u64>("step")?.data;
    let s = step.len();
    let per_step = |a: &Array<f64>, name: &str, width: usize| {
        if a.data.len() == s * width {
            Ok(())
        } else {
            Err(bad(format!("`{name}` has {} rows, `step` {s}", a.shape[0])))
        }
    };
    let t = z.read::<f64>("t")?;
    per_step(&t, "t", 1)?;
    let dt = z.read::<f64>("dt")?;
    per_step(&dt, "dt", 1)?;
    let control = z.read::<f64>("control")?;
    per_step(&control, "control", 2)?;
    let truth = z.read::<f64>("truth")?;
    per_step(&truth, "truth", 3)?;
    let initial = z.read::<f64>("truth_initial")?.data;
    let mut frames: Vec<SensorFrame> = (0..s)
        .map(|i| SensorFrame {
            step: step[i],
            t: t.data[i],
            dt: dt.data[i],
            control: Control::new(control.data[2 * i], control.data[2 * i + 1]),
            ..SensorFrame::default()
        })
        .collect();
    let index = |name: &str, i: u64| -> Result<usize, LogError> {
        usize::try_from(i)
            .ok()
            .filter(|&i| i < s)
            .ok_or_else(|| bad(format!("`{name}` names step {i}, the log has {s}")))
    };

    for i in z.read::<u64>("landmark_frames")?.data {
        frames[index("landmark_frames", i)?].landmarks = Some(LandmarkObservations::default());
    }
    let obs_frame = z.read::<u64>("landmark_frame")?.data;
    let range = z.read::<f64>("landmark_range")?.data;
    let bearing = z.read::<f64>("landmark_bearing")?.data;
    let id = z.read::<i64>("landmark_id")?.data;
    let m = obs_frame.len();
    if range.len() != m || bearing.len() != m || id.len() != m {
        return Err(bad("the landmark_* arrays differ in length".into()));
    }
    for k in 0..m {
        let i = index("landmark_frame", obs_frame[k])?;
        let true_id = match id[k] {
            -1 => TrueIds::CLUTTER,
            n => u32::try_from(n)
                .ok()
                .filter(|&n| n != TrueIds::CLUTTER)
                .ok_or_else(|| bad(format!("landmark id {n}")))?,
        };
        let Some(obs) = frames[i].landmarks.as_mut() else {
            return Err(bad(format!(
                "observation {k} is on step {i}, which is not in `landmark_frames`"
            )));
        };
        obs.z.push(RangeBearing {
            range: range[k],
            bearing: bearing[k],
        });
        obs.ids.buffer_mut().push(true_id);
    }

    let scan_frame = z.read::<u64>("scan_frame")?.data;
    let ranges = z.read::<f64>("scan_ranges")?;
    if !scan_frame.is_empty() || ranges.shape[0] != 0 {
        let Some(layout) = lidar else {
            return Err(bad("the log has scans but the scenario no lidar".into()));
        };
        if ranges.shape != [scan_frame.len(), layout.beams] {
            return Err(bad(format!(
                "`scan_ranges` is {:?}, expected [{}, {}]",
                ranges.shape,
                scan_frame.len(),
                layout.beams
            )));
        }
        for (&i, row) in scan_frame
            .iter()
            .zip(ranges.data.chunks_exact(layout.beams.max(1)))
        {
            frames[index("scan_frame", i)?].lidar = Some(LidarScan {
                layout: layout.clone(),
                ranges: row.to_vec(),
            });
        }
    }

    let methane_frame = z.read::<u64>("methane_frame")?.data;
    let methane = z.read::<f64>("methane")?.data;
    if methane.len() != methane_frame.len() {
        return Err(bad("`methane` and `methane_frame` differ in length".into()));
    }
    for (&i, &c) in methane_frame.iter().zip(&methane) {
        frames[index("methane_frame", i)?].methane = Some(c);
    }

    let reference_db = if z.has("reference_pose") {
        let Some(layout) = lidar else {
            return Err(bad(
                "the log has reference scans but the scenario no lidar".into()
            ));
        };
        let poses = z.read::<f64>("reference_pose")?;
        let scans = z.read::<f64>("reference_ranges")?;
        let r = poses.shape[0];
        if scans.shape != [r, layout.beams] {
            return Err(bad(format!(
                "`reference_ranges` is {:?}, expected [{r}, {}]",
                scans.shape, layout.beams
            )));
        }
        let entries = poses
            .data
            .chunks_exact(3)
            .zip(scans.data.chunks_exact(layout.beams.max(1)))
            .map(|(p, row)| (pose(p), row.to_vec()))
            .collect();
        Some(
            ReferenceDb::new(layout.clone(), entries)
                .map_err(|e| bad(format!("reference scans: {e}")))?,
        )
    } else {
        None
    };
    Ok(TrialLog {
        frames,
        truth: truth.data.chunks_exact(3).map(pose).collect(),
        truth_initial: pose(&initial),
        reference_db,
    })
}

/// The pose of a row `[x, y, θ]` (checked to be 3 long by the array's description).
fn pose(row: &[f64]) -> Pose2 {
    match row {
        [x, y, theta] => Pose2::new(*x, *y, *theta),
        _ => Pose2::default(),
    }
}
