//! A sensor that dies while pressing (`Controller::set_sensor_valid`): the
//! hold keeps the tool where it is, at every floor stiffness, and the
//! no-jump rule holds through the loss and the recovery; a loss in free
//! motion or during a twist stops the tool.
#![allow(clippy::unwrap_used)]

mod common;

use common::{Floor, NoJump, UR10};
use fdcc::spatial::Vec3;
use fdcc::{Controller, Params, Transform};

const PERIOD: f64 = 0.008;
/// The floor is this far ahead of the tool.
const GAP: f64 = 0.002;

/// A cell: the UR10 one cycle behind its command, on a floor of stiffness
/// `k`, every update checked against the no-jump rule.
struct Cell {
    floor: Floor,
    k: f64,
    c: Controller,
    q: Vec<f64>,
    rule: NoJump,
}

impl Cell {
    fn new(p: &Params, k: f64) -> Self {
        let c = UR10.controller(p);
        let rule = NoJump::new(&c);
        Self {
            floor: Floor::new(),
            k,
            c,
            q: UR10.q0.to_vec(),
            rule,
        }
    }

    /// `n` updates, the sensor read (`live`) or dead (zeros, as a silent
    /// topic gives); the deepest the tool went and the last normal force.
    fn run(&mut self, n: usize, live: bool) -> (f64, f64) {
        let mut deepest = f64::NEG_INFINITY;
        let mut normal = 0.0;
        for _ in 0..n {
            let (reading, f) = self.floor.reading(&self.q, self.k, GAP);
            normal = f;
            let given = if live { reading } else { [0.0; 6] };
            self.c.update(&self.q, &given, PERIOD).unwrap();
            self.rule.check(&self.c, &self.q, PERIOD).unwrap();
            self.q.copy_from_slice(self.c.q_command());
            deepest = deepest.max(self.floor.depth(&self.q));
        }
        (deepest, normal)
    }

    fn depth(&mut self) -> f64 {
        self.floor.depth(&self.q)
    }
}

/// The force controller presses 10 N; after 4 s the sensor dies. The tool
/// goes at most 0.5 mm further in the next 3 s, from 1e4 to 1e6 N/m (the
/// force it keeps pressing with is the floor's at that depth); without the
/// hold, the target wrench would push on unopposed.
#[test]
fn a_sensor_lost_while_pressing_holds_the_tool_where_it_is() {
    for k in [1e4, 1e5, 1e6] {
        for exact in [false, true] {
            let p = Params {
                exact_force_control: exact,
                ..Params::default()
            }
            .force_control();
            let mut cell = Cell::new(&p, k);
            cell.c
                .set_target_wrench(&[0.0, 0.0, 10.0, 0.0, 0.0, 0.0])
                .unwrap();
            let (_, pressing) = cell.run(500, true);
            assert!((pressing - 10.0).abs() < 1.0, "k {k}: presses {pressing} N");
            let at_loss = cell.depth();
            cell.c.set_sensor_valid(false);
            assert!(cell.c.holding());
            let (deepest, held) = cell.run(375, false);
            let further = deepest - at_loss;
            assert!(
                further < 0.5e-3,
                "k {k}, exact {exact}: {} mm further after the loss",
                further * 1e3
            );
            assert!(held > 5.0, "k {k}: still pressing as it was ({held} N)");
            assert!(cell.c.holding());
        }
    }
}

/// Without the hold (the sensor's zeros taken as true) the same loss drives
/// the tool into the part: the scenario the hold is for.
#[test]
fn without_the_hold_the_target_wrench_pushes_on() {
    let mut cell = Cell::new(&Params::default().force_control(), 1e4);
    cell.c
        .set_target_wrench(&[0.0, 0.0, 10.0, 0.0, 0.0, 0.0])
        .unwrap();
    cell.run(500, true);
    let at_loss = cell.depth();
    let (deepest, _) = cell.run(375, false);
    assert!(deepest - at_loss > 5e-3, "{} mm", (deepest - at_loss) * 1e3);
}

