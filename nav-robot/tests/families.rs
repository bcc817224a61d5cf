//! Scenario families: determinism, solvability (checked independently of
//! the planner's own clearance code), the dev/test split, the TOML round
//! trip and the `gen` command.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::families::draft::time_limit;
use nav_robot::families::files::write_scenes;
use nav_robot::families::split::{Source, Split, episode_seed, stream_seed};
use nav_robot::families::{
    FAMILIES, Family, GeneratedScene, building, clutter, corridor, dynamic, generate, maze, office,
    paper, trap,
};
use nav_robot::geometry::{Polygon, Vec2};
use nav_robot::planner::{FreeSpace, robot_radius, shortest_path};
use nav_robot::scenario::Scenario;
use rayon::prelude::*;
use std::collections::HashSet;

fn scenes(f: Family, split: Split, n: u64) -> Vec<GeneratedScene> {
    (0..n).map(|i| generate(f, episode_seed(1, f, split, i)).unwrap()).collect()
}

/// The split a family's scene tests draw from: dev, except for the
/// held-out families, which have no dev half (README, *Held-out
/// families*).
fn looked_at(f: Family) -> Split {
    if f.held_out() { Split::Test } else { Split::Dev }
}

#[test]
fn same_seed_same_scene_whatever_the_thread_count() {
    for &f in FAMILIES {
        let seeds: Vec<u64> = (0..12).map(|i| episode_seed(7, f, looked_at(f), i)).collect();
        let run =
            |threads: usize| {
                rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(
                    || seeds.par_iter().map(|&s| generate(f, s).unwrap()).collect::<Vec<_>>(),
                )
            };
        let (a, b) = (run(1), run(2));
        assert_eq!(a, b, "{f}");
        // And not all alike: different seeds give different scenes (paper
        // has three scenes but a different sonar seed each time).
        let distinct: HashSet<String> = a.iter().map(|g| format!("{:?}", g.scenario)).collect();
        assert_eq!(distinct.len(), a.len(), "{f}");
    }
}

/// Distance from `p` to the nearest static obstacle, by the polygons'
/// boundary distance and containment (not the planner's segment test).
fn clearance(polys: &[Polygon], bounds: Option<[f64; 4]>, p: Vec2) -> f64 {
    let mut best = f64::INFINITY;
    if let Some([x0, y0, x1, y1]) = bounds {
        best = (p[0] - x0).min(x1 - p[0]).min(p[1] - y0).min(y1 - p[1]);
    }
    for poly in polys {
        if poly.contains(p) {
            return 0.0;
        }
        best = best.min(poly.boundary_distance(p));
    }
    best
}

