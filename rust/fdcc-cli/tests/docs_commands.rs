//! Every command line quoted in README.md and docs/*.md names what exists:
//! `fdcc` subcommands and their flags (asked of the program's own help),
//! `roslaunch fdcc_controllers` launch files and their arguments, the
//! scripts given to `bash`/`sh`, and the crates and test targets given to
//! `cargo`. A command in a fenced `sh` block or an inline code span that
//! starts like one of these is checked; anything else is left alone.
#![allow(clippy::unwrap_used)]

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

fn top() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The docs: README.md and docs/*.md, by name.
fn docs() -> Vec<(String, String)> {
    let mut out = vec![(
        "README.md".to_owned(),
        std::fs::read_to_string(top().join("README.md")).unwrap(),
    )];
    let mut files: Vec<PathBuf> = std::fs::read_dir(top().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    files.sort();
    for f in files {
        let name = format!("docs/{}", f.file_name().unwrap().to_string_lossy());
        out.push((name, std::fs::read_to_string(&f).unwrap()));
    }
    out
}

/// The command lines of a Markdown text: the lines of fenced blocks marked
/// sh, bash, shell or console (continuations joined, comments and prompts
/// dropped, `&&`, `||`, `;` and `|` split), and inline code spans.
fn command_lines(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_block = None::<bool>;
    let mut pending = String::new();
    for line in text.lines() {
        let trimmed = line.trim_start();
        if let Some(info) = trimmed.strip_prefix("```") {
            in_block = match in_block {
                None => Some(matches!(info.trim(), "sh" | "bash" | "shell" | "console")),
                Some(_) => None,
            };
            continue;
        }
        match in_block {
            Some(true) => {
                let l = trimmed.strip_prefix("$ ").unwrap_or(trimmed);
                let l = match l.find(" #") {
                    Some(i) => &l[..i],
                    None if l.starts_with('#') => "",
                    None => l,
                };
                if let Some(head) = l.strip_suffix('\\') {
                    pending += head;
                    pending.push(' ');
                    continue;
                }
                pending += l;
                out.extend(split_commands(&std::mem::take(&mut pending)));
            }
            Some(false) => {}
            None => {
                let mut parts = line.split('`');
                parts.next();
                while let (Some(code), Some(_)) = (parts.next(), parts.next()) {
                    out.extend(split_commands(code));
                }
            }
        }
    }
    out
}

fn split_commands(line: &str) -> Vec<String> {
    line.split("&&")
        .flat_map(|s| s.split("||"))
        .flat_map(|s| s.split(';'))
        .flat_map(|s| s.split('|'))
        .map(|s| s.trim().to_owned())
        .filter(|s| !s.is_empty())
        .collect()
}

/// What the `fdcc` program knows: its subcommands and each one's flags.
struct Fdcc {
    flags: BTreeMap<String, BTreeSet<String>>,
}

fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_fdcc"))
        .args(args)
        .arg("--help")
        .output()
        .unwrap();
    String::from_utf8(out.stdout).unwrap()
}

fn flags_of(help: &str) -> BTreeSet<String> {
    help.split(|c: char| c.is_whitespace() || c == ',' || c == '[' || c == ']')
        .filter(|w| w.starts_with("--") && w.len() > 2)
        .map(|w| w.split(['=', '<']).next().unwrap().to_owned())
        .collect()
}

impl Fdcc {
    fn read() -> Self {
        let top = help(&[]);
        let mut flags = BTreeMap::new();
        flags.insert(String::new(), flags_of(&top));
        let commands = top
            .split("Commands:")
            .nth(1)
            .unwrap()
            .split("Options:")
            .next()
            .unwrap();
        for line in commands.lines() {
            let Some(name) = line.split_whitespace().next() else {
                continue;
            };
            if line.starts_with("  ") && !line.starts_with("   ") && name != "help" {
                flags.insert(name.to_owned(), flags_of(&help(&[name])));
            }
        }
        assert!(flags.len() > 10, "subcommands found: {:?}", flags.keys());
        Fdcc { flags }
    }

    /// What is wrong with `fdcc ARGS` (the words after the program).
    fn check(&self, args: &[&str]) -> Option<String> {
        let (sub, rest) = match args.first() {
            Some(a) if !a.starts_with('-') && !a.starts_with('[') => (*a, &args[1..]),
            _ => ("", args),
        };
        let Some(known) = self.flags.get(sub) else {
            // A file argument of the default command is not a subcommand
            // either: only words that look like one are checked.
            return sub
                .chars()
                .all(|c| c.is_ascii_lowercase() || c == '-')
                .then(|| format!("no subcommand `{sub}`"));
        };
        for a in rest {
            let a = a.trim_start_matches('[').trim_end_matches(']');
            if let Some(flag) = a.strip_prefix("--").map(|f| f.split('=').next().unwrap())
                && !known.contains(&format!("--{flag}"))
            {
                return Some(format!("`fdcc {sub}` has no flag `--{flag}`"));
            }
        }
        None
    }
}

/// The launch arguments a launch file declares.
fn launch_args(file: &Path) -> BTreeSet<String> {
    let text = std::fs::read_to_string(file).unwrap();
    text.split("<arg ")
        .skip(1)
        .filter_map(|a| {
            a.split("name=\"")
                .nth(1)?
                .split('"')
                .next()
                .map(str::to_owned)
        })
        .collect()
}

fn crate_dir(name: &str) -> Option<PathBuf> {
    let dir = top().join("rust").join(name);
    dir.join("Cargo.toml").is_file().then_some(dir)
}

/// What is wrong with one command line, if it is of a kind checked here.
fn check_line(fdcc: &Fdcc, line: &str) -> Option<String> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let fdcc_args = match words.as_slice() {
        ["fdcc", rest @ ..] | ["target/release/fdcc", rest @ ..] => Some(rest),
        ["cargo", "run", ..] => words
            .iter()
            .position(|w| *w == "--")
            .map(|i| &words[i + 1..]),
        _ => None,
    };
    if let Some(args) = fdcc_args {
        return fdcc.check(args);
    }
    match words.as_slice() {
        ["roslaunch", "fdcc_controllers", file, args @ ..] => {
            let path = top().join("cpp/fdcc_controllers/launch").join(file);
            if !path.is_file() {
                return Some(format!("no launch file {file} in fdcc_controllers"));
            }
            let declared = launch_args(&path);
            args.iter()
                .filter_map(|a| a.split_once(":="))
                .find(|(name, _)| !declared.contains(*name))
                .map(|(name, _)| format!("{file} declares no argument `{name}`"))
        }
        ["bash" | "sh", script, ..] if script.ends_with(".sh") && !script.contains('$') => {
            (!top().join(script).is_file()).then(|| format!("no script {script}"))
        }
        ["cargo", ..] => {
            let mut crate_name = None;
            let mut problems = None;
            for pair in words.windows(2) {
                match pair {
                    ["-p", name] => {
                        crate_name = Some(*name);
                        if crate_dir(name).is_none() {
                            problems = Some(format!("no crate {name}"));
                        }
                    }
                    ["--test", name] => {
                        // Without -p, cargo looks in every crate of the workspace.
                        let crates: Vec<&str> = match crate_name {
                            Some(c) => vec![c],
                            None => vec!["fdcc", "fdcc-capi", "fdcc-cli", "fdcc-py"],
                        };
                        let found = crates
                            .iter()
                            .filter_map(|c| crate_dir(c))
                            .any(|d| d.join("tests").join(format!("{name}.rs")).is_file());
                        if !found {
                            problems = Some(format!("no test target {name} in {crates:?}"));
                        }
                    }
                    _ => {}
                }
            }
            problems
        }
        _ => None,
    }
}

#[test]
fn every_quoted_command_names_what_exists() {
    let fdcc = Fdcc::read();
    let mut checked = 0;
    let mut wrong = Vec::new();
    for (name, text) in docs() {
        for line in command_lines(&text) {
            let kind = line.split_whitespace().next().unwrap_or("");
            if [
                "fdcc",
                "target/release/fdcc",
                "cargo",
                "roslaunch",
                "bash",
                "sh",
            ]
            .contains(&kind)
            {
                checked += 1;
            }
            if let Some(problem) = check_line(&fdcc, &line) {
                wrong.push(format!("{name}: `{line}`: {problem}"));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "commands in the docs that name nothing: {wrong:#?}"
    );
    assert!(
        checked > 40,
        "only {checked} commands found: is the scanner blind?"
    );
}

/// The check itself finds a wrong flag, subcommand, launch file and
/// argument, script and test target.
#[test]
fn the_check_finds_what_does_not_exist() {
    let fdcc = Fdcc::read();
    let doc = "Run `fdcc tune --parms x.yaml`.\n\n```sh\nfdcc tunes\n\
               roslaunch fdcc_controllers nothing.launch\n\
               roslaunch fdcc_controllers ur10_compliance.launch not_an_arg:=1\n\
               bash tests/nothing.sh && cargo test -p fdcc --test \\\n  no_such_test\n```\n";
    let problems: Vec<String> = command_lines(doc)
        .iter()
        .filter_map(|l| check_line(&fdcc, l))
        .collect();
    assert_eq!(problems.len(), 6, "{problems:#?}");
    for needle in [
        "--parms",
        "tunes",
        "nothing.launch",
        "not_an_arg",
        "tests/nothing.sh",
        "no_such_test",
    ] {
        assert!(
            problems.iter().any(|p| p.contains(needle)),
            "{needle}: {problems:#?}"
        );
    }
    assert!(check_line(&fdcc, "fdcc tune --params x.yaml --controller c").is_none());
}
