//! The families by name: one [`FamilyEntry`] per family, defined in the
//! family's own module (its `FAMILY` constant), and one line each in
//! [`FAMILIES`] (the navigators' registry, `navigator/registry.rs`, is the
//! model). `--family`, `bench --families` and `study --families` look names
//! up here; [`super::generate`] calls the entry's generator.
//!
//! **Held-out families** ([`FamilyEntry::held_out`]) were added after every
//! navigator had been tuned, to measure generality on scenes nobody tuned
//! on. They are never a default (bench, study and tune use
//! [`Family::tuned`]) and have no dev half: [`Family::check_split`] refuses
//! them on [`Split::Dev`].

use super::draft::Draft;
use super::split::Split;
use super::{GenError, GeneratedScene};
use crate::planner::Plan;
use rand_chacha::ChaCha8Rng;

/// The families, in the order reports list them. Adding a family: a new
/// module with its `FAMILY` entry (a new, never reused [`FamilyEntry::tag`])
/// and one line here.
#[rustfmt::skip]
pub const FAMILIES: &[Family] = &[
    super::clutter::FAMILY,
    super::trap::FAMILY,
    super::corridor::FAMILY,
    super::dynamic::FAMILY,
    super::paper::FAMILY,
    super::maze::FAMILY,
    super::office::FAMILY,
    super::building::FAMILY,
];

/// How a family makes the scene of an episode.
#[derive(Clone, Copy)]
pub enum Generator {
    /// A procedural draw from the scene stream: `None` if the draw failed
    /// the solvability check (the next draw is taken, up to
    /// [`super::MAX_ATTEMPTS`]). The draw is already turned by
    /// [`Draft::finish`] and solved by [`Draft::solve`].
    Draw(fn(&mut ChaCha8Rng) -> Option<(Draft, Plan)>),
    /// A whole scene from the episode seed and the scene stream (the paper
    /// scenes, which keep their files' time limits).
    Scene(fn(u64, &mut ChaCha8Rng) -> Result<GeneratedScene, GenError>),
}

/// A family in the registry.
pub struct FamilyEntry {
    /// Its name on the command line and in reports (lower case).
    pub name: &'static str,
    /// A fixed tag for seed derivation ([`super::split::episode_seed`]).
    /// Never renumber or reuse: it would change every episode of a family.
    pub tag: u64,
    /// One line: what its scenes are.
    pub summary: &'static str,
    /// Held out from tuning: never a default, no dev half (module docs).
    pub held_out: bool,
    /// Its generator.
    pub generator: Generator,
}

/// A scenario family: a handle on its registry entry. Equal, hashed and
/// ordered by [`FamilyEntry::tag`]; shown, parsed and serialised by name.
#[derive(Clone, Copy)]
pub struct Family(&'static FamilyEntry);

/// Why a family cannot be used as asked.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FamilyError {
    /// No family of that name.
    #[error("unknown family `{name}` (families: {choices})")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The registered names, comma-separated.
        choices: String,
    },
    /// A held-out family asked for on the dev split.
    #[error(
        "family `{family}` is held out from tuning and has no dev split: \
         run it on `--split test` only (nav-robot README, *Held-out families*)"
    )]
    HeldOutOnDev {
        /// The family.
        family: Family,
    },
}

impl Family {
    /// The handle of `entry` (for a family module's `FAMILY` constant).
    pub const fn new(entry: &'static FamilyEntry) -> Family {
        Family(entry)
    }

