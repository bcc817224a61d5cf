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
    /// An episode is missing or appears twice.
    #[error("episode {index} of {family} appears {count} times (expected once)")]
    Episode {
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
        /// How often it appears.
        count: usize,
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
    let mut owner: Vec<Option<&PathBuf>> = vec![None; count as usize];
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
        let slot = &mut owner[(part.shard.index - 1) as usize];
        if let Some(other) = slot {
            return Err(MergeError::DuplicateShard {
                shard: part.shard,
                file: path.clone(),
                other: (*other).clone(),
            });
        }
        *slot = Some(path);
    }
    if let Some(k) = owner.iter().position(Option::is_none) {
        return Err(MergeError::MissingShard(Shard { index: k as u64 + 1, count }));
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
    let expected = config.indices();
    for &family in &config.families {
        let got: Vec<u64> = rows.iter().filter(|r| r.family == family).map(|r| r.index).collect();
        if got != expected {
            let mut counts: BTreeMap<u64, usize> = expected.iter().map(|&i| (i, 0)).collect();
            for i in got {
                *counts.entry(i).or_default() += 1;
            }
            if let Some((&index, &count)) = counts.iter().find(|&(_, &c)| c != 1) {
                return Err(MergeError::Episode { family, index, count });
            }
            if let Some((&index, _)) = counts.iter().find(|(i, _)| !expected.contains(i)) {
                return Err(MergeError::Unexpected { family, index });
            }
        }
    }
    Ok(BenchResult { config, shard: Shard::WHOLE, rows, timing: Timing { cells, wall_s } })
}
