//! A plain hand-written FLC-RT (`specs/flc_rt.fzl`, centre of sets, KM): the
//! baseline of `inference/flc_rt/handwritten`.
//!
//! Written the way one would code the controller by hand from the paper's
//! Table 1 without the DSL: a trapezoid function with divisions, the rule
//! table as a `[[(usize, usize); 5]; 3]` array, firing by `min`, one sum
//! per consequent term, the term centroids by textbook KM on 101 samples
//! (once, at construction) and textbook KM (Mendel 2017, §7.3: sort, switch
//! point search, iterate) on the term centroids per call. The same semantics
//! as the DSL (clamping, NaN fires nothing, default 0), not the same
//! arithmetic: `check` in the bench compares it with the generated code to
//! 1e-9.

/// A trapezoid `(a, b, c, d)` of height `h`; `a == b` / `c == d` shoulders.
#[derive(Clone, Copy)]
struct Trap(f64, f64, f64, f64, f64);

impl Trap {
    fn tri(a: f64, b: f64, c: f64, h: f64) -> Trap {
        Trap(a, b, b, c, h)
    }

    fn mu(self, x: f64) -> f64 {
        let Trap(a, b, c, d, h) = self;
        let m = if x < a || x > d {
            0.0
        } else if x < b {
            (x - a) / (b - a)
        } else if x <= c {
            1.0
        } else if x < d {
            (d - x) / (d - c)
        } else if c == d {
            1.0
        } else {
            0.0
        };
        h * m
    }
}

/// An IT2 term: (upper, lower).
type Term = (Trap, Trap);

const PI: f64 = std::f64::consts::PI;

fn d_terms() -> [Term; 3] {
    [
        (Trap(0.0, 0.0, 0.05, 0.3, 1.0), Trap(0.0, 0.0, 0.05, 0.2, 0.8)),
        (Trap::tri(0.1, 0.6, 1.5, 1.0), Trap::tri(0.2, 0.6, 1.3, 0.8)),
        (Trap(0.8, 2.0, 6.0, 6.0, 1.0), Trap(1.0, 2.0, 6.0, 6.0, 0.8)),
    ]
}

fn theta_terms() -> [Term; 5] {
    [
        (Trap(-PI, -PI, -1.6, -0.8, 1.0), Trap(-PI, -PI, -1.6, -1.0, 0.8)),
        (Trap::tri(-1.6, -0.7, 0.0, 1.0), Trap::tri(-1.4, -0.7, -0.2, 0.8)),
        (Trap::tri(-0.5, 0.0, 0.5, 1.0), Trap::tri(-0.35, 0.0, 0.35, 0.8)),
        (Trap::tri(0.0, 0.7, 1.6, 1.0), Trap::tri(0.2, 0.7, 1.4, 0.8)),
        (Trap(0.8, 1.6, PI, PI, 1.0), Trap(1.0, 1.6, PI, PI, 0.8)),
    ]
}

/// v_r terms Z, M, F and v_l terms Z, UM, M, F.
fn vr_terms() -> Vec<Term> {
    vec![
        (Trap::tri(0.0, 0.0, 0.05, 1.0), Trap::tri(0.0, 0.0, 0.035, 0.8)),
        (Trap::tri(0.15, 0.25, 0.35, 1.0), Trap::tri(0.17, 0.25, 0.33, 0.8)),
        (Trap(0.3, 0.4, 0.5, 0.5, 1.0), Trap(0.32, 0.4, 0.5, 0.5, 0.8)),
    ]
}

fn vl_terms() -> Vec<Term> {
    vec![
        (Trap::tri(0.0, 0.0, 0.05, 1.0), Trap::tri(0.0, 0.0, 0.035, 0.8)),
        (Trap::tri(0.02, 0.07, 0.12, 1.0), Trap::tri(0.035, 0.07, 0.105, 0.8)),
        (Trap::tri(0.15, 0.25, 0.35, 1.0), Trap::tri(0.17, 0.25, 0.33, 0.8)),
        (Trap(0.3, 0.4, 0.5, 0.5, 1.0), Trap(0.32, 0.4, 0.5, 0.5, 0.8)),
    ]
}

/// Table 1: `(v_r term, v_l term)` for row `d` (S, M, B), column `θ`
/// (NB, N, Z, P, PB). v_r: Z=0, M=1, F=2; v_l: Z=0, UM=1, M=2, F=3.
const TABLE: [[(usize, usize); 5]; 3] = [
    [(0, 0), (0, 0), (0, 0), (0, 0), (0, 0)],
    [(2, 1), (2, 2), (1, 2), (1, 3), (2, 1)],
    [(2, 1), (2, 2), (2, 3), (1, 3), (2, 1)],
];

/// Textbook KM for one end: `x` ascending, weights in `[lo, up]`.
fn km_end(left: bool, x: &[f64], lo: &[f64], up: &[f64]) -> f64 {
    let n = x.len();
    let mut w: Vec<f64> = (0..n).map(|i| (lo[i] + up[i]) / 2.0).collect();
    let mean = |w: &[f64]| {
        let s: f64 = w.iter().sum();
        x.iter().zip(w).map(|(a, b)| a * b).sum::<f64>() / s
    };
    let mut y = mean(&w);
    for _ in 0..=n {
        let k = x.iter().take_while(|&&xi| xi <= y).count();
        for i in 0..n {
            w[i] = if (i < k) == left { up[i] } else { lo[i] };
        }
        let y2 = mean(&w);
        if y2 == y {
            break;
        }
        y = y2;
    }
    y
}

