//! Time histories on a uniform output grid, written as CSV into any `Write` (JSON by serde; the
//! facade writes the files).

use crate::error::{Result, SimError};
use serde::{Deserialize, Serialize};
use std::io::Write;

/// One recorded signal: a name and one value per output time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Signal {
    /// Signal name (a plant output name, `command`, `voltage_applied`, …); units are those of
    /// the signal (angles \[rad\], voltage \[V\], current \[A\], moments \[N·m\]).
    pub name: String,
    /// Values at [`TimeHistory::time`].
    pub values: Vec<f64>,
}

/// Time histories of named signals on a common time grid.
///
/// JSON layout: `{"time": \[...\], "signals": [{"name": "...", "values": \[...\]}, ...]}`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TimeHistory {
    /// Output times \[s\].
    pub time: Vec<f64>,
    /// The signals, in recording order.
    pub signals: Vec<Signal>,
}

impl TimeHistory {
    /// An empty history with the given signal names and room for `len` samples.
    pub(crate) fn with_names(names: Vec<String>, len: usize) -> Self {
        Self {
            time: Vec::with_capacity(len),
            signals: names
                .into_iter()
                .map(|name| Signal {
                    name,
                    values: Vec::with_capacity(len),
                })
                .collect(),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// True when no sample was recorded.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Names of the signals, in order.
    pub fn names(&self) -> Vec<&str> {
        self.signals.iter().map(|s| s.name.as_str()).collect()
    }

    /// The values of signal `name`, if recorded.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.signals
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.values.as_slice())
    }

    /// The values of signal `name`, or [`SimError::UnknownSignal`] listing what exists.
    pub fn signal(&self, name: &str) -> Result<&[f64]> {
        self.get(name).ok_or_else(|| SimError::UnknownSignal {
            kind: "time-history signal".into(),
            name: name.into(),
            available: self.names().join(", "),
        })
    }

    /// Adds (or replaces) a signal computed elsewhere, e.g. the steady-aerodynamics hinge
    /// moment estimate for the simulated angle.
    ///
    /// # Errors
    /// [`SimError::DimensionMismatch`] when `values` does not have one entry per time.
    pub fn insert(&mut self, name: &str, values: Vec<f64>) -> Result<()> {
        if values.len() != self.time.len() {
            return Err(SimError::DimensionMismatch {
                what: format!("signal `{name}`"),
                expected: format!("{} samples", self.time.len()),
                found: values.len().to_string(),
            });
        }
        match self.signals.iter_mut().find(|s| s.name == name) {
            Some(s) => s.values = values,
            None => self.signals.push(Signal {
                name: name.into(),
                values,
            }),
        }
        Ok(())
    }

    /// Writes CSV: header `time,<names…>`, one row per sample, full f64 precision.
    pub fn write_csv(&self, mut w: impl Write) -> std::io::Result<()> {
        write!(w, "time")?;
        for s in &self.signals {
            write!(w, ",{}", s.name)?;
        }
        writeln!(w)?;
        for (k, t) in self.time.iter().enumerate() {
            write!(w, "{t:e}")?;
            for s in &self.signals {
                write!(w, ",{:e}", s.values[k])?;
            }
            writeln!(w)?;
        }
        Ok(())
    }
}

/// Interpolated time where `y` (sampled at `time`) crosses `level` between samples k and
/// k + 1 \[s\] (linear interpolation; `time[k]` for a flat segment).
pub(crate) fn crossing(time: &[f64], y: &[f64], k: usize, level: f64) -> f64 {
    let (y0, y1) = (y[k], y[k + 1]);
    if y1 == y0 {
        time[k]
    } else {
        time[k] + (time[k + 1] - time[k]) * (level - y0) / (y1 - y0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the CSV layout defined above, parsed back by hand.
    #[test]
    fn csv_round_trip_and_lookup() {
        let mut h = TimeHistory::with_names(vec!["a".into(), "b".into()], 2);
        h.time = vec![0.0, 0.5];
        h.signals[0].values = vec![1.0, 2.0];
        h.signals[1].values = vec![-1.0, 0.25];
        h.insert("c", vec![3.0, 4.0]).unwrap();
        assert!(h.insert("d", vec![1.0]).is_err());
        assert!(h.signal("zz").unwrap_err().to_string().contains("a, b, c"));
        let mut out = Vec::new();
        h.write_csv(&mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "time,a,b,c");
        let row: Vec<f64> = lines[2].split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(row, vec![0.5, 2.0, 0.25, 4.0]);
        let json = serde_json::to_string(&h).unwrap();
        let back: TimeHistory = serde_json::from_str(&json).unwrap();
        assert_eq!(back, h);
    }
}