/// A compliance controller pressing with its spring (the target 5 mm below
/// the floor) holds as well.
#[test]
fn a_spring_press_holds_too() {
    for k in [1e4, 1e5, 1e6] {
        let mut cell = Cell::new(&Params::default(), k);
        let start = cell.c.state().pose;
        let z = start.rot.column(2).into_owned();
        let below = Transform::new(start.rot, start.pos + z * (GAP + 0.005));
        cell.c.set_target_pose(&below).unwrap();
        let (_, pressing) = cell.run(500, true);
        assert!(pressing > 1.0, "k {k}: {pressing} N");
        let at_loss = cell.depth();
        cell.c.set_sensor_valid(false);
        let (deepest, held) = cell.run(375, false);
        assert!(
            deepest - at_loss < 0.5e-3,
            "k {k}: {} mm further",
            (deepest - at_loss) * 1e3
        );
        assert!(
            (held - pressing).abs() < 0.2 * pressing,
            "k {k}: {held} N against {pressing} N"
        );
    }
}

/// The sensor back alone does not end the hold; the first target set then
/// does, without a jump (every update is checked), and the press resumes.
#[test]
fn the_hold_ends_at_the_first_target_set_with_the_sensor_back() {
    for k in [1e4, 1e6] {
        let mut cell = Cell::new(&Params::default().force_control(), k);
        let press = [0.0, 0.0, 10.0, 0.0, 0.0, 0.0];
        cell.c.set_target_wrench(&press).unwrap();
        cell.run(500, true);
        cell.c.set_sensor_valid(false);
        cell.c.set_target_wrench(&press).unwrap();
        assert!(cell.c.holding(), "a target while the sensor is lost");
        cell.run(125, false);
        cell.c.set_sensor_valid(true);
        cell.run(50, true);
        assert!(cell.c.holding(), "the sensor back alone");
        cell.c.set_target_wrench(&press).unwrap();
        assert!(!cell.c.holding());
        let (_, resumed) = cell.run(500, true);
        assert!(
            (resumed - 10.0).abs() < 1.0,
            "k {k}: {resumed} N after the hold"
        );
    }
}

