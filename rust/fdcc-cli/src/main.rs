//! `fdcc`: the paper's experiments in simulation, with plots, and URDF checks.
//!
//! `cargo run --release` runs all experiments on the embedded robots and
//! writes `fdcc-report/` (CSV, PNG, SVG, summary.md).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use fdcc_cli::cell::CellOptions;
use fdcc_cli::run::Experiment;
use fdcc_cli::{check, config, identify, migrate, params_doc, report, robots, run};

#[derive(Parser, Debug)]
#[command(
    name = "fdcc",
    version,
    about = "Forward Dynamics Compliance Control: the paper's experiments in simulation",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// The experiments' options when no subcommand is given (all of them run).
    #[command(flatten)]
    run: RunArgs,
}

/// A URDF of the user's own arm, its links and where it starts.
#[derive(clap::Args, Debug, Default, Clone)]
struct RobotArgs {
    /// A URDF to run on instead of the embedded robots.
    #[arg(long)]
    robot: Option<PathBuf>,
    /// Base link of --robot (default base_link, or robot_base_link of the YAML).
    #[arg(long)]
    base: Option<String>,
    /// Tip (compliance) link of --robot (default tcp, or end_effector_link of the YAML).
    #[arg(long)]
    tip: Option<String>,
    /// Start joint positions of --robot, comma separated (default: mid-range).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    q0: Option<Vec<f64>>,
}

/// What the experiments take.
#[derive(clap::Args, Debug, Default, Clone)]
struct RunArgs {
    /// Output directory for CSV, plots and summary.md.
    #[arg(long, default_value = "fdcc-report")]
    out: PathBuf,
    /// Parameters as a YAML file with the ROS controllers' names.
    #[arg(long)]
    params: Option<PathBuf>,
    /// The controller of --params to take, for a file of several controller
    /// namespaces (such as the shipped ur10_controllers.yaml).
    #[arg(long, requires = "params")]
    controller: Option<String>,
    #[command(flatten)]
    robot: RobotArgs,
    /// Force-torque sensor link of --robot (default: the tip).
    #[arg(long)]
    sensor: Option<String>,
    /// Control rate of --robot (Hz, default 125).
    #[arg(long)]
    rate: Option<f64>,
    /// Servo time constant of the simulated position controller (s).
    #[arg(long, default_value_t = 0.005)]
    lag: f64,
    /// Dead time of the simulated position controller (control cycles).
    #[arg(long, default_value_t = 1)]
    delay: usize,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// All experiments (the default).
    Run(RunArgs),
    /// Fig. 9: 50 mm position steps on every robot.
    Steps(RunArgs),
    /// Fig. 8: force control on a stiff plane (UR10).
    Force(RunArgs),
    /// Fig. 7: noisy human shaking (KR16).
    Shaking(RunArgs),
    /// Fig. 10: pulled into singularity (LWA4P).
    Singularity(RunArgs),
    /// Section III-B: a seven-joint arm's elbow pushed and released,
    /// without the null-space posture spring, with a soft (0.5 N m/rad) and
    /// a stiff (20 N m/rad) one.
    Redundancy(RunArgs),
    /// Stability maps: a 20 N press from 5 mm above a flat surface over its
    /// stiffness, the dead time and the servo (a lag, or stiff servos) at
    /// 125 and 500 Hz, for FDCC without and with its stabilizer and the FZI
    /// reference with the same YAML; and a heavy tool's map.
    Stability {
        #[command(flatten)]
        run: RunArgs,
        /// A few cells only (seconds instead of a minute).
        #[arg(long)]
        quick: bool,
        /// The joint loops' gain of the servo rows (N m/rad): stiff
        /// industrial servos by default, 2e4 for a compliant one.
        #[arg(long, default_value_t = fdcc_cli::stability::STIFF_SERVO)]
        servo: f64,
    },
    /// Print the chain, joints, limits and frames the engine reads from a URDF.
    CheckUrdf {
        /// The URDF file.
        file: PathBuf,
        /// The chain's base link (default: the URDF's root, if it has one).
        #[arg(long)]
        base: Option<String>,
        /// The chain's tip link (default: its leaf link, if it has one).
        #[arg(long)]
        tip: Option<String>,
    },
    /// Print what a parameter set (--params, or the defaults) makes of each
    /// compliance axis: apparent mass, natural frequency, damping ratio,
    /// 95 % time and overshoot of a target step (docs/tuning.md), on the
    /// UR10 or --robot at its start posture.
    Tune {
        #[command(flatten)]
        run: RunArgs,
    },
    /// Fit the tool's mass and centre of mass (and the sensor's offsets) to
    /// readings at rest at several orientations and print the `tool:` YAML.
    IdentifyTool {
        /// A CSV of rows qx qy qz qw fx fy fz tx ty tz: the sensor frame's
        /// orientation in the base and its untared reading (docs/tool-identification.md).
        file: PathBuf,
        /// Gravity in the base frame (m/s^2).
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            default_value = "0,0,-9.81"
        )]
        gravity: Vec<f64>,
    },
    /// Print the parameter table (every parameter's YAML/ROS path, unit,
    /// default, range and meaning) as Markdown.
    Params {
        /// Rewrite the table in docs/parameters.md (run from the repository's
        /// top) instead.
        #[arg(long)]
        update_docs: bool,
    },
    /// Convert FZI cartesian_controllers compliance controllers (a ROS 1 or
    /// ROS 2 YAML) to FDCC parameters that move the tool the same way at
    /// --rate. With --robot URDF (and --q0), FZI's link masses count and
    /// speeds beyond the URDF's joint limits are warned about.
    MigrateFzi {
        /// The FZI YAML.
        file: PathBuf,
        /// The rate the FZI controller ran at (Hz; required).
        #[arg(long)]
        rate: Option<f64>,
        /// Only this controller of the file.
        #[arg(long)]
        controller: Option<String>,
        /// Write the FDCC YAML here (default: standard output).
        #[arg(long, short = 'o')]
        output: Option<PathBuf>,
        #[command(flatten)]
        robot: RobotArgs,
    },
}

