//! Physics soak (issue 14 §3): every robot under random commands in every world, checked on the
//! truth with the world's own geometry after every control step:
//! - the body's footprint ([`Drive::footprint`]) sits no deeper than [`MAX_DEPTH`] inside any
//!   static obstacle ([`swarmslam_sim::World::overlap`], parry's exact contact query);
//! - the body's centre never crosses a wall segment between two control steps (a wall has no
//!   inside, so a body that went through one would show no depth);
//! - the centre stays inside the world's bounds (in open worlds a leash turns the robot home
//!   when it nears the edge, so that leaving them would be a physics failure, not a choice).
//!
//! The suite runs [`SUITE_STEPS`] control steps per pair; `scripts/soak_physics.sh` runs 10⁵
//! (set `SWARMSLAM_SOAK_STEPS`) on a release build and prints the figures.

use rand::{Rng, SeedableRng};
use swarmslam_core::{Control, Point2, Pose2, SimRng};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Drive, Primitive, Simulation};

/// Control steps per (world, robot) pair in the suite.
const SUITE_STEPS: u64 = 400;
/// Largest penetration tolerated, metres: the solver's contacts settle within a few millimetres.
const MAX_DEPTH: f64 = 0.03;
/// Distance from the bounds at which the leash takes over in open worlds, metres.
const LEASH: f64 = 6.0;

/// `(name, [world] table, [start] table, enclosed)` of every world kind, and the room and mover
/// variants. In an enclosed world the walls alone keep the robot inside; the others get the leash.
const WORLDS: [(&str, &str, &str, bool); 5] = [
    (
        "room",
        r#"kind = "landmark_field"
        bounds = [[-1.0, -1.0], [11.0, 9.0]]
        objects = [
          { shape = "room", min = [0.0, 0.0], max = [10.0, 8.0] },
          { shape = "box", center = [2.5, 6.0], size = [1.0, 0.6] },
          { shape = "box", center = [7.0, 5.5], size = [0.8, 0.8] },
          { shape = "circle", center = [5.0, 2.5], radius = 0.3 },
          { shape = "segment", a = [8.0, 1.0], b = [9.5, 2.5] },
        ]"#,
        "position = [5.0, 4.5]",
        true,
    ),
    (
        "pipeline_district",
        r#"kind = "pipeline_district""#,
        "position = [2.5, 2.5]",
        false,
    ),
    (
        "transformer_tank",
        r#"kind = "transformer_tank""#,
        "position = [0.5, 0.5]",
        true,
    ),
    (
        "building_loop",
        r#"kind = "building_loop""#,
        "position = [0.0, 0.0]",
        false,
    ),
    (
        "building_loop_cloudy",
        r#"kind = "building_loop"
        condition = "cloudy""#,
        "position = [0.0, 0.0]",
        false,
    ),
];

