//! TUM trajectory files (`t x y z qx qy qz qw`), readable by `evo_ape tum truth.tum <id>.tum`.
//!
//! A planar pose `(x, y, θ)` is written with `z = 0` and the quaternion of a rotation by θ about
//! +z: `(qx, qy, qz, qw) = (0, 0, sin(θ/2), cos(θ/2))`. Every number has nine decimals, so a
//! position is exact to 5·10⁻¹⁰ m and an RMSE recomputed from the files (evo's `ape`, translation
//! part, no alignment) agrees with the run's to about 10⁻⁹ m.

use std::fmt::Write;
use swarmslam_core::{Pose2, Real};

/// The header comment of every TUM file (evo skips `#` lines).
pub const TUM_HEADER: &str = "# timestamp x y z qx qy qz qw\n";

/// A TUM file of `poses` stamped `times` (same length; extra items of either are ignored).
pub fn tum_trajectory(times: &[Real], poses: impl IntoIterator<Item = Pose2>) -> String {
    let mut s = String::with_capacity(TUM_HEADER.len() + times.len() * 96);
    s.push_str(TUM_HEADER);
    for (t, p) in times.iter().zip(poses) {
        push_tum_line(&mut s, *t, &p);
    }
    s
}

/// Appends one TUM line for pose `p` at time `t` seconds.
pub fn push_tum_line(out: &mut String, t: Real, p: &Pose2) {
    let (qz, qw) = (0.5 * p.theta).sin_cos();
    // Writing to a String cannot fail.
    let _ = writeln!(
        out,
        "{t:.9} {:.9} {:.9} 0.000000000 0.000000000 0.000000000 {qz:.9} {qw:.9}",
        p.x, p.y
    );
}

/// Parses a TUM file back into `(t, pose)` pairs (heading `2·atan2(qz, qw)`, wrapped); `None` if a
/// non-comment line does not have eight numbers. For tests and tools reading our own files.
pub fn parse_tum(text: &str) -> Option<Vec<(Real, Pose2)>> {
    text.lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<Real> = l
                .split_whitespace()
                .map(str::parse)
                .collect::<Result<_, _>>()
                .ok()?;
            (v.len() == 8).then(|| (v[0], Pose2::new(v[1], v[2], 2.0 * v[6].atan2(v[7]))))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn lines_hold_the_planar_quaternion() {
        let s = tum_trajectory(
            &[0.1, 0.2],
            [Pose2::new(1.0, -2.0, PI / 2.0), Pose2::new(0.0, 0.0, 0.0)],
        );
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines[0], TUM_HEADER.trim_end());
        let h = (0.5f64).sqrt();
        assert_eq!(
            lines[1],
            format!(
                "0.100000000 1.000000000 -2.000000000 0.000000000 0.000000000 0.000000000 {h:.9} {h:.9}"
            )
        );
        assert_eq!(lines.len(), 3);
    }

    #[test]
    fn round_trip_keeps_poses_to_nine_decimals() {
        let poses = [
            Pose2::new(12.345678912345, -0.1, 3.0),
            Pose2::new(-7.0, 8.5, -3.1),
        ];
        let back = parse_tum(&tum_trajectory(&[1.0, 2.0], poses)).unwrap();
        for ((t, p), (t0, q)) in back.iter().zip([1.0, 2.0].iter().zip(poses)) {
            assert_eq!(t, t0);
            assert!(p.distance(&q) < 1e-9);
            assert!(swarmslam_core::wrap_angle(p.theta - q.theta).abs() < 1e-8);
        }
        assert!(parse_tum("1 2 3\n").is_none());
    }
}
