"""The cost guard (issue 34): instructions per study run under callgrind, within 3 % of the
figures committed in validation/cost_guard.json.

Instruction counts are deterministic for one binary on one dispatch path, where wall times vary
2-3x between machines of a kind; so a cost regression is caught as a count. The count depends on
the sweep's CPU path (src/dynamics/cpu_dispatch.rs) and on the compiler: each run is counted on
every path this CPU has (forced with TRIWHEEL_CPU_PATH; valgrind cannot run every extension, and
the baseline runs everywhere), each against its own figure, and the toolchain is pinned
(rust-toolchain.toml) and recorded with the figures. The guarded figure is the instructions
run in the program itself; the C library's share (memcpy, memset, malloc: about 10 %) is
printed beside it but not held, because glibc picks its memcpy for the CPU it runs on, so that
share moves between machines with the same binary.

    python validation/cost_guard.py            # check (CI runs this from test_all.sh)
    python validation/cost_guard.py --update   # after a deliberate change: commit the new
                                               # figures with the change, saying why
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIGURES = ROOT / "validation" / "cost_guard.json"
EXAMPLE = ROOT / "target" / "release" / "examples" / "run_cost"
PATHS = ("avx2", "baseline")


def toolchain() -> str:
    return subprocess.run(["rustc", "--version"], cwd=ROOT, check=True, capture_output=True, text=True).stdout.strip()


def own_instructions(out: Path) -> int:
    """The instructions of a callgrind profile spent in the run_cost binary itself."""
    r = subprocess.run(["callgrind_annotate", "--threshold=100", str(out)], check=True, capture_output=True, text=True)
    total = 0
    for line in r.stdout.splitlines():
        m = re.match(r"^\s*([\d,]+) .*\[(.*)\]$", line)
        if m and Path(m.group(2)) == EXAMPLE:
            total += int(m.group(1).replace(",", ""))
    return total


def count(args: list[str], path: str) -> tuple[int, int, str]:
    """Instructions of `run_cost ARGS` on a forced path (the program's own, and all), and the
    path it reports it ran."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        env = dict(os.environ, TRIWHEEL_CPU_PATH=path)
        r = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(EXAMPLE), *args],
            env=env,
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            sys.exit(f"cost guard: run_cost {' '.join(args)} failed under callgrind:\n{r.stdout}\n{r.stderr}")
        refs = re.search(r"I\s+refs:\s+([\d,]+)", r.stderr)
        ran = re.search(r"^cpu path: (\w+)$", r.stdout, re.M)
        if not refs or not ran:
            sys.exit(f"cost guard: no instruction count or cpu path in the output of run_cost {' '.join(args)}")
        return own_instructions(out), int(refs.group(1).replace(",", "")), ran.group(1)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--update", action="store_true", help="write the measured figures")
    a = ap.parse_args()
    if shutil.which("valgrind") is None:
        sys.exit("cost guard: valgrind is not installed (validation/setup.sh installs it)")
    subprocess.run(["cargo", "build", "--release", "-q", "--example", "run_cost"], cwd=ROOT, check=True)
    figures = json.loads(FIGURES.read_text())
    tol = figures["tolerance"]
    have = toolchain()
    if not a.update and have != figures["toolchain"]:
        sys.exit(
            f"cost guard: the figures are for {figures['toolchain']!r}, this compiler is {have!r} "
            "(rust-toolchain.toml pins it; --update after a deliberate toolchain change)"
        )
    failures, checked = [], 0
    for run in figures["runs"]:
        for path in PATHS:
            n, whole, ran = count(run["args"], path)
            if ran != path:
                print(f"{run['name']}: this CPU has no {path} path (it ran {ran}); not checked")
                continue
            want = run["instructions"].get(path)
            want_whole = run["with_libc"].get(path)
            if a.update:
                run["instructions"][path] = n
                run["with_libc"][path] = whole
                was = f" (was {want:,}, {n / want:.4f}x)" if want else ""
                print(f"{run['name']} [{path}]: {n:,} in the program{was}, {whole:,} with the C library")
                continue
            checked += 1
            ratio = n / want
            verdict = "ok" if abs(ratio - 1.0) <= tol else "OUT OF BOUNDS"
            print(
                f"{run['name']} [{path}]: {n:,} instructions in the program, committed {want:,}: {ratio:.4f}x  "
                f"{verdict} (with the C library {whole:,}, committed {want_whole:,}: {whole / want_whole:.4f}x, "
                "not held)"
            )
            if verdict != "ok":
                failures.append(f"{run['name']} [{path}] {ratio:.4f}x")
    if a.update:
        figures["toolchain"] = have
        FIGURES.write_text(json.dumps(figures, indent=2) + "\n")
        print(f"wrote {FIGURES.relative_to(ROOT)}")
        return 0
    if checked == 0:
        sys.exit("cost guard: no path could be checked")
    if failures:
        print(
            f"cost guard: outside {tol:.0%} of the committed figures: {', '.join(failures)}. A deliberate change "
            "updates them (--update) in the same commit, with the reason.",
            file=sys.stderr,
        )
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
