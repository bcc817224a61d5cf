//! Settings (`and = min;`, `resolution = 101;`, …): names, values, repeats.
//!
//! The one parser of settings: the validator applies a spec's settings with
//! it, and `controller!(…, key = value)` its overrides ([`apply`]), so both
//! accept the same names and values and fail with the same [`SettingError`].

use std::collections::HashMap;

use super::{Ctx, names, num};
use crate::core::{Defuzzifier, SNorm, TNorm, TrAlgorithm};
use crate::model::{Coverage, Precision, Sampling, Settings, TypeReduction};
use crate::syntax::ast::{Item, SettingValue, Span};

/// Largest accepted `resolution`.
pub const MAX_RESOLUTION: f64 = 1_000_000.0;

/// A setting of a controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SettingKey {
    /// `and = min | product`.
    And,
    /// `type_reduction = centre_of_sets | centroid`.
    TypeReduction,
    /// `algorithm = km | ekm | eiasc | exhaustive | wu_mendel | nie_tan`.
    Algorithm,
    /// `resolution = N`.
    Resolution,
    /// `or = max | probabilistic | bounded`.
    Or,
    /// `coverage = error | warn | allow`.
    Coverage,
    /// `sampling = endpoints | midpoint`.
    Sampling,
    /// `defuzzifier = centroid | bisector | mean_of_maximum | …`.
    Defuzzifier,
    /// `activation_threshold = t` with `0 ≤ t ≤ 1`.
    ActivationThreshold,
    /// `precision = f64 | f32`.
    Precision,
}

impl SettingKey {
    /// Every setting, in documentation order.
    pub const ALL: [SettingKey; 10] = [
        SettingKey::And,
        SettingKey::Or,
        SettingKey::TypeReduction,
        SettingKey::Algorithm,
        SettingKey::Resolution,
        SettingKey::Sampling,
        SettingKey::Defuzzifier,
        SettingKey::Coverage,
        SettingKey::ActivationThreshold,
        SettingKey::Precision,
    ];

    /// The name written in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            SettingKey::And => "and",
            SettingKey::TypeReduction => "type_reduction",
            SettingKey::Algorithm => "algorithm",
            SettingKey::Resolution => "resolution",
            SettingKey::Or => "or",
            SettingKey::Coverage => "coverage",
            SettingKey::Sampling => "sampling",
            SettingKey::Defuzzifier => "defuzzifier",
            SettingKey::ActivationThreshold => "activation_threshold",
            SettingKey::Precision => "precision",
        }
    }

    /// The setting called `name`.
    pub fn parse(name: &str) -> Result<SettingKey, SettingError> {
        SettingKey::ALL
            .into_iter()
            .find(|k| k.keyword() == name)
            .ok_or_else(|| SettingError::UnknownSetting { name: name.to_string() })
    }

    /// Sets this setting of `settings` to `value`.
    pub fn apply(self, settings: &mut Settings, value: Value<'_>) -> Result<(), SettingError> {
        match self {
            SettingKey::And => {
                settings.t_norm = keyword(self, value, &TNorm::ALL.map(|v| (v.keyword(), v)))?;
            }
            SettingKey::TypeReduction => {
                let table = TypeReduction::ALL.map(|v| (v.keyword(), v));
                settings.type_reduction = keyword(self, value, &table)?;
            }
            SettingKey::Algorithm => {
                let table = TrAlgorithm::ALL.map(|v| (v.keyword(), v));
                settings.algorithm = keyword(self, value, &table)?;
            }
            SettingKey::Resolution => settings.resolution = resolution(value)?,
            SettingKey::Or => {
                settings.s_norm = keyword(self, value, &SNorm::ALL.map(|v| (v.keyword(), v)))?;
            }
            SettingKey::Coverage => {
                settings.coverage = keyword(self, value, &Coverage::ALL.map(|v| (v.keyword(), v)))?;
            }
            SettingKey::Sampling => {
                settings.sampling = keyword(self, value, &Sampling::ALL.map(|v| (v.keyword(), v)))?;
            }
            SettingKey::Defuzzifier => {
                let table = Defuzzifier::ALL.map(|v| (v.keyword(), v));
                settings.defuzzifier = keyword(self, value, &table)?;
            }
            SettingKey::ActivationThreshold => settings.activation_threshold = threshold(value)?,
            SettingKey::Precision => {
                let table = Precision::ALL.map(|v| (v.keyword(), v));
                settings.precision = keyword(self, value, &table)?;
            }
        }
        Ok(())
    }

    /// The accepted values, as shown in messages.
    fn values(self) -> Vec<&'static str> {
        match self {
            SettingKey::And => TNorm::ALL.map(TNorm::keyword).to_vec(),
            SettingKey::TypeReduction => TypeReduction::ALL.map(TypeReduction::keyword).to_vec(),
            SettingKey::Algorithm => TrAlgorithm::ALL.map(TrAlgorithm::keyword).to_vec(),
            SettingKey::Resolution => Vec::new(),
            SettingKey::Or => SNorm::ALL.map(SNorm::keyword).to_vec(),
            SettingKey::Coverage => Coverage::ALL.map(Coverage::keyword).to_vec(),
            SettingKey::Sampling => Sampling::ALL.map(Sampling::keyword).to_vec(),
            SettingKey::Defuzzifier => Defuzzifier::ALL.map(Defuzzifier::keyword).to_vec(),
            SettingKey::ActivationThreshold => Vec::new(),
            SettingKey::Precision => Precision::ALL.map(Precision::keyword).to_vec(),
        }
    }

    /// What the value is, in messages ("unknown t-norm `x`").
    const fn what(self) -> &'static str {
        match self {
            SettingKey::And => "t-norm",
            SettingKey::TypeReduction => "type reduction",
            SettingKey::Algorithm => "type-reduction algorithm",
            SettingKey::Resolution => "resolution",
            SettingKey::Or => "s-norm",
            SettingKey::Coverage => "coverage level",
            SettingKey::Sampling => "sampling",
            SettingKey::Defuzzifier => "defuzzifier",
            SettingKey::ActivationThreshold => "activation threshold",
            SettingKey::Precision => "precision",
        }
    }
}

