"""Generate the frozen reference profiles (not run by the tests).

    .venv/bin/python validation/make_reference.py [--fmu target/fmu/TriWheel.fmu] [--only NAME ...]

regenerates every profile of SETTINGS below (or only the named ones):

* default_experiment: the FMU's default start values (this is also the "default" contact
  setting, contact.k = 1e5 N/m, contact.c1 = contact.c2 = 800 N.s/m);
* contact_soft: contact.k = 1e4 N/m, contact.c1 = contact.c2 = 261 N.s/m;
* contact_stiff: contact.k = 1e7 N/m, contact.c1 = contact.c2 = 8246 N.s/m (about 12 s);
* law_paper_coulomb, law_hunt_crossley: the other contact laws (contact.law = 1, 2) on the
  default ground (Hunt-Crossley with the k that gives the paper's static sinkage).

Each runs the FMU under fmpy (0..4.6 s, output interval 1 ms, the FMU's default start values
plus the setting's) and writes, for NAME in SETTINGS,

* validation/reference/NAME.csv: time, the nine joint torques
  `leg[i].joint[j].tau` (N.m) and the nine contact forces `leg[i].contact.f{x,y,z}` (N), every
  number in Python's shortest round-trip form (the doubles are stored exactly);
* validation/reference/NAME.json: the experiment, every parameter start value (setting applied),
  the generator command, tool versions, the FMU's GUID and sha256, the git commit it was built
  from, the comparison tolerances and the sha256 of the CSV.

Before freezing, every row is checked against the independent Pinocchio reference
(validation/pinocchio_model.py, built with the same parameters) to 1e-8 N.m / 1e-8 N (contact
points 1e-12 m; on the stiff ground 1e-6 N.m / 1e-5 N, see GATE), so a profile that disagrees with it is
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

# Sibling modules of validation/: on sys.path when this runs as a script (the script's own
# directory comes first) and, for the tests that import this table, by pytest's `pythonpath`
# (validation/pyproject.toml).
from pinocchio_model import LEGS, LINKS, TriWheelPinocchio, read_parameters
from pointwise import state_at  # the same state reconstruction as the tests

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

STOP_TIME = 4.6
OUTPUT_INTERVAL = 1e-3
TOL_TAU = 1e-9  # N.m, frozen profile vs current run
TOL_FORCE = 1e-9  # N
# name -> (start values on top of the FMU's defaults, description); tests import this table.
SETTINGS = {
    "default_experiment": ({}, "default experiment"),
    "contact_soft": ({"contact.k": 1e4, "contact.c1": 261.0, "contact.c2": 261.0}, "soft ground"),
    "contact_stiff": ({"contact.k": 1e7, "contact.c1": 8246.0, "contact.c2": 8246.0}, "stiff ground"),
    # The other contact laws on the default ground. Hunt-Crossley's k (N/m^1.5) gives the paper's
    # static sinkage under the mean foot load F = m g / 3 = 16.68 N: k = 1e5^1.5 F^-0.5
    # (docs/contact-laws.md); its default alpha gives the paper's c1 there.
    "law_paper_coulomb": ({"contact.law": 1}, "paper_coulomb law, mu = 0.8"),
    "law_hunt_crossley": ({"contact.law": 2, "contact.k": 7.74e6}, "hunt_crossley law, the paper's sinkage"),
}
# The laws' settings, for the tests that run every law.
LAW_SETTINGS = ["law_paper_coulomb", "law_hunt_crossley"]
# Pinocchio gate (max abs FMU - reference over every output time). The reference rebuilds the
# state from the outputs, and the contact points it recomputes agree with the FMU's to about
# 1e-13 m; the ground law multiplies that by k, so on the stiff ground (k = 1e7 N/m) the forces
# can only agree to ~1e-6 N (measured 1.14e-6 N, torques 1.03e-7 N.m). Its gate is therefore
# stated as a contact-point error: 1e-12 m * k = 1e-5 N, and 1e-6 N.m for the torques (force
# times a lever of at most 0.1 m). Every other setting keeps the 1e-8 gate.
GATE_DEFAULT = {"foot_m": 1e-12, "force_N": 1e-8, "tau_Nm": 1e-8}
GATE = {"contact_stiff": {"foot_m": 1e-12, "force_N": 1e-5, "tau_Nm": 1e-6}}
TORQUES = [f"leg[{i}].joint[{j}].tau" for i in LEGS for j in LINKS]
FORCES = [f"leg[{i}].contact.f{ax}" for i in LEGS for ax in "xyz"]
COLUMNS = ["time"] + TORQUES + FORCES


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def load_profile(name, directory=HERE / "reference"):
    """A frozen profile as (sidecar, {column: values}), after checking the CSV against the
    checksum its sidecar records."""
    sidecar = json.loads((Path(directory) / f"{name}.json").read_text())
    csv_path = Path(directory) / sidecar["csv"]
    digest = sha256(csv_path)
    assert digest == sidecar["csv_sha256"], (
        f"{csv_path.name}: sha256 {digest} differs from the sidecar's {sidecar['csv_sha256']} "
        f"(regenerate with: {sidecar['generator']})"
    )
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=float)
    return sidecar, {col: data[:, k] for k, col in enumerate(rows[0])}


def git(*args):
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def run_setting(fmu, start_values):
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    return md, simulate_fmu(
        fmu, stop_time=STOP_TIME, output_interval=OUTPUT_INTERVAL, output=outputs, start_values=dict(start_values)
    )


def parameters_of(fmu, start_values):
    """The FMU's parameter start values with the setting's applied (unknown names rejected)."""
    params = read_parameters(fmu)
    unknown = sorted(set(start_values) - set(params))
    if unknown:
        sys.exit(f"setting names unknown parameters: {unknown}")
    params.update(start_values)
    return params


def check_against_pinocchio(params, res, gate):
    model = TriWheelPinocchio(params)
    run = {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}
    worst = {"foot_m": 0.0, "force_N": 0.0, "tau_Nm": 0.0}
    for k in range(len(run["time"])):
        r = model.evaluate(state_at(run, k))
        for a, i in enumerate(LEGS):
            for b, j in enumerate(LINKS):
                worst["tau_Nm"] = max(worst["tau_Nm"], abs(r.tau[a, b] - run[f"leg[{i}].joint[{j}].tau"][k]))
            for c, ax in enumerate("xyz"):
                worst["force_N"] = max(worst["force_N"], abs(r.force[a, c] - run[f"leg[{i}].contact.f{ax}"][k]))
                worst["foot_m"] = max(worst["foot_m"], abs(r.foot[a, c] - run[f"leg[{i}].foot.{ax}"][k]))
    bad = [f"{q} {worst[q]:.3e} > {gate[q]:g}" for q in gate if not worst[q] <= gate[q]]
    if bad:
        sys.exit("refusing to freeze: FMU differs from the Pinocchio reference: " + ", ".join(bad))
    return worst


def freeze(name, args):
    start_values, what = SETTINGS[name]
    csv_name, json_name = f"{name}.csv", f"{name}.json"
    md, res = run_setting(args.fmu, start_values)
    params = parameters_of(args.fmu, start_values)
    gate = GATE.get(name, GATE_DEFAULT)
    worst = check_against_pinocchio(params, res, gate)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / csv_name
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for row in res:
            w.writerow([repr(float(row[c])) for c in COLUMNS])

    status = git("status", "--porcelain", "--", "src", "fmu-build", "Cargo.toml", "Cargo.lock")
    sidecar = {
        "description": f"TriWheel.fmu {what} under fmpy: joint load torques and contact forces",
        "csv": csv_name,
        "csv_sha256": sha256(csv_path),
        "rows": int(len(res)),
        "columns": {c: ("s" if c == "time" else "N.m" if c.endswith(".tau") else "N") for c in COLUMNS},
        "experiment": {
            "start_time": 0.0,
            "stop_time": STOP_TIME,
            "output_interval": OUTPUT_INTERVAL,
            "start_values": dict(start_values) if start_values else "FMU defaults (none set)",
        },
        "tolerances": {"tau_abs_Nm": TOL_TAU, "force_abs_N": TOL_FORCE},
        "generator": "python validation/make_reference.py" + (" --only " + " ".join(args.only) if args.only else ""),
        **({"reason": args.reason} if args.reason else {}),
        "checked_against_pinocchio_max_abs_err": max(worst["force_N"], worst["tau_Nm"]),
        "pinocchio_check": {"max_abs_err": worst, "gate": gate},
        "fmu": {
            "guid": md.guid,
            "sha256": sha256(args.fmu),
            "fmi_version": md.fmiVersion,
            "generation_tool": md.generationTool,
        },
        "source": (
            {"git_commit": args.built_from, "clean_export": True}
            if args.built_from
            else {"git_commit": git("rev-parse", "HEAD"), "rust_sources_dirty": bool(status)}
        ),
        "tools": {
            "python": platform.python_version(),
            "fmpy": fmpy.__version__,
            "numpy": np.__version__,
            "pinocchio": pin.__version__,
            "platform": platform.platform(),
        },
        "parameters": params,
    }
    with open(out / json_name, "w") as f:
        json.dump(sidecar, f, indent=2)
        f.write("\n")
    print(
        f"wrote {csv_path} ({len(res)} rows) and {out / json_name}; Pinocchio check "
        + ", ".join(f"{q} {worst[q]:.3e} (gate {gate[q]:g})" for q in gate)
    )


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "TriWheel.fmu"))
    ap.add_argument("--out", default=str(HERE / "reference"))
    ap.add_argument(
        "--only",
        nargs="+",
        choices=list(SETTINGS),
        metavar="NAME",
        help=f"regenerate only these profiles (of: {', '.join(SETTINGS)}); default all",
    )
    ap.add_argument(
        "--reason", metavar="TEXT", help='why the profiles are regenerated (written into each sidecar as "reason")'
    )
    ap.add_argument(
        "--built-from",
        metavar="COMMIT",
        help="the FMU was built from a clean export (git archive) of COMMIT, not this tree",
    )
    args = ap.parse_args()
    for name in args.only or SETTINGS:
        freeze(name, args)


if __name__ == "__main__":
    main()
