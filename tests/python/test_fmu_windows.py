"""The Windows DLLs inside the built FMUs, run under wine, give the Linux libraries' outputs.

`tools/test.sh` builds the FMUs with `fmu_build --win64`, so each FMU carries the Linux library
and a DLL of the same code for x86_64-pc-windows-gnu (docs/reliability.md, "Portability"). The
same small importer (tests/wine/fmu_run.rs, FMI 2.0 and 3.0) is built with `rustc` for both
systems; it runs each FMU's Linux library natively and its DLL under Debian's wine64. Every Int32
and Boolean output after every step must be equal, and every Float64 output must agree within 1e-9 relative (to the output's largest magnitude
over the run, with an absolute floor of 1e-11 for the outputs that are zero but for rounding).

Debian's wine 8.0 has no bcryptprimitives.dll, whose ProcessPrng Rust's standard library
imports on Windows, so no Rust program starts under it: a stand-in built from
tests/wine/bcryptprimitives.c goes beside the importer. It is test infrastructure, never part of
an FMU.

Without wine, mingw-w64 or Rust's Windows target these tests are skipped with the reason; under
CI=true (where tools/setup.sh installs them) they fail instead.
"""
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.util import read_csv

from conftest import ROOT, extract_fmu, fmu_path

WIN_TARGET = "x86_64-pc-windows-gnu"
MINGW_GCC = "x86_64-w64-mingw32-gcc"
REL_TOL = 1e-9
ABS_FLOOR = 1e-11
IMPORTER = ROOT / "tests" / "wine" / "fmu_run.rs"
SHIM = ROOT / "tests" / "wine" / "bcryptprimitives.c"


def missing(reason):
    if os.environ.get("CI") == "true":
        pytest.fail(f"{reason} (tools/setup.sh installs it)")
    pytest.skip(reason)


