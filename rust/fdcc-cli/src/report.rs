//! CSV files, the summary table (terminal and `summary.md`).

use std::fmt::Write as _;
use std::path::Path;

use crate::experiments::{Metric, Table};

/// Writes one table as CSV.
pub fn write_csv(path: &Path, table: &Table) -> Result<(), String> {
    let mut s = table.columns.join(",");
    s.push('\n');
    for row in &table.rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:.9}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The summary as a Markdown table.
pub fn markdown(metrics: &[Metric]) -> String {
    let mut s = String::from(
        "| experiment | robot | metric | paper | measured | result |\n|---|---|---|---|---|---|\n",
    );
    for m in metrics {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            m.experiment,
            m.robot,
            m.metric,
            m.paper,
            m.measured,
            if m.pass { "pass" } else { "**FAIL**" }
        );
    }
    s
}

/// The summary as an aligned plain-text table for the terminal.
pub fn terminal(metrics: &[Metric]) -> String {
    let rows: Vec<[String; 5]> = metrics
        .iter()
        .map(|m| {
            [
                m.experiment.clone(),
                m.robot.clone(),
                m.metric.clone(),
                m.measured.clone(),
                if m.pass { "pass".into() } else { "FAIL".into() },
            ]
        })
        .collect();
    let head = ["experiment", "robot", "metric", "measured", "result"].map(str::to_owned);
    let mut width = [0usize; 5];
    for r in rows.iter().chain(std::iter::once(&head)) {
        for (w, c) in width.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut s = String::new();
    for r in std::iter::once(&head).chain(&rows) {
        let cells: Vec<String> = r
            .iter()
            .zip(width)
            .map(|(c, w)| format!("{c:<w$}"))
            .collect();
        let _ = writeln!(s, "{}", cells.join("  ").trim_end());
    }
    s
}