/// `fdcc migrate-fzi`: the FDCC YAML, and the warnings on standard error.
#[allow(clippy::print_stdout, clippy::print_stderr)]
fn migrate_fzi(
    file: &std::path::Path,
    rate: Option<f64>,
    controller: Option<&str>,
    output: Option<&std::path::Path>,
    robot_args: &RobotArgs,
) -> Result<(), String> {
    let rate =
        rate.ok_or("migrate-fzi needs --rate HZ: FZI's gains mean something only at a rate")?;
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
        let robot = custom_robot(robot_args, None, Some(rate), &links)?;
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

/// The user's robot of `--robot`, if given, with its sensor and rate.
fn custom_robot(
    cli: &RobotArgs,
    sensor: Option<&str>,
    rate: Option<f64>,
    links: &config::Links,
) -> Result<Option<robots::Robot>, String> {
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
    let sensor = sensor
        .map(str::to_owned)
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
        rate: rate.unwrap_or(125.0),
        q0,
    }))
}

#[allow(clippy::print_stdout)]
fn main_inner(cli: &Cli) -> Result<bool, String> {
    let (which, args) = match &cli.command {
        None => (Experiment::ALL.to_vec(), &cli.run),
        Some(Command::Run(a)) => (Experiment::ALL.to_vec(), a),
        Some(Command::Steps(a)) => (vec![Experiment::Steps], a),
        Some(Command::Force(a)) => (vec![Experiment::Force], a),
        Some(Command::Shaking(a)) => (vec![Experiment::Shaking], a),
        Some(Command::Singularity(a)) => (vec![Experiment::Singularity], a),
        Some(Command::Redundancy(a)) => (vec![Experiment::Redundancy], a),
        Some(Command::Stability { run, quick, servo }) => return stability(run, *quick, *servo),
        Some(Command::CheckUrdf { file, base, tip }) => {
            let xml = std::fs::read_to_string(file)
                .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
            print!("{}", check::check(&xml, base.as_deref(), tip.as_deref())?);
            return Ok(true);
        }
        Some(Command::Tune { run }) => return tune(run),
        Some(Command::IdentifyTool { file, gravity }) => {
            identify_tool(file, gravity)?;
            return Ok(true);
        }
        Some(Command::Params { update_docs }) => {
            params_table(*update_docs)?;
            return Ok(true);
        }
        Some(Command::MigrateFzi {
            file,
            rate,
            controller,
            output,
            robot,
        }) => {
            migrate_fzi(file, *rate, controller.as_deref(), output.as_deref(), robot)?;
            return Ok(true);
        }
    };
    run_experiments(&which, args)
}

/// The `--params` YAML (the defaults without one): the parameters, the
/// links it names, and its text.
fn read_params(args: &RunArgs) -> Result<(fdcc::Params, config::Links, Option<String>), String> {
    let Some(p) = args.params.as_deref() else {
        return Ok((fdcc::Params::default(), config::Links::default(), None));
    };
    let text =
        std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
    let (params, links) = config::parse_controller(&text, args.controller.as_deref())
        .map_err(|e| format!("{}: {e}", p.display()))?;
    Ok((params, links, Some(text)))
}

