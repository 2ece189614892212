//! How far the measured joints trail the command (docs/architecture.md,
//! "The stabilizer"): the covariance of the gap `q_cmd - q_m` with the
//! command's velocity over the velocity's variance, both fading. A
//! constant gap (a servo's static deflection under gravity or a press) has
//! no covariance with anything and drops out, where a plain
//! `sum gap v / sum v^2` read it as motion still to come.

use super::finite::within;

/// The least variance of the joints' velocity ((rad/s)^2, summed over the
/// joints) the lag is estimated from.
const MIN_SPREAD: f64 = 1e-6;

/// The fading sums of the lag's estimate.
#[derive(Clone, Debug)]
pub(crate) struct LagEstimate {
    /// `sum gap . v`, `sum v . v` and the count of updates, fading.
    moment: f64,
    weight: f64,
    count: f64,
    /// Per joint, `sum gap` and `sum v`, fading.
    gap: Vec<f64>,
    velocity: Vec<f64>,
    /// The lag (s) when the command last varied enough, NaN before.
    estimate: f64,
}

impl LagEstimate {
    pub(crate) fn new(dof: usize) -> Self {
        Self {
            moment: 0.0,
            weight: 0.0,
            count: 0.0,
            gap: vec![0.0; dof],
            velocity: vec![0.0; dof],
            estimate: f64::NAN,
        }
    }

    /// The lag (s, within [0, 1]), once the velocity has varied by more
    /// than [`MIN_SPREAD`]; at rest, the last one (a long press at rest
    /// fades the spread away, not the servo's lag).
    pub(crate) fn value(&self) -> Option<f64> {
        (!self.estimate.is_nan()).then_some(self.estimate)
    }

    /// One update: the sums faded by `fade`, then the command `q_cmd`, the
    /// measured joints and the command's velocity added.
    pub(crate) fn add(&mut self, fade: f64, q_cmd: &[f64], q_measured: &[f64], qd_cmd: &[f64]) {
        let (mut moment, mut weight) = (0.0, 0.0);
        let (mut cross, mut square) = (0.0, 0.0);
        let count = fade * self.count + 1.0;
        let sums = self.gap.iter_mut().zip(self.velocity.iter_mut());
        for (((c, m), v), (sg, sv)) in q_cmd.iter().zip(q_measured).zip(qd_cmd).zip(sums) {
            let gap = c - m;
            moment += gap * v;
            weight += v * v;
            *sg = fade * *sg + gap;
            *sv = fade * *sv + v;
            cross += *sg * *sv;
            square += *sv * *sv;
        }
        self.moment = fade * self.moment + moment;
        self.weight = fade * self.weight + weight;
        self.count = count;
        // The covariance and the variance: the sums less their means'.
        let spread = self.weight - square / count;
        if spread > MIN_SPREAD * count {
            self.estimate = within((self.moment - cross / count) / spread, 0.0, 1.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A servo that trails the command by `lag` and deflects by a constant
    /// `offset`: the estimate is the lag, whatever the offset.
    fn estimate(lag: f64, offset: f64) -> f64 {
        let mut e = LagEstimate::new(2);
        let dt = 0.008;
        let fade = (-dt / 2.0_f64).exp();
        for k in 0..500 {
            let t = k as f64 * dt;
            let v = [0.3 * (2.0 * t).sin(), 0.1 + 0.2 * (3.0 * t).cos()];
            let q_cmd = [0.0, 0.0];
            let q_m = [-lag * v[0] + offset, -lag * v[1] - offset];
            e.add(fade, &q_cmd, &q_m, &v);
        }
        e.value().expect("the velocity varies")
    }

    #[test]
    fn a_static_deflection_is_no_lag() {
        for offset in [0.0, 0.005, -0.02] {
            let lag = estimate(0.012, offset);
            assert!((lag - 0.012).abs() < 1e-9, "offset {offset}: {lag}");
        }
    }

    #[test]
    fn a_long_rest_keeps_the_estimate() {
        let mut e = LagEstimate::new(1);
        let fade = (-0.008 / 2.0_f64).exp();
        for k in 0..300 {
            let v = 0.2 * (k as f64 * 0.05).sin();
            e.add(fade, &[0.0], &[-0.01 * v], &[v]);
        }
        let moving = e.value().expect("the velocity varied");
        // A minute at rest: the sums fade far below the spread it needs.
        for _ in 0..7500 {
            e.add(fade, &[0.0], &[0.0], &[0.0]);
        }
        let rested = e.value().expect("kept at rest");
        assert!((rested - moving).abs() < 1e-12, "{rested} against {moving}");
        assert!((moving - 0.01).abs() < 1e-9, "{moving}");
    }

    #[test]
    fn no_estimate_until_the_velocity_varies() {
        let mut e = LagEstimate::new(1);
        for _ in 0..100 {
            e.add(0.99, &[0.01], &[0.0], &[0.2]);
        }
        assert_eq!(
            e.value(),
            None,
            "a constant velocity tells no lag from an offset"
        );
    }
}
