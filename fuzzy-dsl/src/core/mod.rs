//! The numeric core of IT2 Mamdani inference: `no_std`, allocation-free, on
//! slices and fixed-size arrays.
//!
//! The interpreter ([`crate::Spec`]) and the code that `fuzzy-macros`
//! generates both call these functions, in the same order, so their results
//! agree bit for bit. Everything that does not depend on the inputs (term
//! centroids, sort orders, sampled output MFs) is computed ahead of time by
//! [`crate::plan`] and passed in.
//!
//! The pipeline for one output, given crisp inputs:
//!
//! 1. [`Universe::clamp`] each input; [`It2Set::eval`] its terms.
//! 2. [`firing`]: each rule's firing interval `[f̲, f̄]` = T-norm of its
//!    antecedents' membership intervals, times its weight.
//! 3. Merge rules by consequent term (exact): centre-of-sets adds their
//!    firing intervals ([`accumulate_sum`]), centroid takes their maximum
//!    ([`accumulate_max`]).
//! 4. Centre of sets: [`tr::reduce`] over the term centroids with the merged
//!    firing intervals. Centroid: [`aggregate`] the clipped consequents on the
//!    sampled output universe, then [`tr::reduce`] over the samples.
//! 5. [`finish`]: the default output when no rule fired.

// No public function of the core panics: slices are read with `get` or
// iterators, and the type-reduction algorithms that index (in bounds by
// construction) are private behind guards; see `tr`.
#![deny(clippy::indexing_slicing)]

pub mod arms;
pub mod defuzz;
mod float;
mod hedge;
mod infer;
mod input;
mod interval;
// Indices there are loop variables over `0..LANES` or `0..N` on arrays of
// exactly that length.
#[allow(clippy::indexing_slicing)]
pub mod lanes;
mod mf;
mod snorm;
mod tnorm;
pub mod tr;

pub use defuzz::{Defuzzifier, defuzzify};
pub use float::Float;
pub use hedge::Hedge;
pub use infer::{
    accumulate_max, accumulate_sum, activate, aggregate, finish, firing, reduce_centroid,
    reduce_interval,
};
pub use input::{Universe, segment};
pub use interval::Interval;
pub use mf::{It2Set, Mf, Trapezoid};
pub use snorm::{SNorm, disjunction};
pub use tnorm::TNorm;
pub use tr::{Side, TrAlgorithm};
