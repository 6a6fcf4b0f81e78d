#!/usr/bin/env python3
"""armstiff and OpenSim 4.6 side by side, in one run, on the same model and the same frames.

Two models: OpenSim's arm26 (`$ARMSTIFF_TEST_MODELS/arm26.osim` or `--arm26`; its elbow
flexion of benches/common/elbow_flexion.rs: 10 -> 130 deg along a half cosine, shoulder 0.3 rad,
1001 frames of 1 ms) and the default arm exported by `armstiff export-osim` (the default reach,
`armstiff trial`, every third frame: 1000 frames of 1.2 ms, its q from `armstiff estimate` on
the built-in model). Both tools read the same .osim file: armstiff imports it (its marker
coordinates y chosen by the import, their values computed by OpenSim from its markers at each
frame's q), OpenSim loads it. Timed per frame:

- OpenSim: set the state + realizePosition + every muscle's length + computeMomentArm for every
  (muscle, coordinate) pair the muscle crosses; InverseDynamicsSolver.solve; static
  optimisation (AnalyzeTool + StaticOptimization over the frames' coordinates, with a
  CoordinateActuator reserve of optimal force 1 on every coordinate; its wall time / frames);
- armstiff: `armstiff estimate --model M` (its own frames/s, printed on stderr: the estimator
  loop, model loading excluded) and the FMU's fmi2SetReal(y, u) + fmi2DoStep through fmpy.

Printed: min and median per frame, the ratios, and the agreement of lengths, moment arms
(armstiff -dL/dq against OpenSim's computeMomentArm and against the central difference of its
lengths), inverse-dynamics torques (at the FMU's q and q-dot, q-double-dot by differences of its
q-dot; forces other than gravity and inertia disabled in OpenSim) and muscle forces (armstiff's
minimum-norm forces against OpenSim's static optimisation, different criteria, so an RMS only).

Needs OpenSim and fmpy (tests/python/requirements-opensim.txt on top of requirements.txt),
a release `armstiff`, and builds the two FMUs with fmu_build (--cdylib target/release/
libarmstiff.so, built if missing). Not run in CI:

    .venv/bin/python tools/bench_opensim.py [--arm26 PATH] [--markdown]
"""
import argparse
import csv
import json
import math
import os
import pathlib
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import opensim
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parent.parent
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
ARMSTIFF = TARGET / "release" / "armstiff"
CDYLIB = TARGET / "release" / "libarmstiff.so"
U_EXCITATION = 0.2


def run(*args, **kw):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"bench_opensim: {' '.join(map(str, args))} failed:\n{p.stderr[-3000:]}")
    return p


def stats(xs):
    return min(xs), statistics.median(xs)


# ---------------------------------------------------------------- motions
def arm26_motion(names):
    """q (rad) per frame of the elbow flexion, and the frame step (s)."""
    frames, h = 1001, 1e-3
    qs = []
    for k in range(frames):
        s = k / (frames - 1)
        q = {n: 0.0 for n in names}
        q["r_elbow_flex"] = math.radians(10.0 + 120.0 * (0.5 - 0.5 * math.cos(math.pi * s)))
        q["r_shoulder_elev"] = 0.3
        qs.append(q)
    return qs, h


def default_motion(tmp):
    """q (rad, m) per frame of the default reach, every third frame, the frame step (s), and
    the markers CSV of those frames (u = U_EXCITATION)."""
    trial = tmp / "trial.csv"
    run(ARMSTIFF, "trial", "--with-excitations", "--out", trial)
    with open(trial) as f:
        rows = list(csv.DictReader(f))[::3]
    markers = tmp / "default_markers.csv"
    with open(markers, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(U_EXCITATION) if k.startswith("u[") else v) for k, v in r.items()})
    est = tmp / "default_markers_estimate.csv"
    run(ARMSTIFF, "estimate", "--markers", markers, "--out", est)
    with open(est) as f:
        rows = list(csv.DictReader(f))
    qcols = [c for c in rows[0] if c.startswith("q_")]
    names = [re.sub(r"^q_|_(rad|m)$", "", c) for c in qcols]
    qs = [{n: float(r[c]) for n, c in zip(names, qcols)} for r in rows]
    h = float(rows[1]["time_s"]) - float(rows[0]["time_s"])
    return qs, h, markers