    /// Its registry entry.
    pub fn entry(self) -> &'static FamilyEntry {
        self.0
    }

    /// The lower-case name (as on the command line).
    pub fn name(self) -> &'static str {
        self.0.name
    }

    /// The tag for seed derivation ([`FamilyEntry::tag`]).
    pub fn tag(self) -> u64 {
        self.0.tag
    }

    /// Held out from tuning ([`FamilyEntry::held_out`]).
    pub fn held_out(self) -> bool {
        self.0.held_out
    }

    /// The families every navigator was tuned on, in registry order: the
    /// default of `bench`, `study` and `tune`.
    ///
    /// ```
    /// use nav_robot::families::Family;
    /// let names: Vec<&str> = Family::tuned().iter().map(|f| f.name()).collect();
    /// assert_eq!(names, ["clutter", "trap", "corridor", "dynamic", "paper"]);
    /// ```
    pub fn tuned() -> Vec<Family> {
        FAMILIES.iter().copied().filter(|f| !f.held_out()).collect()
    }

    /// The family called `name`.
    ///
    /// ```
    /// use nav_robot::families::Family;
    /// assert_eq!(Family::find("maze").unwrap().name(), "maze");
    /// let e = Family::find("mazes").unwrap_err().to_string();
    /// assert!(e.contains("office"), "{e}"); // lists the choices
    /// ```
    pub fn find(name: &str) -> Result<Family, FamilyError> {
        FAMILIES.iter().copied().find(|f| f.name() == name).ok_or_else(|| FamilyError::Unknown {
            name: name.to_string(),
            choices: FAMILIES.iter().map(|f| f.name()).collect::<Vec<_>>().join(", "),
        })
    }

    /// `Ok` unless a held-out family is asked for on the dev split.
    ///
    /// ```
    /// use nav_robot::families::{Family, split::Split};
    /// let maze = Family::find("maze").unwrap();
    /// assert!(maze.check_split(Split::Test).is_ok());
    /// assert!(maze.check_split(Split::Dev).is_err());
    /// assert!(Family::find("trap").unwrap().check_split(Split::Dev).is_ok());
    /// ```
    pub fn check_split(self, split: Split) -> Result<(), FamilyError> {
        if self.held_out() && split == Split::Dev {
            return Err(FamilyError::HeldOutOnDev { family: self });
        }
        Ok(())
    }
}

impl PartialEq for Family {
    fn eq(&self, other: &Family) -> bool {
        self.tag() == other.tag()
    }
}

impl Eq for Family {}

impl std::hash::Hash for Family {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.tag().hash(state);
    }
}

impl std::fmt::Display for Family {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::fmt::Debug for Family {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Family({})", self.name())
    }
}

impl serde::Serialize for Family {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// clap's view: the registered families are the possible values (listed in
/// `--help`, and in the error for a misspelt name).
impl clap::ValueEnum for Family {
    fn value_variants<'a>() -> &'a [Family] {
        FAMILIES
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        let help = if self.held_out() {
            format!("{} [held out: --split test only]", self.0.summary)
        } else {
            self.0.summary.to_string()
        };
        Some(clap::builder::PossibleValue::new(self.name()).help(help))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_and_tags_are_unique_and_the_old_tags_unchanged() {
        let names: HashSet<&str> = FAMILIES.iter().map(|f| f.name()).collect();
        let tags: HashSet<u64> = FAMILIES.iter().map(|f| f.tag()).collect();
        assert_eq!((names.len(), tags.len()), (FAMILIES.len(), FAMILIES.len()));
        // The tags the enum had (episode seeds depend on them).
        for (name, tag) in
            [("clutter", 1), ("trap", 2), ("corridor", 3), ("dynamic", 4), ("paper", 5)]
        {
            assert_eq!(Family::find(name).unwrap().tag(), tag, "{name}");
        }
        let held: Vec<&str> = FAMILIES.iter().filter(|f| f.held_out()).map(|f| f.name()).collect();
        assert_eq!(held, ["maze", "office", "building"]);
    }

    #[test]
    fn clap_parses_names_and_lists_them() {
        use clap::ValueEnum;
        assert_eq!(Family::from_str("office", false).unwrap().name(), "office");
        let e = Family::from_str("offices", false).unwrap_err();
        assert!(e.contains("offices"), "{e}");
        let e = FamilyError::HeldOutOnDev { family: Family::find("office").unwrap() };
        assert!(e.to_string().contains("--split test"), "{e}");
    }
}
