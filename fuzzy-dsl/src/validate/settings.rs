//! Settings (`and = min;`, `resolution = 101;`, …): names, values, repeats.

use std::collections::HashMap;

use super::{Ctx, names, num};
use crate::core::{TNorm, TrAlgorithm};
use crate::model::{Settings, TypeReduction};
use crate::syntax::ast::{Item, Setting, SettingValue, Span};

/// The setting names, in documentation order.
pub const NAMES: [&str; 4] = ["and", "type_reduction", "algorithm", "resolution"];

/// Largest accepted `resolution`.
pub const MAX_RESOLUTION: f64 = 1_000_000.0;

/// The settings of a controller (defaults for those not given).
pub(crate) fn resolve(ctx: &mut Ctx<'_>, items: &[Item]) -> Settings {
    let mut s = Settings::default();
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for item in items {
        let Item::Setting(setting) = item else {
            continue;
        };
        let name = setting.name.name.as_str();
        if !NAMES.contains(&name) {
            let help = names::help(name, &NAMES, "settings");
            ctx.error_help(format!("unknown setting `{name}`"), setting.name.span, help);
            continue;
        }
        if let Some(first) = seen.get(name) {
            let at = ctx.at(*first);
            ctx.error(format!("setting `{name}` is already set at {at}"), setting.name.span);
            continue;
        }
        seen.insert(name, setting.name.span);
        match name {
            "and" => {
                if let Some(v) =
                    keyword(ctx, setting, "t-norm", &TNorm::ALL.map(|v| (v.keyword(), v)))
                {
                    s.t_norm = v;
                }
            }
            "type_reduction" => {
                if let Some(v) = keyword(
                    ctx,
                    setting,
                    "type reduction",
                    &TypeReduction::ALL.map(|v| (v.keyword(), v)),
                ) {
                    s.type_reduction = v;
                }
            }
            "algorithm" => {
                if let Some(v) = keyword(
                    ctx,
                    setting,
                    "type-reduction algorithm",
                    &TrAlgorithm::ALL.map(|v| (v.keyword(), v)),
                ) {
                    s.algorithm = v;
                }
            }
            _ => {
                if let Some(n) = resolution(ctx, setting) {
                    s.resolution = n;
                }
            }
        }
    }
    s
}

fn keyword<T: Copy>(
    ctx: &mut Ctx<'_>,
    setting: &Setting,
    what: &str,
    table: &[(&str, T)],
) -> Option<T> {
    let spellings: Vec<&str> = table.iter().map(|(k, _)| *k).collect();
    match &setting.value {
        SettingValue::Ident(v) => {
            if let Some((_, t)) = table.iter().find(|(k, _)| *k == v.name) {
                return Some(*t);
            }
            let help = names::help(&v.name, &spellings, "one of");
            ctx.error_help(format!("unknown {what} `{}`", v.name), v.span, help);
        }
        SettingValue::Number(n) => {
            let name = &setting.name.name;
            let help = format!("one of: {}", spellings.join(", "));
            ctx.error_help(format!("`{name}` expects a name, found a number"), n.span, help);
        }
    }
    None
}

fn resolution(ctx: &mut Ctx<'_>, setting: &Setting) -> Option<usize> {
    let (value, span) = match &setting.value {
        SettingValue::Number(n) => (n.value, n.span),
        SettingValue::Ident(v) => (f64::NAN, v.span),
    };
    if value.fract() == 0.0 && (2.0..=MAX_RESOLUTION).contains(&value) {
        return Some(value as usize);
    }
    let shown = match &setting.value {
        SettingValue::Number(_) => num(value),
        SettingValue::Ident(v) => format!("`{}`", v.name),
    };
    ctx.error_help(
        format!("resolution must be an integer from 2 to {}, found {shown}", num(MAX_RESOLUTION)),
        span,
        "the number of sample points of each output universe, e.g. `resolution = 101;`",
    );
    None
}
