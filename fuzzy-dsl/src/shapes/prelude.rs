//! What every shape file uses.

pub(super) use super::{Build, Callable, Constructor, Form, Mf, Points, Rules, Shape, ShapeSpec};
#[cfg(feature = "std")]
pub(super) use crate::core::Universe;
pub(super) use crate::core::{Float, It2Set};
#[cfg(feature = "std")]
pub(super) use crate::transform::fou::{clamp, lerp};
#[cfg(feature = "std")]
pub(super) use crate::validate::coverage::Piece;
