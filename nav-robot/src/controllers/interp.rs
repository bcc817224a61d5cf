//! FLC-RT / FLC-RO interpreted from `.fzl` files by `fuzzy_dsl::Spec`.

use super::{ControllerError, WheelController};
use fuzzy_dsl::core::Interval;
use fuzzy_dsl::{Scratch, Spec};
use std::cell::RefCell;
use std::path::Path;
use std::sync::Arc;

/// A loaded and checked spec, shared (`Sync`) between the controllers made
/// from it: parse and validate once, evaluate in every episode.
#[derive(Debug, Clone)]
pub struct Loaded {
    spec: Arc<Spec>,
    out: [usize; 2],
}

/// A two-input, two-output spec evaluated at run time.
#[derive(Debug, Clone)]
pub struct Interpreted {
    spec: Arc<Spec>,
    /// Indices of `v_r` and `v_l` among the spec's outputs.
    out: [usize; 2],
    /// Evaluation buffers and outputs, reused: no allocation per step.
    scratch: RefCell<(Scratch, Vec<Interval>)>,
}

impl Loaded {
    /// Loads and checks a wheel-speed spec: two inputs (distance, angle, in
    /// that declaration order) and outputs named `v_r` and `v_l`.
    pub fn load(path: &Path) -> Result<Loaded, ControllerError> {
        Loaded::load_named(path, ["v_r", "v_l"])
    }

    /// Loads and checks a spec with two inputs (in declaration order) and
    /// the two outputs named `outputs`, returned in that order.
    pub fn load_named(path: &Path, outputs: [&str; 2]) -> Result<Loaded, ControllerError> {
        let spec = Spec::from_file(path)
            .map_err(|e| ControllerError::Load { path: path.to_path_buf(), source: Box::new(e) })?;
        Loaded::from_spec_named(spec, path, outputs)
    }

    /// Checks an already loaded wheel-speed spec (e.g. one with its FOU
    /// scaled in memory) as [`Loaded::load`] does; `path` names it in errors.
    pub fn from_spec(spec: Spec, path: &Path) -> Result<Loaded, ControllerError> {
        Loaded::from_spec_named(spec, path, ["v_r", "v_l"])
    }

    /// [`Loaded::from_spec`] with the two outputs named `outputs`.
    pub fn from_spec_named(
        spec: Spec,
        path: &Path,
        outputs: [&str; 2],
    ) -> Result<Loaded, ControllerError> {
        let m = spec.model();
        let shape = |message: String| ControllerError::Shape { path: path.to_path_buf(), message };
        if m.inputs.len() != 2 {
            return Err(shape(format!("needs 2 inputs, has {}", m.inputs.len())));
        }
        let find = |name: &str| m.outputs.iter().position(|v| v.name == name);
        let (Some(r), Some(l)) = (find(outputs[0]), find(outputs[1])) else {
            return Err(shape(format!(
                "needs outputs named `{}` and `{}`",
                outputs[0], outputs[1]
            )));
        };
        Ok(Loaded { spec: Arc::new(spec), out: [r, l] })
    }

    /// A controller evaluating this spec, with its own buffers.
    pub fn controller(&self) -> Interpreted {
        let outputs = vec![Interval::ZERO; self.spec.model().outputs.len()];
        Interpreted {
            spec: Arc::clone(&self.spec),
            out: self.out,
            scratch: RefCell::new((Scratch::default(), outputs)),
        }
    }
}

impl WheelController for Interpreted {
    fn wheel_speeds(&self, d: f64, theta: f64) -> (f64, f64) {
        // The input count was checked at load time, so eval cannot fail;
        // stop the robot if it ever does.
        let mut guard = self.scratch.borrow_mut();
        let (scratch, y) = &mut *guard;
        match self.spec.eval_with(scratch, &[d, theta], y) {
            Ok(()) => (y[self.out[0]].midpoint(), y[self.out[1]].midpoint()),
            Err(_) => (0.0, 0.0),
        }
    }
}
