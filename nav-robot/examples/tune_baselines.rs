//! The baselines' parameter search (README, "Baselines"): every
//! configuration of one navigator's grid on the dev scenes and seeds, one
//! line each, best first.
//!
//! `cargo run --release -p nav-robot --example tune_baselines -- apf|dwa|dwa2|dwa3|bug2|vfh`
//!
//! Dev set: paper-1, paper-2, paper-2b with the odd sonar seeds 1..39 (20
//! each), plus three scenes of our own (open field, a box on the line, a
//! long wall across it) with the odd seeds 1..19 (10 each). The reported
//! sweeps use other seeds' scenes only through `sweep`; tuning never sees
//! even seeds.
#![allow(missing_docs, clippy::unwrap_used)]

use nav_robot::navigator::NavigatorFactory;
use nav_robot::navigator::apf::{ApfConfig, ApfFactory, Escape};
use nav_robot::navigator::bug2::{Bug2Config, Bug2Factory, Side};
use nav_robot::navigator::dwa::{DwaConfig, DwaFactory};
use nav_robot::navigator::vfh::{VfhConfig, VfhFactory};
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sweep::{Outcome, run_all};

const OWN: &[(&str, &str)] = &[
    (
        "open",
        "time_limit = 60.0\ntolerance = 0.25\nstart = { x = 0.0, y = 0.0 }\ntarget = [5.0, 3.0]\n",
    ),
    (
        "box",
        "time_limit = 90.0\ntolerance = 0.25\nstart = { x = 0.0, y = 0.0 }\ntarget = [5.0, 0.0]\n\
         [[obstacles]]\nvertices = [[2.0, -0.5], [2.6, -0.5], [2.6, 0.5], [2.0, 0.5]]\n",
    ),
    (
        "wall",
        "time_limit = 120.0\ntolerance = 0.25\nstart = { x = 0.0, y = 0.0 }\ntarget = [5.0, 0.5]\n\
         [[obstacles]]\nvertices = [[2.5, -1.5], [2.7, -1.5], [2.7, 1.8], [2.5, 1.8]]\n",
    ),
];

fn scenes() -> Vec<(Scenario, Vec<u64>)> {
    let paper_seeds: Vec<u64> = (1..40).step_by(2).collect();
    let own_seeds: Vec<u64> = (1..20).step_by(2).collect();
    let mut v: Vec<(Scenario, Vec<u64>)> = paper_scenarios()
        .iter()
        .map(|p| (Scenario::from_file(p).unwrap(), paper_seeds.clone()))
        .collect();
    for (name, src) in OWN {
        let mut sc = Scenario::from_str_at(src, name.as_ref()).unwrap();
        sc.name = name.to_string();
        v.push((sc, own_seeds.clone()));
    }
    v
}

