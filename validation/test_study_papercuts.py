"""What a new user tripped over in the study runner (issue 35 item 3), each with the behaviour
that replaced it: bad option values and results paths refused at once with one line, the
failure lines, CSV export, the `columns` command, significant digits, units for people, the
report's wording, scattered designs' heatmaps, Sobol' intervals wider than the indices.
"""

import csv
import html
import io
import math

import numpy as np
import pandas as pd
import pytest

from study_testing import run_cli, spec
from triwheel_study import SpecError, load_results, plot, run_study, sensitivity, spec as spec_mod
from triwheel_study.runner import summarize


def tiny_toml(tmp_path, fmu):
    toml = tmp_path / "tiny.toml"
    toml.write_text(f'fmu = "{fmu}"\n[scenario]\nstop_time = 0.01\n[parameters."contact.k"]\nvalues = [1e5]\n')
    return toml


@pytest.mark.parametrize(
    "args, line",
    [
        (["--workers", "-3"], "error: --workers -3: give at least 1"),
        (["--workers", "0"], "error: --workers 0: give at least 1"),
        (["--chunk", "0"], "error: --chunk 0: give at least 1"),
        (["--retries", "-1"], "error: --retries -1: give at least 0"),
        (["--timeout", "0"], "error: --timeout 0.0: give a positive number of seconds"),
    ],
)
def test_bad_option_values_exit_2_at_once(study_fmu, tmp_path, args, line):
    """--workers -3 waited for ever for a cluster that never starts (an empty parts/ left),
    --workers 0 silently meant one per core."""
    out = tmp_path / "out"
    r = run_cli(["run", str(tiny_toml(tmp_path, study_fmu)), "--out", str(out), *args], cwd=tmp_path, timeout=60)
    assert (r.returncode, r.stderr.splitlines()) == (2, [line])
    assert not out.exists()


def test_api_refuses_bad_worker_counts(study_fmu, tmp_path):
    for n in (-3, 0, 1.5):
        with pytest.raises(SpecError) as e:
            run_study(spec(study_fmu), out=tmp_path / "out", workers=n, progress=False)
        assert e.value.problems[0].startswith(f"--workers {n!r}: ")
    assert not (tmp_path / "out").exists()


def test_out_problems_exit_2_with_one_line(study_fmu, tmp_path):
    """An --out that names a file ended in a pyarrow traceback and exit 1."""
    toml = tiny_toml(tmp_path, study_fmu)
    (tmp_path / "a_file").write_text("not a results directory")
    for out, line in [
        ("a_file", "error: --out a_file: is a file, not a results directory"),
        ("a_file/sub", "error: --out a_file/sub: a_file is a file, not a directory"),
    ]:
        for extra in ([], ["--dry-run"]):
            r = run_cli(["run", str(toml), "--out", out, *extra], cwd=tmp_path)
            assert (r.returncode, r.stderr.splitlines()) == (2, [line]), r.stderr
    for cmd in (["report", "a_file"], ["export", "a_file"], ["sizing", "a_file"], ["columns", "a_file"]):
        r = run_cli(cmd, cwd=tmp_path)
        assert r.returncode == 2 and len(r.stderr.splitlines()) == 1 and "Traceback" not in r.stderr, (cmd, r.stderr)
        assert r.stderr.startswith("error: a_file: "), r.stderr


def test_failure_lines_show_the_point_as_the_preflight_does(grid, study_fmu):
    """The grid records its rejected point (on_invalid = "record"): its summary line shows the
    parameters that point varied (wheel.radius, not contact.k=nan) and reads as the
    pre-flight's line for the same point with on_invalid = "error"."""
    df, out = grid
    study = spec_mod.from_dict(spec(study_fmu))
    text = summarize(df, study, ran=len(df), skipped=0, elapsed=1.0, out=out)
    failed = [ln.strip() for ln in text.splitlines() if ln.strip().startswith("failed ")]
    as_error = spec_mod.from_dict({**spec(study_fmu), "on_invalid": "error"})
    assert spec_mod.preflight(as_error) == [failed[0][len("failed ") :]]
    assert failed[0].startswith("failed point 10 {wheel.radius = 0.2}: the FMU rejects it: parameter `wheel.radius`")
    assert "nan" not in failed[0]


