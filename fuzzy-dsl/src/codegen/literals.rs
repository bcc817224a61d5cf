//! Tokens for the numbers and numeric-core values embedded in generated code.
//!
//! Every `f64` is emitted so that it parses back to the same bits: finite
//! values as a suffixed literal in Rust's shortest round-trip form (`{:?}`),
//! with a separate `-` for negatives (`-0.0` included); π as
//! `::core::f64::consts::PI`; infinities and NaN as the `f64` constants.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::core::{Defuzzifier, Hedge, It2Set, Mf, SNorm, TNorm, TrAlgorithm, Universe};
use crate::model::Precision;
use crate::shapes::Param;

/// The text of a finite, non-negative `f64` literal that parses back to
/// `v` exactly: Rust's shortest round-trip representation plus `f64`.
///
/// ```
/// # use fuzzy_dsl::codegen::float_literal_text;
/// assert_eq!(float_literal_text(0.1), "0.1f64");
/// assert_eq!(float_literal_text(1e-300), "1e-300f64");
/// assert_eq!(float_literal_text(2.0), "2.0f64");
/// ```
pub fn float_literal_text(v: f64) -> String {
    format!("{:?}f64", v.abs())
}

/// The tokens of an `f64` expression equal to `v` bit for bit.
pub fn float(v: f64) -> TokenStream {
    if v.is_nan() {
        return quote!(::core::f64::NAN);
    }
    if v.is_infinite() {
        return if v > 0.0 {
            quote!(::core::f64::INFINITY)
        } else {
            quote!(::core::f64::NEG_INFINITY)
        };
    }
    let neg = v.is_sign_negative();
    let mag = if v.abs() == core::f64::consts::PI {
        quote!(::core::f64::consts::PI)
    } else {
        // `{:?}` is the shortest representation that round-trips; the
        // literal text is valid Rust (`1e-7f64`, `0.5f64`, `3.0f64`).
        let text = float_literal_text(v);
        match text.parse::<Literal>() {
            Ok(lit) => quote!(#lit),
            // Unreachable for finite values; keep the exact value anyway.
            Err(_) => {
                let bits = Literal::u64_suffixed(v.abs().to_bits());
                quote!(f64::from_bits(#bits))
            }
        }
    };
    if neg { quote!(-#mag) } else { mag }
}

/// The tokens of a literal of the generated code's float type equal to
/// `v` (`f64`: bit for bit, [`float`]; `f32`: `v` rounded to nearest, as
/// `Float::lit` does).
pub fn float_in(v: f64, p: Precision) -> TokenStream {
    match p {
        Precision::F64 => float(v),
        Precision::F32 => {
            let v = v as f32;
            if !v.is_finite() {
                let bits = Literal::u32_suffixed(v.to_bits());
                return quote!(f32::from_bits(#bits));
            }
            let lit = format!("{:?}f32", v.abs()).parse::<Literal>();
            let mag = match lit {
                Ok(lit) => quote!(#lit),
                Err(_) => {
                    let bits = Literal::u32_suffixed(v.abs().to_bits());
                    quote!(f32::from_bits(#bits))
                }
            };
            if v.is_sign_negative() { quote!(-#mag) } else { mag }
        }
    }
}

/// `[a, b, …]` of [`float_in`] literals.
pub fn float_array_in(vs: &[f64], p: Precision) -> TokenStream {
    let items = vs.iter().map(|&v| float_in(v, p));
    quote!([#(#items),*])
}

/// A `usize` literal without suffix.
pub fn index(i: usize) -> Literal {
    Literal::usize_unsuffixed(i)
}

/// `fz::Universe::new(lo, hi)`.
pub fn universe(u: Universe) -> TokenStream {
    let (lo, hi) = (float(u.lo), float(u.hi));
    quote!(fz::Universe::new(#lo, #hi))
}

/// `fz::Mf::…` as a constant expression: the variant with every field
/// (a point list as a constant slice: `'static` by promotion, no
/// allocation).
pub fn mf(m: &Mf) -> TokenStream {
    let variant = quote::format_ident!("{}", m.variant());
    let mut fields = Vec::new();
    m.fields(|name, value| {
        let name = quote::format_ident!("{name}");
        let value = match value {
            Param::Number(v) => float(v),
            Param::Points(points) => {
                let points = points.iter().map(|&(x, y)| {
                    let (x, y) = (float(x), float(y));
                    quote!((#x, #y))
                });
                quote!(&[#(#points),*])
            }
        };
        fields.push(quote!(#name: #value));
    });
    quote!(fz::Mf::#variant { #(#fields),* })
}

/// `fz::It2Set { upper, lower }`.
pub fn it2_set(s: &It2Set) -> TokenStream {
    let (upper, lower) = (mf(&s.upper), mf(&s.lower));
    quote!(fz::It2Set { upper: #upper, lower: #lower })
}

/// `fz::TNorm::…`.
pub fn t_norm(t: TNorm) -> TokenStream {
    match t {
        TNorm::Min => quote!(fz::TNorm::Min),
        TNorm::Product => quote!(fz::TNorm::Product),
    }
}

/// `fz::SNorm::…`.
pub fn s_norm(s: SNorm) -> TokenStream {
    match s {
        SNorm::Max => quote!(fz::SNorm::Max),
        SNorm::Probabilistic => quote!(fz::SNorm::Probabilistic),
        SNorm::Bounded => quote!(fz::SNorm::Bounded),
    }
}

/// `fz::Hedge::…`.
pub fn hedge(h: Hedge) -> TokenStream {
    match h {
        Hedge::Not => quote!(fz::Hedge::Not),
        Hedge::Very => quote!(fz::Hedge::Very),
        Hedge::Somewhat => quote!(fz::Hedge::Somewhat),
        Hedge::Extremely => quote!(fz::Hedge::Extremely),
        Hedge::Seldom => quote!(fz::Hedge::Seldom),
    }
}

/// `fz::Defuzzifier::…`.
pub fn defuzzifier(d: Defuzzifier) -> TokenStream {
    match d {
        Defuzzifier::Centroid => quote!(fz::Defuzzifier::Centroid),
        Defuzzifier::Bisector => quote!(fz::Defuzzifier::Bisector),
        Defuzzifier::MeanOfMaximum => quote!(fz::Defuzzifier::MeanOfMaximum),
        Defuzzifier::SmallestOfMaximum => quote!(fz::Defuzzifier::SmallestOfMaximum),
        Defuzzifier::LargestOfMaximum => quote!(fz::Defuzzifier::LargestOfMaximum),
    }
}

/// `fz::TrAlgorithm::…`.
pub fn algorithm(a: TrAlgorithm) -> TokenStream {
    match a {
        TrAlgorithm::Km => quote!(fz::TrAlgorithm::Km),
        TrAlgorithm::Ekm => quote!(fz::TrAlgorithm::Ekm),
        TrAlgorithm::Eiasc => quote!(fz::TrAlgorithm::Eiasc),
        TrAlgorithm::Exhaustive => quote!(fz::TrAlgorithm::Exhaustive),
        TrAlgorithm::WuMendel => quote!(fz::TrAlgorithm::WuMendel),
        TrAlgorithm::NieTan => quote!(fz::TrAlgorithm::NieTan),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parses the emitted tokens back as a Rust expression and evaluates
    /// the literal the way rustc does (`str::parse::<f64>`, correctly rounded).
    fn round_trip(v: f64) -> f64 {
        let e: syn::Expr = syn::parse2(float(v)).expect("an expression");
        let (neg, inner) = match e {
            syn::Expr::Unary(u) => (true, *u.expr),
            other => (false, other),
        };
        let x = match inner {
            syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Float(f), .. }) => {
                f.base10_parse::<f64>().expect("a float")
            }
            syn::Expr::Path(p) if p.path.segments.last().is_some_and(|s| s.ident == "PI") => {
                core::f64::consts::PI
            }
            other => panic!("unexpected tokens {}", quote!(#other)),
        };
        if neg { -x } else { x }
    }

    #[test]
    fn literals_round_trip_bit_for_bit() {
        let mut specials = vec![
            0.0,
            -0.0,
            0.1,
            -0.1,
            1.0 / 3.0,
            core::f64::consts::PI,
            -core::f64::consts::PI,
            core::f64::consts::PI / 2.0,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            1e21,
            1e-7,
            0.30000000000000004,
        ];
        // A deterministic xorshift sweep over raw bit patterns.
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..20_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let v = f64::from_bits(s);
            if v.is_finite() {
                specials.push(v);
            }
            specials.push((s >> 11) as f64 / (1u64 << 53) as f64);
        }
        for v in specials {
            assert_eq!(round_trip(v).to_bits(), v.to_bits(), "{v:?}");
        }
    }

    #[test]
    fn non_finite_values_use_constants() {
        assert_eq!(float(f64::INFINITY).to_string(), ":: core :: f64 :: INFINITY");
        assert_eq!(float(f64::NEG_INFINITY).to_string(), ":: core :: f64 :: NEG_INFINITY");
        assert_eq!(float(f64::NAN).to_string(), ":: core :: f64 :: NAN");
        assert_eq!(float(-0.5).to_string(), "- 0.5f64");
    }
}
