"""Every binary in TriWheel.fmu tested where it runs: linux64 natively, win64 under wine,
aarch64-linux under qemu-aarch64.

One small FMI host (validation/cross/host, cross-built for each platform by
`fmu-build --test-hosts`) runs the C-ABI core scenario: a wrong GUID refused with a logger
message, instantiate, initialise, the default cycle in 1 ms steps reading every output, an FMU
state got, set, serialized and deserialized into a fresh instance at 2.3 s with the rest of the
cycle rerun from it, reset and the first 0.1 s rerun, free. The linux64 host's outputs are
checked against fmpy's run of the same binary (an independent host); the win64 and aarch64
hosts' outputs against linux64's, bit for bit, and their report (hashes of the serialized
state and of all outputs, the GUID the target's build computes) line for line.

The same scenario through the FMI 3.0 functions, on each binary of TriWheel-fmi3.fmu (the same
library under the FMI 3.0 platform folders): every output of the cycle the FMI 2.0 run's bits.

Also: the DLL imports only Windows system DLLs and exports exactly the fmi2 and fmi3 functions
the linux64 library exports; each binary is of its platform's machine type; fmpy drives the win64
binary from Linux through its wine remoting (remote_platform='win64').
"""

import os
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = Path(__file__).resolve().parent.parent
HOSTS = ROOT / "target" / "fmu" / "test-hosts"
# Persistent, so only a cold run pays for wine's first start (about 10 s).
WINEPREFIX = ROOT / "target" / "wine-prefix"
QEMU_SYSROOT = "/usr/aarch64-linux-gnu"
STEPS = 4600
# Windows system DLLs (all present on Windows 10 and later) that Rust's std and the
# mingw-w64 C runtime may import; anything else would have to ship inside the FMU.
SYSTEM_DLLS = {
    "kernel32.dll",
    "msvcrt.dll",
    "ntdll.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcrypt.dll",
}


# The FMI 2.0 Co-Simulation API (fmi2Functions.h: the common functions and the CS ones).
FMI2_CS = {
    "fmi2" + n
    for n in (
        "GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment EnterInitializationMode "
        "ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString SetReal SetInteger SetBoolean "
        "SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate "
        "GetDirectionalDerivative SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus "
        "GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus"
    ).split()
}


@pytest.fixture(scope="module")
def hosts(fmu_path):
    """Builds the test hosts (incremental; test_all.sh has normally done it)."""
    subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", "--test-hosts"], cwd=ROOT, check=True
    )
    return HOSTS


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="module")
def variables(fmu_path):
    """(GUID, output names in the host's order, comma lists of Real, Integer, Boolean VRs)."""
    md = read_model_description(fmu_path)
    outs = [v for v in md.modelVariables if v.causality == "output"]
    by = {t: [v for v in outs if v.type == t] for t in ("Real", "Integer", "Boolean")}
    names = [v.name for t in ("Real", "Integer", "Boolean") for v in by[t]]
    lists = [",".join(str(v.valueReference) for v in by[t]) for t in ("Real", "Integer", "Boolean")]
    return md.guid, names, lists


def run_host(cmd_prefix, exe, library, unpacked, variables, out, env=None, fmi3=False):
    guid, names, lists = variables

    def once():
        return subprocess.run(
            cmd_prefix + [str(exe), *(["--fmi3"] if fmi3 else []), library, "resources", guid, *lists, out],
            cwd=unpacked,
            capture_output=True,
            text=True,
            env=env,
            timeout=600,
        )

    p = once()
    if cmd_prefix == ["wine"] and p.returncode != 0 and not p.stdout and not p.stderr:
        # The host reports each of its own failures on stderr ("triwheel-xhost: ..."), so a
        # status without a word is wine's: seen once in a clean-clone CI on a loaded machine
        # (status 1, nothing printed; the same test passed on its rerun and in the run before).
        # Wait for the wineserver to settle and try once more; a second failure still fails.
        subprocess.run(["wineserver", "-w"], env=env, check=False, timeout=120)
        p = once()
    assert p.returncode == 0, f"{exe} failed ({p.returncode}):\n{p.stdout}\n{p.stderr[-4000:]}"
    return p.stdout.splitlines()


def read_outputs(path, names):
    a = np.fromfile(path, dtype="<f8")
    assert a.size == STEPS * len(names), f"{path}: {a.size} values, want {STEPS} x {len(names)}"
    return a.reshape(STEPS, len(names))


def assert_same_bits(a, b, names, what):
    """Every output at every step the same bits (NaN-safe), else the first difference named."""
    diff = a.view(np.uint64) != b.view(np.uint64)
    if diff.any():
        step, col = map(int, np.argwhere(diff)[0])
        n = int(diff.sum())
        pytest.fail(
            f"{what}: {n} values differ from linux64's; first at t = {(step + 1) * 1e-3:.3f} s, "
            f"{names[col]}: {a[step, col]!r} vs linux64 {b[step, col]!r}"
        )


