//! `paper`: the paper's three scenes (`specs/scenarios/paper-1.toml`,
//! `paper-2.toml`, `paper-2b.toml`, compiled in), one drawn uniformly per
//! episode, with the sonar seed from the episode's own stream. Everything
//! else is the file's, the time limit included (120 s, 200 s, 200 s), so
//! that the family's numbers compare with `sweep`'s on the same scenes.

use super::split::{Source, stream_seed};
use super::{Family, FamilyEntry, GenError, GeneratedScene, Generator};
use crate::planner::shortest_path;
use crate::scenario::Scenario;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// The `paper` family's registry entry.
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "paper",
    tag: 5,
    summary: "The paper's three scenes with a random sonar seed",
    held_out: false,
    generator: Generator::Scene(generate),
});

/// The three scenes: file name and text.
pub const SCENES: [(&str, &str); 3] = [
    ("paper-1.toml", include_str!("../../../specs/scenarios/paper-1.toml")),
    ("paper-2.toml", include_str!("../../../specs/scenarios/paper-2.toml")),
    ("paper-2b.toml", include_str!("../../../specs/scenarios/paper-2b.toml")),
];

/// The paper scene of episode `seed`, drawn with `rng` (the scene stream).
pub fn generate(seed: u64, rng: &mut ChaCha8Rng) -> Result<GeneratedScene, GenError> {
    let (file, text) = SCENES[rng.random_range(0..SCENES.len())];
    let mut scenario = Scenario::from_str_at(text, Path::new(file))
        .map_err(|source| GenError::Paper { name: file, source })?;
    scenario.seed = stream_seed(seed, Source::Sonar);
    let plan = shortest_path(&scenario).ok_or(GenError::Unsolvable {
        family: FAMILY,
        seed,
        attempts: 1,
    })?;
    let base = file.trim_end_matches(".toml");
    scenario.name = format!("{base}-{seed:016x}");
    scenario.description = format!(
        "{}; episode seed {seed}; planner shortest path {:.3} m",
        scenario.description, plan.length_m
    );
    Ok(GeneratedScene { scenario, shortest_path_m: plan.length_m })
}
