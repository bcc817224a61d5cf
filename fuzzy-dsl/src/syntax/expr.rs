//! Number expressions: `+ - * /`, unary signs, parentheses, `pi`,
//! evaluated in `f64` (overflow gives infinities, `0/0` NaN; validation
//! reports both).

use pest::iterators::Pair;

use super::Rule;

/// Evaluates an `expr`, `product`, `unary` or primary pair.
pub(crate) fn eval(p: &Pair<'_, Rule>) -> f64 {
    match p.as_rule() {
        Rule::number => p.as_str().parse().unwrap_or(f64::NAN),
        Rule::kw_pi => std::f64::consts::PI,
        Rule::expr | Rule::product => {
            let mut inner = p.clone().into_inner();
            let mut acc = inner.next().map(|f| eval(&f)).unwrap_or(f64::NAN);
            while let (Some(op), Some(rhs)) = (inner.next(), inner.next()) {
                let r = eval(&rhs);
                acc = match op.as_str() {
                    "+" => acc + r,
                    "-" => acc - r,
                    "*" => acc * r,
                    _ => acc / r,
                };
            }
            acc
        }
        Rule::unary => {
            let mut sign = 1.0;
            let mut value = f64::NAN;
            for c in p.clone().into_inner() {
                match c.as_rule() {
                    Rule::neg if c.as_str() == "-" => sign = -sign,
                    Rule::neg => {}
                    _ => value = eval(&c),
                }
            }
            sign * value
        }
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::FzlParser;
    use pest::Parser as _;

    fn value(src: &str) -> f64 {
        let mut pairs = FzlParser::parse(Rule::expr, src).expect("parses");
        eval(&pairs.next().expect("one expr"))
    }

    #[test]
    fn number_expressions() {
        assert_eq!(value("-pi/2"), -std::f64::consts::FRAC_PI_2);
        assert_eq!(value("2*pi/3"), 2.0 * std::f64::consts::PI / 3.0);
        assert_eq!(value("1 - 2 - 3"), -4.0);
        assert_eq!(value("2 * (1 + 2) * -1"), -6.0);
        assert_eq!(value("--1.5e1"), 15.0);
        assert_eq!(value(".5"), 0.5);
        assert_eq!(value("1e999"), f64::INFINITY);
        assert!(value("0/0").is_nan());
    }
}
