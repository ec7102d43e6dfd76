"""One fmi3DoStep against one fmi2DoStep, side by side: the default cycle in 1 ms steps
through each archive of the same library, with fmpy's low-level classes and no outputs read
(so the figure is the step and what the FMI layer adds to it: FMI 3.0 keeps a copy of the
simulation before each step, to roll a discarded step back). Rounds alternate between the two
archives; prints the per-step times and their ratio. A benchmark, not a test: wall times vary
between machines and runs, the ratio much less.

    .venv/bin/python validation/bench_fmi_step.py [ROUNDS]
"""

import platform
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

ROOT = Path(__file__).resolve().parent.parent
STEPS = 4600


def cycle(path, fmi3):
    md = read_model_description(path)
    d = extract(path)
    if fmi3:
        s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=d, modelIdentifier="TriWheel", instanceName="b")
        s.instantiate()
        s.enterInitializationMode(startTime=0.0)
    else:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="TriWheel", instanceName="b")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
    s.exitInitializationMode()
    t0 = time.perf_counter()
    for k in range(STEPS):
        s.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    dt = time.perf_counter() - t0
    s.terminate()
    s.freeInstance()
    return dt / STEPS


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    fmi2, fmi3 = ROOT / "target/fmu/TriWheel.fmu", ROOT / "target/fmu/TriWheel-fmi3.fmu"
    t2, t3 = [], []
    for _ in range(rounds):
        t2.append(cycle(str(fmi2), False))
        t3.append(cycle(str(fmi3), True))
    b2, b3 = min(t2), min(t3)
    print(f"CPU: {platform.processor() or platform.machine()}, best of {rounds} interleaved rounds")
    print(f"fmi2DoStep {b2 * 1e6:.1f} us per 1 ms step, fmi3DoStep {b3 * 1e6:.1f} us: ratio {b3 / b2:.3f}")


if __name__ == "__main__":
    main()
