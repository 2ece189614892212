//! The engine's source stays easy to change (docs/architecture.md, "Layout
//! of the engine"): no file over 600 lines, no function over 80, and no
//! import circle between the crate's top-level modules. And it cannot
//! lock or block: no lock, thread, sleep or I/O anywhere in it.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const MAX_FILE_LINES: usize = 600;
const MAX_FUNCTION_LINES: usize = 80;

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("the source tree") {
        let path = entry.expect("the source tree").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn src() -> (PathBuf, Vec<PathBuf>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&root, &mut files);
    files.sort();
    assert!(files.len() > 10, "found only {files:?}");
    (root, files)
}

/// The crate's top-level module a file belongs to (`controller` for
/// `controller/step.rs`, `lib` for `lib.rs`).
fn top_module(root: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(root).expect("the source tree");
    let first = rel
        .components()
        .next()
        .expect("the source tree")
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_owned()
}

/// The functions of a source text longer than `max` lines, by name: from
/// the line that opens `fn` to the line that closes its body (braces
/// counted outside comments and string literals).
fn long_functions(text: &str, max: usize) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut long = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let code = line.split("//").next().expect("the source tree");
        let Some(at) = code.find("fn ") else { continue };
        let before = code[..at].trim();
        let is_item = before.split_whitespace().all(|w| {
            [
                "pub",
                "pub(crate)",
                "pub(super)",
                "const",
                "unsafe",
                "extern",
            ]
            .contains(&w)
        });
        if !is_item || code.trim_end().ends_with(';') {
            continue;
        }
        let name: String = code[at + 3..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let (mut depth, mut opened) = (0i64, false);
        for (j, l) in lines.iter().enumerate().skip(i) {
            let mut in_string = false;
            let mut prev = ' ';
            // Braces in char literals are not blocks.
            let code = l.split("//").next().expect("the source tree");
            for c in code.replace("'{'", "").replace("'}'", "").chars() {
                match c {
                    '"' if prev != '\\' => in_string = !in_string,
                    '{' if !in_string => {
                        depth += 1;
                        opened = true;
                    }
                    '}' if !in_string => depth -= 1,
                    _ => {}
                }
                prev = c;
            }
            if opened && depth == 0 {
                let length = j - i + 1;
                if length > max {
                    long.push((name.clone(), length));
                }
                break;
            }
            if !opened && l.trim_end().ends_with(';') {
                break;
            }
        }
    }
    long
}

#[test]
fn no_file_is_over_600_lines() {
    let (_, files) = src();
    let long: Vec<_> = files
        .iter()
        .map(|f| {
            (
                f,
                fs::read_to_string(f)
                    .expect("the source tree")
                    .lines()
                    .count(),
            )
        })
        .filter(|(_, n)| *n > MAX_FILE_LINES)
        .collect();
    assert!(
        long.is_empty(),
        "files over {MAX_FILE_LINES} lines: {long:?}"
    );
}

#[test]
fn no_function_is_over_80_lines() {
    let (_, files) = src();
    let mut long = Vec::new();
    for f in &files {
        for (name, n) in long_functions(
            &fs::read_to_string(f).expect("the source tree"),
            MAX_FUNCTION_LINES,
        ) {
            long.push(format!("{}: {name} ({n} lines)", f.display()));
        }
    }
    assert!(
        long.is_empty(),
        "functions over {MAX_FUNCTION_LINES} lines: {long:#?}"
    );
}

/// What would let a call lock or block: std's locks and threads, sleeping,
/// I/O, printing. The engine needs none of them, so none may appear.
const BLOCKING: [&str; 17] = [
    "Mutex",
    "RwLock",
    "Condvar",
    "Barrier",
    "OnceLock",
    "LazyLock",
    "thread::",
    "sleep(",
    "std::io",
    "std::fs",
    "std::net",
    "std::process",
    "std::{",
    "print!",
    "println!",
    "dbg!",
    "mpsc",
];

fn blocking_uses(text: &str) -> Vec<&'static str> {
    BLOCKING
        .iter()
        .copied()
        .filter(|w| text.contains(w))
        .collect()
}

#[test]
fn the_engine_has_no_lock_no_thread_no_sleep_and_no_io() {
    let (_, files) = src();
    let found: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let uses = blocking_uses(&fs::read_to_string(f).expect("the source tree"));
            (!uses.is_empty()).then(|| format!("{}: {uses:?}", f.display()))
        })
        .collect();
    assert!(found.is_empty(), "the engine may lock or block: {found:#?}");
    // The check itself.
    assert_eq!(
        blocking_uses("let m = std::sync::Mutex::new(0); std::thread::sleep(d);"),
        ["Mutex", "thread::", "sleep("]
    );
}

#[test]
fn the_length_check_sees_a_long_function() {
    // The check itself: a function of 85 lines is found, one of 80 is not.
    let body = |n: usize| {
        let mut s = String::from("pub(crate) fn f() {\n");
        for _ in 0..n - 2 {
            s.push_str("    let _ = \"{\";\n");
        }
        s.push_str("}\n");
        s
    };
    assert_eq!(long_functions(&body(85), 80), vec![("f".to_owned(), 85)]);
    assert!(long_functions(&body(80), 80).is_empty());
}

/// The top-level modules each one uses (`crate::name` in its files).
fn module_graph() -> BTreeMap<String, BTreeSet<String>> {
    let (root, files) = src();
    let modules: BTreeSet<String> = files.iter().map(|f| top_module(&root, f)).collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let from = top_module(&root, f);
        let text = fs::read_to_string(f).expect("the source tree");
        let uses = graph.entry(from.clone()).or_default();
        for (at, _) in text.match_indices("crate::") {
            let name: String = text[at + 7..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if name != from && modules.contains(&name) {
                uses.insert(name);
            }
        }
    }
    graph
}

/// A circle in `graph`, if it has one (depth-first search).
fn find_circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        graph: &BTreeMap<String, BTreeSet<String>>,
        node: &str,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|p| p == node) {
            let mut circle = path[at..].to_vec();
            circle.push(node.to_owned());
            return Some(circle);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.to_owned());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(c) = visit(graph, next, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(node.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|k| visit(graph, k, &mut Vec::new(), &mut done))
}

#[test]
fn no_import_circle_between_modules() {
    let graph = module_graph();
    assert!(graph["controller"].contains("virtual_model"), "{graph:?}");
    assert_eq!(find_circle(&graph), None, "{graph:#?}");
    // The search itself finds a circle where there is one.
    let mut circular = graph.clone();
    circular
        .entry("model".to_owned())
        .or_default()
        .insert("controller".to_owned());
    assert!(find_circle(&circular).is_some());
}