/// `fdcc stability`: the maps, their CSV files and figures, the counts.
#[allow(clippy::print_stdout)]
fn stability(args: &RunArgs, quick: bool, servo: f64) -> Result<bool, String> {
    if !(servo.is_finite() && servo > 0.0) {
        return Err(format!(
            "--servo must be a finite gain > 0 (N m/rad), got {servo}"
        ));
    }
    let (params, links, yaml) = read_params(args)?;
    let robot = custom_robot(&args.robot, args.sensor.as_deref(), args.rate, &links)?
        .unwrap_or_else(robots::ur10_tool_down);
    let started = std::time::Instant::now();
    let rep = fdcc_cli::stability::report(
        &robot,
        &params,
        yaml.as_deref(),
        quick,
        servo,
        &args.out,
        &|m| println!("{m}"),
    )?;
    println!("\n{}", report::terminal(&rep.metrics));
    println!(
        "wrote {} files to {} in {:.1} s",
        rep.files.len(),
        args.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(rep.metrics.iter().all(|m| m.pass))
}

/// `fdcc tune`: the axes' linear models as a table.
#[allow(clippy::print_stdout)]
fn tune(args: &RunArgs) -> Result<bool, String> {
    let (params, links, _) = read_params(args)?;
    let robot = custom_robot(&args.robot, args.sensor.as_deref(), args.rate, &links)?
        .unwrap_or_else(robots::ur10_tool_down);
    let model = robot.model().map_err(|e| e.to_string())?;
    let at = fdcc_cli::migrate::RobotAt {
        model: &model,
        q0: &robot.q0,
    };
    let rows = fdcc_cli::tune::tune(&params, Some(&at))?;
    println!(
        "{} at q0 = {:?}, the compliance point {}:
",
        robot.name, robot.q0, robot.tip
    );
    print!("{}", fdcc_cli::tune::table(&rows));
    println!(
        "\nm_a = (m (1 + p) + links) / p; f_n = sqrt(c / m_a) / (2 pi); \
         damping ratio = d / (2 sqrt(c m_a)).\nThe contact stabilizer raises d in contact \
         (docs/tuning.md)."
    );
    Ok(true)
}

/// `fdcc identify-tool`: the fit, as YAML.
#[allow(clippy::print_stdout)]
fn identify_tool(file: &std::path::Path, gravity: &[f64]) -> Result<(), String> {
    let [gx, gy, gz] = gravity else {
        return Err(format!("--gravity takes 3 values, got {}", gravity.len()));
    };
    let text = std::fs::read_to_string(file)
        .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
    let (q, w) = identify::parse_samples(&text).map_err(|e| format!("{}: {e}", file.display()))?;
    let e = fdcc::identify_tool(&q, &w, [*gx, *gy, *gz])
        .map_err(|e| format!("{}: {e}", file.display()))?;
    print!(
        "{}",
        identify::to_yaml(&e, [*gx, *gy, *gz], q.len(), &file.display().to_string())
    );
    Ok(())
}

/// `fdcc params`: the parameter table, printed or written into docs/parameters.md.
#[allow(clippy::print_stdout)]
fn params_table(update_docs: bool) -> Result<(), String> {
    if !update_docs {
        print!(
            "{}\n{}",
            params_doc::markdown(),
            params_doc::keys_markdown()
        );
        return Ok(());
    }
    let path = std::path::Path::new(params_doc::DOC);
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", params_doc::DOC))?;
    let fresh = params_doc::refreshed(&text).ok_or_else(|| {
        format!(
            "{} has no parameter table markers (see params_doc.rs)",
            params_doc::DOC
        )
    })?;
    std::fs::write(path, fresh).map_err(|e| format!("cannot write {}: {e}", params_doc::DOC))
}

/// The experiments `which` with the options `args`; whether all passed.
#[allow(clippy::print_stdout)]
fn run_experiments(which: &[Experiment], args: &RunArgs) -> Result<bool, String> {
    let (params, links, _) = read_params(args)?;
    let robots = match custom_robot(&args.robot, args.sensor.as_deref(), args.rate, &links)? {
        Some(r) => vec![r],
        None => robots::all(),
    };
    let opts = CellOptions {
        lag: args.lag,
        delay: args.delay,
        ..CellOptions::default()
    };
    let started = std::time::Instant::now();
    let rep = run::run(which, &params, &opts, &robots, &args.out, &|msg| {
        println!("{msg}")
    })?;
    println!("\n{}", report::terminal(&rep.metrics));
    println!(
        "wrote {} files to {} in {:.1} s (open {}/summary.md)",
        rep.files.len(),
        args.out.display(),
        started.elapsed().as_secs_f64(),
        args.out.display()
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
