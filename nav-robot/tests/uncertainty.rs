//! The uncertainty sources: applied as documented, seeded, deterministic,
//! and identical for two navigators on the same episode (paired).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::controllers::Controllers;
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sim::Sim;
use nav_robot::uncertainty::{Disturbances, Source, UncertaintyConfig, stream};
use rand::RngExt;
use rand_distr::StandardNormal;

#[test]
fn slip_and_noise_follow_the_documented_formula() {
    // v·(1 + σ ε)·(1 − slip u): ε then u per wheel, right wheel first, from
    // the actuator's own stream.
    let cfg = UncertaintyConfig { wheel_noise: 0.05, slip: 0.1, ..Default::default() };
    let mut d = Disturbances::new(&cfg, 42, 8);
    let mut rng = stream(42, Source::Actuator);
    for _ in 0..50 {
        let (r, l) = d.actuator.apply(0.4, -0.2);
        let mut expect = |v: f64| {
            let e: f64 = rng.sample(StandardNormal);
            let u: f64 = rng.random();
            v * (1.0 + 0.05 * e) * (1.0 - 0.1 * u)
        };
        let er = expect(0.4);
        assert_eq!(r, er);
        assert_eq!(l, expect(-0.2));
    }
}

#[test]
fn slip_statistics() {
    // Slip alone: the factor is 1 − 0.2 u, u ~ U(0, 1): mean 0.9, standard
    // deviation 0.2/√12 = 0.0577; over 20,000 draws the mean's standard
    // error is 0.0004.
    let cfg = UncertaintyConfig { slip: 0.2, ..Default::default() };
    let mut d = Disturbances::new(&cfg, 3, 8);
    let n = 10_000;
    let mut f = Vec::with_capacity(2 * n);
    for _ in 0..n {
        let (r, l) = d.actuator.apply(1.0, 1.0);
        f.push(r);
        f.push(l);
    }
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    let sd = (f.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / f.len() as f64).sqrt();
    assert!((mean - 0.9).abs() < 0.002, "{mean}");
    assert!((sd - 0.2 / 12f64.sqrt()).abs() < 0.002, "{sd}");
    assert!(f.iter().all(|&x| (0.8..=1.0).contains(&x)));
}

#[test]
fn bias_and_scale_per_sonar() {
    let cfg = UncertaintyConfig { sonar_bias: 0.05, sonar_scale: 0.1, ..Default::default() };
    let d = Disturbances::new(&cfg, 9, 3);
    let mut rng = stream(9, Source::Calibration);
    let mut expect = Vec::new();
    for _ in 0..3 {
        let zb: f64 = rng.sample(StandardNormal);
        let zk: f64 = rng.sample(StandardNormal);
        expect.push((1.0 + 0.1 * zk, 0.05 * zb));
    }
    let mut r = vec![2.0, 5.0, 1.0];
    d.calibration.apply(&mut r, 0.1, 5.0);
    assert_eq!(r[0], (expect[0].0 * 2.0 + expect[0].1).clamp(0.1, 5.0));
    assert_eq!(r[1], 5.0, "no echo stays no echo");
    assert_eq!(r[2], (expect[2].0 * 1.0 + expect[2].1).clamp(0.1, 5.0));
    assert!(r[0] != 2.0 && r[2] != 1.0);
}

#[test]
fn heading_drift_is_a_random_walk() {
    // After n steps of σ the drift is N(0, n σ²): over 400 episodes of 100
    // steps with σ = 0.01, the sample variance is near 100·10⁻⁴ = 0.01
    // (relative standard error √(2/400) = 7 %).
    let cfg = UncertaintyConfig { heading_drift: 0.01, ..Default::default() };
    let finals: Vec<f64> = (0..400)
        .map(|s| {
            let mut d = Disturbances::new(&cfg, s, 8);
            (0..100).map(|_| d.odometry.advance()).last().unwrap()
        })
        .collect();
    let var = finals.iter().map(|x| x * x).sum::<f64>() / finals.len() as f64;
    assert!((var - 0.01).abs() < 0.003, "{var}");
}

#[test]
fn level_scales_every_magnitude_but_latency() {
    let u = UncertaintyConfig { latency_steps: 1, ..UncertaintyConfig::combined(4.0) }.scaled();
    assert!((u.wheel_noise - 0.2).abs() < 1e-15 && (u.slip - 0.2).abs() < 1e-15);
    assert!((u.sonar_bias - 0.08).abs() < 1e-15 && (u.sonar_scale - 0.08).abs() < 1e-15);
    assert!((u.heading_drift - 2f64.to_radians()).abs() < 1e-15);
    assert_eq!(u.latency_steps, 1);
    assert!(UncertaintyConfig::combined(0.0).scaled().wheel_noise == 0.0);
    assert_eq!(
        UncertaintyConfig { slip: 0.5, level: 3.0, ..Default::default() }.check(),
        Err("slip")
    );
    assert_eq!(UncertaintyConfig { level: f64::NAN, ..Default::default() }.check(), Err("level"));
}

#[test]
fn paired_navigators_meet_the_same_disturbances() {
    // The actuator's factors do not depend on the commands: two navigators
    // commanding different speeds see the same per-step factors.
    let cfg = UncertaintyConfig::combined(2.0);
    let (mut a, mut b) = (Disturbances::new(&cfg, 5, 8), Disturbances::new(&cfg, 5, 8));
    for k in 0..100 {
        let (ra, la) = a.actuator.apply(0.5, 0.25);
        let v = 0.1 + 0.003 * k as f64;
        let (rb, lb) = b.actuator.apply(v, 2.0 * v);
        assert!((ra / 0.5 - rb / v).abs() < 1e-12 && (la / 0.25 - lb / (2.0 * v)).abs() < 1e-12);
        assert_eq!(a.odometry.advance(), b.odometry.advance());
    }
    assert_eq!(a.calibration, b.calibration);
}

