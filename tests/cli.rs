//! The command-line interface: params round trip through a file, the CSV header is the output
//! table, bad values exit with status 2 and name the culprit, help and version exit 0.

use std::process::Command;

fn triwheel() -> Command {
    Command::new(env!("CARGO_BIN_EXE_triwheel"))
}

#[test]
fn params_file_feeds_simulate_and_the_header_is_the_output_table() {
    let dir = std::env::temp_dir().join(format!("triwheel-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = triwheel().arg("params").output().unwrap();
    assert!(out.status.success());
    let file = dir.join("defaults.toml");
    std::fs::write(&file, &out.stdout).unwrap();
    let csv = dir.join("run.csv");
    let st = triwheel()
        .args(["simulate", "--params"])
        .arg(&file)
        .args(["--set", "contact.k=2e5", "--stop", "0.02", "--dt", "0.005", "--out"])
        .arg(&csv)
        .status()
        .unwrap();
    assert!(st.success());
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut expect = vec!["time".to_string()];
    expect.extend(triwheel::outputs::output_table().into_iter().map(|o| o.name));
    assert_eq!(header, expect);
    let times: Vec<f64> = lines.map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
    assert_eq!(times, vec![0.0, 0.005, 0.01, 0.015, 0.02]);
}

#[test]
fn bad_values_exit_2_with_the_parameter_named() {
    for (args, needle) in [
        (vec!["simulate", "--set", "contact.k=-1", "--out", "/dev/null"], "contact.k"),
        (vec!["simulate", "--set", "leg[2].link[3].mass=0", "--out", "/dev/null"], "leg[2].link[3].mass"),
        (vec!["simulate", "--set", "nosuch=1", "--out", "/dev/null"], "nosuch"),
        (vec!["simulate", "--dt", "-1", "--out", "/dev/null"], "--dt"),
        (vec!["simulate"], "--out"),
    ] {
        let out = triwheel().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// A run that fails without naming a parameter (a target out of reach, an integration that gives
/// up) names the parameters that can cause it, as the FMU's log does (`Params::culprits`).
#[test]
fn failed_runs_name_the_parameters_behind_them() {
    for (sets, needles) in [
        (vec!["gait.step_length=0.2"], vec!["cannot reach", "gait.step_length", "gait.body_shift"]),
        (
            vec!["solver.min_step=1e-3"],
            vec!["integration failed", "solver.min_step = 1e-3", "solver.atol_force", "contact.k"],
        ),
    ] {
        let mut cmd = triwheel();
        cmd.arg("simulate");
        for s in &sets {
            cmd.args(["--set", s]);
        }
        let out = cmd.args(["--stop", "1.2", "--out", "/dev/null"]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{sets:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        for n in needles {
            assert!(err.contains(n), "{sets:?}: `{n}` not in {err}");
        }
    }
}

fn stdout(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn help_and_version_exit_0() {
    for args in [vec!["--help"], vec!["help"]] {
        let out = triwheel().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let text = stdout(&out);
        for sub in ["Usage", "simulate", "params", "list-params"] {
            assert!(text.contains(sub), "{args:?} lacks {sub}: {text}");
        }
    }
    let out = triwheel().arg("--version").output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(stdout(&out).trim(), format!("triwheel {}", env!("CARGO_PKG_VERSION")));

    for args in [vec!["simulate", "--help"], vec!["help", "simulate"]] {
        let out = triwheel().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let text = stdout(&out);
        for flag in ["--params", "--set", "--stop", "--dt", "--out", "seconds"] {
            assert!(text.contains(flag), "{args:?} lacks {flag}: {text}");
        }
    }
}

#[test]
fn usage_errors_and_bad_values_exit_2() {
    for (args, needle) in [
        (vec![], "Usage"),
        (vec!["nosuch"], "nosuch"),
        (vec!["simulate", "--set", "contact.k", "--out", "/dev/null"], "--set expects NAME=VALUE, got `contact.k`"),
        (vec!["simulate", "--set", "no.such.param=1", "--out", "/dev/null"], "no.such.param"),
        (vec!["simulate", "--dt", "-1", "--out", "/dev/null"], "--dt = -1: must be positive"),
        (vec!["simulate", "--dt", "0", "--out", "/dev/null"], "--dt = 0: must be positive"),
        (vec!["simulate", "--stop", "-0.5", "--out", "/dev/null"], "--stop = -0.5: must not be negative"),
        (vec!["simulate", "--dt", "fast", "--out", "/dev/null"], "--dt"),
        (vec!["simulate", "--stop", "soon", "--out", "/dev/null"], "--stop"),
        (vec!["simulate", "--params", "/nonexistent/p.toml", "--out", "/dev/null"], "/nonexistent/p.toml"),
        (vec!["simulate", "--stop", "0", "--out", "/nonexistent/run.csv"], "/nonexistent/run.csv"),
        (vec!["simulate", "--bogus", "--out", "/dev/null"], "--bogus"),
    ] {
        let out = triwheel().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn short_run_writes_one_row_per_step_including_both_ends() {
    let csv = std::env::temp_dir().join(format!("triwheel-cli-short-{}.csv", std::process::id()));
    let out = triwheel().args(["simulate", "--stop", "0.01", "--out"]).arg(&csv).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    std::fs::remove_file(&csv).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("time,"));
    // The default --dt is 1e-3: t = 0, 0.001, ..., 0.01, the stop time exactly.
    let times: Vec<f64> = lines.map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
    assert_eq!(times.len(), 11);
    assert_eq!(times[0], 0.0);
    assert_eq!(times[10], 0.01);
}

#[test]
fn a_flag_given_twice_takes_the_last_value() {
    let csv = std::env::temp_dir().join(format!("triwheel-cli-twice-{}.csv", std::process::id()));
    let st = triwheel()
        .args(["simulate", "--stop", "1", "--stop", "0.002", "--dt", "0.5", "--dt", "0.001", "--out"])
        .arg(&csv)
        .status()
        .unwrap();
    assert!(st.success());
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count();
    std::fs::remove_file(&csv).unwrap();
    assert_eq!(rows, 1 + 3);
}

/// `--out -` is standard output, as `-` is to Unix tools: the same bytes as the file.
#[test]
fn out_dash_writes_the_csv_to_standard_output() {
    let csv = std::env::temp_dir().join(format!("triwheel-cli-dash-{}.csv", std::process::id()));
    let args = ["simulate", "--stop", "0.02", "--dt", "0.005", "--out"];
    let st = triwheel().args(args).arg(&csv).status().unwrap();
    assert!(st.success());
    let file = std::fs::read(&csv).unwrap();
    std::fs::remove_file(&csv).unwrap();
    let out = triwheel().args(args).arg("-").output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!std::path::Path::new("-").exists(), "wrote a file named `-`");
    assert_eq!(String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&file));
}

/// A reader that goes away (`triwheel list-params | head -3`) ends the CLI quietly: no panic, no
/// backtrace, nothing on stderr, and the status of a tool that SIGPIPE ended (141), or 0.
#[test]
fn a_closed_output_pipe_ends_quietly() {
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    fn quiet(child: std::process::Child, what: &str) {
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(matches!(out.status.code(), Some(0) | Some(141)), "{what}: {:?} {err}", out.status);
        assert!(err.is_empty(), "{what}: {err}");
    }
    // the reader closes before the CLI writes a byte
    for args in [vec!["list-params"], vec!["params"], vec!["simulate", "--stop", "0.05", "--out", "-"]] {
        let mut child = triwheel().args(&args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
        drop(child.stdout.take());
        quiet(child, &args.join(" "));
    }
    // the reader takes three lines of a long run (megabytes) and goes, like `head -3`
    let mut child = triwheel()
        .args(["simulate", "--stop", "4.6", "--out", "-"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    assert!(lines.next().unwrap().unwrap().starts_with("time,"));
    lines.next().unwrap().unwrap();
    lines.next().unwrap().unwrap();
    drop(lines);
    quiet(child, "simulate --stop 4.6 --out - | head -3");
}
