//! Property test of the command line: random argument vectors through
//! `Cli::try_parse_from` (clap plus the value parsers that check `--seeds`
//! and `--noise-scale`), in process. No panic; a refusal carries a message
//! and exit code 2 (0 only for `--help` / `--version`); an acceptance has
//! seeds and a noise scale inside their documented limits.
#![allow(clippy::unwrap_used)]

use clap::{CommandFactory, Parser, error::ErrorKind};
use nav_robot::bench::command::MAX_EPISODES;
use nav_robot::cli::{Cli, Command, MAX_NOISE_SCALE};
use nav_robot::sweep::MAX_SEEDS;
use proptest::prelude::*;

const WORDS: &[&str] = &[
    "run",
    "sweep",
    "bench",
    "feasibility",
    "study",
    "tune",
    "help",
    "--episodes",
    "--candidates",
    "--cell",
    "--json",
    "--no-escape",
    "--out",
    "--seed",
    "--seeds",
    "--noise-scale",
    "--specs",
    "--rt",
    "--ro",
    "--help",
    "-h",
    "--version",
    "-V",
    "--bogus",
    "-x",
    "--",
    "1..50",
    "1..=3",
    "5..2",
    "7,9..10",
    "0..18446744073709551615",
    ",",
    "",
    "x",
    "-1",
    "nan",
    "inf",
    "1e400",
    "100",
    "100.5",
    "0",
    "2",
    "-0.0",
    "18446744073709551616",
    "a.toml",
    "dir/",
];

fn arg() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => proptest::sample::select(WORDS).prop_map(str::to_string),
        1 => "\\PC{0,12}",
        1 => any::<f64>().prop_map(|x| x.to_string()),
        1 => (any::<u64>(), any::<u64>()).prop_map(|(a, b)| format!("{}..{}", a % 1000, b % 200_000)),
    ]
}

fn check(argv: &[String]) -> Result<(), TestCaseError> {
    let full: Vec<&str> =
        std::iter::once("nav-robot").chain(argv.iter().map(String::as_str)).collect();
    match Cli::try_parse_from(&full) {
        Ok(cli) => match cli.command {
            Command::Sweep(s) => {
                prop_assert!(!s.seeds.0.is_empty() && s.seeds.0.len() as u64 <= MAX_SEEDS);
                prop_assert!((0.0..=MAX_NOISE_SCALE).contains(&s.noise_scale), "{}", s.noise_scale);
            }
            Command::Bench(b) => prop_assert!((1..=MAX_EPISODES).contains(&b.episodes)),
            _ => {}
        },
        Err(e) => {
            let msg = e.render().to_string();
            prop_assert!(!msg.trim().is_empty());
            match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    prop_assert_eq!(e.exit_code(), 0)
                }
                _ => prop_assert_eq!(e.exit_code(), 2, "{}", msg),
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_argument_vectors(argv in proptest::collection::vec(arg(), 0..7)) {
        check(&argv)?;
    }

    #[test]
    fn sweep_with_random_values(seeds in arg(), scale in arg()) {
        check(&["sweep".into(), "--seeds".into(), seeds, "--noise-scale".into(), scale])?;
    }
}

#[test]
fn clap_definition_is_consistent() {
    Cli::command().debug_assert();
}

#[test]
fn known_bad_arguments_exit_2_with_their_reason() {
    let refuse = |args: &[&str]| {
        let e = Cli::try_parse_from(std::iter::once("nav-robot").chain(args.iter().copied()))
            .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        e.render().to_string()
    };
    assert!(refuse(&["sweep", "--seeds", "9..2"]).contains("empty seed range `9..2`"));
    assert!(
        refuse(&["sweep", "--seeds", "0..18446744073709551615"]).contains("more than 100000 seeds")
    );
    assert!(refuse(&["sweep", "--noise-scale", "nan"]).contains("must be in [0, 100], got NaN"));
    assert!(refuse(&["sweep", "--noise-scale=-1"]).contains("got -1"));
    assert!(refuse(&["run", "--seed", "-1"]).contains("unexpected argument '-1'"));
    assert!(refuse(&["run", "--seed=-1"]).contains("--seed"));
    assert!(refuse(&["fly"]).contains("fly"));
    // Episode and candidate counts: at least one, at most the documented caps
    // (a count of 2^64 - 1 used to reach the oracle's job list and abort on
    // capacity overflow).
    for cmd in ["bench", "feasibility", "study", "tune"] {
        assert!(refuse(&[cmd, "--episodes", "0"]).contains("0 is not in 1..=1000000"), "{cmd}");
        assert!(
            refuse(&[cmd, "--episodes", "18446744073709551615"]).contains("is not in 1..=1000000"),
            "{cmd}"
        );
    }
    assert!(refuse(&["tune", "--candidates", "0"]).contains("0 is not in 1..=10000"));
    assert!(refuse(&["feasibility", "--cell", "1e300"]).contains("got 1e300"));
    // And good ones parse to what they say.
    let cli =
        Cli::try_parse_from(["nav-robot", "sweep", "--seeds", "3,5..=6", "--noise-scale", "2"])
            .unwrap();
    let Command::Sweep(s) = cli.command else { panic!() };
    assert_eq!((s.seeds.0, s.noise_scale), (vec![3, 5, 6], 2.0));
}
