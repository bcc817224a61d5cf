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
//! scenes). Every procedural scene is finally turned by one of the eight
//! symmetries of the square (no favoured direction or handedness); time
//! limits are [`draft::time_limit`] of the shortest path.

pub mod clutter;
pub mod corridor;
pub mod draft;
pub mod dynamic;
pub mod files;
pub mod paper;
pub mod shapes;
pub mod split;
pub mod trap;

use crate::scenario::{Scenario, ScenarioError};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use split::{Source, stream_seed};

/// A scenario family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Family {
    /// 5–40 random convex and star-shaped polygons in a bounded field.
    Clutter,
    /// U- and V-shaped cul-de-sacs between the start and the target.
    Trap,
    /// Corridors with bends, doorways and dead-end branches.
    Corridor,
    /// Clutter, trap or corridor plus 1–4 moving obstacles.
    Dynamic,
    /// The paper's three scenes with a random sonar seed.
    Paper,
}

impl Family {
    /// Every family, in a fixed order.
    pub const ALL: [Family; 5] =
        [Family::Clutter, Family::Trap, Family::Corridor, Family::Dynamic, Family::Paper];

    /// The lower-case name (as on the command line).
    pub fn name(self) -> &'static str {
        match self {
            Family::Clutter => "clutter",
            Family::Trap => "trap",
            Family::Corridor => "corridor",
            Family::Dynamic => "dynamic",
            Family::Paper => "paper",
        }
    }

    /// A fixed tag per family for seed derivation ([`split::episode_seed`]).
    /// Never renumber: it would change every episode of that family.
    pub fn tag(self) -> u64 {
        match self {
            Family::Clutter => 1,
            Family::Trap => 2,
            Family::Corridor => 3,
            Family::Dynamic => 4,
            Family::Paper => 5,
        }
    }
}

impl std::fmt::Display for Family {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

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
    let (scenario, plan) = match family {
        Family::Paper => return paper::generate(seed, &mut rng),
        Family::Clutter => attempts(family, seed, || clutter::draw(&mut rng))?,
        Family::Trap => attempts(family, seed, || trap::draw(&mut rng))?,
        Family::Corridor => attempts(family, seed, || corridor::draw(&mut rng))?,
        Family::Dynamic => attempts(family, seed, || dynamic::draw(&mut rng))?,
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
        let r = attempts(Family::Trap, 9, || {
            calls += 1;
            None
        });
        assert_eq!(calls, MAX_ATTEMPTS);
        match r {
            Err(
                e @ GenError::Unsolvable { family: Family::Trap, seed: 9, attempts: MAX_ATTEMPTS },
            ) => {
                assert_eq!(e.to_string(), "trap (episode seed 9): no solvable scene in 100 draws");
            }
            other => panic!("{other:?}"),
        }
    }
}
