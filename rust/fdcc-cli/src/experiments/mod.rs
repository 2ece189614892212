//! The paper's experiments (Section V) in simulation, with the pass/fail
//! criteria of the paper's experiments (Section V) evaluated on their own data.

mod force;
mod redundancy;
mod shaking;
mod singularity;
mod steps;

pub use force::force;
pub use redundancy::{POSTURE_STIFFNESS, STIFF_POSTURE_STIFFNESS, redundancy};
pub use shaking::{high_frequency_share, shaking};
pub use singularity::singularity;
pub use steps::steps;

/// A table of signals sampled at the control rate (one CSV file).
#[derive(Clone, Debug, Default)]
pub struct Table {
    /// Column names with units, e.g. `x [mm]`.
    pub columns: Vec<String>,
    /// One row per sample.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    fn new(columns: &[String]) -> Self {
        Self {
            columns: columns.to_vec(),
            rows: Vec::new(),
        }
    }

    /// The values of one column.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = self.columns.iter().position(|c| c == name).unwrap_or(0);
        self.rows.iter().map(|r| r[i]).collect()
    }

    fn window(&self, name: &str, from: f64, to: f64) -> Vec<f64> {
        let t = self.column("t [s]");
        let v = self.column(name);
        t.iter()
            .zip(v)
            .filter(|(t, _)| **t >= from && **t <= to)
            .map(|(_, v)| v)
            .collect()
    }
}

/// One line of the summary table.
#[derive(Clone, Debug)]
pub struct Metric {
    /// Experiment (figure of the paper).
    pub experiment: String,
    /// Robot.
    pub robot: String,
    /// What is measured.
    pub metric: String,
    /// What the paper reports.
    pub paper: String,
    /// What the simulation gives.
    pub measured: String,
    /// Whether the criterion holds.
    pub pass: bool,
}

/// One panel of a figure: series are `(table, column, legend)`.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// Curves.
    pub series: Vec<(usize, String, String)>,
}

/// A figure shaped like the paper's.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File stem of the PNG and SVG.
    pub file: String,
    /// Title.
    pub title: String,
    /// Panels, top to bottom.
    pub panels: Vec<Panel>,
}

/// Everything one experiment produced.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// Named tables (CSV file stems).
    pub tables: Vec<(String, Table)>,
    /// Figures.
    pub figures: Vec<Figure>,
    /// Summary lines.
    pub metrics: Vec<Metric>,
}

/// The series of `columns` of the first table, each labelled by its name's
/// first `label` characters (`Fx [N]` -> `Fx`).
pub(crate) fn labelled(columns: &[&str], label: usize) -> Vec<(usize, String, String)> {
    columns
        .iter()
        .map(|c| (0, (*c).to_owned(), c[..label].to_owned()))
        .collect()
}

pub(crate) fn cols(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| (*s).to_owned()).collect()
}

pub(crate) fn metric(
    experiment: &str,
    robot: &str,
    metric: &str,
    paper: &str,
    measured: String,
    pass: bool,
) -> Metric {
    Metric {
        experiment: experiment.to_owned(),
        robot: robot.to_owned(),
        metric: metric.to_owned(),
        paper: paper.to_owned(),
        measured,
        pass,
    }
}

pub(crate) fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

pub(crate) fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Step response of `m x'' + k x' + c x = c` from rest (overdamped or not).
pub(crate) fn linear_step(m: f64, k: f64, c: f64, t: f64) -> f64 {
    let disc = k * k - 4.0 * m * c;
    if disc > 0.0 {
        let (s1, s2) = (
            (-k + disc.sqrt()) / (2.0 * m),
            (-k - disc.sqrt()) / (2.0 * m),
        );
        1.0 - (s2 * (s1 * t).exp() - s1 * (s2 * t).exp()) / (s2 - s1)
    } else {
        let wn = (c / m).sqrt();
        let z = k / (2.0 * (m * c).sqrt());
        let wd = wn * (1.0 - z * z).max(1e-12).sqrt();
        1.0 - (-z * wn * t).exp() * ((wd * t).cos() + z * wn / wd * (wd * t).sin())
    }
}
