"""Summary metrics of one run, computed from fmpy's result array.

The same function serves the workers and the tests, so "bit-identical to a single fmpy run"
means the simulation itself is reproduced, not that two metric codes happen to agree.

Conventions (documented here because the Parquet columns carry no units):
- contact of leg i means `leg[i].contact.fz > 0` at an output sample;
- slip distance integrates `leg[i].contact.slip` (m/s) by the trapezoid rule over output
  intervals whose both ends are in contact; `max_distance` is the largest single stance
  episode, `total` the sum over the run;
- liftoff is the first sample out of contact after one in contact; landing the first sample
  back in contact at least 20 ms after that liftoff (so contact chatter at liftoff is not a
  landing); NaN when it does not happen within the run;
- tilt is hypot(roll, pitch) in rad; the robot *fell* if tilt ever exceeds 30 deg or body.z
  drops below half its initial value (the platform cannot get that low while walking:
  the gait holds it at 0.10 m); `fell_time` is the first such sample.
"""

from __future__ import annotations

import math

import numpy as np

LEGS = (1, 2, 3)
JOINTS = (1, 2, 3)
LANDING_GAP = 0.02
FALL_TILT = math.radians(30.0)
FALL_Z_FRACTION = 0.5


def outputs(groups) -> list:
    names = set()
    for i in LEGS:
        for j in JOINTS:
            if "torque" in groups or "power" in groups:
                names.add(f"leg[{i}].joint[{j}].tau")
            if "power" in groups:
                names.add(f"leg[{i}].joint[{j}].qd")
        if {"penetration"} & set(groups):
            names.add(f"leg[{i}].contact.penetration")
        if {"slip", "events"} & set(groups):
            names.add(f"leg[{i}].contact.fz")
        if "slip" in groups:
            names.add(f"leg[{i}].contact.slip")
    if {"tilt", "fell"} & set(groups):
        names |= {"body.roll", "body.pitch"}
    if "fell" in groups:
        names.add("body.z")
    return sorted(names)


def names(groups) -> list:
    """Metric column names in a fixed order, so failed rows get the same (NaN) columns."""
    cols = []
    for i in LEGS:
        for j in JOINTS:
            if "torque" in groups:
                cols += [f"leg[{i}].joint[{j}].tau.peak", f"leg[{i}].joint[{j}].tau.rms"]
            if "power" in groups:
                cols.append(f"leg[{i}].joint[{j}].power.peak")
    if "penetration" in groups:
        cols += ["penetration.max"] + [f"leg[{i}].penetration.max" for i in LEGS]
    if "slip" in groups:
        for i in LEGS:
            cols += [f"leg[{i}].slip.max_distance", f"leg[{i}].slip.total"]
    if "tilt" in groups:
        cols.append("tilt.max")
    if "events" in groups:
        for i in LEGS:
            cols += [f"leg[{i}].liftoff", f"leg[{i}].landing"]
    if "fell" in groups:
        cols += ["fell", "fell_time"]
    return cols


def _events(t, c):
    lift = land = math.nan
    down = np.flatnonzero(c[:-1] & ~c[1:]) + 1
    if down.size:
        lift = float(t[down[0]])
        up = np.flatnonzero(~c[:-1] & c[1:]) + 1
        up = up[t[up] >= lift + LANDING_GAP - 1e-12]
        if up.size:
            land = float(t[up[0]])
    return lift, land


def _slip(t, s, c):
    both = c[:-1] & c[1:]
    seg = np.where(both, 0.5 * (s[:-1] + s[1:]) * np.diff(t), 0.0)
    if not both.any():
        return 0.0, 0.0
    episode = np.cumsum(~both)  # constant along a run of in-contact intervals
    per = np.bincount(episode[both], weights=seg[both])
    return float(per.max()), float(seg.sum())


def compute(res, groups) -> dict:
    t = res["time"]
    m = {}
    for i in LEGS:
        for j in JOINTS:
            if "torque" in groups or "power" in groups:
                tau = res[f"leg[{i}].joint[{j}].tau"]
            if "torque" in groups:
                m[f"leg[{i}].joint[{j}].tau.peak"] = float(np.max(np.abs(tau)))
                m[f"leg[{i}].joint[{j}].tau.rms"] = float(np.sqrt(np.mean(tau * tau)))
            if "power" in groups:
                qd = res[f"leg[{i}].joint[{j}].qd"]
                m[f"leg[{i}].joint[{j}].power.peak"] = float(np.max(np.abs(tau * qd)))
    if "penetration" in groups:
        per = [float(np.max(res[f"leg[{i}].contact.penetration"])) for i in LEGS]
        m["penetration.max"] = max(per)
        for i, p in zip(LEGS, per):
            m[f"leg[{i}].penetration.max"] = p
    if "slip" in groups:
        for i in LEGS:
            c = res[f"leg[{i}].contact.fz"] > 0
            m[f"leg[{i}].slip.max_distance"], m[f"leg[{i}].slip.total"] = _slip(
                t, res[f"leg[{i}].contact.slip"], c)
    if {"tilt", "fell"} & set(groups):
        tilt = np.hypot(res["body.roll"], res["body.pitch"])
    if "tilt" in groups:
        m["tilt.max"] = float(np.max(tilt))
    if "events" in groups:
        for i in LEGS:
            m[f"leg[{i}].liftoff"], m[f"leg[{i}].landing"] = _events(t, res[f"leg[{i}].contact.fz"] > 0)
    if "fell" in groups:
        z = res["body.z"]
        bad = (tilt > FALL_TILT) | (z < FALL_Z_FRACTION * z[0])
        m["fell"] = bool(bad.any())
        m["fell_time"] = float(t[np.argmax(bad)]) if bad.any() else math.nan
    return m