/// The right-hand side of a setting: a name or a number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value<'a> {
    /// A keyword (`min`, `km`, …).
    Name(&'a str),
    /// A number.
    Number(f64),
}

/// Why a setting was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingError {
    /// No setting has this name (the error is on the name).
    #[error("unknown setting `{name}`")]
    UnknownSetting {
        /// The name written.
        name: String,
    },
    /// The value is not one of the setting's keywords.
    #[error("unknown {} `{value}`", key.what())]
    UnknownValue {
        /// The setting.
        key: SettingKey,
        /// The value written.
        value: String,
    },
    /// A keyword setting was given a number.
    #[error("`{}` expects a name, found a number", key.keyword())]
    ExpectedName {
        /// The setting.
        key: SettingKey,
    },
    /// `activation_threshold` is not a number in `[0, 1]`.
    #[error("activation_threshold must be a number from 0 to 1, found {shown}")]
    Threshold {
        /// The value as written (a number, or a name in backquotes).
        shown: String,
    },
    /// `resolution` is not an integer in `[2, MAX_RESOLUTION]`.
    #[error("resolution must be an integer from 2 to {}, found {shown}", num(MAX_RESOLUTION))]
    Resolution {
        /// The value as written (a number, or a name in backquotes).
        shown: String,
    },
}

impl SettingError {
    /// Whether the error is about the setting's name (else its value): where
    /// a diagnostic points.
    pub fn is_about_name(&self) -> bool {
        match self {
            SettingError::UnknownSetting { .. } => true,
            SettingError::UnknownValue { .. }
            | SettingError::ExpectedName { .. }
            | SettingError::Threshold { .. }
            | SettingError::Resolution { .. } => false,
        }
    }

    /// The help line: a did-you-mean or the accepted values.
    pub fn help(&self) -> String {
        match self {
            SettingError::UnknownSetting { name } => {
                names::help(name, &SettingKey::ALL.map(SettingKey::keyword), "settings")
            }
            SettingError::UnknownValue { key, value } => {
                names::help(value, &key.values(), "one of")
            }
            SettingError::ExpectedName { key } => format!("one of: {}", key.values().join(", ")),
            SettingError::Threshold { .. } => {
                "rules whose upper firing is below it do not fire, e.g. \
                 `activation_threshold = 1e-6;` (FuzzyLite's `General` activation)"
                    .to_string()
            }
            SettingError::Resolution { .. } => {
                "the number of sample points of each output universe, e.g. `resolution = 101;`"
                    .to_string()
            }
        }
    }
}

