//! The stabilizer's fading factors per update (`stabilizer.rs`): its
//! memories as time constants, made per period once rather than as three
//! exponentials every update.

/// The time constant of the lag estimate (s): a few seconds of motion.
pub(crate) const LAG_MEMORY: f64 = 2.0;

/// The time constant of the stiffness estimate's sums (s): longer than a
/// hand's tremor (about 10 Hz), whose force leads its motion by a quarter
/// period and so averages out.
pub(crate) const STIFFNESS_WINDOW: f64 = 0.1;

/// The fading factors of one update, and the period and relax time they
/// are for.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fades {
    /// `stabilizer/relax_time`'s, the stiffness window's and the lag's.
    pub(crate) relax: f64,
    pub(crate) window: f64,
    pub(crate) lag: f64,
    pub(crate) period: f64,
    pub(crate) relax_time: f64,
}

impl Fades {
    pub(crate) fn new(period: f64, relax_time: f64) -> Self {
        Self {
            relax: (-period / relax_time).exp(),
            window: (-period / STIFFNESS_WINDOW).exp(),
            lag: (-period / LAG_MEMORY).exp(),
            period,
            relax_time,
        }
    }
}
