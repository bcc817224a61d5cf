//! What the editor features know about the language beyond the syntax tree:
//! keywords, connectives and hedges offered in completion, what each setting
//! means, and each shape in words. The lists of connectives and hedges are
//! the one place to extend when the grammar grows; the hedges come from the
//! core's [`Hedge::ALL`].

use fuzzy_dsl::core::{Defuzzifier, Hedge, SNorm, TNorm, TrAlgorithm};
use fuzzy_dsl::model::{Coverage, Precision, Sampling, TypeReduction};
use fuzzy_dsl::shapes::{Build, Form, ShapeKind};
use fuzzy_dsl::validate::settings::{MAX_RESOLUTION, SettingKey};

/// Keywords that start an item of a controller body.
pub const ITEM_KEYWORDS: [&str; 3] = ["input", "output", "rules"];

/// Words that may follow a complete antecedent clause `var is term` (before
/// the next clause or the consequents).
pub const ANTECEDENT_CONNECTIVES: &[&str] = &["and", "or", "then"];

/// Words that may follow a complete consequent clause.
pub const CONSEQUENT_FOLLOWERS: &[&str] = &["weight"];

/// Words that may follow a shape call in a term definition.
pub const SHAPE_FOLLOWERS: &[&str] = &["lower", "height"];

/// Words after which a rule condition expects a variable (`if x is A and |`).
pub const CONDITION_STARTS: &[&str] = &["if", "and", "or"];

/// Words that may precede a term after `is`: `not` and the hedges `very`,
/// `somewhat`, `extremely`, `seldom`.
pub const HEDGES: &[&str] = &{
    let mut out = [""; Hedge::ALL.len()];
    let mut k = 0;
    while k < out.len() {
        out[k] = Hedge::ALL[k].keyword();
        k += 1;
    }
    out
};

/// What a setting means, for hovers and completion details.
pub fn setting_meaning(key: SettingKey) -> &'static str {
    match key {
        SettingKey::And => {
            "The t-norm joining antecedent clauses and applied as implication \
             (default `min`)."
        }
        SettingKey::TypeReduction => {
            "How the aggregated interval type-2 output becomes an interval: the centroid \
             of each rule's consequent (centre of sets) or the centroid of the aggregated \
             output set (default `centre_of_sets`)."
        }
        SettingKey::Algorithm => {
            "The type-reduction algorithm computing the centroid interval: Karnik-Mendel and \
             its variants, or the closed-form approximations (default `km`)."
        }
        SettingKey::Resolution => {
            "The number of sample points of each output universe, used for centroids and \
             defuzzifiers (default 101)."
        }
        SettingKey::Or => {
            "The s-norm joining antecedent clauses with `or`: maximum, algebraic sum or \
             bounded sum (default `max`)."
        }
        SettingKey::Coverage => {
            "Whether an input gap (a point where no term's upper MF is positive) is an error, \
             a warning or allowed (default `warn`)."
        }
        SettingKey::Sampling => {
            "Where each output universe is sampled: `linspace(lo, hi, N)` with both ends, or \
             the midpoints of `N` equal intervals as FuzzyLite does (default `endpoints`)."
        }
        SettingKey::Defuzzifier => {
            "The defuzzifier of a type-1 controller: centroid, bisector, or the mean, smallest \
             or largest point of maximum membership (default `centroid`)."
        }
        SettingKey::ActivationThreshold => {
            "A rule whose weighted upper firing is below this threshold does not fire \
             (default 0; FuzzyLite's `General` activation is 1e-6)."
        }
        SettingKey::Precision => {
            "The float type of the code `controller!` generates: `f64`, or `f32` for \
             single-precision FPUs (default `f64`; the interpreter computes in `f64`)."
        }
    }
}

