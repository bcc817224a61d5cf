//! `bench --report DIR` opens in headless Chromium without console errors
//! and shows its charts and gallery. Skipped, with a message, only when no
//! Chromium is installed (`CHROMIUM` names another binary; CI installs
//! Debian's `chromium`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn chromium() -> Option<PathBuf> {
    let candidates = [
        std::env::var("CHROMIUM").ok().map(PathBuf::from),
        Some(PathBuf::from("/usr/bin/chromium")),
        Some(PathBuf::from("/usr/bin/chromium-browser")),
    ];
    candidates.into_iter().flatten().find(|p| p.exists())
}

/// `--dump-dom` of `page`: (DOM, stderr log). Killed after a minute.
fn dump_dom(chromium: &Path, page: &Path, profile: &Path) -> (String, String) {
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let mut child = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(&url)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(60);
    while child.try_wait().unwrap().is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("chromium did not finish within a minute on {url}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let out = child.wait_with_output().unwrap();
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Console messages in Chromium's log (`INFO:CONSOLE(...)` lines).
fn console_lines(log: &str) -> Vec<&str> {
    log.lines().filter(|l| l.contains(":CONSOLE")).collect()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("nav-robot-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn report_opens_in_headless_chromium() {
    let Some(chromium) = chromium() else {
        eprintln!(
            "SKIPPED report_opens_in_headless_chromium: no chromium (install Debian's `chromium` \
             or set CHROMIUM=/path/to/chromium)"
        );
        return;
    };
    let dir = tmp("page");
    let out = Command::new(env!("CARGO_BIN_EXE_nav-robot"))
        .args([
            "bench",
            "--navigators",
            "fuzzy-it2,fuzzy-t1",
            "--families",
            "paper,clutter",
            "--episodes",
            "2",
            "--report",
            "report",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    // The log catches console errors: a page that logs one shows it.
    let control = dir.join("control.html");
    std::fs::write(&control, "<!DOCTYPE html><script>console.error('control-marker')</script>")
        .unwrap();
    let (_, log) = dump_dom(&chromium, &control, &dir.join("profile-control"));
    assert!(
        console_lines(&log).iter().any(|l| l.contains("control-marker")),
        "chromium's log shows no console messages, the check below would be blind:\n{log}"
    );

    let (dom, log) = dump_dom(&chromium, &dir.join("report/index.html"), &dir.join("profile"));
    assert_eq!(console_lines(&log), Vec::<&str>::new(), "console messages");
    for id in ["success-rate", "collision-rate", "gave-up-rate", "timeout-rate", "spl"] {
        assert!(
            dom.contains(&format!("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"{id}\"")),
            "no chart {id}"
        );
    }
    // 4 rate charts × 2 navigators × 2 families bars, and 2 × 2 SPL boxes.
    assert_eq!(dom.matches("class=\"bar\"").count(), 16);
    assert_eq!(dom.matches("class=\"box\"").count(), 4);
    // The gallery: every image is there, and is an SVG.
    let srcs: Vec<&str> =
        dom.split("<img src=\"").skip(1).map(|s| &s[..s.find('"').unwrap()]).collect();
    assert!(!srcs.is_empty(), "empty gallery (clutter episodes 0 and 1 fail for both navigators)");
    for s in &srcs {
        let f = dir.join("report").join(s);
        let body = std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        assert!(body.contains("<svg"), "{} is not an SVG", f.display());
    }
    assert!(dom.contains("nav-robot bench --navigators fuzzy-it2 --families clutter"));
    let _ = std::fs::remove_dir_all(&dir);
}
