//! The paper's experiments in simulation: every criterion of the paper's experiments (Section V) on
//! the experiments' own data, and the report files (CSV, PNG, SVG,
//! summary.md) exist, have the expected size and are not blank.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

use std::path::PathBuf;
use std::sync::OnceLock;

use fdcc_cli::cell::CellOptions;
use fdcc_cli::experiments::{Outcome, Table, high_frequency_share};
use fdcc_cli::run::{Experiment, Report, run};
use fdcc_cli::{robots, sim};

fn out_dir() -> PathBuf {
    std::env::temp_dir().join(format!("fdcc-report-test-{}", std::process::id()))
}

/// One full run shared by the tests (it takes well under a second).
fn report() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| {
        run(
            &Experiment::ALL,
            &fdcc::Params::default(),
            &CellOptions::default(),
            &robots::all(),
            &out_dir(),
            &|_| {},
        )
        .unwrap()
    })
}

fn table(name: &str) -> &'static Table {
    report()
        .outcomes
        .iter()
        .flat_map(|o: &Outcome| o.tables.iter())
        .find(|(n, _)| n == name)
        .map(|(_, t)| t)
        .unwrap_or_else(|| panic!("no table {name}"))
}

fn window(t: &Table, column: &str, from: f64, to: f64) -> Vec<f64> {
    t.column("t [s]")
        .into_iter()
        .zip(t.column(column))
        .filter(|(t, _)| *t >= from && *t <= to)
        .map(|(_, v)| v)
        .collect()
}

#[test]
fn every_criterion_passes() {
    let failed: Vec<String> = report()
        .metrics
        .iter()
        .filter(|m| !m.pass)
        .map(|m| format!("{} {} {}: {}", m.experiment, m.robot, m.metric, m.measured))
        .collect();
    assert!(failed.is_empty(), "failed criteria: {failed:#?}");
    assert!(report().metrics.len() >= 20);
}

#[test]
fn steps_reach_95_percent_without_overshoot_or_cross_talk() {
    for robot in ["ur10", "lwa4p", "kr16"] {
        let t = table(&format!("fig9_steps_{robot}"));
        for (axis, name) in ["x [mm]", "y [mm]", "z [mm]"].iter().enumerate() {
            let t0 = 4.0 * axis as f64;
            let along = window(t, name, t0 + 1e-6, t0 + 4.0);
            assert!(
                *along.last().unwrap() >= 47.5,
                "{robot} {name}: reached {}",
                along.last().unwrap()
            );
            assert!(along.iter().all(|v| *v < 50.5), "{robot} {name}: overshoot");
            for (other, oname) in ["x [mm]", "y [mm]", "z [mm]"]
                .iter()
                .enumerate()
                .filter(|(o, _)| *o != axis)
            {
                let expected = if other < axis { 50.0 } else { 0.0 };
                let cross = window(t, oname, t0 + 1e-6, t0 + 4.0)
                    .iter()
                    .fold(0.0_f64, |m, v| m.max((v - expected).abs()));
                // The previous step may still be settling in (its last 0.3 %).
                assert!(cross < 2.0, "{robot} step {name}: {oname} moved {cross} mm");
            }
        }
    }
}

#[test]
fn force_control_settles_at_the_target_force() {
    let exact = window(table("fig8_force_exact"), "normal force [N]", 12.0, 14.0);
    let mean = exact.iter().sum::<f64>() / exact.len() as f64;
    assert!((mean - 20.0).abs() <= 0.2, "exact force control: {mean} N");
    let plain = table("fig8_force_plain");
    let force = window(plain, "normal force [N]", 12.0, 14.0);
    let gap = window(plain, "gap [mm]", 12.0, 14.0);
    let (f, g) = (
        force.iter().sum::<f64>() / force.len() as f64,
        gap.iter().sum::<f64>() / gap.len() as f64 * 1e-3,
    );
    // Section II-C: the spring (500 N/m) pulls back towards the target 5 mm above.
    let explained = 20.0 - 500.0 * (0.005 - g);
    assert!(
        (f - explained).abs() < 0.5,
        "plain: {f} N, spring explains {explained} N"
    );
    assert!(
        f < 19.0,
        "the spring offset must be visible without exact force control"
    );
    let slid = window(plain, "distance [mm]", 12.0, 14.0);
    assert!(*slid.last().unwrap() > 180.0);
}

