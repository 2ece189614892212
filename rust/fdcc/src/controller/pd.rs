//! Stage 6 of the step: the PD controller on the net wrench (eq. 13), and
//! the state of its D term.
//!
//! `F_c = k_p F_net + k_d dF_net/dt` per axis of the compliance frame, with
//! `F_net = E - M xdd`: `E` is everything the stages before formed and `M =
//! I + dt K` collects the inertia wrench `F_in` (eq. 4) and the damper's
//! implicit share. The `xdd`-dependent part is solved together with the
//! dynamics (docs/architecture.md, "Implicit terms"): with a backward
//! difference for its derivative, it is the inertia `(k_p + k_d / dt) M`
//! added to the end effector (`StepConstants::ee`), plus `(k_d / dt) M
//! xdd_prev` as a known wrench. The derivative of `E` (base axes) is
//! low-pass filtered: sensor noise lives there.

use crate::controller::constants::StepConstants;
use crate::controller::wrenches::scaled;
use crate::spatial::{Mat3, Vec3, Vec6, join, rotate6};

/// The D term's memory, base axes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PdFilter {
    /// `E` at the last step, its filtered rate, and the last step's
    /// classical acceleration of the compliance frame.
    explicit_prev: Option<Vec6>,
    explicit_rate: Vec6,
    acc_prev: Vec6,
}

impl Default for PdFilter {
    fn default() -> Self {
        Self {
            explicit_prev: None,
            explicit_rate: Vec6::zeros(),
            acc_prev: Vec6::zeros(),
        }
    }
}

impl PdFilter {
    /// Forgets the past (a reset, a re-sync, a rejected update).
    pub(crate) fn clear(&mut self) {
        *self = Self::default();
    }

    /// The control wrench `F_c` of eq. 13 without its implicit part, in
    /// compliance axes, for the explicit wrench `explicit_c`, `rt` (`R^T`)
    /// and the known velocity term of the classical acceleration,
    /// `coriolis_c = w x v` (it goes in as a wrench on the implicit
    /// inertia).
    #[inline]
    pub(crate) fn control_wrench(
        &self,
        k: &StepConstants,
        explicit_c: &Vec6,
        rt: &Mat3,
        coriolis_c: &Vec3,
    ) -> Vec6 {
        let mut control_c = scaled(&k.kp, explicit_c);
        if k.has_kd {
            let previous_c = k.ee_c.times(&rotate6(rt, &self.acc_prev));
            control_c +=
                scaled(&k.kd, &rotate6(rt, &self.explicit_rate)) + scaled(&k.kd_dt, &previous_c);
        }
        control_c -= join(&k.implicit_c.lin.component_mul(coriolis_c), &Vec3::zeros());
        control_c
    }

    /// Records the step for the next one's D term: the filtered derivative
    /// of `E` (time constant `filter_time`) and the acceleration (both
    /// given in compliance axes, kept in base axes). Without D gains the
    /// filter rests.
    #[inline]
    pub(crate) fn record(
        &mut self,
        k: &StepConstants,
        filter_time: f64,
        dt: f64,
        rt: &Mat3,
        explicit_c: &Vec6,
        acc_c: &Vec6,
    ) {
        if k.has_kd {
            let r = rt.transpose();
            let explicit = rotate6(&r, explicit_c);
            if let Some(prev) = self.explicit_prev {
                let alpha = dt / (filter_time + dt);
                self.explicit_rate += alpha * ((explicit - prev) / dt - self.explicit_rate);
            }
            self.explicit_prev = Some(explicit);
            self.acc_prev = rotate6(&r, acc_c);
        } else {
            self.explicit_prev = None;
            self.explicit_rate = Vec6::zeros();
        }
    }
}
