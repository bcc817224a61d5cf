//! A generator of random valid `.fzl` specs that use the rule-condition
//! constructs (`or`, parentheses, `not`, hedges, weights), every shape of
//! the registry (`tri`, `trap`, `gauss` and `discrete` drawn by hand, every
//! other one from its [`ShapeSpec`](fuzzy_dsl::shapes::ShapeSpec), so a
//! shape added to the registry is drawn here without a change; type-1 or
//! IT2), and the settings
//! (`or`, `sampling`, `activation_threshold`, `defuzzifier` on type-1
//! specs, every type reduction and algorithm).
//!
//! `differential.rs` compiles the specs generated from seeds 0..COUNT
//! (checked in as `specs/random/rNN.fzl`, regenerated and compared by a
//! test so that they cannot drift from this generator) with `controller!`
//! and checks them against the interpreter bit for bit; `language.rs`
//! runs the interpreter on many more seeds (proptest).

use std::fmt::Write as _;

/// Number of checked-in specs.
pub const COUNT: u64 = 12;

/// A small deterministic generator (splitmix64).
pub struct Rng(u64);

impl Rng {
    /// The generator for `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x9E37_79B9_7F4A_7C15)
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
    /// A value in `[lo, hi]` rounded to 3 decimals.
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        round(lo + self.unit() * (hi - lo))
    }
}

