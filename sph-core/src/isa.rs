//! Which build of the lane loops runs ([`crate::lanes`], the corrected interpolation's
//! [`crate::corrected`] lanes): the widest the CPU has, asked once per process, or a narrower
//! one where the `SPINDRIFT_SIMD` environment variable asks for it (to compare the builds, or to
//! rule one out). Every build gives the same bits.

use std::sync::OnceLock;

/// An instruction set the lane loops are built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Isa {
    /// Eight lanes as a loop per operation: any CPU (SSE2 on x86-64).
    Baseline,
    /// Eight lanes in one AVX register.
    Avx2,
    /// Sixteen lanes in one AVX-512 register.
    Avx512,
}

/// The environment variable that narrows the build.
pub const ENV: &str = "SPINDRIFT_SIMD";

impl Isa {
    /// The build runs use: the widest the CPU has, no wider than `SPINDRIFT_SIMD` asks.
    ///
    /// # Panics
    /// When `SPINDRIFT_SIMD` holds something other than `avx512`, `avx2` or `baseline`
    /// (the program checks it first with [`Isa::from_env`] and refuses it with a message).
    pub fn detect() -> Isa {
        static CHOSEN: OnceLock<Isa> = OnceLock::new();
        *CHOSEN.get_or_init(|| Isa::from_env().unwrap_or_else(|e| panic!("{e}")))
    }

    /// The widest build the CPU has, narrowed by `SPINDRIFT_SIMD`, or the error naming the
    /// variable, its value and what is allowed.
    pub fn from_env() -> Result<Isa, String> {
        let best = Isa::widest();
        match std::env::var(ENV) {
            Err(_) => Ok(best),
            Ok(v) => {
                let asked = match v.trim() {
                    "avx512" => Isa::Avx512,
                    "avx2" => Isa::Avx2,
                    "baseline" => Isa::Baseline,
                    _ => {
                        return Err(format!(
                            "{ENV} = {v:?}: allowed are \"avx512\", \"avx2\" and \"baseline\" \
                             (the widest the CPU has is used when it asks for more)"
                        ))
                    }
                };
                Ok(asked.min(best))
            }
        }
    }

    /// The widest build the CPU has.
    pub fn widest() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                return Isa::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Isa::Avx2;
            }
        }
        Isa::Baseline
    }

    /// Every build this CPU can run, narrowest first (the tests hold them to the same bits).
    pub fn available() -> Vec<Isa> {
        [Isa::Baseline, Isa::Avx2, Isa::Avx512]
            .into_iter()
            .filter(|&i| i <= Isa::widest())
            .collect()
    }

    /// In words, for the bench's report and `summary.json`.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Avx512 => "avx512 (16 lanes)",
            Isa::Avx2 => "avx2 (8 lanes)",
            #[cfg(target_arch = "x86_64")]
            Isa::Baseline => "sse2 (8 lanes as 2 × 4)",
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Baseline => "the target's baseline (8 lanes)",
        }
    }
}
