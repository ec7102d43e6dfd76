"""Global sensitivity analysis with SALib: Sobol' (Saltelli sampling) and Morris designs.

Why SALib: a well-kept, widely cited implementation of the samplers and estimators
(Saltelli 2002/2010 and Jansen estimators for first- and total-order indices with bootstrap
confidence intervals; Morris elementary effects with mu*, sigma), so this module only maps
a study's parameters to SALib's unit problem and back.

- design = "sobol": SALib.sample.sobol.sample (scrambled Sobol' sequence, Saltelli's
  scheme), N base samples -> N (d + 2) runs (N (2d + 2) with second_order = true);
- design = "morris": SALib.sample.morris.sample, r trajectories on `levels` levels ->
  r (d + 1) runs;
- a parameter with scale = "log" is sampled uniformly in log10 of its value (indices then
  refer to the decades of, e.g., a stiffness, not to its linear range).

The sample matrix is rebuilt from the spec (it is seeded and stored with the results), each
row is matched to its run by the point's key, so repeated samples (Morris trajectories
share points) are run once and used everywhere they occur. A sample without a value (a
failed or timed-out run) makes the analysis refuse with a count, rather than silently
estimate from a broken design.
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def _salib_problem(bounds: dict) -> dict:
    names = list(bounds)
    b, scales = [], []
    for n in names:
        lo, hi, scale = bounds[n]
        b.append([float(np.log10(lo)), float(np.log10(hi))] if scale == "log" else [lo, hi])
        scales.append(scale)
    return {"num_vars": len(names), "names": names, "bounds": b, "scales": scales}


def _to_values(problem, X):
    cols = {}
    for k, (n, s) in enumerate(zip(problem["names"], problem["scales"], strict=True)):
        cols[n] = 10.0 ** X[:, k] if s == "log" else X[:, k]
    return [{n: float(cols[n][i]) for n in problem["names"]} for i in range(X.shape[0])]


def design(kind, bounds, samples, seed, second_order=False, levels=4):
    """-> (points in sample order, problem) for kind "sobol" or "morris"."""
    import warnings

    problem = _salib_problem(bounds)
    salib = {k: problem[k] for k in ("num_vars", "names", "bounds")}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # SALib's advice on N is checked by spec.py already
        if kind == "sobol":
            from SALib.sample import sobol

            X = sobol.sample(salib, samples, calc_second_order=second_order, scramble=True, seed=seed)
        else:
            from SALib.sample import morris

            X = morris.sample(salib, samples, num_levels=levels, seed=seed)
    problem.update(kind=kind, samples=samples, seed=seed, second_order=second_order, levels=levels)
    return _to_values(problem, X), problem


def _values(study, df, metric):
    if metric not in df:
        raise ValueError(f"no column {metric!r} in the results")
    by_key = df.set_index("key")[metric]
    keys = [study.key(p) for p in study.samples[: study.n_design]]
    y = by_key.reindex(keys).to_numpy(dtype=float)
    missing = int(np.isnan(y).sum())
    if missing:
        raise ValueError(
            f"{missing} of {len(y)} samples have no value of {metric!r} (failed, timed "
            f"out or not run yet); the {study.design} estimators need every sample"
        )
    return y


def analyze(study, df, metric, conf_level=0.95, num_resamples=200) -> pd.DataFrame:
    """Indices of `metric` for each parameter of a sobol or morris study.

    sobol -> columns S1, S1_conf, ST, ST_conf (conf: half-width of the `conf_level`
    bootstrap interval); morris -> mu_star, mu_star_conf, mu, sigma, in the metric's unit:
    SALib's elementary effects are per unit of the normalised range, i.e. the change of the
    metric over the parameter's whole range (min..max, or its decades for log scale).
    """
    p = study.problem
    if p is None:
        raise ValueError(
            f'study {study.name!r} has design {study.design!r}; sensitivity indices need design = "sobol" or "morris"'
        )
    y = _values(study, df, metric)
    salib = {k: p[k] for k in ("num_vars", "names", "bounds")}
    if p["kind"] == "sobol":
        from SALib.analyze import sobol

        r = sobol.analyze(
            salib,
            y,
            calc_second_order=p["second_order"],
            num_resamples=num_resamples,
            conf_level=conf_level,
            seed=p["seed"],
        )
        cols = ("S1", "S1_conf", "ST", "ST_conf")
    else:
        from SALib.analyze import morris

        X = np.array(
            [
                [np.log10(pt[n]) if s == "log" else pt[n] for n, s in zip(p["names"], p["scales"], strict=True)]
                for pt in study.samples[: len(y)]
            ]
        )
        r = morris.analyze(
            salib, X, y, num_resamples=num_resamples, conf_level=conf_level, num_levels=p["levels"], seed=p["seed"]
        )
        cols = ("mu_star", "mu_star_conf", "mu", "sigma")
    out = pd.DataFrame({c: np.asarray(r[c], dtype=float) for c in cols})
    out.insert(0, "parameter", p["names"])
    out.insert(1, "scale", p["scales"])
    return out


def format_table(table) -> str:
    """The table as text with 4 significant digits, not 4 decimals: a metric in metres has
    Morris effects of 1e-5, which fixed decimals print as 0.0000."""
    return table.to_string(index=False, float_format=lambda v: f"{v:.4g}")


# index column -> its confidence column, per design
_CONF = {"sobol": (("S1", "S1_conf"), ("ST", "ST_conf")), "morris": (("mu_star", "mu_star_conf"),)}


def too_wide(study, table) -> list:
    """One line per index whose confidence interval is wider than the index itself (so its
    sign and size are not known), with the smallest sample count that would narrow it enough.

    The bootstrap interval's half-width shrinks as 1/sqrt(N) (N Sobol' base samples, r Morris
    trajectories), so an interval c at N becomes narrower than |S| from N (c / |S|)^2 on; for
    Sobol' that is rounded up to the power of 2 the design needs. An estimate from one study,
    not a guarantee: the next study's indices move too.
    """
    p = study.problem or {}
    kind, n = p.get("kind"), p.get("samples")
    lines = []
    for _, r in table.iterrows():
        for idx, conf in _CONF.get(kind, ()):
            s, c = float(r[idx]), float(r[conf])
            if not (np.isfinite(s) and np.isfinite(c)) or c <= abs(s):
                continue
            need = n * (c / abs(s)) ** 2 if s != 0 else np.inf
            if not np.isfinite(need):
                more = "the index is 0, no N resolves it"
            else:
                need = int(np.ceil(need))
                if kind == "sobol":
                    need = 1 << max(0, need - 1).bit_length()
                word = "samples = " if kind == "sobol" else "samples (trajectories) = "
                more = f"about {word}{need} would narrow it below the index"
            lines.append(
                f"{r['parameter']}: {idx} = {s:.3g} ± {c:.3g}: the confidence interval is wider than the index "
                f"at samples = {n}; {more}"
            )
    return lines
