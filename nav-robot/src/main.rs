//! `nav-robot run [SCENARIO.toml ...]`: see the README.

use clap::Parser;

fn main() {
    let cli = nav_robot::cli::Cli::parse();
    std::process::exit(nav_robot::cli::main_with(cli));
}
