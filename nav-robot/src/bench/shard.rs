//! `--shard K/N`: the K-th of N disjoint slices of a bench run.
//!
//! The unit of a slice is the episode (a family and an episode index), never
//! a single navigator's run, so every shard holds whole paired episodes
//! (all navigators on the same scene) and generates each scene once.
//! Episode `i` of every family belongs to shard `i mod N + 1`: round robin
//! rather than contiguous blocks, so every shard gets a similar mix of easy
//! and hard scenes and finishes in a similar time.

use std::fmt;
use std::str::FromStr;

/// One slice of a bench run: shard `index` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    /// Which slice, `1..=count`.
    pub index: u64,
    /// How many slices.
    pub count: u64,
}

/// Why `--shard` could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ShardError {
    /// Not of the form `K/N`.
    #[error("`{0}` is not of the form K/N (for example 2/8)")]
    Form(String),
    /// K or N is not a whole number.
    #[error("`{text}`: `{part}` is not a whole number")]
    Number {
        /// The whole argument.
        text: String,
        /// The offending part.
        part: String,
    },
    /// `N = 0`, `K = 0` or `K > N`.
    #[error("`{0}`: need 1 ≤ K ≤ N")]
    Range(String),
}

impl Shard {
    /// The whole run (`1/1`).
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Does episode `episode` belong to this shard?
    ///
    /// ```
    /// use nav_robot::bench::shard::Shard;
    /// let s: Shard = "2/3".parse().unwrap();
    /// let mine: Vec<u64> = (0..7).filter(|&i| s.contains(i)).collect();
    /// assert_eq!(mine, vec![1, 4]);
    /// ```
    pub fn contains(self, episode: u64) -> bool {
        episode % self.count == self.index - 1
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    fn from_str(s: &str) -> Result<Shard, ShardError> {
        let (k, n) = s.split_once('/').ok_or_else(|| ShardError::Form(s.to_string()))?;
        let num = |p: &str| {
            p.trim()
                .parse::<u64>()
                .map_err(|_| ShardError::Number { text: s.to_string(), part: p.to_string() })
        };
        let (index, count) = (num(k)?, num(n)?);
        if index == 0 || count == 0 || index > count {
            return Err(ShardError::Range(s.to_string()));
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_errors() {
        assert_eq!("3/8".parse::<Shard>().unwrap(), Shard { index: 3, count: 8 });
        assert_eq!("1/1".parse::<Shard>().unwrap(), Shard::WHOLE);
        assert_eq!("3".parse::<Shard>(), Err(ShardError::Form("3".into())));
        assert!(matches!("a/2".parse::<Shard>(), Err(ShardError::Number { .. })));
        assert_eq!("0/2".parse::<Shard>(), Err(ShardError::Range("0/2".into())));
        assert_eq!("3/2".parse::<Shard>(), Err(ShardError::Range("3/2".into())));
        assert_eq!("1/0".parse::<Shard>(), Err(ShardError::Range("1/0".into())));
        assert_eq!(Shard { index: 2, count: 5 }.to_string(), "2/5");
    }

    #[test]
    fn shards_partition_the_episodes() {
        // Every episode index lands in exactly one of the N shards.
        for n in 1..6 {
            for i in 0..50 {
                let owners = (1..=n).filter(|&k| Shard { index: k, count: n }.contains(i)).count();
                assert_eq!(owners, 1, "episode {i}, {n} shards");
            }
        }
    }
}
