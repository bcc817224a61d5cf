//! The `shapes!` macro: from the one list in [`super`] it declares each
//! shape's module, the core's [`Mf`](super::Mf) enum (one variant per
//! membership function, with the shape struct's fields and the height `h`
//! last), its conversions and visitor, and the language's
//! [`ShapeKind`](super::ShapeKind) (one variant per `.fzl` function, in
//! list order) with each function's [`ShapeSpec`](super::ShapeSpec).
//!
//! An entry is one of
//!
//! - `Tri { a, b, c } = tri::Tri`: a `.fzl` function that is one MF. Its
//!   struct implements [`Callable`](super::Callable); its parameters, in
//!   call order, are the listed fields (`points: Points` for a point list);
//!   arity, argument form and the builder are derived from them;
//! - `half GaussPlateau { m1, m2, sigma } = gauss_plateau::GaussPlateau`:
//!   an MF that only a constructor builds (no keyword of its own);
//! - `it2 GaussUncertainMean = gauss_uncertain_mean::GaussUncertainMean`:
//!   a `.fzl` function that defines a whole IT2 set
//!   ([`Constructor`](super::Constructor)).
//!
//! Every match the macro writes is exhaustive over the list, so nothing
//! else names the variants one by one.

/// The registry (see the module docs). A tt-muncher: it sorts the entries
/// into modules, MF variants and `.fzl` functions, keeping list order.
macro_rules! shapes {
    // `half V { fields } = module::Struct,`: an MF without a keyword.
    (@munch [$($mods:tt)*] [$($mfs:tt)*] [$($kinds:tt)*]
        half $V:ident { $($f:ident $(: $t:ident)?),* $(,)? } = $m:ident :: $S:ident,
        $($rest:tt)*
    ) => {
        $crate::shapes::registry::shapes!(@munch
            [$($mods)* ($m $S)]
            [$($mfs)* ($V $S { $($f $(: $t)?),* })]
            [$($kinds)*]
            $($rest)*);
    };
    // `it2 V = module::Struct,`: a `.fzl` IT2 constructor.
    (@munch [$($mods:tt)*] [$($mfs:tt)*] [$($kinds:tt)*]
        it2 $V:ident = $m:ident :: $S:ident,
        $($rest:tt)*
    ) => {
        $crate::shapes::registry::shapes!(@munch
            [$($mods)* ($m $S)]
            [$($mfs)*]
            [$($kinds)* (it2 $V $S {})]
            $($rest)*);
    };
    // `V { fields } = module::Struct,`: a `.fzl` function that is one MF.
    (@munch [$($mods:tt)*] [$($mfs:tt)*] [$($kinds:tt)*]
        $V:ident { $($f:ident $(: $t:ident)?),* $(,)? } = $m:ident :: $S:ident,
        $($rest:tt)*
    ) => {
        $crate::shapes::registry::shapes!(@munch
            [$($mods)* ($m $S)]
            [$($mfs)* ($V $S { $($f $(: $t)?),* })]
            [$($kinds)* (shape $V $S { $($f $(: $t)?),* })]
            $($rest)*);
    };
    (@munch
        [$(($m:ident $MS:ident))*]
        [$(($V:ident $S:ident { $($f:ident $(: $t:ident)?),* }))*]
        [$(($tag:ident $K:ident $KS:ident { $($kf:tt)* }))*]
    ) => {
        $(
            mod $m;
            pub use $m::$MS;
        )*

        /// One membership function (usable as an upper or a lower MF): a
        /// shape of the registry ([`crate::shapes`]) with its parameters
        /// and its height `h ∈ (0, 1]`, the value at its peak or plateau.
        /// `Copy` and allocation-free (a point list is a `'static` slice).
        ///
        /// ```
        /// use fuzzy_dsl::core::Mf;
        /// let m = Mf::Tri { a: 0.0, b: 1.0, c: 2.0, h: 1.0 };
        /// assert_eq!(m.eval(0.5), 0.5);
        /// // a == b is a left shoulder: the edge point itself has full membership.
        /// let s = Mf::Trap { a: 0.0, b: 0.0, c: 1.0, d: 2.0, h: 1.0 };
        /// assert_eq!(s.eval(0.0), 1.0);
        /// ```
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub enum Mf {
            $(
                #[doc = concat!("The shape [`", stringify!($S), "`](crate::shapes::", stringify!($S), "), field for field.")]
                $V {
                    $(
                        #[doc = concat!("[`", stringify!($S), "::", stringify!($f), "`](crate::shapes::", stringify!($S), "::", stringify!($f), ").")]
                        $f: $crate::shapes::registry::shapes!(@ty $($t)?),
                    )*
                    /// Height.
                    h: f64,
                },
            )*
        }

        $(
            impl From<$S> for Mf {
                #[inline(always)]
                fn from(s: $S) -> Mf {
                    let $S { $($f,)* h } = s;
                    Mf::$V { $($f,)* h }
                }
            }
        )*

        impl Mf {
            /// Calls `v` with the shape struct of this MF (the one place
            /// that turns an `Mf` into its shape: every per-shape fact is
            /// a [`Shape`](crate::shapes::Shape) item reached through it).
            #[inline(always)]
            pub fn visit<V: $crate::shapes::Visit>(&self, v: V) -> V::Out {
                match *self {
                    $( Mf::$V { $($f,)* h } => v.visit($S { $($f,)* h }), )*
                }
            }

            /// The variant's name (`"Tri"`), as generated code spells it.
            pub const fn variant(&self) -> &'static str {
                match self {
                    $( Mf::$V { .. } => stringify!($V), )*
                }
            }

            /// Calls `each` with every field's name and value, in
            /// declaration order, the height `h` last.
            pub fn fields(&self, mut each: impl FnMut(&'static str, $crate::shapes::Param)) {
                match *self {
                    $(
                        Mf::$V { $($f,)* h } => {
                            $( each(stringify!($f), $crate::shapes::Field::param($f)); )*
                            each("h", $crate::shapes::Param::Number(h));
                        }
                    )*
                }
            }

            /// The height `h` of the shape.
            pub const fn height(&self) -> f64 {
                match *self {
                    $( Mf::$V { h, .. } => h, )*
                }
            }
        }

        /// A membership-function shape of the language: a function a term
        /// may call (`tri(…)`, `gauss_uncertain_mean(…)`, …), in the
        /// registry's order.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum ShapeKind {
            $(
                #[doc = concat!("[`", stringify!($KS), "`](crate::shapes::", stringify!($KS), ").")]
                $K,
            )*
        }

        impl ShapeKind {
            /// Every shape, in registry order (`ALL[k.index()] == k`).
            pub const ALL: [ShapeKind; 0 $(+ $crate::shapes::registry::shapes!(@one $K))*] =
                [$(ShapeKind::$K),*];

            /// The shape's facts.
            pub const fn spec(self) -> &'static $crate::shapes::ShapeSpec {
                match self {
                    $(
                        ShapeKind::$K => {
                            const SPEC: $crate::shapes::ShapeSpec =
                                $crate::shapes::registry::shapes!(@spec $tag $K $KS { $($kf)* });
                            &SPEC
                        }
                    )*
                }
            }

            /// The position of the shape in [`ShapeKind::ALL`].
            pub const fn index(self) -> usize {
                self as usize
            }
        }
    };
    (@one $K:ident) => { 1 };
    (@ty) => { f64 };
    (@ty Points) => { $crate::shapes::Points };
    // A point-list shape: `discrete((x1, y1), …)`.
    (@spec shape $K:ident $S:ident { $p:ident: Points }) => {
        $crate::shapes::callable_spec::<$S>(
            &["x", "y"],
            $crate::shapes::Build::Points(|$p, h| {
                if $p.len() >= 2 {
                    Some($crate::core::It2Set::type1(Mf::from($S { $p, h })))
                } else {
                    None
                }
            }),
        )
    };
    // A shape of numbers: one per field, in order.
    (@spec shape $K:ident $S:ident { $($f:ident),* }) => {
        $crate::shapes::callable_spec::<$S>(
            &[$(stringify!($f)),*],
            $crate::shapes::Build::Numbers(|v, h| match *v {
                [$($f),*] => Some($crate::core::It2Set::type1(Mf::from($S { $($f,)* h }))),
                // A wrong number of values.
                _ => None,
            }),
        )
    };
    (@spec it2 $K:ident $S:ident {}) => {
        <$S as $crate::shapes::Constructor>::SPEC
    };
    // The entry point: the list itself.
    ($($body:tt)*) => {
        $crate::shapes::registry::shapes!(@munch [] [] [] $($body)*);
    };
}

pub(crate) use shapes;