# ---------------------------------------------------------------- OpenSim
def set_q(model, state, q):
    cs = model.getCoordinateSet()
    for n, v in q.items():
        cs.get(n).setValue(state, v, False)
    model.realizePosition(state)


def opensim_kinematics(path, qs, pairs):
    """Per-frame seconds of state + every muscle's length + computeMomentArm of `pairs`, and the values."""
    m = opensim.Model(str(path))
    s = m.initSystem()
    cs, muscles = m.getCoordinateSet(), m.getMuscles()
    mus = {muscles.get(i).getName(): muscles.get(i) for i in range(muscles.getSize())}
    crd = {n: cs.get(n) for n in {p[1] for p in pairs}}
    times, lengths, arms = [], [], []
    for q in qs:
        t0 = time.perf_counter()
        set_q(m, s, q)
        ls = {n: mu.getLength(s) for n, mu in mus.items()}
        rs = {(a, b): mus[a].computeMomentArm(s, crd[b]) for a, b in pairs}
        times.append(time.perf_counter() - t0)
        lengths.append(ls)
        arms.append(rs)
    return times, lengths, arms


def opensim_length_differences(path, qs, pairs, every):
    """-dL/dq by central differences of OpenSim's lengths (h = 1e-5), at every `every`-th frame."""
    m = opensim.Model(str(path))
    s = m.initSystem()
    cs, muscles = m.getCoordinateSet(), m.getMuscles()
    out = {}
    for k in range(0, len(qs), every):
        q = qs[k]
        for a, b in pairs:
            h = 1e-5
            qp, qm = dict(q), dict(q)
            qp[b] += h
            qm[b] -= h
            set_q(m, s, qp)
            lp = muscles.get(a).getLength(s)
            set_q(m, s, qm)
            lm = muscles.get(a).getLength(s)
            out[(k, a, b)] = -(lp - lm) / (2 * h)
    return out


def opensim_inverse_dynamics(path, qs, qds, qdds):
    """Per-frame seconds of InverseDynamicsSolver.solve and its generalized forces (by name),
    with the muscles disabled: inertia, gravity less the soft limits (CoordinateLimitForce),
    as armstiff's T is its inverse dynamics less its passive structures."""
    m = opensim.Model(str(path))
    muscles = m.getMuscles()
    for i in range(muscles.getSize()):
        muscles.get(i).set_appliesForce(False)
    s = m.initSystem()
    cs = m.getCoordinateSet()
    solver = opensim.InverseDynamicsSolver(m)
    # Where each coordinate's speed sits in the state's u (the solver's order): set it alone.
    order = [None] * s.getNU()
    for i in range(cs.getSize()):
        for j in range(cs.getSize()):
            cs.get(j).setSpeedValue(s, 1.0 if i == j else 0.0)
        u = s.getU()
        order[next(k for k in range(s.getNU()) if u.get(k) == 1.0)] = cs.get(i).getName()
    coords = {n: cs.get(n) for n in order}
    times, taus = [], []
    udot = opensim.Vector(len(order), 0.0)
    for q, qd, qdd in zip(qs, qds, qdds):
        t0 = time.perf_counter()
        for n in order:
            coords[n].setValue(s, q[n], False)
            coords[n].setSpeedValue(s, qd[n])
        m.realizeVelocity(s)
        for i, n in enumerate(order):
            udot.set(i, qdd[n])
        tau = solver.solve(s, udot)
        times.append(time.perf_counter() - t0)
        taus.append({n: tau.get(i) for i, n in enumerate(order)})
    return times, taus


