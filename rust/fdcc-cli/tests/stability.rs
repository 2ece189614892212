//! `fdcc stability` (`fdcc_cli::stability`): the judge on traces whose
//! verdict is known, and the quick map: with the stabilizer every press up
//! to 1e6 N/m and two cycles of dead time settles, on both robot models
//! and rates, touching as early as without it; without it some bounce.
#![allow(clippy::unwrap_used)]

use fdcc_cli::robots;
use fdcc_cli::stability::{self, Law, Press, RobotModel, TARGET, Verdict, judge, run};

fn trace(f: impl Fn(f64) -> f64) -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = (1..=1000).map(|k| k as f64 * 0.002).collect();
    let f = t.iter().map(|t| f(*t)).collect();
    (t, f)
}

#[test]
fn the_judge_tells_settling_ringing_and_bouncing_apart() {
    // Touch at 0.5 s, an exponential approach to 20 N with 0.05 s.
    let (t, f) = trace(|t| {
        if t < 0.5 {
            0.0
        } else {
            20.0 * (1.0 - (-(t - 0.5) / 0.05).exp())
        }
    });
    let v = judge(&t, &f, 20.0);
    assert_eq!(v.class(), "settled");
    // Over 1 N after ln(20/19) time constants, within 10 % after ln(10).
    let touch = 0.5 + 0.05 * (20.0f64 / 19.0).ln();
    let inside = 0.5 + 0.05 * 10f64.ln();
    let t0 = v.touch.unwrap();
    assert!(t0 >= touch && t0 < touch + 0.002, "{v:?}");
    assert!((t0 + v.settled.unwrap() - inside).abs() <= 0.002, "{v:?}");
    assert!(v.peak <= 20.0 && !v.lost);
    // Ringing around the target by 5 N, never leaving contact.
    let (t, f) = trace(|t| {
        if t < 0.5 {
            0.0
        } else {
            20.0 + 5.0 * (60.0 * t).sin()
        }
    });
    let v = judge(&t, &f, 20.0);
    assert_eq!((v.class(), v.lost), ("rings", false));
    assert!((v.ripple - 10.0).abs() < 0.1, "{v:?}");
    // Off the surface every 0.1 s.
    let (t, f) = trace(|t| {
        if t < 0.5 {
            0.0
        } else {
            (60.0 * (62.8 * t).sin()).max(0.0)
        }
    });
    assert_eq!(judge(&t, &f, 20.0).class(), "bounces");
    let (t, f) = trace(|_| 0.0);
    assert_eq!(
        judge(&t, &f, 20.0),
        Verdict {
            touch: None,
            lost: false,
            settled: None,
            peak: 0.0,
            ripple: 0.0
        }
    );
}