/// In free motion (a 20 N push through the air) a loss stops the tool: the
/// push fades over `sensor_loss/fade_time`, the damper brakes, and it
/// comes to rest a few millimetres on.
#[test]
fn a_loss_in_free_motion_stops_the_tool() {
    let p = Params::default().force_control();
    let mut cell = Cell::new(&p, 0.0);
    cell.c
        .set_target_wrench(&[20.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    cell.run(125, true);
    let speed = cell.c.state().twist.fixed_rows::<3>(0).norm();
    assert!(speed > 0.03, "moving: {speed} m/s");
    let at_loss = cell.c.state().pose.pos;
    cell.c.set_sensor_valid(false);
    cell.run(250, false);
    let state = cell.c.state();
    let speed_after = state.twist.fixed_rows::<3>(0).norm();
    assert!(speed_after < 1e-4, "at rest: {speed_after} m/s");
    let travel = (state.pose.pos - at_loss).norm();
    // A first-order stop `tau v' + v = F(t) / d` under a push fading
    // linearly over T travels `v (T / 2 + tau)`, tau = m / d with the
    // apparent mass m (1 + p) / p = 2 kg; 10 % for the links and the arm.
    let tau = 2.0 * p.end_effector_mass / p.damping[0];
    let bound = 1.1 * speed * (0.5 * p.sensor_loss_fade_time + tau);
    assert!(
        travel < bound,
        "{} mm on (bound {} mm)",
        travel * 1e3,
        bound * 1e3
    );
}

/// A target twist stops at the loss, and the tool with it.
#[test]
fn a_loss_during_a_twist_stops_it() {
    let mut cell = Cell::new(&Params::default(), 0.0);
    for _ in 0..100 {
        cell.c
            .set_target_twist(&[0.05, 0.0, 0.0, 0.0, 0.0, 0.0], false)
            .unwrap();
        cell.run(1, true);
    }
    cell.c.set_sensor_valid(false);
    let at_loss = cell.c.state().pose.pos;
    let target_at_loss = *cell.c.target_pose();
    // The stream goes on; while the sensor is lost it moves nothing, the
    // target included (else it would pull once the hold is over).
    for _ in 0..250 {
        cell.c
            .set_target_twist(&[0.05, 0.0, 0.0, 0.0, 0.0, 0.0], false)
            .unwrap();
        cell.run(1, false);
    }
    let state = cell.c.state();
    let travel = (state.pose.pos - at_loss).norm();
    assert!(travel < 5e-3, "{} mm on", travel * 1e3);
    assert!(state.twist.fixed_rows::<3>(0).norm() < 1e-4);
    assert_eq!(
        cell.c.target_pose().pos,
        target_at_loss.pos,
        "the twist moved the target while holding"
    );
}

/// A tare while the sensor is lost keeps the old zero: the last good
/// reading (a press, maybe) is no zero.
#[test]
fn a_tare_while_the_sensor_is_lost_keeps_the_zero() {
    let push = [0.0, 0.0, 10.0, 0.0, 0.0, 0.0];
    let mut c = UR10.controller(&Params::default());
    c.update(UR10.q0, &push, PERIOD).unwrap();
    c.set_sensor_valid(false);
    c.tare();
    c.set_sensor_valid(true);
    c.set_target_pose(&c.state().pose).unwrap();
    c.update(UR10.q0, &push, PERIOD).unwrap();
    let sensed = c.state().sensor_wrench;
    assert!(
        (sensed.fixed_rows::<3>(0).norm() - 10.0).abs() < 1e-9,
        "{sensed:?}"
    );
}

/// While the sensor is lost, a NaN reading is no error; the same reading
/// with the sensor valid is rejected as ever.
#[test]
fn a_lost_sensors_readings_are_not_used() {
    let mut c = UR10.controller(&Params::default());
    let nan = [f64::NAN; 6];
    assert!(c.update(UR10.q0, &nan, PERIOD).is_err());
    c.set_sensor_valid(false);
    c.update(UR10.q0, &nan, PERIOD).unwrap();
    assert!(c.q_command().iter().all(|x| x.is_finite()));
}

/// Without a loss nothing changes: free motion with the sensor said valid
/// is the same bit for bit as without a word.
#[test]
fn a_valid_sensor_changes_nothing() {
    let run = |say: bool| {
        let mut c = UR10.controller(&Params::default());
        let start = c.state().pose;
        c.set_target_pose(&Transform::new(
            start.rot,
            start.pos + Vec3::new(0.05, 0.0, 0.0),
        ))
        .unwrap();
        let mut q = UR10.q0.to_vec();
        let mut out = Vec::new();
        for _ in 0..200 {
            if say {
                c.set_sensor_valid(true);
            }
            c.update(&q, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0], PERIOD)
                .unwrap();
            q.copy_from_slice(c.q_command());
            out.extend_from_slice(&q);
        }
        out
    };
    assert_eq!(run(true), run(false));
}

/// A muted sensor (`set_sensor_muted`) does not act, whatever its reading,
/// its tare and the tool it compensates: the commands are those of a
/// controller that reads nothing. Its readings are still taken: a tare
/// while muted zeroes the real one, and unmuted it acts again.
#[test]
fn a_muted_sensor_reads_but_does_not_act() {
    let p = Params {
        tool_mass: 1.2,
        tool_com: [0.0, 0.01, 0.05],
        ..Params::default()
    };
    let mut muted = UR10.controller(&p);
    let mut blind = UR10.controller(&Params::default());
    let q = UR10.q0.to_vec();
    let push = [4.0, -3.0, 20.0, 0.2, 0.1, -0.3];
    muted.set_sensor_muted(true);
    assert!(muted.sensor_muted());
    muted.update(&q, &push, PERIOD).unwrap();
    muted.tare(); // a bias, and a tool, that a zero reading would turn into a push
    blind.update(&q, &[0.0; 6], PERIOD).unwrap();
    let mut rule = NoJump::new(&muted);
    for k in 0..200 {
        let reading = if k % 2 == 0 { [0.0; 6] } else { push };
        muted.update(&q, &reading, PERIOD).unwrap();
        rule.check(&muted, &q, PERIOD).unwrap();
        blind.update(&q, &[0.0; 6], PERIOD).unwrap();
        for (a, b) in muted.q_command().iter().zip(blind.q_command()) {
            assert!((a - b).abs() < 1e-12, "update {k}: {a} against {b}");
        }
    }
    // A tare while muted takes the real reading: unmuted, the same reading
    // is the zero, and another one acts.
    muted.update(&q, &push, PERIOD).unwrap();
    muted.tare();
    muted.set_sensor_muted(false);
    let before = muted.q_command().to_vec();
    muted.update(&q, &push, PERIOD).unwrap();
    let still: f64 = muted
        .q_command()
        .iter()
        .zip(&before)
        .map(|(a, b)| (a - b).abs())
        .sum();
    assert!(still < 1e-9, "the tared reading moved it by {still}");
    for _ in 0..20 {
        muted
            .update(&q, &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], PERIOD)
            .unwrap();
    }
    let moved: f64 = muted
        .q_command()
        .iter()
        .zip(&before)
        .map(|(a, b)| (a - b).abs())
        .sum();
    assert!(
        moved > 1e-4,
        "unmuted, a reading that is not the zero acts ({moved})"
    );
}