def test_long_failure_messages_are_cut_with_an_ellipsis(grid, study_fmu):
    df, out = grid
    df = df.copy()
    bad = df["status"] != "ok"
    df.loc[bad, "message"] = "x" * 150 + " the end of a long message " + "y" * 150
    text = summarize(df, spec_mod.from_dict(spec(study_fmu)), ran=len(df), skipped=0, elapsed=1.0, out=out)
    line = next(ln for ln in text.splitlines() if ln.strip().startswith("failed "))
    msg = line.split(": ", 1)[1]
    assert msg.endswith("…") and len(msg) == 200 and "y" * 40 not in msg


def test_csv_export_reads_back_the_same_numbers(grid, tmp_path):
    _, out = grid
    df = load_results(out)  # in the order on disk, as exported
    dest = tmp_path / "grid.csv"
    r = run_cli(["export", str(out), "--csv", str(dest), "--units"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = list(csv.reader(io.StringIO(dest.read_text())))
    assert rows[0] == list(df.columns)
    units = load_results(out).attrs["study"]["units"]
    assert rows[1] == [units.get(c, "") for c in df.columns]  # the machine names: N.m
    assert rows[1][rows[0].index("leg[2].joint[3].tau.peak")] == "N.m"
    assert len(rows) == 2 + len(df)
    for row, (_, want) in zip(rows[2:], df.iterrows(), strict=True):
        for text, (col, v) in zip(row, want.items(), strict=True):
            if isinstance(v, float):
                assert (text == "" and math.isnan(v)) or float(text) == v, (col, text, v)
            elif isinstance(v, (bool, np.bool_)):
                assert text == str(v), col
            else:
                assert text == ("" if v is None else str(v)), (col, text, v)
    r = run_cli(["export", str(out), "--csv", "-"], cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.splitlines()[0] == ",".join(df.columns)


def test_columns_command_lists_every_column_with_units_for_people(grid, study_fmu, tmp_path):
    df, out = grid
    toml = tmp_path / "grid.toml"  # conftest's grid spec as a file
    toml.write_text(
        f'fmu = "{study_fmu}"\non_invalid = "record"\n[scenario]\nstop_time = 1.2\n'
        '[parameters."contact.k"]\nlogspace = [1e4, 1e6, 3]\n[parameters."contact.c1"]\nlinspace = [300.0, 1500.0, 3]\n'
        '[[points]]\n"wheel.radius" = 0.2\n'
    )
    for source in (str(toml), str(out)):
        r = run_cli(["columns", source], cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        lines = [ln.split("\t") for ln in r.stdout.splitlines()]
        assert lines[0] == ["column", "unit", "description"]
        by = {ln[0]: ln for ln in lines[1:]}
        assert set(by) == set(df.columns), source  # what the study writes, no more, no less
        assert by["leg[2].joint[3].tau.peak"][1:] == ["N·m", "peak |tau| of the joint's load torque"]
        assert by["contact.c1"][1] == "N·s/m" and by["contact.c1"][2]  # the modelDescription's words
        assert by["tilt.max"][1] == "rad"
        assert all(ln[2] for ln in lines[1:]), [ln[0] for ln in lines[1:] if not ln[2]]


def test_summary_units_for_people_and_machine_names_stored(grid, study_fmu):
    df, out = grid
    text = summarize(df, spec_mod.from_dict(spec(study_fmu)), ran=len(df), skipped=0, elapsed=1.0, out=out)
    assert "leg[2].joint[3].tau.peak [N·m]" in text and "N.m" not in text
    # the verdict's threshold in the unit of the metric it is compared with (tilt.max in rad)
    assert f"fell: tilt.max > {math.radians(30):.4g} rad (30°)" in text
    assert load_results(out).attrs["study"]["units"]["leg[2].joint[3].tau.peak"] == "N.m"


def test_significant_digits_not_fixed_decimals():
    t = pd.DataFrame({"parameter": ["a", "b"], "scale": ["linear"] * 2, "mu_star": [1.234567e-5, 12.5]})
    text = sensitivity.format_table(t)
    assert "1.235e-05" in text and "12.5" in text and "0.0000" not in text


def test_sobol_interval_wider_than_the_index_warns_with_the_n_that_would_do(study_fmu):
    s = spec_mod.from_dict(
        {
            "fmu": study_fmu,
            "design": "sobol",
            "samples": 8,
            "parameters": {"contact.k": {"min": 1e4, "max": 1e6}, "contact.c1": {"min": 300.0, "max": 900.0}},
        }
    )
    t = pd.DataFrame(
        {
            "parameter": ["contact.k", "contact.c1"],
            "scale": ["linear"] * 2,
            "S1": [-0.0704, 0.6],
            "S1_conf": [56.9, 0.05],
            "ST": [0.5, 0.7],
            "ST_conf": [0.1, 0.9],
        }
    )
    warnings = sensitivity.too_wide(s, t)
    # the half-width shrinks as 1/sqrt(N): N (c / |S|)^2, up to Saltelli's power of 2
    need_s1 = 2 ** math.ceil(math.log2(8 * (56.9 / 0.0704) ** 2))
    need_st = 2 ** math.ceil(math.log2(8 * (0.9 / 0.7) ** 2))
    assert warnings == [
        f"contact.k: S1 = -0.0704 ± 56.9: the confidence interval is wider than the index at samples = 8; "
        f"about samples = {need_s1} would narrow it below the index",
        f"contact.c1: ST = 0.7 ± 0.9: the confidence interval is wider than the index at samples = 8; "
        f"about samples = {need_st} would narrow it below the index",
    ]


def test_report_says_what_the_stop_time_is(grid, tmp_path):
    from triwheel_study import write_report

    df, _ = grid
    page = write_report(df, tmp_path / "r1").read_text()
    assert "stop time 1.2 s," in page and f"tilt.max &gt; {math.radians(30):.4g} rad (30°)" in page
    assert "Drive sizing" in page and (tmp_path / "r1" / "sizing" / "torque_speed.png").is_file()
    meta = df.attrs["study"]
    df = df.copy()  # the module's grid stays as it is
    df.attrs = {"study": {**meta, "scenario": {**meta["scenario"], "stop_time": None}}}
    page = html.unescape(write_report(df, tmp_path / "r2").read_text())
    assert "default experiment s" not in page and "stop time of the FMU's default experiment," in page


def test_heatmap_of_a_scattered_design_has_readable_ticks(tmp_path, monkeypatch):
    """A heatmap of LHS data had a cell column and an overlapping tick per distinct value."""
    rng = np.random.default_rng(1)
    n = 60
    df = pd.DataFrame(
        {
            "contact.k": 10 ** rng.uniform(4, 6, n),
            "contact.c1": rng.uniform(300, 1500, n),
            "m": rng.uniform(0, 1, n),
            "status": "ok",
        }
    )
    df.attrs["study"] = {"units": {"contact.k": "N/m", "contact.c1": "N.s/m", "m": "N.m"}}
    figs = []
    monkeypatch.setattr(plot, "_save", lambda fig, png, dpi=120: figs.append(fig))
    plot.heatmap(df, "m", "contact.k", "contact.c1", tmp_path / "h.png")
    fig = figs[0]
    fig.canvas.draw()
    ax = fig.axes[0]
    renderer = fig.canvas.get_renderer()
    for labels in (ax.get_xticklabels(), ax.get_yticklabels()):
        boxes = [t.get_window_extent(renderer) for t in labels if t.get_text() and t.get_visible()]
        assert 2 <= len(boxes) <= 12
        assert not any(a.overlaps(b) for k, a in enumerate(boxes) for b in boxes[k + 1 :])
    assert ax.get_xlabel() == "contact.k [N/m]" and ax.get_ylabel() == "contact.c1 [N·s/m]"


def test_a_closed_output_pipe_ends_quietly(grid, tmp_path):
    """`columns DIR | head -1`: no BrokenPipeError traceback, the SIGPIPE status."""
    import os
    import subprocess
    import sys

    _, out = grid
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    for args in (["columns", str(out)], ["export", str(out), "--csv", "-"]):
        proc = subprocess.Popen(
            [sys.executable, "-m", "triwheel_study", *args],
            cwd=tmp_path,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )
        proc.stdout.close()  # the reader goes before the first byte (the output fits a pipe's buffer)
        err = proc.stderr.read().decode()
        assert (proc.wait(timeout=60), err) == (141, ""), args
