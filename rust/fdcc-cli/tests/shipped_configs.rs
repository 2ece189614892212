//! The configurations we ship (cpp/fdcc_controllers/config) start as the
//! README tells a first run to: the tool's speed and turn rate capped, and
//! the spring's pull, so that a target sent by mistake far away is
//! approached slowly and gently. Every controller namespace of every file
//! is read as the controllers read it (`config::parse`, the schema's keys).
#![allow(clippy::unwrap_used)]

use fdcc_cli::config;
use serde_norway::Value;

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

/// Each controller namespace of a file (a mapping with `type`), or the file
/// itself (a nodelet's private namespace), as YAML text.
fn namespaces(text: &str) -> Vec<(String, String)> {
    let root: Value = serde_norway::from_str(text).unwrap();
    let Value::Mapping(m) = &root else {
        panic!("a YAML mapping")
    };
    let controllers: Vec<(String, String)> = m
        .iter()
        .filter(|(_, v)| v.get("type").is_some())
        .map(|(k, v)| {
            (
                k.as_str().unwrap().to_owned(),
                serde_norway::to_string(v).unwrap(),
            )
        })
        .collect();
    if controllers.is_empty() {
        vec![("(top level)".to_owned(), text.to_owned())]
    } else {
        controllers
    }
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
        for (ns, yaml) in namespaces(&text) {
            let (p, _) =
                config::parse(&yaml).unwrap_or_else(|e| panic!("{} {ns}: {e}", path.display()));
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
