//! Tables as Nastran lists them, for the tests that build asefin's tables from Nastran's files
//! by hand (independently of the importers they check): [`at_mach`] takes the entries of one
//! Mach number out of a list in (Mach, k) order (MKAERO1's order of the QHH matrices), and
//! [`numbered_modes`] names the modes of a table that has no names.

/// The reduced frequencies k (dimensionless, increasing) and the entries of Mach `mach` [-]
/// among `entries`, listed with their (Mach, k) `pairs` (one pair per entry; a Mach within
/// 1e-9 of `mach` counts).
///
/// ```
/// let pairs = [(0.5, 0.2), (0.5, 0.1), (0.8, 0.1)];
/// let (k, e) = asefin_testing::tables::at_mach(0.5, &pairs, &["a", "b", "c"]);
/// assert_eq!((k, e), (vec![0.1, 0.2], vec!["b", "a"]));
/// ```
pub fn at_mach<T: Clone>(mach: f64, pairs: &[(f64, f64)], entries: &[T]) -> (Vec<f64>, Vec<T>) {
    let mut at: Vec<(f64, T)> = pairs
        .iter()
        .zip(entries)
        .filter(|((m, _), _)| (*m - mach).abs() < 1e-9)
        .map(|((_, k), q)| (*k, q.clone()))
        .collect();
    at.sort_by(|a, b| a.0.total_cmp(&b.0));
    at.into_iter().unzip()
}

/// The names "mode 1", …, "mode n" of `n` modes.
pub fn numbered_modes(n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("mode {i}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Only the entries of the asked Mach, sorted by k; no entry of another Mach; the names.
    #[test]
    fn entries_of_one_mach_sorted_by_k() {
        let pairs = [(0.0, 0.3), (0.7, 0.05), (0.0, 0.1), (0.7, 0.0), (0.0, 0.2)];
        let (k, e) = at_mach(0.0, &pairs, &[1, 2, 3, 4, 5]);
        assert_eq!(k, vec![0.1, 0.2, 0.3]);
        assert_eq!(e, vec![3, 5, 1]);
        assert_eq!(at_mach(0.9, &pairs, &[1, 2, 3, 4, 5]).0, Vec::<f64>::new());
        assert_eq!(numbered_modes(2), vec!["mode 1", "mode 2"]);
    }
}
