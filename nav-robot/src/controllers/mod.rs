//! The wheel-speed controllers the navigator drives: FLC-RT (robot → target)
//! and FLC-RO (robot → obstacle), either generated at compile time from
//! `specs/*.fzl` by `fuzzy_macros::controller!` (the default) or
//! interpreted from `.fzl` files at run time (`--specs DIR`), so that an
//! edited rule table can be tried without recompiling. Both give the same
//! trajectory (tested).
//!
//! Both take `(distance in m, angle in rad)` with the angle measured
//! **clockwise** from the heading (positive = on the robot's right) and
//! return `(v_r, v_l)` in m/s; see the README's sign convention.

mod generated;
mod interp;

pub use generated::{FlcRo, FlcRt, RouteBlend, RouteTurn};

use std::path::{Path, PathBuf};

/// A controller mapping (distance, clockwise angle) to wheel speeds.
pub trait WheelController: Send {
    /// `(v_r, v_l)` in m/s for distance `d` (m) and angle `theta` (rad,
    /// clockwise from the heading).
    fn wheel_speeds(&self, d: f64, theta: f64) -> (f64, f64);
}

impl<F: Fn(f64, f64) -> (f64, f64) + Send> WheelController for F {
    fn wheel_speeds(&self, d: f64, theta: f64) -> (f64, f64) {
        self(d, theta)
    }
}

/// Why controllers could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum ControllerError {
    /// A spec failed to load (its diagnostics carry file:line:col).
    #[error("cannot load `{}`", path.display())]
    Load {
        /// The spec file.
        path: PathBuf,
        /// The loader's error (boxed: its diagnostics are large).
        #[source]
        source: Box<fuzzy_dsl::LoadError>,
    },
    /// A spec does not have the shape the navigator needs.
    #[error("`{}`: {message}", path.display())]
    Shape {
        /// The spec file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// The pair of controllers a navigator uses.
pub struct Controllers {
    /// FLC-RT: `(D_RT, θ_RT) → (v_r, v_l)`.
    pub rt: Box<dyn WheelController>,
    /// FLC-RO: `(D_RO, θ_RO) → (v_r, v_l)`.
    pub ro: Box<dyn WheelController>,
    /// Where they come from (`generated`, or the specs directory).
    pub source: String,
}

impl std::fmt::Debug for Controllers {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Controllers").field("source", &self.source).finish_non_exhaustive()
    }
}

/// The workspace's `specs/` directory (`flc_rt.fzl`, `flc_ro.fzl`,
/// `scenarios/`).
pub fn workspace_specs_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join("specs")
}

impl Controllers {
    /// The default controllers: generated at compile time from
    /// `specs/flc_rt.fzl` and `specs/flc_ro.fzl`.
    pub fn default_pair() -> Result<Controllers, ControllerError> {
        Ok(generated_pair())
    }

    /// Loads `flc_rt.fzl` and `flc_ro.fzl` from `dir` and interprets them.
    pub fn from_specs_dir(dir: &Path) -> Result<Controllers, ControllerError> {
        ControllerChoice::from_dir(dir).build()
    }
}

/// Where each controller comes from: a `.fzl` file interpreted at run time,
/// or (`None`) the one compiled in from `specs/`. Lets a user try one edited
/// rule table without recompiling (`--rt FILE`, `--ro FILE`, `--specs DIR`).
///
/// ```
/// use nav_robot::controllers::{ControllerChoice, workspace_specs_dir};
/// let mirrored = workspace_specs_dir().join("variants/flc_rt_mirrored.fzl");
/// let c = ControllerChoice { rt: Some(mirrored), ..Default::default() }.build().unwrap();
/// assert!(c.source.contains("flc_rt_mirrored.fzl") && c.source.contains("generated"));
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ControllerChoice {
    /// FLC-RT's spec file (`None`: compiled in).
    pub rt: Option<PathBuf>,
    /// FLC-RO's spec file (`None`: compiled in).
    pub ro: Option<PathBuf>,
    /// `fuzzy-route`'s blending spec (`route_blend.fzl`; `None`: compiled in).
    pub blend: Option<PathBuf>,
    /// `fuzzy-route`'s turning spec (`route_turn.fzl`; `None`: compiled in).
    pub turn: Option<PathBuf>,
}

impl ControllerChoice {
    /// `DIR/flc_rt.fzl` and `DIR/flc_ro.fzl`, and `DIR/route_blend.fzl`
    /// and `DIR/route_turn.fzl` if the directory has them.
    pub fn from_dir(dir: &Path) -> ControllerChoice {
        let (blend, turn) = (dir.join("route_blend.fzl"), dir.join("route_turn.fzl"));
        ControllerChoice {
            rt: Some(dir.join("flc_rt.fzl")),
            ro: Some(dir.join("flc_ro.fzl")),
            blend: blend.exists().then_some(blend),
            turn: turn.exists().then_some(turn),
        }
    }

