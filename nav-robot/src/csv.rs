//! Per-step CSV output. Numbers are printed with fixed precision so that the
//! same seed gives byte-identical files.

use crate::sim::Episode;
use std::fmt::Write as _;

/// The CSV header.
pub const HEADER: &str = "t,x,y,theta,v_r,v_l,controller,mode,d_ro,theta_ro";

/// One line per step plus the final pose (empty command fields).
///
/// `theta` is the heading wrapped to (−π, π], counter-clockwise;
/// `theta_ro` is clockwise from the heading (the controllers' convention).
pub fn to_csv(ep: &Episode) -> String {
    let mut s = String::with_capacity(80 * (ep.records.len() + 2));
    s.push_str(HEADER);
    s.push('\n');
    for r in &ep.records {
        let _ = writeln!(
            s,
            "{:.3},{:.6},{:.6},{:.6},{:.6},{:.6},{},{},{:.6},{:.6}",
            r.t,
            r.pose.x,
            r.pose.y,
            crate::geometry::wrap_angle(r.pose.theta),
            r.v_r,
            r.v_l,
            r.label.source,
            r.label.mode,
            r.d_ro,
            r.theta_ro
        );
    }
    let p = ep.final_pose;
    let _ = writeln!(
        s,
        "{:.3},{:.6},{:.6},{:.6},,,,,,",
        ep.metrics.time_s,
        p.x,
        p.y,
        crate::geometry::wrap_angle(p.theta)
    );
    s
}
