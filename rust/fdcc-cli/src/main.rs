//! `fdcc`: the paper's experiments in simulation, with plots, and URDF checks.
//!
//! `cargo run --release` runs all experiments on the embedded robots and
//! writes `fdcc-report/` (CSV, PNG, SVG, summary.md).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use fdcc_cli::cell::CellOptions;
use fdcc_cli::run::Experiment;
use fdcc_cli::{check, config, migrate, report, robots, run};

#[derive(Parser, Debug)]
#[command(
    name = "fdcc",
    version,
    about = "Forward Dynamics Compliance Control: the paper's experiments in simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Output directory for CSV, plots and summary.md.
    #[arg(long, global = true, default_value = "fdcc-report")]
    out: PathBuf,
    /// Parameters as a YAML file with the ROS controllers' names.
    #[arg(long, global = true)]
    params: Option<PathBuf>,
    /// A URDF to run the position steps on instead of the embedded robots.
    #[arg(long, global = true)]
    robot: Option<PathBuf>,
    /// Base link of --robot (default base_link, or robot_base_link of --params).
    #[arg(long, global = true)]
    base: Option<String>,
    /// Tip (compliance) link of --robot (default tcp, or end_effector_link of --params).
    #[arg(long, global = true)]
    tip: Option<String>,
    /// Force-torque sensor link of --robot (default: the tip).
    #[arg(long, global = true)]
    sensor: Option<String>,
    /// Control rate of --robot (Hz, default 125); for migrate-fzi, the rate
    /// the FZI controller ran at (required).
    #[arg(long, global = true)]
    rate: Option<f64>,
    /// Start joint positions of --robot, comma separated (default: mid-range).
    #[arg(long, global = true, value_delimiter = ',', allow_hyphen_values = true)]
    q0: Option<Vec<f64>>,
    /// Servo time constant of the simulated position controller (s).
    #[arg(long, global = true, default_value_t = 0.005)]
    lag: f64,
    /// Dead time of the simulated position controller (control cycles).
    #[arg(long, global = true, default_value_t = 1)]
    delay: usize,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// All experiments (the default).
    Run,
    /// Fig. 9: 50 mm position steps on every robot.
    Steps,
    /// Fig. 8: force control on a stiff plane (UR10).
    Force,
    /// Fig. 7: noisy human shaking (KR16).
    Shaking,
    /// Fig. 10: pulled into singularity (LWA4P).
    Singularity,
    /// Section III-B: a seven-joint arm's elbow pushed and released, with
    /// and without the null-space posture spring.
    Redundancy,
    /// Print the chain, joints, limits and frames the engine reads from a URDF.
    CheckUrdf {
        /// The URDF file.
        file: PathBuf,
    },
    /// Convert FZI cartesian_controllers compliance controllers (a ROS 1 or
    /// ROS 2 YAML) to FDCC parameters that move the tool the same way at
    /// --rate. With --robot URDF (and --q0), FZI's link masses count and
    /// speeds beyond the URDF's joint limits are warned about.
    MigrateFzi {
        /// The FZI YAML.
        file: PathBuf,
        /// Only this controller of the file.
        #[arg(long)]
        controller: Option<String>,
        /// Write the FDCC YAML here (default: standard output).
        #[arg(long, short = 'o')]
        output: Option<PathBuf>,
    },
}

/// `fdcc migrate-fzi`: the FDCC YAML, and the warnings on standard error.
#[allow(clippy::print_stdout, clippy::print_stderr)]
fn migrate_fzi(
    cli: &Cli,
    file: &std::path::Path,
    controller: Option<&str>,
    output: Option<&std::path::Path>,
) -> Result<(), String> {
    let rate = cli
        .rate
        .ok_or("migrate-fzi needs --rate HZ: FZI's gains mean something only at a rate")?;
    let text = std::fs::read_to_string(file)
        .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
    let controllers =
        migrate::read(&text, controller).map_err(|e| format!("{}: {e}", file.display()))?;
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let mut yaml = String::new();
    for c in &controllers {
        let links = config::Links {
            base: c
                .node
                .get("robot_base_link")
                .and_then(|v| v.as_str())
                .map(str::to_owned),
            tip: c
                .node
                .get("end_effector_link")
                .and_then(|v| v.as_str())
                .map(str::to_owned),
            ..config::Links::default()
        };
        let robot = custom_robot(cli, &links)?;
        let model = robot
            .as_ref()
            .map(robots::Robot::model)
            .transpose()
            .map_err(|e| e.to_string())?;
        let at = match (&robot, &model) {
            (Some(r), Some(m)) => Some(migrate::RobotAt {
                model: m,
                q0: &r.q0,
            }),
            _ => None,
        };
        let conv = migrate::convert(c, rate, at.as_ref())?;
        for w in &conv.warnings {
            eprintln!("fdcc: warning: {w}");
        }
        yaml += &migrate::to_yaml(c, &conv, rate, &command)?;
    }
    match output {
        Some(path) => std::fs::write(path, yaml)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?,
        None => print!("{yaml}"),
    }
    Ok(())
}