def opensim_static_optimization(path, qs, h, tmp, tag):
    """Wall time of AnalyzeTool + StaticOptimization over the frames, and its muscle forces."""
    m = opensim.Model(str(path))
    cs = m.getCoordinateSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        a = opensim.CoordinateActuator(c.getName())
        a.setName(f"reserve_{c.getName()}")
        a.setOptimalForce(1.0)
        a.setMinControl(-math.inf)
        a.setMaxControl(math.inf)
        m.addForce(a)
    model_file = tmp / f"{tag}_with_reserves.osim"
    m.printToXML(str(model_file))
    names = [cs.get(i).getName() for i in range(cs.getSize())]
    rotational = {cs.get(i).getName(): cs.get(i).getMotionType() == 1 for i in range(cs.getSize())}
    mot = tmp / f"{tag}_coordinates.mot"
    with open(mot, "w") as f:
        f.write(f"{tag}\nversion=1\nnRows={len(qs)}\nnColumns={len(names) + 1}\ninDegrees=yes\nendheader\n")
        f.write("time\t" + "\t".join(names) + "\n")
        for k, q in enumerate(qs):
            vals = [math.degrees(q[n]) if rotational[n] else q[n] for n in names]
            f.write(f"{k * h!r}\t" + "\t".join(repr(v) for v in vals) + "\n")
    results = tmp / f"{tag}_so"
    results.mkdir(exist_ok=True)
    tool = opensim.AnalyzeTool()
    tool.setName(tag)
    tool.setModelFilename(str(model_file))
    tool.setCoordinatesFileName(str(mot))
    tool.setLowpassCutoffFrequency(-1)
    tool.setInitialTime(0.0)
    tool.setFinalTime((len(qs) - 1) * h)
    tool.setResultsDir(str(results))
    so = opensim.StaticOptimization()
    so.setStartTime(0.0)
    so.setEndTime((len(qs) - 1) * h)
    so.setUseModelForceSet(True)
    so.setActivationExponent(2)
    so.setUseMusclePhysiology(True)
    tool.getAnalysisSet().cloneAndAppend(so)
    setup = tmp / f"{tag}_analyze.xml"
    tool.printToXML(str(setup))
    tool = opensim.AnalyzeTool(str(setup))
    t0 = time.perf_counter()
    tool.run()
    wall = time.perf_counter() - t0
    forces = read_sto(results / f"{tag}_StaticOptimization_force.sto")
    return wall, forces


def read_sto(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.strip() == "endheader")
    header = lines[i + 1].split("\t")
    return [dict(zip(header, map(float, l.split("\t")))) for l in lines[i + 2:] if l.strip()]


# ---------------------------------------------------------------- armstiff
def marker_inputs(path, qs, h, names_y, n_muscles, out):
    """The markers CSV (time, y, u) of the frames: y computed by OpenSim from the model's markers."""
    m = opensim.Model(str(path))
    s = m.initSystem()
    ms = m.getMarkerSet()
    comps = [(ms.get(y.rsplit(".", 1)[0]), "xyz".index(y.rsplit(".", 1)[1])) for y in names_y]
    ys = []
    with open(out, "w") as f:
        f.write(",".join(["time"] + [f"y[{i + 1}]" for i in range(len(names_y))] + [f"u[{i + 1}]" for i in range(n_muscles)]) + "\n")
        for k, q in enumerate(qs):
            set_q(m, s, q)
            y = [mk.getLocationInGround(s).get(a) for mk, a in comps]
            ys.append(y)
            f.write(",".join([repr(k * h)] + [repr(v) for v in y] + [repr(U_EXCITATION)] * n_muscles) + "\n")
    return ys


def armstiff_estimate(model, markers, out):
    p = run(ARMSTIFF, "estimate", "--model", model, "--markers", markers, "--out", out)
    fps = float(re.search(r"frames in [0-9.]+ s, ([0-9.]+) frames/s", p.stderr).group(1))
    with open(out) as f:
        return 1.0 / fps, list(csv.DictReader(f))


def build_fmu(model, out):
    if not CDYLIB.is_file():
        run("cargo", "build", "--release", "-q", "--lib", cwd=ROOT)
    run("cargo", "run", "--release", "-q", "-p", "fmu_build", "--", "--model", model, "--out", out, "--cdylib", CDYLIB, cwd=ROOT)