/// The values a setting accepts (empty: a number).
pub fn setting_values(key: SettingKey) -> Vec<&'static str> {
    match key {
        SettingKey::And => TNorm::ALL.map(TNorm::keyword).to_vec(),
        SettingKey::TypeReduction => TypeReduction::ALL.map(TypeReduction::keyword).to_vec(),
        SettingKey::Algorithm => TrAlgorithm::ALL.map(TrAlgorithm::keyword).to_vec(),
        SettingKey::Or => SNorm::ALL.map(SNorm::keyword).to_vec(),
        SettingKey::Coverage => Coverage::ALL.map(Coverage::keyword).to_vec(),
        SettingKey::Sampling => Sampling::ALL.map(Sampling::keyword).to_vec(),
        SettingKey::Defuzzifier => Defuzzifier::ALL.map(Defuzzifier::keyword).to_vec(),
        SettingKey::Precision => Precision::ALL.map(Precision::keyword).to_vec(),
        SettingKey::Resolution | SettingKey::ActivationThreshold => Vec::new(),
    }
}

/// The allowed values in words.
pub fn setting_allowed(key: SettingKey) -> String {
    let values = setting_values(key);
    if key == SettingKey::ActivationThreshold {
        "a number from 0 to 1".to_string()
    } else if values.is_empty() {
        format!("an integer from 2 to {MAX_RESOLUTION}")
    } else {
        values.iter().map(|v| format!("`{v}`")).collect::<Vec<_>>().join(", ")
    }
}

/// A setting's completion snippet: `and = ${1|min,product|};`.
pub fn setting_snippet(key: SettingKey) -> String {
    let values = setting_values(key);
    if key == SettingKey::ActivationThreshold {
        format!("{} = ${{1:1e-6}};", key.keyword())
    } else if values.is_empty() {
        format!("{} = ${{1:101}};", key.keyword())
    } else {
        format!("{} = ${{1|{}|}};", key.keyword(), values.join(","))
    }
}

/// A shape in words.
pub fn shape_words(kind: ShapeKind) -> &'static str {
    kind.spec().words
}

/// A shape's completion snippet: `tri(${1:a}, ${2:b}, ${3:c})`.
/// A point-list shape takes two points: `discrete((${1:x1}, ${2:y1}), …)`.
pub fn shape_snippet(kind: ShapeKind) -> String {
    let spec = kind.spec();
    if let Build::Points(_) = spec.build {
        let [x, y] = [0, 1].map(|i| spec.params.get(i).copied().unwrap_or("?"));
        return format!("{}((${{1:{x}1}}, ${{2:{y}1}}), (${{3:{x}2}}, ${{4:{y}2}}))", spec.keyword);
    }
    let params: Vec<String> =
        spec.params.iter().enumerate().map(|(i, p)| format!("${{{}:{p}}}", i + 1)).collect();
    format!("{}({})", spec.keyword, params.join(", "))
}

/// `tri(a, b, c)` and whether it is an IT2 constructor.
pub fn shape_signature(kind: ShapeKind) -> String {
    let spec = kind.spec();
    let form = match spec.form {
        Form::Single => "membership function",
        Form::Constructor => "IT2 constructor",
    };
    let args = match spec.build {
        Build::Numbers(_) => spec.params.join(", "),
        Build::Points(_) => {
            let point = format!("({})", spec.params.join(", "));
            format!("{point}, {point}, …")
        }
    };
    format!("{}({args}): {form}", spec.keyword)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn snippets_number_every_parameter() {
        assert_eq!(shape_snippet(ShapeKind::Tri), "tri(${1:a}, ${2:b}, ${3:c})");
        assert_eq!(
            shape_snippet(ShapeKind::Discrete),
            "discrete((${1:x1}, ${2:y1}), (${3:x2}, ${4:y2}))"
        );
        assert_eq!(
            shape_signature(ShapeKind::Discrete),
            "discrete((x, y), (x, y), …): membership function"
        );
        assert_eq!(setting_snippet(SettingKey::And), "and = ${1|min,product|};");
        assert_eq!(setting_snippet(SettingKey::Resolution), "resolution = ${1:101};");
        assert_eq!(setting_snippet(SettingKey::Or), "or = ${1|max,probabilistic,bounded|};");
        assert_eq!(
            setting_snippet(SettingKey::ActivationThreshold),
            "activation_threshold = ${1:1e-6};"
        );
        assert_eq!(HEDGES, ["not", "very", "somewhat", "extremely", "seldom"]);
    }
}
