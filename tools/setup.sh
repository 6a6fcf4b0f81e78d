#!/usr/bin/env bash
# Installs what a fresh machine lacks for building and testing armstiff:
# libclang (bindgen, used by the `fmi` import crate), the Windows DLLs' toolchain
# (Rust's x86_64-pc-windows-gnu target, mingw-w64) and wine64 to test them, and the
# pinned Python virtual environment in .venv. Safe to run again: it skips what is there.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
# bindgen loads libclang at build time. Only libclang.so* or libclang-<version>.so* will do:
# libclang-cpp.so (the C++ library, present on some machines without libclang) is not it.
if ! compgen -G '/usr/lib/llvm-*/lib/libclang.so*' >/dev/null && ! compgen -G '/usr/lib/x86_64-linux-gnu/libclang.so*' >/dev/null \
   && ! compgen -G '/usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so*' >/dev/null; then
  need_apt+=(libclang-dev)
fi
if ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
  need_apt+=(python3-venv)
fi
# The FMUs carry a Windows DLL (fmu_build --win64), linked by mingw-w64 and tested under wine.
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || need_apt+=(gcc-mingw-w64-x86-64)
if ! command -v wine64 >/dev/null 2>&1 && [ ! -x /usr/lib/wine/wine64 ]; then
  need_apt+=(wine64)
fi
if [ ${#need_apt[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "setup: installing ${need_apt[*]} with apt-get"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq "${need_apt[@]}"
  else
    echo "setup: please install ${need_apt[*]} (apt-get install ${need_apt[*]})" >&2
    exit 1
  fi
fi

win_target=x86_64-pc-windows-gnu
if [ ! -d "$(rustc --print target-libdir --target "$win_target" 2>/dev/null)" ]; then
  if command -v rustup >/dev/null 2>&1; then
    echo "setup: adding Rust's $win_target target with rustup"
    rustup target add "$win_target"
  else
    echo "setup: Rust's $win_target standard library is missing and there is no rustup to add it" >&2
    exit 1
  fi
fi

req=tests/python/requirements.txt
# OpenSim (tests/python/test_opensim_export.py, tools/bench_opensim.py) is a 72 MB wheel that
# not every platform and Python version has: required under CI=true, optional elsewhere (the
# test is then skipped).
req_opensim=tests/python/requirements-opensim.txt
stamp=.venv/.requirements.sha256
want=$(cat "$req" "$req_opensim" | sha256sum | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setup: creating .venv from $req"
  python3 -m venv .venv
  .venv/bin/python -m pip install -q --disable-pip-version-check -r "$req"
  if ! .venv/bin/python -m pip install -q --disable-pip-version-check -r "$req_opensim"; then
    if [ "${CI:-}" = true ]; then
      echo "setup: $req_opensim did not install, and CI=true needs it" >&2
      exit 1
    fi
    echo "setup: OpenSim ($req_opensim) is not installed: tests/python/test_opensim_export.py will be skipped" >&2
  fi
  echo "$want" > "$stamp"
fi
