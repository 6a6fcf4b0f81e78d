"""ElbowExo.fmu in the loop with ArmStiffness.fmu (FMI 2.0) through the master of
examples/exoskeleton/run_mil.py, and the SSP description of the same loop.

The full default reach (1.2 s at 1 ms) runs once per module, with alpha = 0 and 0.5 and the arm
alone; the stability sweep and the Jacobi / Gauss-Seidel comparison run on the reach's first
0.25 s of movement (0.35 s to 0.6 s), where the elbow torque changes fastest.
"""
import sys
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import ROOT, fmu_path

sys.path.insert(0, str(ROOT / "examples" / "exoskeleton"))
import make_ssp  # noqa: E402
import run_mil  # noqa: E402

# Issue 33's target: torque assist at alpha = 0.5 cuts the elbow muscles' summed force (mean over
# the reach) by at least 30 % against alpha = 0.
MIN_FORCE_CUT = 0.30
# The window of the short runs, s: from the start of the movement.
WINDOW = (0.35, 0.6)
# Jacobi against Gauss-Seidel: the largest difference of the elbow muscles' summed force over the
# window after the first step, as a fraction of its peak (measured: 0.08 %, docs/exoskeleton.md).
# Jacobi's first exo output reaches the arm one step later, so the first step is left out.
JACOBI_TOL = 0.002
# The largest gains documented (docs/exoskeleton.md): alpha = 1 (ALPHA_MAX), beta = 0.25 (BETA_MAX).
ALPHA_MAX = 1.0
BETA_MAX = 0.25
# No chatter: the exo torque moves by at most this much in one 1 ms step (N.m) once the
# differentiator's start transient (the first 50 ms of a run) is over.
MAX_TORQUE_STEP = 0.5


@pytest.fixture(scope="module")
def trial(tmp_path_factory):
    fmu_path("ArmStiffness.fmu")
    fmu_path("ElbowExo.fmu")
    path = tmp_path_factory.mktemp("exo") / "trial.csv"
    return run_mil.load_trial(run_mil.default_trial(path))


@pytest.fixture(scope="module")
def full_reach(trial):
    return {
        "alone": run_mil.run(trial, with_exo=False),
        "alpha0": run_mil.run(trial, exo_params={"alpha": 0.0}),
        "alpha05": run_mil.run(trial, exo_params={"alpha": 0.5}),
    }


@pytest.mark.xfail(strict=True, reason=(
    "issue 33's target is not met on the default reach: the cut is 27.1 % (63.19 N -> 46.09 N), 44 % over "
    "0.35-0.9 s but 0 % over 0.9-1.2 s, where brachioradialis and triceps_lateral_head co-contract for "
    "the other coordinates and the exo's elbow_rz torque leaves more of brachioradialis's flexion to the "
    "triceps (docs/exoskeleton.md)"))
def test_alpha_half_torque_assist_cuts_the_elbow_muscle_force_by_30_percent(full_reach):
    base = full_reach["alpha0"]["elbow_force"].mean()
    assisted = full_reach["alpha05"]["elbow_force"].mean()
    cut = 1 - assisted / base
    assert cut >= MIN_FORCE_CUT, f"elbow muscles' mean force {base:.2f} N -> {assisted:.2f} N: {100 * cut:.1f} % less"
    assert not full_reach["alpha05"]["saturated"].any()


def test_alpha_half_leaves_half_the_elbow_torque_to_the_muscles(full_reach):
    # The inverse dynamics do not depend on F_ext (the markers set q, qd, qdd), so the muscles'
    # elbow torque with the exo is (1 - alpha) of the unassisted one, one step late (the exo
    # reads the arm at the start of the step): 1 % of the peak covers that step.
    name = f"tau[{run_mil.ELBOW}]"
    a = full_reach["alpha0"]["arm"][:, full_reach["alpha0"]["arm_names"].index(name)]
    b = full_reach["alpha05"]["arm"][:, full_reach["alpha05"]["arm_names"].index(name)]
    worst = np.abs(b - 0.5 * a).max()
    assert worst <= 0.01 * np.abs(a).max(), f"{worst:.4f} N.m off half of a {np.abs(a).max():.2f} N.m peak"
    tau_exo = full_reach["alpha05"]["tau_exo"]
    assert np.abs(tau_exo + b - a).max() <= 0.01 * np.abs(a).max()
    assert full_reach["alpha05"]["elbow_force"].mean() < full_reach["alpha0"]["elbow_force"].mean()


def test_zero_assist_leaves_every_arm_output_bit_identical_to_the_arm_alone(full_reach):
    a, b = full_reach["alone"], full_reach["alpha0"]
    assert a["arm_names"] == b["arm_names"]
    assert a["arm"].shape == b["arm"].shape and a["arm"].shape[0] == 1200
    diff = np.flatnonzero((a["arm"].view(np.uint64) != b["arm"].view(np.uint64)).any(axis=0))
    assert diff.size == 0, f"outputs differ: {[a['arm_names'][i] for i in diff[:10]]}"
    assert not b["tau_exo"].any()


