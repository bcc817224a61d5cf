//! The factory every navigator built from one settings value and the
//! scenario shares: the conventional baselines implement [`Configured`]
//! and get their [`NavigatorFactory`] as [`ConfigFactory`], so that a new
//! baseline is its own file (the navigator, its settings, one
//! `impl Configured`) and a registry line.

use super::{Navigator, NavigatorFactory};
use crate::scenario::Scenario;
use std::marker::PhantomData;

/// A navigator made from one settings value and the scenario it drives in.
pub trait Configured: Navigator + 'static {
    /// Its settings.
    type Config: Copy + std::fmt::Debug + Send + Sync + 'static;
    /// Its name in reports (`describe`).
    const NAME: &'static str;
    /// A fresh navigator with `config` for `scenario`.
    fn configured(config: Self::Config, scenario: &Scenario) -> Self
    where
        Self: Sized;
}

/// Builds `N`s with one settings value.
///
/// ```
/// use nav_robot::navigator::NavigatorFactory;
/// use nav_robot::navigator::bug2::{Bug2, Bug2Config};
/// use nav_robot::navigator::configured::ConfigFactory;
/// let f = ConfigFactory::<Bug2>::new(Bug2Config::default());
/// assert!(f.describe().starts_with("bug2 Bug2Config"));
/// ```
pub struct ConfigFactory<N: Configured> {
    /// The settings every navigator it builds gets.
    pub config: N::Config,
    navigator: PhantomData<fn() -> N>,
}

impl<N: Configured> ConfigFactory<N> {
    /// A factory of `N`s with `config`.
    pub fn new(config: N::Config) -> Self {
        ConfigFactory { config, navigator: PhantomData }
    }
}

impl<N: Configured> std::fmt::Debug for ConfigFactory<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ConfigFactory")
            .field("navigator", &N::NAME)
            .field("config", &self.config)
            .finish()
    }
}

impl<N: Configured> Clone for ConfigFactory<N> {
    fn clone(&self) -> Self {
        ConfigFactory::new(self.config)
    }
}

impl<N: Configured> NavigatorFactory for ConfigFactory<N> {
    fn build(&self, scenario: &Scenario) -> Box<dyn Navigator> {
        Box::new(N::configured(self.config, scenario))
    }

    fn describe(&self) -> String {
        format!("{} {:?}", N::NAME, self.config)
    }
}
