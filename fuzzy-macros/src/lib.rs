//! # fuzzy-macros: `.fzl` interval type-2 fuzzy controllers compiled to Rust
//!
//! ```
//! // The path is relative to the invoking file (here fuzzy-macros/src/lib.rs).
//! fuzzy_macros::controller!(pub FlcRt = "../../specs/flc_rt.fzl");
//!
//! let (d_rt, theta_rt) = (1.2, -0.5); // target 1.2 m away, 0.5 rad to the left
//! let out = FlcRt::infer(d_rt, theta_rt); // FlcRtOutput { v_r, v_l }
//! assert!(out.v_r > out.v_l); // turn left, toward it
//! let iv = FlcRt::infer_interval(d_rt, theta_rt); // [y_l, y_r] per output
//! assert!(iv.v_r.lo <= out.v_r && out.v_r <= iv.v_r.hi);
//! ```
//!
//! `controller!(VIS NAME = "PATH" [, KEY = VALUE]*)` reads, validates and
//! compiles the spec at `PATH` and emits, with visibility `VIS`:
//!
//! - `struct NAME;` with associated constants (`NAME`, `SPEC_PATH`, `INPUTS`,
//!   `INPUT_UNITS`, `INPUT_UNIVERSES`, `OUTPUTS`, `OUTPUT_UNITS`,
//!   `OUTPUT_UNIVERSES`, `OUTPUT_DEFAULTS`, `RULES`) and the entry points
//!   - `NAME::infer(x1: f64, …) -> NAMEOutput` (crisp outputs),
//!   - `NAME::infer_interval(x1, …) -> NAMEInterval` (`[y_l, y_r]` per output),
//!   - `NAME::infer_array([f64; N_IN]) -> [Interval; N_OUT]`,
//!   - `NAME::infer_batch(x1: &[f64], …, out: &mut [NAMEOutput]) -> usize`
//!     (over the common length of all slices, which it returns; never panics),
//!   - `NAME::infer_batch_simd(…)`, the same in 8 lanes with run-time
//!     AVX-512/AVX2 dispatch, and `NAME::infer_lanes([f64; 8], …)` (`f64` only);
//! - `struct NAMEOutput { pub <output>: f64, … }` and
//!   `struct NAMEInterval { pub <output>: fuzzy_dsl::Interval, … }`,
//!   one field per spec output, so renaming an output breaks the code that
//!   uses it.
//!
//! The arguments of the `infer*` functions are the spec's inputs in
//! declaration order, named after them. See `fuzzy_dsl::codegen` for how the
//! generated code matches the interpreter bit for bit.
//!
//! `KEY = VALUE` overrides a setting of the spec: `and = min | product`,
//! `type_reduction = centre_of_sets | centroid`,
//! `algorithm = km | ekm | eiasc | exhaustive | wu_mendel | nie_tan`,
//! `resolution = N`, `precision = f64 | f32`
//! (e.g. to compile one spec under several reference configurations;
//! `precision = f32` makes every input, output and computation `f32`).
//!
//! ## Paths and rebuilds
//!
//! `PATH` is relative to the directory of the file that invokes the macro
//! (as with `include_str!`); where the compiler cannot tell that file, to
//! `CARGO_MANIFEST_DIR`. Absolute paths are rejected. The spec is embedded
//! with `include_str!`, so editing it rebuilds the crate.
//!
//! ## Errors
//!
//! A missing or invalid spec is a compile error on the path literal showing
//! `path/to/spec.fzl:line:col`, the source line and a caret. The three types
//! are still emitted (without inference functions) so that one bad spec does
//! not add "cannot find type" errors everywhere it is used. Spec warnings are
//! not reported by the macro (stable proc macros cannot emit warnings); run
//! `fzl check` to see them.
//!
//! ## Run time
//!
//! The generated code uses only `core` and `fuzzy_dsl`'s numeric core (a
//! dependency on `fuzzy-dsl` with `default-features = false` suffices): no
//! heap, no `std`, no panics for any `f64` (±∞ is clamped, NaN fires no
//! rule; an output with no fired rule takes its default).

use std::path::{Component, Path, PathBuf};

use fuzzy_dsl::codegen::{self, Options};
use fuzzy_dsl::validate::settings::{self, Value};
use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as TokenStream2};
use quote::quote;
use syn::ext::IdentExt;
use syn::parse::{Parse, ParseStream};
use syn::{Ident, LitStr, Token, Visibility};

/// Compiles a `.fzl` spec into an allocation-free `no_std` controller; see
/// the [crate documentation](crate).
///
/// ```
/// // One spec under two configurations (paths relative to fuzzy-macros/src/lib.rs).
/// fuzzy_macros::controller!(pub FlcRo = "../../specs/flc_ro.fzl");
/// fuzzy_macros::controller!(
///     pub(crate) FlcRoCentroid = "../../specs/flc_ro.fzl",
///     type_reduction = centroid,
///     algorithm = eiasc,
///     resolution = 201
/// );
/// // An obstacle close ahead-left (θ_RO < 0, clockwise convention): turn right.
/// let a = FlcRo::infer(0.3, -0.3);
/// let b = FlcRoCentroid::infer(0.3, -0.3);
/// assert!(a.v_l > a.v_r && b.v_l > b.v_r);
/// assert_eq!(FlcRo::INPUTS, ["d_ro", "theta_ro"]);
/// ```
#[proc_macro]
pub fn controller(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as Input);
    expand(&input).into()
}

