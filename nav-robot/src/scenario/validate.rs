//! Every number of a parsed scenario checked against [`super::limits`]:
//! finite and in range, polygons simple, and the episode's worst-case work
//! bounded. A failure names the offending key ([`KeyPath`]), which the
//! loader turns into `file:line:col`.

use super::limits::{self, Range};
use super::{MovingSpec, ObstacleSpec, Scenario, Start};
use crate::geometry::Vec2;
use crate::navigator::NavigatorConfig;
use crate::robot::RobotParams;
use crate::sonar::{SonarConfig, SonarMount};
use crate::uncertainty::UncertaintyConfig;
use std::fmt;

/// One step of a path into the scenario document.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// A table key.
    Field(&'static str),
    /// An array index (0-based).
    Index(usize),
}

/// Where in the document a value lives, e.g. `obstacles[2].vertices[1][0]`.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct KeyPath(pub Vec<Key>);

impl KeyPath {
    fn with(&self, k: Key) -> KeyPath {
        let mut p = self.clone();
        p.0.push(k);
        p
    }

    fn field(&self, name: &'static str) -> KeyPath {
        self.with(Key::Field(name))
    }

    fn index(&self, i: usize) -> KeyPath {
        self.with(Key::Index(i))
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (n, k) in self.0.iter().enumerate() {
            match k {
                Key::Field(s) if n == 0 => write!(f, "{s}")?,
                Key::Field(s) => write!(f, ".{s}")?,
                Key::Index(i) => write!(f, "[{i}]")?,
            }
        }
        Ok(())
    }
}

/// A number as an error message shows it: in exponent form when plain
/// decimals would spell out hundreds of digits (`1e300`, not a 301-digit
/// integer) or only zeros (`1e-12`).
pub(crate) struct Shown(pub(crate) f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a.is_finite() && a != 0.0 && !(1e-6..1e15).contains(&a) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// What is wrong with a value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Violation {
    /// NaN or ±∞.
    #[error("must be a finite number, got {value}")]
    NotFinite {
        /// The value.
        value: f64,
    },
    /// Outside its documented range.
    #[error("must be in {range}, got {}", Shown(*value))]
    OutOfRange {
        /// The value.
        value: f64,
        /// The allowed range.
        range: Range,
    },
    /// Must not be below another setting.
    #[error("is {}, below `{other}` = {bound}", Shown(*value))]
    BelowOther {
        /// The value.
        value: f64,
        /// The other setting.
        other: &'static str,
        /// Its value.
        bound: f64,
    },
    /// Must be strictly below another setting.
    #[error("is {}, not below `{other}` = {bound}", Shown(*value))]
    NotBelowOther {
        /// The value.
        value: f64,
        /// The other setting.
        other: &'static str,
        /// Its value.
        bound: f64,
    },
    /// `ceil(time_limit / dt)` exceeds [`limits::MAX_STEPS`].
    #[error("asks for {steps:.0} control steps (time_limit / dt); at most {max} are allowed")]
    TooManySteps {
        /// The steps asked for.
        steps: f64,
        /// The limit.
        max: u64,
    },
    /// A list longer than its limit.
    #[error("has {count} entries; at most {max} are allowed")]
    TooMany {
        /// Entries given.
        count: usize,
        /// The limit.
        max: usize,
    },
    /// The worst-case work of one episode exceeds [`limits::MAX_WORK`].
    #[error(
        "asks for up to {work:.2e} ray–edge tests per episode (steps × 8 · (rays + vertices) · edges); at most {max:.0e}"
    )]
    TooMuchWork {
        /// The bound for this scenario.
        work: f64,
        /// The limit.
        max: f64,
    },
    /// A polygon with fewer than three vertices.
    #[error("has {count} vertices; a polygon needs at least 3")]
    TooFewVertices {
        /// Vertices given.
        count: usize,
    },
    /// A vertex given twice.
    #[error("vertex {index} repeats vertex {first}")]
    RepeatedVertex {
        /// The first occurrence.
        first: usize,
        /// The repetition.
        index: usize,
    },
    /// Collinear vertices: no area.
    #[error("has zero area")]
    ZeroArea,
    /// Two edges cross or touch.
    #[error("is not simple: edge {a} meets edge {b} (edge k runs from vertex k to k + 1)")]
    SelfIntersecting {
        /// One edge.
        a: usize,
        /// The other.
        b: usize,
    },
    /// A moving obstacle without waypoints.
    #[error("needs at least one waypoint")]
    NoWaypoints,
    /// The robot's footprint overlaps an obstacle at the start.
    #[error("puts the robot's footprint on an obstacle")]
    StartCollides,
    /// Every point within `tolerance` of the target lies inside a static
    /// obstacle, so the robot's centre can never come that near.
    #[error(
        "lies inside `obstacles[{obstacle}]`, {depth:.3} m from its edge: every point within `tolerance` = {tolerance} m of it is inside, so it cannot be reached"
    )]
    TargetBuried {
        /// The obstacle's index.
        obstacle: usize,
        /// The target's distance to the obstacle's edge, metres.
        depth: f64,
        /// The scenario's tolerance, metres.
        tolerance: f64,
    },
}

