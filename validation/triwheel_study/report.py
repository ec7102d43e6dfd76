"""`python -m triwheel_study report RESULTS`: one HTML page (index.html + PNGs in RESULTS/report/).

Sections: the study (FMU GUID and sha256, scenario, verdict thresholds, tool versions), the
design (each parameter with unit, description and range), verdict counts, a summary table
of the metrics with units, per metric small multiples against each parameter (points
coloured by verdict), sensitivity indices with a bar plot (sobol and morris designs), the
worst and best runs of the first metric, the drive sizing (sizing.py, when the study has the
group), and the runs that failed with their messages.
Everything is read from the results directory and its stored metadata.
"""

from __future__ import annotations

import html
from pathlib import Path

import pandas as pd

from . import plot
from .meta import label, people_unit, slug as _slug, unit
from .metrics import verdict_rule

DEFAULT_METRICS = ("leg[2].joint[3].tau.peak", "penetration.max", "tilt.max", "tau.ref_deviation")
N_EXTREME = 5


def _table(df: pd.DataFrame, meta, header_units=True) -> str:
    head = "".join(f"<th>{html.escape(label(c, meta) if header_units else c)}</th>" for c in df.columns)
    body = []
    for _, r in df.iterrows():
        cells = []
        for v in r:
            if isinstance(v, float):
                cells.append(f"<td class=n>{v:.6g}</td>")
            else:
                cells.append(f"<td>{html.escape(str(v))}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def _stop(stop_time):
    return f"{stop_time:g} s" if stop_time else "of the FMU's default experiment"


def _design(df, meta, params):
    rows = []
    desc = meta.get("descriptions", {})
    for p in params:
        x = pd.to_numeric(df[p], errors="coerce")
        rows.append(
            {
                "parameter": p,
                "unit": people_unit(unit(p, meta)) or "-",
                "description": desc.get(p, ""),
                "min": float(x.min()),
                "max": float(x.max()),
                "distinct values": str(df[p].nunique()),
            }
        )
    return pd.DataFrame(rows)


def write(df, out, metrics=None) -> Path:
    from . import sensitivity, spec as spec_mod

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    meta = df.attrs.get("study") or {}
    params = [p for p in meta.get("swept", []) if p in df] or [
        c for c in (meta.get("dtypes") or {}) if c in df and c not in (meta.get("scenario") or {}).get("fixed", {})
    ]
    metrics = list(
        metrics or [m for m in DEFAULT_METRICS if m in df] + [m for m in meta.get("custom_metrics", []) if m in df]
    )
    ran = df[df["status"] == "ok"]
    parts = [f"<h1>Study {html.escape(str(meta.get('name', '?')))}</h1>"]
    fmu = meta.get("fmu", {})
    sc = meta.get("scenario", {})
    vd = meta.get("verdict", {})
    info = pd.DataFrame(
        [
            {
                "item": "design",
                "value": f"{meta.get('design', '?')}, {len(df)} runs of {meta.get('points', '?')} points",
            },
            {
                "item": "FMU",
                "value": f"{fmu.get('path', '?')} (GUID {fmu.get('guid', '?')}, sha256 {fmu.get('sha256', '?')})",
            },
            {"item": "FMU generation tool", "value": fmu.get("generation_tool", "?")},
            {
                "item": "scenario",
                "value": f"stop time {_stop(sc.get('stop_time'))}, output interval "
                f"{sc.get('output_interval')} s, fixed {sc.get('fixed') or '{}'}",
            },
            {
                "item": "verdict",
                "value": verdict_rule(vd.get("tilt_deg"), vd.get("penetration")),
            },
            {"item": "tools", "value": ", ".join(f"{k} {v}" for k, v in (meta.get("tools") or {}).items() if v)},
        ]
    )
    parts += [_table(info, meta, header_units=False)]
    parts += ["<h2>Design</h2>", _table(_design(df, meta, params), meta, header_units=False)]
    counts = df["verdict"].value_counts() if "verdict" in df else pd.Series(dtype=int)
    vc = pd.DataFrame(
        [{"verdict": v, "runs": str(int(counts.get(v, 0)))} for v in ("ok", "fell", "sank", "failed", "timeout")]
    )
    parts += ["<h2>Verdicts</h2>", _table(vc, meta, header_units=False)]
    summ = []
    for m in metrics:
        x = pd.to_numeric(ran[m], errors="coerce")
        summ.append(
            {
                "metric": m,
                "unit": people_unit(unit(m, meta)) or "-",
                "min": float(x.min()),
                "median": float(x.median()),
                "max": float(x.max()),
            }
        )
    parts += ["<h2>Metrics (runs that ran to the end)</h2>", _table(pd.DataFrame(summ), meta, header_units=False)]
    for m in metrics:
        png = out / f"multiples_{_slug(m)}.png"
        plot.small_multiples(df, m, params, png)
        parts.append(f"<h3>{html.escape(label(m, meta))}</h3><img src='{png.name}' alt='{html.escape(m)}'>")
    if meta.get("design") in ("sobol", "morris"):
        parts.append("<h2>Sensitivity</h2>")
        try:
            study = spec_mod.from_metadata(meta)
        except spec_mod.SpecError as e:
            study = None
            parts.append(f"<p>not computed: {html.escape(str(e))}</p>")
        for m in metrics if study is not None else ():
            try:
                t = sensitivity.analyze(study, df, m)
            except ValueError as e:
                parts.append(f"<p>{html.escape(label(m, meta))}: not computed: {html.escape(str(e))}</p>")
                continue
            png = out / f"sensitivity_{_slug(m)}.png"
            plot.indices(t, m, meta, png)
            parts += [
                f"<h3>{html.escape(label(m, meta))}</h3>",
                _table(t, meta, header_units=False),
                *(f"<p class=warn>warning: {html.escape(w)}</p>" for w in sensitivity.too_wide(study, t)),
                f"<img src='{png.name}' alt='indices of {html.escape(m)}'>",
            ]
    if metrics and len(ran):
        m = metrics[0]
        cols = ["key"] + params + [m, "verdict", "verdict_time"]
        srt = ran.sort_values(m)
        parts += [
            f"<h2>Worst runs (largest {html.escape(label(m, meta))})</h2>",
            _table(srt.tail(N_EXTREME)[::-1][cols], meta),
            f"<h2>Best runs (smallest {html.escape(label(m, meta))})</h2>",
            _table(srt.head(N_EXTREME)[cols], meta),
        ]
    if "leg[1].joint[1].sizing.speed_peak" in df and len(ran):
        from . import sizing

        sizing.write_study(df, out / "sizing")
        worst = sizing.study_table(df, meta)
        worst = worst[
            worst["figure"].isin(["tau_peak", "tau_rms", "speed_peak", "power_drive_peak", "power_regen_peak"])
        ]
        parts += [
            "<h2>Drive sizing (worst run per joint; tables in sizing/)</h2>",
            "<img src='sizing/torque_speed.png' alt='joint operating points'>",
            _table(worst.assign(unit=worst["unit"].map(people_unit)), meta, header_units=False),
        ]
    bad = df[df["status"] != "ok"]
    if len(bad):
        parts += [
            f"<h2>Runs that did not finish ({len(bad)})</h2>",
            _table(bad.head(20)[["key"] + params + ["status", "message"]], meta),
        ]
    page = (
        "<!doctype html><html><head><meta charset='utf-8'><title>Study "
        f"{html.escape(str(meta.get('name', '')))}</title><style>body{{font-family:sans-serif;max-width:72em;"
        "margin:1em auto}table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;"
        "padding:2px 6px;font-size:90%}td.n{text-align:right;font-family:monospace}img{max-width:100%}"
        "</style></head><body>" + "\n".join(parts) + "</body></html>"
    )
    path = out / "index.html"
    path.write_text(page)
    return path
