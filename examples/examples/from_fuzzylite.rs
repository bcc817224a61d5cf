//! A FuzzyLite engine compiled with `controller!`: `examples/specs/dimmer.fll`
//! (FuzzyLite Language) was converted to `examples/specs/dimmer.fzl` line by
//! line, as that file's header explains (`cargo run -p fzl -- import
//! examples/specs/dimmer.fll` gives the same controller); the compiled
//! controller then runs without FuzzyLite.
//!
//! `cargo run -p fzl-examples --example from_fuzzylite`

fuzzy_macros::controller!(Dimmer = "../specs/dimmer.fzl");

fn main() {
    println!("ambient  power");
    for k in 0..=10 {
        let ambient = k as f64 / 10.0;
        println!("{ambient:>7.1}  {:.4}", Dimmer::infer(ambient).power);
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn main_runs() {
        main();
    }

    #[test]
    fn symmetric_terms_give_their_centres() {
        // One rule fires fully and alone: the output is the centroid of a
        // symmetric triangle, its apex (to rounding of the sampled sums).
        for (ambient, power) in [(0.0, 0.75), (0.5, 0.5), (1.0, 0.25)] {
            let y = Dimmer::infer(ambient).power;
            assert!((y - power).abs() < 1e-12, "ambient {ambient}: {y}");
        }
    }

    #[test]
    fn agrees_with_fuzzylite_to_the_sampling_difference() {
        let fuzzylite = std::path::Path::new("/usr/bin/fuzzylite");
        if !fuzzylite.exists() {
            eprintln!("SKIPPED: /usr/bin/fuzzylite not found (`apt-get install -y fuzzylite`)");
            return;
        }
        let dir = std::env::temp_dir().join(format!("from_fuzzylite_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fld = dir.join("ambient.fld");
        let xs: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
        let data: String = std::iter::once("ambient".to_string())
            .chain(xs.iter().map(|x| x.to_string()))
            .collect::<Vec<_>>()
            .join("\n");
        std::fs::write(&fld, data + "\n").unwrap();
        let fll = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/dimmer.fll");
        let out = std::process::Command::new(fuzzylite)
            .args(["-i", fll, "-of", "fld", "-d", fld.to_str().unwrap(), "-decimals", "12"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = String::from_utf8(out.stdout).unwrap();
        let theirs: Vec<f64> = text
            .lines()
            .skip(1)
            .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
            .collect();
        assert_eq!(theirs.len(), xs.len());
        let max = xs
            .iter()
            .zip(&theirs)
            .map(|(&x, &y)| (Dimmer::infer(x).power - y).abs())
            .fold(0.0, f64::max);
        eprintln!("max |compiled - fuzzylite| over {} inputs: {max:e}", xs.len());
        // 201 end-point samples against the midpoint rule over 200
        // intervals: they differ by O(1/200) only where an output set is
        // non-zero at an end of the universe, which no term here is
        // (measured: 5e-13).
        assert!(max < 1e-6, "{max}");
    }
}
