//! The generated items: the controller struct, its output structs and the
//! `impl` with constants and entry points.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use super::docs;
use super::literals::{index, universe};
use super::{CodegenError, Options, ident};
use crate::model::Model;
use crate::plan::Plan;

/// The identifiers of the generated code.
pub(super) struct Names {
    /// The controller type.
    pub ty: Ident,
    /// `{ty}Output`.
    pub output: Ident,
    /// `{ty}Interval`.
    pub interval: Ident,
    /// Input parameters, in declaration order.
    pub inputs: Vec<Ident>,
    /// Output fields, in declaration order.
    pub outputs: Vec<Ident>,
    /// The `fuzzy-dsl` crate path.
    pub krate: TokenStream,
    /// The spec path for docs and comments.
    pub spec_path: String,
    /// The float type of inputs, outputs and the computation.
    pub precision: crate::model::Precision,
    /// `f64` or `f32`.
    pub ft: TokenStream,
    /// The type argument of `Interval` (`<f32>`; empty for the default `f64`).
    pub ftp: TokenStream,
}

impl Names {
    pub(super) fn new(model: &Model, options: &Options) -> Result<Names, CodegenError> {
        let ty = ident(&options.type_name, "controller type")?;
        let inputs =
            model.inputs.iter().map(|v| ident(&v.name, "input")).collect::<Result<_, _>>()?;
        let outputs =
            model.outputs.iter().map(|v| ident(&v.name, "output")).collect::<Result<_, _>>()?;
        Ok(Names {
            output: format_ident!("{}Output", options.type_name),
            interval: format_ident!("{}Interval", options.type_name),
            ty,
            inputs,
            outputs,
            krate: options.krate.clone(),
            spec_path: options.spec_path.clone(),
            precision: model.settings.precision,
            ft: match model.settings.precision {
                crate::model::Precision::F64 => quote!(f64),
                crate::model::Precision::F32 => quote!(f32),
            },
            ftp: match model.settings.precision {
                crate::model::Precision::F64 => TokenStream::new(),
                crate::model::Precision::F32 => quote!(<f32>),
            },
        })
    }
}

/// The lane types of [`crate::core::lanes`] for a precision: 8 lanes of
/// `f64`, or 16 of `f32` (the same register width).
pub(super) struct LaneTypes {
    /// `LANES` or `LANES_F32`.
    pub count: TokenStream,
    /// `Lanes` or `LanesF32`.
    pub lanes: TokenStream,
    /// `IntervalLanes` or `IntervalLanesF32`.
    pub intervals: TokenStream,
}

