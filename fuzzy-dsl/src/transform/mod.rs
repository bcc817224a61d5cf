//! Transformations of validated controllers.
//!
//! - [`fou`]: widen or narrow every term's footprint of uncertainty by a
//!   factor (0 gives the type-1 twin, 1 the spec itself).

pub mod fou;
