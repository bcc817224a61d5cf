//! The navigators by name: one [`NavigatorEntry`] per navigator, one line
//! each in [`NAVIGATORS`]. `--navigator NAME` and `bench --navigators` look
//! names up here.

use super::NavigatorFactory;
use super::route::RouteConfig;
use crate::controllers::{ControllerChoice, ControllerError};
use std::path::{Path, PathBuf};

/// The navigators, in the order reports list them.
#[rustfmt::skip]
pub const NAVIGATORS: &[NavigatorEntry] = &[
    super::fuzzy::IT2,
    super::fuzzy::TYPE1,
    super::route::ROUTE,
    super::apf::APF,
    super::dwa::DWA,
    super::bug2::BUG2,
    super::vfh::VFH,
];

/// Options shared by every navigator's set-up.
#[derive(Debug, Clone, Default)]
pub struct NavigatorOptions {
    /// FLC-RT / FLC-RO overrides (`--specs`, `--rt`, `--ro`) for the fuzzy
    /// navigators that use the paper's controllers.
    pub controllers: ControllerChoice,
    /// `fuzzy-route`'s settings (`--route-config FILE`; default
    /// [`RouteConfig::default`]).
    pub route: RouteConfig,
}

impl NavigatorOptions {
    /// Reads `fuzzy-route`'s settings from a TOML file of [`RouteConfig`]
    /// fields (missing fields keep their defaults; unknown ones are errors).
    ///
    /// ```
    /// let dir = std::env::temp_dir().join("nav-route-config-doc");
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let f = dir.join("route.toml");
    /// std::fs::write(&f, "lookahead = 0.7\n").unwrap();
    /// let c = nav_robot::navigator::NavigatorOptions::read_route(&f).unwrap();
    /// assert_eq!(c.lookahead, 0.7);
    /// std::fs::write(&f, "lookahed = 0.7\n").unwrap();
    /// let e = nav_robot::navigator::NavigatorOptions::read_route(&f).unwrap_err();
    /// assert!(format!("{:?}", e).contains("lookahed"));
    /// ```
    pub fn read_route(path: &Path) -> Result<RouteConfig, NavigatorError> {
        let text = std::fs::read_to_string(path)
            .map_err(|source| NavigatorError::RouteConfigIo { path: path.to_path_buf(), source })?;
        let config: RouteConfig = toml::from_str(&text)
            .map_err(|source| NavigatorError::RouteConfig { path: path.to_path_buf(), source })?;
        config.check().map_err(|source| {
            let key = crate::scenario::KeyPath(vec![crate::scenario::Key::Field(source.name())]);
            let at = crate::scenario::locate::offset(&text, &key);
            let (line, col) = crate::scenario::locate::line_col(&text, at);
            NavigatorError::RouteConfigValue { path: path.to_path_buf(), line, col, source }
        })?;
        Ok(config)
    }
}

/// A navigator in the registry.
#[derive(Debug, Clone, Copy)]
pub struct NavigatorEntry {
    /// Its name on the command line (`fuzzy-it2`, `dwa`, …).
    pub name: &'static str,
    /// One line: what it is and the paper it follows.
    pub summary: &'static str,
    /// Loads and checks what it needs (specs, settings) once.
    pub prepare: fn(&NavigatorOptions) -> Result<Box<dyn NavigatorFactory>, NavigatorError>,
}

/// Why a navigator could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum NavigatorError {
    /// No navigator of that name.
    #[error("unknown navigator `{name}` (navigators: {choices})")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The registered names, comma-separated.
        choices: String,
    },
    /// The route settings file could not be read.
    #[error("cannot read route settings {}", path.display())]
    RouteConfigIo {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The route settings file is not valid TOML of [`RouteConfig`] fields.
    #[error("route settings {}", path.display())]
    RouteConfig {
        /// The file.
        path: PathBuf,
        /// The parse error (with its line and column).
        #[source]
        source: toml::de::Error,
    },
    /// A route setting is out of range.
    #[error("route settings {}:{line}:{col}", path.display())]
    RouteConfigValue {
        /// The file.
        path: PathBuf,
        /// 1-based line of the setting's value (of the file's start when
        /// the setting is not written: then its default is out of range).
        line: usize,
        /// 1-based column of the value.
        col: usize,
        /// Which setting, its value and its range.
        source: crate::navigator::route::SettingOutOfRange,
    },
    /// Its controllers failed to load.
    #[error("navigator `{navigator}`")]
    Controllers {
        /// The navigator.
        navigator: &'static str,
        /// The controllers' error.
        #[source]
        source: ControllerError,
    },
}

/// The registered names, comma-separated.
pub fn names() -> String {
    NAVIGATORS.iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
}

/// The navigator called `name`.
///
/// ```
/// use nav_robot::navigator::find;
/// assert_eq!(find("fuzzy-it2").unwrap().name, "fuzzy-it2");
/// let e = find("fuzzy").unwrap_err().to_string();
/// assert!(e.contains("fuzzy-it2"), "{e}"); // lists the choices
/// ```
pub fn find(name: &str) -> Result<&'static NavigatorEntry, NavigatorError> {
    NAVIGATORS
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| NavigatorError::Unknown { name: name.to_string(), choices: names() })
}

/// clap value parser for navigator names.
pub fn parse_navigator(name: &str) -> Result<&'static NavigatorEntry, String> {
    find(name).map_err(|e| e.to_string())
}
