//! Generated scenes as ordinary scenario TOML files (`nav-robot gen`).
//! `Scenario::from_file` reads a written file back to the identical
//! scenario (tested).

use super::split::{Split, episode_seed};
use super::{Family, FamilyError, GenError, generate};
use crate::scenario::Scenario;
use std::path::{Path, PathBuf};

/// Why scenes could not be written.
#[derive(Debug, thiserror::Error)]
pub enum GenFileError {
    /// A scene could not be generated.
    #[error(transparent)]
    Generate(#[from] GenError),
    /// A held-out family asked for on the dev split.
    #[error(transparent)]
    Family(#[from] FamilyError),
    /// A scenario could not be serialised.
    #[error("cannot serialise scenario `{name}`")]
    Toml {
        /// The scenario.
        name: String,
        /// toml's error.
        #[source]
        source: toml::ser::Error,
    },
    /// A file or the directory could not be written.
    #[error("cannot write `{}`", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
}

/// The file stem (and scenario name) of episode `index`:
/// `<family>-<split>-<index, 4 digits>`.
pub fn scene_stem(family: Family, split: Split, index: u64) -> String {
    format!("{family}-{}-{index:04}", split.name())
}

/// A scenario as TOML, with a comment line on top.
pub fn to_toml(sc: &Scenario, comment: &str) -> Result<String, GenFileError> {
    let body = toml::to_string(sc)
        .map_err(|source| GenFileError::Toml { name: sc.name.clone(), source })?;
    Ok(format!("# {comment}\n{body}"))
}

/// One written scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Written {
    /// The file.
    pub path: PathBuf,
    /// The episode seed.
    pub episode_seed: u64,
    /// The planner's shortest path, metres.
    pub shortest_path_m: f64,
}

/// Generates episodes `0..count` of `family` in `split` from base seed
/// `seed` and writes each to `dir/<family>-<split>-<index>.toml` (the
/// directory is created). The scenario's name is the file stem. A
/// held-out family on the dev split is an error ([`Family::check_split`]).
pub fn write_scenes(
    family: Family,
    count: u64,
    seed: u64,
    split: Split,
    dir: &Path,
) -> Result<Vec<Written>, GenFileError> {
    family.check_split(split)?;
    std::fs::create_dir_all(dir)
        .map_err(|source| GenFileError::Io { path: dir.to_path_buf(), source })?;
    (0..count)
        .map(|i| {
            let es = episode_seed(seed, family, split, i);
            let g = generate(family, es)?;
            let mut sc = g.scenario;
            sc.name = scene_stem(family, split, i);
            let path = dir.join(format!("{}.toml", sc.name));
            let comment = format!(
                "nav-robot gen --family {family} --seed {seed} --split {}: episode {i}, episode seed {es}",
                split.name()
            );
            std::fs::write(&path, to_toml(&sc, &comment)?)
                .map_err(|source| GenFileError::Io { path: path.clone(), source })?;
            Ok(Written { path, episode_seed: es, shortest_path_m: g.shortest_path_m })
        })
        .collect()
}