/// A violation and the key it is about.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{key}` {violation}")]
pub struct Invalid {
    /// The key.
    pub key: KeyPath,
    /// What is wrong.
    #[source]
    pub violation: Violation,
}

type Check = Result<(), Invalid>;

fn fail(key: KeyPath, violation: Violation) -> Check {
    Err(Invalid { key, violation })
}

fn num(key: KeyPath, value: f64, range: Range) -> Check {
    if !value.is_finite() {
        fail(key, Violation::NotFinite { value })
    } else if !range.contains(value) {
        fail(key, Violation::OutOfRange { value, range })
    } else {
        Ok(())
    }
}

fn point(key: KeyPath, p: Vec2) -> Check {
    num(key.index(0), p[0], limits::COORD)?;
    num(key.index(1), p[1], limits::COORD)
}

fn count(key: KeyPath, n: usize, max: usize) -> Check {
    if n > max { fail(key, Violation::TooMany { count: n, max }) } else { Ok(()) }
}

fn at_least(key: KeyPath, value: f64, other: &'static str, bound: f64) -> Check {
    if value < bound { fail(key, Violation::BelowOther { value, other, bound }) } else { Ok(()) }
}

fn below(key: KeyPath, value: f64, other: &'static str, bound: f64) -> Check {
    if value >= bound {
        fail(key, Violation::NotBelowOther { value, other, bound })
    } else {
        Ok(())
    }
}

fn polygon(key: KeyPath, vs: &[Vec2]) -> Check {
    count(key.clone(), vs.len(), limits::MAX_POLYGON_VERTICES)?;
    for (i, v) in vs.iter().enumerate() {
        point(key.index(i), *v)?;
    }
    super::polygon::check(vs).or_else(|(violation, at)| {
        fail(at.map_or_else(|| key.clone(), |i| key.index(i)), violation)
    })
}

fn start(key: KeyPath, s: &Start) -> Check {
    let Start { x, y, heading_deg } = *s;
    num(key.field("x"), x, limits::COORD)?;
    num(key.field("y"), y, limits::COORD)?;
    num(key.field("heading_deg"), heading_deg, limits::HEADING_DEG)
}

// The structs are destructured whole, here and below, so that a new field
// is a compile error until it is checked (or marked `_` for non-numbers).
fn obstacle(key: KeyPath, o: &ObstacleSpec) -> Check {
    let ObstacleSpec { name: _, vertices } = o;
    polygon(key.field("vertices"), vertices)
}

fn moving(key: KeyPath, m: &MovingSpec) -> Check {
    let MovingSpec { name: _, vertices, waypoints, speed, mode: _, phase } = m;
    num(key.field("phase"), *phase, limits::PHASE)?;
    polygon(key.field("vertices"), vertices)?;
    let w = key.field("waypoints");
    if waypoints.is_empty() {
        return fail(w, Violation::NoWaypoints);
    }
    count(w.clone(), waypoints.len(), limits::MAX_WAYPOINTS)?;
    for (i, p) in waypoints.iter().enumerate() {
        point(w.index(i), *p)?;
    }
    num(key.field("speed"), *speed, limits::SPEED)
}