    /// Loads and checks the chosen specs (typed errors with the
    /// diagnostics), once; [`LoadedChoice::controllers`] then makes
    /// controllers from them without parsing again.
    pub fn load(&self) -> Result<LoadedChoice, ControllerError> {
        let load = |p: &Option<PathBuf>| p.as_deref().map(interp::Loaded::load).transpose();
        let (rt, ro) = (load(&self.rt)?, load(&self.ro)?);
        let named = |p: &Option<PathBuf>, outputs| {
            p.as_deref().map(|p| interp::Loaded::load_named(p, outputs)).transpose()
        };
        let blend = named(&self.blend, ["avoid", "speed"])?;
        let turn = named(&self.turn, ["spin", "creep"])?;
        let name = |p: &Option<PathBuf>| {
            p.as_ref().map_or_else(|| "generated".to_string(), |p| p.display().to_string())
        };
        let source = match (&self.rt, &self.ro) {
            (None, None) => "generated".to_string(),
            (Some(a), Some(b)) if a.parent().is_some() && a.parent() == b.parent() => {
                a.parent().map(|d| d.display().to_string()).unwrap_or_default()
            }
            _ => format!("FLC-RT: {}, FLC-RO: {}", name(&self.rt), name(&self.ro)),
        };
        Ok(LoadedChoice { rt, ro, blend, turn, source })
    }

    /// [`ControllerChoice::load`], then one pair of controllers.
    pub fn build(&self) -> Result<Controllers, ControllerError> {
        Ok(self.load()?.controllers())
    }
}

/// The specs of a [`ControllerChoice`], loaded and checked; shareable
/// between threads (a sweep makes one pair of controllers per episode).
#[derive(Debug, Clone)]
pub struct LoadedChoice {
    rt: Option<interp::Loaded>,
    ro: Option<interp::Loaded>,
    blend: Option<interp::Loaded>,
    turn: Option<interp::Loaded>,
    source: String,
}

impl LoadedChoice {
    /// Both controllers interpreted from specs already in memory (the
    /// study's FOU-scaled specs); `source` says where they come from.
    pub fn from_specs(
        rt: fuzzy_dsl::Spec,
        ro: fuzzy_dsl::Spec,
        source: String,
    ) -> Result<LoadedChoice, ControllerError> {
        let name = |what: &str| PathBuf::from(format!("{source} ({what})"));
        Ok(LoadedChoice {
            rt: Some(interp::Loaded::from_spec(rt, &name("FLC-RT"))?),
            ro: Some(interp::Loaded::from_spec(ro, &name("FLC-RO"))?),
            blend: None,
            turn: None,
            source,
        })
    }

    /// Where the controllers come from (`generated`, a directory, or both files).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// A pair of controllers: the loaded specs, the compiled-in ones for the rest.
    pub fn controllers(&self) -> Controllers {
        let generated = generated_pair();
        let pick = |l: &Option<interp::Loaded>, g| match l {
            Some(l) => Box::new(l.controller()) as Box<dyn WheelController>,
            None => g,
        };
        Controllers {
            rt: pick(&self.rt, generated.rt),
            ro: pick(&self.ro, generated.ro),
            source: self.source.clone(),
        }
    }
}

impl LoadedChoice {
    /// `fuzzy-route`'s blending controller: `(d_front, closing) → (avoid,
    /// speed)`, from the loaded `route_blend.fzl` or compiled in.
    pub fn blend(&self) -> Box<dyn WheelController> {
        match &self.blend {
            Some(l) => Box::new(l.controller()),
            None => Box::new(|d: f64, c: f64| {
                let o = generated::RouteBlend::infer(d, c);
                (o.avoid, o.speed)
            }),
        }
    }

    /// `fuzzy-route`'s turning controller: `(heading_error, d_front) →
    /// (spin, creep)`, from the loaded `route_turn.fzl` or compiled in.
    pub fn turn(&self) -> Box<dyn WheelController> {
        match &self.turn {
            Some(l) => Box::new(l.controller()),
            None => Box::new(|e: f64, d: f64| {
                let o = generated::RouteTurn::infer(e, d);
                (o.spin, o.creep)
            }),
        }
    }
}

fn generated_pair() -> Controllers {
    Controllers {
        rt: Box::new(|d: f64, t: f64| {
            let o = generated::FlcRt::infer(d, t);
            (o.v_r, o.v_l)
        }),
        ro: Box::new(|d: f64, t: f64| {
            let o = generated::FlcRo::infer(d, t);
            (o.v_r, o.v_l)
        }),
        source: "generated".to_string(),
    }
}
