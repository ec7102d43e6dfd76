"""Generate the frozen reference profile of the default experiment (not run by the tests).

    .venv/bin/python validation/make_reference.py [--fmu target/fmu/TriWheel.fmu]

Runs the FMU under fmpy (0..4.6 s, output interval 1 ms, the FMU's default start values) and
writes

* validation/reference/default_experiment.csv: time, the nine joint torques
  `leg[i].joint[j].tau` (N.m) and the nine contact forces `leg[i].contact.f{x,y,z}` (N), every
  number in Python's shortest round-trip form (the doubles are stored exactly);
* validation/reference/default_experiment.json: the experiment, every parameter start value,
  the generator command, tool versions, the FMU's GUID and sha256, the git commit it was built
  from, the comparison tolerances and the sha256 of the CSV.

Before freezing, every row is checked against the independent Pinocchio reference
(validation/pinocchio_model.py) to 1e-8 N.m / 1e-8 N, so a profile that disagrees with it is
never written. Regenerate only on a deliberate model change, and say why in the commit.
"""

import argparse
import csv
import hashlib
import json
import platform
import subprocess
import sys
from pathlib import Path

import fmpy
import numpy as np
import pinocchio as pin
from fmpy import read_model_description, simulate_fmu

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from pinocchio_model import LEGS, LINKS, TriWheelPinocchio, read_parameters  # noqa: E402

STOP_TIME = 4.6
OUTPUT_INTERVAL = 1e-3
TOL_TAU = 1e-9  # N.m, frozen profile vs current run
TOL_FORCE = 1e-9  # N
CSV_NAME = "default_experiment.csv"
JSON_NAME = "default_experiment.json"
TORQUES = [f"leg[{i}].joint[{j}].tau" for i in LEGS for j in LINKS]
FORCES = [f"leg[{i}].contact.f{ax}" for i in LEGS for ax in "xyz"]
COLUMNS = ["time"] + TORQUES + FORCES


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def git(*args):
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def run_default(fmu):
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    return md, simulate_fmu(fmu, stop_time=STOP_TIME, output_interval=OUTPUT_INTERVAL, output=outputs)


def check_against_pinocchio(fmu, res):
    from test_pinocchio_pointwise import state_at  # same state reconstruction as the test

    model = TriWheelPinocchio.from_fmu(fmu)
    run = {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}
    worst = 0.0
    for k in range(len(run["time"])):
        r = model.evaluate(state_at(run, k))
        for a, i in enumerate(LEGS):
            for b, j in enumerate(LINKS):
                worst = max(worst, abs(r.tau[a, b] - run[f"leg[{i}].joint[{j}].tau"][k]))
            for c, ax in enumerate("xyz"):
                worst = max(worst, abs(r.force[a, c] - run[f"leg[{i}].contact.f{ax}"][k]))
    if not worst <= 1e-8:
        sys.exit(f"refusing to freeze: FMU differs from the Pinocchio reference by {worst:.3e} (> 1e-8)")
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "TriWheel.fmu"))
    ap.add_argument("--out", default=str(HERE / "reference"))
    ap.add_argument("--built-from", metavar="COMMIT",
                    help="the FMU was built from a clean export (git archive) of COMMIT, not this tree")
    args = ap.parse_args()

    md, res = run_default(args.fmu)
    worst = check_against_pinocchio(args.fmu, res)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / CSV_NAME
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for row in res:
            w.writerow([repr(float(row[c])) for c in COLUMNS])

    status = git("status", "--porcelain", "--", "src", "fmu-build", "Cargo.toml", "Cargo.lock")
    sidecar = {
        "description": "TriWheel.fmu default experiment under fmpy: joint load torques and contact forces",
        "csv": CSV_NAME,
        "csv_sha256": sha256(csv_path),
        "rows": int(len(res)),
        "columns": {c: ("s" if c == "time" else "N.m" if c.endswith(".tau") else "N") for c in COLUMNS},
        "experiment": {"start_time": 0.0, "stop_time": STOP_TIME, "output_interval": OUTPUT_INTERVAL,
                       "start_values": "FMU defaults (none set)"},
        "tolerances": {"tau_abs_Nm": TOL_TAU, "force_abs_N": TOL_FORCE},
        "generator": " ".join(["python", "validation/make_reference.py"] + sys.argv[1:]),
        "checked_against_pinocchio_max_abs_err": worst,
        "fmu": {"guid": md.guid, "sha256": sha256(args.fmu), "fmi_version": md.fmiVersion,
                "generation_tool": md.generationTool},
        "source": ({"git_commit": args.built_from, "clean_export": True} if args.built_from else
                   {"git_commit": git("rev-parse", "HEAD"), "rust_sources_dirty": bool(status)}),
        "tools": {"python": platform.python_version(), "fmpy": fmpy.__version__, "numpy": np.__version__,
                  "pinocchio": pin.__version__, "platform": platform.platform()},
        "parameters": read_parameters(args.fmu),
    }
    with open(out / JSON_NAME, "w") as f:
        json.dump(sidecar, f, indent=2)
        f.write("\n")
    print(f"wrote {csv_path} ({len(res)} rows) and {out / JSON_NAME}; Pinocchio check {worst:.3e}")


if __name__ == "__main__":
    main()