/// The value of a `KEY = VALUE` override: a name or a number.
enum Override {
    Name(String),
    Number(f64),
}

/// `VIS NAME = "PATH" [, KEY = VALUE]* [,]`.
struct Input {
    vis: Visibility,
    name: Ident,
    path: LitStr,
    overrides: Vec<(Ident, Override, Span)>,
}

impl Parse for Input {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        const FORM: &str = "expected `[pub] Name = \"path.fzl\"` (a type name, then the spec's \
                            path relative to the crate's Cargo.toml), e.g. \
                            `controller!(pub Tipper = \"specs/tipper.fzl\");`";
        let vis: Visibility = input.parse()?;
        let name: Ident = input.parse().map_err(|e| syn::Error::new(e.span(), FORM))?;
        input.parse::<Token![=]>().map_err(|e| syn::Error::new(e.span(), FORM))?;
        let path: LitStr = input.parse().map_err(|e| syn::Error::new(e.span(), FORM))?;
        let mut overrides = Vec::new();
        while input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
            if input.is_empty() {
                break;
            }
            let key = Ident::parse_any(input)?;
            input.parse::<Token![=]>()?;
            let (value, span) = if input.peek(syn::LitInt) {
                let v: syn::LitInt = input.parse()?;
                (Override::Number(v.base10_parse::<f64>()?), v.span())
            } else if input.peek(syn::LitFloat) {
                let v: syn::LitFloat = input.parse()?;
                (Override::Number(v.base10_parse::<f64>()?), v.span())
            } else {
                let v = Ident::parse_any(input)?;
                (Override::Name(v.to_string()), v.span())
            };
            overrides.push((key, value, span));
        }
        if !input.is_empty() {
            return Err(input.error("expected `, key = value` or the end of the macro input"));
        }
        Ok(Input { vis, name, path, overrides })
    }
}

fn expand(input: &Input) -> TokenStream2 {
    let vis = &input.vis;
    let mut options = Options::new(input.name.to_string());
    options.vis = quote!(#vis);
    let error = |options: &Options, span: Span, msg: &str| {
        let e = syn::Error::new(span, msg).to_compile_error();
        let stub = codegen::stub(options);
        quote!(#e #stub)
    };
    let path = match resolve(&input.path.value()) {
        Ok(p) => p,
        Err(msg) => return error(&options, input.path.span(), &msg),
    };
    let shown = display_path(&path);
    options.spec_path = shown.clone();
    let source = match std::fs::read_to_string(&path) {
        Ok(s) => s,
        Err(e) => {
            let msg = format!("cannot read spec `{}`: {e}", path.display());
            return error(&options, input.path.span(), &msg);
        }
    };
    options.include_path = Some(path.display().to_string());
    let mut model = match fuzzy_dsl::validate::check(&shown, &source) {
        Ok(checked) => checked.model,
        Err(diags) => return error(&options, input.path.span(), &diags.to_string()),
    };
    for (key, value, span) in &input.overrides {
        let value = match value {
            Override::Name(n) => Value::Name(n),
            Override::Number(x) => Value::Number(*x),
        };
        if let Err(e) = settings::apply(&mut model.settings, &key.to_string(), value) {
            let span = if e.is_about_name() { key.span() } else { *span };
            return error(&options, span, &format!("{e}; {}", e.help()));
        }
    }
    match codegen::generate(&model, &options) {
        Ok(tokens) => tokens,
        Err(e) => error(&options, input.path.span(), &format!("{}: {e}", shown)),
    }
}

/// The spec's path: relative to the invoking file's directory, else to
/// `CARGO_MANIFEST_DIR`; absolute paths are an error.
fn resolve(written: &str) -> Result<PathBuf, String> {
    let rel = Path::new(written);
    if rel.is_absolute() || written.starts_with('/') || written.starts_with('\\') {
        return Err(format!(
            "absolute spec paths are not accepted (`{written}`): write the path relative \
             to the file that invokes `controller!`"
        ));
    }
    let cwd = std::env::current_dir().ok();
    let base = proc_macro::Span::call_site()
        .local_file()
        .map(|f| match &cwd {
            Some(cwd) if f.is_relative() => cwd.join(f),
            _ => f,
        })
        .and_then(|f| f.parent().map(Path::to_path_buf))
        .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from));
    match base {
        Some(base) => Ok(normalize(&base.join(rel))),
        None => Err("cannot tell which directory the spec path is relative to".to_string()),
    }
}

/// `a/b/../c` → `a/c` (lexically, without touching the file system).
fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                if !out.pop() {
                    out.push("..");
                }
            }
            other => out.push(other.as_os_str()),
        }
    }
    out
}

/// The path shown in messages and docs: relative to the compiler's working
/// directory (the workspace root under cargo) when inside it.
fn display_path(p: &Path) -> String {
    let rel =
        std::env::current_dir().ok().and_then(|cwd| p.strip_prefix(cwd).ok().map(PathBuf::from));
    rel.unwrap_or_else(|| p.to_path_buf()).display().to_string()
}