def test_jacobi_and_gauss_seidel_agree_within_the_documented_tolerance(trial):
    gs = run_mil.run(trial, "gauss-seidel", {"alpha": 0.5}, t_start=WINDOW[0], t_end=WINDOW[1])
    jac = run_mil.run(trial, "jacobi", {"alpha": 0.5}, t_start=WINDOW[0], t_end=WINDOW[1])
    peak = np.abs(gs["elbow_force"]).max()
    worst = np.abs(gs["elbow_force"] - jac["elbow_force"])[1:].max()
    assert worst <= JACOBI_TOL * peak, f"{worst:.3f} N of a {peak:.1f} N peak"
    # The exchange is not the same: the schemes differ (else this test checks nothing).
    assert worst > 0


@pytest.mark.parametrize("scheme,params", [
    ("gauss-seidel", {"law": 0, "alpha": ALPHA_MAX}),
    ("jacobi", {"law": 0, "alpha": ALPHA_MAX}),
    ("gauss-seidel", {"law": 0, "alpha": ALPHA_MAX, "delay_steps": 20}),
    ("gauss-seidel", {"law": 1, "beta": BETA_MAX, "damping": 1.0}),
    ("jacobi", {"law": 1, "beta": BETA_MAX, "damping": 0.0}),
])
def test_the_loop_stays_bounded_at_the_largest_documented_gains(trial, scheme, params):
    q_ref = None
    if params["law"] == 1:
        # The elbow angle where the window starts, so the spring acts on the movement.
        alone = run_mil.run(trial, with_exo=False, t_start=WINDOW[0], t_end=WINDOW[0] + 0.002)
        q_ref = alone["arm"][0, alone["arm_names"].index(f"q[{run_mil.ELBOW}]")]
        params = dict(params, q_ref=q_ref)
    r = run_mil.run(trial, scheme, params, t_start=WINDOW[0], t_end=WINDOW[1])
    assert np.isfinite(r["arm"]).all() and np.isfinite(r["tau_exo"]).all()
    settled = r["time"] >= WINDOW[0] + 0.05
    steps = np.abs(np.diff(r["tau_exo"][settled]))
    assert steps.max() <= MAX_TORQUE_STEP, f"tau_exo jumps by {steps.max():.3f} N.m in one step"
    assert not r["saturated"].any(), f"{int(r['saturated'].sum())} steps saturated"


@pytest.mark.parametrize("name", ["ElbowExo.fmu", "ElbowExo_fmi3.fmu"])
def test_both_elbow_exo_fmus_validate_and_run_open_loop_in_fmpy(name):
    from fmpy import read_model_description, simulate_fmu
    path = fmu_path(name)
    read_model_description(str(path), validate=True)
    # Open loop, tau_elbow held at 2 N.m: tau_k = 0.5 (2 + tau_k-1), so 2 (1 - 0.5^k) after k steps.
    r = simulate_fmu(str(path), stop_time=0.01, step_size=1e-3, output_interval=1e-3,
                     start_values={"tau_elbow": 2.0, "alpha": 0.5}, output=["tau_exo", "saturated"])
    assert r["tau_exo"][-1] == 2.0 * (1 - 0.5 ** 10)
    assert not r["saturated"].any()


# ---------------------------------------------------------------- the SSP description


def ssd_connections(ssp):
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(str(ssp), validate=True)
    return [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]


def test_the_ssd_is_valid_ssp_1_0_and_its_connections_are_the_masters(tmp_path):
    ssp = tmp_path / "only_ssd.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.write(make_ssp.SSD, "SystemStructure.ssd")
    assert ssd_connections(ssp) == run_mil.CONNECTIONS
    assert make_ssp.SSD.read_text() == make_ssp.ssd_text(), \
        "SystemStructure.ssd is stale: python examples/exoskeleton/make_ssp.py --write-ssd"


def test_every_ssd_connector_is_a_variable_of_its_fmu_with_that_causality():
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    root = ET.parse(make_ssp.SSD).getroot()
    for comp in root.iterfind(".//ssd:Component", ns):
        name = comp.get("name")
        md = ET.parse(ROOT / "modelDescription" / f"{name}_fmi2.xml").getroot()
        causality = {v.get("name"): v.get("causality") for v in md.iter("ScalarVariable")}
        for c in comp.iterfind(".//ssd:Connector", ns):
            assert causality.get(c.get("name")) == c.get("kind"), f"{name}.{c.get('name')}"


def test_the_assembled_ssp_holds_the_ssd_and_both_fmus(tmp_path):
    out = make_ssp.assemble(tmp_path / "ArmExo.ssp")
    with zipfile.ZipFile(out) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/ArmStiffness.fmu", "resources/ElbowExo.fmu"]
    assert ssd_connections(out) == run_mil.CONNECTIONS
