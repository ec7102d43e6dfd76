//! Command-line interface without FMI: `triwheel simulate ...`, `triwheel params` and
//! `triwheel list-params`; `triwheel --help`, `triwheel help SUBCOMMAND` and `--version` (clap).
//!
//! Exit status: 0 on success and for help and version, 2 for a usage error (clap's) and for a
//! bad value (ours, `triwheel: ...` on stderr naming the flag, parameter or file), 141 when the
//! reader of standard output went away (`triwheel list-params | head -3`).
//!
//! A closed output pipe: Rust ignores SIGPIPE, so a write to a pipe whose reader has gone fails
//! with EPIPE, and `println!` turns that into a panic with a backtrace. Every write here goes
//! through `Out`, which notes the EPIPE, and the CLI then stops without a word, with the status
//! a shell shows for a tool that SIGPIPE ended (128 + 13), so a `set -o pipefail` script sees
//! what it sees for `cat` or `grep`. The reader took what it wanted; nothing is wrong to report.

use clap::{Args, Parser, Subcommand};
use std::io::Write;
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
    /// Set one parameter by name (see `triwheel list-params`), after --params; repeatable.
    /// `terrain.file=MAP.csv` reads a height map, relative to the working directory
    #[arg(long = "set", value_name = "NAME=VALUE")]
    sets: Vec<String>,
    /// Stop time in seconds, >= 0 [default: gait.cycle_period × gait.cycles (at least one)]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    stop: Option<f64>,
    /// Output step in seconds, > 0: one CSV row every H seconds from time 0
    #[arg(long, value_name = "H", default_value_t = 1e-3, allow_hyphen_values = true)]
    dt: f64,
    /// CSV file to write (created or truncated); `-` for standard output
    #[arg(long, value_name = "FILE.csv", allow_hyphen_values = true)]
    out: PathBuf,
}

/// The shell's status for a process that SIGPIPE ended (128 + 13).
const BROKEN_PIPE_STATUS: u8 = 141;

/// A writer that remembers whether its reader went away (EPIPE), so that the error the library
/// makes of it (a message string) can be told from a real write failure.
struct Out<W: Write> {
    inner: W,
    broken_pipe: bool,
}

impl<W: Write> Out<W> {
    fn new(inner: W) -> Self {
        Out { inner, broken_pipe: false }
    }
    fn note<T>(&mut self, r: std::io::Result<T>) -> std::io::Result<T> {
        if let Err(e) = &r {
            self.broken_pipe |= e.kind() == std::io::ErrorKind::BrokenPipe;
        }
        r
    }
}

impl<W: Write> Write for Out<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let r = self.inner.write(buf);
        self.note(r)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        let r = self.inner.flush();
        self.note(r)
    }
}

/// Why a command stopped early: a message for stderr (status 2), or a closed output pipe.
enum Stop {
    Message(String),
    BrokenPipe,
}

impl From<String> for Stop {
    fn from(msg: String) -> Self {
        Stop::Message(msg)
    }
}

/// Writes `text` to standard output and flushes it.
fn print_all(text: &str) -> Result<(), Stop> {
    let mut out = Out::new(std::io::stdout().lock());
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(_) if out.broken_pipe => Err(Stop::BrokenPipe),
        Err(e) => Err(Stop::Message(format!("standard output: {e}"))),
    }
}

fn main() -> ExitCode {
    // parse() prints help and version on stdout with status 0, usage errors on stderr with 2.
    let result = match Cli::parse().command {
        Command::Params => print_all(&Params::default().to_toml()),
        Command::ListParams => {
            let defaults = Params::default();
            let mut text = String::new();
            for f in triwheel::params::fields() {
                text += &format!("{}\t{}\t{}\t{}\n", f.name, f.unit, f.get(&defaults), f.description);
            }
            print_all(&text)
        }
        Command::Simulate(args) => simulate(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Stop::BrokenPipe) => ExitCode::from(BROKEN_PIPE_STATUS),
        Err(Stop::Message(msg)) => {
            // stderr closed as well: nothing left to tell anyone
            let _ = writeln!(std::io::stderr(), "triwheel: {msg}");
            ExitCode::from(2)
        }
    }
}

fn simulate(args: SimulateArgs) -> Result<(), Stop> {
    let mut params = match &args.params {
        Some(path) => Params::load(path).map_err(|e| e.to_string())?,
        None => Params::default(),
    };
    for s in &args.sets {
        let (name, v) = s.split_once('=').ok_or_else(|| format!("--set expects NAME=VALUE, got `{s}`"))?;
        if name.trim() == "terrain.file" {
            // A String parameter, not in the Copy parameters: its map is read now, the name
            // relative to the working directory (a parameter file's to the file's directory).
            params.use_height_map(std::path::Path::new(v.trim())).map_err(|e| e.to_string())?;
            continue;
        }
        params.set_by_name(name.trim(), v).map_err(|e| e.to_string())?;
    }
    params.validate().map_err(|e| e.to_string())?;
    let stop = args.stop.unwrap_or(params.gait.cycle_period * params.gait.cycles.max(1) as f64);
    let dt = args.dt;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("--dt = {dt}: must be positive").into());
    }
    if !(stop.is_finite() && stop >= 0.0) {
        return Err(format!("--stop = {stop}: must not be negative").into());
    }
    if args.out.as_os_str() == "-" {
        return write_csv(&params, stop, dt, Out::new(std::io::stdout().lock()), "standard output");
    }
    let out = &args.out;
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    write_csv(&params, stop, dt, Out::new(file), &out.display().to_string())
}

/// The run as CSV into `w`, buffered; `what` names the destination in an error.
fn write_csv<W: Write>(params: &Params, stop: f64, dt: f64, w: Out<W>, what: &str) -> Result<(), Stop> {
    let mut w = std::io::BufWriter::new(w);
    let run = triwheel::simulate_to_csv(params, stop, dt, &mut w);
    let flushed = w.flush();
    let broken = w.get_ref().broken_pipe;
    if broken {
        return Err(Stop::BrokenPipe);
    }
    run.map_err(|e| format!("{e}{}", params.culprits(&e)))?;
    flushed.map_err(|e| Stop::Message(format!("{what}: {e}")))
}
