//! The classic tipping problem as an IT2 controller: a first controller.
//! The spec, `examples/specs/tipper.fzl`, explains how it is written without
//! `or` (two rules with the same consequent, which centroid type reduction
//! merges by their maximum: the same thing).
//!
//! `cargo run -p fzl-examples --example tipper`

// The path is relative to this file; editing the spec rebuilds the example.
fuzzy_macros::controller!(Tipper = "../specs/tipper.fzl");

/// The tip (percent) and its type-reduced interval for one meal.
fn tip(service: f64, food: f64) -> (f64, f64, f64) {
    let crisp = Tipper::infer(service, food).tip;
    let iv = Tipper::infer_interval(service, food).tip;
    (crisp, iv.lo, iv.hi)
}

fn main() {
    println!("service  food   tip %  [y_l, y_r]");
    for (service, food) in [(0.0, 0.0), (3.0, 8.0), (5.0, 5.0), (8.0, 3.0), (10.0, 10.0)] {
        let (t, lo, hi) = tip(service, food);
        println!("{service:>7}  {food:>4}  {t:>6.2}  [{lo:.2}, {hi:.2}]");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn main_runs() {
        main();
    }

    #[test]
    fn bad_meal_tips_about_the_centre_of_cheap() {
        // Service 0 and food 0: `poor` and `rancid` fire fully; `good`'s upper
        // MF fires at exp(-25 / (2 * 1.8²)) ≈ 0.021 and `excellent`
        // ~2e-7. The tip is the centroid of `cheap` (5, by symmetry),
        // pulled up a little by the faint `average`.
        let (t, lo, hi) = tip(0.0, 0.0);
        assert!(t > 5.0 && t < 5.5, "{t}");
        assert!(lo <= t && t <= hi);
        // The mirror image, symmetric about 15 in the tip's universe:
        // excellent and delicious fire fully, so 30 - 5 minus the same pull.
        let (g, _, _) = tip(10.0, 10.0);
        assert!((g - (30.0 - t)).abs() < 1e-9, "{g} vs {}", 30.0 - t);
    }

    #[test]
    fn better_service_never_tips_less() {
        for food in [0.0, 5.0, 10.0] {
            let tips: Vec<f64> = (0..=50).map(|k| tip(k as f64 / 5.0, food).0).collect();
            assert!(tips.windows(2).all(|w| w[1] >= w[0] - 1e-9), "food {food}: {tips:?}");
        }
    }
}