fn custom_robot(cli: &Cli, links: &config::Links) -> Result<Option<robots::Robot>, String> {
    let Some(path) = &cli.robot else {
        return Ok(None);
    };
    let urdf = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let base = cli
        .base
        .clone()
        .or_else(|| links.base.clone())
        .unwrap_or_else(|| "base_link".to_owned());
    let tip = cli
        .tip
        .clone()
        .or_else(|| links.compliance.clone())
        .or_else(|| links.tip.clone())
        .unwrap_or_else(|| "tcp".to_owned());
    let sensor = cli
        .sensor
        .clone()
        .or_else(|| links.sensor.clone())
        .unwrap_or_else(|| tip.clone());
    let model = fdcc::Model::from_urdf(&urdf, &base, &tip)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let q0 = match &cli.q0 {
        Some(q) if q.len() == model.dof() => q.clone(),
        Some(q) => {
            return Err(format!(
                "--q0 has {} values, the chain has {} joints",
                q.len(),
                model.dof()
            ));
        }
        None => model
            .joints()
            .iter()
            .map(|j| {
                if j.lower.is_finite() && j.upper.is_finite() {
                    0.5 * (j.lower + j.upper)
                } else {
                    0.0
                }
            })
            .collect(),
    };
    let name = path
        .file_stem()
        .map_or_else(|| "robot".to_owned(), |s| s.to_string_lossy().into_owned());
    Ok(Some(robots::Robot {
        name,
        urdf,
        base,
        tip,
        sensor,
        rate: cli.rate.unwrap_or(125.0),
        q0,
    }))
}

#[allow(clippy::print_stdout)]
fn main_inner(cli: &Cli) -> Result<bool, String> {
    if let Some(Command::CheckUrdf { file }) = &cli.command {
        let xml = std::fs::read_to_string(file)
            .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
        print!(
            "{}",
            check::check(&xml, cli.base.as_deref(), cli.tip.as_deref())?
        );
        return Ok(true);
    }
    if let Some(Command::MigrateFzi {
        file,
        controller,
        output,
    }) = &cli.command
    {
        migrate_fzi(cli, file, controller.as_deref(), output.as_deref())?;
        return Ok(true);
    }
    let (params, links) = match &cli.params {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            config::parse(&text).map_err(|e| format!("{}: {e}", p.display()))?
        }
        None => (fdcc::Params::default(), config::Links::default()),
    };
    let which: Vec<Experiment> = match cli.command {
        None | Some(Command::Run) => Experiment::ALL.to_vec(),
        Some(Command::Steps) => vec![Experiment::Steps],
        Some(Command::Force) => vec![Experiment::Force],
        Some(Command::Shaking) => vec![Experiment::Shaking],
        Some(Command::Singularity) => vec![Experiment::Singularity],
        Some(Command::Redundancy) => vec![Experiment::Redundancy],
        Some(Command::CheckUrdf { .. } | Command::MigrateFzi { .. }) => Vec::new(),
    };
    let robots = match custom_robot(cli, &links)? {
        Some(r) => vec![r],
        None => robots::all(),
    };
    let opts = CellOptions {
        lag: cli.lag,
        delay: cli.delay,
        ..CellOptions::default()
    };
    let started = std::time::Instant::now();
    let rep = run::run(&which, &params, &opts, &robots, &cli.out, &|msg| {
        println!("{msg}")
    })?;
    println!("\n{}", report::terminal(&rep.metrics));
    println!(
        "wrote {} files to {} in {:.1} s (open {}/summary.md)",
        rep.files.len(),
        cli.out.display(),
        started.elapsed().as_secs_f64(),
        cli.out.display()
    );
    Ok(rep.metrics.iter().all(|m| m.pass))
}

#[allow(clippy::print_stderr)]
fn main() -> ExitCode {
    let cli = Cli::parse();
    match main_inner(&cli) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => {
            eprintln!("some criteria failed (see the table)");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("fdcc: {e}");
            ExitCode::from(2)
        }
    }
}
