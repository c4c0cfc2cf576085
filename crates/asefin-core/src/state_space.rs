//! The continuous LTI system ẋ = A x + B u, y = C x + D u with named signals.
//!
//! This module owns only the type and its validation; the algebra (series, parallel,
//! feedback, LFT, frequency response, minimal realization) is in `asefin-statespace`.
//! Every asefin model — the aeroelastic fin of eqs (11)–(18), the motor of eqs (19)–(22),
//! the closed loops AEM1/AEM2 — is one of these.

use crate::{CoreError, Result};
use faer::Mat;

/// A continuous-time state-space system with named states, inputs and outputs.
///
/// Units are those of the named signals (e.g. input `zeta_c` \[rad\], output `hinge_moment`
/// [N·m]); the time unit is the second.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// State matrix A (n × n) [1/s].
    pub a: Mat<f64>,
    /// Input matrix B (n × m).
    pub b: Mat<f64>,
    /// Output matrix C (p × n).
    pub c: Mat<f64>,
    /// Feedthrough matrix D (p × m).
    pub d: Mat<f64>,
    /// Names of the n states.
    pub state_names: Vec<String>,
    /// Names of the m inputs.
    pub input_names: Vec<String>,
    /// Names of the p outputs.
    pub output_names: Vec<String>,
}

impl StateSpace {
    /// Builds a system, checking that A, B, C, D have consistent shapes; signals are named
    /// `x0…`, `u0…`, `y0…` until renamed with [`StateSpace::with_names`].
    ///
    /// ```
    /// use asefin_core::{Mat, StateSpace};
    /// // First-order lag 1/(s + 2).
    /// let g = StateSpace::new(
    ///     Mat::from_fn(1, 1, |_, _| -2.0),
    ///     Mat::from_fn(1, 1, |_, _| 1.0),
    ///     Mat::from_fn(1, 1, |_, _| 1.0),
    ///     Mat::zeros(1, 1),
    /// ).unwrap();
    /// assert_eq!((g.nstates(), g.ninputs(), g.noutputs()), (1, 1, 1));
    /// ```
    pub fn new(a: Mat<f64>, b: Mat<f64>, c: Mat<f64>, d: Mat<f64>) -> Result<Self> {
        let n = a.nrows();
        let m = b.ncols();
        let p = c.nrows();
        let checks = [
            ("A", a.nrows(), a.ncols(), n, n),
            ("B", b.nrows(), b.ncols(), n, m),
            ("C", c.nrows(), c.ncols(), p, n),
            ("D", d.nrows(), d.ncols(), p, m),
        ];
        for (name, r, cc, er, ec) in checks {
            if r != er || cc != ec {
                return Err(CoreError::DimensionMismatch {
                    what: format!("state-space matrix {name}"),
                    expected: format!("{er}x{ec}"),
                    found: format!("{r}x{cc}"),
                });
            }
        }
        for (name, mat) in [("A", &a), ("B", &b), ("C", &c), ("D", &d)] {
            crate::linalg::ensure_finite(mat.as_ref(), &format!("state-space matrix {name}"))?;
        }
        Ok(Self {
            state_names: (0..n).map(|i| format!("x{i}")).collect(),
            input_names: (0..m).map(|i| format!("u{i}")).collect(),
            output_names: (0..p).map(|i| format!("y{i}")).collect(),
            a,
            b,
            c,
            d,
        })
    }

    /// A static gain y = D u (no states).
    pub fn gain(d: Mat<f64>) -> Self {
        let (p, m) = (d.nrows(), d.ncols());
        Self {
            a: Mat::zeros(0, 0),
            b: Mat::zeros(0, m),
            c: Mat::zeros(p, 0),
            state_names: Vec::new(),
            input_names: (0..m).map(|i| format!("u{i}")).collect(),
            output_names: (0..p).map(|i| format!("y{i}")).collect(),
            d,
        }
    }

    /// Renames states, inputs and outputs (each list must match the dimension).
    pub fn with_names<S: Into<String>>(
        mut self,
        states: impl IntoIterator<Item = S>,
        inputs: impl IntoIterator<Item = S>,
        outputs: impl IntoIterator<Item = S>,
    ) -> Result<Self> {
        let states: Vec<String> = states.into_iter().map(Into::into).collect();
        let inputs: Vec<String> = inputs.into_iter().map(Into::into).collect();
        let outputs: Vec<String> = outputs.into_iter().map(Into::into).collect();
        for (what, given, expected) in [
            ("state names", states.len(), self.nstates()),
            ("input names", inputs.len(), self.ninputs()),
            ("output names", outputs.len(), self.noutputs()),
        ] {
            if given != expected {
                return Err(CoreError::DimensionMismatch {
                    what: what.into(),
                    expected: expected.to_string(),
                    found: given.to_string(),
                });
            }
        }
        self.state_names = states;
        self.input_names = inputs;
        self.output_names = outputs;
        Ok(self)
    }

    /// Number of states n.
    pub fn nstates(&self) -> usize {
        self.a.nrows()
    }

    /// Number of inputs m.
    pub fn ninputs(&self) -> usize {
        self.b.ncols()
    }

    /// Number of outputs p.
    pub fn noutputs(&self) -> usize {
        self.c.nrows()
    }

    /// Index of the input called `name`.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.input_names.iter().position(|n| n == name)
    }

    /// Index of the output called `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.output_names.iter().position(|n| n == name)
    }

    /// Index of the state called `name`.
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.state_names.iter().position(|n| n == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_inconsistent_shapes_and_names() {
        let err = StateSpace::new(
            Mat::zeros(2, 2),
            Mat::zeros(3, 1),
            Mat::zeros(1, 2),
            Mat::zeros(1, 1),
        )
        .unwrap_err();
        assert!(err.to_string().contains("matrix B"));
        let g = StateSpace::new(
            Mat::zeros(1, 1),
            Mat::zeros(1, 1),
            Mat::zeros(1, 1),
            Mat::zeros(1, 1),
        )
        .unwrap();
        assert!(g.clone().with_names(["x"], ["u", "v"], ["y"]).is_err());
        let g = g.with_names(["x"], ["voltage"], ["angle"]).unwrap();
        assert_eq!(g.input_index("voltage"), Some(0));
        assert_eq!(g.output_index("nope"), None);
    }
}