def fmu_loop(fmu, ys, h, passes=3):
    """Best of `passes` per frame of fmi2SetReal(y, u) + fmi2DoStep, and q, qd, tau, phi per frame."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ny = sum(1 for n in vr if n.startswith("y["))
    nm = sum(1 for n in vr if n.startswith("u["))
    nq = sum(1 for n in vr if n.startswith("q["))
    vy = [vr[f"y[{i + 1}]"] for i in range(ny)]
    vu = [vr[f"u[{i + 1}]"] for i in range(nm)]
    outs = {k: [vr[f"{k}[{i + 1}]"] for i in range(n)] for k, n in (("q", nq), ("qd", nq), ("tau", nq), ("phi", nm))}
    unzip = extract(str(fmu))
    best = [math.inf] * len(ys)
    record = []
    try:
        for p in range(passes):
            slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
            slave.instantiate()
            slave.setupExperiment(startTime=0.0)
            slave.enterInitializationMode()
            slave.setReal(vy, ys[0])
            slave.setReal(vu, [U_EXCITATION] * nm)
            slave.exitInitializationMode()
            for k in range(1, len(ys)):
                t0 = time.perf_counter()
                slave.setReal(vy, ys[k])
                slave.setReal(vu, [U_EXCITATION] * nm)
                slave.doStep(currentCommunicationPoint=(k - 1) * h, communicationStepSize=h)
                best[k] = min(best[k], time.perf_counter() - t0)
                if p == 0:
                    record.append({key: slave.getReal(v) for key, v in outs.items()})
            slave.terminate()
            slave.freeInstance()
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
    return best[1:], record


# ---------------------------------------------------------------- one model
def bench_model(tag, osim_file, armstiff_model, qs, h, tmp, markers=None):
    """OpenSim on `osim_file`, armstiff on `armstiff_model` (the same file, or the model it was
    exported from), over the frames `qs`; armstiff's inputs are `markers`, or y computed by
    OpenSim from the markers at each q."""
    log = lambda what: print(f"bench_opensim: {tag}: {what} ({time.strftime('%H:%M:%S')})", file=sys.stderr, flush=True)
    info = json.loads(run(ARMSTIFF, "model", "--model", armstiff_model, "--json").stdout)
    coordinates = [c["name"] for c in info["coordinates"]]
    names_y = list(info["marker_coordinates"])
    muscles = [mu["name"] for mu in info["muscles"]]
    pairs = [(mu["name"], c) for mu in info["muscles"] for c, r in mu["moment_arms"].items() if r != 0.0]

    if markers is None:
        markers = tmp / f"{tag}_markers.csv"
        marker_inputs(osim_file, qs, h, names_y, len(muscles), markers)
    log("armstiff estimate")
    est_s, est_rows = armstiff_estimate(armstiff_model, markers, tmp / f"{tag}_estimate.csv")
    fmu = tmp / f"{tag}.fmu"
    log("fmu_build")
    build_fmu(armstiff_model, fmu)
    with open(markers) as f:
        ys = [[float(r[f"y[{i + 1}]"]) for i in range(len(names_y))] for r in csv.DictReader(f)]
    log("FMU doStep loop")
    fmu_times, rec = fmu_loop(fmu, ys, h)

    log("OpenSim lengths and moment arms")
    kin_times, lengths, arms = opensim_kinematics(osim_file, qs, pairs)
    # The FMU's state after step k is frame k + 1.
    q_f = [dict(zip(coordinates, r["q"])) for r in rec]
    qd_f = [dict(zip(coordinates, r["qd"])) for r in rec]
    qdd_f = [{n: (qd_f[k][n] - qd_f[k - 1][n]) / h if k else 0.0 for n in coordinates} for k in range(len(qd_f))]
    log("OpenSim inverse dynamics")
    id_times, taus = opensim_inverse_dynamics(osim_file, q_f, qd_f, qdd_f)
    log("OpenSim static optimisation")
    so_wall, so_forces = opensim_static_optimization(osim_file, qs, h, tmp, tag)

    # Agreement at a tenth of the frames (each is one `armstiff model` call).
    every = max(1, len(qs) // 10)
    log("agreement")
    diffs = opensim_length_differences(osim_file, qs, pairs, every)
    kinds = {c["name"]: c["kind"] for c in info["coordinates"]}
    dl = dr_c = 0.0
    dr_d = {"revolute": 0.0, "prismatic": 0.0}
    for k in range(0, len(qs), every):
        pose = ",".join(f"{n}={math.degrees(v) if kinds[n] == 'revolute' else v!r}" for n, v in qs[k].items())
        ref = json.loads(run(ARMSTIFF, "model", "--model", armstiff_model, "--pose", pose, "--json").stdout)
        for mu in ref["muscles"]:
            dl = max(dl, abs(mu["length"] - lengths[k][mu["name"]]))
            for c, r in mu["moment_arms"].items():
                if (mu["name"], c) in arms[k]:
                    dr_c = max(dr_c, abs(r - arms[k][(mu["name"], c)]))
                    dr_d[kinds[c]] = max(dr_d[kinds[c]], abs(r - diffs[(k, mu["name"], c)]))
    # armstiff's T also nets out the ligaments, which the .osim file leaves out: their
    # coordinates (the joints between a ligament's two bodies) are compared apart.
    spanned = ligament_coordinates(armstiff_model)
    keep = [i for i, n in enumerate(coordinates) if n not in spanned]
    apart = [i for i, n in enumerate(coordinates) if n in spanned]
    tau_a = np.array([r["tau"] for r in rec[2:]])
    tau_o = np.array([[t[n] for n in coordinates] for t in taus[2:]])
    tau_d = np.abs(tau_a - tau_o)
    phi_a = np.array([r["phi"] for r in rec])
    n_so = min(len(so_forces), len(phi_a))
    phi_o = np.array([[row.get(m, math.nan) for m in muscles] for row in so_forces[:n_so]])
    return {
        "model": tag,
        "muscles": len(muscles),
        "coordinates": len(coordinates),
        "pairs": len(pairs),
        "frames": len(qs),
        "opensim_kinematics": stats(kin_times),
        "opensim_id": stats(id_times),
        "opensim_so_mean": so_wall / len(qs),
        "armstiff_estimate": est_s,
        "armstiff_fmu": stats(fmu_times),
        "length_diff_m": dl,
        "moment_arm_vs_compute_m": dr_c,
        "moment_arm_vs_difference_m": dr_d["revolute"],
        "moment_arm_vs_difference_prismatic": dr_d["prismatic"],
        "tau_max_abs_diff": float(np.nanmax(tau_d[:, keep])),
        "tau_max_abs": float(np.nanmax(np.abs(tau_o[:, keep]))),
        "tau_ligament_coordinates": [coordinates[i] for i in apart],
        "tau_max_abs_diff_ligament_coordinates": float(np.nanmax(tau_d[:, apart])) if apart else None,
        "phi_rms_diff_N": float(np.sqrt(np.nanmean((phi_a[:n_so] - phi_o) ** 2))),
        "phi_rms_N": float(np.sqrt(np.nanmean(phi_o ** 2))),
        "est_valid": sum(1 for r in est_rows if r.get("valid") in ("1", "true")) ,
    }


def ligament_coordinates(armstiff_model):
    """Coordinates of the joints between the two bodies of each of the model's ligaments."""
    p = pathlib.Path(armstiff_model)
    if p.suffix.lower() != ".json":
        return set()
    spec = json.loads(p.read_text())
    parent = {j["child"]: j for j in spec["joints"]}

    def chain(body):
        out = []
        while body in parent:
            out.append(parent[body])
            body = parent[body]["parent"]
        return out

    spanned = set()
    for lig in spec.get("ligaments", []):
        a, b = chain(lig["body_a"]), chain(lig["body_b"])
        names_a, names_b = {j["name"] for j in a}, {j["name"] for j in b}
        for j in a + b:
            if (j["name"] in names_a) != (j["name"] in names_b):
                spanned.update(t["coordinate"] for t in j["transforms"] if t.get("coordinate"))
    return spanned


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return f"{cpu}, {os.cpu_count()} logical CPUs, {platform.system()} {platform.release()}, Python {platform.python_version()}, OpenSim {opensim.__version__}; load average before {load}"