def wine_binary():
    for candidate in (shutil.which("wine64"), "/usr/lib/wine/wine64", shutil.which("wine")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    return None


@pytest.fixture(scope="module")
def toolchain(tmp_path_factory):
    """The importer for Linux and for Windows, the stand-in DLL and a fresh wine prefix."""
    wine = wine_binary()
    if wine is None:
        missing("wine64 is not installed")
    if shutil.which(MINGW_GCC) is None:
        missing(f"{MINGW_GCC} (Debian's gcc-mingw-w64-x86-64) is not installed")
    libdir = subprocess.run(["rustc", "--print", "target-libdir", "--target", WIN_TARGET],
                            capture_output=True, text=True, check=True).stdout.strip()
    if not pathlib.Path(libdir).is_dir():
        missing(f"Rust's {WIN_TARGET} standard library is not installed (rustup target add {WIN_TARGET})")
    work = tmp_path_factory.mktemp("wine")
    linux, win = work / "fmu_run", work / "fmu_run.exe"
    subprocess.run(["rustc", "--edition", "2021", "-O", "-o", str(linux), str(IMPORTER)], check=True)
    subprocess.run(["rustc", "--edition", "2021", "-O", "--target", WIN_TARGET, "-C", f"linker={MINGW_GCC}",
                    "-o", str(win), str(IMPORTER)], check=True)
    subprocess.run([MINGW_GCC, "-shared", "-O2", "-o", str(work / "bcryptprimitives.dll"), str(SHIM),
                    "-ladvapi32"], check=True)
    env = dict(os.environ, WINEPREFIX=str(work / "prefix"), WINEDEBUG="-all")
    yield {"linux": linux, "win": win, "wine": wine, "env": env}
    wineserver = shutil.which("wineserver") or "/usr/lib/wine/wineserver"
    # wineserver writes the prefix's registry when it exits: let it finish before pytest removes it.
    subprocess.run([wineserver, "-w"], env=env, check=False)


def element_count(md, v):
    if md.fmiVersion.startswith("2"):
        return 1
    n = 1
    for d in v.dimensions:
        n *= int(d.start)
    return n


def refs(md, variables):
    return sum(element_count(md, v) for v in variables), [v.valueReference for v in variables]


def outputs_named(md, variables):
    """The element name of every value the importer writes, in its order."""
    if md.fmiVersion.startswith("2"):
        return [v.name for v in variables]
    return [f"{v.name}[{i}]" if v.dimensions else v.name
            for v in variables for i in range(1, element_count(md, v) + 1)]


def write_plan(path, h, ins, outs, ints, bools, rows):
    def line(key, counted):
        n, vrs = counted
        return f"{key} {n} {' '.join(map(str, vrs))} ;"
    lines = [f"h {h!r}", line("in", ins), line("out", outs), line("iout", ints), line("bout", bools),
             f"steps {len(rows)}"]
    # repr gives the shortest decimal that reads back as the same double in both importers.
    lines += [" ".join(repr(float(x)) for x in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")


def triangle(k, period):
    phase = (k % period) / period
    return 1.0 - 4.0 * abs(phase - 0.5)


@pytest.fixture(scope="module")
def trial(tmp_path_factory, armstiff_exe):
    path = tmp_path_factory.mktemp("trial") / "trial.csv"
    subprocess.run([str(armstiff_exe), "trial", "--with-excitations", "--out", str(path)], check=True)
    return read_csv(str(path))


def inputs_for(name, md, inputs, trial):
    """(step size, rows of input values in the order of `inputs`)."""
    if name.startswith("ArmStiffness"):
        h = float(trial["time"][1] - trial["time"][0])
        # As in the main job: the step [t_k, t_k+1] gets frame k+1's inputs.
        n = len(trial)
        rows = []
        for k in range(1, n):
            row = []
            for v in inputs:
                base = v.name.split("[")[0]
                if base == "F_ext":
                    row += [0.0] * element_count(md, v)
                elif md.fmiVersion.startswith("2"):
                    row.append(float(trial[v.name][k]))
                else:
                    size = element_count(md, v)
                    row += [float(trial[f"{base}[{i}]"][k]) for i in range(1, size + 1)]
            rows.append(row)
        return h, rows
    h = 1e-3
    rows = []
    for k in range(2000):
        t = k * h
        tri = triangle(k, 400)
        values = {
            # PTJoint: external torque (N·m) and active muscle torque (N·m).
            "tau_ext": [0.5 * tri], "F_a": [2.0 * t],
            # ElbowExo: the arm's state and estimates as ArmStiffness would send them.
            "qd_elbow": [0.8 * tri], "tau_elbow": [6.0 * tri], "R_elbow": [20.0 + 8.0 * tri],
        }
        row = []
        for v in inputs:
            base = v.name.split("[")[0]
            if base in values:
                row += values[base]
            elif base == "q":
                start = [float(s) for s in str(v.start).split()]
                if md.fmiVersion.startswith("2"):
                    row.append(start[0] + (0.3 * tri if v.name == "q[4]" else 0.0))
                else:
                    row += [s + (0.3 * tri if i == 3 else 0.0) for i, s in enumerate(start)]
            else:
                raise AssertionError(f"no test input for {v.name}")
        rows.append(row)
    return h, rows


def uri(path, under_wine):
    """FMI 2.0 resource URI of `path` on Linux or (drive Z: is wine's Unix root) under wine."""
    return f"file:///Z:{path}" if under_wine else f"file://{path}"


@pytest.mark.parametrize("name", ["ArmStiffness.fmu", "ArmStiffness_fmi3.fmu", "PTJoint.fmu",
                                  "PTJoint_fmi3.fmu", "ElbowExo.fmu", "ElbowExo_fmi3.fmu"])
def test_windows_dll_under_wine_gives_the_linux_outputs(name, toolchain, trial, tmp_path):
    fmu = fmu_path(name)
    md = read_model_description(str(fmu))
    fmi2 = md.fmiVersion.startswith("2")
    ident = md.coSimulation.modelIdentifier
    unzipped = pathlib.Path(extract_fmu(fmu))
    linux_lib = unzipped / ("binaries/linux64" if fmi2 else "binaries/x86_64-linux") / f"{ident}.so"
    dll = unzipped / ("binaries/win64" if fmi2 else "binaries/x86_64-windows") / f"{ident}.dll"
    if not dll.is_file():
        missing(f"{name} has no Windows DLL: build it with `cargo run --release -p fmu_build -- --win64`")
    token = md.guid if fmi2 else md.instantiationToken
    float_type, int_type = ("Real", "Integer") if fmi2 else ("Float64", "Int32")
    inputs = [v for v in md.modelVariables if v.causality == "input" and v.type == float_type]
    out = {t: [v for v in md.modelVariables if v.causality == "output" and v.type == t]
           for t in (float_type, int_type, "Boolean")}
    outputs = out[float_type] + out[int_type] + out["Boolean"]
    h, rows = inputs_for(name, md, inputs, trial)
    plan = tmp_path / "plan.txt"
    write_plan(plan, h, refs(md, inputs), refs(md, out[float_type]), refs(md, out[int_type]),
               refs(md, out["Boolean"]), rows)
    resources = unzipped / "resources"
    res_linux = uri(resources, False) if fmi2 else f"{resources}/"
    res_wine = uri(resources, True) if fmi2 else f"Z:{resources}/"
    subprocess.run([str(toolchain["linux"]), "2" if fmi2 else "3", str(linux_lib), res_linux, token,
                    str(plan), str(tmp_path / "linux.f64")], check=True)
    # The stand-in bcryptprimitives.dll must sit beside the importer: run it from its folder.
    subprocess.run([toolchain["wine"], str(toolchain["win"]), "2" if fmi2 else "3", f"Z:{dll}", res_wine, token,
                    f"Z:{plan}", f"Z:{tmp_path / 'win64.f64'}"], check=True, env=toolchain["env"],
                   cwd=toolchain["win"].parent)
    n_out, n_float = refs(md, outputs)[0], refs(md, out[float_type])[0]
    a = np.fromfile(tmp_path / "linux.f64", dtype="<f8").reshape(len(rows), n_out)
    b = np.fromfile(tmp_path / "win64.f64", dtype="<f8").reshape(len(rows), n_out)
    assert np.isfinite(a).all(), "the Linux run returned a non-finite output with OK"
    names = outputs_named(md, outputs)
    # Statuses, flags and counts must be equal.
    differ = np.argwhere(a[:, n_float:] != b[:, n_float:])
    assert len(differ) == 0, [(int(k), names[n_float + j], a[k, n_float + j], b[k, n_float + j]) for k, j in differ[:5]]
    # Relative to the larger of the value and the output's largest magnitude over the run, with
    # an absolute floor of ABS_FLOOR (in the output's SI unit) for outputs that are zero but for
    # rounding: the reserves are 1e-13 N·m of either sign, which is not a 200 % difference.
    scale = np.maximum(np.maximum(np.abs(a), np.abs(b)), np.abs(a).max(axis=0))
    rel = np.where(a == b, 0.0, np.abs(a - b) / (scale + ABS_FLOOR / REL_TOL))
    worst = np.unravel_index(np.argmax(rel), rel.shape)
    pointwise = np.divide(np.abs(a - b), np.maximum(np.abs(a), np.abs(b)), out=np.zeros_like(a), where=a != b)
    print(f"{name}: {len(rows)} steps × {n_out} outputs, {np.mean(a == b):.4%} bit-identical, "
          f"largest difference {rel[worst]:.3g} of the output's range at step {worst[0]}, "
          f"output {names[worst[1]]}; {np.mean(pointwise <= REL_TOL):.4%} within {REL_TOL} of their own value")
    assert rel[worst] <= REL_TOL, (name, names[worst[1]], worst, a[worst], b[worst])
