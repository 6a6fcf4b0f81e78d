//! Order statistics of the main job's reports (step times, force changes).

/// Median of values sorted ascending: the middle one, or the mean of the two middle ones.
/// `sorted` must not be empty.
pub fn median_of_sorted(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_and_even_counts() {
        assert_eq!(median_of_sorted(&[1.0, 2.0, 7.0]), 2.0);
        assert_eq!(median_of_sorted(&[1.0, 2.0, 4.0, 7.0]), 3.0);
        assert_eq!(median_of_sorted(&[5.0]), 5.0);
    }
}