/// Every scene of 200 per family (40 in a debug build, to keep CI's
/// test time in seconds) has a planner path; the path, sampled
/// every 2 cm, keeps the robot's disc clear of every obstacle; the start
/// pose does not collide and the target is clear; the time limit follows
/// the formula (paper: the file's); dynamic movers never sweep over the
/// start.
#[test]
fn every_generated_scene_is_solvable() {
    let n = if cfg!(debug_assertions) { 40 } else { 200 };
    for &f in FAMILIES {
        let all = scenes(f, looked_at(f), n);
        for g in &all {
            let sc = &g.scenario;
            let r = robot_radius(&sc.robot);
            let plan = shortest_path(sc).unwrap_or_else(|| panic!("{}: no path", sc.name));
            assert!((plan.length_m - g.shortest_path_m).abs() < 1e-12, "{}", sc.name);
            let straight = (sc.target[0] - sc.start.x).hypot(sc.target[1] - sc.start.y);
            assert!(plan.length_m >= straight - 1e-9);
            let polys: Vec<Polygon> =
                sc.obstacles.iter().map(|o| Polygon::new(o.vertices.clone()).unwrap()).collect();
            for w in plan.waypoints.windows(2) {
                let l = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
                let k = (l / 0.02).ceil().max(1.0) as usize;
                for i in 0..=k {
                    let t = i as f64 / k as f64;
                    let p = [w[0][0] + t * (w[1][0] - w[0][0]), w[0][1] + t * (w[1][1] - w[0][1])];
                    let c = clearance(&polys, sc.bounds, p);
                    assert!(
                        c >= r - 1e-9,
                        "{}: path point {p:?} only {c} from an obstacle",
                        sc.name
                    );
                }
            }
            let world = sc.world();
            assert!(!world.footprint_collides(&sc.robot, sc.start_pose()), "{}", sc.name);
            assert!(clearance(&polys, sc.bounds, sc.target) >= r, "{}", sc.name);
            if f != paper::FAMILY {
                assert_eq!(sc.time_limit, time_limit(g.shortest_path_m), "{}", sc.name);
                assert_eq!(sc.seed, stream_seed(episode_seed_of(sc), Source::Sonar));
            }
            for m in &world.movers {
                let rm =
                    m.shape.polygon.vertices.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
                // One period, sampled every 2 cm of the mover's travel.
                let legs: f64 = m
                    .waypoints
                    .windows(2)
                    .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                    .sum();
                let dt = 0.02 / m.speed;
                for step in 0..=(2.0 * legs / 0.02).ceil() as usize + 200 {
                    let t = step as f64 * dt;
                    let q = m.position(t);
                    let d = (q[0] - sc.start.x).hypot(q[1] - sc.start.y);
                    assert!(d > r + rm, "{}: a mover reaches the start at t = {t}", sc.name);
                }
            }
        }
        if f == dynamic::FAMILY {
            let movers: usize = all.iter().map(|g| g.scenario.moving.len()).sum();
            assert!(all.iter().all(|g| (1..=4).contains(&g.scenario.moving.len())));
            assert!(movers > all.len(), "some scenes have several movers");
        }
    }
}

/// The episode seed is in the description (`episode seed N;`).
fn episode_seed_of(sc: &Scenario) -> u64 {
    let s = sc.description.split("episode seed ").nth(1).unwrap();
    s.split(';').next().unwrap().trim().parse().unwrap()
}

#[test]
fn family_parameters_hold() {
    let n = if cfg!(debug_assertions) { 40 } else { 200 };
    for g in scenes(clutter::FAMILY, Split::Dev, n) {
        let k = g.scenario.obstacles.len();
        assert!(k <= 40, "{k} obstacles");
        let s = g.scenario.start;
        assert!((g.scenario.target[0] - s.x).hypot(g.scenario.target[1] - s.y) >= 5.6 - 1e-3);
    }
    let mut jambs = 0;
    for g in scenes(corridor::FAMILY, Split::Dev, n) {
        assert!(g.scenario.bounds.is_none());
        jambs += g
            .scenario
            .obstacles
            .iter()
            .filter(|o| {
                let p = Polygon::new(o.vertices.clone()).unwrap();
                let (w, h) = (p.aabb.maxs.x - p.aabb.mins.x, p.aabb.maxs.y - p.aabb.mins.y);
                (w - 0.15).abs() < 2e-3 || (h - 0.15).abs() < 2e-3
            })
            .count();
        // Wall slabs 0.1 m thick, door jambs 0.15 m.
        for o in &g.scenario.obstacles {
            let p = Polygon::new(o.vertices.clone()).unwrap();
            let (w, h) = (p.aabb.maxs.x - p.aabb.mins.x, p.aabb.maxs.y - p.aabb.mins.y);
            let is = |x: f64, v: f64| (x - v).abs() < 2e-3;
            assert!(is(w, 0.1) || is(h, 0.1) || is(w, 0.15) || is(h, 0.15), "{w} × {h}");
        }
    }
    assert!(jambs > 0, "doorways occur");
    // Traps: U (8 vertices) and V (6) both occur, and scenes with one trap
    // and with two (nested or in a row).
    let traps = scenes(trap::FAMILY, Split::Dev, n);
    let sizes: HashSet<usize> =
        traps.iter().flat_map(|g| g.scenario.obstacles.iter().map(|o| o.vertices.len())).collect();
    assert_eq!(sizes, HashSet::from([6, 8]));
    let counts: HashSet<usize> = traps.iter().map(|g| g.scenario.obstacles.len()).collect();
    assert!(counts.contains(&1) && counts.iter().any(|&c| c >= 2), "{counts:?}");
    let names: HashSet<String> = scenes(paper::FAMILY, Split::Dev, 30)
        .into_iter()
        .map(|g| g.scenario.name.split('-').take(2).collect::<Vec<_>>().join("-"))
        .collect();
    assert_eq!(names.len(), 3, "all three paper scenes drawn: {names:?}");
}

