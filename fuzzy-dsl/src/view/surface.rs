//! The control surface: each output's type-reduced interval sampled over a
//! grid of two inputs, the others held fixed; and the rule grid (the points
//! where each input's terms peak or have a plateau's ends) to overlay on it.

use crate::core::Interval;
use crate::model::Variable;
use crate::{EvalError, Scratch, Spec};

/// One output's surface over an `n × n` grid of cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// The output's index.
    pub output: usize,
    /// The first input's value at each cell column's centre.
    pub xs: Vec<f64>,
    /// The second input's value at each cell row's centre.
    pub ys: Vec<f64>,
    /// `[y_l, y_r]` at cell `(i, j)` (column `i`, row `j`) at `j * n + i`.
    pub values: Vec<Interval>,
}

impl Surface {
    /// The interval at cell column `i`, row `j`.
    pub fn at(&self, i: usize, j: usize) -> Interval {
        self.values[j * self.xs.len() + i]
    }
}

/// The centres of `n` equal cells of `[lo, hi]`.
pub fn cell_centres(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| lo + (hi - lo) * (k as f64 + 0.5) / n as f64).collect()
}

/// Every output's surface over inputs `a` (across) and `b` (up), `n` cells
/// per axis; `fixed` gives every input's value (those of `a` and `b` are
/// replaced by the grid's).
///
/// ```
/// use fuzzy_dsl::{Spec, view::surface::sample};
/// let spec = Spec::from_source("t.fzl", "controller t {
///     input a [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
///     input b [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
///     output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
///     rules (a, b) -> (y) { S B
///         S L L
///         B H H } }").unwrap();
/// let s = &sample(&spec, 0, 1, &[0.0, 0.0], 4).unwrap()[0];
/// let y = spec.eval(&[s.xs[3], s.ys[0]]).unwrap()[0];
/// assert_eq!(s.at(3, 0).midpoint(), y);
/// ```
pub fn sample(
    spec: &Spec,
    a: usize,
    b: usize,
    fixed: &[f64],
    n: usize,
) -> Result<Vec<Surface>, EvalError> {
    let m = spec.model();
    let (ua, ub) = (m.inputs[a].universe, m.inputs[b].universe);
    let xs = cell_centres(ua.lo, ua.hi, n);
    let ys = cell_centres(ub.lo, ub.hi, n);
    let mut out: Vec<Surface> = (0..m.outputs.len())
        .map(|o| Surface {
            output: o,
            xs: xs.clone(),
            ys: ys.clone(),
            values: Vec::with_capacity(n * n),
        })
        .collect();
    let mut x = fixed.to_vec();
    let mut scratch = Scratch::default();
    let mut y = vec![Interval::ZERO; m.outputs.len()];
    for &yb in &ys {
        for &xa in &xs {
            x[a] = xa;
            x[b] = yb;
            spec.eval_with(&mut scratch, &x, &mut y)?;
            for (s, v) in out.iter_mut().zip(&y) {
                s.values.push(*v);
            }
        }
    }
    Ok(out)
}

/// The rule grid of one input: where each term's upper MF peaks (a
/// triangle's apex, a trapezoid's plateau ends, a Gaussian's mean; a ramp's
/// or S-shape's top end, a sigmoid's inflection), with the
/// term's name, in declaration order.
pub fn grid_lines(v: &Variable) -> Vec<(f64, &str)> {
    let mut lines = Vec::new();
    for t in &v.terms {
        let peaks: &[f64] = &t.set.upper.peaks();
        let peaks = if peaks[0] == peaks[1] { &peaks[..1] } else { peaks };
        lines.extend(peaks.iter().map(|&p| (p, t.name.as_str())));
    }
    lines
}

/// The heatmap's colour of `t ∈ [0, 1]` (clamped; NaN as 0): a
/// perceptually ordered dark-blue → green → yellow ramp (viridis' anchor
/// colours, linearly interpolated).
pub fn colour(t: f64) -> (u8, u8, u8) {
    const ANCHORS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t > 0.0 { t.min(1.0) } else { 0.0 };
    let pos = t * (ANCHORS.len() - 1) as f64;
    let k = (pos.floor() as usize).min(ANCHORS.len() - 2);
    let f = pos - k as f64;
    let (a, b) = (ANCHORS[k], ANCHORS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}
