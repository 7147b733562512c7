//! The process's peak resident memory, for the evaluations' memory columns (Linux's
//! `/proc/self`; no crate reads and resets the high-water mark).

/// The process's peak resident memory so far (MB), from `/proc/self/status` (`None` where that
/// file does not exist, i.e. off Linux).
pub fn peak_rss_mb() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb: f64 = s.lines().find(|l| l.starts_with("VmHWM:"))?.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// Resets the process's peak resident memory to its current one (Linux's `clear_refs`), and
/// says whether it could; where it cannot, the peak keeps counting from the start, an upper
/// bound still.
pub fn reset_peak_rss() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resetting_the_peak_forgets_a_freed_allocation() {
        let Some(before) = peak_rss_mb() else { return };
        // 256 MB touched, then freed: the peak stays up until it is reset.
        let big = vec![1u8; 256 << 20];
        std::hint::black_box(&big);
        drop(big);
        let high = peak_rss_mb().unwrap();
        assert!(high > before + 200.0, "{before} -> {high}");
        if !reset_peak_rss() {
            eprintln!("/proc/self/clear_refs is not writable here: nothing to check");
            return;
        }
        let after = peak_rss_mb().unwrap();
        assert!(after < high - 200.0, "the reset did not take: {high} -> {after}");
    }
}
