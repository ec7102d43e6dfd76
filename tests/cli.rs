//! The command-line interface: params round trip through a file, the CSV header is the output
//! table, bad values exit with status 2 and name the culprit.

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