def table(results):
    us = lambda s: f"{s * 1e6:.0f}" if s * 1e6 >= 10 else f"{s * 1e6:.1f}"
    lines = [
        "| model | muscles × coordinates (crossed pairs) | frames | OpenSim state + lengths + computeMomentArm, µs (min / median) | OpenSim InverseDynamicsSolver, µs | OpenSim static optimisation, µs a frame (mean) | armstiff estimate, µs a frame | armstiff FMU doStep via fmpy, µs (min / median) | static optimisation / FMU median | static optimisation / estimate |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in results:
        lines.append(
            f"| {r['model']} | {r['muscles']} × {r['coordinates']} ({r['pairs']}) | {r['frames']} | "
            f"{us(r['opensim_kinematics'][0])} / {us(r['opensim_kinematics'][1])} | {us(r['opensim_id'][0])} / {us(r['opensim_id'][1])} | "
            f"{us(r['opensim_so_mean'])} | {us(r['armstiff_estimate'])} | {us(r['armstiff_fmu'][0])} / {us(r['armstiff_fmu'][1])} | "
            f"{r['opensim_so_mean'] / r['armstiff_fmu'][1]:.1f} | {r['opensim_so_mean'] / r['armstiff_estimate']:.1f} |"
        )
    lines += [
        "",
        "| model | max abs Δ length, m | max abs Δ moment arm against computeMomentArm, m | against OpenSim's −dL/dq: revolute (m), prismatic (m/m) | max abs Δ τ (of max abs τ), N·m or N | the same on the ligaments' coordinates | RMS Δ force (of RMS force), N |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in results:
        lig = r["tau_max_abs_diff_ligament_coordinates"]
        lig = "—" if lig is None else f"{lig:.3g} ({', '.join(r['tau_ligament_coordinates'])})"
        lines.append(
            f"| {r['model']} | {r['length_diff_m']:.1e} | {r['moment_arm_vs_compute_m']:.1e} | "
            f"{r['moment_arm_vs_difference_m']:.1e}, {r['moment_arm_vs_difference_prismatic']:.1e} | "
            f"{r['tau_max_abs_diff']:.3g} ({r['tau_max_abs']:.3g}) | {lig} | {r['phi_rms_diff_N']:.3g} ({r['phi_rms_N']:.3g}) |"
        )
    return "\n".join(lines)


def main():
    opensim.Logger.setLevelString("error")
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--arm26", type=pathlib.Path, help="arm26.osim (default: $ARMSTIFF_TEST_MODELS/arm26.osim)")
    ap.add_argument("--markdown", action="store_true", help="print the tables as Markdown only")
    ap.add_argument("--keep", type=pathlib.Path, help="keep the intermediate files in this directory")
    args = ap.parse_args()
    arm26 = args.arm26 or (pathlib.Path(os.environ["ARMSTIFF_TEST_MODELS"]) / "arm26.osim" if "ARMSTIFF_TEST_MODELS" in os.environ else None)
    if arm26 is None or not arm26.is_file():
        sys.exit("bench_opensim: arm26.osim not found (--arm26 PATH or $ARMSTIFF_TEST_MODELS)")
    if not ARMSTIFF.is_file():
        run("cargo", "build", "--release", "-q", "--bin", "armstiff", cwd=ROOT)
    header = machine()
    tmp = args.keep or pathlib.Path(tempfile.mkdtemp(prefix="armstiff_bench_opensim_"))
    tmp.mkdir(parents=True, exist_ok=True)
    try:
        exported = tmp / "default_arm.osim"
        run(ARMSTIFF, "export-osim", "--out", exported)
        info = json.loads(run(ARMSTIFF, "model", "--model", arm26, "--json").stdout)
        qs26, h26 = arm26_motion([c["name"] for c in info["coordinates"]])
        qsd, hd, markers = default_motion(tmp)
        # armstiff runs the default arm itself: its marker coordinates y include cluster
        # orientations, which an .osim file cannot hold (docs/opensim-import.md#export).
        results = [
            bench_model("arm26", arm26, arm26, qs26, h26, tmp),
            bench_model("default", exported, ROOT / "resources" / "default_arm.json", qsd, hd, tmp, markers),
        ]
    finally:
        if args.keep is None:
            shutil.rmtree(tmp, ignore_errors=True)
    if not args.markdown:
        print(header)
        print(json.dumps(results, indent=1))
    print(table(results))


if __name__ == "__main__":
    main()
