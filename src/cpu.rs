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

/// `fn $name / $twin / $body(args) -> ret { … }` defines `$body` (always inlined) with the block,
/// `$twin`, the same compiled for AVX2, and `$name`, which runs `$twin` where the CPU has AVX2 and
/// the baseline build of `$body` elsewhere. Rust contracts no multiply-add unasked and LLVM does
/// not reassociate floating-point sums, so both builds give the same bits (each use has a test).
macro_rules! avx2_twin {
    ($(#[$meta:meta])* $vis:vis fn $name:ident / $twin:ident / $body:ident ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $block:block) => {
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

        #[inline(always)]
        fn $body($($arg: $ty),*) $(-> $ret)? $block
    };
}
pub(crate) use avx2_twin;

/// In a test of an AVX2 build against the baseline one: true, after saying so, when this CPU has
/// no AVX2 (only the baseline build runs here, so there is nothing to compare).
#[cfg(test)]
pub(crate) fn skip_without_avx2() -> bool {
    let skip = !has_avx2_fma();
    if skip {
        eprintln!("skipped: this CPU has no AVX2, so only the baseline build runs");
    }
    skip
}
