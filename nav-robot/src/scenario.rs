//! Scenario files (TOML): the robot's start pose, the target, obstacles,
//! moving obstacles, sonar noise, seed, time limit and step. The schema is
//! documented in the README; unknown keys are errors, and every number is
//! checked against its documented range ([`limits`]) with its `file:line:col`.

pub mod limits;
pub(crate) mod locate;
mod polygon;
pub mod validate;

use crate::geometry::{Polygon, Vec2};
use crate::navigator::NavigatorConfig;
use crate::robot::{Pose, RobotParams};
use crate::sonar::SonarConfig;
use crate::uncertainty::UncertaintyConfig;
use crate::world::{MovingObstacle, Obstacle, PathMode, World};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
pub use validate::{Key, KeyPath, Violation};

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read `{}`: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The file is larger than [`limits::MAX_FILE_BYTES`].
    #[error("`{}` has {bytes} bytes; scenario files are limited to {max}", path.display())]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size.
        bytes: u64,
        /// The limit.
        max: u64,
    },
    /// The TOML is malformed or does not match the schema.
    #[error("{}:{line}:{col}: {}", path.display(), source.message())]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// toml's error (boxed: it is large, and errors travel by value).
        #[source]
        source: Box<toml::de::Error>,
    },
    /// A value is out of range, a polygon is not simple, or the scenario
    /// asks for too much work.
    #[error("{}:{line}:{col}: `{key}` {violation}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// 1-based line of the offending value (or of the table it
        /// belongs to, when it is a default).
        line: usize,
        /// 1-based column.
        col: usize,
        /// The key.
        key: KeyPath,
        /// What is wrong.
        #[source]
        violation: Violation,
    },
}

impl ScenarioError {
    /// `(line, col)` of a located error (parse or validation).
    pub fn location(&self) -> Option<(usize, usize)> {
        match self {
            ScenarioError::Parse { line, col, .. } | ScenarioError::Invalid { line, col, .. } => {
                Some((*line, *col))
            }
            ScenarioError::Io { .. } | ScenarioError::TooLarge { .. } => None,
        }
    }
}

/// The start pose as written: position in metres, heading in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Start {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, degrees counter-clockwise from +x (default 0).
    #[serde(default)]
    pub heading_deg: f64,
}

/// A static obstacle: a simple polygon, convex or not.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// Optional label.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Vertices in order, metres.
    pub vertices: Vec<Vec2>,
}

/// A moving obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MovingSpec {
    /// Optional label.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Shape vertices relative to its reference point, metres.
    pub vertices: Vec<Vec2>,
    /// Waypoints of the reference point, metres.
    pub waypoints: Vec<Vec2>,
    /// Speed along the path, m/s.
    pub speed: f64,
    /// `"ping-pong"` (default) or `"loop"`.
    #[serde(default)]
    pub mode: PathMode,
    /// Start offset along the path, seconds (default 0: at the first
    /// waypoint at t = 0).
    #[serde(default)]
    pub phase: f64,
}

/// A scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Name (default: the file stem).
    #[serde(default)]
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Control period T, seconds (default 0.3, the paper's).
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Episode time limit, seconds.
    pub time_limit: f64,
    /// Seed of the sonar noise RNG.
    #[serde(default)]
    pub seed: u64,
    /// Arrival tolerance on D_RT, metres.
    pub tolerance: f64,
    /// Start pose.
    pub start: Start,
    /// Target position, metres.
    pub target: Vec2,
    /// Optional bounds `[x_min, y_min, x_max, y_max]` (walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<[f64; 4]>,
    /// Static obstacles.
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// Moving obstacles.
    #[serde(default)]
    pub moving: Vec<MovingSpec>,
    /// Sonar model.
    #[serde(default)]
    pub sonar: SonarConfig,
    /// Robot parameters.
    #[serde(default)]
    pub robot: RobotParams,
    /// Navigator settings.
    #[serde(default)]
    pub navigator: NavigatorConfig,
    /// Actuator, calibration, odometry and latency disturbances (none by
    /// default).
    #[serde(default)]
    pub uncertainty: UncertaintyConfig,
}