#[test]
fn disturbed_episodes_are_deterministic_and_differ_from_clean_ones() {
    let mut sc = Scenario::from_file(&paper_scenarios()[0]).unwrap();
    let clean = nav_robot::csv::to_csv(
        &Sim::with_controllers(sc.clone(), Controllers::default_pair().unwrap()).run(),
    );
    sc.uncertainty = UncertaintyConfig { latency_steps: 1, ..UncertaintyConfig::combined(1.0) };
    let run = || {
        nav_robot::csv::to_csv(
            &Sim::with_controllers(sc.clone(), Controllers::default_pair().unwrap()).run(),
        )
    };
    let (x, y) = (run(), run());
    assert_eq!(x, y);
    assert_ne!(x, clean);
    // Latency 1: the first step does not move the robot.
    let second: Vec<&str> = x.lines().nth(2).unwrap().split(',').collect();
    let first: Vec<&str> = x.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(first[1..4], second[1..4]);
}

#[test]
fn collisions_say_who_hit_whom() {
    use nav_robot::metrics::Contact;
    // A box ahead: driving into it is the robot's doing.
    let wall = "time_limit = 20\ntolerance = 0.2\nstart = { x = 0, y = 0 }\ntarget = [4, 0]\n\
                [[obstacles]]\nvertices = [[1, -1], [1.2, -1], [1.2, 1], [1, 1]]\n\
                [sonar]\nrings = []\n";
    let sc = Scenario::from_str_at(wall, "wall.toml".as_ref()).unwrap();
    let m = Sim::with_controllers(sc, Controllers::default_pair().unwrap()).run().metrics;
    assert!(m.collision, "{m:?}");
    assert_eq!(m.contact, Contact::RobotHit);
    // A box overtaking the robot from behind at 1 m/s (the robot drives at
    // about 0.45 m/s, blind behind): the mover's doing.
    let mover = "time_limit = 20\ntolerance = 0.2\nstart = { x = 0, y = 0 }\ntarget = [8, 0]\n\
                 [[moving]]\nvertices = [[-0.1, -0.3], [0.1, -0.3], [0.1, 0.3], [-0.1, 0.3]]\n\
                 waypoints = [[-1.5, 0], [9, 0]]\nspeed = 1.0\n[sonar]\nrings = []\n";
    let sc = Scenario::from_str_at(mover, "mover.toml".as_ref()).unwrap();
    let m = Sim::with_controllers(sc, Controllers::default_pair().unwrap()).run().metrics;
    assert!(m.collision, "{m:?}");
    assert_eq!(m.contact, Contact::HitByMover);
}

#[test]
fn wheel_accel_ramps_the_wheels_and_is_not_scaled() {
    // 0.5 m/s² and 0.1 s periods: a wheel gains at most 0.05 m/s per
    // period, so after k periods of a 0.3 m/s command it turns at
    // min(0.05 k, 0.3); the robot then covers Σ 0.1 · min(0.05 k, 0.3).
    let mut d = Disturbances::new(
        &UncertaintyConfig { wheel_accel: 0.5, ..UncertaintyConfig::combined(0.0) },
        1,
        8,
    );
    let mut travelled = 0.0;
    for k in 1..=10 {
        let (r, l) = d.inertia.apply((0.3, 0.3), 0.1);
        let expect = (0.05 * k as f64).min(0.3);
        assert!((r - expect).abs() < 1e-12 && (l - expect).abs() < 1e-12, "{k}: {r}");
        travelled += 0.1 * r;
    }
    // 0.1 · (0.05 + 0.10 + … + 0.30 + 4 · 0.3) = 0.1 · (1.05 + 1.2).
    assert!((travelled - 0.225).abs() < 1e-12, "{travelled}");
    // Braking the same way: from 0.3 to 0 takes six periods.
    let (r, _) = d.inertia.apply((0.0, 0.0), 0.1);
    assert!((r - 0.25).abs() < 1e-12);
    let u = UncertaintyConfig { wheel_accel: 0.5, ..UncertaintyConfig::combined(4.0) }.scaled();
    assert_eq!(u.wheel_accel, 0.5);
    assert_eq!(
        UncertaintyConfig { wheel_accel: -1.0, ..Default::default() }.check(),
        Err("wheel_accel")
    );
    // In a run: the paper-1 robot under a 0.5 m/s² limit is nearer its
    // start after one period than without it (the trace's first row is
    // the start).
    let mut sc = Scenario::from_file(&paper_scenarios()[0]).unwrap();
    let moved = |sc: &Scenario| -> f64 {
        let csv = nav_robot::csv::to_csv(
            &Sim::with_controllers(sc.clone(), Controllers::default_pair().unwrap()).run(),
        );
        let xy = |row: usize| -> (f64, f64) {
            let f: Vec<f64> = csv
                .lines()
                .nth(row)
                .unwrap()
                .split(',')
                .skip(1)
                .take(2)
                .map(|v| v.parse().unwrap())
                .collect();
            (f[0], f[1])
        };
        let ((x0, y0), (x1, y1)) = (xy(1), xy(2));
        (x1 - x0).hypot(y1 - y0)
    };
    let free = moved(&sc);
    sc.uncertainty.wheel_accel = 0.5;
    let limited = moved(&sc);
    assert!(limited > 0.0 && limited < free, "{free} {limited}");
}
