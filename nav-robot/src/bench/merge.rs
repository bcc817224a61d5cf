//! `bench-merge`: shard files back into one run, exactly the run that
//! `--shard` split (rows in the single run's order, so the summary's sums
//! are taken in the same order and come out bit for bit the same).
//!
//! The files must share one config, be shards `1/N … N/N` of the same `N`
//! (each once), and hold together every episode of the config once.
//! Timings add up (`wall_s` becomes the total compute time of the shards).

use super::shard::Shard;
use super::{BenchResult, CellTiming, Timing};
use crate::families::Family;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Why shard files do not make one run.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MergeError {
    /// Nothing to merge.
    #[error("no files")]
    NoFiles,
    /// Two files come from different bench configs.
    #[error("`{file}` is from another bench config than `{first}`")]
    Config {
        /// The file that differs.
        file: PathBuf,
        /// The first file.
        first: PathBuf,
    },
    /// A file is a shard of another split count.
    #[error("`{file}` is shard {shard}, the first file is of {expected} shards")]
    ShardCount {
        /// The file.
        file: PathBuf,
        /// Its shard.
        shard: Shard,
        /// The first file's shard count.
        expected: u64,
    },
    /// The same shard twice.
    #[error("shard {shard} is in `{file}` and `{other}`")]
    DuplicateShard {
        /// The shard.
        shard: Shard,
        /// One file.
        file: PathBuf,
        /// The other.
        other: PathBuf,
    },
    /// A shard is missing.
    #[error("shard {0} is missing")]
    MissingShard(Shard),
    /// No file has this episode.
    #[error("episode {index} of {family} is in no file")]
    Missing {
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
    },
    /// Two files (or one twice) have this episode.
    #[error("episode {index} of {family} appears more than once")]
    Duplicate {
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
    },
    /// An episode the config does not have.
    #[error("episode {index} of {family} is not in the config")]
    Unexpected {
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
    },
}

/// Merges `parts` (file name, its run) into the whole run.
pub fn merge(parts: Vec<(PathBuf, BenchResult)>) -> Result<BenchResult, MergeError> {
    let Some((first_path, first)) = parts.first() else {
        return Err(MergeError::NoFiles);
    };
    let (config, count) = (first.config.clone(), first.shard.count);
    let mut owner: BTreeMap<u64, &PathBuf> = BTreeMap::new();
    for (path, part) in &parts {
        if part.config != config {
            return Err(MergeError::Config { file: path.clone(), first: first_path.clone() });
        }
        if part.shard.count != count {
            return Err(MergeError::ShardCount {
                file: path.clone(),
                shard: part.shard,
                expected: count,
            });
        }
        if let Some(other) = owner.insert(part.shard.index, path) {
            return Err(MergeError::DuplicateShard {
                shard: part.shard,
                file: path.clone(),
                other: other.clone(),
            });
        }
    }
    // The first gap is at most one past the number of files.
    if let Some(k) = (1..=count).find(|k| !owner.contains_key(k)) {
        return Err(MergeError::MissingShard(Shard { index: k, count }));
    }
    let mut cells =
        vec![vec![CellTiming::default(); config.families.len()]; config.navigators.len()];
    let mut wall_s = 0.0;
    let mut rows = Vec::new();
    for (_, part) in parts {
        wall_s += part.timing.wall_s;
        for (acc, add) in cells.iter_mut().flatten().zip(part.timing.cells.iter().flatten()) {
            acc.steps += add.steps;
            acc.step_ns += add.step_ns;
        }
        rows.extend(part.rows);
    }
    // The single run's order: family-major in config order, then index.
    let family_pos = |f: Family| config.families.iter().position(|&x| x == f);
    if let Some(r) = rows.iter().find(|r| family_pos(r.family).is_none()) {
        return Err(MergeError::Unexpected { family: r.family, index: r.index });
    }
    rows.sort_by_key(|r| (family_pos(r.family), r.index));
    // Each family's sorted indices must be exactly the config's range:
    // checked in step with it (a file's episode count is not trusted with
    // an allocation).
    let in_config = |i: u64| config.indices().contains(&i);
    for &family in &config.families {
        let mut expected = config.indices();
        for r in rows.iter().filter(|r| r.family == family) {
            let index = r.index;
            match expected.next() {
                Some(want) if want == index => {}
                // Sorted: an index below the next expected one was seen.
                Some(want) if index < want => {
                    return Err(MergeError::Duplicate { family, index });
                }
                Some(want) if in_config(index) => {
                    return Err(MergeError::Missing { family, index: want });
                }
                None if in_config(index) => return Err(MergeError::Duplicate { family, index }),
                _ => return Err(MergeError::Unexpected { family, index }),
            }
        }
        if let Some(index) = expected.next() {
            return Err(MergeError::Missing { family, index });
        }
    }
    Ok(BenchResult { config, shard: Shard::WHOLE, rows, timing: Timing { cells, wall_s } })
}
