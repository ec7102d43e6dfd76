#!/usr/bin/env bash
# Whether a refactor kept every result bit for bit: builds BASE (a commit) in a temporary
# worktree and this checkout, and cmp's what each writes: the CLI's CSV for each configuration
# below (the default, soft and stiff ground, grazing and sliding wheels, the triple, both
# external input sources, each contact law, three cycles, the reference integrator, the
# paper's literal adhesion), the FMU-state bytes at three times of the default cycle through
# fmpy, modelDescription.xml, and the sha256 of validation/reference/*.
#   bash validation/bit_identity.sh BASE       e.g. BASE = 483c8ab (before issue 30's refactor)
# Exit 0 when all are identical; it names every file that differs. Not part of the suite: it
# builds the crate twice (about 10 min on 2 cores); run it before landing a change meant to
# keep the bits. Needs the venv of validation/setup.sh (fmpy).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
base="${1:?usage: bit_identity.sh BASE_COMMIT}"
work="$(mktemp -d /tmp/bit_identity.XXXXXX)"
trap 'git -C "$root" worktree remove --force "$work/base" >/dev/null 2>&1 || true' EXIT
git -C "$root" worktree add -q --detach "$work/base" "$base"
# The base reuses this checkout's compiled dependencies.
[ -d "$root/target" ] && cp -a "$root/target" "$work/base/target"
configs=(
  "default|" "k1e4|contact.k=1e4" "k1e6|contact.k=1e6" "k1e7|contact.k=1e7"
  "grazing|gait.landing_speed=0" "sliding|gait.landing_speed=0 solver.sliding=true"
  "triple|solver.method=rosenbrock" "pose_targets|input.source=pose_targets"
  "joint_angles|input.source=joint_angles" "coulomb|contact.law=paper_coulomb"
  "hunt|contact.law=hunt_crossley" "coulomb_k1e7|contact.law=paper_coulomb contact.k=1e7"
  "cycles3|gait.cycles=3" "dopri5|solver.method=dopri5" "adhesion|contact.no_adhesion=false"
)
results() { # CHECKOUT OUT
  local tree="$1" out="$2"
  mkdir -p "$out"
  (cd "$tree" && cargo build --release -q -p triwheel --bin triwheel && cargo run --release -q -p fmu-build -- --platform linux64 >/dev/null)
  for c in "${configs[@]}"; do
    local name="${c%%|*}" args=()
    for s in ${c#*|}; do args+=(--set "$s"); done
    "$tree/target/release/triwheel" simulate "${args[@]}" --out "$out/$name.csv"
  done
  "$root/.venv/bin/python" - "$tree/target/fmu/TriWheel.fmu" "$out" <<'PY'
import shutil
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

fmu, out = sys.argv[1], sys.argv[2]
md = read_model_description(fmu)
unzipped = extract(fmu)
s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="b")
s.instantiate()
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
s.exitInitializationMode()
steps = 0
for stop in (0.5, 0.9, 2.3):
    while steps < round(stop / 1e-3):
        s.doStep(steps * 1e-3, 1e-3)
        steps += 1
    state = s.getFMUstate()
    with open(f"{out}/state_{stop}.bin", "wb") as f:
        f.write(bytes(s.serializeFMUstate(state)))
    s.freeFMUstate(state)
s.terminate()
s.freeInstance()
shutil.rmtree(unzipped, ignore_errors=True)
PY
  unzip -p "$tree/target/fmu/TriWheel.fmu" modelDescription.xml > "$out/modelDescription.xml"
  (cd "$tree" && sha256sum validation/reference/*) > "$out/reference.sha256"
}
results "$work/base" "$work/before"
results "$root" "$work/after"
bad=0
for f in "$work/before"/*; do
  name="$(basename "$f")"
  cmp -s "$f" "$work/after/$name" || { echo "differs: $name"; bad=1; }
done
[ $bad = 0 ] && echo "bit-identical to $base: $(ls "$work/before" | wc -l) files"
rm -rf "$work/before" "$work/after"
exit $bad
