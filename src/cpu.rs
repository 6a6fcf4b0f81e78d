//! What the CPU the process runs on can execute, for the kernels compiled twice: for the baseline
//! target and with `#[target_feature(enable = "avx2,fma")]`.

/// AVX2 and FMA are available (checked at run time; the answer is cached by std).
pub(crate) fn has_avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
