//! `fzl`: check, evaluate, export, tabulate and plot `.fzl` interval type-2
//! fuzzy controller specs. `fzl --help` and `fzl COMMAND --help` describe
//! every command; the library code lives in `fuzzy-dsl` ([`fuzzy_dsl::interop`],
//! [`fuzzy_dsl::view`]), this binary only parses arguments and prints.
//!
//! Exit codes: 0 success, 1 invalid or unreadable spec (or bad data), 2
//! usage errors (unknown command or option, unknown or missing input names).

use std::process::ExitCode;

use clap::Parser;
use fuzzy_dsl::{LoadError, Spec};

mod cli;
mod commands;
mod fmt;
mod fou;
mod lsp;
mod plot;
mod surface;

use cli::{Cli, Command};

/// A failure: message and exit code.
pub struct Fail(pub String, pub u8);

/// A usage error (exit code 2).
pub fn usage(msg: impl Into<String>) -> Fail {
    Fail(format!("error: {}\n\nFor more information, try '--help'.", msg.into()), 2)
}

/// A bad spec or bad data (exit code 1).
pub fn bad(msg: impl std::fmt::Display) -> Fail {
    Fail(format!("error: {msg}"), 1)
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version exit 0, usage errors 2 (clap's codes).
        Err(e) => e.exit(),
    };
    let result = match cli.command {
        Command::Check(a) => commands::check(&a),
        Command::Eval(a) => commands::eval(&a),
        Command::Plot(a) => commands::plot(&a),
        Command::Export(a) => commands::export(&a),
        Command::Table(a) => commands::table(&a),
        Command::Fmt(a) => fmt::run(&a),
        Command::Import(a) => commands::import(&a),
        Command::Lsp => lsp::run().map_err(|e| bad(format!("fzl lsp: {e}"))),
        Command::Fou(a) => fou::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Fail(msg, code)) => {
            if !msg.is_empty() {
                eprintln!("{msg}");
            }
            ExitCode::from(code)
        }
    }
}

/// Load and validate a spec, printing its warnings to stderr.
pub fn load(file: &std::path::Path) -> Result<Spec, Fail> {
    match Spec::from_file(file) {
        Ok(spec) => {
            if !spec.warnings().is_empty() {
                eprintln!("{}\n", spec.warnings());
            }
            Ok(spec)
        }
        Err(e @ LoadError::Io { .. }) => Err(bad(e)),
        Err(e) => Err(Fail(format!("{e}\n\nerror: `{}` is invalid", file.display()), 1)),
    }
}
