//! What the CPU the process runs on can execute, for the kernels compiled twice: for the baseline
//! x86-64 target (which every importer's machine runs) and with AVX2 enabled (the muscle bank's
//! with FMA too), the second chosen at run time.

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

/// `fn $name(args) -> ret` that runs `$body(args)` compiled for AVX2 (the twin `$twin`) where the
/// CPU has it, and the baseline build of `$body` elsewhere. `$body` should be
/// `#[inline(always)]`, so that the twin's build is its own; Rust contracts no multiply-add
/// unasked and LLVM does not reassociate floating-point sums, so both builds give the same bits.
macro_rules! avx2_twin {
    ($(#[$meta:meta])* $vis:vis fn $name:ident / $twin:ident ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? => $body:ident) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            if $crate::cpu::has_avx2_fma() {
                // SAFETY: the CPU has AVX2.
                return unsafe { $twin($($arg),*) };
            }
            $body($($arg),*)
        }

        /// The AVX2 build of the function of the same name without the suffix.
        ///
        /// # Safety
        /// The CPU must have AVX2.
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2")]
        unsafe fn $twin($($arg: $ty),*) $(-> $ret)? {
            $body($($arg),*)
        }
    };
}
pub(crate) use avx2_twin;
