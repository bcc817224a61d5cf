//! Views of a validated controller for people: its rule tables as text or
//! Markdown ([`table`]) and its control surface sampled over two inputs
//! ([`surface`]). The `fzl` command prints and plots them; a language server
//! can show them too.

pub mod surface;
pub mod table;
