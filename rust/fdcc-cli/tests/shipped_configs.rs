//! The configurations we ship (cpp/fdcc_controllers/config) start as the
//! README tells a first run to: the tool's speed and turn rate capped, and
//! the spring's pull, so that a target sent by mistake far away is
//! approached slowly and gently. Every controller namespace of every file
//! is read as the controllers read it (`config::parse`, the schema's keys).
#![allow(clippy::unwrap_used)]

use fdcc_cli::config;

/// The README's first-run caps: (path, the largest value a first run may
/// have; 0 and inf, "no cap", are not allowed).
const FIRST_RUN: [(&str, f64); 4] = [
    ("limits/linear_velocity", 0.1),
    ("limits/angular_velocity", 0.5),
    ("limits/spring_force", 30.0),
    ("limits/spring_torque", 3.0),
];

fn top() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Each controller of a file read by name, as `fdcc tune --controller`
/// and `Params.from_yaml(controller=)` read it, or the file itself.
fn namespaces(text: &str) -> Vec<(String, (fdcc::Params, config::Links))> {
    let names = config::controller_names(text).unwrap();
    if names.is_empty() {
        return vec![("(top level)".to_owned(), config::parse(text).unwrap())];
    }
    names
        .into_iter()
        .map(|n| {
            let read =
                config::parse_controller(text, Some(&n)).unwrap_or_else(|e| panic!("{n}: {e}"));
            (n, read)
        })
        .collect()
}

#[test]
fn every_shipped_configuration_starts_with_the_first_run_caps() {
    let dir = top().join("cpp/fdcc_controllers/config");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|x| x != "yaml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (ns, (p, _)) in namespaces(&text) {
            for (key, cap) in FIRST_RUN {
                let v = p.get(key).unwrap();
                assert!(
                    v > 0.0 && v <= cap,
                    "{} {ns}: {key} = {v}, a first run wants (0, {cap}]",
                    path.display()
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 4, "three controllers and the nodelet: {checked}");
}

/// The README's example configuration is the advice itself.
#[test]
fn the_readme_advises_the_same_caps() {
    let readme = std::fs::read_to_string(top().join("README.md")).unwrap();
    let line = readme
        .lines()
        .find(|l| l.trim_start().starts_with("limits: {"))
        .expect("the README's YAML has a limits line");
    let yaml = line.split('#').next().unwrap();
    let (p, _) = config::parse(yaml.trim()).unwrap();
    for (key, cap) in FIRST_RUN {
        assert_eq!(p.get(key).unwrap(), cap, "{key} in the README: {line}");
    }
}

/// A file of several controllers needs a name; the errors say which exist.
#[test]
fn a_multi_controller_file_is_read_one_controller_at_a_time() {
    let path = top().join("cpp/fdcc_controllers/config/ur10_controllers.yaml");
    let text = std::fs::read_to_string(&path).unwrap();
    let e = config::parse(&text).unwrap_err();
    assert!(
        e.contains("several controllers (cartesian_compliance_controller, cartesian_motion_controller, cartesian_force_controller)"),
        "{e}"
    );
    let e = config::parse_controller(&text, Some("cartesian_complance_controller")).unwrap_err();
    assert!(
        e.contains("no controller `cartesian_complance_controller`"),
        "{e}"
    );
    let (motion, links) =
        config::parse_controller(&text, Some("cartesian_motion_controller")).unwrap();
    assert_eq!((links.tip.as_deref(), links.sensor), (Some("tcp"), None));
    assert_eq!(motion.get("limits/linear_velocity").unwrap(), 0.1);
}

/// `fdcc tune --params FILE --controller NAME` on the shipped file.
#[test]
fn fdcc_tune_takes_one_controller_of_the_shipped_file() {
    let path = top().join("cpp/fdcc_controllers/config/ur10_controllers.yaml");
    let run = |extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_fdcc"))
            .arg("tune")
            .arg("--params")
            .arg(&path)
            .args(extra)
            .output()
            .unwrap()
    };
    let named = run(&["--controller", "cartesian_compliance_controller"]);
    assert!(
        named.status.success(),
        "{}",
        String::from_utf8_lossy(&named.stderr)
    );
    assert!(String::from_utf8_lossy(&named.stdout).contains("| trans_x |"));
    let unnamed = run(&[]);
    assert!(!unnamed.status.success());
    assert!(String::from_utf8_lossy(&unnamed.stderr).contains("several controllers"));
}

/// The presets' URDFs are what robots/generate_driver_urdfs.py writes from
/// the packages' numbers (run in a copy, compared byte for byte).
#[test]
fn the_driver_urdfs_are_what_their_generator_writes() {
    let dir = std::env::temp_dir().join(format!("fdcc-urdfs-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("robots")).unwrap();
    for f in ["generate_urdfs.py", "generate_driver_urdfs.py"] {
        std::fs::copy(top().join("robots").join(f), dir.join("robots").join(f)).unwrap();
    }
    let out = std::process::Command::new("python3")
        .arg("robots/generate_driver_urdfs.py")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in ["ur10e", "ur10_cb3", "kr6r900sixx", "irb120"] {
        let name = format!("robots/{f}.urdf");
        assert_eq!(
            std::fs::read_to_string(dir.join(&name)).unwrap(),
            std::fs::read_to_string(top().join(&name)).unwrap(),
            "{name} differs from what the generator writes"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