fn default_dt() -> f64 {
    0.3
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
        let path = path.as_ref();
        let io = |source| ScenarioError::Io { path: path.to_path_buf(), source };
        let bytes = std::fs::metadata(path).map_err(io)?.len();
        if bytes > limits::MAX_FILE_BYTES {
            return Err(ScenarioError::TooLarge {
                path: path.to_path_buf(),
                bytes,
                max: limits::MAX_FILE_BYTES,
            });
        }
        let src = std::fs::read_to_string(path).map_err(io)?;
        let mut s = Scenario::from_str_at(&src, path)?;
        if s.name.is_empty() {
            s.name = path
                .file_stem()
                .map_or_else(|| "scenario".to_string(), |n| n.to_string_lossy().into_owned());
        }
        Ok(s)
    }

    /// Parses and validates scenario text; `path` is used in errors.
    ///
    /// ```
    /// use nav_robot::scenario::{Scenario, ScenarioError};
    /// let bad = "time_limit = 10\ntolerance = 0.1\nstart = { x = 0, y = 0 }\ntarget = [1, 1]\nspeed = 3\n";
    /// match Scenario::from_str_at(bad, "x.toml".as_ref()) {
    ///     Err(ScenarioError::Parse { line, .. }) => assert_eq!(line, 5),
    ///     other => panic!("{other:?}"),
    /// }
    /// ```
    pub fn from_str_at(src: &str, path: &Path) -> Result<Scenario, ScenarioError> {
        let s: Scenario = toml::from_str(src).map_err(|source| {
            let (line, col) = locate::line_col(src, source.span().map_or(0, |sp| sp.start));
            ScenarioError::Parse { path: path.to_path_buf(), line, col, source: Box::new(source) }
        })?;
        s.validate().map_err(|e| {
            let (line, col) = locate::line_col(src, locate::offset(src, &e.key));
            ScenarioError::Invalid {
                path: path.to_path_buf(),
                line,
                col,
                key: e.key,
                violation: e.violation,
            }
        })?;
        Ok(s)
    }

    /// Checks every number against [`limits`], the polygons, the work the
    /// episode may ask for, and that the robot starts clear of obstacles.
    /// [`Scenario::from_str_at`] calls it; call it again after changing a
    /// loaded scenario.
    pub fn validate(&self) -> Result<(), validate::Invalid> {
        validate::check(self)?;
        if self.world().footprint_collides(&self.robot, self.start_pose()) {
            return Err(validate::Invalid {
                key: KeyPath(vec![Key::Field("start")]),
                violation: Violation::StartCollides,
            });
        }
        for (k, o) in self.obstacles.iter().enumerate() {
            let depth = buried_depth(&o.vertices, self.target);
            if depth >= self.tolerance {
                return Err(validate::Invalid {
                    key: KeyPath(vec![Key::Field("target")]),
                    violation: Violation::TargetBuried {
                        obstacle: k,
                        depth,
                        tolerance: self.tolerance,
                    },
                });
            }
        }
        Ok(())
    }

    /// The start pose in radians.
    pub fn start_pose(&self) -> Pose {
        Pose { x: self.start.x, y: self.start.y, theta: self.start.heading_deg.to_radians() }
    }

    /// Builds the world.
    pub fn world(&self) -> World {
        let statics =
            self.obstacles.iter().filter_map(|o| Polygon::new(o.vertices.clone())).collect();
        let movers = self
            .moving
            .iter()
            .filter_map(|m| {
                Polygon::new(m.vertices.clone()).map(|p| MovingObstacle {
                    shape: Obstacle::new(p),
                    waypoints: m.waypoints.clone(),
                    speed: m.speed,
                    mode: m.mode,
                    phase: m.phase,
                })
            })
            .collect();
        World::new(statics, movers, self.bounds)
    }
}

/// The paper's three scenarios in the workspace: `specs/scenarios/paper-1.toml`,
/// `paper-2.toml`, `paper-2b.toml`.
pub fn paper_scenarios() -> Vec<PathBuf> {
    let dir = crate::controllers::workspace_specs_dir().join("scenarios");
    ["paper-1.toml", "paper-2.toml", "paper-2b.toml"].iter().map(|f| dir.join(f)).collect()
}

/// How deep `p` lies inside the polygon `vertices`: its distance to the
/// boundary when inside ([`Polygon::contains`], even-odd), else 0 (also for
/// fewer than three vertices).
///
/// ```
/// use nav_robot::scenario::buried_depth;
/// let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// assert_eq!(buried_depth(&square, [1.0, 0.5]), 0.5); // nearest edge y = 0
/// assert_eq!(buried_depth(&square, [3.0, 1.0]), 0.0); // outside
/// ```
pub fn buried_depth(vertices: &[Vec2], p: Vec2) -> f64 {
    match Polygon::new(vertices.to_vec()) {
        Some(poly) if poly.contains(p) => poly.boundary_distance(p),
        _ => 0.0,
    }
}