fn sonar(key: KeyPath, c: &SonarConfig) -> Check {
    let SonarConfig {
        rings,
        mounts,
        cone_deg,
        rays_per_sonar,
        min_range,
        max_range,
        incidence_cutoff_deg,
        corner_echoes: _,
        noise_sigma,
        noise_prop,
        dropout,
    } = c;
    let (cone_deg, rays_per_sonar, min_range, max_range) =
        (*cone_deg, *rays_per_sonar, *min_range, *max_range);
    let (incidence_cutoff_deg, noise_sigma, noise_prop, dropout) =
        (*incidence_cutoff_deg, *noise_sigma, *noise_prop, *dropout);
    count(key.field("rings"), rings.len(), 2)?;
    if let Some(ms) = mounts {
        let mk = key.field("mounts");
        count(mk.clone(), ms.len(), limits::MAX_SONARS)?;
        for (i, m) in ms.iter().enumerate() {
            let SonarMount { x, y, angle_deg } = *m;
            num(mk.index(i).field("x"), x, limits::MOUNT_OFFSET)?;
            num(mk.index(i).field("y"), y, limits::MOUNT_OFFSET)?;
            num(mk.index(i).field("angle_deg"), angle_deg, limits::HEADING_DEG)?;
        }
    }
    num(key.field("cone_deg"), cone_deg, limits::CONE_DEG)?;
    let (lo, hi) = limits::RAYS_PER_SONAR;
    if !(lo..=hi).contains(&rays_per_sonar) {
        return fail(
            key.field("rays_per_sonar"),
            Violation::OutOfRange {
                value: rays_per_sonar as f64,
                range: Range::closed(lo as f64, hi as f64),
            },
        );
    }
    num(key.field("max_range"), max_range, limits::MAX_RANGE)?;
    num(key.field("min_range"), min_range, Range::closed(0.0, limits::MAX_RANGE.max))?;
    below(key.field("min_range"), min_range, "sonar.max_range", max_range)?;
    num(key.field("incidence_cutoff_deg"), incidence_cutoff_deg, limits::INCIDENCE_CUTOFF_DEG)?;
    num(key.field("noise_sigma"), noise_sigma, limits::NOISE)?;
    num(key.field("noise_prop"), noise_prop, limits::NOISE)?;
    num(key.field("dropout"), dropout, limits::PROBABILITY)
}

fn uncertainty(key: KeyPath, u: &UncertaintyConfig) -> Check {
    let UncertaintyConfig {
        level,
        wheel_noise,
        slip,
        sonar_bias,
        sonar_scale,
        heading_drift,
        latency_steps,
        wheel_accel,
    } = *u;
    num(key.field("level"), level, limits::UNCERTAINTY_LEVEL)?;
    num(key.field("wheel_noise"), wheel_noise, limits::NOISE)?;
    num(key.field("slip"), slip, limits::PROBABILITY)?;
    // Slip is a fraction of the wheel speed, also after `level` scales it.
    num(key.field("slip"), level * slip, limits::PROBABILITY)?;
    num(key.field("sonar_bias"), sonar_bias, limits::NOISE)?;
    num(key.field("sonar_scale"), sonar_scale, limits::NOISE)?;
    num(key.field("heading_drift"), heading_drift, limits::HEADING_DRIFT)?;
    num(key.field("wheel_accel"), wheel_accel, limits::WHEEL_ACCEL)?;
    let max = UncertaintyConfig::MAX_LATENCY_STEPS;
    if latency_steps > max {
        return fail(
            key.field("latency_steps"),
            Violation::OutOfRange {
                value: latency_steps as f64,
                range: Range::closed(0.0, max as f64),
            },
        );
    }
    Ok(())
}

fn robot(key: KeyPath, r: &RobotParams) -> Check {
    let RobotParams { wheel_separation, max_wheel_speed, length, width } = *r;
    num(key.field("wheel_separation"), wheel_separation, limits::ROBOT_SIZE)?;
    num(key.field("max_wheel_speed"), max_wheel_speed, limits::WHEEL_SPEED)?;
    num(key.field("length"), length, limits::ROBOT_SIZE)?;
    num(key.field("width"), width, limits::ROBOT_SIZE)
}

fn navigator(key: KeyPath, c: &NavigatorConfig) -> Check {
    let NavigatorConfig {
        switch_on,
        switch_off,
        stuck_time,
        progress_eps,
        escape: _,
        follow_distance,
        follow_guard,
        front_sector_deg,
        follow_lost,
        leave_margin,
        mline_tolerance,
        leave_clear,
        slow_distance,
        stop_distance,
        follow_timeout,
    } = *c;
    let d = limits::NAV_DISTANCE;
    for (name, v) in [
        ("switch_on", switch_on),
        ("switch_off", switch_off),
        ("progress_eps", progress_eps),
        ("follow_distance", follow_distance),
        ("follow_guard", follow_guard),
        ("follow_lost", follow_lost),
        ("leave_margin", leave_margin),
        ("mline_tolerance", mline_tolerance),
        ("leave_clear", leave_clear),
        ("slow_distance", slow_distance),
        ("stop_distance", stop_distance),
    ] {
        num(key.field(name), v, d)?;
    }
    num(key.field("stuck_time"), stuck_time, limits::NAV_TIME)?;
    num(key.field("follow_timeout"), follow_timeout, limits::NAV_TIME)?;
    num(key.field("front_sector_deg"), front_sector_deg, limits::NAV_ANGLE_DEG)?;
    // Hysteresis (Fig. 4): FLC-RO hands back only farther than it took over.
    at_least(key.field("switch_off"), switch_off, "navigator.switch_on", switch_on)?;
    // The governor's ramp runs from stop_distance up to slow_distance.
    at_least(key.field("slow_distance"), slow_distance, "navigator.stop_distance", stop_distance)
}