#[test]
fn dev_and_test_seeds_are_disjoint() {
    let mut dev = HashSet::new();
    let mut test = HashSet::new();
    for &f in FAMILIES {
        for base in [0, 1, u64::MAX] {
            for i in 0..2000 {
                let d = episode_seed(base, f, Split::Dev, i);
                let t = episode_seed(base, f, Split::Test, i);
                assert_eq!((d % 2, t % 2), (0, 1));
                assert!(d < 1 << 63 && t < 1 << 63);
                assert_eq!(d, episode_seed(base, f, Split::Dev, i));
                dev.insert(d);
                test.insert(t);
            }
        }
    }
    assert!(dev.is_disjoint(&test));
    // No collisions within a split at this size (64-bit hash, 42 000 seeds).
    assert_eq!(dev.len(), FAMILIES.len() * 3 * 2000);
    assert_eq!(test.len(), FAMILIES.len() * 3 * 2000);
    // Streams of one episode differ by source.
    assert_ne!(stream_seed(42, Source::Scene), stream_seed(42, Source::Sonar));
}

#[test]
fn written_files_load_back_to_the_identical_scenario() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("families-roundtrip");
    let _ = std::fs::remove_dir_all(&dir);
    for &f in FAMILIES {
        let written = write_scenes(f, 4, 3, Split::Test, &dir).unwrap();
        for (i, w) in written.iter().enumerate() {
            let mut expect = generate(f, episode_seed(3, f, Split::Test, i as u64)).unwrap();
            expect.scenario.name = format!("{f}-test-{i:04}");
            let back = Scenario::from_file(&w.path).unwrap();
            assert_eq!(back, expect.scenario, "{}", w.path.display());
            assert_eq!(w.shortest_path_m, expect.shortest_path_m);
        }
    }
}

