//! FLC-RT / FLC-RO interpreted from `.fzl` files by `fuzzy_dsl::Spec`.

use super::{ControllerError, WheelController};
use fuzzy_dsl::Spec;
use std::path::Path;

/// A two-input, two-output spec evaluated at run time.
#[derive(Debug, Clone)]
pub struct Interpreted {
    spec: Spec,
    /// Indices of `v_r` and `v_l` among the spec's outputs.
    out: [usize; 2],
}

impl Interpreted {
    /// Loads and checks a spec: two inputs (distance, angle, in that
    /// declaration order) and outputs named `v_r` and `v_l`.
    pub fn load(path: &Path) -> Result<Interpreted, ControllerError> {
        let spec = Spec::from_file(path).map_err(|e| ControllerError::Load {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        let m = spec.model();
        let shape = |message: String| ControllerError::Shape { path: path.to_path_buf(), message };
        if m.inputs.len() != 2 {
            return Err(shape(format!("needs 2 inputs (distance, angle), has {}", m.inputs.len())));
        }
        let find = |name: &str| m.outputs.iter().position(|v| v.name == name);
        let (Some(r), Some(l)) = (find("v_r"), find("v_l")) else {
            return Err(shape("needs outputs named `v_r` and `v_l`".to_string()));
        };
        Ok(Interpreted { spec, out: [r, l] })
    }
}

impl WheelController for Interpreted {
    fn wheel_speeds(&self, d: f64, theta: f64) -> (f64, f64) {
        // The input count was checked at load time, so eval cannot fail;
        // stop the robot if it ever does.
        match self.spec.eval(&[d, theta]) {
            Ok(y) => (y[self.out[0]], y[self.out[1]]),
            Err(_) => (0.0, 0.0),
        }
    }
}
