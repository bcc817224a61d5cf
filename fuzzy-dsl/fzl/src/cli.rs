//! The command line: subcommands, their options and help (clap derive).

use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

/// Check, evaluate, export, tabulate and plot `.fzl` interval type-2 fuzzy
/// controller specs.
///
/// Exit codes: 0 success, 1 invalid or unreadable spec (or bad data),
/// 2 usage errors (unknown command or option, unknown or missing input names).
#[derive(Debug, Parser)]
#[command(name = "fzl", version, propagate_version = true)]
pub struct Cli {
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate specs and print their diagnostics.
    Check(CheckArgs),
    /// Evaluate a spec once (NAME=VALUE...) or on a CSV read from stdin.
    Eval(EvalArgs),
    /// Plot every variable's terms, or the control surface (--surface), as SVG.
    Plot(PlotArgs),
    /// Export a spec to FuzzyLite's FLL or to IEC 61131-7 FCL.
    Export(ExportArgs),
    /// Print the rule tables, as the paper prints them.
    Table(TableArgs),
    /// Format specs in the canonical layout (comments kept), or check them.
    Fmt(FmtArgs),
    /// Import a FuzzyLite (FLL) engine as a type-1 .fzl spec (the subset the
    /// language expresses; anything else is an error at its FLL line).
    Import(ImportArgs),
    /// Serve the Language Server Protocol on stdin/stdout (for editors:
    /// diagnostics, hover, completion, definitions, formatting, outline).
    Lsp,
    /// Scale every term's footprint of uncertainty (0: the type-1 twin, 1:
    /// the spec itself, 2: twice as wide) and write the spec.
    Fou(FouArgs),
}

/// `fzl fou`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Scales the lower MF toward (S < 1) or away from (S > 1) the upper one:\n\
                        tri/trap feet, peaks and height, a Gaussian's lower σ, gauss_uncertain_mean's\n\
                        mean spread; clamped where the lower MF would vanish. Other IT2 shapes are\n\
                        refused at their line.\n\nExamples:\n  fzl fou specs/flc_rt.fzl --scale 0 --out flc_rt_t1.fzl\n  \
                        fzl fou specs/flc_ro.fzl --scale 2")]
pub struct FouArgs {
    /// The spec.
    #[arg(value_name = "SPEC")]
    pub file: PathBuf,
    /// The factor on every term's FOU (≥ 0).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub scale: f64,
    /// Where to write the scaled spec (default: stdout).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `fzl check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The specs to check.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
}

/// `fzl eval`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  fzl eval specs/flc_rt.fzl d_rt=1.2 theta_rt=0.3\n  \
                        fzl eval specs/flc_rt.fzl --csv --interval < inputs.csv")]
pub struct EvalArgs {
    /// The spec.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Also print each output's type-reduced interval (`NAME_yl`, `NAME_yr`).
    #[arg(long)]
    pub interval: bool,
    /// Read a CSV from stdin (a header of input names, one row per
    /// evaluation) and write it back with the output columns appended.
    #[arg(long, conflicts_with_all = ["json", "values"])]
    pub csv: bool,
    /// Print one JSON object (`{"outputs": {...}, "intervals": {...}}`).
    #[arg(long)]
    pub json: bool,
    /// The inputs, as NAME=VALUE (every input once).
    #[arg(value_name = "NAME=VALUE")]
    pub values: Vec<String>,
}

/// `fzl plot`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  fzl plot specs/flc_rt.fzl --out docs/mfs\n  \
                        fzl plot specs/flc_rt.fzl --surface --out docs/surfaces\n  \
                        fzl plot specs/flc_ro.fzl --surface --inputs theta_ro,d_ro --cells 60")]
pub struct PlotArgs {
    /// The specs to plot.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// The output directory.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Plot each output's control surface over two inputs instead of the
    /// membership functions.
    #[arg(long)]
    pub surface: bool,
    /// The two inputs spanning the surface (default: the first two).
    #[arg(long, value_name = "A,B", value_delimiter = ',', requires = "surface")]
    pub inputs: Vec<String>,
    /// The value (finite) of an input not on the surface (default: its universe's
    /// midpoint); repeatable.
    #[arg(long, value_name = "NAME=VALUE", requires = "surface")]
    pub at: Vec<String>,
    /// Also write each surface's values as CSV (`A,B,OUT,OUT_yl,OUT_yr`, one
    /// row per cell) beside its SVG.
    #[arg(long, requires = "surface")]
    pub csv: bool,
    /// Surface cells per axis.
    #[arg(long, value_name = "N", default_value_t = 60, requires = "surface",
          value_parser = clap::value_parser!(u32).range(2..=2000))]
    pub cells: u32,
}

/// `fzl export`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  fzl export specs/variants/type1/flc_rt.fzl --to fll --tr-as-centroid\n  \
                        fzl export specs/flc_rt.fzl --to fll --mfs upper --tr-as-centroid --out flc_rt.fll"
)]
pub struct ExportArgs {
    /// The spec.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// The target format.
    #[arg(long, value_enum)]
    pub to: Format,
    /// Write to FILE instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// For IT2 specs: which MF of each term to export (the formats are
    /// type-1); required for an IT2 spec.
    #[arg(long, value_enum)]
    pub mfs: Option<Mfs>,
    /// Export centre-of-sets type reduction as a centroid defuzzifier (the
    /// formats have no centre of sets for Mamdani terms, so the exported
    /// controller computes something else; refused without this flag).
    #[arg(long)]
    pub tr_as_centroid: bool,
}

/// Export formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// FuzzyLite Language (FuzzyLite 6).
    Fll,
    /// Fuzzy Control Language (IEC 61131-7).
    Fcl,
}

/// Which MF of an IT2 term to export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Mfs {
    /// The upper MF.
    Upper,
    /// The lower MF.
    Lower,
}

/// `fzl table`.
#[derive(Debug, clap::Args)]
pub struct TableArgs {
    /// The spec.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Markdown tables (for a README) instead of aligned text.
    #[arg(long)]
    pub markdown: bool,
}

/// `fzl fmt`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  fzl fmt specs/*.fzl\n  fzl fmt --check specs/*.fzl   (CI: exit 1 and a diff if any is not formatted)"
)]
pub struct FmtArgs {
    /// The specs to format (in place).
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Change nothing: print a diff of each file that is not formatted and
    /// exit 1 if there is any.
    #[arg(long)]
    pub check: bool,
}

/// `fzl import`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Example:\n  fzl import examples/specs/dimmer.fll --out dimmer.fzl")]
pub struct ImportArgs {
    /// The FLL engine.
    #[arg(value_name = "FILE.fll")]
    pub file: PathBuf,
    /// Write the spec to FILE instead of stdout.
    #[arg(long, value_name = "FILE.fzl")]
    pub out: Option<PathBuf>,
}