impl Names {
    /// The lane types for [`Names::precision`].
    pub(super) fn lane_types(&self) -> LaneTypes {
        let krate = &self.krate;
        let m = quote!(#krate::core::lanes);
        match self.precision {
            crate::model::Precision::F64 => LaneTypes {
                count: quote!(#m::LANES),
                lanes: quote!(#m::Lanes),
                intervals: quote!(#m::IntervalLanes),
            },
            crate::model::Precision::F32 => LaneTypes {
                count: quote!(#m::LANES_F32),
                lanes: quote!(#m::LanesF32),
                intervals: quote!(#m::IntervalLanesF32),
            },
        }
    }
}

/// `const _: &str = include_str!(path);` for rebuild tracking, if asked.
pub(super) fn include(options: &Options) -> TokenStream {
    match &options.include_path {
        Some(path) => quote! {
            // Makes cargo rebuild this crate when the spec changes.
            const _: &str = ::core::include_str!(#path);
        },
        None => TokenStream::new(),
    }
}

/// Everything [`super::generate`] emits.
pub(super) fn items(
    model: &Model,
    plan: &Plan,
    options: &Options,
    names: &Names,
    body: TokenStream,
    lanes_body: TokenStream,
    arms: Option<super::inference::ArmItems>,
) -> TokenStream {
    let Names { ty, output, interval, inputs, outputs, krate, ft, ftp, precision, .. } = names;
    let vis = &options.vis;
    let (n_in, n_out) = (index(inputs.len()), index(outputs.len()));
    let iv = quote!(#krate::Interval #ftp);
    let uv = quote!(#krate::Universe);

    let ty_doc = docs::attrs(&docs::controller(model, &options.spec_path));
    let out_doc = docs::attrs(&[format!(
        "Crisp outputs of [`{ty}`]: the midpoints `(y_l + y_r) / 2` of the type-reduced intervals."
    )]);
    let int_doc = docs::attrs(&[format!(
        "Type-reduced outputs of [`{ty}`]: the intervals `[y_l, y_r]` (`lo` = `y_l`, `hi` = `y_r`)."
    )]);
    let out_fields = model.outputs.iter().zip(outputs).map(|(v, f)| {
        let doc = format!(" {}", docs::output_field(v, "(crisp)"));
        quote!(#[doc = #doc] pub #f: #ft,)
    });
    let int_fields = model.outputs.iter().zip(outputs).map(|(v, f)| {
        let doc = format!(" {}", docs::output_field(v, "as `[y_l, y_r]`"));
        quote!(#[doc = #doc] pub #f: #iv,)
    });

    let strs = |vs: &[crate::model::Variable]| {
        let s = vs.iter().map(|v| v.name.as_str());
        quote!([#(#s),*])
    };
    let units = |vs: &[crate::model::Variable]| {
        let s = vs.iter().map(|v| match &v.unit {
            Some(u) => quote!(::core::option::Option::Some(#u)),
            None => quote!(::core::option::Option::None),
        });
        quote!([#(#s),*])
    };
    let universes = |vs: &[crate::model::Variable]| {
        let s = vs.iter().map(|v| universe(v.universe));
        quote!({ use #krate::core as fz; [#(#s),*] })
    };
    let (in_names, out_names) = (strs(&model.inputs), strs(&model.outputs));
    let (in_units, out_units) = (units(&model.inputs), units(&model.outputs));
    let (in_univ, out_univ) = (universes(&model.inputs), universes(&model.outputs));
    let defaults = plan.outputs.iter().map(|o| super::literals::float_in(o.default, *precision));
    let name = &model.name;
    let spec_path = &options.spec_path;
    let n_rules = index(model.rules.len());
    let include = include(options);

    let args = quote!(#(#inputs: #ft),*);
    let arg_doc = docs::attrs(&[
        format!("Inputs: {}.", docs::input_list(model)),
        String::new(),
        docs::INPUT_HANDLING.join(" "),
    ]);
    let batch = batch(names);
    let lanes = lanes(names, n_out.clone(), lanes_body);
    // The sparse batch: f64 lanes, arms whose code vectorises.
    let sparse_batch = match (&arms, precision) {
        (Some(a), crate::model::Precision::F64) if super::inference::vectorises(model, plan) => {
            sparse_batch(model, plan, names, a)
        }
        _ => TokenStream::new(),
    };
    let arm_items = arms.map(|a| a.items).unwrap_or_default();
    let array_pat = quote!([#(#inputs),*]);

    quote! {
        #include

        #ty_doc
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        #vis struct #ty;

        #out_doc
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        #vis struct #output { #(#out_fields)* }

        #int_doc
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        #vis struct #interval { #(#int_fields)* }

        impl #output {
            /// The outputs in declaration order (as in [`Self`]'s fields).
            #[inline]
            #[must_use]
            pub const fn to_array(self) -> [#ft; #n_out] { [#(self.#outputs),*] }
        }

        impl #interval {
            /// The crisp outputs: each interval's midpoint.
            #[inline]
            #[must_use]
            pub fn midpoint(self) -> #output { #output { #(#outputs: self.#outputs.midpoint()),* } }

            /// The intervals in declaration order (as in [`Self`]'s fields).
            #[inline]
            #[must_use]
            pub const fn to_array(self) -> [#iv; #n_out] { [#(self.#outputs),*] }
        }

        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_arguments)]
        impl #ty {
            /// The controller's name in the spec.
            pub const NAME: &'static str = #name;
            /// The spec this controller was compiled from.
            pub const SPEC_PATH: &'static str = #spec_path;
            /// Input names, in declaration order (the argument order of the `infer*` functions).
            pub const INPUTS: [&'static str; #n_in] = #in_names;
            /// Input units (`None`: not given), in declaration order.
            pub const INPUT_UNITS: [::core::option::Option<&'static str>; #n_in] = #in_units;
            /// Input universes (inputs are clamped to them), in declaration order.
            pub const INPUT_UNIVERSES: [#uv; #n_in] = #in_univ;
            /// Output names, in declaration order (the fields of the output structs).
            pub const OUTPUTS: [&'static str; #n_out] = #out_names;
            /// Output units (`None`: not given), in declaration order.
            pub const OUTPUT_UNITS: [::core::option::Option<&'static str>; #n_out] = #out_units;
            /// Output universes, in declaration order.
            pub const OUTPUT_UNIVERSES: [#uv; #n_out] = #out_univ;
            /// The value of each output when none of its rules fires.
            pub const OUTPUT_DEFAULTS: [#ft; #n_out] = [#(#defaults),*];
            /// The number of rules.
            pub const RULES: usize = #n_rules;

            /// The crisp outputs for one set of inputs.
            ///
            #arg_doc
            #[inline]
            #[must_use]
            pub fn infer(#args) -> #output {
                Self::infer_interval(#(#inputs),*).midpoint()
            }

            /// The type-reduced intervals `[y_l, y_r]` for one set of inputs.
            ///
            #arg_doc
            #[inline]
            #[must_use]
            #[allow(unused_doc_comments)]
            pub fn infer_interval(#args) -> #interval {
                /// The inference, run by `dispatch` compiled for the best
                /// instruction set the CPU has (the same bits in every variant).
                struct __One {
                    #(#inputs: #ft,)*
                    __out: #interval,
                }
                impl #krate::core::lanes::Kernel for __One {
                    #[inline(always)]
                    fn run(&mut self) {
                        let __One { #(#inputs,)* .. } = *self;
                        self.__out = #ty::infer_scalar(#(#inputs),*);
                    }
                }
                let mut __one = __One { #(#inputs,)* __out: #interval::default() };
                #krate::core::lanes::dispatch(&mut __one);
                __one.__out
            }

            /// The inference of [`Self::infer_interval`], inlined into its
            /// callers: `infer_interval` runs it under `dispatch`, and
            /// `infer_lanes` lane by lane where its loop does not vectorise.
            #[inline(always)]
            #[allow(unused_doc_comments)]
            fn infer_scalar(#args) -> #interval {
                #body
            }

            /// [`Self::infer_interval`] with the inputs as an array in declaration order
            /// and the intervals as an array in declaration order (the shape of
            /// `fuzzy_dsl::Spec::eval_interval`).
            #[inline]
            #[must_use]
            pub fn infer_array(inputs: [#ft; #n_in]) -> [#iv; #n_out] {
                let #array_pat = inputs;
                Self::infer_interval(#(#inputs),*).to_array()
            }

            #arm_items

            #batch

            #lanes

            #sparse_batch
        }
    }
}

/// `infer_batch`: one slice per input, zipped (no indexing, no bounds
/// checks), over the common length.
fn batch(names: &Names) -> TokenStream {
    let Names { ty, output, inputs, ft, krate, .. } = names;
    let lanes = quote!(#krate::core::lanes);
    let mut iter = quote!(out.iter_mut());
    let mut pat = quote!(o);
    for (k, x) in inputs.iter().enumerate() {
        let v = Ident::new(&format!("__x{k}"), Span::call_site());
        iter = quote!(#iter.zip(#x.iter()));
        pat = quote!((#pat, &#v));
    }
    let vars = (0..inputs.len()).map(|k| Ident::new(&format!("__x{k}"), Span::call_site()));
    let lens = inputs.iter().map(|x| quote!(.min(#x.len())));
    let args = quote!(#(#inputs: &[#ft]),*);
    let kernel = batch_kernel(
        inputs,
        &quote!(#ft),
        output,
        &lanes,
        quote! {
            let __Batch { #(#inputs,)* out } = self;
            for #pat in #iter {
                *o = #ty::infer_scalar(#(#vars),*).midpoint();
            }
        },
    );
    quote! {
        /// [`Self::infer`] over slices: `out[k]` receives the outputs for the
        /// `k`-th element of every input slice.
        ///
        /// Slices of different lengths are not an error: only the common
        /// length (the shortest of the inputs and `out`) is processed, the
        /// rest of `out` is left untouched, and that length is returned. Never
        /// panics, never allocates. The loop runs under one `dispatch`, compiled
        /// for the best instruction set the CPU has (the same bits as
        /// [`Self::infer`] in every variant).
        #[inline]
        pub fn infer_batch(#args, out: &mut [#output]) -> usize {
            let n = out.len() #(#lens)*;
            #kernel
            n
        }
    }
}

/// `infer_lanes` and `infer_batch_simd`: the inference on
/// `fuzzy_dsl::core::lanes::LANES` `f64` inputs (`LANES_F32` `f32` ones)
/// side by side, and the batch over it with run-time CPU-feature dispatch.
fn lanes(names: &Names, n_out: proc_macro2::Literal, body: TokenStream) -> TokenStream {
    let Names { ty, output, inputs, outputs, krate, ft, .. } = names;
    let lanes = quote!(#krate::core::lanes);
    let LaneTypes { count, lanes: lanes_ty, intervals } = names.lane_types();
    let args = quote!(#(#inputs: #lanes_ty),*);
    let slices = quote!(#(#inputs: &[#ft]),*);
    let chunks: Vec<Ident> =
        (0..inputs.len()).map(|k| Ident::new(&format!("__c{k}"), Span::call_site())).collect();
    let lens = inputs.iter().map(|x| quote!(.min(#x.len())));
    let arrays: Vec<Ident> =
        (0..inputs.len()).map(|k| Ident::new(&format!("__a{k}"), Span::call_site())).collect();
    let mut iter = quote!((&mut __outs));
    let mut pat = quote!(o);
    for c in &chunks {
        iter = quote!(#iter.zip(&mut #c));
        pat = quote!((#pat, #c));
    }
    let mut rest_iter = quote!(__outs.into_remainder().iter_mut());
    let mut rest_pat = quote!(o);
    for (c, a) in chunks.iter().zip(&arrays) {
        rest_iter = quote!(#rest_iter.zip(#c.remainder()));
        rest_pat = quote!((#rest_pat, &#a));
    }
    let fields = outputs.iter().enumerate().map(|(k, f)| {
        let k = super::literals::index(k);
        quote!(#f: __y[#k].lane(l).midpoint())
    });
    let n_lanes = match names.precision {
        crate::model::Precision::F64 => "LANES",
        crate::model::Precision::F32 => "LANES_F32",
    };
    let (lanes_doc, batch_doc) = (
        format!(" [`Self::infer_interval`] on `{n_lanes}` inputs per variable side by side"),
        format!(" [`Self::infer_batch`] in lanes: `{n_lanes}` inputs at a time through"),
    );
    let kernel = batch_kernel(
        inputs,
        &quote!(#ft),
        output,
        &lanes,
        quote! {
            let mut __outs = self.out.chunks_exact_mut(#count);
            #(let mut #chunks = self.#inputs.chunks_exact(#count);)*
            for #pat in #iter {
                #(
                    let ::core::result::Result::Ok(#arrays) = <#lanes_ty>::try_from(#chunks) else {
                        continue;
                    };
                )*
                let __y = #ty::infer_lanes(#(#arrays),*);
                for (l, o) in o.iter_mut().enumerate() {
                    *o = #output { #(#fields),* };
                }
            }
            for #rest_pat in #rest_iter {
                *o = #ty::infer(#(#arrays),*);
            }
        },
    );
    quote! {
        #[doc = #lanes_doc]
        /// (`fuzzy_dsl::core::lanes`): a loop over the lanes around the scalar
        /// inference, so each lane is bit for bit [`Self::infer_interval`] of
        /// its inputs. Where the scalar code is branch-free (centre of sets by
        /// `exhaustive` or `nie_tan`, triangles and trapezoids) it is the dense
        /// body, which LLVM vectorises across the lanes. The intervals in
        /// declaration order.
        #[inline(always)]
        #[must_use]
        #[allow(unused_doc_comments, clippy::let_and_return)]
        pub fn infer_lanes(#args) -> [#intervals; #n_out] {
            #body
        }

        #[doc = #batch_doc]
        /// [`Self::infer_lanes`] (structure of arrays), the rest one by one,
        /// compiled for the best instruction set the CPU has
        /// (`fuzzy_dsl::core::lanes::dispatch`). The same results, bit for bit,
        /// as [`Self::infer`] per element; the same contract as
        /// [`Self::infer_batch`] (common length, never panics, never
        /// allocates). Faster than [`Self::infer_batch`] when
        /// [`Self::infer_lanes`] vectorises (centre of sets by
        /// `algorithm = exhaustive` or `nie_tan`); otherwise about as fast.
        #[inline]
        pub fn infer_batch_simd(#slices, out: &mut [#output]) -> usize {
            let n = out.len() #(#lens)*;
            let ::core::option::Option::Some(out) = out.get_mut(..n) else { return 0 };
            #(let #inputs = #inputs.get(..n).unwrap_or(&[]);)*
            #kernel
            n
        }
    }
}

/// `infer_batch_sparse`: [`crate::core::arms::bucketed`] over the arms of
/// [`super::inference::ArmItems`], each arm in lanes, with run-time
/// CPU-feature dispatch.
fn sparse_batch(
    model: &Model,
    plan: &Plan,
    names: &Names,
    arms: &super::inference::ArmItems,
) -> TokenStream {
    let Names { ty, output, inputs, outputs, krate, .. } = names;
    let (n_in, n_out) = (index(inputs.len()), index(outputs.len()));
    let table = arms.arm_of.iter().map(|&a| {
        let a = u8::try_from(a).unwrap_or(u8::MAX);
        quote!(#a)
    });
    let xs: Vec<Ident> = arms.used.iter().map(|&i| format_ident!("__x_{}", i)).collect();
    let segs: Vec<Ident> = arms.used.iter().map(|&i| format_ident!("__seg_{}", i)).collect();
    // The flat combination: the last used input fastest.
    let lens: Vec<usize> = arms.used.iter().map(|&i| plan.segments[i].len()).collect();
    let flat = segs.iter().enumerate().map(|(k, s)| {
        let stride: usize = lens[k + 1..].iter().product();
        if stride == 1 {
            quote!(#s)
        } else {
            let stride = index(stride);
            quote!(#s * #stride)
        }
    });
    let placed = (0..inputs.len()).map(|i| match arms.used.iter().position(|&u| u == i) {
        Some(k) => {
            let x = &xs[k];
            quote!(#x)
        }
        None => quote!(0.0),
    });
    let runs = (0..arms.count).map(|a| {
        let a = index(a);
        quote!(#a => #ty::arm_lanes::<#a>(x),)
    });
    let lane_args = arms.used.iter().map(|&i| {
        let i = index(i);
        quote!(x[#i][l])
    });
    let lane_stores = (0..outputs.len()).map(|o| {
        let o = index(o);
        quote!(y[#o][l] = r[#o];)
    });
    let fields = outputs.iter().enumerate().map(|(k, f)| {
        let k = index(k);
        quote!(#f: y[#k])
    });
    let lens_min = inputs.iter().map(|x| quote!(.min(#x.len())));
    let slices = quote!(#(#inputs: &[f64]),*);
    let seg_doc = format!(
        " Per combination of the segments of {} (the last fastest), its arm.",
        arms.used
            .iter()
            .map(|&i| format!("`{}`", model.inputs[i].name))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let lanes = quote!(#krate::core::lanes);
    let kernel = batch_kernel(
        inputs,
        &quote!(f64),
        output,
        &lanes,
        quote! {
            let out = &mut *self.out;
            #krate::core::arms::bucketed::<__Arms, #n_in, #n_out>(
                [#(self.#inputs),*],
                |k, y| {
                    if let ::core::option::Option::Some(o) = out.get_mut(k) {
                        *o = #output { #(#fields),* };
                    }
                },
            );
        },
    );
    quote! {
        /// [`Self::infer_arm`] on `LANES` inputs of arm `ARM` side by side
        /// (values from [`Self::segments`]), the crisp outputs per lane: the
        /// kernel of [`Self::infer_batch_sparse`], a loop over the lanes that
        /// LLVM vectorises (the arm's code is branch-free).
        #[inline(always)]
        fn arm_lanes<const ARM: usize>(x: &[#lanes::Lanes; #n_in]) -> [#lanes::Lanes; #n_out] {
            let mut y = [[0.0; #lanes::LANES]; #n_out];
            for l in 0..#lanes::LANES {
                let r = #ty::infer_arm::<ARM>(#(#lane_args),*).midpoint().to_array();
                #(#lane_stores)*
            }
            y
        }

        /// [`Self::infer_batch_simd`] by sparse-firing arm
        /// (`fuzzy_dsl::core::arms`): the inputs sorted by the combination
        /// of their segments (a counting sort in blocks on the stack), then
        /// each combination's inputs `LANES` at a time through its arm's code alone
        /// ([`Self::infer_arm`]: only its live terms and rules, the type
        /// reduction over the terms they conclude), which LLVM vectorises
        /// across the lanes. The same results, bit for bit, as
        /// [`Self::infer`] per element, and the same contract as
        /// [`Self::infer_batch`] (common length, never panics, never
        /// allocates).
        #[inline]
        pub fn infer_batch_sparse(#slices, out: &mut [#output]) -> usize {
            let n = out.len() #(#lens_min)*;
            let ::core::option::Option::Some(out) = out.get_mut(..n) else { return 0 };
            /// The arms, for `fuzzy_dsl::core::arms::bucketed`.
            struct __Arms;
            impl #krate::core::arms::Arms<#n_in, #n_out> for __Arms {
                #[doc = #seg_doc]
                const ARM_OF: &'static [u8] = &[#(#table),*];
                #[inline(always)]
                fn place(x: [f64; #n_in]) -> ([f64; #n_in], usize) {
                    let [#(#inputs),*] = x;
                    let ([#(#xs),*], [#(#segs),*]) = #ty::segments(#(#inputs),*);
                    ([#(#placed),*], #(#flat)+*)
                }
                #[inline(always)]
                fn run(arm: usize, x: &[#lanes::Lanes; #n_in]) -> [#lanes::Lanes; #n_out] {
                    match arm {
                        #(#runs)*
                        _ => [[0.0; #lanes::LANES]; #n_out],
                    }
                }
            }
            #kernel
            n
        }
    }
}

/// The placeholder items for an invalid spec.
pub(super) fn stub(options: &Options) -> TokenStream {
    let vis = &options.vis;
    let include = include(options);
    let name = &options.type_name;
    let Ok(ty) = ident(name, "controller type") else {
        return include;
    };
    let (output, interval) = (format_ident!("{name}Output"), format_ident!("{name}Interval"));
    let doc = format!(
        " Placeholder: the spec `{}` has errors (see the compile error).",
        options.spec_path
    );
    quote! {
        #include
        #[doc = #doc]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        #vis struct #ty;
        #[doc = #doc]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        #vis struct #output;
        #[doc = #doc]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        #vis struct #interval;
    }
}

/// The `__Batch` kernel of a batch method: the input slices and `out` as a
/// struct, `body` as its `Kernel::run` (run by `dispatch` inside each
/// CPU-feature variant), then the `dispatch` call.
fn batch_kernel(
    inputs: &[Ident],
    ft: &TokenStream,
    output: &Ident,
    lanes: &TokenStream,
    body: TokenStream,
) -> TokenStream {
    quote! {
        /// The batch, run by `dispatch` inside each CPU-feature variant.
        struct __Batch<'a> {
            #(#inputs: &'a [#ft],)*
            out: &'a mut [#output],
        }
        impl #lanes::Kernel for __Batch<'_> {
            #[inline(always)]
            fn run(&mut self) {
                #body
            }
        }
        #lanes::dispatch(&mut __Batch { #(#inputs,)* out });
    }
}