/// Checks every number of `s`; the first violation found, in document
/// order of the schema, is returned.
pub(crate) fn check(s: &Scenario) -> Result<(), Invalid> {
    let root = KeyPath::default();
    let Scenario {
        name: _,
        description: _,
        dt,
        time_limit,
        seed: _,
        tolerance,
        start: st,
        target,
        bounds,
        obstacles,
        moving: movers,
        sonar: so,
        robot: ro,
        navigator: nav,
        uncertainty: unc,
    } = s;
    num(root.field("dt"), *dt, limits::DT)?;
    num(root.field("time_limit"), *time_limit, limits::TIME_LIMIT)?;
    let steps = (time_limit / dt).ceil();
    if steps > limits::MAX_STEPS as f64 {
        return fail(
            root.field("time_limit"),
            Violation::TooManySteps { steps, max: limits::MAX_STEPS },
        );
    }
    num(root.field("tolerance"), *tolerance, limits::TOLERANCE)?;
    start(root.field("start"), st)?;
    point(root.field("target"), *target)?;
    if let Some([x0, y0, x1, y1]) = *bounds {
        let b = root.field("bounds");
        for (i, v) in [x0, y0, x1, y1].into_iter().enumerate() {
            num(b.index(i), v, limits::COORD)?;
        }
        below(b.index(0), x0, "bounds[2]", x1)?;
        below(b.index(1), y0, "bounds[3]", y1)?;
    }
    let ob = root.field("obstacles");
    count(ob.clone(), obstacles.len(), limits::MAX_OBSTACLES)?;
    for (i, o) in obstacles.iter().enumerate() {
        obstacle(ob.index(i), o)?;
    }
    let mv = root.field("moving");
    count(mv.clone(), movers.len(), limits::MAX_MOVING)?;
    for (i, m) in movers.iter().enumerate() {
        moving(mv.index(i), m)?;
    }
    let vertices: usize = obstacles.iter().map(|o| o.vertices.len()).sum::<usize>()
        + movers.iter().map(|m| m.vertices.len()).sum::<usize>();
    if vertices > limits::MAX_TOTAL_VERTICES {
        // Blame the first polygon that takes the total past the limit.
        let sizes = obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| (ob.index(i), o.vertices.len()))
            .chain(movers.iter().enumerate().map(|(i, m)| (mv.index(i), m.vertices.len())));
        let mut seen = 0;
        let mut key = ob.clone();
        for (k, n) in sizes {
            seen += n;
            if seen > limits::MAX_TOTAL_VERTICES {
                key = k.field("vertices");
                break;
            }
        }
        return fail(key, Violation::TooMany { count: vertices, max: limits::MAX_TOTAL_VERTICES });
    }
    sonar(root.field("sonar"), so)?;
    robot(root.field("robot"), ro)?;
    navigator(root.field("navigator"), nav)?;
    uncertainty(root.field("uncertainty"), unc)?;
    let work = work(s, steps);
    if work > limits::MAX_WORK {
        return fail(
            root.field("time_limit"),
            Violation::TooMuchWork { work, max: limits::MAX_WORK },
        );
    }
    Ok(())
}

/// The worst-case work bound of [`limits::MAX_WORK`] for a scenario whose
/// numbers are in range.
pub(crate) fn work(s: &Scenario, steps: f64) -> f64 {
    let polys = s.obstacles.iter().map(|o| o.vertices.len()).sum::<usize>()
        + s.moving.iter().map(|m| m.vertices.len()).sum::<usize>();
    let edges = (polys + if s.bounds.is_some() { 16 } else { 0 }) as f64;
    let corners = if s.sonar.corner_echoes { edges } else { 0.0 };
    let waypoints = s.moving.iter().map(|m| m.waypoints.len()).sum::<usize>() as f64;
    let rays = s.sonar.rays_per_sonar as f64;
    let sonars = s.sonar.layout().len() as f64;
    steps * (sonars * (rays + corners) * edges + waypoints)
}
