//! Wall-clock time of each communication step of a trial run through an FMU, as an importer sees
//! it (fmi2SetReal of the inputs, then fmi2DoStep), and the figures a real-time user asks for:
//! the median, the 99th percentile and the worst step against the frame step. Only reported,
//! never asserted on: the times depend on the machine and its load.
use crate::order_stats::median_of_sorted;

/// Per-step wall times of one run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepTimes {
    /// Wall-clock time of the whole stepping loop (output reads and progress included), s.
    pub elapsed_s: f64,
    /// Wall time of communication step k (into frame k + 1), s.
    pub step_s: Vec<f64>,
}

/// Order statistics of [`StepTimes::step_s`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepTimeStats {
    /// s
    pub median_s: f64,
    /// Nearest-rank 99th percentile, s.
    pub p99_s: f64,
    /// The slowest step, s, and its index in `step_s`.
    pub max_s: f64,
    pub max_step: usize,
}

impl StepTimes {
    /// Room for `steps` steps.
    pub fn with_capacity(steps: usize) -> Self {
        StepTimes { elapsed_s: 0.0, step_s: Vec::with_capacity(steps) }
    }

    /// Median, 99th percentile and maximum; None without steps.
    pub fn stats(&self) -> Option<StepTimeStats> {
        let (max_step, &max_s) = self.step_s.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
        let mut sorted = self.step_s.clone();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let median_s = median_of_sorted(&sorted);
        // Nearest rank: the smallest time that at least 99 % of the steps do not exceed.
        let p99_s = sorted[(n * 99).div_ceil(100) - 1];
        Some(StepTimeStats { median_s, p99_s, max_s, max_step })
    }

    /// One line for the main job's summary: the statistics in µs, when the slowest step ended
    /// (`step_end_time_s[k]`: the time at the end of step k), and the frame step `frame_s` that
    /// real time allows a step. None without steps.
    pub fn summary_line(&self, step_end_time_s: &[f64], frame_s: f64) -> Option<String> {
        let s = self.stats()?;
        let at = step_end_time_s.get(s.max_step).map_or_else(String::new, |t| format!(" (into t = {t:.4} s)"));
        Some(format!(
            "  communication step wall time (fmi2SetReal of the inputs + fmi2DoStep): median {:.1} µs, 99th percentile {:.1} µs, slowest {:.1} µs{at}; the frame step is {:.1} µs\n",
            1e6 * s.median_s,
            1e6 * s.p99_s,
            1e6 * s.max_s,
            1e6 * frame_s
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_percentile_and_slowest_step() {
        // 200 steps of 1..=200 µs, shuffled: median 100.5, nearest-rank p99 = the 198th = 198 µs.
        let us = |k: u32| f64::from(k) * 1e-6;
        let mut step_s: Vec<f64> = (1..=200).map(us).collect();
        step_s.swap(0, 199);
        step_s.swap(50, 120);
        let t = StepTimes { elapsed_s: 1.0, step_s };
        let s = t.stats().unwrap();
        assert_eq!(s.median_s, 0.5 * (us(100) + us(101)));
        assert_eq!(s.p99_s, us(198));
        assert_eq!((s.max_s, s.max_step), (us(200), 0));
        let times: Vec<f64> = (1..=200).map(|k| f64::from(k) * 4e-4).collect();
        assert_eq!(
            t.summary_line(&times, 4e-4).unwrap(),
            "  communication step wall time (fmi2SetReal of the inputs + fmi2DoStep): median 100.5 µs, 99th percentile 198.0 µs, slowest 200.0 µs (into t = 0.0004 s); the frame step is 400.0 µs\n"
        );
    }

    #[test]
    fn odd_counts_one_step_and_none() {
        let t = StepTimes { elapsed_s: 0.0, step_s: vec![3e-6, 1e-6, 2e-6] };
        let s = t.stats().unwrap();
        assert_eq!((s.median_s, s.p99_s, s.max_s, s.max_step), (2e-6, 3e-6, 3e-6, 0));
        let one = StepTimes { elapsed_s: 0.0, step_s: vec![5e-6] }.stats().unwrap();
        assert_eq!((one.median_s, one.p99_s, one.max_s, one.max_step), (5e-6, 5e-6, 5e-6, 0));
        assert_eq!(StepTimes::with_capacity(4).stats(), None);
        assert_eq!(StepTimes::default().summary_line(&[], 4e-4), None);
    }
}
