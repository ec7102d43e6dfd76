"""The height map (terrain.kind = height_map, the String parameter terrain.file; issue 33 item 1)
from Python: fmpy sets the file by fmi2SetString and runs the robot standing on a map of a
plane as on the slope terrain; a study names maps relative to its spec, varies them, and ships
each to its workers (mapfiles.py); a spec naming a missing map is refused naming it.
"""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from triwheel_study import run_study, spec as spec_mod
from triwheel_study.spec import SpecError

HEIGHT_MAP = 4  # terrain.kind: after flat, ditch, step, slope


def plane_map(path, slope_rad, h=0.02, half=0.6):
    """A map of the plane z = tan(slope) x at spacing h over +-half m."""
    n = round(2 * half / h) + 1
    lines = [f"# plane rising {slope_rad} rad along x", f"{-half}, {-half}, {h}"]
    row = ",".join(repr(math.tan(slope_rad) * (-half + i * h)) for i in range(n))
    lines += [row] * n
    path.write_text("\n".join(lines) + "\n")
    return path


def test_fmpy_sets_the_map_by_name_and_stands_as_on_the_slope(study_fmu, tmp_path):
    alpha = math.radians(3.0)
    path = plane_map(tmp_path / "plane.csv", alpha)
    common = {"gait.cycles": 0}
    run = dict(stop_time=0.3, output_interval=1e-2, fmi_type="CoSimulation")
    on_map = simulate_fmu(
        study_fmu, start_values={**common, "terrain.kind": HEIGHT_MAP, "terrain.file": str(path)}, **run
    )
    on_slope = simulate_fmu(study_fmu, start_values={**common, "terrain.kind": 3, "terrain.slope": alpha}, **run)
    worst = 0.0
    for name in on_map.dtype.names:
        if name.endswith((".fx", ".fy", ".fz")) or name.startswith("body."):
            worst = max(worst, float(np.max(np.abs(on_map[name] - on_slope[name]))))
    print(f"map of a 3 degree plane against the slope terrain, standing 0.3 s: largest difference {worst:.1e}")
    assert worst < 1e-9


def test_a_study_varies_its_maps_and_ships_them_to_the_workers(study_fmu, client, tmp_path):
    maps = tmp_path / "maps"
    maps.mkdir()
    plane_map(maps / "level.csv", 0.0)
    plane_map(maps / "incline.csv", math.radians(4.0))
    specs = tmp_path / "specs"
    specs.mkdir()
    toml = specs / "maps.toml"
    toml.write_text(
        f'name = "maps"\nfmu = {str(study_fmu)!r}\n'
        "[scenario]\nstop_time = 0.2\noutput_interval = 1e-3\n"
        f"[scenario.fixed]\n'terrain.kind' = {HEIGHT_MAP}\n'gait.cycles' = 0\n"
        '[parameters."terrain.file"]\nvalues = ["../maps/level.csv", "../maps/incline.csv"]\n'
    )
    study = spec_mod.load(str(toml))
    files = sorted(p["terrain.file"] for p in study.points)
    assert files == sorted(str((maps / n).resolve()) for n in ("level.csv", "incline.csv"))
    df = run_study(str(toml), scheduler=client, out=tmp_path / "out", progress=False, summary=False)
    assert len(df) == 2 and (df["status"] == "ok").all(), df[["status", "message"]]
    level = df[df["terrain.file"].str.endswith("level.csv")].iloc[0]
    incline = df[df["terrain.file"].str.endswith("incline.csv")].iloc[0]
    numeric = [c for c in df.columns if df[c].dtype.kind == "f" and c not in ("t_end",)]
    assert any(level[c] != incline[c] for c in numeric), "the two maps gave the same run"
    # Each worker holds its own copy of both maps, by content hash.
    shipped = client.run(
        lambda dask_worker: sorted(
            n for n in __import__("os").listdir(dask_worker.local_directory) if n.startswith("triwheel_map_")
        )
    )
    assert shipped and all(len(v) >= 2 for v in shipped.values()), shipped


def test_a_spec_naming_a_missing_map_is_refused_naming_it(study_fmu, tmp_path):
    d = {
        "name": "missing",
        "fmu": study_fmu,
        "scenario": {"stop_time": 0.1, "fixed": {"terrain.kind": HEIGHT_MAP, "terrain.file": "nowhere.csv"}},
        "points": [{"contact.k": 2e5}],
    }
    with pytest.raises(SpecError) as e:
        spec_mod.from_dict(d, base=tmp_path)
    assert "nowhere.csv" in str(e.value) and "no file" in str(e.value)
