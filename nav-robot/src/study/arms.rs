//! The study's arms: one pair of FLC-RT/FLC-RO controllers per FOU scale,
//! from a pair of specs scaled in memory, each driven by the `fuzzy-it2`
//! navigator or by `fuzzy-route` ([`Driver`]).

use crate::controllers::{ControllerError, LoadedChoice};
use crate::navigator::Navigator;
use crate::navigator::fuzzy::FuzzyNavigator;
use crate::navigator::route::{RouteConfig, RouteNavigator};
use crate::scenario::Scenario;
use fuzzy_dsl::Spec;
use fuzzy_dsl::transform::fou::{FouError, scale_spec};
use std::path::{Path, PathBuf};

/// Why the arms could not be built.
#[derive(Debug, thiserror::Error)]
pub enum ArmsError {
    /// A spec failed to load.
    #[error("cannot load `{}`", path.display())]
    Load {
        /// The spec.
        path: PathBuf,
        /// The loader's error.
        #[source]
        source: fuzzy_dsl::LoadError,
    },
    /// A spec's FOU cannot be scaled.
    #[error("`{}`: FOU scale {scale}", path.display())]
    Fou {
        /// The spec.
        path: PathBuf,
        /// The scale.
        scale: f64,
        /// The transform's error.
        #[source]
        source: FouError,
    },
    /// A scaled spec does not fit the navigator.
    #[error(transparent)]
    Controllers(#[from] ControllerError),
}

/// A pair of specs: FLC-RT and FLC-RO.
#[derive(Debug, Clone)]
pub struct SpecPair {
    /// FLC-RT.
    pub rt: Spec,
    /// FLC-RO.
    pub ro: Spec,
    /// Where they come from (a directory).
    pub dir: PathBuf,
}

impl SpecPair {
    /// `DIR/flc_rt.fzl` and `DIR/flc_ro.fzl`.
    pub fn load(dir: &Path) -> Result<SpecPair, ArmsError> {
        let load = |f: &str| {
            let path = dir.join(f);
            Spec::from_file(&path).map_err(|source| ArmsError::Load { path, source })
        };
        Ok(SpecPair { rt: load("flc_rt.fzl")?, ro: load("flc_ro.fzl")?, dir: dir.to_path_buf() })
    }

    /// Both specs with their FOU scaled by `scale`.
    pub fn scaled(&self, scale: f64) -> Result<SpecPair, ArmsError> {
        let fou = |spec: &Spec, f: &str| {
            scale_spec(spec, scale).map_err(|source| ArmsError::Fou {
                path: self.dir.join(f),
                scale,
                source,
            })
        };
        Ok(SpecPair {
            rt: fou(&self.rt, "flc_rt.fzl")?,
            ro: fou(&self.ro, "flc_ro.fzl")?,
            dir: self.dir.clone(),
        })
    }
}

/// The navigator that drives an arm's FLC-RT and FLC-RO (`study
/// --navigator`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Driver {
    /// The paper's Fig. 4 switching with its wall follower (`fuzzy-it2`).
    #[default]
    #[value(name = "fuzzy-it2")]
    FuzzyIt2,
    /// The route navigator (`fuzzy-route`) with its default settings; its
    /// blending spec (`specs/route_blend.fzl`, compiled in) is the same in
    /// every arm: only FLC-RT and FLC-RO change.
    #[value(name = "fuzzy-route")]
    FuzzyRoute,
}

impl Driver {
    /// Its registry name.
    pub fn name(self) -> &'static str {
        match self {
            Driver::FuzzyIt2 => "fuzzy-it2",
            Driver::FuzzyRoute => "fuzzy-route",
        }
    }
}

/// One arm: a FOU scale and its loaded controllers.
#[derive(Debug, Clone)]
pub struct Arm {
    /// The FOU scale (0: type-1).
    pub scale: f64,
    loaded: LoadedChoice,
    driver: Driver,
}

impl Arm {
    /// The arm of `pair` at `scale`.
    pub fn new(pair: &SpecPair, scale: f64) -> Result<Arm, ArmsError> {
        let s = pair.scaled(scale)?;
        let source = format!("{} at FOU scale {scale}", pair.dir.display());
        Ok(Arm {
            scale,
            loaded: LoadedChoice::from_specs(s.rt, s.ro, source)?,
            driver: Driver::default(),
        })
    }

    /// The arm whose controllers are exactly `pair` (its own FOU), labelled
    /// with `scale` (the tuned type-1 specs as the study's scale-0 arm).
    pub fn exact(pair: &SpecPair, scale: f64) -> Result<Arm, ArmsError> {
        let source = pair.dir.display().to_string();
        Ok(Arm {
            scale,
            loaded: LoadedChoice::from_specs(pair.rt.clone(), pair.ro.clone(), source)?,
            driver: Driver::default(),
        })
    }

    /// The same arm driven by `driver`.
    pub fn driven_by(self, driver: Driver) -> Arm {
        Arm { driver, ..self }
    }

    /// A fresh navigator of the arm's [`Driver`] with its controllers.
    pub fn navigator(&self, scenario: &Scenario) -> Box<dyn Navigator> {
        match self.driver {
            Driver::FuzzyIt2 => Box::new(FuzzyNavigator::new(
                scenario.navigator,
                self.loaded.controllers(),
                &scenario.sonar.layout(),
            )),
            Driver::FuzzyRoute => Box::new(RouteNavigator::new(
                RouteConfig::default(),
                &self.loaded,
                scenario.sonar.max_range,
                scenario.sonar.cone_deg,
            )),
        }
    }

    /// Where the controllers come from.
    pub fn source(&self) -> &str {
        self.loaded.source()
    }
}

/// The arms at `scales` from `it2`; with `type1`, the scale-0 arm is those
/// specs as they are (the equally tuned type-1 twins) instead of `it2` at
/// scale 0.
pub fn arms(
    it2: &SpecPair,
    type1: Option<&SpecPair>,
    scales: &[f64],
) -> Result<Vec<Arm>, ArmsError> {
    scales
        .iter()
        .map(|&s| match type1 {
            Some(t1) if s == 0.0 => Arm::exact(t1, 0.0),
            _ => Arm::new(it2, s),
        })
        .collect()
}
