//! Runs experiments and writes their report: CSV, PNG and SVG plots and
//! `summary.md`.

use std::path::{Path, PathBuf};

use fdcc::Params;

use crate::cell::CellOptions;
use crate::experiments::{self, Metric, Outcome};
use crate::robots::Robot;
use crate::{plot, report};

/// The experiments of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Experiment {
    /// Fig. 9 position steps on every robot.
    Steps,
    /// Fig. 8 force control on a plane.
    Force,
    /// Fig. 7 human shaking.
    Shaking,
    /// Fig. 10 singularity.
    Singularity,
    /// Section III-B: a redundant arm's elbow pushed and released.
    Redundancy,
}

impl Experiment {
    /// All of them, in the order they run.
    pub const ALL: [Experiment; 5] = [
        Experiment::Steps,
        Experiment::Force,
        Experiment::Shaking,
        Experiment::Singularity,
        Experiment::Redundancy,
    ];
}

/// What a run wrote.
#[derive(Debug, Default)]
pub struct Report {
    /// Every summary line.
    pub metrics: Vec<Metric>,
    /// Every file written.
    pub files: Vec<PathBuf>,
    /// The outcomes, for inspection.
    pub outcomes: Vec<Outcome>,
}

/// Runs `which` and writes everything into `out_dir`.
pub fn run(
    which: &[Experiment],
    params: &Params,
    opts: &CellOptions,
    robots: &[Robot],
    out_dir: &Path,
    progress: &dyn Fn(&str),
) -> Result<Report, String> {
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let mut rep = Report::default();
    for (i, e) in which.iter().enumerate() {
        let numbered = |msg: &str| progress(&format!("[{}/{}] {msg}", i + 1, which.len()));
        let outcome = match e {
            Experiment::Steps => experiments::steps(params, opts, robots, &numbered)?,
            Experiment::Force => experiments::force(params, opts, &numbered)?,
            Experiment::Shaking => experiments::shaking(params, opts, &numbered)?,
            Experiment::Singularity => experiments::singularity(params, opts, &numbered)?,
            Experiment::Redundancy => experiments::redundancy(params, opts, &numbered)?,
        };
        for (name, table) in &outcome.tables {
            let path = out_dir.join(format!("{name}.csv"));
            report::write_csv(&path, table)?;
            rep.files.push(path);
        }
        for figure in &outcome.figures {
            rep.files
                .extend(plot::write(out_dir, figure, &outcome.tables)?);
        }
        rep.metrics.extend(outcome.metrics.iter().cloned());
        rep.outcomes.push(outcome);
    }
    let mut md = String::from(
        "# FDCC experiments in simulation\n\nWritten by `fdcc`; criteria from the paper's experiments (Section V).\n\n",
    );
    md.push_str(&report::markdown(&rep.metrics));
    md.push('\n');
    for f in &rep.files {
        if f.extension().is_some_and(|x| x == "png") {
            let name = f
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            md.push_str(&format!("![{name}]({name})\n\n"));
        }
    }
    let summary = out_dir.join("summary.md");
    std::fs::write(&summary, md).map_err(|e| format!("cannot write {}: {e}", summary.display()))?;
    rep.files.push(summary);
    Ok(rep)
}