@pytest.fixture(scope="module")
def linux64(hosts, unpacked, variables, tmp_path_factory):
    out = tmp_path_factory.mktemp("linux64") / "outputs.bin"
    lines = run_host(
        [], hosts / "linux64" / "triwheel-xhost", "binaries/linux64/TriWheel.so", unpacked, variables, str(out)
    )
    return lines, read_outputs(out, variables[1])


def test_linux64_core_scenario_and_fmpy_agree(linux64, variables, fmu_path):
    lines, outputs = linux64
    guid, names, _ = variables
    for want in [
        "types_platform default",
        "version 2.0",
        f"guid_computed {guid}",
        "wrong_guid refused_with_message",
        "logger called",
        "set_state rerun identical",
        "deserialized_state rerun identical",
        "reset rerun identical",
        "free ok",
    ]:
        assert want in lines, f"{want!r} missing from the host's report:\n" + "\n".join(lines)
    # The same binary driven by fmpy (another host, its own loader and call sequence).
    res = simulate_fmu(fmu_path, stop_time=4.6, output_interval=1e-3, output=names)
    assert len(res) == STEPS + 1
    ref = np.column_stack([np.asarray(res[n], dtype=float)[1:] for n in names])
    assert_same_bits(outputs, ref, names, "linux64 host against fmpy")


