"""PNG plots of a study, every axis, colour bar and title with names and units.

- heatmap: a metric over two swept parameters; line: over one (one line per value of a
  third); small_multiples: one metric against every parameter (the report's); indices: a
  bar plot of sensitivity indices with their confidence intervals.

Units come from the results' metadata (`df.attrs["study"]`, from the modelDescription);
titles carry the parameter's description from the modelDescription where there is one.
Log axes for parameters the spec spaces or samples on a log scale; for others (explicit
values) when their values are positive and span more than a decade, since a linear axis
would crowd all but the last of a log-spaced sweep.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from .meta import label, unit

VERDICT_COLOURS = {"ok": "tab:blue", "fell": "tab:orange", "sank": "tab:red"}


def _logish(v):
    v = np.asarray(v, dtype=float)
    v = v[np.isfinite(v)]
    return bool(v.size and np.all(v > 0) and v.max() / v.min() > 10)


def _log_axis(values, name, meta):
    """Log axis for a parameter sampled or spaced on a log scale (from the stored spec);
    for other parameters, when positive values span more than a decade."""
    entry = ((meta or {}).get("spec") or {}).get("parameters", {}).get(name)
    if isinstance(entry, dict):
        if "logspace" in entry or entry.get("scale") == "log":
            return True
        if "linspace" in entry or "min" in entry:
            return False
    return _logish(values)


def _meta(df):
    return df.attrs.get("study") or {}


def _ran(df):
    return df[df["status"] == "ok"]


def _texts(fig):
    """Every label, title and colour-bar label of a figure (returned by each plot, so a test
    can check the names and units that are drawn)."""
    out = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    for ax in fig.axes:
        out += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel()]
    return [t for t in out if t]


def _save(fig, png, dpi=120):
    texts = _texts(fig)
    fig.tight_layout()
    fig.savefig(png, dpi=dpi)
    plt.close(fig)
    return texts


# Above this many distinct values on an axis the design is scattered (lhs, sobol, morris), not a
# grid: a cell per value would be a column of slivers with one overlapping tick each.
GRID_MAX = 12


def heatmap(df, metric, x, y, png):
    """A grid's cells coloured by the metric; a scattered design's points coloured by it."""
    meta = _meta(df)
    ran = _ran(df)
    if ran[x].nunique() > GRID_MAX or ran[y].nunique() > GRID_MAX:
        return _scatter_map(ran, metric, x, y, png, meta)
    table = ran.pivot_table(index=y, columns=x, values=metric, aggfunc="mean")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    im = ax.imshow(table.values.astype(float), origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(table.columns)), [f"{v:.3g}" for v in table.columns])
    ax.set_yticks(range(len(table.index)), [f"{v:.3g}" for v in table.index])
    for (r, c), val in np.ndenumerate(table.values.astype(float)):
        if np.isfinite(val):
            ax.text(c, r, f"{val:.3g}", ha="center", va="center", color="w", fontsize=8)
    ax.set_xlabel(label(x, meta))
    ax.set_ylabel(label(y, meta))
    fig.colorbar(im, ax=ax, label=label(metric, meta))
    ax.set_title(f"{label(metric, meta)}\nover {x} and {y}", fontsize=10)
    return _save(fig, png)


def _scatter_map(ran, metric, x, y, png, meta):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    sc = ax.scatter(ran[x], ran[y], c=ran[metric].astype(float), cmap="viridis", s=28, edgecolors="none")
    if _log_axis(ran[x], x, meta):
        ax.set_xscale("log")
    if _log_axis(ran[y], y, meta):
        ax.set_yscale("log")
    ax.set_xlabel(label(x, meta))
    ax.set_ylabel(label(y, meta))
    ax.grid(True, alpha=0.3)
    fig.colorbar(sc, ax=ax, label=label(metric, meta))
    ax.set_title(f"{label(metric, meta)}\nover {x} and {y} ({len(ran)} runs)", fontsize=10)
    return _save(fig, png)


def line(df, metric, x, png, by=None):
    """One line per value of `by` (another swept parameter), if given."""
    meta = _meta(df)
    ok = _ran(df).sort_values(x)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    groups = ok.groupby(by) if by else [(None, ok)]
    for val, g in groups:
        ax.plot(g[x], g[metric], "o-", label=None if by is None else f"{by} = {val:.4g} {unit(by, meta)}".rstrip())
    if _log_axis(ok[x], x, meta):
        ax.set_xscale("log")
    ax.set_xlabel(label(x, meta))
    ax.set_ylabel(label(metric, meta))
    ax.set_title(f"{label(metric, meta)} over {x}", fontsize=10)
    if by:
        ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    return _save(fig, png)


def small_multiples(df, metric, params, png):
    """The metric against each parameter, one panel each, points coloured by verdict."""
    meta = _meta(df)
    ok = df[df["status"] == "ok"]
    n = max(1, len(params))
    cols = min(3, n)
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, p in zip(axes.flat, params, strict=False):  # the last row may have spare axes
        for v, g in ok.groupby("verdict"):
            ax.plot(g[p], g[metric], "o", ms=3.5, alpha=0.7, color=VERDICT_COLOURS.get(v, "k"), label=v)
        if _log_axis(ok[p], p, meta):
            ax.set_xscale("log")
        ax.set_xlabel(label(p, meta))
        ax.set_ylabel(label(metric, meta))
        desc = (meta.get("descriptions") or {}).get(p, "")
        if desc:  # the modelDescription's words for the parameter
            ax.set_title(desc if len(desc) <= 48 else desc[:47] + "…", fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, title="verdict", title_fontsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(label(metric, meta), fontsize=11)
    return _save(fig, png, dpi=110)


def indices(table, metric, meta, png):
    """Bar plot of sensitivity indices (sensitivity.analyze's table) with conf. intervals."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    x = np.arange(len(table))
    names = [
        f"{p}\n[{unit(p, meta)}{', log10' if s == 'log' else ''}]"
        for p, s in zip(table["parameter"], table["scale"], strict=True)
    ]
    if "ST" in table:
        w = 0.38
        ax.bar(x - w / 2, table["S1"], w, yerr=table["S1_conf"], capsize=3, label="first order S1")
        ax.bar(x + w / 2, table["ST"], w, yerr=table["ST_conf"], capsize=3, label="total order ST")
        ax.set_ylabel("Sobol' index [-] (share of the variance)")
        kind = "Sobol'"
        # An index is a share in [0, 1] (estimates stray a little outside); a bootstrap
        # interval of +-57 would squash every bar flat, so the axis shows the indices, and
        # the cut error bars are said to be cut (the warning gives the N that would do).
        vals = np.concatenate([table["S1"].to_numpy(float), table["ST"].to_numpy(float)])
        vals = vals[np.isfinite(vals)]
        lo, hi = min(0.0, vals.min(initial=0.0)) - 0.1, max(1.0, vals.max(initial=1.0)) + 0.1
        ax.set_ylim(lo, hi)
        tops = np.concatenate([table["S1"] + table["S1_conf"], table["ST"] + table["ST_conf"]])
        bottoms = np.concatenate([table["S1"] - table["S1_conf"], table["ST"] - table["ST_conf"]])
        if np.nanmax(tops) > hi or np.nanmin(bottoms) < lo:
            ax.text(
                0.01,
                0.99,
                "error bars cut at the axis: intervals wider than the indices",
                transform=ax.transAxes,
                va="top",
                fontsize=7,
                color="tab:red",
            )
    else:
        ax.bar(x, table["mu_star"], 0.6, yerr=table["mu_star_conf"], capsize=3, label="mu*")
        ax.set_ylabel(f"Morris mu* [{unit(metric, meta) or '-'}] (effect over the whole range)")
        kind = "Morris"
    ax.set_xticks(x, names, fontsize=8)
    ax.axhline(0, color="k", lw=0.6)
    ax.legend(fontsize=8)
    ax.set_title(f"{kind} sensitivity of {label(metric, meta)}", fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    return _save(fig, png)
