//! The data-vs-fit series of a GAF element ([`element_fit_series`]): the table's samples and the
//! fit on a fine grid, which the facade draws for `asefin rfa --out DIR`.

use crate::RationalApproximation;
use crate::error::{Result, RfaError};
use asefin_core::{Mat, c64};

/// The series of a data-vs-fit figure of one GAF element: the table's samples and the fit
/// evaluated on a fine grid.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementFitSeries {
    /// Reduced frequencies of the table [-].
    pub table_k: Vec<f64>,
    /// The table's Q_ij at `table_k` (GAF units).
    pub table_q: Vec<c64>,
    /// 201 reduced frequencies evenly spaced over 0 … k_max of the table [-].
    pub fit_k: Vec<f64>,
    /// The fit's Q̂_ij(i·k) at `fit_k` (GAF units).
    pub fit_q: Vec<c64>,
    /// The largest positive tabulated reduced frequency (the fine grid's end) [-].
    pub k_max: f64,
}

/// Element (row, col) of the table Q(k) and of the fit Q̂(i·k) (201 points over 0 … k_max),
/// for the figure of `asefin rfa --out`.
///
/// # Errors
/// The errors of the table checks ([`RfaError::CountMismatch`], [`RfaError::InvalidReducedFrequency`], …), and
/// [`RfaError::InvalidOption`] for an element outside the table.
pub fn element_fit_series(
    reduced_frequencies: &[f64],
    matrices: &[Mat<c64>],
    fit: &dyn RationalApproximation,
    row: usize,
    col: usize,
) -> Result<ElementFitSeries> {
    let table = crate::data::Table::new(reduced_frequencies, matrices)?;
    if row >= table.rows || col >= table.cols {
        return Err(RfaError::InvalidOption {
            what: "plotted element".into(),
            value: format!("({row}, {col})"),
            expected: format!("an element of the {}x{} GAF", table.rows, table.cols),
        });
    }
    let k_max = table.positive_range().1.max(1e-12);
    let (fit_k, fit_q) = (0..=200)
        .map(|n| {
            let k = k_max * n as f64 / 200.0;
            (k, fit.evaluate(c64::new(0.0, k))[(row, col)])
        })
        .unzip();
    Ok(ElementFitSeries {
        table_k: table.k.to_vec(),
        table_q: table.q.iter().map(|q| q[(row, col)]).collect(),
        fit_k,
        fit_q,
        k_max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{RogerOptions, fit_roger};

    fn sample() -> (Vec<f64>, Vec<Mat<c64>>) {
        let k: Vec<f64> = (0..10).map(|l| 0.2 * l as f64).collect();
        let q = k
            .iter()
            .map(|&k| {
                let p = c64::new(0.0, k);
                Mat::from_fn(2, 2, |i, j| {
                    c64::new(1.0 + i as f64, j as f64) * (1.0 - 0.3 * p / (p + 0.2))
                })
            })
            .collect();
        (k, q)
    }

    /// The data-vs-fit series: the table's samples of the element and 201 fit points over
    /// 0 … k_max; an element outside the table is refused; the coefficients' JSON reads back.
    #[test]
    fn element_series_and_coefficients() {
        let (k, q) = sample();
        let fit = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.2])).unwrap();
        let s = element_fit_series(&k, &q, &fit, 1, 0).unwrap();
        assert_eq!(s.table_k, k);
        assert_eq!(s.table_q[3], q[3][(1, 0)]);
        assert_eq!((s.fit_k.len(), s.fit_q.len()), (201, 201));
        assert!((s.k_max - 1.8).abs() < 1e-12 && (s.fit_k[200] - s.k_max).abs() < 1e-12);
        assert_eq!(s.fit_q[0], fit.evaluate(c64::new(0.0, 0.0))[(1, 0)]);
        assert!(element_fit_series(&k, &q, &fit, 2, 0).is_err());
        let text = serde_json::to_string_pretty(&fit).unwrap();
        let back: crate::RogerFit = serde_json::from_str(&text).unwrap();
        assert_eq!(back.lags, fit.lags);
        // The either-method wrapper carries the method tag and reads back.
        let model = crate::RfaModel::Roger(Box::new(fit.clone()));
        let text = serde_json::to_string_pretty(&model).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["method"], "roger");
        let back: crate::RfaModel = serde_json::from_str(&text).unwrap();
        assert_eq!(back.aero_states(), fit.aero_states());
    }
}