#[test]
fn gen_command_writes_files_that_run_loads() {
    let exe = env!("CARGO_BIN_EXE_nav-robot");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("families-gen");
    let _ = std::fs::remove_dir_all(&dir);
    let out = std::process::Command::new(exe)
        .args([
            "gen", "--family", "trap", "--count", "2", "--seed", "5", "--split", "test", "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let file = dir.join("trap-test-0001.toml");
    let sc = Scenario::from_file(&file).unwrap();
    assert_eq!(sc.name, "trap-test-0001");
    // `run` loads it (exit 0 reached or 1 not reached, never 2 = load error).
    let run = std::process::Command::new(exe)
        .args(["run", "--json", "--out"])
        .arg(dir.join("out"))
        .arg(&file)
        .output()
        .unwrap();
    assert!(matches!(run.status.code(), Some(0 | 1)), "{}", String::from_utf8_lossy(&run.stderr));
    // An unknown family is a usage error naming the choices, the held-out
    // ones included.
    let bad = std::process::Command::new(exe).args(["gen", "--family", "mazes"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("clutter") && err.contains("maze") && err.contains("office"), "{err}");
    let help = std::process::Command::new(exe).args(["gen", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(help.contains("maze:") && help.contains("office:"), "{help}");
}

/// The held-out families have no dev half: `gen` (whose default split is
/// dev), `bench --split dev` and `study --split dev` refuse them with a message saying why;
/// on the test split they work.
#[test]
fn held_out_families_refuse_the_dev_split() {
    let exe = env!("CARGO_BIN_EXE_nav-robot");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("families-held-out");
    let _ = std::fs::remove_dir_all(&dir);
    let run = |args: &[&str]| std::process::Command::new(exe).args(args).output().unwrap();
    let d = dir.to_str().unwrap();
    for out in [
        run(&["gen", "--family", "maze", "--count", "1", "--out", d]),
        run(&["bench", "--navigators", "bug2", "--families", "office", "--split", "dev"]),
        run(&["bench", "--navigators", "bug2", "--families", "trap,maze", "--split", "dev"]),
        run(&["study", "--quick", "--families", "office", "--split", "dev"]),
    ] {
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("held out") && err.contains("--split test"), "{err}");
    }
    assert!(!dir.join("maze-dev-0000.toml").exists());
    let ok = run(&["gen", "--family", "office", "--count", "1", "--split", "test", "--out", d]);
    assert_eq!(ok.status.code(), Some(0), "{}", String::from_utf8_lossy(&ok.stderr));
    // Nothing held out is a default: `bench` with no `--families` runs the
    // five tuned ones.
    let tuned: Vec<&str> = Family::tuned().iter().map(|f| f.name()).collect();
    assert_eq!(tuned, ["clutter", "trap", "corridor", "dynamic", "paper"]);
}

/// Axis-aligned rectangles: (short side, long side) of each obstacle.
fn rect_sides(g: &GeneratedScene) -> Vec<(f64, f64)> {
    g.scenario
        .obstacles
        .iter()
        .map(|o| {
            let v = &o.vertices;
            assert_eq!(v.len(), 4, "{}", g.scenario.name);
            let xs: Vec<f64> = v.iter().map(|p| p[0]).collect();
            let ys: Vec<f64> = v.iter().map(|p| p[1]).collect();
            let span = |a: &[f64]| {
                a.iter().cloned().fold(f64::MIN, f64::max)
                    - a.iter().cloned().fold(f64::MAX, f64::min)
            };
            // Axis-aligned: every vertex shares x or y with its neighbour.
            for k in 0..4 {
                let (p, q) = (v[k], v[(k + 1) % 4]);
                assert!(p[0] == q[0] || p[1] == q[1], "{}: not axis-aligned", g.scenario.name);
            }
            let (w, h) = (span(&xs), span(&ys));
            (w.min(h), w.max(h))
        })
        .collect()
}

/// `maze`, `office` and `building` (test seeds: they have no dev half): walls of one
/// thickness in [0.1, 0.2] m per scene, the start and the target in
/// different places of a closed building (no `bounds`), and the office's
/// furniture boxes of the drawn sizes.
#[test]
fn held_out_family_parameters_hold() {
    let n = if cfg!(debug_assertions) { 40 } else { 200 };
    let mut mazes_with_long_paths = 0;
    for g in scenes(maze::FAMILY, Split::Test, n) {
        assert!(g.scenario.bounds.is_none());
        let sides = rect_sides(&g);
        let t = sides[0].0;
        assert!((0.1 - 1e-3..=0.2 + 1e-3).contains(&t), "wall {t}");
        // Every slab has the scene's thickness (to the millimetre rounding).
        assert!(sides.iter().all(|&(a, _)| (a - t).abs() <= 2e-3), "{}", g.scenario.name);
        // 4 × 3 cells at least, so at least 4 + 3 + 2 outer and inner slabs.
        assert!(sides.len() >= 7);
        let sc = &g.scenario;
        let straight = (sc.target[0] - sc.start.x).hypot(sc.target[1] - sc.start.y);
        if g.shortest_path_m > 1.5 * straight {
            mazes_with_long_paths += 1;
        }
    }
    // The diameter's ends are usually much farther apart along the maze
    // than in a straight line.
    assert!(mazes_with_long_paths * 2 > n as usize, "{mazes_with_long_paths} of {n}");
    let mut boxes = 0;
    for g in scenes(office::FAMILY, Split::Test, n) {
        assert!(g.scenario.bounds.is_none());
        let sides = rect_sides(&g);
        for &(a, b) in &sides {
            let wall = (0.1 - 2e-3..=0.2 + 2e-3).contains(&a);
            let furniture = (0.4 - 2e-3..=0.8 + 2e-3).contains(&a) && b <= 1.6 + 2e-3;
            assert!(wall || furniture, "{}: {a} × {b}", g.scenario.name);
            boxes += usize::from(!wall);
        }
        let sc = &g.scenario;
        // Two rooms: at least the two clearances and a wall apart.
        let straight = (sc.target[0] - sc.start.x).hypot(sc.target[1] - sc.start.y);
        assert!(straight >= 2.0 * (0.334 + 0.3) + 0.1 - 2e-3, "{}: {straight}", sc.name);
    }
    assert!(boxes as u64 > n, "furniture occurs: {boxes} boxes in {n} offices");
    // `building`: walls and furniture as in `office`; 2 × 2 to 3 × 4 rooms
    // of 2.5–4 m, so the outer walls span 5–16 m; 0–2 people walking back
    // and forth, of circumradius 0.15–0.25 m (to the millimetre rounding)
    // at 0.1–0.4 m/s.
    let (mut boxes, mut people, mut loops) = (0, [0usize; 3], 0);
    for g in scenes(building::FAMILY, Split::Test, n) {
        let sc = &g.scenario;
        assert!(sc.bounds.is_none());
        let sides = rect_sides(&g);
        let longest = sides.iter().map(|&(_, b)| b).fold(0.0, f64::max);
        assert!((5.0..=16.0 + 0.2 + 2e-3).contains(&longest), "{}: {longest}", sc.name);
        for &(a, b) in &sides {
            let wall = (0.1 - 2e-3..=0.2 + 2e-3).contains(&a);
            let furniture = (0.4 - 2e-3..=0.8 + 2e-3).contains(&a) && b <= 1.6 + 2e-3;
            assert!(wall || furniture, "{}: {a} × {b}", sc.name);
            boxes += usize::from(!wall);
        }
        assert!(sc.moving.len() <= 2, "{}", sc.name);
        people[sc.moving.len()] += 1;
        for m in &sc.moving {
            let r = m.vertices.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
            assert!((0.1..=0.25 + 2e-3).contains(&r), "{}: {r}", sc.name);
            assert!((0.1..=0.4).contains(&m.speed) && m.waypoints.len() == 2, "{}", sc.name);
        }
        let straight = (sc.target[0] - sc.start.x).hypot(sc.target[1] - sc.start.y);
        assert!(straight >= 2.0 * (0.334 + 0.3) + 0.1 - 2e-3, "{}: {straight}", sc.name);
        // The way bends through doors: ℓ over 1.1 × the straight line in
        // 53 % of the first 200 test scenes and 16 of the first 40.
        loops += usize::from(g.shortest_path_m > 1.1 * straight);
    }
    assert!(boxes as u64 > n, "furniture occurs: {boxes} boxes in {n} buildings");
    assert!(people.iter().all(|&k| k * 10 > n as usize), "0, 1 and 2 people all occur: {people:?}");
    assert!(loops * 4 > n as usize, "ways bending through doors: {loops} of {n}");
}

/// The tangency pruning loses nothing on generated scenes either: without
/// it (a superset of the edges) the planner is at most a hair shorter,
/// by cutting between chain nodes, well within the planner's error bound.
#[test]
fn pruned_and_unpruned_planner_agree_on_generated_scenes() {
    for f in [clutter::FAMILY, trap::FAMILY, corridor::FAMILY] {
        for g in scenes(f, Split::Test, 4) {
            let sc = &g.scenario;
            let polys =
                sc.obstacles.iter().filter_map(|o| Polygon::new(o.vertices.clone())).collect();
            let fs = FreeSpace::new(polys, sc.bounds, robot_radius(&sc.robot));
            let s = [sc.start.x, sc.start.y];
            let a = fs.shortest_path(s, sc.target).unwrap().length_m;
            let b = fs.shortest_path_unpruned(s, sc.target).unwrap().length_m;
            assert!(b <= a + 1e-9 && a - b < 1e-4, "{}: pruned {a}, unpruned {b}", sc.name);
        }
    }
}
