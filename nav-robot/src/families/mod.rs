//! Procedural scenario families for the bench (issue 7): seeded,
//! deterministic, and solvable by construction check.
//!
//! [`generate`]`(family, episode_seed)` is a pure function of its
//! arguments: the scene is drawn from one `ChaCha8Rng` seeded with
//! [`split::stream_seed`]`(episode_seed, Source::Scene)`, the sonar noise
//! gets its own stream (`Source::Sonar`, the scenario's `seed`), and no
//! global state or thread count enters. Every returned scene has a
//! collision-free path for the robot's circumscribed disc from the start to
//! the target among the static obstacles ([`crate::planner`]); its length is
//! [`GeneratedScene::shortest_path_m`] (the `ℓ` of SPL). A draw that fails
//! the check (start or target not clear by [`draft::START_MARGIN`], or no
//! path) is thrown away and the next draw is taken from the same stream, so
//! the result is still deterministic; after [`MAX_ATTEMPTS`] draws
//! generation fails with [`GenError::Unsolvable`].
//!
//! The families (parameters in each module's docs and in the README):
//! [`clutter`] (BARN-like random polygons), [`trap`] (U and V cul-de-sacs),
//! [`corridor`] (grid corridors with bends, doorways and dead ends),
//! [`dynamic`] (one of those plus 1–4 movers), [`paper`] (the paper's three
//! scenes); and, held out from all tuning ([`registry`]), [`maze`] (grid
//! mazes from random spanning trees), [`office`] (rooms off a hallway) and
//! [`building`] (a grid of rooms opening into each other, people walking).
//! Each is one module with its `FAMILY` entry, listed once in
//! [`registry::FAMILIES`]. Every procedural scene is finally turned by one of the eight
//! symmetries of the square (no favoured direction or handedness); time
//! limits are [`draft::time_limit`] of the shortest path.

pub mod building;
pub mod clutter;
pub mod corridor;
pub mod draft;
pub mod dynamic;
pub mod files;
pub mod maze;
pub mod office;
pub mod paper;
pub mod registry;
pub mod shapes;
pub mod split;
pub mod trap;

pub use registry::{FAMILIES, Family, FamilyEntry, FamilyError, Generator};

use crate::scenario::{Scenario, ScenarioError};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use split::{Source, stream_seed};

/// A generated scene and its true shortest path.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedScene {
    /// The scenario (an ordinary one: `Scenario`'s TOML round-trips it).
    pub scenario: Scenario,
    /// The planner's shortest path for the robot's circumscribed disc
    /// among the static obstacles, metres.
    pub shortest_path_m: f64,
}

/// Why a scene could not be generated.
#[derive(Debug, thiserror::Error)]
pub enum GenError {
    /// Every draw failed the solvability check.
    #[error("{family} (episode seed {seed}): no solvable scene in {attempts} draws")]
    Unsolvable {
        /// The family.
        family: Family,
        /// The episode seed.
        seed: u64,
        /// Draws tried.
        attempts: usize,
    },
    /// A built-in paper scene failed to load (a bug in `specs/scenarios`).
    #[error("built-in scene `{name}`")]
    Paper {
        /// The scene's file name.
        name: &'static str,
        /// The load error.
        #[source]
        source: ScenarioError,
    },
}

/// Draws of one procedural scene before [`GenError::Unsolvable`].
pub const MAX_ATTEMPTS: usize = 100;

/// The scene of `family` for the episode seed `seed` (see the module
/// docs). Deterministic: the same arguments give the identical scenario.
pub fn generate(family: Family, seed: u64) -> Result<GeneratedScene, GenError> {
    let mut rng = ChaCha8Rng::seed_from_u64(stream_seed(seed, Source::Scene));
    let name = format!("{family}-{seed:016x}");
    let (scenario, plan) = match family.entry().generator {
        Generator::Scene(scene) => return scene(seed, &mut rng),
        Generator::Draw(draw) => attempts(family, seed, || draw(&mut rng))?,
    };
    let description = format!(
        "{family} scene, episode seed {seed}; planner shortest path {:.3} m",
        plan.length_m
    );
    let shortest_path_m = plan.length_m;
    let scenario = scenario.into_scenario(name, description, seed, &plan, &mut rng);
    Ok(GeneratedScene { scenario, shortest_path_m })
}

fn attempts(
    family: Family,
    seed: u64,
    mut draw: impl FnMut() -> Option<(draft::Draft, crate::planner::Plan)>,
) -> Result<(draft::Draft, crate::planner::Plan), GenError> {
    (0..MAX_ATTEMPTS).find_map(|_| draw()).ok_or(GenError::Unsolvable {
        family,
        seed,
        attempts: MAX_ATTEMPTS,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_that_all_fail_give_a_located_error() {
        let mut calls = 0;
        let r = attempts(trap::FAMILY, 9, || {
            calls += 1;
            None
        });
        assert_eq!(calls, MAX_ATTEMPTS);
        match r {
            Err(e @ GenError::Unsolvable { family, seed: 9, attempts: MAX_ATTEMPTS })
                if family == trap::FAMILY =>
            {
                assert_eq!(e.to_string(), "trap (episode seed 9): no solvable scene in 100 draws");
            }
            other => panic!("{other:?}"),
        }
    }
}
