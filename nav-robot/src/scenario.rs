//! Scenario files (TOML): the robot's start pose, the target, obstacles,
//! moving obstacles, sonar noise, seed, time limit and step. The schema is
//! documented in the README; unknown keys are errors.

use crate::geometry::{Polygon, Vec2};
use crate::navigator::NavigatorConfig;
use crate::robot::{Pose, RobotParams};
use crate::sonar::SonarConfig;
use crate::world::{MovingObstacle, Obstacle, PathMode, World};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read `{}`: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The TOML is malformed or does not match the schema.
    #[error("{}:{line}:{col}: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line (0 if unknown).
        line: usize,
        /// 1-based column (0 if unknown).
        col: usize,
        /// toml's message.
        message: String,
    },
    /// The values are inconsistent (bad polygon, non-positive step, …).
    #[error("{}: {message}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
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
}

fn default_dt() -> f64 {
    0.3
}

/// 1-based line and column of byte offset `pos` in `src`.
fn line_col(src: &str, pos: usize) -> (usize, usize) {
    let before = &src[..pos.min(src.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
        let path = path.as_ref();
        let src = std::fs::read_to_string(path)
            .map_err(|source| ScenarioError::Io { path: path.to_path_buf(), source })?;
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
        let s: Scenario = toml::from_str(src).map_err(|e| {
            let (line, col) = e.span().map_or((0, 0), |sp| line_col(src, sp.start));
            ScenarioError::Parse {
                path: path.to_path_buf(),
                line,
                col,
                message: e.message().to_string(),
            }
        })?;
        s.validate()
            .map_err(|message| ScenarioError::Invalid { path: path.to_path_buf(), message })?;
        Ok(s)
    }

    fn validate(&self) -> Result<(), String> {
        let pos = |v: f64, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("`{what}` must be positive, got {v}"))
            }
        };
        pos(self.dt, "dt")?;
        pos(self.time_limit, "time_limit")?;
        pos(self.tolerance, "tolerance")?;
        pos(self.robot.wheel_separation, "robot.wheel_separation")?;
        pos(self.sonar.max_range, "sonar.max_range")?;
        if !(self.sonar.min_range >= 0.0 && self.sonar.min_range < self.sonar.max_range) {
            return Err("`sonar.min_range` must be in [0, max_range)".to_string());
        }
        if !(0.0..=1.0).contains(&self.sonar.dropout) {
            return Err("`sonar.dropout` must be a probability".to_string());
        }
        if self.navigator.switch_off < self.navigator.switch_on {
            return Err("`navigator.switch_off` must be ≥ `switch_on` (hysteresis)".to_string());
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            Polygon::new(o.vertices.clone())
                .ok_or_else(|| format!("obstacle {} needs ≥ 3 finite vertices", i + 1))?;
        }
        for (i, m) in self.moving.iter().enumerate() {
            Polygon::new(m.vertices.clone())
                .ok_or_else(|| format!("moving obstacle {} needs ≥ 3 finite vertices", i + 1))?;
            if m.waypoints.is_empty() || !(m.speed >= 0.0) {
                return Err(format!("moving obstacle {} needs waypoints and a speed ≥ 0", i + 1));
            }
        }
        if self.world().footprint_collides(&self.robot, self.start_pose()) {
            return Err("the start pose collides with an obstacle".to_string());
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