/// `(name, [robot] table)` of every robot.
const ROBOTS: [(&str, &str); 5] = [
    ("bicycle", r#"kind = "bicycle""#),
    (
        "pioneer3dx",
        "kind = \"diff_drive\"\npreset = \"pioneer3dx\"",
    ),
    ("roomba", "kind = \"diff_drive\"\npreset = \"roomba\""),
    ("sphere", r#"kind = "sphere""#),
    ("quadruped", r#"kind = "quadruped""#),
];

/// What one soak measured.
#[derive(Debug, Default)]
struct Soak {
    steps: u64,
    worst_depth: f64,
    worst_mover_depth: f64,
    crossings: u32,
    outside: u32,
    collision_steps: u64,
}

fn config(world: &str, start: &str, robot: &str, steps: u64) -> Option<SimConfig> {
    let max_time = steps as f64 * 0.1 + 1.0;
    let text = format!(
        "[timing]\ndt_controls = 0.1\nmax_time = {max_time}\n[start]\n{start}\n\
         [robot]\n{robot}\n[world]\n{world}\n[route]\nkind = \"external\"\n"
    );
    let cfg: SimConfig = toml::from_str(&text).unwrap();
    // Some pairs may be refused by validation.
    cfg.validate().ok().map(|()| cfg)
}

/// Heading error towards `goal`, wrapped to (−π, π].
fn heading_error(p: &Pose2, goal: Point2) -> f64 {
    let e = (goal.y - p.y).atan2(goal.x - p.x) - p.theta;
    e.sin().atan2(e.cos())
}

fn soak(
    world: &str,
    start: &str,
    enclosed: bool,
    robot: &str,
    steps: u64,
    seed: u64,
) -> Option<Soak> {
    let cfg = config(world, start, robot, steps)?;
    let mut sim = Simulation::new(&cfg, seed).unwrap();
    let drive: Drive = sim.robot().drive().clone();
    let (vmax, wmax) = sim.command_limits();
    let (lo, hi) = sim.world().layout.bounds;
    let centre = Point2::new(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
    let walls: Vec<(Point2, Point2)> = sim
        .world()
        .layout
        .obstacles
        .iter()
        .filter_map(|o| match o.shape {
            Primitive::Segment { a, b } => Some((a, b)),
            _ => None,
        })
        .collect();
    // A start whose body overlaps an obstacle is refused by the scenario loader (its placement
    // check uses the same footprint and overlap); mirror it here.
    let start_pose = sim.robot().pose(sim.world());
    if sim
        .world()
        .overlap(&drive.footprint(&start_pose))
        .static_depth
        > 1e-4
    {
        return None;
    }
    let mut rng = SimRng::seed_from_u64(seed ^ 0x50a6);
    let mut out = Soak::default();
    let mut command = Control::new(0.0, 0.0);
    let mut hold = 0u32;
    let mut prev = sim.robot().pose(sim.world());
    for _ in 0..steps {
        let near_edge = prev.x < lo.x + LEASH
            || prev.x > hi.x - LEASH
            || prev.y < lo.y + LEASH
            || prev.y > hi.y - LEASH;
        if hold == 0 {
            command = Control::new(
                rng.random_range(-vmax..=vmax),
                rng.random_range(-wmax..=wmax),
            );
            hold = rng.random_range(1..=30);
        }
        hold -= 1;
        let u = if near_edge && !enclosed {
            // Open world: head home at half speed.
            let e = heading_error(&prev, centre);
            Control::new(0.5 * vmax, (2.0 * e).clamp(-wmax, wmax))
        } else {
            command
        };
        if sim.step(Some(u)).is_terminal() {
            break;
        }
        out.steps += 1;
        out.collision_steps += u64::from(sim.collisions_this_step() > 0);
        let p = sim.robot().pose(sim.world());
        let o = sim.world().overlap(&drive.footprint(&p));
        out.worst_depth = out.worst_depth.max(o.static_depth);
        out.worst_mover_depth = out.worst_mover_depth.max(o.mover_depth);
        let (a, b) = (Point2::new(prev.x, prev.y), Point2::new(p.x, p.y));
        out.crossings += walls
            .iter()
            .filter(|(wa, wb)| swarmslam_sim::geometry::segments_intersect(&a, &b, wa, wb))
            .count() as u32;
        out.outside += u32::from(!sim.world().contains(b));
        prev = p;
    }
    Some(out)
}

/// Runs every pair for `steps` control steps and asserts the three checks; prints one line per
/// pair.
fn soak_all(steps: u64) {
    let mut ran = 0;
    let mut failures = vec![];
    for (wi, &(wname, world, start, enclosed)) in WORLDS.iter().enumerate() {
        for (ri, (rname, robot)) in ROBOTS.iter().enumerate() {
            let seed = 100 + 10 * wi as u64 + ri as u64;
            let Some(s) = soak(world, start, enclosed, robot, steps, seed) else {
                println!(
                    "{wname:>22} {rname:>10}: refused (validation, or its body overlaps at the start)"
                );
                continue;
            };
            ran += 1;
            println!(
                "{wname:>22} {rname:>10}: {} steps, {} with contacts, deepest {:.4} m \
                 (movers {:.3} m), {} wall crossings, {} outside",
                s.steps,
                s.collision_steps,
                s.worst_depth,
                s.worst_mover_depth,
                s.crossings,
                s.outside
            );
            if s.worst_depth > MAX_DEPTH || s.crossings > 0 || s.outside > 0 {
                failures.push(format!("{wname}/{rname}: {s:?}"));
            }
        }
    }
    assert!(ran >= 15, "only {ran} pairs ran");
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn every_robot_under_random_commands_stays_out_of_every_obstacle() {
    let steps = std::env::var("SWARMSLAM_SOAK_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(SUITE_STEPS);
    soak_all(steps);
}
