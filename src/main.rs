//! Command-line interface without FMI: `triwheel simulate ...`, `triwheel params` and
//! `triwheel list-params`; `triwheel --help`, `triwheel help SUBCOMMAND` and `--version` (clap).
//!
//! Exit status: 0 on success and for help and version, 2 for a usage error (clap's) and for a
//! bad value (ours, `triwheel: ...` on stderr naming the flag, parameter or file).

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use triwheel::Params;

/// Walking-mode dynamics of a three-point wheel-legged robot (Antonov & Vorotnikov 2017),
/// without FMI: simulate to CSV, print the parameters.
#[derive(Parser)]
#[command(name = "triwheel", version, subcommand_required = true, arg_required_else_help = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate and write one CSV row per output time: `time` plus every output
    // A flag given twice takes its last value, as the hand-rolled parser did (--set adds up).
    #[command(args_override_self = true)]
    Simulate(SimulateArgs),
    /// Print the default parameters (TOML) that `simulate --params` reads back
    Params,
    /// Print every parameter, tab-separated: name, unit, default, description
    ListParams,
}

#[derive(Args)]
struct SimulateArgs {
    /// Parameter file, TOML (or JSON if it ends in .json), e.g. edited from `triwheel params`;
    /// the defaults without it
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Set one parameter by name (see `triwheel list-params`), after --params; repeatable
    #[arg(long = "set", value_name = "NAME=VALUE")]
    sets: Vec<String>,
    /// Stop time in seconds, >= 0 [default: gait.cycle_period × gait.cycles (at least one)]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    stop: Option<f64>,
    /// Output step in seconds, > 0: one CSV row every H seconds from time 0
    #[arg(long, value_name = "H", default_value_t = 1e-3, allow_hyphen_values = true)]
    dt: f64,
    /// CSV file to write (created or truncated)
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
}

fn main() -> ExitCode {
    // parse() prints help and version on stdout with status 0, usage errors on stderr with 2.
    let result = match Cli::parse().command {
        Command::Params => {
            print!("{}", Params::default().to_toml());
            Ok(())
        }
        Command::ListParams => {
            for f in triwheel::params::fields() {
                println!("{}\t{}\t{}\t{}", f.name, f.unit, f.get(&Params::default()), f.description);
            }
            Ok(())
        }
        Command::Simulate(args) => simulate(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("triwheel: {msg}");
            ExitCode::from(2)
        }
    }
}

fn simulate(args: SimulateArgs) -> Result<(), String> {
    let mut params = match &args.params {
        Some(path) => Params::load(path).map_err(|e| e.to_string())?,
        None => Params::default(),
    };
    for s in &args.sets {
        let (name, v) = s.split_once('=').ok_or_else(|| format!("--set expects NAME=VALUE, got `{s}`"))?;
        params.set_by_name(name.trim(), v).map_err(|e| e.to_string())?;
    }
    params.validate().map_err(|e| e.to_string())?;
    let stop = args.stop.unwrap_or(params.gait.cycle_period * params.gait.cycles.max(1) as f64);
    let dt = args.dt;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("--dt = {dt}: must be positive"));
    }
    if !(stop.is_finite() && stop >= 0.0) {
        return Err(format!("--stop = {stop}: must not be negative"));
    }
    let out = &args.out;
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut w = std::io::BufWriter::new(file);
    triwheel::simulate_to_csv(&params, stop, dt, &mut w).map_err(|e| format!("{e}{}", params.culprits(&e)))?;
    use std::io::Write;
    w.flush().map_err(|e| format!("{}: {e}", out.display()))
}
