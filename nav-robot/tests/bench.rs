//! `nav-robot bench`: the JSON schema (an insta snapshot), determinism
//! across thread counts, sharded + merged = unsharded, merge errors, and
//! the reproduce command of one episode.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::bench::progress::Progress;
use nav_robot::bench::shard::Shard;
use nav_robot::bench::{BenchConfig, BenchResult, json, merge, runner};
use nav_robot::families::split::Split;
use nav_robot::families::{Family, clutter, dynamic, paper, trap};
use std::path::{Path, PathBuf};
use std::process::Command;

fn config(navigators: &[&str], families: &[Family], episodes: u64) -> BenchConfig {
    BenchConfig {
        navigators: navigators.iter().map(|s| s.to_string()).collect(),
        families: families.to_vec(),
        episodes,
        seed: 1,
        split: Split::Test,
        only: None,
    }
}

fn run(cfg: &BenchConfig, shard: Shard) -> BenchResult {
    let factories = runner::prepare(cfg, &Default::default()).unwrap();
    runner::run(cfg, shard, &factories, &Progress::off()).unwrap()
}

/// The JSON without its `timing` member (the only machine-dependent part).
fn without_timing(text: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    let t = v.as_object_mut().unwrap().remove("timing");
    assert!(t.is_some(), "no timing member");
    serde_json::to_string_pretty(&v).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("nav-robot-bench-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn nav_robot(args: &[&str], dir: &Path) -> std::process::Output {
    let out =
        Command::new(env!("CARGO_BIN_EXE_nav-robot")).args(args).current_dir(dir).output().unwrap();
    assert!(
        out.status.success(),
        "nav-robot {args:?}: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// A tiny bench (two navigators, two families, two episodes): the whole
/// file's layout and numbers, timing redacted. Read the snapshot before
/// accepting a change: the numbers are the navigators' behaviour.
#[test]
fn json_schema_snapshot() {
    let cfg = config(&["fuzzy-it2", "fuzzy-t1"], &[paper::FAMILY, clutter::FAMILY], 2);
    let text = json::to_string(&run(&cfg, Shard::WHOLE)).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    // Hand checks of the layout, independent of the snapshot.
    assert_eq!(v["schema"], "nav-robot-bench/2");
    assert_eq!(v["episodes"].as_array().unwrap().len(), 4);
    assert_eq!(v["episodes"][0]["runs"].as_array().unwrap().len(), 2);
    assert_eq!(v["episodes"][0]["runs"][0].as_array().unwrap().len(), 7);
    assert_eq!(v["summary"]["cells"].as_array().unwrap().len(), 4);
    // One pair per family, and the pooled one.
    assert_eq!(v["summary"]["paired"].as_array().unwrap().len(), 3);
    assert_eq!(v["timing"]["cells"].as_array().unwrap().len(), 4);
    insta::assert_json_snapshot!("bench_tiny", v, {
        ".timing.wall_s" => "[wall_s]",
        ".timing.cells[].step_ns" => "[step_ns]",
        ".timing.cells[].us_per_step" => "[us_per_step]",
    });
}

/// Reading a file back and writing it again gives the same text, and the
/// merged file of one whole run is that run.
#[test]
fn json_round_trips() {
    let cfg = config(&["fuzzy-it2"], &[paper::FAMILY, trap::FAMILY], 3);
    let r = run(&cfg, Shard::WHOLE);
    let text = json::to_string(&r).unwrap();
    let back = json::from_str(&text).unwrap();
    assert_eq!(back, r);
    assert_eq!(json::to_string(&back).unwrap(), text);
    // Bad files: a located, typed error each.
    let bad_schema = text.replace("nav-robot-bench/2", "nav-robot-bench/0");
    assert!(matches!(json::from_str(&bad_schema), Err(json::JsonError::Schema { .. })));
    let bad_outcome = text.replacen("[\"success\"", "[\"arrived\"", 1);
    let e = json::from_str(&bad_outcome).unwrap_err();
    assert!(e.to_string().contains("unknown outcome `arrived`"), "{e}");
    assert!(matches!(json::from_str("{\"schema\": 3}"), Err(json::JsonError::Parse(_))));
}

/// One and two rayon threads give the identical JSON (timing aside).
#[test]
fn deterministic_across_thread_counts() {
    let cfg = config(&["fuzzy-it2", "fuzzy-t1"], &[dynamic::FAMILY, paper::FAMILY], 3);
    let with = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| json::to_string(&run(&cfg, Shard::WHOLE)).unwrap())
    };
    let (one, two) = (with(1), with(2));
    assert_eq!(without_timing(&one), without_timing(&two));
}

/// `bench --shard K/3 --json` three times, then `bench-merge`: the same
/// bytes as the unsharded `--json`, except the timing member. Five
/// episodes over three shards: slices of 2, 2 and 1.
#[test]
fn sharded_and_merged_equals_unsharded() {
    let dir = tmp("shards");
    let common = [
        "bench",
        "--navigators",
        "fuzzy-it2,fuzzy-t1",
        "--families",
        "trap,paper",
        "--episodes",
        "5",
        "--seed",
        "3",
    ];
    let with = |extra: &[&str]| {
        let mut a: Vec<&str> = common.to_vec();
        a.extend_from_slice(extra);
        nav_robot(&a, &dir)
    };
    with(&["--json", "whole.json"]);
    for k in 1..=3 {
        let (s, f) = (format!("{k}/3"), format!("part{k}.json"));
        with(&["--shard", &s, "--json", &f]);
    }
    let merged = nav_robot(
        &["bench-merge", "part3.json", "part1.json", "part2.json", "--json", "merged.json"],
        &dir,
    );
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    // The shards are disjoint and smaller.
    let eps = |f: &str| {
        let v: serde_json::Value = serde_json::from_str(&read(f)).unwrap();
        v["episodes"].as_array().unwrap().len()
    };
    assert_eq!((eps("part1.json"), eps("part2.json"), eps("part3.json")), (4, 4, 2));
    assert_eq!(without_timing(&read("merged.json")), without_timing(&read("whole.json")));
    // Everything but the timing member is byte-equal in the files themselves.
    let cut = |t: String| t[..t.find("\"timing\"").unwrap()].to_string();
    assert_eq!(cut(read("merged.json")), cut(read("whole.json")));
    // The printed table of the merge is the whole run's (its first line has
    // the wall time, the us/step column the timing).
    let table = String::from_utf8(merged.stdout).unwrap();
    assert!(table.contains("shard 1/1"), "{table}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn merge_rejects_incomplete_or_mixed_shards() {
    let cfg = config(&["fuzzy-it2"], &[paper::FAMILY], 4);
    let part = |k| (PathBuf::from(format!("p{k}")), run(&cfg, Shard { index: k, count: 2 }));
    let e = merge::merge(vec![part(1)]).unwrap_err();
    assert_eq!(e, merge::MergeError::MissingShard(Shard { index: 2, count: 2 }));
    let e = merge::merge(vec![part(1), part(1)]).unwrap_err();
    assert!(matches!(e, merge::MergeError::DuplicateShard { .. }), "{e}");
    let other = config(&["fuzzy-it2"], &[paper::FAMILY], 5);
    let mixed = (PathBuf::from("q"), run(&other, Shard { index: 2, count: 2 }));
    let e = merge::merge(vec![part(1), mixed]).unwrap_err();
    assert!(matches!(e, merge::MergeError::Config { .. }), "{e}");
    let whole = (PathBuf::from("w"), run(&cfg, Shard::WHOLE));
    let e = merge::merge(vec![part(1), whole]).unwrap_err();
    assert!(matches!(e, merge::MergeError::ShardCount { .. }), "{e}");
    // A shard file with one episode taken out.
    let (p, mut r) = part(2);
    r.rows.pop();
    let e = merge::merge(vec![part(1), (p, r)]).unwrap_err();
    assert_eq!(e, merge::MergeError::Missing { family: paper::FAMILY, index: 3 });
    // The same episode in two shards (an odd one copied into shard 1).
    let (p1, mut r1) = part(1);
    let dup = part(2).1.rows[0].clone();
    r1.rows.push(dup);
    let e = merge::merge(vec![(p1, r1), part(2)]).unwrap_err();
    assert_eq!(e, merge::MergeError::Duplicate { family: paper::FAMILY, index: 1 });
    // An episode beyond the config, and a shard count no file could fill.
    let (p1, mut r1) = part(1);
    let mut extra = r1.rows[0].clone();
    extra.index = 9;
    r1.rows.push(extra);
    let e = merge::merge(vec![(p1, r1), part(2)]).unwrap_err();
    assert_eq!(e, merge::MergeError::Unexpected { family: paper::FAMILY, index: 9 });
    let (p, mut r) = part(1);
    r.shard = Shard { index: 1, count: u64::MAX };
    let e = merge::merge(vec![(p, r)]).unwrap_err();
    assert_eq!(e, merge::MergeError::MissingShard(Shard { index: 2, count: u64::MAX }));
    assert!(merge::merge(vec![part(2), part(1)]).is_ok());
}

/// The gallery's command (`bench --only I --trace DIR`) re-runs exactly
/// episode I: the same record as in the full run, and its files.
#[test]
fn only_reproduces_one_episode() {
    let cfg = config(&["fuzzy-it2"], &[clutter::FAMILY], 3);
    let full = run(&cfg, Shard::WHOLE);
    let dir = tmp("only");
    nav_robot(
        &[
            "bench",
            "--navigators",
            "fuzzy-it2",
            "--families",
            "clutter",
            "--seed",
            "1",
            "--split",
            "test",
            "--only",
            "2",
            "--trace",
            "trace",
            "--json",
            "one.json",
        ],
        &dir,
    );
    let one = json::from_str(&std::fs::read_to_string(dir.join("one.json")).unwrap()).unwrap();
    assert_eq!(one.rows.len(), 1);
    assert_eq!(one.rows[0], full.rows[2]);
    for ext in ["toml", "csv", "svg"] {
        let f = dir.join("trace").join(format!("fuzzy-it2-clutter-2.{ext}"));
        assert!(f.exists(), "{} missing", f.display());
    }
    // The paper navigator keeps no map: no map plot.
    assert!(!dir.join("trace/fuzzy-it2-clutter-2-map.svg").exists());
    // The written scenario loads as an ordinary scenario file.
    let sc = nav_robot::scenario::Scenario::from_file(dir.join("trace/fuzzy-it2-clutter-2.toml"));
    assert!(sc.is_ok(), "{:?}", sc.err());
    // The gallery's other command: `gen` the scene, `run` it.
    let cmd = nav_robot::bench::report::gen_run_command(&full, "fuzzy-it2", &full.rows[2]);
    let (gen_cmd, run_cmd) = cmd.split_once(" && ").unwrap();
    let words = |c: &str| c.split(' ').skip(1).map(str::to_string).collect::<Vec<_>>();
    nav_robot(&words(gen_cmd).iter().map(String::as_str).collect::<Vec<_>>(), &dir);
    let mut run_args = words(run_cmd);
    run_args.extend(["--json", "--out", "run-out"].map(String::from));
    let out = Command::new(env!("CARGO_BIN_EXE_nav-robot"))
        .args(&run_args)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_ne!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rec = &full.rows[2].runs[0];
    let close = |k: &str, want: f64| {
        let got = m[0][k].as_f64().unwrap();
        assert!((got - want).abs() <= 1e-6, "{k}: run {got}, bench {want}");
    };
    close("time_s", rec.time_s);
    close("path_length_m", rec.path_m);
    close("min_clearance_m", rec.min_clearance_m);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bad options give a clear error and exit 2.
#[test]
fn bad_options_are_reported() {
    let dir = tmp("bad");
    for (args, needle) in [
        (vec!["bench", "--shard", "4/3"], "1 ≤ K ≤ N"),
        (vec!["bench", "--navigators", "nope"], "unknown navigator"),
        (vec!["bench", "--families", "mazes"], "office"),
        (vec!["bench", "--families", "maze", "--split", "dev"], "held out"),
        (vec!["bench-merge", "missing.json"], "missing.json"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_nav-robot"))
            .args(&args)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A small valid file, made once.
fn valid_file() -> &'static str {
    static FILE: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    FILE.get_or_init(|| {
        let cfg = config(&["fuzzy-it2", "fuzzy-t1"], &[paper::FAMILY], 2);
        json::to_string(&run(&cfg, Shard { index: 1, count: 2 })).unwrap()
    })
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]

    /// Any text: an error or a run, never a panic.
    #[test]
    fn reading_arbitrary_text_never_panics(s in "\\PC*") {
        let _ = json::from_str(&s);
    }

    /// A valid file with up to three characters replaced by JSON-ish ones
    /// (digits, signs, brackets, the shard's slash): reading and merging
    /// it gives a result or an error, never a panic or a huge allocation.
    #[test]
    fn reading_and_merging_a_damaged_file_never_panics(
        edits in proptest::collection::vec((0usize..100_000, 0usize..18), 1..4)
    ) {
        const CHARS: &[u8] = b"0123456789-.,:[]{}/";
        let mut bytes = valid_file().as_bytes().to_vec();
        for (pos, c) in edits {
            let at = pos % bytes.len();
            bytes[at] = CHARS[c];
        }
        if let Ok(text) = String::from_utf8(bytes)
            && let Ok(r) = json::from_str(&text)
        {
            let summary = nav_robot::bench::aggregate::summarise(&r);
            let _ = nav_robot::bench::table::cells(&r, &summary);
            let _ = merge::merge(vec![(PathBuf::from("damaged"), r)]);
        }
    }
}

/// `--trace` also plots a mapping navigator's echo map and route at the
/// end of the episode, next to the trajectory plot.
#[test]
fn trace_plots_the_route_navigators_map() {
    let dir = tmp("trace-map");
    let args = ["bench", "--navigators", "fuzzy-route", "--families", "corridor", "--seed", "1"];
    nav_robot(&[&args[..], &["--split", "test", "--only", "0", "--trace", "trace"]].concat(), &dir);
    let svg = std::fs::read_to_string(dir.join("trace/fuzzy-route-corridor-0-map.svg")).unwrap();
    // Walls seen along a corridor: many cells drawn, each state in the
    // legend, and the true outlines over them.
    assert!(svg.matches("<rect").count() > 50, "{} rects", svg.matches("<rect").count());
    for text in ["occupied, seen from close by", "blocked (inflation)", "route last planned"] {
        assert!(svg.contains(text), "{text} missing");
    }
    assert!(svg.contains("the echo map and route at the end"));
}