@pytest.fixture(scope="module")
def wine_env(hosts):
    if shutil.which("wine") is None:
        pytest.fail("wine is not installed: run `bash validation/setup.sh` (apt packages wine, wine64)")
    env = dict(os.environ, WINEPREFIX=str(WINEPREFIX), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    # Debian puts the 64-bit loader that fmpy's remoting calls `wine64` in /usr/lib/wine.
    env["PATH"] = os.pathsep.join([env.get("PATH", ""), "/usr/lib/wine"])
    if not (WINEPREFIX / "system.reg").is_file():
        WINEPREFIX.mkdir(parents=True, exist_ok=True)
        subprocess.run(["wineboot", "-i"], env=env, check=True, capture_output=True, timeout=300)
        # wineboot returns before the new prefix is written out; wait for its session to end.
        subprocess.run(["wineserver", "-w"], env=env, check=False, timeout=120)
    return env


def test_win64_under_wine_bit_identical(hosts, unpacked, variables, linux64, wine_env, tmp_path):
    # The host and the test-only bcryptprimitives.dll shim beside it (wine 8 lacks that DLL,
    # which Rust's std imports for ProcessPrng; Windows 10 and later have it).
    exe_dir = tmp_path / "win64"
    shutil.copytree(hosts / "win64", exe_dir)
    out = tmp_path / "outputs.bin"
    lines = run_host(
        ["wine"],
        exe_dir / "triwheel-xhost.exe",
        r"binaries\win64\TriWheel.dll",
        unpacked,
        variables,
        "Z:" + str(out).replace("/", "\\"),
        env=wine_env,
    )
    assert lines == linux64[0], "win64 report differs from linux64's:\n" + "\n".join(lines)
    assert_same_bits(read_outputs(out, variables[1]), linux64[1], variables[1], "win64 under wine")


def test_aarch64_under_qemu_bit_identical(hosts, unpacked, variables, linux64, tmp_path):
    qemu = shutil.which("qemu-aarch64")
    if qemu is None:
        pytest.fail("qemu-aarch64 is not installed: run `bash validation/setup.sh` (apt package qemu-user)")
    out = tmp_path / "outputs.bin"
    lines = run_host(
        [qemu, "-L", QEMU_SYSROOT],
        hosts / "aarch64-linux" / "triwheel-xhost",
        "binaries/aarch64-linux/TriWheel.so",
        unpacked,
        variables,
        str(out),
    )
    assert lines == linux64[0], "aarch64 report differs from linux64's:\n" + "\n".join(lines)
    assert_same_bits(read_outputs(out, variables[1]), linux64[1], variables[1], "aarch64 under qemu")


def test_binaries_are_of_their_platforms(unpacked):
    so = (unpacked / "binaries/linux64/TriWheel.so").read_bytes()
    arm = (unpacked / "binaries/aarch64-linux/TriWheel.so").read_bytes()
    dll = (unpacked / "binaries/win64/TriWheel.dll").read_bytes()
    # ELF e_machine: 62 x86-64, 183 AArch64; PE machine 0x8664 after the "PE\0\0" signature.
    assert so[:4] == b"\x7fELF" and int.from_bytes(so[18:20], "little") == 62
    assert arm[:4] == b"\x7fELF" and int.from_bytes(arm[18:20], "little") == 183
    pe = int.from_bytes(dll[0x3C:0x40], "little")
    assert (
        dll[:2] == b"MZ" and dll[pe : pe + 4] == b"PE\0\0" and int.from_bytes(dll[pe + 4 : pe + 6], "little") == 0x8664
    )


def objdump_p(path):
    tool = shutil.which("x86_64-w64-mingw32-objdump")
    assert tool, "x86_64-w64-mingw32-objdump missing: apt package binutils-mingw-w64-x86-64 (setup.sh installs it)"
    return subprocess.run([tool, "-p", str(path)], capture_output=True, text=True, check=True).stdout


def test_win64_dll_imports_only_system_dlls_and_exports_fmi2(unpacked):
    dump = objdump_p(unpacked / "binaries/win64/TriWheel.dll")
    imports = {line.split("DLL Name:")[1].strip().lower() for line in dump.splitlines() if "DLL Name:" in line}
    assert imports, "no import table found in the objdump output"
    assert imports <= SYSTEM_DLLS, f"non-system DLL dependencies: {sorted(imports - SYSTEM_DLLS)}"
    # Exports: the [Ordinal/Name Pointer] Table lines "[   n] name".
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = {line.split("]", 1)[1].strip() for line in table.splitlines() if line.strip().startswith("[")}
    nm = subprocess.run(
        ["nm", "-D", "--defined-only", str(unpacked / "binaries/linux64/TriWheel.so")],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    every = {line.split()[-1] for line in nm.splitlines() if " T fmi" in line}
    linux = {name for name in every if name.startswith("fmi2")}
    assert linux == FMI2_CS, f"linux64 exports: extra {sorted(linux - FMI2_CS)}, missing {sorted(FMI2_CS - linux)}"
    # The same library serves FMI 3.0 too: all 75 fmi3 functions beside the fmi2 ones
    # (tests/exported_symbols.rs checks that set against the standard's header).
    assert len(every - linux) == 75, f"linux64 exports {len(every - linux)} fmi3 functions"
    assert exports == every, f"DLL exports: extra {sorted(exports - every)}, missing {sorted(every - exports)}"


# fmpy's remoting run, in a child process (argv: FMU, output .npy, output names).
REMOTE_RUN = """
import sys
import numpy as np
from fmpy import simulate_fmu
names = sys.argv[3:]
res = simulate_fmu(sys.argv[1], stop_time=0.2, output_interval=1e-3, remote_platform="win64", output=names)
np.save(sys.argv[2], np.column_stack([np.asarray(res[n], dtype=float) for n in names]))
"""


def test_fmpy_drives_win64_through_wine_remoting(fmu_path, linux64, variables, wine_env, hosts, tmp_path):
    """fmpy's remoting (remote_platform='win64': its linux64 client library talks over TCP to
    its server_tcp.exe under wine64, which loads TriWheel.dll). fmpy refuses remoting for an
    FMU that already has linux64, so a copy without the Linux binaries is used, with the
    bcryptprimitives shim next to the DLL. Every remote call is a TCP round trip, so 0.2 s of
    the cycle (200 steps) are run; they must be linux64's bits."""
    fmu = tmp_path / "TriWheel_win64.fmu"
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(fmu, "w") as dst:
        for info in src.infolist():
            if not info.filename.startswith(("binaries/linux64", "binaries/aarch64-linux")):
                dst.writestr(info, src.read(info))
        dst.write(hosts / "win64" / "bcryptprimitives.dll", "binaries/win64/bcryptprimitives.dll")
    names = variables[1]
    out = tmp_path / "remote.npy"
    # fmpy's client creates its lock file with mode 000 and its server, under wine, exits as
    # soon as it can open that file (the client's sign of life is that nobody can). Root can
    # open any file, so a server started by root exits at its first check, about 1 s in, and
    # the client then waits for ever. Run as root (CI is), the child therefore gives up the
    # capabilities that override file permissions; it then behaves as for any other user.
    drop_root = []
    if os.geteuid() == 0:
        setpriv = shutil.which("setpriv")
        assert setpriv, "setpriv missing (util-linux): needed to run fmpy's remoting as root"
        caps = "-dac_override,-dac_read_search"
        drop_root = [setpriv, "--bounding-set", caps, "--inh-caps", caps]
    # In a child process with a time limit, as a client that waits for a dead server would
    # hang; a server that exits on its lock file is seen in the log and ends the try at once.
    errors = []
    for attempt in range(2):
        subprocess.run(["wineserver", "-w"], env=wine_env, timeout=120, check=False)
        log_path = tmp_path / f"remote{attempt}.log"
        with open(log_path, "w") as log_file:
            p = subprocess.Popen(
                [*drop_root, sys.executable, "-c", REMOTE_RUN, str(fmu), str(out), *names],
                env=wine_env,
                stdin=subprocess.PIPE,
                stdout=log_file,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
            deadline = time.monotonic() + 180
            try:
                while p.poll() is None:
                    if time.monotonic() > deadline or " open. Exiting." in log_path.read_text():
                        os.killpg(p.pid, signal.SIGKILL)
                        p.wait()
                        break
                    time.sleep(0.5)
            finally:
                p.stdin.close()
        log = log_path.read_text()
        if p.returncode == 0:
            break
        errors.append(f"try {attempt + 1}: exit {p.returncode}\n{log[-2000:]}")
    else:
        pytest.fail("fmpy remoting failed:\n" + "\n".join(errors))
    res = np.load(out)
    assert res.shape == (201, len(names))
    got = np.ascontiguousarray(res[1:])
    assert_same_bits(got, linux64[1][:200], names, "fmpy remoting win64")


# ---- the FMI 3.0 archive: the same library through its fmi3 functions ----


@pytest.fixture(scope="module")
def unpacked3(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu3")
    with zipfile.ZipFile(Path(fmu_path).with_name("TriWheel-fmi3.fmu")) as z:
        z.extractall(d)
    return d


def cycle_line(lines):
    return next(line for line in lines if line.startswith("cycle "))


@pytest.fixture(scope="module")
def fmi3_linux64(hosts, unpacked3, variables, tmp_path_factory):
    out = tmp_path_factory.mktemp("fmi3-linux64") / "outputs.bin"
    lines = run_host(
        [],
        hosts / "linux64" / "triwheel-xhost",
        "binaries/x86_64-linux/TriWheel.so",
        unpacked3,
        variables,
        str(out),
        fmi3=True,
    )
    return lines, read_outputs(out, variables[1])


def test_fmi3_linux64_core_scenario_has_the_fmi2_bits(fmi3_linux64, linux64, variables):
    """The FMI 3.0 scenario (wrong token refused, state round trips, reset) on x86_64-linux,
    with every output of the cycle the FMI 2.0 run's bits (one hash for both standards)."""
    lines, outputs = fmi3_linux64
    for want in [
        "version 3.0",
        f"token_computed {variables[0]}",
        "wrong_token refused_with_message",
        "resource path taken, logger called",
        "set_state rerun identical",
        "deserialized_state rerun identical",
        "reset rerun identical",
        "free ok",
    ]:
        assert want in lines, f"{want!r} missing from the FMI 3.0 host's report:\n" + "\n".join(lines)
    assert cycle_line(lines) == cycle_line(linux64[0])
    assert_same_bits(outputs, linux64[1], variables[1], "FMI 3.0 on x86_64-linux against FMI 2.0")


def test_fmi3_win64_under_wine_bit_identical(hosts, unpacked3, variables, fmi3_linux64, wine_env, tmp_path):
    exe_dir = tmp_path / "win64"
    shutil.copytree(hosts / "win64", exe_dir)
    out = tmp_path / "outputs.bin"
    lines = run_host(
        ["wine"],
        exe_dir / "triwheel-xhost.exe",
        r"binaries\x86_64-windows\TriWheel.dll",
        unpacked3,
        variables,
        "Z:" + str(out).replace("/", "\\"),
        env=wine_env,
        fmi3=True,
    )
    # The resource path is the platform's own; every other line must be linux64's.
    assert lines == fmi3_linux64[0], "FMI 3.0 win64 report differs from linux64's:\n" + "\n".join(lines)
    assert_same_bits(read_outputs(out, variables[1]), fmi3_linux64[1], variables[1], "FMI 3.0 win64 under wine")


def test_fmi3_aarch64_under_qemu_bit_identical(hosts, unpacked3, variables, fmi3_linux64, tmp_path):
    qemu = shutil.which("qemu-aarch64")
    if qemu is None:
        pytest.fail("qemu-aarch64 is not installed: run `bash validation/setup.sh` (apt package qemu-user)")
    out = tmp_path / "outputs.bin"
    lines = run_host(
        [qemu, "-L", QEMU_SYSROOT],
        hosts / "aarch64-linux" / "triwheel-xhost",
        "binaries/aarch64-linux/TriWheel.so",
        unpacked3,
        variables,
        str(out),
        fmi3=True,
    )
    assert lines == fmi3_linux64[0], "FMI 3.0 aarch64 report differs from linux64's:\n" + "\n".join(lines)
    assert_same_bits(read_outputs(out, variables[1]), fmi3_linux64[1], variables[1], "FMI 3.0 aarch64 under qemu")