#[test]
fn the_stabilizer_settles_every_quick_cell_and_without_it_some_bounce() {
    let dir = std::env::temp_dir().join(format!("fdcc-stability-{}", std::process::id()));
    let rep = stability::report(
        &robots::ur10_tool_down(),
        &fdcc::Params::default(),
        None,
        true,
        stability::STIFF_SERVO,
        &dir,
        &|_| {},
    )
    .unwrap();
    for name in [
        "stability_map.csv",
        "stability_map.png",
        "stability_map.svg",
        "tool_map.png",
        "stability.md",
    ] {
        let len = std::fs::metadata(dir.join(name))
            .map(|m| m.len())
            .unwrap_or(0);
        assert!(len > 500, "{name}: {len} bytes");
    }
    let on: Vec<_> = rep
        .surface
        .iter()
        .filter(|c| c.law == "FDCC, stabilizer on")
        .collect();
    let off: Vec<_> = rep
        .surface
        .iter()
        .filter(|c| c.law == "FDCC, stabilizer off")
        .collect();
    assert_eq!(on.len(), 24);
    for c in &on {
        assert_eq!(c.verdict.class(), "settled", "{c:?}");
        let twin = off
            .iter()
            .find(|o| {
                o.model == c.model
                    && o.rate == c.rate
                    && o.delay == c.delay
                    && o.stiffness == c.stiffness
            })
            .unwrap();
        assert!(
            c.verdict.touch.unwrap() <= twin.verdict.touch.unwrap() + 1e-9,
            "{c:?} vs {twin:?}"
        );
    }
    assert!(
        off.iter()
            .filter(|c| c.verdict.class() == "bounces")
            .count()
            >= 6,
        "without the stabilizer the stiff cells bounce"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// One press of the map's (a 20 N press from the map's gap, 1.5 s) on a
/// surface of `stiffness` by `model` at `rate` behind `delay` cycles,
/// judged, the stabilizer `on` or off; default parameters with exact force
/// control, as the map presses.
fn press_verdict(model: RobotModel, rate: f64, delay: usize, stiffness: f64, on: bool) -> Verdict {
    let press = Press::on_surface(model, rate, delay, stiffness, 1.5);
    let p = fdcc::Params {
        stabilizer_enabled: on,
        exact_force_control: true,
        ..fdcc::Params::default()
    };
    let tr = run(&robots::ur10_tool_down(), &Law::Fdcc(Box::new(p)), &press).unwrap();
    judge(&tr.t, &tr.force, TARGET)
}

/// A compliant joint servo (2e4 N m/rad) in the plant, default
/// parameters: with the stabilizer each press settles no later than
/// without it (a cycle and 50 ms of slack, docs/contact.md's rule). These
/// cells never settled with it before the servo's deflection was taken
/// from the arm at rest: the approach's lag share, left in the deflection
/// the press was measured from, hid the servo's compliance, and the
/// stabilizer damped the soft loop as if the surface were all there was
/// (a scale of 138 on 1e6 N/m).
#[test]
fn a_compliant_servo_is_not_damped_as_if_it_were_stiff() {
    for (rate, delay, stiffness) in [(125.0, 0, 1e6), (125.0, 0, 1e7), (500.0, 2, 1e7)] {
        let cell = format!("{rate} Hz, {delay} cycles, {stiffness:e} N/m");
        let settled = |on: bool| {
            let v = press_verdict(RobotModel::Servo(2e4), rate, delay, stiffness, on);
            assert!(!v.lost, "{cell}, on {on}: {v:?}");
            v.settled
                .unwrap_or_else(|| panic!("{cell}, on {on}: {v:?}"))
        };
        let (off, on) = (settled(false), settled(true));
        assert!(
            on <= off + 1.0 / rate + 0.05,
            "{cell}: settled in {on} s, off {off} s"
        );
    }
}

/// A robot that trails its command through a first-order lag hits a stiff
/// surface with the motion commanded but not yet made: with the
/// stabilizer that first peak is no more than a tenth higher than without
/// it (docs/contact.md, "The first impact"), and the press still settles
/// (without it the tool bounces off). Cells where the raised damping alone
/// hit 10 to 42 % harder than the user's damping, which retreats at once.
#[test]
fn a_lag_robots_first_impact_is_no_harder_with_the_stabilizer() {
    for (lag, stiffness) in [(0.005, 3e6), (0.005, 1e7), (0.01, 3e6), (0.01, 1e7)] {
        let verdict = |on: bool| press_verdict(RobotModel::Lag(lag), 500.0, 0, stiffness, on);
        let (off, on) = (verdict(false), verdict(true));
        let cell = format!("{lag} s lag, {stiffness:e} N/m");
        assert!(
            on.peak <= 1.1 * off.peak,
            "{cell}: peak {} N, off {} N",
            on.peak,
            off.peak
        );
        assert!(!on.lost && on.settled.is_some(), "{cell}: {on:?}");
    }
}

/// `fdcc stability --servo` sets the servo rows' joint loops (the map
/// names them) and rejects a gain that is no gain.
#[test]
fn the_servo_rows_take_the_gain_asked_for() {
    let exe = env!("CARGO_BIN_EXE_fdcc");
    let dir = std::env::temp_dir().join(format!("fdcc-stability-servo-{}", std::process::id()));
    let status = std::process::Command::new(exe)
        .args(["stability", "--quick", "--servo", "2e4", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(status.status.success(), "{status:?}");
    let svg = std::fs::read_to_string(dir.join("stability_map.svg")).unwrap();
    assert!(svg.contains("servo 2e4 N m/rad"), "the rows name the gain");
    assert!(!svg.contains("servo 1e6 N m/rad"), "and no other");
    let csv = std::fs::read_to_string(dir.join("stability_map.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.ends_with(",servo gain [N m/rad] (0: a lag)"),
        "{header}"
    );
    assert!(
        csv.lines()
            .skip(1)
            .all(|l| l.ends_with(",0.000000000") || l.ends_with(",20000.000000000")),
        "each row names its gain, a lag's 0"
    );
    std::fs::remove_dir_all(&dir).ok();
    for bad in ["0", "nan", "inf"] {
        let out = std::process::Command::new(exe)
            .args(["stability", "--quick", "--servo", bad, "--out"])
            .arg(&dir)
            .output()
            .unwrap();
        assert!(!dir.exists(), "--servo {bad}: a map was written");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "--servo {bad} accepted");
        assert!(
            err.contains("--servo must be a finite gain > 0"),
            "--servo {bad}: {err}"
        );
    }
}
