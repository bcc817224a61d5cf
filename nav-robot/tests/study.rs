//! `nav-robot study`: the arms of a cell are paired (same episode seeds,
//! scenes and disturbances), the grid is deterministic whatever the thread
//! count and the shard, and the cells count what they should.
#![allow(clippy::unwrap_used)]

use nav_robot::controllers::workspace_specs_dir;
use nav_robot::families::split::{Split, episode_seed};
use nav_robot::families::{clutter, dynamic, generate, paper};
use nav_robot::stats::mcnemar_exact;
use nav_robot::study::arms::{SpecPair, arms};
use nav_robot::study::cells::cells;
use nav_robot::study::runner::{Grid, Record, Run, progress, run_grid};
use nav_robot::study::{episode_scene, spl};
use nav_robot::sweep::Outcome;

fn grid(shard: (u64, u64)) -> Grid {
    Grid {
        families: vec![clutter::FAMILY, dynamic::FAMILY],
        levels: vec![0.0, 4.0],
        episodes: 6,
        seed: 3,
        split: Split::Test,
        shard,
    }
}

fn specs() -> SpecPair {
    SpecPair::load(&workspace_specs_dir()).unwrap()
}

#[test]
fn arms_of_a_cell_see_the_same_episodes_and_disturbances() {
    // The same controllers (scale 1) as arms 0 and 2 around a different one:
    // if any stream were shared between arms, or drawn in arm order, the two
    // copies would drift apart.
    let a = arms(&specs(), None, &[1.0, 0.0, 1.0]).unwrap();
    let g = grid((1, 1));
    let records = run_grid(&g, &a, &progress(0, false)).unwrap();
    assert_eq!(records.len(), 2 * 2 * 6);
    let mut differs = false;
    for r in &records {
        assert_eq!(r.seed, episode_seed(3, r.family, Split::Test, r.index));
        assert_eq!(r.runs[0], r.runs[2], "{:?} level {} episode {}", r.family, r.level, r.index);
        differs |= r.runs[0] != r.runs[1];
    }
    assert!(differs, "scale 0 and scale 1 never differed: the arms are not what they say");
}

#[test]
fn the_level_scene_is_the_generated_scene_plus_documented_disturbances() {
    let seed = episode_seed(3, clutter::FAMILY, Split::Test, 2);
    let g = generate(clutter::FAMILY, seed).unwrap();
    let at4 = episode_scene(&g.scenario, 4.0);
    // Level 4: combined(4) and sonar noise ×5; scene geometry and seed kept.
    assert_eq!(at4.uncertainty.level, 4.0);
    assert!((at4.uncertainty.scaled().wheel_noise - 0.20).abs() < 1e-12);
    assert!((at4.sonar.noise_sigma - 5.0 * g.scenario.sonar.noise_sigma).abs() < 1e-15);
    assert_eq!(at4.seed, g.scenario.seed);
    assert_eq!(at4.obstacles, g.scenario.obstacles);
    assert_eq!(episode_scene(&g.scenario, 4.0), at4);
    let at0 = episode_scene(&g.scenario, 0.0);
    assert_eq!(at0.sonar.noise_sigma, g.scenario.sonar.noise_sigma);
    assert_eq!(at0.uncertainty.scaled().slip, 0.0);
}

#[test]
fn the_grid_is_the_same_with_one_thread_and_in_shards() {
    let a = arms(&specs(), None, &[0.0, 1.0]).unwrap();
    let whole = run_grid(&grid((1, 1)), &a, &progress(0, false)).unwrap();
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let single = one.install(|| run_grid(&grid((1, 1)), &a, &progress(0, false)).unwrap());
    assert_eq!(whole, single);
    let mut parts: Vec<Record> =
        (1..=3).flat_map(|k| run_grid(&grid((k, 3)), &a, &progress(0, false)).unwrap()).collect();
    let key = |r: &Record| (r.family.tag(), r.level.to_bits(), r.index);
    parts.sort_by_key(key);
    let mut sorted = whole.clone();
    sorted.sort_by_key(key);
    assert_eq!(parts, sorted);
}

fn run(ok: bool) -> Run {
    let outcome = if ok { Outcome::Success } else { Outcome::Timeout };
    Run { outcome, spl: if ok { 0.5 } else { 0.0 }, total_turn_rad: 1.0, mean_abs_accel: 0.1 }
}

#[test]
fn cells_count_discordant_pairs_against_the_type1_arm() {
    // 10 episodes: type-1 (arm 0) succeeds on 0..4, IT2 (arm 1) on 2..9.
    // b = IT2 only = 5 (5..9), c = type-1 only = 2 (0, 1).
    let records: Vec<Record> = (0..10)
        .map(|i| Record {
            family: paper::FAMILY,
            level: 1.0,
            index: i,
            seed: i,
            runs: vec![run(i < 5), run(i >= 2)],
        })
        .collect();
    let c = cells(&records, &[0.0, 1.0]);
    assert_eq!(c.len(), 2);
    let it2 = &c[1];
    assert_eq!((it2.success.k, it2.success.n), (8, 10));
    assert_eq!((it2.vs_type1.only_a, it2.vs_type1.only_b, it2.vs_type1.both), (5, 2, 3));
    assert!((it2.difference() - 0.3).abs() < 1e-12);
    // Exact two-sided: 2·P[X ≤ 2], X ~ Bin(7, ½) = 2·(1 + 7 + 21)/128.
    assert!((it2.vs_type1.p_value - 58.0 / 128.0).abs() < 1e-12);
    assert!((mcnemar_exact(5, 2) - 58.0 / 128.0).abs() < 1e-12);
    assert!((it2.mean_spl - 0.4).abs() < 1e-12);
    // The type-1 cell against itself: no discordant pair.
    assert_eq!(c[0].vs_type1.p_value, 1.0);
}

#[test]
fn spl_uses_the_shortest_path() {
    assert_eq!(spl(true, 4.0, 5.0), 0.8);
    assert_eq!(spl(true, 4.0, 3.0), 1.0);
    assert_eq!(spl(false, 4.0, 4.0), 0.0);
    assert_eq!(spl(true, 0.0, 1.0), 0.0);
}

#[test]
fn a_fuzzy_route_arm_at_scale_1_is_the_fuzzy_route_navigator() {
    use nav_robot::study::arms::Driver;
    use nav_robot::study::runner::run_arm;
    // Level 0 is the generated scene itself, and the scale-1 arm the specs
    // themselves: the arm's run must be `fuzzy-route`'s own run (bench's
    // runner), step for step, and differ from the `fuzzy-it2` arm's.
    let route =
        (nav_robot::navigator::find("fuzzy-route").unwrap().prepare)(&Default::default()).unwrap();
    let a = arms(&specs(), None, &[1.0]).unwrap().remove(0);
    let by_route = a.clone().driven_by(Driver::FuzzyRoute);
    let mut differs = false;
    for i in 0..4 {
        let g =
            generate(clutter::FAMILY, episode_seed(3, clutter::FAMILY, Split::Test, i)).unwrap();
        let (direct, _) = nav_robot::bench::runner::run_one(&g, route.as_ref());
        let arm = run_arm(&by_route, &g, 0.0);
        assert_eq!(arm.outcome, direct.outcome, "episode {i}");
        // The bench rounds to 6 decimals for its JSON.
        let round6 = |x: f64| (x * 1e6).round() / 1e6;
        assert_eq!(round6(arm.total_turn_rad), direct.turn_rad, "episode {i}");
        differs |= run_arm(&a, &g, 0.0) != arm;
    }
    assert!(differs, "the fuzzy-it2 and fuzzy-route arms never differed");
}