fn grid(name: &str) -> Vec<(String, Box<dyn NavigatorFactory>)> {
    let mut out: Vec<(String, Box<dyn NavigatorFactory>)> = Vec::new();
    match name {
        "apf" => {
            for k_rep in [0.01, 0.03, 0.1] {
                for rho0 in [0.3, 0.5, 0.8] {
                    for memory in [2.0, 4.0] {
                        for escape in [Escape::VirtualObstacle, Escape::RandomWalk] {
                            let c =
                                ApfConfig { k_rep, rho0, memory, escape, ..ApfConfig::default() };
                            out.push((
                                format!(
                                    "k_rep={k_rep} rho0={rho0} memory={memory} escape={escape:?}"
                                ),
                                Box::new(ApfFactory::new(c)),
                            ));
                        }
                    }
                }
            }
        }
        "dwa" => {
            // Round 1: the weights, the top speed and the memory.
            for alpha in [0.5, 1.0, 2.0] {
                for beta in [0.5, 2.0] {
                    for v_max in [0.4, 0.6] {
                        for memory in [2.0, 5.0] {
                            let c =
                                DwaConfig { alpha, beta, v_max, memory, ..DwaConfig::default() };
                            out.push((
                                format!("alpha={alpha} beta={beta} v_max={v_max} memory={memory}"),
                                Box::new(DwaFactory::new(c)),
                            ));
                        }
                    }
                }
            }
        }
        "dwa2" => {
            // Round 2, about round 1's best (v_max 0.6, memory 5): the weights
            // again and the safety margin.
            for alpha in [0.25, 0.5] {
                for beta in [2.0, 4.0] {
                    for gamma in [0.2, 0.5, 1.0] {
                        for margin in [0.05, 0.12] {
                            let c = DwaConfig {
                                alpha,
                                beta,
                                gamma,
                                margin,
                                v_max: 0.6,
                                memory: 5.0,
                                ..DwaConfig::default()
                            };
                            out.push((
                                format!("alpha={alpha} beta={beta} gamma={gamma} margin={margin}"),
                                Box::new(DwaFactory::new(c)),
                            ));
                        }
                    }
                }
            }
        }
        "dwa3" => {
            // Round 3, about round 2's best: where the heading is judged, the
            // clearance cap and the window's floor.
            for heading_time in [0.3, 1.0, 2.0] {
                for dist_cap in [0.3, 0.6] {
                    for v_min in [0.05, 0.1] {
                        let c = DwaConfig { heading_time, dist_cap, v_min, ..DwaConfig::default() };
                        out.push((
                            format!(
                                "heading_time={heading_time} dist_cap={dist_cap} v_min={v_min}"
                            ),
                            Box::new(DwaFactory::new(c)),
                        ));
                    }
                }
            }
        }
        "vfh" => {
            for tau_high in [2.0, 4.0, 8.0] {
                for window in [1.0, 1.5] {
                    for safety in [0.05, 0.15] {
                        for memory in [1.5, 3.0] {
                            let c = VfhConfig {
                                tau_high,
                                tau_low: tau_high * 2.0 / 3.0,
                                window,
                                safety,
                                memory,
                                ..VfhConfig::default()
                            };
                            out.push((
                                format!("tau_high={tau_high} window={window} safety={safety} memory={memory}"),
                                Box::new(VfhFactory::new(c)),
                            ));
                        }
                    }
                }
            }
        }
        "bug2" => {
            for side in [Side::Left, Side::Right] {
                for follow_distance in [0.4, 0.5, 0.6] {
                    for hit_distance in [0.4, 0.5, 0.6] {
                        for v_follow in [0.25, 0.35] {
                            let c = Bug2Config {
                                side,
                                follow_distance,
                                hit_distance,
                                v_follow,
                                ..Bug2Config::default()
                            };
                            out.push((
                                format!("side={side:?} follow_distance={follow_distance} hit_distance={hit_distance} v_follow={v_follow}"),
                                Box::new(Bug2Factory::new(c)),
                            ));
                        }
                    }
                }
            }
        }
        other => panic!("no grid for `{other}` (apf, dwa, dwa2, dwa3, bug2, vfh)"),
    }
    out
}

fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "apf".to_string());
    let scenes = scenes();
    let mut rows = Vec::new();
    for (label, factory) in grid(&name) {
        let mut cells = Vec::new();
        let (mut ok, mut col, mut time) = (0, 0, 0.0);
        for (sc, seeds) in &scenes {
            let r = run_all(std::slice::from_ref(sc), seeds, factory.as_ref());
            let s = r.iter().filter(|(_, m)| Outcome::of(m) == Outcome::Success).count();
            let c = r.iter().filter(|(_, m)| Outcome::of(m) == Outcome::Collision).count();
            ok += s;
            col += c;
            time += r.iter().filter(|(_, m)| m.reached).map(|(_, m)| m.time_s).sum::<f64>();
            cells.push(format!("{}:{s}/{c}/{}", sc.name, seeds.len() - s - c));
        }
        eprintln!("{ok:>4} {col:>3} {label}");
        rows.push((ok, col, time / ok.max(1) as f64, label, cells.join(" ")));
    }
    rows.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.total_cmp(&b.2)));
    let total: usize = scenes.iter().map(|(_, s)| s.len()).sum();
    println!(
        "| success /{total} | collisions | mean time s | configuration | per scene success/collision/timeout |"
    );
    println!("|---:|---:|---:|---|---|");
    for (ok, col, t, label, cells) in rows {
        println!("| {ok} | {col} | {t:.1} | {label} | {cells} |");
    }
}
