//! Sparse batches: a batch's inputs sorted by their sparse-firing arm, and
//! each arm's inputs evaluated side by side in lanes
//! ([`crate::core::lanes`]) by the arm's own code, which evaluates only the
//! terms and rules that can be non-zero there (`fuzzy_dsl::plan::sparse`).
//!
//! A generated controller implements [`Arms`]: where each input falls
//! ([`Arms::place`]: the inputs clamped as its scalar code clamps them, and
//! the arm of their segments) and one arm on `LANES` inputs
//! ([`Arms::run`]: a loop over the lanes around the scalar arm, which LLVM
//! vectorises when it is branch-free). [`bucketed`] does the rest, in
//! blocks of [`BLOCK`] inputs on the stack (no allocation):
//!
//! 1. place every input of the block (vectorised: clamped values and the
//!    combination of segments) and count each combination's inputs;
//! 2. a counting sort of the inputs' indices by combination;
//! 3. per combination, `LANES` of its inputs at a time (gathered by index)
//!    through its arm's [`Arms::run`] (the last chunk padded with copies
//!    of its last input, whose results are dropped), each result stored at
//!    its input's index.
//!
//! Every lane computes exactly what the scalar arm computes for its input,
//! so the results are those of the scalar code bit for bit.

use super::lanes::{LANES, Lanes};

/// The most segment combinations [`bucketed`] sorts into (their numbers
/// are `u8`): the code generator's limit for sparse firing
/// (`MAX_SPARSE_COMBINATIONS`).
pub const MAX_COMBINATIONS: usize = 256;

/// The inputs sorted at a time: a power of two, so that positions in the
/// block's stack arrays are masked instead of bounds-checked. Larger blocks
/// leave fewer part-filled chunks (at most one per combination and block).
pub const BLOCK: usize = 1024;

/// The counters per combination in the counting sort (see `sort_and_run`).
const STREAMS: usize = 4;

/// A controller's sparse-firing arms, for [`bucketed`] (`I` inputs, `O`
/// outputs). Generated code implements it with `#[inline(always)]`
/// methods, so that everything is compiled inside each CPU-feature variant
/// of [`crate::core::lanes::dispatch`].
pub trait Arms<const I: usize, const O: usize> {
    /// Per combination of the inputs' segments (numbered by
    /// [`Arms::place`]; at most [`MAX_COMBINATIONS`] of them), its arm.
    const ARM_OF: &'static [u8];

    /// One input: its values as the arms take them (clamped to the
    /// universes; NaN as the scalar code passes it) and its combination of
    /// segments (an index into [`Arms::ARM_OF`], below [`MAX_COMBINATIONS`]).
    /// Branch-free, so that a block's placement vectorises.
    fn place(x: [f64; I]) -> ([f64; I], usize);

    /// Arm `arm` on `LANES` inputs of that arm (values from
    /// [`Arms::place`]): the crisp outputs per lane.
    fn run(arm: usize, x: &[Lanes; I]) -> [Lanes; O];
}

/// Evaluates the common length of `inputs` by arm (see the module doc) and
/// calls `store(k, outputs)` once for every input `k`, in no particular
/// order. Never panics, never allocates (`(8·I + 6)·BLOCK` bytes of
/// stack and 4 KB of counters: 24 KB for two inputs).
#[inline(always)]
pub fn bucketed<A: Arms<I, O>, const I: usize, const O: usize>(
    inputs: [&[f64]; I],
    mut store: impl FnMut(usize, [f64; O]),
) {
    let n = inputs.iter().map(|s| s.len()).min().unwrap_or(0);
    let mut start = 0;
    while start < n {
        let len = (n - start).min(BLOCK);
        let block = inputs.map(|s| s.get(start..start + len).unwrap_or(&[]));
        sort_and_run::<A, I, O>(block, &mut |k, y| store(start + k, y));
        start += len;
    }
}

/// Steps 1–3 of the module doc on one block (`inputs` of equal length, at
/// most [`BLOCK`]; else nothing is done).
// Indices: positions masked by `BLOCK − 1`; combinations are `u8`, below
// `MAX_COMBINATIONS = 256`, and `c < ARM_OF.len()`; `i < I`, `l < LANES`, `o < O`
// loop variables over arrays of exactly that length.
#[allow(clippy::indexing_slicing)]
#[inline(always)]
fn sort_and_run<A: Arms<I, O>, const I: usize, const O: usize>(
    inputs: [&[f64]; I],
    store: &mut impl FnMut(usize, [f64; O]),
) {
    const MASK: usize = BLOCK - 1;
    let len = inputs.first().map_or(0, |s| s.len());
    if len > BLOCK || inputs.iter().any(|s| s.len() != len) {
        return;
    }
    // 1. Place (branch-free: vectorises), then count each combination of
    // segments. The inputs are sorted by combination, not by arm: an arm
    // covers one or more combinations, and a chunk of one combination is
    // a chunk of one arm, with no table look-up per input.
    let mut placed = [[0.0f64; BLOCK]; I];
    let mut combination = [0u32; BLOCK];
    for k in 0..len {
        let (x, c) = A::place(core::array::from_fn(|i| inputs[i][k]));
        for i in 0..I {
            placed[i][k & MASK] = x[i];
        }
        combination[k & MASK] = c as u32;
    }
    // Four counters per combination, input `k` on counter `k mod 4`: runs
    // of inputs in the same combination (common in smooth data) would
    // otherwise wait on each other's increment (a store-to-load chain).
    let mut count = [[0u16; MAX_COMBINATIONS]; STREAMS];
    // (`as u8`: a combination is below `MAX_COMBINATIONS` by the contract of
    // `place`, and the cast keeps any other in bounds.)
    for (k, &c) in combination[..len].iter().enumerate() {
        count[k % STREAMS][c as u8 as usize] += 1;
    }
    // 2. Counting sort of the indices: combination `c` takes positions
    // `begin[c]..end[c]`, counter `s` of it from `cursor[s][c]` on.
    let combinations = A::ARM_OF.len().min(MAX_COMBINATIONS);
    let mut begin = [0u16; MAX_COMBINATIONS];
    let mut cursor = [[0u16; MAX_COMBINATIONS]; STREAMS];
    let mut next = 0u16;
    for c in 0..combinations {
        begin[c] = next;
        for s in 0..STREAMS {
            cursor[s][c] = next;
            next += count[s][c];
        }
    }
    let mut index = [0u16; BLOCK];
    for (k, &c) in combination[..len].iter().enumerate() {
        let (s, c) = (k % STREAMS, c as u8 as usize);
        index[cursor[s][c] as usize & MASK] = k as u16;
        cursor[s][c] += 1;
    }
    // 3. Each combination's inputs through its arm, LANES at a time.
    for c in 0..combinations {
        let a = A::ARM_OF.get(c).map_or(0, |&a| a as usize);
        // After the sort, the last counter's cursor is the combination's end.
        let (mut p, end) = (begin[c] as usize, cursor[STREAMS - 1][c] as usize);
        while p < end {
            let m = (end - p).min(LANES);
            let at: [usize; LANES] =
                core::array::from_fn(|l| index[(p + l.min(m - 1)) & MASK] as usize & MASK);
            let x: [Lanes; I] = core::array::from_fn(|i| at.map(|k| placed[i][k]));
            let y = A::run(a, &x);
            for l in 0..m {
                store(at[l], core::array::from_fn(|o| y[o][l]));
            }
            p += m;
        }
    }
}
