//! FLC-RT and FLC-RO compiled from `specs/*.fzl` at build time by
//! `fuzzy_macros::controller!`: allocation-free, and checked against their
//! use here (renaming an output in a spec breaks this file's build).

fuzzy_macros::controller!(pub FlcRt = "../../../specs/flc_rt.fzl");
fuzzy_macros::controller!(pub FlcRo = "../../../specs/flc_ro.fzl");
fuzzy_macros::controller!(pub RouteBlend = "../../../specs/route_blend.fzl");
fuzzy_macros::controller!(pub RouteTurn = "../../../specs/route_turn.fzl");
