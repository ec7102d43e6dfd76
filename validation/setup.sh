#!/usr/bin/env bash
# Installs what the build and the Python suite need on a fresh Debian machine, idempotently:
# libclang (bindgen, for the fmi-sys FMI 2.0 types), the cross toolchains fmu-build uses for the
# win64 and aarch64-linux binaries (mingw-w64, Debian's aarch64 gcc and libc, the Rust targets),
# wine and qemu-user to run those binaries in the tests, a Python venv in .venv with the pinned
# packages of validation/requirements.txt, and the study package (validation/pyproject.toml)
# installed editable, so `import triwheel_study` works from any directory. Sourced by main_job.sh
# and test_all.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

need_apt=()
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
# callgrind, for the cost guard's instruction counts (validation/cost_guard.py).
command -v valgrind >/dev/null 2>&1 || need_apt+=(valgrind)
python3 -c 'import venv, ensurepip' >/dev/null 2>&1 || need_apt+=(python3-venv)
# Cross builds and their test runners (no recommends: wine's would pull in fonts and more).
cross_apt=()
for pkg in gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64 gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user wine wine64; do
  dpkg -s "$pkg" >/dev/null 2>&1 || cross_apt+=("$pkg")
done
if [ ${#need_apt[@]} -gt 0 ] || [ ${#cross_apt[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "setup: installing ${need_apt[*]} ${cross_apt[*]} with apt"
  $sudo_cmd apt-get update -q >/dev/null
  if [ ${#need_apt[@]} -gt 0 ]; then
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q "${need_apt[@]}" >/dev/null
  fi
  if [ ${#cross_apt[@]} -gt 0 ]; then
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${cross_apt[@]}" >/dev/null
  fi
fi
# The pinned compiler (rust-toolchain.toml). Where the machine's `stable` is that version (CI's
# machines, which cannot download another toolchain), it is made known under the pin's name, as
# rustup would have installed it (rustup's `toolchain link` refuses official names); otherwise
# rustup installs it.
pin="$(sed -n 's/^channel = "\(.*\)"$/\1/p' rust-toolchain.toml)"
if ! rustup toolchain list | grep -q "^$pin-"; then
  host="$(rustc +stable -vV | sed -n 's/^host: //p')"
  if [ "$(rustc +stable --version | cut -d' ' -f2)" = "$pin" ]; then
    echo "setup: the machine's stable is $pin: linking it as toolchain $pin-$host"
    ln -s "$(rustc +stable --print sysroot)" "${RUSTUP_HOME:-$HOME/.rustup}/toolchains/$pin-$host"
  else
    echo "setup: rustup toolchain install $pin"
    rustup toolchain install "$pin" --profile default >/dev/null
  fi
fi
# The formatting and lint gates of test_all.sh (in rustup's default profile; a minimal one lacks them).
for c in rustfmt clippy; do
  if ! cargo "${c/rustfmt/fmt}" --version >/dev/null 2>&1; then
    echo "setup: rustup component add $c"
    rustup component add "$c" >/dev/null
  fi
done
# The Rust standard libraries of the cross targets (rustup downloads them once).
for t in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
  if [ ! -d "$(rustc --print sysroot)/lib/rustlib/$t/lib" ]; then
    echo "setup: rustup target add $t"
    rustup target add "$t" >/dev/null
  fi
done

if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  python3 -m venv .venv
fi
stamp=.venv/.requirements.sha
want="$(sha256sum validation/requirements.txt | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "setup: installing validation/requirements.txt into .venv"
  .venv/bin/pip install -q --disable-pip-version-check -r validation/requirements.txt
  echo "$want" > "$stamp"
fi
# The study package, editable (pip builds it with setuptools from PyPI, as for the pins above;
# one wheel of metadata). Re-installed only when the venv does not import it from this checkout.
if ! .venv/bin/python -c 'import triwheel_study as s, sys; sys.exit(0 if s.__file__.startswith(sys.argv[1]) else 1)' \
    "$root/validation/triwheel_study/" >/dev/null 2>&1 </dev/null; then
  echo "setup: installing the study package (validation/pyproject.toml) into .venv, editable"
  (cd / && "$root/.venv/bin/pip" install -q --disable-pip-version-check --no-deps \
    -e "$root/validation")
fi