/// Applies `key = value` to `settings`, as a spec's setting or a
/// `controller!` override.
///
/// ```
/// use fuzzy_dsl::model::{Settings, TypeReduction};
/// use fuzzy_dsl::validate::settings::{apply, SettingError, Value};
/// let mut s = Settings::default();
/// apply(&mut s, "type_reduction", Value::Name("centroid")).unwrap();
/// apply(&mut s, "resolution", Value::Number(1001.0)).unwrap();
/// assert_eq!((s.type_reduction, s.resolution), (TypeReduction::Centroid, 1001));
/// let e = apply(&mut s, "colour", Value::Name("red")).unwrap_err();
/// assert!(matches!(e, SettingError::UnknownSetting { .. }) && e.is_about_name());
/// assert!(apply(&mut s, "resolution", Value::Number(1e7)).is_err());
/// ```
pub fn apply(settings: &mut Settings, key: &str, value: Value<'_>) -> Result<(), SettingError> {
    SettingKey::parse(key)?.apply(settings, value)
}

/// [`apply`] with the value as text: a number if it parses as one, else a
/// name (the form of `controller!` overrides and of test tables).
pub fn apply_text(settings: &mut Settings, key: &str, value: &str) -> Result<(), SettingError> {
    let value = match value.parse::<f64>() {
        Ok(x) => Value::Number(x),
        Err(_) => Value::Name(value),
    };
    apply(settings, key, value)
}

/// The settings of a controller (defaults for those not given).
pub(crate) fn resolve(ctx: &mut Ctx<'_>, items: &[Item]) -> Settings {
    let mut s = Settings::default();
    let mut seen: HashMap<SettingKey, Span> = HashMap::new();
    for item in items {
        let Item::Setting(setting) = item else {
            continue;
        };
        let (value, value_span) = match &setting.value {
            SettingValue::Ident(v) => (Value::Name(&v.name), v.span),
            SettingValue::Number(n) => (Value::Number(n.value), n.span),
        };
        let result = SettingKey::parse(&setting.name.name).and_then(|key| {
            if let Some(first) = seen.get(&key) {
                let at = ctx.at(*first);
                let name = key.keyword();
                ctx.error(format!("setting `{name}` is already set at {at}"), setting.name.span);
                return Ok(());
            }
            seen.insert(key, setting.name.span);
            key.apply(&mut s, value)
        });
        if let Err(e) = result {
            let span = if e.is_about_name() { setting.name.span } else { value_span };
            ctx.error_help(e.to_string(), span, e.help());
        }
    }
    s
}

fn keyword<T: Copy>(
    key: SettingKey,
    value: Value<'_>,
    table: &[(&str, T)],
) -> Result<T, SettingError> {
    match value {
        Value::Name(v) => table
            .iter()
            .find(|(k, _)| *k == v)
            .map(|(_, t)| *t)
            .ok_or_else(|| SettingError::UnknownValue { key, value: v.to_string() }),
        Value::Number(_) => Err(SettingError::ExpectedName { key }),
    }
}

fn resolution(value: Value<'_>) -> Result<usize, SettingError> {
    match value {
        Value::Number(x) if x.fract() == 0.0 && (2.0..=MAX_RESOLUTION).contains(&x) => {
            Ok(x as usize)
        }
        Value::Number(x) => Err(SettingError::Resolution { shown: num(x) }),
        Value::Name(v) => Err(SettingError::Resolution { shown: format!("`{v}`") }),
    }
}

fn threshold(value: Value<'_>) -> Result<f64, SettingError> {
    match value {
        Value::Number(x) if (0.0..=1.0).contains(&x) => Ok(x),
        Value::Number(x) => Err(SettingError::Threshold { shown: num(x) }),
        Value::Name(v) => Err(SettingError::Threshold { shown: format!("`{v}`") }),
    }
}
