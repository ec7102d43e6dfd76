"""PNG plots of a study: a metric over two swept parameters (heatmap) or over one (lines).

Log axes are chosen when a parameter's values are positive and span more than a decade,
since stiffness sweeps are log-spaced and a linear axis would crowd all but the last column.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def _logish(v):
    v = np.asarray(v, dtype=float)
    return bool(np.all(v > 0) and v.max() / v.min() > 10)


def heatmap(df, metric, x, y, png):
    ok = df[df["status"] == "ok"]
    table = ok.pivot_table(index=y, columns=x, values=metric, aggfunc="mean")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    im = ax.imshow(table.values.astype(float), origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(table.columns)), [f"{v:.3g}" for v in table.columns])
    ax.set_yticks(range(len(table.index)), [f"{v:.3g}" for v in table.index])
    for (r, c), val in np.ndenumerate(table.values.astype(float)):
        if np.isfinite(val):
            ax.text(c, r, f"{val:.3g}", ha="center", va="center", color="w", fontsize=8)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    fig.colorbar(im, ax=ax, label=metric)
    ax.set_title(metric)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def line(df, metric, x, png, by=None):
    """One line per value of `by` (another swept parameter), if given."""
    ok = df[df["status"] == "ok"].sort_values(x)
    fig, ax = plt.subplots(figsize=(6, 4))
    groups = ok.groupby(by) if by else [(None, ok)]
    for val, g in groups:
        ax.plot(g[x], g[metric], "o-", label=None if by is None else f"{by} = {val:.4g}")
    if _logish(ok[x]):
        ax.set_xscale("log")
    ax.set_xlabel(x)
    ax.set_ylabel(metric)
    if by:
        ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)
