//! Hand-written SVG charts for the report: rates with their 95 % Wilson
//! whiskers, grouped by family with one bar per navigator, and SPL
//! distributions as box plots. Plain SVG elements, no script.

use crate::stats::Rate;
use std::fmt::Write;

/// Navigator colours (the Tableau 10 palette), by navigator index.
pub const PALETTE: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// The colour of navigator `i`.
pub fn colour(i: usize) -> &'static str {
    PALETTE[i % PALETTE.len()]
}

/// Escapes `&`, `<`, `>`, `"` and `'` for XML and HTML text and attributes.
///
/// ```
/// use nav_robot::bench::charts::escape;
/// assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
/// ```
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

const W: f64 = 900.0;
const H: f64 = 300.0;
const LEFT: f64 = 60.0;
const RIGHT: f64 = 150.0;
const TOP: f64 = 30.0;
const BOTTOM: f64 = 40.0;

struct Frame {
    groups: usize,
    per_group: usize,
}

impl Frame {
    fn plot_w(&self) -> f64 {
        W - LEFT - RIGHT
    }
    fn plot_h(&self) -> f64 {
        H - TOP - BOTTOM
    }
    /// y of a value in [0, 1].
    fn y(&self, v: f64) -> f64 {
        TOP + self.plot_h() * (1.0 - v.clamp(0.0, 1.0))
    }
    fn group_w(&self) -> f64 {
        self.plot_w() / self.groups.max(1) as f64
    }
    fn slot_w(&self) -> f64 {
        0.8 * self.group_w() / self.per_group.max(1) as f64
    }
    /// Left edge of bar `j` in group `g`.
    fn x(&self, g: usize, j: usize) -> f64 {
        LEFT + g as f64 * self.group_w() + 0.1 * self.group_w() + j as f64 * self.slot_w()
    }
}

fn open(out: &mut String, id: &str, title: &str) {
    let _ = write!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" id="{id}" class="chart" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12"><title>{t}</title><text x="{LEFT}" y="18" font-size="14" font-weight="bold">{t}</text>"#,
        id = escape(id),
        t = escape(title)
    );
}

fn axes(out: &mut String, f: &Frame, groups: &[String], label: &str, percent: bool) {
    for k in 0..=4 {
        let v = k as f64 / 4.0;
        let y = f.y(v);
        let tick = if percent { format!("{}%", k * 25) } else { format!("{v:.2}") };
        let _ = write!(
            out,
            r##"<line x1="{LEFT}" x2="{x2}" y1="{y:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{tx}" y="{ty:.1}" text-anchor="end">{tick}</text>"##,
            x2 = LEFT + f.plot_w(),
            tx = LEFT - 6.0,
            ty = y + 4.0
        );
    }
    let _ = write!(
        out,
        r##"<text transform="translate(14,{cy:.1}) rotate(-90)" text-anchor="middle">{l}</text>"##,
        cy = TOP + f.plot_h() / 2.0,
        l = escape(label)
    );
    for (g, name) in groups.iter().enumerate() {
        let _ = write!(
            out,
            r#"<text x="{x:.1}" y="{y:.1}" text-anchor="middle">{n}</text>"#,
            x = LEFT + (g as f64 + 0.5) * f.group_w(),
            y = H - BOTTOM + 18.0,
            n = escape(name)
        );
    }
}

fn legend(out: &mut String, names: &[String]) {
    for (i, n) in names.iter().enumerate() {
        let y = TOP + 18.0 * i as f64;
        let x = W - RIGHT + 15.0;
        let _ = write!(
            out,
            r#"<rect x="{x}" y="{y}" width="12" height="12" fill="{c}"/><text x="{tx}" y="{ty}">{n}</text>"#,
            c = colour(i),
            tx = x + 18.0,
            ty = y + 10.0,
            n = escape(n)
        );
    }
}