fn round(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

fn n(x: f64) -> String {
    let s = format!("{x}");
    if s == "-0" { "0".into() } else { s }
}

struct Var {
    name: String,
    terms: Vec<String>,
}

/// One term on `[lo, hi]` around `centre`: its text (upper, and a lower MF
/// inside it unless `type1`).
fn term(rng: &mut Rng, (lo, hi): (f64, f64), centre: f64, width: f64, type1: bool) -> String {
    // Parameters stay inside the universe (the first and last terms become
    // shoulders).
    let clamp = |x: f64| round(x).clamp(lo, hi);
    let h = if rng.below(3) == 0 { rng.range(0.5, 0.95) } else { 1.0 };
    match rng.below(5) {
        4 => registered(rng, (lo, hi), centre, width, type1, h),
        0 => {
            let a = clamp(centre - width);
            let c = clamp(centre + width);
            let upper = format!("tri({}, {}, {})", n(a), n(centre), n(c));
            if type1 {
                return upper;
            }
            let a2 = rng.range(a, centre);
            let c2 = rng.range(centre, c);
            format!("{upper} lower tri({}, {}, {}) height {}", n(a2), n(centre), n(c2), n(h))
        }
        1 => {
            let a = clamp(centre - width);
            let b = clamp(centre - width / 4.0);
            let c = clamp(centre + width / 4.0);
            let d = clamp(centre + width);
            let upper = format!("trap({}, {}, {}, {})", n(a), n(b), n(c), n(d));
            if type1 {
                return upper;
            }
            let a2 = rng.range(a, b);
            let d2 = rng.range(c, d);
            format!("{upper} lower trap({}, {}, {}, {}) height {}", n(a2), n(b), n(c), n(d2), n(h))
        }
        2 => {
            // Five points around the centre (fewer where clamping to the
            // universe makes x repeat: the higher y is kept, a shoulder).
            let xs = [
                centre - width,
                centre - width / 2.0,
                centre,
                centre + width / 2.0,
                centre + width,
            ];
            let ys = [0.0, rng.range(0.1, 0.9), 1.0, rng.range(0.1, 0.9), 0.0];
            let mut pts: Vec<(f64, f64)> = Vec::new();
            for (x, y) in xs.into_iter().map(clamp).zip(ys) {
                match pts.last_mut() {
                    Some(last) if last.0 == x => last.1 = last.1.max(y),
                    _ => pts.push((x, y)),
                }
            }
            let list = |pts: &[(f64, f64)]| {
                pts.iter()
                    .map(|&(x, y)| format!("({}, {})", n(x), n(y)))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let upper = format!("discrete({})", list(&pts));
            if type1 {
                return upper;
            }
            // The same x, each y scaled down: below the upper MF everywhere.
            let lower: Vec<(f64, f64)> =
                pts.iter().map(|&(x, y)| (x, round(y * rng.range(0.3, 1.0)))).collect();
            format!("{upper} lower discrete({}) height {}", list(&lower), n(h))
        }
        _ => {
            let s = round(width / 2.0).max(0.01);
            let upper = format!("gauss({}, {})", n(centre), n(s));
            if type1 {
                return upper;
            }
            let s2 = rng.range(s * 0.5, s);
            format!("{upper} lower gauss({}, {}) height {}", n(centre), n(s2.max(0.005)), n(h))
        }
    }
}

/// A term of a shape drawn from the registry by its facts alone: located
/// parameters near `centre` in the universe, positive ones up to `width`,
/// the rest slopes of either sign; chained parameters sorted (and nudged
/// apart where strict or distinct). The lower MF is the same call at
/// height `h`, below the upper everywhere. Draws the validator refuses are
/// retried by [`spec`].
fn registered(
    rng: &mut Rng,
    (lo, hi): (f64, f64),
    centre: f64,
    width: f64,
    type1: bool,
    h: f64,
) -> String {
    use fuzzy_dsl::shapes::{Build, Form, ShapeKind};
    let kinds: Vec<ShapeKind> = ShapeKind::ALL
        .into_iter()
        .filter(|k| matches!(k.spec().build, Build::Numbers(_)))
        .filter(|k| !(type1 && matches!(k.spec().form, Form::Constructor)))
        .collect();
    let spec = kinds[rng.below(kinds.len())].spec();
    let mut v: Vec<f64> = (0..spec.params.len())
        .map(|i| {
            if spec.located.contains(&i) {
                rng.range(centre - width, centre + width).clamp(lo, hi)
            } else if spec.positive.contains(&i) {
                rng.range(0.05, width.max(0.06))
            } else {
                let sign = if rng.below(2) == 0 { -1.0 } else { 1.0 };
                sign * rng.range(1.0 / width, 8.0 / width)
            }
        })
        .collect();
    // The chained parameters (`order` pairs), ascending in chain order.
    let mut chain: Vec<usize> = Vec::new();
    for &(i, j) in spec.order {
        for k in [i, j] {
            if !chain.contains(&k) {
                chain.push(k);
            }
        }
    }
    let mut sorted: Vec<f64> = chain.iter().map(|&k| v[k]).collect();
    sorted.sort_by(f64::total_cmp);
    for (n, (&k, x)) in chain.iter().zip(sorted).enumerate() {
        v[k] = if spec.strict { round(x + 0.001 * n as f64) } else { x };
    }
    for &(i, j) in spec.distinct {
        if v[i] == v[j] {
            v[j] = round(v[j] + 0.01);
        }
    }
    let args = v.iter().map(|&x| n(x)).collect::<Vec<_>>().join(", ");
    let call = format!("{}({args})", spec.keyword);
    if type1 || matches!(spec.form, Form::Constructor) {
        return call;
    }
    format!("{call} lower {call} height {}", n(h))
}

/// A random condition over `inputs`, at most `depth` connectives deep.
fn condition(rng: &mut Rng, inputs: &[Var], depth: usize, out: &mut String) {
    if depth == 0 || rng.below(3) == 0 {
        let v = &inputs[rng.below(inputs.len())];
        let _ = write!(out, "{} is ", v.name);
        for _ in 0..rng.below(3) {
            let _ =
                write!(out, "{} ", rng.pick(&["not", "very", "somewhat", "extremely", "seldom"]));
        }
        out.push_str(&v.terms[rng.below(v.terms.len())]);
        return;
    }
    let op = rng.pick(&["and", "or"]);
    let paren = rng.below(2) == 0;
    if paren {
        out.push('(');
    }
    condition(rng, inputs, depth - 1, out);
    let _ = write!(out, " {op} ");
    condition(rng, inputs, depth - 1, out);
    if paren {
        out.push(')');
    }
}

/// Spec text for `seed` (one attempt; see [`spec`]).
fn attempt(rng: &mut Rng, name: &str) -> String {
    let type1 = rng.below(3) == 0;
    let type_reduction = rng.pick(&["centre_of_sets", "centroid"]);
    let mut s =
        format!("// Generated by tests/random_specs.rs; do not edit.\ncontroller {name} {{\n");
    let _ = writeln!(s, "    and = {};", rng.pick(&["min", "product"]));
    let _ = writeln!(s, "    or = {};", rng.pick(&["max", "probabilistic", "bounded"]));
    let _ = writeln!(s, "    type_reduction = {type_reduction};");
    let alg = rng.pick(&["km", "ekm", "eiasc", "exhaustive", "wu_mendel", "nie_tan"]);
    let _ = writeln!(s, "    algorithm = {alg};");
    let _ = writeln!(s, "    sampling = {};", rng.pick(&["endpoints", "midpoint"]));
    let _ = writeln!(s, "    resolution = {};", 5 + rng.below(30));
    let _ = writeln!(s, "    coverage = allow;");
    if rng.below(2) == 0 {
        let _ = writeln!(s, "    activation_threshold = 0.01;");
    }
    if type1 && type_reduction == "centroid" {
        let d = rng.pick(&[
            "centroid",
            "bisector",
            "mean_of_maximum",
            "smallest_of_maximum",
            "largest_of_maximum",
        ]);
        let _ = writeln!(s, "    defuzzifier = {d};");
    }
    let mut vars = Vec::new();
    let n_in = 1 + rng.below(3);
    let n_out = 1 + rng.below(2);
    for (k, kind) in (0..n_in).map(|k| (k, "input")).chain((0..n_out).map(|k| (k, "output"))) {
        let prefix = if kind == "input" { "x" } else { "y" };
        let lo = rng.range(-2.0, 0.0);
        let hi = round(lo + rng.range(0.5, 3.0));
        let n_terms = 2 + rng.below(if kind == "input" { 3 } else { 2 });
        let names: Vec<String> = (0..n_terms).map(|t| format!("T{t}")).collect();
        let step = (hi - lo) / (n_terms - 1) as f64;
        let default = if rng.below(2) == 0 && kind == "output" {
            format!(" default {}", n(round((lo + hi) / 2.0)))
        } else {
            String::new()
        };
        let _ = write!(s, "    {kind} {prefix}{k} [{}, {}]{default} {{", n(lo), n(hi));
        for (t, tn) in names.iter().enumerate() {
            let centre = round(lo + step * t as f64);
            let width = round(step * rng.range(0.6, 1.4)).max(0.05);
            let _ = write!(s, " {tn} = {};", term(rng, (lo, hi), centre, width, type1));
        }
        s.push_str(" }\n");
        vars.push((kind, Var { name: format!("{prefix}{k}"), terms: names }));
    }
    let inputs: Vec<Var> = vars
        .iter()
        .filter(|v| v.0 == "input")
        .map(|v| Var { name: v.1.name.clone(), terms: v.1.terms.clone() })
        .collect();
    let outputs: Vec<&Var> = vars.iter().filter(|v| v.0 == "output").map(|v| &v.1).collect();
    s.push_str("    rules {\n");
    for _ in 0..2 + rng.below(5) {
        let mut c = String::new();
        condition(rng, &inputs, 3, &mut c);
        let cons: Vec<String> = outputs
            .iter()
            .map(|o| format!("{} is {}", o.name, o.terms[rng.below(o.terms.len())]))
            .collect();
        let weight = match rng.below(4) {
            0 => " weight 0.5",
            1 => " weight 0.8",
            _ => "",
        };
        let _ = writeln!(s, "        if {c} then {}{weight};", cons.join(", "));
    }
    s.push_str("    }\n}\n");
    s
}

/// A valid random spec named `name`, from `seed` (attempts until the
/// validator accepts one; random conditions may repeat a rule).
pub fn spec(seed: u64, name: &str) -> String {
    let mut rng = Rng::new(seed);
    let mut last = String::new();
    for _ in 0..1000 {
        let s = attempt(&mut rng, name);
        match fuzzy_dsl::validate::check("random.fzl", &s) {
            // In `fzl fmt`'s canonical layout, which CI checks.
            Ok(_) => return fuzzy_dsl::format::format(&s).unwrap_or(s),
            Err(e) => last = format!("{s}\n{e}"),
        }
    }
    panic!("no valid spec in 1000 attempts; the last:\n{last}")
}
