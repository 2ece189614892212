//! The layers above the engine stay as docs/architecture.md draws them
//! ("Layers", "The layers above the engine"): the bridge (cpp/fdcc_bridge)
//! includes nothing but fdcc's headers, its own and the standard library,
//! and no file of the bridge, of the ROS adapters or of the two bindings
//! grows past its length.

use std::fs;
use std::path::{Path, PathBuf};

/// The bridge's files, and each ROS adapter file but the listed ones.
const MAX_BRIDGE_LINES: usize = 400;
const MAX_ROS_LINES: usize = 400;
/// ROS files allowed longer (none).
const ROS_EXCEPTIONS: [(&str, usize); 0] = [];
/// The C ABI's and Python's files (`fdcc-capi/src/model.rs` is the
/// longest).
const MAX_BINDING_LINES: usize = 700;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn files(dir: &Path, extensions: &[&str], out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("the source tree").path();
        if path.is_dir() {
            files(&path, extensions, out);
        } else if path
            .extension()
            .is_some_and(|e| extensions.iter().any(|x| e == *x))
        {
            out.push(path);
        }
    }
}

fn of(dir: &str, extensions: &[&str]) -> Vec<PathBuf> {
    let mut out = Vec::new();
    files(&repo().join(dir), extensions, &mut out);
    out.sort();
    assert!(!out.is_empty(), "nothing found in {dir}");
    out
}

fn lines(f: &Path) -> usize {
    fs::read_to_string(f)
        .expect("the source tree")
        .lines()
        .count()
}

/// Whether an `#include` line's header is one the bridge may use: fdcc's
/// (`<fdcc/...>`), its own, or a standard one (`<name>`, no directory, no
/// extension).
fn allowed_include(line: &str) -> bool {
    let header = line.trim_start_matches("#include").trim();
    let name = header.trim_matches(|c| c == '<' || c == '>' || c == '"');
    name.starts_with("fdcc/")
        || name.starts_with("fdcc_bridge/")
        || (header.starts_with('<') && name.chars().all(|c| c.is_ascii_lowercase() || c == '_'))
}

#[test]
fn the_bridge_includes_no_framework_header() {
    let mut foreign = Vec::new();
    for f in of("cpp/fdcc_bridge", &["h", "hpp", "cpp"]) {
        let text = fs::read_to_string(&f).expect("the source tree");
        for line in text
            .lines()
            .filter(|l| l.trim_start().starts_with("#include"))
        {
            if !allowed_include(line.trim()) {
                foreign.push(format!("{}: {line}", f.display()));
            }
        }
    }
    assert!(foreign.is_empty(), "the bridge includes {foreign:#?}");
}

#[test]
fn the_include_check_sees_a_ros_header() {
    assert!(allowed_include("#include <fdcc/fdcc.hpp>"));
    assert!(allowed_include("#include \"fdcc_bridge/mailbox.h\""));
    assert!(allowed_include("#include <atomic>"));
    assert!(!allowed_include("#include <ros/time.h>"));
    assert!(!allowed_include("#include <tf2/LinearMath/Transform.h>"));
    assert!(!allowed_include("#include \"fdcc_controllers/config.h\""));
    assert!(!allowed_include("#include <rclcpp/rclcpp.hpp>"));
}

#[test]
fn no_file_above_the_engine_grows_past_its_length() {
    let mut long = Vec::new();
    for f in of("cpp/fdcc_bridge", &["h", "cpp"]) {
        if lines(&f) > MAX_BRIDGE_LINES {
            long.push(format!(
                "{}: {} > {MAX_BRIDGE_LINES}",
                f.display(),
                lines(&f)
            ));
        }
    }
    for f in of("cpp/fdcc_controllers", &["h", "cpp"]) {
        let name = f
            .file_name()
            .expect("a file")
            .to_string_lossy()
            .into_owned();
        let max = ROS_EXCEPTIONS
            .iter()
            .find(|(n, _)| *n == name)
            .map_or(MAX_ROS_LINES, |(_, m)| *m);
        if lines(&f) > max {
            long.push(format!("{}: {} > {max}", f.display(), lines(&f)));
        }
    }
    for dir in ["rust/fdcc-capi/src", "rust/fdcc-py/src"] {
        for f in of(dir, &["rs"]) {
            if lines(&f) > MAX_BINDING_LINES {
                long.push(format!(
                    "{}: {} > {MAX_BINDING_LINES}",
                    f.display(),
                    lines(&f)
                ));
            }
        }
    }
    assert!(long.is_empty(), "files too long: {long:#?}");
}
