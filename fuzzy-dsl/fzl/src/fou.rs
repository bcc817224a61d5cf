//! `fzl fou`: write a spec with every term's footprint of uncertainty scaled
//! (`fuzzy_dsl::transform::fou`: 0 gives the type-1 twin, 1 the spec itself).

use fuzzy_dsl::transform::fou::{FouError, FouSourceError, scale_source};

use crate::cli::FouArgs;
use crate::{Fail, bad};

/// `fzl fou`.
pub fn run(args: &FouArgs) -> Result<(), Fail> {
    let name = args.file.display().to_string();
    let source = std::fs::read_to_string(&args.file)
        .map_err(|e| bad(format!("cannot read `{name}`: {e}")))?;
    let text = scale_source(&name, &source, args.scale).map_err(|e| match e {
        FouSourceError::Invalid(d) => Fail(format!("{d}\n\nerror: `{name}` is invalid"), 1),
        FouSourceError::Rewritten(d) => bad(format!("{name}: the rewritten spec is invalid: {d}")),
        // Unsupported starts with the term's `line:col`.
        e @ FouSourceError::Fou(FouError::Unsupported { .. }) => bad(format!("{name}:{e}")),
        e @ (FouSourceError::Fou(FouError::Scale(_))
        | FouSourceError::Format(_)
        | FouSourceError::Mismatch) => bad(format!("{name}: {e}")),
    })?;
    match &args.out {
        Some(out) => std::fs::write(out, text)
            .map_err(|e| bad(format!("cannot write `{}`: {e}", out.display()))),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}
