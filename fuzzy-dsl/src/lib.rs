//! # fuzzy-dsl: the `.fzl` language for interval type-2 fuzzy controllers
//!
//! A `.fzl` spec declares one Mamdani controller: inputs and outputs with
//! universes and IT2 linguistic terms, inference settings, and rules written
//! as tables (mirroring the rule tables of papers) or as lists. This crate
//! holds
//!
//! - [`core`]: the `no_std`, allocation-free numeric core (membership
//!   functions, firing intervals, Karnik–Mendel and the other type-reduction
//!   algorithms) that interpreted and generated controllers share;
//! - the front end (feature `std`, on by default): the pest grammar
//!   ([`syntax`]), semantic checks with located diagnostics ([`validate`],
//!   [`diagnostic`]), the resolved [`model`];
//! - the interpreter [`Spec`], which loads a spec at run time;
//! - the code generator `codegen` (feature `codegen`), which `fuzzy-macros`
//!   wraps.
//!
//! ```
//! use fuzzy_dsl::Spec;
//! let spec = Spec::from_source("demo.fzl", r#"
//!     controller demo {
//!         input e [-1, 1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
//!         output u [-1, 1] { N = tri(-1, -1, 0); P = tri(0, 1, 1); }
//!         rules { if e is N then u is P; if e is P then u is N; }
//!     }
//! "#).unwrap();
//! let u = spec.eval(&[-1.0]).unwrap()[0];
//! assert!(u > 0.0);
//! ```
#![cfg_attr(not(feature = "std"), no_std)]

pub mod core;
pub mod shapes;

#[cfg(feature = "std")]
pub mod diagnostic;
#[cfg(feature = "std")]
pub mod format;
#[cfg(feature = "std")]
pub mod interop;
#[cfg(feature = "std")]
pub mod model;
#[cfg(feature = "std")]
pub mod plan;
#[cfg(feature = "std")]
mod spec;
#[cfg(feature = "std")]
pub mod syntax;
#[cfg(feature = "std")]
pub mod transform;
#[cfg(feature = "std")]
pub mod validate;
#[cfg(feature = "std")]
pub mod view;

#[cfg(feature = "codegen")]
pub mod codegen;

#[cfg(feature = "std")]
pub use diagnostic::{Diagnostic, Diagnostics, Severity};
#[cfg(feature = "std")]
pub use model::Model;
#[cfg(feature = "std")]
pub use spec::{EvalError, LoadError, Scratch, Spec};

/// The numeric types that appear in the API of generated controllers
/// (`FooInterval`'s fields, `Foo::INPUT_UNIVERSES`), also reachable as
/// [`core::Interval`] and [`core::Universe`]. Generated code spells them
/// `::fuzzy_dsl::Interval` and `::fuzzy_dsl::Universe`, and reaches the rest
/// of the numeric core through the public [`core`] module.
pub use crate::core::{Interval, Universe};