/// Bars of `rates[navigator][family]` (0–100 %) with Wilson whiskers.
pub fn rate_chart(
    id: &str,
    title: &str,
    families: &[String],
    navigators: &[String],
    rates: &[Vec<Rate>],
) -> String {
    let f = Frame { groups: families.len(), per_group: navigators.len() };
    let mut out = String::new();
    open(&mut out, id, title);
    axes(&mut out, &f, families, "rate (95 % Wilson CI)", true);
    for (j, per_family) in rates.iter().enumerate() {
        for (g, r) in per_family.iter().enumerate() {
            let x = f.x(g, j);
            let w = f.slot_w() * 0.85;
            let (y, y0) = (f.y(r.rate), f.y(0.0));
            let cx = x + w / 2.0;
            let _ = write!(
                out,
                r##"<rect class="bar" x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}" fill="{c}"><title>{n} {fam}: {k}/{nn} = {p:.1}% [{lo:.1}, {hi:.1}]</title></rect><g class="whisker" stroke="#000"><line x1="{cx:.1}" x2="{cx:.1}" y1="{ylo:.1}" y2="{yhi:.1}"/><line x1="{a:.1}" x2="{b:.1}" y1="{ylo:.1}" y2="{ylo:.1}"/><line x1="{a:.1}" x2="{b:.1}" y1="{yhi:.1}" y2="{yhi:.1}"/></g>"##,
                h = (y0 - y).max(0.0),
                c = colour(j),
                n = escape(&navigators[j]),
                fam = escape(&families[g]),
                k = r.k,
                nn = r.n,
                p = 100.0 * r.rate,
                lo = 100.0 * r.lo,
                hi = 100.0 * r.hi,
                ylo = f.y(r.lo),
                yhi = f.y(r.hi),
                a = cx - w / 4.0,
                b = cx + w / 4.0,
            );
        }
    }
    legend(&mut out, navigators);
    out.push_str("</svg>");
    out
}

/// The quantile `q` of sorted `xs` (linear between order statistics).
///
/// ```
/// use nav_robot::bench::charts::quantile;
/// assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.25), 2.0);
/// assert_eq!(quantile(&[0.0, 1.0], 0.5), 0.5);
/// ```
pub fn quantile(xs: &[f64], q: f64) -> f64 {
    if xs.is_empty() {
        return 0.0;
    }
    let pos = q.clamp(0.0, 1.0) * (xs.len() - 1) as f64;
    let (i, frac) = (pos.floor() as usize, pos - pos.floor());
    let next = xs[(i + 1).min(xs.len() - 1)];
    xs[i] + frac * (next - xs[i])
}

/// Box plots of `spl[navigator][family]` (per-episode SPL, failures 0):
/// box from the first to the third quartile, the median as a line, the
/// whiskers at the minimum and maximum, the mean as a diamond.
pub fn spl_chart(
    id: &str,
    title: &str,
    families: &[String],
    navigators: &[String],
    spl: &[Vec<Vec<f64>>],
) -> String {
    let f = Frame { groups: families.len(), per_group: navigators.len() };
    let mut out = String::new();
    open(&mut out, id, title);
    axes(&mut out, &f, families, "SPL per episode", false);
    for (j, per_family) in spl.iter().enumerate() {
        for (g, values) in per_family.iter().enumerate() {
            if values.is_empty() {
                continue;
            }
            let mut xs = values.clone();
            xs.sort_by(f64::total_cmp);
            let q = |p| quantile(&xs, p);
            let mean = xs.iter().sum::<f64>() / xs.len() as f64;
            let x = f.x(g, j);
            let w = f.slot_w() * 0.85;
            let cx = x + w / 2.0;
            let (y1, y3) = (f.y(q(0.25)), f.y(q(0.75)));
            let ym = f.y(mean);
            let _ = write!(
                out,
                r##"<g class="box"><title>{n} {fam}: n {len}, mean {mean:.3}, median {med:.3}, quartiles {q1:.3}–{q3:.3}</title><line x1="{cx:.1}" x2="{cx:.1}" y1="{ymin:.1}" y2="{ymax:.1}" stroke="#000"/><rect x="{x:.1}" y="{y3:.1}" width="{w:.1}" height="{h:.1}" fill="{c}" fill-opacity="0.6" stroke="#000"/><line x1="{x:.1}" x2="{xr:.1}" y1="{ymed:.1}" y2="{ymed:.1}" stroke="#000" stroke-width="2"/><path d="M{cx:.1},{a:.1} l5,5 l-5,5 l-5,-5 z" fill="#fff" stroke="#000"/></g>"##,
                n = escape(&navigators[j]),
                fam = escape(&families[g]),
                len = xs.len(),
                med = q(0.5),
                q1 = q(0.25),
                q3 = q(0.75),
                ymin = f.y(xs[0]),
                ymax = f.y(xs[xs.len() - 1]),
                h = (y1 - y3).max(1.0),
                c = colour(j),
                xr = x + w,
                ymed = f.y(q(0.5)),
                a = ym - 5.0,
            );
        }
    }
    legend(&mut out, navigators);
    out.push_str("</svg>");
    out
}
