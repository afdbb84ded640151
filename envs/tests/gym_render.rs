//! `render_rgb` returns an H×W×3 image that shows the world, the robot and its lidar hits.

use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};
use swarmslam_sim::debug_draw::DrawRole;

fn count(img: &[u8], pred: impl Fn([u8; 3]) -> bool) -> usize {
    img.chunks_exact(3)
        .filter(|p| pred([p[0], p[1], p[2]]))
        .count()
}

#[test]
fn frames_have_the_requested_size_and_show_the_scene() {
    for task in TaskKind::ALL {
        let mut env = Env::new(
            task,
            EnvOptions {
                render_size: (320, 240),
                ..EnvOptions::default()
            },
        )
        .unwrap();
        let mut img = Vec::new();
        assert_eq!(env.render_rgb(&mut img), (240, 320));
        assert_eq!(img.len(), 240 * 320 * 3);
        let first = [img[0], img[1], img[2]];
        assert_eq!(
            count(&img, |p| p != first),
            0,
            "before reset: plain background"
        );
        env.reset(Some(3)).unwrap();
        for _ in 0..30 {
            env.step([0.8, 0.3]).unwrap();
        }
        assert_eq!(env.render_rgb(&mut img), (240, 320));
        let mut colours: Vec<[u8; 3]> = img.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
        colours.sort_unstable();
        colours.dedup();
        assert!(
            colours.len() >= 5,
            "{task:?}: only {} colours",
            colours.len()
        );
        // The robot is drawn in its colour, and is big enough to see.
        assert!(
            count(&img, |p| p == DrawRole::Robot.rgb()) >= 20,
            "{task:?}: robot missing"
        );
        if env.obs_spec().field("lidar").is_some() {
            assert!(
                count(&img, |p| p == DrawRole::LidarHit.rgb()) >= 20,
                "{task:?}: lidar hits missing"
            );
        }
    }
}

#[test]
fn the_leak_and_the_targets_are_drawn() {
    let mut env = Env::new(TaskKind::PipelineDistrict, EnvOptions::default()).unwrap();
    env.reset(Some(0)).unwrap();
    let mut img = Vec::new();
    env.render_rgb(&mut img);
    assert!(
        count(&img, |p| p == DrawRole::LeakSource.rgb()) > 30,
        "leak ring missing"
    );
    // The plume: the floor tinted towards the plume's colour (each channel between the two).
    let (floor, plume) = (DrawRole::Floor.rgb(), DrawRole::Plume.rgb());
    let tinted = |p: [u8; 3]| {
        let within = |k: usize| (floor[k].min(plume[k])..=floor[k].max(plume[k])).contains(&p[k]);
        p != floor && (0..3).all(within)
    };
    assert!(count(&img, tinted) > 100, "plume missing");
    let mut env = Env::new(TaskKind::TransformerTank, EnvOptions::default()).unwrap();
    env.reset(Some(0)).unwrap();
    env.render_rgb(&mut img);
    assert!(
        count(&img, |p| p == DrawRole::Inspection.rgb()) > 4 * 20,
        "inspection points missing"
    );
}