#[test]
fn shaking_gives_smooth_motion() {
    let t = table("fig7_shaking");
    let rate = 83.3;
    for (force, motion) in [
        ("Fx [N]", "x [mm]"),
        ("Fy [N]", "y [mm]"),
        ("Fz [N]", "z [mm]"),
    ] {
        let f = high_frequency_share(&t.column(force), rate, 5.0);
        let m = high_frequency_share(&t.column(motion), rate, 5.0);
        assert!(f > 0.01, "the input must be noisy ({f})");
        assert!(
            m < 0.05 * f,
            "{motion}: {m} of its variance above 5 Hz vs {f} of the force's"
        );
    }
    let acc = t.column("acceleration [m/s^2]");
    assert!(
        acc.iter().all(|a| a.is_finite() && *a < 10.0),
        "commanded acceleration bounded"
    );
}

#[test]
fn singularity_keeps_joint_velocities_bounded_and_the_arm_unflipped() {
    let t = table("fig10_singularity");
    let model = robots::lwa4p().model().unwrap();
    for (i, joint) in model.joints().iter().enumerate() {
        let qd = t.column(&format!("qd{} [rad/s]", i + 1));
        assert!(
            qd.iter()
                .all(|v| v.is_finite() && v.abs() < 0.8 * joint.max_velocity),
            "joint {}",
            i + 1
        );
    }
    let elbow = t.column("q3 [rad]");
    assert!(
        elbow.last().unwrap().abs() < 0.05,
        "the arm ends stretched (singular)"
    );
    assert!(
        elbow.iter().all(|q| *q > -0.05),
        "the elbow never flips through the singularity"
    );
}

#[test]
fn a_pushed_elbow_stays_without_the_posture_spring_and_returns_with_it() {
    let t = table("redundancy_posture");
    let free = t.column("posture error free [rad]");
    let sprung = t.column("posture error spring [rad]");
    let push_end = window(t, "posture error spring [rad]", 1.4, 1.5);
    assert!(
        push_end.iter().all(|e| *e > 0.2),
        "the hand pushed the elbow away"
    );
    assert!(
        *free.last().unwrap() > 0.25,
        "without the spring the elbow stays pushed"
    );
    assert!(*sprung.last().unwrap() < 1e-3, "with it the elbow returns");
    // Mostly within a second of the release (time constant 0.2 s).
    assert!(
        window(t, "posture error spring [rad]", 2.6, 2.7)
            .iter()
            .all(|e| *e < 0.01)
    );
    // The stiff spring: back within 0.1 s of the release (the joints'
    // velocity limits set the pace), the tool as still.
    let stiff = t.column("posture error stiff spring [rad]");
    assert!(*stiff.last().unwrap() < 1e-3, "with a stiff spring too");
    assert!(
        window(t, "posture error stiff spring [rad]", 1.7, 1.8)
            .iter()
            .all(|e| *e < 1e-3),
        "the stiff spring returns the elbow at once"
    );
    for column in [
        "tool error spring [mm]",
        "tool rotation error spring [mrad]",
        "tool error stiff spring [mm]",
        "tool rotation error stiff spring [mrad]",
    ] {
        // 0.1 mm / 0.1 mrad is the criterion; 0.02 guards the
        // compensation (6 um / 3 urad measured, 60 um / 120 urad without
        // the discrete curvature).
        let worst = t.column(column).iter().fold(0.0_f64, |m, v| m.max(*v));
        assert!(worst < 0.02, "{column}: {worst}");
    }
}

