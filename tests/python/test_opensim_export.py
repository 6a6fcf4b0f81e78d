"""`armstiff export-osim` against the real OpenSim 4.6 (PyPI `opensim`): OpenSim loads the
exported file, and its muscle-tendon lengths and moment arms (Muscle.computeMomentArm) equal
armstiff's (`armstiff model --json`) within 1e-6 m over a grid of poses.

OpenSim comes from tests/python/requirements-opensim.txt, which tools/setup.sh installs (a
72 MB wheel that not every platform has): without it this file is skipped, except under
CI=true or ARMSTIFF_REQUIRE_OPENSIM=1, where a missing OpenSim is a failure.
"""
import json
import math
import os
import pathlib
import subprocess

import pytest

try:
    import opensim
except ImportError:
    if os.environ.get("ARMSTIFF_REQUIRE_OPENSIM") == "1" or os.environ.get("CI") == "true":
        raise
    pytest.skip("opensim is not installed (tests/python/requirements-opensim.txt)", allow_module_level=True)

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOL_M = 1e-6


def run(exe, *args):
    p = subprocess.run([str(exe), *args], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p


def grid(coordinates, n, limits):
    """The default pose, then n poses with each coordinate at a different fraction of its range
    (or of `limits[name]`, rad or m)."""
    poses = [{c["name"]: c["value"] for c in coordinates}]
    for k in range(n):
        pose = {}
        for i, c in enumerate(coordinates):
            lo, hi = limits.get(c["name"], (c["min"], c["max"]))
            pose[c["name"]] = lo + (hi - lo) * (0.1 + 0.8 * (((i + 3 * k) % 7) / 6.0))
        poses.append(pose)
    return poses


def pose_arg(coordinates, q):
    """`--pose` text: degrees for revolute, metres for prismatic coordinates."""
    kinds = {c["name"]: c["kind"] for c in coordinates}
    return ",".join(f"{n}={(v * 180.0 / 3.141592653589793) if kinds[n] == 'revolute' else v!r}" for n, v in q.items())


def osim_lengths(m, s, muscles):
    m.realizePosition(s)
    return [muscles.get(i).getLength(s) for i in range(muscles.getSize())]


def compare(exe, model_arg, osim_file, n_poses, compute_moment_arm=lambda muscle: True, limits=None):
    """Worst differences, m, between armstiff's lengths and moment arms and OpenSim's: its
    lengths, the central differences of its lengths (r = -dL/dq, armstiff's definition) and
    Muscle.computeMomentArm for the muscles where `compute_moment_arm(name)`. Returns the
    worst (length, -dL/dq, computeMomentArm) differences and OpenSim's values per pose."""
    base = json.loads(run(exe, "model", "--model", model_arg, "--json").stdout)
    coordinates = base["coordinates"]
    m = opensim.Model(str(osim_file))
    s = m.initSystem()
    cs = m.getCoordinateSet()
    muscles = m.getMuscles()
    assert cs.getSize() == len(coordinates)
    assert muscles.getSize() == len(base["muscles"])
    worst = [0.0, 0.0, 0.0]
    seen = []
    for q in grid(coordinates, n_poses, limits or {}):
        ref = json.loads(run(exe, "model", "--model", model_arg, "--pose", pose_arg(coordinates, q), "--json").stdout)
        # The pose goes through degrees on the command line: set the value armstiff evaluated.
        for c in ref["coordinates"]:
            cs.get(c["name"]).setValue(s, c["value"], False)
        lengths = osim_lengths(m, s, muscles)
        differences = {}
        for c in ref["coordinates"]:
            # Five-point central differences: the three-point rule's error, h² L‴/6, reached
            # 1.9e-6 at h = 1e-5 on the anconeus, whose path bends over a sphere of 0.9 cm radius
            # (its L'' about elbow_px is 240 1/m there); the five-point rule's is O(h⁴).
            oc, v, h = cs.get(c["name"]), c["value"], 1e-5
            at = {}
            for k in (-2, -1, 1, 2):
                oc.setValue(s, v + k * h, False)
                at[k] = osim_lengths(m, s, muscles)
            oc.setValue(s, v, False)
            differences[c["name"]] = [-(b1 - a1 + 8 * (a2 - b2)) / (12 * h)
                                      for b1, b2, a2, a1 in zip(at[-2], at[-1], at[1], at[2])]
        m.realizePosition(s)
        pose = {}
        for mu in ref["muscles"]:
            i = muscles.getIndex(mu["name"])
            om = muscles.get(i)
            dl = abs(lengths[i] - mu["length"])
            assert dl < TOL_M, (mu["name"], q, lengths[i], mu["length"])
            worst[0] = max(worst[0], dl)
            for cname, r in mu["moment_arms"].items():
                dr = abs(differences[cname][i] - r)
                assert dr < TOL_M, (mu["name"], cname, q, differences[cname][i], r)
                worst[1] = max(worst[1], dr)
                r_compute = om.computeMomentArm(s, cs.get(cname))
                pose[(mu["name"], cname)] = (lengths[i], r_compute)
                if compute_moment_arm(mu["name"]):
                    dc = abs(r_compute - r)
                    assert dc < TOL_M, ("computeMomentArm", mu["name"], cname, q, r_compute, r)
                    worst[2] = max(worst[2], dc)
        seen.append((ref["coordinates"], pose))
    return worst, seen


def test_default_model_lengths_and_moment_arms_equal_opensims(armstiff_exe, tmp_path):
    out = tmp_path / "default.osim"
    p = run(armstiff_exe, "export-osim", "--out", str(out))
    assert "left out contact" in p.stderr
    worst, _ = compare(armstiff_exe, "default", out, 6)
    print(f"default model: worst length {worst[0]:.1e} m, -dL/dq {worst[1]:.1e} m, computeMomentArm {worst[2]:.1e} m")


def test_arm26_export_lengths_and_moment_arms_equal_opensims(armstiff_exe, tmp_path):
    models = os.environ.get("ARMSTIFF_TEST_MODELS")
    if not models or not (pathlib.Path(models) / "arm26.osim").is_file():
        if os.environ.get("CI") == "true":
            pytest.fail("ARMSTIFF_TEST_MODELS must name the folder of arm26.osim under CI=true")
        pytest.skip("ARMSTIFF_TEST_MODELS is not set (the folder of arm26.osim)")
    src = pathlib.Path(models) / "arm26.osim"
    out = tmp_path / "arm26_exported.osim"
    run(armstiff_exe, "export-osim", "--model", str(src), "--out", str(out))
    # OpenSim's computeMomentArm is not its own -dL/dq on arm26's wrapped paths (BIClong about
    # the shoulder at the default pose: 2.157e-2 m against 2.131e-2 m), on the original file
    # as on the exported one: armstiff is compared with -dL/dq, and OpenSim on the exported
    # file with OpenSim on the original.
    # The poses stay within the grid of armstiff's arm26 reference (tests/data/reference,
    # shoulder -30..90 deg, elbow 0..120 deg): near 120 deg of shoulder elevation armstiff's
    # TRIlong differs from OpenSim 4.6 by up to 5.7e-5 m on the original arm26.osim too (its
    # three wraps, docs/opensim-import.md#export), which is the import's, not the export's.
    envelope = {"r_shoulder_elev": (math.radians(-30), math.radians(90)), "r_elbow_flex": (0.0, math.radians(120))}
    worst, seen = compare(armstiff_exe, str(src), out, 6, compute_moment_arm=lambda muscle: False, limits=envelope)
    print(f"arm26: worst length {worst[0]:.1e} m, -dL/dq {worst[1]:.1e} m")
    m = opensim.Model(str(src))
    s = m.initSystem()
    cs, muscles = m.getCoordinateSet(), m.getMuscles()
    for coordinates, pose in seen:
        for c in coordinates:
            cs.get(c["name"]).setValue(s, c["value"], False)
        m.realizePosition(s)
        for (name, cname), (length, r_compute) in pose.items():
            om = muscles.get(name)
            assert abs(om.getLength(s) - length) < 1e-12, (name, coordinates)
            assert abs(om.computeMomentArm(s, cs.get(cname)) - r_compute) < 1e-12, (name, cname, coordinates)


def test_moving_conditional_and_spline_paths_equal_opensims(armstiff_exe, tmp_path):
    # The test fixture with what OpenSim can express: its natural spline as a SimmSpline, its
    # moving point following one coordinate (OpenSim's MovingPathPoint follows one).
    spec = json.loads((ROOT / "tests" / "model_fixtures" / "test_arm.json").read_text())
    for j in spec["joints"]:
        for t in j["transforms"]:
            if "spline" in (t.get("function") or {}):
                t["function"] = {"simm_spline": t["function"]["spline"]}
    moving = set()
    for mu in spec["muscles"]:
        for pt in mu["path"]:
            if pt.get("moving"):
                axes = [a for a in pt["moving"].values() if a]
                for a in axes:
                    a["coordinate"] = axes[0]["coordinate"]
                moving.add(mu["name"])
    assert moving and any(pt.get("conditional") for mu in spec["muscles"] for pt in mu["path"])
    model = tmp_path / "test_arm.json"
    model.write_text(json.dumps(spec))
    out = tmp_path / "test_arm.osim"
    run(armstiff_exe, "export-osim", "--model", str(model), "--out", str(out))
    # OpenSim's computeMomentArm misses a MovingPathPoint's own motion (elbow_via about el_rx at
    # the default pose: -1.16e-2 m against its own -dL/dq of -1.223e-3 m, armstiff's value).
    worst, _ = compare(armstiff_exe, str(model), out, 6, compute_moment_arm=lambda muscle: muscle not in moving)
    print(f"fixture: worst length {worst[0]:.1e} m, -dL/dq {worst[1]:.1e} m, computeMomentArm {worst[2]:.1e} m")