/// The same KM on fixed-size stack arrays (the per-call path allocates
/// nothing).
fn km_end4(left: bool, x: &[f64; 4], lo: &[f64; 4], up: &[f64; 4], n: usize) -> f64 {
    let mean = |w: &[f64; 4]| {
        let (mut s, mut sx) = (0.0, 0.0);
        for i in 0..n {
            s += w[i];
            sx += x[i] * w[i];
        }
        sx / s
    };
    let mut w = [0.0; 4];
    for i in 0..n {
        w[i] = (lo[i] + up[i]) / 2.0;
    }
    let mut y = mean(&w);
    for _ in 0..=n {
        let mut k = 0;
        while k < n && x[k] <= y {
            k += 1;
        }
        for i in 0..n {
            w[i] = if (i < k) == left { up[i] } else { lo[i] };
        }
        let y2 = mean(&w);
        if y2 == y {
            break;
        }
        y = y2;
    }
    y
}

/// One output's centre-of-sets data: term centroids sorted for each end.
struct Output {
    n: usize,
    /// `c_l` ascending and the term of each.
    cl: [f64; 4],
    order_l: [usize; 4],
    cr: [f64; 4],
    order_r: [usize; 4],
}

impl Output {
    fn new(terms: &[Term]) -> Output {
        let ys: Vec<f64> = (0..101).map(|k| k as f64 * 0.5 / 100.0).collect();
        let c: Vec<(f64, f64)> = terms
            .iter()
            .map(|&(u, l)| {
                let up: Vec<f64> = ys.iter().map(|&y| u.mu(y)).collect();
                let lo: Vec<f64> = ys.iter().map(|&y| l.mu(y)).collect();
                (km_end(true, &ys, &lo, &up), km_end(false, &ys, &lo, &up))
            })
            .collect();
        let n = terms.len();
        let mut order_l: Vec<usize> = (0..n).collect();
        order_l.sort_by(|&a, &b| c[a].0.total_cmp(&c[b].0));
        let mut order_r: Vec<usize> = (0..n).collect();
        order_r.sort_by(|&a, &b| c[a].1.total_cmp(&c[b].1));
        let mut o = Output { n, cl: [0.0; 4], order_l: [0; 4], cr: [0.0; 4], order_r: [0; 4] };
        for i in 0..n {
            o.order_l[i] = order_l[i];
            o.cl[i] = c[order_l[i]].0;
            o.order_r[i] = order_r[i];
            o.cr[i] = c[order_r[i]].1;
        }
        o
    }

    /// `[y_l, y_r]` from the per-term firing sums (default 0).
    fn reduce(&self, lo: &[f64; 4], up: &[f64; 4]) -> [f64; 2] {
        if up.iter().sum::<f64>() == 0.0 {
            return [0.0, 0.0];
        }
        let (mut ll, mut ul, mut lr, mut ur) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
        for i in 0..self.n {
            ll[i] = lo[self.order_l[i]];
            ul[i] = up[self.order_l[i]];
            lr[i] = lo[self.order_r[i]];
            ur[i] = up[self.order_r[i]];
        }
        [km_end4(true, &self.cl, &ll, &ul, self.n), km_end4(false, &self.cr, &lr, &ur, self.n)]
    }
}

/// The hand-written controller.
pub struct HandwrittenRt {
    d: [Term; 3],
    theta: [Term; 5],
    vr: Output,
    vl: Output,
}

impl Default for HandwrittenRt {
    fn default() -> Self {
        Self::new()
    }
}

impl HandwrittenRt {
    /// The controller, with its term centroids computed.
    pub fn new() -> HandwrittenRt {
        HandwrittenRt {
            d: d_terms(),
            theta: theta_terms(),
            vr: Output::new(&vr_terms()),
            vl: Output::new(&vl_terms()),
        }
    }

    /// `[[y_l, y_r] of v_r, [y_l, y_r] of v_l]`.
    pub fn infer(&self, d: f64, theta: f64) -> [[f64; 2]; 2] {
        let (mut vr_lo, mut vr_up, mut vl_lo, mut vl_up) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
        if !d.is_nan() && !theta.is_nan() {
            let d = d.clamp(0.0, 6.0);
            let theta = theta.clamp(-PI, PI);
            let mu_d = self.d.map(|(u, l)| (u.mu(d), l.mu(d)));
            let mu_t = self.theta.map(|(u, l)| (u.mu(theta), l.mu(theta)));
            for (i, &(a_up, a_lo)) in mu_d.iter().enumerate() {
                for (j, &(b_up, b_lo)) in mu_t.iter().enumerate() {
                    let f_up = a_up.min(b_up);
                    let f_lo = a_lo.min(b_lo);
                    let (r, l) = TABLE[i][j];
                    vr_lo[r] += f_lo;
                    vr_up[r] += f_up;
                    vl_lo[l] += f_lo;
                    vl_up[l] += f_up;
                }
            }
        }
        [self.vr.reduce(&vr_lo, &vr_up), self.vl.reduce(&vl_lo, &vl_up)]
    }
}
