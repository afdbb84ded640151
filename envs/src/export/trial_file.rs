//! [`write_trial`]: one recorded trial as `trial-NNN.npz` (the arrays of [`super::ARRAYS`]).

use super::npz::NpzWriter;
use crate::rounds::Round;
use std::io::{self, Seek, Write};
use swarmslam_core::{OccupancyMap, Pose2, TrueIds};
use swarmslam_estimators::localisation::ReferenceDb;

fn pose_rows(poses: impl Iterator<Item = Pose2>) -> Vec<f64> {
    poses.flat_map(|p| [p.x, p.y, p.theta]).collect()
}

fn index(i: usize) -> u64 {
    u64::try_from(i).unwrap_or(u64::MAX)
}

/// Writes the frames and truth of `round`, the reference-scan database `reference` and the
/// occupancy map `occupancy` (when the trial has them) as an `.npz` archive into `out`.
///
/// # Errors
/// An I/O error of `out`.
pub(crate) fn write_trial<W: Write + Seek>(
    out: W,
    round: &Round,
    reference: Option<&ReferenceDb>,
    occupancy: Option<&OccupancyMap>,
) -> io::Result<W> {
    let frames = round.frames();
    let s = frames.len();
    let mut z = NpzWriter::new(out);
    z.add(
        "step",
        &[s],
        &frames.iter().map(|f| f.step).collect::<Vec<_>>(),
    )?;
    z.add("t", &[s], &frames.iter().map(|f| f.t).collect::<Vec<_>>())?;
    z.add("dt", &[s], &frames.iter().map(|f| f.dt).collect::<Vec<_>>())?;
    let control: Vec<f64> = frames
        .iter()
        .flat_map(|f| [f.control.v, f.control.w])
        .collect();
    z.add("control", &[s, 2], &control)?;
    z.add("truth", &[s, 3], &pose_rows(round.truth().iter().copied()))?;
    z.add(
        "truth_initial",
        &[3],
        &pose_rows(std::iter::once(round.truth_before(0))),
    )?;

    let (mut obs_frames, mut frame, mut range, mut bearing, mut id) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, f) in frames.iter().enumerate() {
        let Some(obs) = &f.landmarks else { continue };
        obs_frames.push(index(i));
        for (z, &true_id) in obs.z.iter().zip(obs.ids.for_known_association()) {
            frame.push(index(i));
            range.push(z.range);
            bearing.push(z.bearing);
            id.push(if true_id == TrueIds::CLUTTER {
                -1
            } else {
                i64::from(true_id)
            });
        }
    }
    z.add("landmark_frames", &[obs_frames.len()], &obs_frames)?;
    z.add("landmark_frame", &[frame.len()], &frame)?;
    z.add("landmark_range", &[range.len()], &range)?;
    z.add("landmark_bearing", &[bearing.len()], &bearing)?;
    z.add("landmark_id", &[id.len()], &id)?;

    let beams = round
        .recorded_context()
        .lidar_layout
        .as_ref()
        .map_or(0, |l| l.beams);
    let (mut scan_frame, mut ranges) = (Vec::new(), Vec::new());
    for &i in round.scans() {
        if let Some(scan) = &frames[i].lidar {
            scan_frame.push(index(i));
            ranges.extend_from_slice(&scan.ranges);
        }
    }
    z.add("scan_frame", &[scan_frame.len()], &scan_frame)?;
    z.add("scan_ranges", &[scan_frame.len(), beams], &ranges)?;

    let (mut methane_frame, mut methane) = (Vec::new(), Vec::new());
    for (i, f) in frames.iter().enumerate() {
        if let Some(c) = f.methane {
            methane_frame.push(index(i));
            methane.push(c);
        }
    }
    z.add("methane_frame", &[methane_frame.len()], &methane_frame)?;
    z.add("methane", &[methane.len()], &methane)?;

    if let Some(db) = reference {
        let r = db.len();
        z.add(
            "reference_pose",
            &[r, 3],
            &pose_rows((0..r).map(|k| db.pose(k))),
        )?;
        let b = db.layout().beams;
        let scans: Vec<f64> = (0..r).flat_map(|k| db.scan(k).iter().copied()).collect();
        z.add("reference_ranges", &[r, b], &scans)?;
    }
    if let Some(map) = occupancy {
        let (w, h) = map.dims();
        z.add("occupancy", &[h, w], map.cells())?;
    }
    z.finish()
}