#[test]
fn report_files_exist_have_size_and_are_not_blank() {
    let rep = report();
    let dir = out_dir();
    for stem in [
        "fig9_steps",
        "fig8_force",
        "fig7_shaking",
        "fig10_singularity",
        "redundancy_posture",
    ] {
        let png = dir.join(format!("{stem}.png"));
        let img = image::open(&png).unwrap().to_rgb8();
        assert_eq!(img.width(), 1200, "{stem}");
        assert!(img.height() >= 400, "{stem}");
        // Not blank: many pixels are not white, and several colours appear.
        let mut colours = std::collections::HashSet::new();
        let ink = img
            .pixels()
            .filter(|p| p.0 != [255, 255, 255])
            .inspect(|p| {
                colours.insert(p.0);
            });
        let ink = ink.count();
        assert!(ink > 20_000, "{stem}: only {ink} drawn pixels");
        assert!(colours.len() > 20, "{stem}: {} colours", colours.len());
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
        assert!(
            svg.len() > 20_000 && svg.contains("<polyline") && svg.contains("time [s]"),
            "{stem}.svg"
        );
    }
    let csv = std::fs::read_to_string(dir.join("fig9_steps_ur10.csv")).unwrap();
    assert!(csv.starts_with("t [s],x [mm],y [mm],z [mm]"));
    assert!(csv.lines().count() > 1000);
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(summary.contains("| experiment | robot | metric | paper | measured | result |"));
    assert!(summary.contains("![fig9_steps.png](fig9_steps.png)"));
    assert_eq!(summary.matches("| pass |").count(), rep.metrics.len());
}

#[test]
fn the_noise_model_has_the_requested_amplitude() {
    let mut rng = sim::Rng::new(1);
    for (cutoff, dt) in [(1.5, 0.012), (3.0, 0.01), (12.0, 0.008)] {
        let mut noise = sim::BandLimitedNoise::new(cutoff, 2.0);
        let samples: Vec<f64> = (0..200_000).map(|_| noise.next(dt, &mut rng).x).collect();
        let var = samples.iter().map(|v| v * v).sum::<f64>() / samples.len() as f64;
        assert!(
            (var.sqrt() - 2.0).abs() < 0.1,
            "cutoff {cutoff}: std {}",
            var.sqrt()
        );
    }
}

#[test]
fn the_program_runs_and_checks_urdfs() {
    let exe = env!("CARGO_BIN_EXE_fdcc");
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let out = std::process::Command::new(exe)
        .args([
            "check-urdf",
            &format!("{root}/robots/kr16.urdf"),
            "--tip",
            "tcp",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(
        text.contains("chain base_link -> tcp, 6 moving joints")
            && text.contains("joint_a1")
            && text.contains("sensor_link"),
        "{text}"
    );
    let bad = std::process::Command::new(exe)
        .args(["check-urdf", &format!("{root}/README.md")])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("malformed URDF"));
    // A YAML with the ROS names drives the simulation.
    let dir = out_dir().join("yaml");
    std::fs::create_dir_all(&dir).unwrap();
    let yaml = dir.join("params.yaml");
    std::fs::write(
        &yaml,
        "stiffness: {trans_x: 800, trans_y: 800, trans_z: 800}\nbogus: 1\n",
    )
    .unwrap();
    let run = std::process::Command::new(exe)
        .args([
            "steps",
            "--params",
            yaml.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&run.stderr).contains("unknown parameter `bogus`"));
}

/// Each subcommand's --help offers only the options it uses.
#[test]
fn each_subcommand_offers_only_its_options() {
    let exe = env!("CARGO_BIN_EXE_fdcc");
    let help = |args: &[&str]| {
        let out = std::process::Command::new(exe).args(args).output().unwrap();
        assert!(out.status.success(), "{args:?}");
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let experiment = [
        "--out",
        "--params",
        "--controller",
        "--robot",
        "--rate",
        "--lag",
        "--delay",
        "--sensor",
    ];
    for (command, has, lacks) in [
        (
            "steps",
            &experiment[..],
            &["--update-docs", "--gravity"][..],
        ),
        (
            "migrate-fzi",
            &["--rate", "--robot", "--q0", "--controller", "--output"][..],
            &["--lag", "--delay", "--out ", "--params", "--sensor"][..],
        ),
        (
            "check-urdf",
            &["--base", "--tip"][..],
            &["--robot", "--rate", "--lag", "--params"][..],
        ),
        (
            "params",
            &["--update-docs"][..],
            &["--robot", "--out ", "--params"][..],
        ),
    ] {
        let text = help(&[command, "--help"]);
        for option in has {
            assert!(
                text.contains(option),
                "{command} --help lacks {option}:\n{text}"
            );
        }
        for option in lacks {
            assert!(
                !text.contains(option),
                "{command} --help offers {option}:\n{text}"
            );
        }
    }
    // The experiments' options still work without a subcommand.
    assert!(help(&["--help"]).contains("--lag"));
    let table = help(&["params"]);
    assert!(table.contains("| `workspace/enabled` |"), "{table}");
}
