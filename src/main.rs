//! Command-line interface without FMI: `triwheel simulate ...` and `triwheel params`.

use std::process::ExitCode;
use triwheel::Params;

const USAGE: &str = "usage:
  triwheel simulate [--params FILE] [--set NAME=VALUE ...] [--stop T] [--dt H] --out FILE.csv
  triwheel params            print the default parameters (TOML) that --params reads back
  triwheel list-params       print every parameter name with unit and description";

fn fail(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("triwheel: {msg}");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("params") => {
            print!("{}", Params::default().to_toml());
            ExitCode::SUCCESS
        }
        Some("list-params") => {
            for f in triwheel::params::fields() {
                println!("{}\t{}\t{}\t{}", f.name, f.unit, f.get(&Params::default()), f.description);
            }
            ExitCode::SUCCESS
        }
        Some("simulate") => simulate(&args[1..]),
        _ => fail(USAGE),
    }
}

fn simulate(args: &[String]) -> ExitCode {
    let mut params = Params::default();
    let mut sets = Vec::new();
    let (mut stop, mut dt, mut out) = (None, 1e-3, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |flag: &str| it.next().cloned().ok_or_else(|| format!("{flag} needs a value\n{USAGE}"));
        let r: Result<(), String> = (|| {
            match a.as_str() {
                "--params" => {
                    params = Params::load(std::path::Path::new(&value("--params")?)).map_err(|e| e.to_string())?
                }
                "--set" => sets.push(value("--set")?),
                "--stop" => {
                    stop = Some(value("--stop")?.parse::<f64>().map_err(|_| "--stop: not a number".to_string())?)
                }
                "--dt" => dt = value("--dt")?.parse::<f64>().map_err(|_| "--dt: not a number".to_string())?,
                "--out" => out = Some(value("--out")?),
                other => return Err(format!("unknown argument `{other}`\n{USAGE}")),
            }
            Ok(())
        })();
        if let Err(e) = r {
            return fail(e);
        }
    }
    for s in &sets {
        let Some((name, v)) = s.split_once('=') else { return fail(format!("--set expects NAME=VALUE, got `{s}`")) };
        if let Err(e) = params.set_by_name(name.trim(), v) {
            return fail(e);
        }
    }
    if let Err(e) = params.validate() {
        return fail(e);
    }
    let stop = stop.unwrap_or(params.gait.cycle_period * params.gait.cycles.max(1) as f64);
    if !(dt.is_finite() && dt > 0.0) {
        return fail(format!("--dt = {dt}: must be positive"));
    }
    if !(stop.is_finite() && stop >= 0.0) {
        return fail(format!("--stop = {stop}: must not be negative"));
    }
    let Some(out) = out else { return fail(format!("--out FILE.csv is required\n{USAGE}")) };
    let file = match std::fs::File::create(&out) {
        Ok(f) => f,
        Err(e) => return fail(format!("{out}: {e}")),
    };
    let mut w = std::io::BufWriter::new(file);
    match triwheel::simulate_to_csv(&params, stop, dt, &mut w) {
        Ok(()) => {
            use std::io::Write;
            if let Err(e) = w.flush() {
                return fail(format!("{out}: {e}"));
            }
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}
