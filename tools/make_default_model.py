#!/usr/bin/env python3
"""Generate resources/default_arm.json, the default 15-DOF / 39-muscle arm model.

Run by hand from the crate root (Python 3 standard library only):

    python3 tools/make_default_model.py [--osim $ARMSTIFF_TEST_MODELS/das4_v4.osim] [--check]

The tests never run this script; the JSON it writes is committed. To regenerate the model, run
these three steps in this order (each after the one before, on the file it wrote):

    python3 tools/make_default_model.py
    cargo run --release -- model --model resources/default_arm.json --fit-lengths resources/default_arm.json
    cargo run --release -- strength --model resources/default_arm.json \
        --calibrate tests/data/strength/targets.csv --groups tests/data/strength/groups.csv \
        --fit-forces resources/default_arm.json

The third step scales the maximal isometric forces (phi0) of each muscle group of
tests/data/strength/groups.csv by one factor so that the model's maximal isometric joint moments
meet the published strength of tests/data/strength/targets.csv (src/model/strength_fit.rs;
docs/strength.md); it prints every target before and after and the implied specific tensions.
Its scales are relative to the forces it is given, so it must run on this script's output (Table C
forces): it refuses a model whose description says it is already calibrated. After any change of
the muscle paths run all three steps, then update `NOT_MET` in tests/default_model_strength.rs
and the tables in docs/strength.md from the printed report. The frozen Table C model
(resources/table_c_arm.json) is not regenerated.

The second step fits each muscle's `length_scale` (Table C's tendon, optimal fascicle and x_path
lengths are kept verbatim in `params`; the compiled muscle multiplies them by the scale, so that
the longest path over the extreme postures equals the scaled x_path; see
src/model/length_fit.rs). This script carries the `length_scale` values of the existing output
file over and writes the file exactly as the Rust model format serialises it, so on unchanged
inputs the three steps reproduce the committed file byte for byte (this script alone writes it
with Table C's forces, before the calibration); after a change of the geometry run the second and
third steps again (tests/default_model_lengths.rs and tests/default_model_strength.rs fail until
then).

Sources of the numbers (each is cited again where it is used below):
- Coordinates, markers, muscle list: Piovesan & Bortoletto 2020, Table 1 and Table A.
- Muscle parameters: Piovesan & Bortoletto 2020, Table C (Yamaguchi et al. 1990), converted to SI.
- Joint centres, joint axes, marker points, muscle attachment and via points:
  DAS4, the Dynamic Arm Simulator (`das4_v4.osim`, AbdnBiomechEng/arm-model, MIT licence;
  model constructed by Dimitra Blana, based on the Delft shoulder and elbow model and Wendy
  Murray's hand model; Blana, Hincapie, Chadwick & Kirsch 2008, J Biomech 41:1714; Blana,
  Chadwick, van den Bogert & Murray 2016, Comput Methods Biomech Biomed Engin),
  evaluated at DAS4's default pose and re-expressed in this model's frames.
- Segment inertial parameters of humerus, forearm and hand: de Leva (1996), J Biomech 29:1223-1230,
  Table 4 (adult males, 73.0 kg, 1.741 m). Clavicle and scapula are not in de Leva: DAS4's values.
- Subclavius (no DAS4 element): authored from anatomy, see SUBCLAVIUS below.

Frames. This model's thorax frame (ground, origin at the incisura jugularis, DAS4 marker IJ):
x anterior, y medial (to the subject's left for this right arm), z up (Piovesan & Bortoletto 2020, Fig. 3).
OpenSim's (DAS4's) thorax frame is x anterior, y up, z lateral (right), so a vector v_os maps
to v = P v_os with P = [[0,0,-1],[-1,0,0],[0,1,0]] (a proper rotation).
Note: DAS4's thorax frame is NOT OpenSim's usual one: it is x lateral (right), y up, z posterior
(checked on its thorax markers: C7 and T8 have z > 0, PX lies below IJ with z < 0, the lateral
epicondyle EL has a larger x than the medial EM with the arm abducted). P maps it onto ours.

Every body frame coincides with its proximal joint frame at q = 0, and q = 0 is DAS4's default
pose (girdle at DAS4 defaults, humerus at DAS4's default 28 deg thoracohumeral elevation, elbow
extended, wrist neutral) except the forearm, taken at DAS4 PS_y = PS_REF = 1.4 rad (80 deg of
pronation, see PS_REF). child_frame is the identity for every joint, so the body frame *is* the
joint frame at q = 0.
"""
import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

# ----------------------------------------------------------------------------- small linear algebra


def vadd(a, b):
    return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]


def vsub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def vscale(a, s):
    return [a[0] * s, a[1] * s, a[2] * s]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return [a[0] / n, a[1] / n, a[2] / n]


def mmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mvec(A, v):
    return [dot(A[0], v), dot(A[1], v), dot(A[2], v)]


def mT(A):
    return [[A[j][i] for j in range(3)] for i in range(3)]


def eye():
    return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def axis_angle(axis, ang):
    x, y, z = unit(axis)
    c, s = math.cos(ang), math.sin(ang)
    C = 1 - c
    return [
        [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
        [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
        [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
    ]


def rot_xyz(a, b, c):
    """Body-fixed X-Y-Z: R = Rx(a) Ry(b) Rz(c) (OpenSim frame orientation)."""
    return mmul(mmul(axis_angle([1, 0, 0], a), axis_angle([0, 1, 0], b)), axis_angle([0, 0, 1], c))


def xyz_from_rot(R):
    """Inverse of rot_xyz (|b| < 90 deg)."""
    b = math.asin(max(-1.0, min(1.0, R[0][2])))
    a = math.atan2(-R[1][2], R[2][2])
    c = math.atan2(-R[0][1], R[0][0])
    return [a, b, c]


def from_columns(x, y, z):
    return [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]


def col(R, j):
    return [R[0][j], R[1][j], R[2][j]]


# DAS4 thorax axes (x right, y up, z posterior) -> this model's (x ant, y medial = left, z up).
P = [[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]


def cvt(v_os):
    return mvec(P, v_os)


# ----------------------------------------------------------------------------- DAS4 (OpenSim) reader


def floats(text):
    return [float(t) for t in text.split()]


def natural_spline(xs, ys):
    """Natural cubic spline (second derivative zero at the ends); returns f(x)."""
    n = len(xs)
    if n == 2:
        return lambda x: ys[0] + (ys[1] - ys[0]) * (x - xs[0]) / (xs[1] - xs[0])
    h = [xs[i + 1] - xs[i] for i in range(n - 1)]
    a = [0.0] * n
    b = [1.0] * n
    c = [0.0] * n
    d = [0.0] * n
    for i in range(1, n - 1):
        a[i] = h[i - 1]
        b[i] = 2 * (h[i - 1] + h[i])
        c[i] = h[i]
        d[i] = 6 * ((ys[i + 1] - ys[i]) / h[i] - (ys[i] - ys[i - 1]) / h[i - 1])
    for i in range(1, n):
        w = a[i] / b[i - 1]
        b[i] -= w * c[i - 1]
        d[i] -= w * d[i - 1]
    m = [0.0] * n
    m[n - 1] = d[n - 1] / b[n - 1]
    for i in range(n - 2, -1, -1):
        m[i] = (d[i] - c[i] * m[i + 1]) / b[i]

    def f(x):
        i = 0
        while i < n - 2 and x > xs[i + 1]:
            i += 1
        t = x - xs[i]
        hi = h[i]
        return (ys[i] + t * ((ys[i + 1] - ys[i]) / hi - hi * (2 * m[i] + m[i + 1]) / 6)
                + t * t * m[i] / 2 + t ** 3 * (m[i + 1] - m[i]) / (6 * hi))

    return f


def read_function(el):
    """OpenSim function element -> python callable (only what DAS4 uses)."""
    for f in el:
        if f.tag == "LinearFunction":
            s, i = floats(f.find("coefficients").text)
            return lambda x, s=s, i=i: s * x + i
        if f.tag == "Constant":
            v = float(f.find("value").text)
            return lambda x, v=v: v
        if f.tag in ("SimmSpline", "NaturalCubicSpline"):
            return natural_spline(floats(f.find("x").text), floats(f.find("y").text))
        if f.tag == "PiecewiseLinearFunction":
            xs, ys = floats(f.find("x").text), floats(f.find("y").text)

            def pl(x, xs=xs, ys=ys):
                for k in range(len(xs) - 1):
                    if x <= xs[k + 1] or k == len(xs) - 2:
                        return ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k])
            return pl
    raise ValueError("unsupported function in " + el.tag)


class Das4:
    """The parts of das4_v4.osim this generator needs: bodies, joints, markers, muscles."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.path = path
        self.bodies = {}
        for b in root.iter("Body"):
            self.bodies[b.get("name")] = {
                "mass": float(b.find("mass").text),
                "com": floats(b.find("mass_center").text),
                "inertia": floats(b.find("inertia").text),
            }
        self.coord_default = {}
        self.coord_range = {}
        self.joints = []
        for j in root.iter("CustomJoint"):
            frames = {}
            for fr in j.find("frames"):
                frames[fr.get("name")] = {
                    "body": fr.find("socket_parent").text.split("/")[-1],
                    "t": floats(fr.find("translation").text),
                    "R": rot_xyz(*floats(fr.find("orientation").text)),
                }
            pf = frames[j.find("socket_parent_frame").text]
            cf = frames[j.find("socket_child_frame").text]
            for c in j.iter("Coordinate"):
                self.coord_default[c.get("name")] = float(c.find("default_value").text)
                self.coord_range[c.get("name")] = floats(c.find("range").text)
            axes = []
            for ta in j.find("SpatialTransform"):
                cn = ta.find("coordinates")
                axes.append({
                    "name": ta.get("name"),
                    "axis": floats(ta.find("axis").text),
                    "coord": cn.text.strip() if cn is not None and cn.text else None,
                    "f": read_function(ta),
                })
            self.joints.append({"name": j.get("name"), "pf": pf, "cf": cf, "axes": axes})
        # Coupled coordinates (CoordinateCouplerConstraint): dependent = f(independent).
        self.couplers = []
        for c in root.iter("CoordinateCouplerConstraint"):
            self.couplers.append((c.find("dependent_coordinate_name").text.strip(),
                                  c.find("independent_coordinate_names").text.strip(),
                                  read_function(c.find("coupled_coordinates_function"))))
        self.markers = {}
        for m in root.iter("Marker"):
            self.markers[m.get("name")] = (m.find("socket_parent_frame").text.split("/")[-1],
                                           floats(m.find("location").text))
        self.muscles = {}
        self.wraps = {}
        for m in root.iter():
            gp = m.find("GeometryPath")
            if gp is None or m.get("name") is None:
                continue
            pts = []
            for p in gp.find("PathPointSet").find("objects"):
                body = p.find("socket_parent_frame").text.split("/")[-1]
                if p.tag == "MovingPathPoint":
                    fx = read_function(p.find("x_location"))
                    fy = read_function(p.find("y_location"))
                    fz = read_function(p.find("z_location"))
                    cname = p.find("socket_x_coordinate").text.split("/")[-1]
                    pts.append({"body": body, "moving": (cname, fx, fy, fz), "name": p.get("name")})
                else:
                    loc = floats(p.find("location").text)
                    d = {"body": body, "loc": loc, "name": p.get("name")}
                    if p.tag == "ConditionalPathPoint":
                        d["cond"] = (p.find("socket_coordinate").text.split("/")[-1],
                                     floats(p.find("range").text))
                    pts.append(d)
            self.muscles[m.get("name")] = pts
            ws = gp.find("PathWrapSet")
            objs = ws.find("objects") if ws is not None else None
            self.wraps[m.get("name")] = [w.find("wrap_object").text for w in objs] if objs is not None else []

    def pose(self, q=None):
        """Ground transforms {body: (R, o)} (OpenSim axes) at coordinates q (defaults elsewhere)."""
        val = dict(self.coord_default)
        if q:
            val.update(q)
        for dep, ind, f in self.couplers:
            val[dep] = f(val[ind])
        X = {"ground": (eye(), [0.0, 0.0, 0.0])}
        for j in self.joints:  # DAS4 lists joints parent-first
            Rp, op = X[j["pf"]["body"]]
            Rf = mmul(Rp, j["pf"]["R"])
            of = vadd(op, mvec(Rp, j["pf"]["t"]))
            R = eye()
            t = [0.0, 0.0, 0.0]
            for ax in j["axes"]:
                v = ax["f"](val[ax["coord"]] if ax["coord"] else 0.0)
                if ax["name"].startswith("rotation"):
                    R = mmul(R, axis_angle(ax["axis"], v))  # body-fixed sequence
                else:
                    t = vadd(t, vscale(ax["axis"], v))  # in the parent offset frame
            Rm = mmul(Rf, R)
            om = vadd(of, mvec(Rf, t))
            # child body = M frame * cf^-1
            Rc = mmul(Rm, mT(j["cf"]["R"]))
            oc = vsub(om, mvec(Rc, j["cf"]["t"]))
            X[j["cf"]["body"]] = (Rc, oc)
        self.val = val
        return X

    def point_ground(self, X, body, loc):
        R, o = X[body]
        return vadd(o, mvec(R, loc))


# ----------------------------------------------------------------------------- Piovesan & Bortoletto 2020 tables

# Table 1 of Piovesan & Bortoletto 2020, in order: (name, kind, description)
COORDINATES = [
    ("wrist_ry", "revolute", "wrist flexion(+)/extension(-) (Table 1: Ry wrist)"),
    ("wrist_rz", "revolute", "wrist ulnar(+)/radial(-) deviation (Table 1: Rz wrist, ad/abduction)"),
    ("elbow_rx", "revolute", "forearm pronation(+)/supination(-), 0 = 80 deg from full supination (Table 1: Rx elbow)"),
    ("elbow_rz", "revolute", "elbow flexion(+)/extension, 0 = extended (Table 1: Rz elbow)"),
    ("sc_ry", "revolute", "sterno-clavicular protraction(+)/retraction about the vertical axis (Table 1: Ry SC)"),
    ("sc_rx", "revolute", "sterno-clavicular depression(+)/elevation about the anterior axis (Table 1: Rx SC)"),
    ("gh_rx", "revolute", "gleno-humeral abduction(+)/adduction (Table 1: Rx GH)"),
    ("gh_ry", "revolute", "gleno-humeral flexion(+)/extension (Table 1: Ry GH)"),
    ("gh_rz", "revolute", "gleno-humeral internal(+)/external rotation about the humeral axis (Table 1: Rz GH)"),
    ("ac_rx", "revolute", "acromio-clavicular rotation about the anterior axis (Table 1: Rx AC, ab-adduction)"),
    ("ac_ry", "revolute", "acromio-clavicular rotation about the vertical axis (Table 1: Ry AC, flex-extension)"),
    ("ac_rz", "revolute", "acromio-clavicular rotation about the clavicle axis (Table 1: Rz AC, int-ext rotation)"),
    ("wrist_pz", "prismatic", "axial slide of the wrist centre along the forearm axis (Table 1: Pz wrist)"),
    ("elbow_px", "prismatic", "axial slide of the elbow centre along the forearm axis (Table 1: Px elbow)"),
    ("ac_pz", "prismatic", "axial slide of the acromio-clavicular centre along the clavicle (Table 1: Pz AC)"),
]

# Table A order with snake_case names; DAS4 elements chosen from das4_muscle_map.csv.
# (name, Table C row: mass g, x0T cm, X0 cm, PCSA cm2, phi0 N, x_path cm, x_max x0, U_r, %sf, %ff)
TABLE_C = [
    ("anconeus", 7.1, 6.7, 2.7, 2.50, 78.91, 9.5, 1.14, 0.8, 30.0, 70.0),
    ("biceps_short_head", 32.0, 19.0, 13.0, 73.80, 73.85, 34.3, 1.24, 0.8, 50.0, 50.0),
    ("biceps_long_head", 60.0, 18.0, 13.6, 4.20, 132.35, 33.9, 1.23, 0.8, 42.3, 57.7),
    ("brachialis", 62.9, 4.0, 8.0, 7.40, 235.72, 13.4, 1.19, 0.8, 50.0, 50.0),
    ("brachioradialis", 44.0, 13.0, 16.0, 2.60, 82.50, 30.8, 1.15, 0.8, 39.8, 60.2),
    ("coracobrachialis", 22.6, 8.0, 10.0, 2.10, 67.74, 18.5, 1.09, 0.8, 50.0, 50.0),
    ("deltoid_acromial", 236.2, 3.0, 16.5, 430.80, 430.81, 20.0, 1.04, 0.8, 53.3, 46.7),
    ("deltoid_clavicular", 93.8, 3.0, 10.0, 281.40, 281.40, 15.0, 1.21, 0.8, 61.0, 39.0),
    ("deltoid_spinal", 80.0, 3.0, 19.5, 123.00, 123.08, 24.0, 1.08, 0.8, 50.0, 50.0),
    ("extensor_carpi_radialis_brevis", 16.7, 25.0, 5.3, 3.00, 94.80, 30.0, 1.15, 0.8, 50.0, 50.0),
    ("extensor_carpi_radialis_longus", 19.4, 22.5, 7.8, 2.30, 74.61, 31.0, 1.21, 0.8, 50.0, 50.0),
    ("flexor_carpi_radialis", 12.4, 22.4, 5.8, 64.10, 64.14, 28.0, 1.13, 0.8, 50.0, 50.0),
    ("flexor_carpi_ulnaris", 16.4, 23.0, 4.8, 102.50, 102.50, 28.0, 1.25, 0.8, 50.0, 50.0),
    ("serratus_anterior", 163.6, 3.0, 17.3, 284.20, 284.17, 23.0, 1.17, 0.8, 50.0, 50.0),
    ("latissimus_dorsi_lumbar", 120.0, 5.0, 31.3, 115.00, 115.02, 41.6, 1.18, 0.8, 50.0, 50.0),
    ("latissimus_dorsi_sacral", 120.0, 12.0, 34.0, 105.90, 105.88, 51.9, 1.19, 0.8, 50.0, 50.0),
    ("latissimus_dorsi_thoracic", 120.0, 2.0, 28.0, 128.60, 128.57, 33.0, 1.11, 0.8, 50.0, 50.0),
    ("teres_major", 75.4, 4.0, 12.2, 185.50, 185.54, 18.0, 1.16, 0.8, 44.6, 55.4),
    ("infraspinatus", 91.2, 4.0, 15.0, 182.50, 182.48, 21.0, 1.15, 0.8, 50.0, 50.0),
    ("levator_scapulae", 18.8, 4.0, 7.0, 80.60, 80.64, 12.0, 1.17, 0.8, 50.0, 50.0),
    ("palmaris_longus", 5.5, 21.0, 5.7, 28.90, 28.95, 27.0, 1.21, 0.8, 50.0, 50.0),
    ("pectoralis_major_abdominal", 83.4, 4.0, 20.3, 123.10, 123.07, 28.5, 1.21, 0.8, 50.0, 50.0),
    ("pectoralis_major_clavicular", 100.0, 2.0, 18.0, 5.20, 166.77, 22.0, 1.12, 0.8, 42.3, 57.7),
    ("pectoralis_major_sternal", 102.5, 3.0, 21.3, 144.30, 144.34, 28.0, 1.18, 0.8, 43.1, 56.9),
    ("pectoralis_minor", 55.6, 6.0, 13.5, 123.60, 123.56, 21.0, 1.13, 0.8, 50.0, 50.0),
    ("teres_minor", 26.3, 3.0, 10.4, 75.80, 75.79, 15.0, 1.17, 0.8, 50.0, 50.0),
    ("pronator_quadratus", 14.0, 1.5, 4.0, 105.00, 105.00, 6.0, 1.14, 0.8, 50.0, 50.0),
    ("pronator_teres", 29.8, 6.0, 7.0, 127.71, 127.71, 14.0, 1.18, 0.8, 50.0, 50.0),
    ("rhomboid_major", 43.8, 4.0, 11.4, 115.07, 115.07, 17.0, 1.15, 0.8, 50.0, 50.0),
    ("rhomboid_minor", 29.8, 4.0, 7.9, 113.63, 113.63, 13.0, 1.17, 0.8, 50.0, 50.0),
    ("supraspinatus", 42.0, 2.5, 8.6, 146.11, 146.11, 12.0, 1.11, 0.8, 50.0, 50.0),
    ("subscapularis", 129.7, 4.0, 12.2, 319.32, 319.32, 18.0, 1.16, 0.8, 50.0, 50.0),
    ("subclavius", 18.0, 2.0, 7.6, 70.87, 70.87, 11.5, 1.26, 0.8, 50.0, 50.0),
    ("trapezius_upper", 85.1, 6.0, 12.5, 204.29, 204.29, 19.0, 1.06, 0.8, 50.0, 50.0),
    ("trapezius_lower", 211.9, 3.0, 20.7, 307.87, 307.87, 24.0, 1.02, 0.8, 50.0, 50.0),
    ("trapezius_middle", 95.5, 8.0, 12.7, 225.69, 225.69, 21.0, 1.05, 0.8, 50.0, 50.0),
    ("triceps_lateral_head", 50.1, 18.0, 8.4, 179.04, 179.04, 27.1, 1.18, 0.8, 32.5, 67.5),
    ("triceps_long_head", 70.6, 24.5, 10.2, 207.65, 207.65, 36.3, 1.26, 0.8, 65.5, 34.5),
    ("triceps_medial_head", 41.0, 9.5, 6.3, 195.33, 195.33, 17.0, 1.26, 0.8, 32.5, 67.5),
]

# DAS4 body -> this model's body (ulna and radius form one forearm; carpals, metacarpals and
# fingers form one hand, taken at DAS4's default: wrist neutral, fingers extended).
BODY_MAP = {
    "thorax": "thorax", "clavicle_r": "clavicle", "scapula_r": "scapula", "humerus_r": "humerus",
    "ulna_r": "forearm", "radius_r": "forearm",
}
HAND_BODIES = ["proximal_row", "palm", "firstmc1", "firstmc", "proximal_thumb", "distal_thumb",
               "2proxph", "2midph", "2distph", "3proxph", "3midph", "3distph", "4proxph", "4midph",
               "4distph", "5proxph", "5midph", "5distph"]
for _b in HAND_BODIES:
    BODY_MAP[_b] = "hand"


# q = 0 is DAS4's default pose except the forearm, which is taken at PS_y = PS_REF (about 80 deg
# of pronation from full supination, near mid-prone). The forearm is one body here (Piovesan & Bortoletto 2020:
# prono-supination is the elbow's Rx), so ulna attachments turn with the radius when elbow_rx
# moves; referencing the forearm at the reach's mid-prone posture keeps both the ulna and the
# radius attachments anatomical around the poses the trial visits.
PS_REF = 1.4
REFERENCE_POSE = {"PS_y": PS_REF}


class Frames:
    """This model's body frames at q = 0 (= DAS4 default pose), in this model's thorax axes."""

    def __init__(self, das):
        X = das.pose(REFERENCE_POSE)
        self.das, self.X = das, X
        g = lambda b: cvt(X[b][1])  # noqa: E731  body origin, our axes
        self.origin = {"thorax": [0.0, 0.0, 0.0], "clavicle": g("clavicle_r"), "scapula": g("scapula_r"),
                       "humerus": g("humerus_r"), "forearm": g("ulna_r"), "hand": g("proximal_row")}
        o = self.origin
        E = {"thorax": eye()}
        # SC and AC frames: z along the clavicle (SC centre -> AC centre, lateral), x anterior, y up.
        z = unit(vsub(o["scapula"], o["clavicle"]))
        x = unit(vsub([1.0, 0.0, 0.0], vscale(z, z[0])))
        E["clavicle"] = from_columns(x, cross(z, x), z)
        E["scapula"] = E["clavicle"]
        # GH frame: z up the humeral axis (elbow centre -> GH centre), y lateral, x posterior, so that
        # +x rotation abducts, +y flexes and +z rotates internally (right arm).
        z = unit(vsub(o["humerus"], o["forearm"]))
        lat = [0.0, -1.0, 0.0]
        y = unit(vsub(lat, vscale(z, dot(lat, z))))
        E["humerus"] = from_columns(cross(y, z), y, z)
        # Elbow frame: z = DAS4 flexion axis (joint hu, humerus axes), x = DAS4 prono-supination axis
        # (joint ur, ulna axes; points proximally, +x rotation pronates) made orthogonal to z.
        hu = [j for j in das.joints if j["name"] == "hu"][0]
        ur = [j for j in das.joints if j["name"] == "ur"][0]
        zf = unit(cvt(mvec(mmul(X["humerus_r"][0], hu["pf"]["R"]), hu["axes"][0]["axis"])))
        xp = cvt(mvec(mmul(X["ulna_r"][0], ur["pf"]["R"]), ur["axes"][0]["axis"]))
        xp = unit(vsub(xp, vscale(zf, dot(xp, zf))))
        E["forearm"] = from_columns(xp, cross(zf, xp), zf)
        self.flexion_axis_das4 = zf
        # Wrist frame: y = DAS4 radiocarpal flexion axis (+y rotation flexes); x = forearm axis
        # (elbow x, proximal) made orthogonal; z = x × y is the volar direction and the
        # deviation axis.
        rc = [j for j in das.joints if j["name"] == "radiocarpal"][0]
        yf = unit(cvt(mvec(mmul(X["radius_r"][0], rc["pf"]["R"]), rc["axes"][2]["axis"])))
        # DAS4's +flexion (its spline has slope +0.5) is a positive rotation about this axis;
        # check that it moves the third metacarpal head the way +y rotation does.
        pose_f = dict(REFERENCE_POSE)
        pose_f["flexion"] = 0.2
        Xf = das.pose(pose_f)
        das.pose(REFERENCE_POSE)
        moved = vsub(cvt(Xf["3proxph"][1]), cvt(X["3proxph"][1]))
        expect = cross(yf, vsub(cvt(X["3proxph"][1]), cvt(X["proximal_row"][1])))
        assert dot(moved, expect) > 0, "wrist flexion axis sign"
        xw = unit(vsub(xp, vscale(yf, dot(xp, yf))))
        E["hand"] = from_columns(xw, yf, cross(xw, yf))
        self.E = E

    def to_body(self, body, p_thorax):
        """A point in thorax axes at q = 0 -> body axes."""
        return mvec(mT(self.E[body]), vsub(p_thorax, self.origin[body]))

    def das_point(self, das_body, loc):
        """A DAS4 point (body, location) -> (our body, location in our body axes)."""
        ours = BODY_MAP[das_body]
        return ours, self.to_body(ours, cvt(self.das.point_ground(self.X, das_body, loc)))

    def das_vector_ground(self, das_body, loc):
        return cvt(self.das.point_ground(self.X, das_body, loc))


# ----------------------------------------------------------------------------- this model's joints

# Ranges. Revolute: DAS4's range of the nearest corresponding coordinate, shifted by DAS4's default
# (q = 0 is DAS4's default pose), sign-matched to this model's axis (das4_coordinates.csv). DAS4's
# girdle angles are thorax-axis rotations (x lateral, y up, z posterior), ours are about the
# clavicle frame (x anterior, y up, z along the clavicle), so the correspondence is approximate.
# Where DAS4's default sits on its bound, or axes only loosely correspond (girdle), the range is
# widened by 0.1 rad so inverse kinematics is not pinned at a bound. Prismatic: +-5 mm, see README.
def ranges(das):
    r, dft = das.coord_range, das.coord_default

    def off(name, widen=0.0):
        return [r[name][0] - dft[name] - widen, r[name][1] - dft[name] + widen]

    return {
        "wrist_ry": r["flexion"],               # DAS4 flexion, +-70 deg; + = flexion in both
        "wrist_rz": r["deviation"],             # DAS4 deviation, -10..25 deg; + = ulnar in both
        "elbow_rx": [r["PS_y"][0] - PS_REF, r["PS_y"][1] - PS_REF],  # DAS4 PS_y 0..172 deg less PS_REF; + = pronation
        "elbow_rz": r["EL_x"],                  # DAS4 EL_x 0..140 deg; + = flexion
        "sc_ry": off("SC_y", 0.1),              # DAS4 SC_y: rotation about the vertical axis
        # DAS4 SC_z (about DAS4's posterior z, + = elevation) is -sc_rx; DAS4's default is its lower bound.
        "sc_rx": [-(r["SC_z"][1] - dft["SC_z"]) - 0.1, 0.1],
        "gh_rx": off("GH_z", 0.1),              # DAS4 GH_z elevation
        "gh_ry": off("GH_z", 0.1),              # DAS4 GH_z elevation (flexion is elevation in the sagittal plane)
        "gh_rz": [-1.5184, 1.5359],             # DAS4 GH_yy absolute range, -87..88 deg
        # DAS4 AC_z turns about DAS4's z (posterior), so it is -ac_rx (about the anterior axis).
        "ac_rx": [-(r["AC_z"][1] - dft["AC_z"]) - 0.1, -(r["AC_z"][0] - dft["AC_z"]) + 0.1],
        "ac_ry": off("AC_y", 0.1),              # DAS4 AC_y, about the vertical axis
        "ac_rz": off("AC_x", 0.1),              # DAS4 AC_x, about DAS4's x (lateral) ~ the clavicle axis
        "wrist_pz": [-0.005, 0.005],
        "elbow_px": [-0.005, 0.005],
        "ac_pz": [-0.005, 0.005],
    }


# Defaults: the start of the reach of Piovesan & Bortoletto 2020 (Fig. 3B): upper arm hanging beside the trunk, elbow
# flexed 97 deg, forearm 80 deg pronated from full supination (elbow_rx = 0, see PS_REF), wrist
# neutral, the index fingertip 28 cm in front of the sternal notch, 17 cm to the right of it and
# 28 cm below it (above a table). Girdle at DAS4's default. Chosen so that W is square and well conditioned along the trial
# (tests/default_model_kinematics.rs reports cond(W)).
DEFAULTS = {
    "wrist_ry": 0.0, "wrist_rz": 0.0, "elbow_rx": 0.0, "elbow_rz": 1.70,
    "sc_ry": 0.0, "sc_rx": 0.0, "gh_rx": -0.30, "gh_ry": -0.43, "gh_rz": -0.30,
    "ac_rx": 0.0, "ac_ry": 0.0, "ac_rz": 0.0, "wrist_pz": 0.0, "elbow_px": 0.0, "ac_pz": 0.0,
}

JOINTS = [  # (joint, parent, child, [(type, axis, coordinate)]) in the order the transforms apply
    ("sc", "thorax", "clavicle", [("rotation", [0, 1, 0], "sc_ry"), ("rotation", [1, 0, 0], "sc_rx")]),
    ("ac", "clavicle", "scapula", [("rotation", [1, 0, 0], "ac_rx"), ("rotation", [0, 1, 0], "ac_ry"),
                                   ("rotation", [0, 0, 1], "ac_rz"), ("translation", [0, 0, 1], "ac_pz")]),
    ("gh", "scapula", "humerus", [("rotation", [1, 0, 0], "gh_rx"), ("rotation", [0, 1, 0], "gh_ry"),
                                  ("rotation", [0, 0, 1], "gh_rz")]),
    # Table 1 names the slides Px elbow and Pz wrist and calls both "axial": they slide along the
    # forearm's long axis, which is x of both the elbow and the wrist frame (the wrist's z must be
    # its dorso-volar deviation axis, Table 1 "Rz wrist = ad/abduction").
    # The elbow slide runs along the forearm axis at ELBOW_SLIDE_FLEXION of flexion. CustomJoint
    # translations are along fixed axes of the humerus-side joint frame (they do not turn with the
    # flexion), and along the forearm axis at full extension (x) the slide would move the wrist
    # marker exactly as flexion does at 90 deg, making W singular there (seen along the trial:
    # cond(W) 1e5 at 90 deg). Along the 60-deg axis the two never align within 0..140 deg
    # (they would at -30 and 150 deg), and the slide stays within 40 deg of the forearm's axis
    # over the reach (97..27 deg).
    ("elbow", "humerus", "forearm", [("rotation", [0, 0, 1], "elbow_rz"), ("rotation", [1, 0, 0], "elbow_rx"),
                                     ("translation", "ELBOW_SLIDE", "elbow_px")]),
    ("wrist", "forearm", "hand", [("rotation", [0, 1, 0], "wrist_ry"), ("rotation", [0, 0, 1], "wrist_rz"),
                                  ("translation", [1, 0, 0], "wrist_pz")]),
]


ELBOW_SLIDE_FLEXION = math.radians(60.0)
ELBOW_SLIDE_AXIS = [round(math.cos(ELBOW_SLIDE_FLEXION), 12), round(math.sin(ELBOW_SLIDE_FLEXION), 12), 0.0]


class MyFk:
    """Forward kinematics of the generated model (CustomJoint semantics as src/model/format.rs)."""

    def __init__(self, model):
        self.model = model
        self.cidx = {c["name"]: i for i, c in enumerate(model["coordinates"])}

    def bodies(self, q):
        X = {"thorax": (eye(), [0.0, 0.0, 0.0])}
        for j in self.model["joints"]:
            Rp, op = X[j["parent"]]
            Rf = mmul(Rp, rot_xyz(*j["parent_frame"]["rotation_xyz_rad"]))
            of = vadd(op, mvec(Rp, j["parent_frame"]["translation_m"]))
            R = eye()
            t = [0.0, 0.0, 0.0]
            for tr in j["transforms"]:
                v = q[self.cidx[tr["coordinate"]]]
                if tr["type"] == "rotation":
                    R = mmul(R, axis_angle(tr["axis"], v))
                else:
                    t = vadd(t, vscale(tr["axis"], v))
            X[j["child"]] = (mmul(Rf, R), vadd(of, mvec(Rf, t)))
        return X

    def point(self, X, body, loc):
        R, o = X[body]
        return vadd(o, mvec(R, loc))

    def length(self, q, muscle, X=None):
        X = X or self.bodies(q)
        pts = [self.point(X, p["body"], p["location_m"]) for p in muscle["path"]]
        return sum(norm(vsub(pts[i + 1], pts[i])) for i in range(len(pts) - 1))

    def moment_arm(self, q, muscle, coord, h=1e-5):
        i = self.cidx[coord]
        qp, qm = list(q), list(q)
        qp[i] += h
        qm[i] -= h
        return -(self.length(qp, muscle) - self.length(qm, muscle)) / (2 * h)

    def y(self, q):
        X = self.bodies(q)
        mk = {m["name"]: self.point(X, m["body"], m["location_m"]) for m in self.model["markers"]}
        X0 = self.bodies([c["default"] for c in self.model["coordinates"]])
        out = []
        for mc in self.model["marker_coordinates"]:
            if "position" in mc:
                out.append(mk[mc["position"]["marker"]]["xyz".index(mc["position"]["axis"])])
            else:
                b = mc["orientation"]["body"]
                Rr = mmul(X[b][0], mT(X0[b][0]))
                a = math.atan2(-Rr[1][2], Rr[2][2])
                bb = math.asin(max(-1.0, min(1.0, Rr[0][2])))
                out.append(a if mc["orientation"]["axis"] == "x" else bb)
        return out


# ----------------------------------------------------------------------------- muscles

# Table A muscle -> the DAS4 element whose path is used (the middle element of the group that
# das4_muscle_map.csv lists, unless a reason is given).
ELEMENT = {
    "anconeus": "anconeus_3", "biceps_short_head": "bic_b_1", "biceps_long_head": "bic_l",
    "brachialis": "brachialis_6", "brachioradialis": "brachiorad_2", "coracobrachialis": "coracobr_2",
    "deltoid_acromial": "delt_scap_9", "deltoid_clavicular": "delt_clav_3", "deltoid_spinal": "delt_scap_3",
    "extensor_carpi_radialis_brevis": "ECRB", "extensor_carpi_radialis_longus": "ECRL",
    "flexor_carpi_radialis": "FCR", "flexor_carpi_ulnaris": "FCU",
    "serratus_anterior": "serr_ant_7",
    "latissimus_dorsi_lumbar": "lat_dorsi_4", "latissimus_dorsi_sacral": "lat_dorsi_6",
    "latissimus_dorsi_thoracic": "lat_dorsi_2", "teres_major": "ter_maj_3", "infraspinatus": "infra_4",
    "levator_scapulae": "lev_scap_2", "palmaris_longus": "PL",
    "pectoralis_major_abdominal": "pect_maj_t_2", "pectoralis_major_clavicular": "pect_maj_c_2",
    "pectoralis_major_sternal": "pect_maj_t_5", "pectoralis_minor": "pect_min_3", "teres_minor": "ter_min_2",
    # DAS4 holds the pronators twice (DAS3 elements and hand-model PQ/PT): the DAS3 set is used.
    "pronator_quadratus": "pron_quad_2", "pronator_teres": "pron_teres_1",
    "rhomboid_major": "rhomboid_4", "rhomboid_minor": "rhomboid_1", "supraspinatus": "supra_3",
    "subscapularis": "subscap_6", "trapezius_upper": "trap_clav_2",
    # The lowest element, not the middle one: Table C's x_path (24.0 cm, the longest path at the
    # most extreme posture in Virtual Muscle's construction, Cheng, Brown & Loeb 2000) is met by
    # trap_scap11 (fitted length_scale 0.956), while the middle trap_scap_9 (s = 0.659) left the
    # muscle at 0.54-0.55 of its optimal fibre length over the whole reaching trial, with almost
    # no force (README, "Muscle lengths vs Table C").
    "trapezius_lower": "trap_scap11",
    "trapezius_middle": "trap_scap_4", "triceps_lateral_head": "tric_lat_3",
    "triceps_long_head": "tric_long_3", "triceps_medial_head": "tric_med_3",
}

# DAS4 wrap surfaces that a straight path would cut; replaced by one via point where the path at
# the default pose passes inside (surface point above the deepest point of the segment, +2 mm).
# Humeral head spheres ("deltoid" r 27.2 mm, "inf_sup_sub" r 23.1 mm) and the thorax ellipsoid
# ("serr_ant"), centres and radii from das4_v4.osim.
SURFACES = {"deltoid", "inf_sup_sub", "serr_ant"}

# Muscles crossing the elbow from the ulna. The forearm is one body (Piovesan & Bortoletto 2020), so ulna points turn
# with prono-supination about the forearm axis (x of the elbow frame, through the elbow centre);
# only points on that axis stay put. The via points below sit on that axis (forearm side) or on
# the humerus, so these muscles' elbow geometry does not depend on elbow_rx.
# Triceps heads and anconeus wrap DAS4's cylinder "elbow" (ulna, on the flexion axis, radius
# 19 mm). Emulation: a humerus via point and a forearm via point, both at EXTENSOR_R from the
# flexion axis, the forearm one on the forearm axis (proximal, at the olecranon), the humerus one
# 10 deg anterior of it (inside the trochlea: an emulation point, not an attachment; EXTENSOR_R
# gives R and that angle); the chord between them gives r = R cos((10 deg + theta)/2), R at
# extension and 0.26 R at 140 deg.
# The triceps heads also wrap ELBOW_SPHERE (radius ELBOW_SPHERE_R, at the elbow centre), which
# holds r at that radius once the chord falls to it (from about 80 deg of flexion on), as the
# tendon on the trochlea does. Both numbers from Sugisaki et al. 2010 (J Biomech 43:2844, MRI of
# 18 subjects: 2.39 cm at 30 deg, 1.74 cm at 110 deg): R = 2.39 / cos(20 deg) = 2.54 cm, the
# sphere's radius 1.74 cm. Peak 2.53 cm, 1.10 x the Murray et al. 2002 peak (2.3 cm, Piovesan,
# Pierobon & Mussa-Ivaldi 2012 Table 2). Anconeus: ANCONEUS_SPHERE (radius ANCONEUS_SPHERE_R, at
# the elbow centre) between its two via points. Pigeon, Yahia & Feldman 1996 (J Biomech 29:1365,
# fifth-order polynomial) give -0.77, -0.82, -0.97 and -1.03 cm at 30, 60, 90 and 120 deg, an arm
# that rises slowly with flexion. DAS4's straight anconeus elements and the chord alone fall with
# flexion (-0.64 cm at 90 deg, -0.42 at 120, with R = 1.0 cm and 10 deg), and no single chord
# between a humerus and a forearm point keeps the four values within +-25 % (its arm,
# R_h R_f sin(angle) / length, falls to 0.71 of its peak 45 deg either side of it): the muscle
# runs over the posterior lateral condyle and the humeroradial joint capsule to the olecranon,
# which the sphere stands for. Its radius is the mean of Pigeon et al.'s four values, 0.90 cm.
# The via points lie at R = 1.08 cm, the humerus one 30 deg ahead (given with R below), so that
# the chord (1.08 cos((30 deg + theta)/2)) meets the sphere from 37 deg of flexion on and gives
# -0.94 cm at 30 deg. With the points at 0.96 cm and 10 deg ahead (0.6 mm outside the sphere),
# central differences of the length missed B about elbow_px by 1.3e-6 at a test pose, where
# tests/model_derivatives.rs asks 1e-8; 50 deg ahead, the chord turned past 180 deg from 130 deg
# of flexion on and the path went round the sphere's front (a flexor).
EXTENSOR_R = {"triceps_lateral_head": (0.0254, 10.0), "triceps_long_head": (0.0254, 10.0),
              "triceps_medial_head": (0.0254, 10.0), "anconeus": (0.0108, 30.0)}
# Brachialis (DAS4 "elbow_circ" wrap): a humerus via point on the anterior distal humerus,
# 4 cm from the elbow centre and 30 deg anterior of the humeral axis, then a forearm via point on
# the forearm axis at the level of the coronoid insertion. Peak r = the insertion's distance
# along the axis (2.7 cm) at about 100 deg of flexion.
BRACHIALIS_VIA_R = 0.04
BRACHIALIS_VIA_ANGLE = math.radians(30.0)
# Biceps and brachioradialis: straight from the humerus to the radius, their lines pass within a
# few mm of the flexion axis near full extension and cross it at the ends of the prono-supination
# range (DAS4's brachioradialis itself has -9.8 mm at extension). One humerus via point in front
# of the distal humerus, (distance from the elbow centre, angle anterior of the humeral axis),
# keeps them anterior over the whole range. The distance sets the peak moment arm (reached near
# 90 deg): biceps 5.5 cm, beyond the radial tuberosity's 5.3 cm from the axis, so the peak is the
# tuberosity's distance, as in DAS4 (5.3 cm at 90 deg; Murray et al. 2002: 4.7 cm; iterated),
# brachioradialis 7 cm (its belly on the antero-lateral humerus, level with its origin on the
# lateral supracondylar ridge, about 7 cm above the epicondyle). With this single via point the
# brachioradialis misses Pigeon, Yahia & Feldman 1996 at 30, 60 and 120 deg (see ELBOW_VIAS).
FLEXOR_VIA = {"biceps_long_head": (0.055, math.radians(20.0)), "biceps_short_head": (0.055, math.radians(20.0)),
              "brachioradialis": (0.07, math.radians(20.0))}

# Via points of the muscles whose DAS4 paths missed the elbow-flexion moment arms of Pigeon, Yahia
# & Feldman 1996 (J Biomech 29:1365, fifth-order polynomials, +-25 %; tests/data/
# moment_arms_published.csv): extensor carpi radialis longus and pronator teres. Inserted after
# the origin, each as (body, x, y, z) in the elbow frame at q = 0 (x proximal along the forearm
# axis, y posterior, z the flexion axis, lateral), a humerus point given as (distance from the
# elbow centre, angle anterior of the proximal axis) in the plane z = the origin's z. Only the
# segment between the last humerus point and the first forearm point sets the elbow moment arm,
# r = R_h R_f sin(angle) / length.
# - Extensor carpi radialis longus: DAS4's path from the lateral supracondylar ridge rose faster
#   with flexion than the polynomial (0.77 / 2.01 / 2.90 cm at 30 / 60 / 90 deg against
#   1.20 / 1.56 / 2.21). The muscle leaves the ridge 0.65 cm in front of and 0.4 cm below DAS4's
#   origin point (the humerus point, 2.5 cm above the elbow centre, 15 deg posterior of the
#   proximal axis, in the origin's plane). DAS4's forearm points are kept: a forearm point near
#   the elbow (3-4 cm distal, on or 1.5 cm off the forearm axis) met the polynomial too, but took
#   the muscle's prono-supination arm away and the forearm's prono-supination torque went to the
#   wrist muscles (wrist R up to 19-27 N.m/rad over the default reach, against 9.5).
# - Pronator teres: its humeral head arises from the medial supracondylar ridge and the anterior
#   face of the medial epicondyle (Gray's Anatomy, 41st ed., 2016); DAS4's origin lies 1 cm
#   posterior of the flexion axis, which put the arm at 0.20 cm at 30 deg and made it rise
#   through 120 deg (1.63 cm), where the polynomial peaks near 90 deg and falls (0.73, 1.06,
#   1.25, 1.02 cm). The humerus point, 1.25 cm above the elbow centre on the anterior face of the
#   epicondyle in the origin's plane, 1 cm anterior of DAS4's origin, makes the arm peak at 90 deg.
# - Brachioradialis (FLEXOR_VIA, not here): Pigeon et al.'s arm rises through 120 deg (2.47,
#   3.82, 5.44, 6.84 cm at 30, 60, 90, 120 deg), the former path's peaks near 75 deg. A humerus
#   point 6.5-7.5 cm above the elbow centre and a forearm point 8-20 cm distal, on or up to 1 cm
#   anterior of the forearm axis, met all four values and Murray, Buchanan & Delp 2002's 7.7 cm
#   peak (J Biomech 35:19), but with every one tried, R_e (R with gravity's stiffness, estimator::hand) was
#   indefinite on 1645-2368 of the 3000 frames of the default reach, where the former path leaves
#   it positive definite on all (its lowest eigenvalue is 0.06-0.35 N.m/rad), and the elbow's R
#   at the end of the reach fell from 6.5 to between -0.8 and 1.6 N.m/rad (docs/model.md).
def _humerus_point(dist, angle_deg, z):
    a = math.radians(angle_deg)
    return ("humerus", dist * math.cos(a), -dist * math.sin(a), z)


ELBOW_VIAS = {
    "extensor_carpi_radialis_longus": [_humerus_point(0.025, -15.0, "origin")],
    "pronator_teres": [_humerus_point(0.0125, 0.0, "origin")],
}

# Subclavius (no DAS4 element). Gray's Anatomy (41st ed., 2016, pectoral girdle): arises from the
# junction of the first rib and its costal cartilage, inserts into the subclavian groove on the
# inferior surface of the middle third of the clavicle. Origin: 3.5 cm lateral of and 3.5 cm
# below the incisura jugularis (first costochondral junction, on the DAS4 thorax), insertion at
# 50 % of the SC-AC distance along the clavicle (mid-groove), 8 mm below its axis.
SUBCLAVIUS_ORIGIN_THORAX = [0.0, -0.035, -0.035]
SUBCLAVIUS_INSERTION_FRACTION = 0.5


def wrap_surfaces(das, frames):
    """The SURFACES as (our body, centre, axes matrix, radii) in our body axes."""
    root = ET.parse(das.path).getroot()
    out = {}
    for b in root.iter("Body"):
        ws = b.find("WrapObjectSet")
        if ws is None or ws.find("objects") is None:
            continue
        for w in ws.find("objects"):
            if w.get("name") not in SURFACES:
                continue
            body = BODY_MAP[b.get("name")]
            tr = floats(w.find("translation").text)
            Rw = mmul(frames.X[b.get("name")][0], rot_xyz(*floats(w.find("xyz_body_rotation").text)))
            Rb = mmul(mT(frames.E[body]), mmul(P, Rw))  # wrap axes in our body axes
            centre = frames.das_point(b.get("name"), tr)[1]
            if w.tag == "WrapSphere":
                radii = [float(w.find("radius").text)] * 3
            else:
                radii = floats(w.find("dimensions").text)
            out[w.get("name")] = (body, centre, Rb, radii)
    return out


def lift_through_surfaces(fk, q, muscle, surfaces, wrap_names):
    """Insert one via point wherever a segment passes inside a wrap surface at pose q."""
    for name in wrap_names:
        if name not in surfaces:
            continue
        body, c, Rb, radii = surfaces[name]
        X = fk.bodies(q)
        Rbody, obody = X[body]
        path = muscle["path"]
        for i in range(len(path) - 1):
            a = fk.point(X, path[i]["body"], path[i]["location_m"])
            b = fk.point(X, path[i + 1]["body"], path[i + 1]["location_m"])
            if path[i]["body"] == body and path[i + 1]["body"] == body:
                continue

            def local(p):  # point in the surface's scaled frame (unit sphere)
                v = mvec(mT(Rb), mvec(mT(Rbody), vsub(p, obody)))
                v = vsub(v, mvec(mT(Rb), c))
                return [v[0] / radii[0], v[1] / radii[1], v[2] / radii[2]]
            la, lb = local(a), local(b)
            d = vsub(lb, la)
            t = max(0.0, min(1.0, -dot(la, d) / dot(d, d)))
            m = vadd(la, vscale(d, t))
            if norm(m) >= 1.0 or t in (0.0, 1.0):
                continue
            u = unit(m)
            # back to our body axes, on the surface plus 2 mm
            s = [u[0] * radii[0], u[1] * radii[1], u[2] * radii[2]]
            s_body = vadd(c, mvec(Rb, s))
            n = unit(vsub(s_body, c))
            s_body = vadd(s_body, vscale(n, 0.002))
            path.insert(i + 1, {"body": body, "location_m": s_body})
            muscle.setdefault("_notes", []).append(
                "via point on %s added where the path cut DAS4 wrap surface '%s'" % (body, name))
            break


def table_c_params(row):
    _, mass, x0t, x0, pcsa, phi0, xpath, xmax, ur, sf, ff = row
    return {
        "mass_kg": mass / 1000.0, "tendon_length_m": x0t / 100.0, "optimal_fascicle_length_m": x0 / 100.0,
        "pcsa_m2": pcsa / 1.0e4, "phi0_n": phi0, "x_path_m": xpath / 100.0, "x_max_rel": xmax,
        "u_r": ur, "slow_fraction": sf / 100.0, "fast_fraction": ff / 100.0, "pennation_rad": 0.0,
    }


# ----------------------------------------------------------------------------- inertia

# de Leva (1996) Table 4, adult males (mean mass 73.0 kg, stature 1741 mm): segment mass as a
# fraction of body mass, CoM position as a fraction of the segment length from the proximal
# endpoint, radii of gyration (sagittal, transverse, longitudinal) as fractions of the length.
# Segment endpoints: upper arm SJC-EJC, forearm EJC-WJC, hand WJC-MET3 (third metacarpale).
DE_LEVA_MALE = {"mass_kg": 73.0, "height_m": 1.741}
DE_LEVA = {
    "humerus": (0.0271, 0.5772, (0.285, 0.269, 0.158)),
    "forearm": (0.0162, 0.4574, (0.276, 0.265, 0.121)),
    "hand": (0.0061, 0.7900, (0.628, 0.513, 0.401)),
}


def segment_inertia(frames, body, distal_thorax, anterior_thorax):
    """Mass, CoM and inertia tensor (body axes) of a de Leva segment from the joint centre of
    `body` to the point distal_thorax; principal axes: longitudinal (along the segment),
    sagittal (antero-posterior: anterior_thorax made orthogonal) and transverse."""
    frac, com_frac, (r_sag, r_tr, r_long) = DE_LEVA[body]
    m = frac * DE_LEVA_MALE["mass_kg"]
    prox = frames.origin[body]
    seg = vsub(distal_thorax, prox)
    L = norm(seg)
    e_long = unit(seg)
    e_sag = unit(vsub(anterior_thorax, vscale(e_long, dot(anterior_thorax, e_long))))
    e_tr = cross(e_long, e_sag)
    I = [[0.0] * 3 for _ in range(3)]
    for e, r in ((e_long, r_long), (e_sag, r_sag), (e_tr, r_tr)):
        eb = mvec(mT(frames.E[body]), e)
        k = m * (r * L) ** 2
        for i in range(3):
            for j in range(3):
                I[i][j] += k * eb[i] * eb[j]
    com = frames.to_body(body, vadd(prox, vscale(seg, com_frac)))
    return m, com, I, L


def das4_inertia(frames, das_body, body):
    """DAS4's mass, CoM and inertia (used for clavicle and scapula, not in de Leva)."""
    b = frames.das.bodies[das_body]
    com = frames.das_point(das_body, b["com"])[1]
    ixx, iyy, izz, ixy, ixz, iyz = b["inertia"]
    Id = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
    R = mmul(mT(frames.E[body]), mmul(P, frames.X[das_body][0]))  # DAS4 body axes -> ours
    I = mmul(mmul(R, Id), mT(R))
    return b["mass"], com, I


def r6(v, nd=6):
    return [round(x, nd) for x in v]


def inertia6(I):
    return [round(I[0][0], 9), round(I[1][1], 9), round(I[2][2], 9),
            round(I[0][1], 9), round(I[0][2], 9), round(I[1][2], 9)]


# ----------------------------------------------------------------------------- assembly


NOTES = {}  # muscle -> via points added (printed by --check)


def build(das):
    F = Frames(das)
    X = F.X
    rng = ranges(das)
    model = {
        "name": "armstiff_default_arm",
        "description": ("Right arm, 15 DOF (Piovesan & Bortoletto 2020, Table 1) and 39 muscles (its Table A, parameters "
                        "Table C). Thorax frame: origin at the incisura jugularis, x anterior, y medial, z up. "
                        "Generated by tools/make_default_model.py from DAS4 (das4_v4.osim) geometry."),
        "sources": [
            "Piovesan D., Bortoletto R. (2020), A Geometrical Approach to Compute Upper Limb Joint Stiffness, "
            "Computer Modeling in Engineering & Sciences 123(1):23-47: Table 1 "
            "(coordinates, marker coordinates), Table A (muscles), Table C (muscle parameters, after "
            "Yamaguchi et al. 1990)",
            "DAS4 Dynamic Arm Simulator, das4_v4.osim, AbdnBiomechEng/arm-model, MIT licence "
            "(constructed by D. Blana from the Delft shoulder and elbow model and W. Murray's hand model; "
            "Blana, Hincapie, Chadwick, Kirsch 2008, J Biomech 41:1714): joint centres and axes, markers, "
            "muscle attachment and via points, clavicle and scapula mass and centre of mass",
            "de Leva P. (1996) Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters, "
            "J Biomech 29:1223-1230, Table 4 (males): humerus, forearm, hand inertia",
            "Gray's Anatomy, 41st ed. (2016): subclavius attachments",
        ],
        "ground": "thorax",
        "gravity_m_s2": [0.0, 0.0, -9.81],
        "subject": dict(DE_LEVA_MALE),
        "bodies": [], "joints": [], "coordinates": [], "markers": [], "marker_coordinates": [],
        "wrap_objects": [], "muscles": [],
    }
    # Bodies
    g = lambda b, loc=(0.0, 0.0, 0.0): F.das_vector_ground(b, list(loc))  # noqa: E731
    mcp3 = g("3proxph")
    for body, das_body in (("clavicle", "clavicle_r"), ("scapula", "scapula_r")):
        m, com, I = das4_inertia(F, das_body, body)
        if body == "clavicle":
            # DAS4's clavicle tensor has principal moments 1.26e-6, 2.26e-5, 3.31e-5 kg m2, which
            # violate the triangle inequality (no rigid body has them). Kept: DAS4's mass and CoM;
            # tensor: a uniform rod of the SC-AC length along the clavicle axis (z), radius 6 mm.
            L = norm(vsub(F.origin["scapula"], F.origin["clavicle"]))
            i_perp = m * L * L / 12.0
            i_ax = m * 0.006 ** 2 / 2.0
            I = [[i_perp, 0.0, 0.0], [0.0, i_perp, 0.0], [0.0, 0.0, i_ax]]
        model["bodies"].append({"name": body, "mass_kg": m, "com_m": r6(com), "inertia_kg_m2": inertia6(I)})
    for body, distal in (("humerus", F.origin["forearm"]), ("forearm", F.origin["hand"]), ("hand", mcp3)):
        m, com, I, _ = segment_inertia(F, body, distal, [1.0, 0.0, 0.0])
        model["bodies"].append({"name": body, "mass_kg": round(m, 6), "com_m": r6(com), "inertia_kg_m2": inertia6(I)})
    # Joints: the child body frame is the joint frame at q = 0 (child_frame = identity).
    for name, parent, child, transforms in JOINTS:
        Ep, Ec = F.E[parent], F.E[child]
        Rrel = mmul(mT(Ep), Ec)
        ang = xyz_from_rot(Rrel)
        assert max(abs(rot_xyz(*ang)[i][j] - Rrel[i][j]) for i in range(3) for j in range(3)) < 1e-12
        model["joints"].append({
            "name": name, "parent": parent, "child": child,
            "parent_frame": {"translation_m": r6(F.to_body(parent, F.origin[child]), 9),
                             "rotation_xyz_rad": r6(ang, 12)},
            "child_frame": {"translation_m": [0.0, 0.0, 0.0], "rotation_xyz_rad": [0.0, 0.0, 0.0]},
            "transforms": [{"type": t, "axis": ELBOW_SLIDE_AXIS if a == "ELBOW_SLIDE" else a, "coordinate": c}
                           for t, a, c in transforms],
        })
    for name, kind, desc in COORDINATES:
        lo, hi = rng[name]
        model["coordinates"].append({"name": name, "kind": kind, "min": round(lo, 6), "max": round(hi, 6),
                                     "default": DEFAULTS[name], "locked": False, "clamped": True,
                                     "description": desc})
    # Markers (Piovesan & Bortoletto 2020, Fig. 4 text): index fingertip, ulnar styloid, lateral epicondyle, acromion.
    dip = g("2distph")
    pip = g("2midph")
    tip = vadd(dip, vscale(unit(vsub(dip, pip)), 0.02))  # DIP + 20 mm: distal phalanx and pulp
    # The acromion cluster sits on the flat posterior part of the acromion: DAS4's acromial angle AA.
    # (Its distance from the AC joint, 4 cm, is what makes the scapula's rotation about the vertical,
    # which the two cluster angles of Piovesan & Bortoletto 2020, Table 1 do not measure, observable.)
    acromion = F.das_point("scapula_r", das.markers["AA"][1])[1]
    model["markers"] = [
        {"name": "fingertip", "body": "hand", "location_m": r6(F.to_body("hand", tip))},
        {"name": "wrist", "body": "forearm", "location_m": r6(F.das_point("ulna_r", das.markers["US"][1])[1])},
        {"name": "elbow", "body": "humerus", "location_m": r6(F.das_point("humerus_r", das.markers["EL"][1])[1])},
        {"name": "shoulder", "body": "scapula", "location_m": r6(acromion)},
        # Landmarks without a marker coordinate: with `elbow` and `wrist` they are the ISB
        # forearm frame's EL, EM, US, RS, from which recorded trials' wrist_rx is computed.
        {"name": "elbow_medial", "body": "humerus", "location_m": r6(F.das_point("humerus_r", das.markers["EM"][1])[1])},
        {"name": "wrist_radial", "body": "forearm", "location_m": r6(F.das_point("radius_r", das.markers["RS"][1])[1])},
    ]
    for mk in ("fingertip", "wrist", "elbow", "shoulder"):
        for ax in "xyz":
            model["marker_coordinates"].append({"name": "%s_%s" % (mk, ax), "position": {"marker": mk, "axis": ax}})
    for name, body, ax in (("wrist_rx", "forearm", "x"), ("shoulder_rx", "scapula", "x"), ("shoulder_ry", "scapula", "y")):
        model["marker_coordinates"].append({"name": name, "orientation": {
            "body": body, "axis": ax, "cluster_rotation_xyz_rad": [0.0, 0.0, 0.0]}})
    # Muscles
    fk = MyFk(model)
    q_def = [c["default"] for c in model["coordinates"]]
    surfaces = wrap_surfaces(das, F)
    surfaces[ELBOW_SPHERE] = ("humerus", F.to_body("humerus", F.origin["forearm"]), eye(), [ELBOW_SPHERE_R] * 3)
    surfaces[ANCONEUS_SPHERE] = ("humerus", F.to_body("humerus", F.origin["forearm"]), eye(), [ANCONEUS_SPHERE_R] * 3)
    tori = torus_centres(das, F)
    sc_len = norm(vsub(F.origin["scapula"], F.origin["clavicle"]))
    for row in TABLE_C:
        name = row[0]
        mus = {"name": name, "params": table_c_params(row), "path": []}
        if name == "subclavius":
            mus["_notes"] = ["authored from anatomy (no DAS4 element), see SUBCLAVIUS_*"]
            mus["path"] = [
                {"body": "thorax", "location_m": SUBCLAVIUS_ORIGIN_THORAX},
                {"body": "clavicle", "location_m": [0.0, -0.008, round(SUBCLAVIUS_INSERTION_FRACTION * sc_len, 6)]},
            ]
        else:
            el = ELEMENT[name]
            pts = das.muscles[el]
            for p in pts:
                if "moving" in p:  # DAS4 MovingPathPoint: its location at DAS4's default PS_y
                    cn, fx, fy, fz = p["moving"]
                    v = REFERENCE_POSE.get(cn, das.coord_default[cn])
                    loc = [fx(v), fy(v), fz(v)]
                else:
                    loc = p["loc"]
                if "cond" in p:
                    cn, (lo, hi) = p["cond"]
                    if not lo <= REFERENCE_POSE.get(cn, das.coord_default[cn]) <= hi:
                        continue
                b, l = F.das_point(p["body"], loc)
                mus["path"].append({"body": b, "location_m": l})
            if mus["path"][0]["body"] in ("forearm", "hand") and mus["path"][-1]["body"] in ("scapula", "humerus"):
                mus["path"].reverse()  # origin first (DAS4 lists tric_long from the insertion)
            if name in EXTENSOR_R:
                add_extensor_vias(F, mus, *EXTENSOR_R[name])
            if name == "brachialis":
                add_brachialis_vias(F, mus)
            if name in FLEXOR_VIA:
                add_flexor_via(F, mus, *FLEXOR_VIA[name])
            if name in ELBOW_VIAS:
                add_elbow_vias(F, mus, ELBOW_VIAS[name])
            add_retinaculum_vias(F, mus, das.wraps[el], tori)
            wrapped = [SPHERE_WRAPS[name]] if name in SPHERE_WRAPS else []
            if wrapped:
                mus["wraps"] = [{"wrap_object": wrapped[0], "method": "hybrid"}]
                mus.setdefault("_notes", []).append("wraps sphere '%s'" % wrapped[0])
            lift_through_surfaces(fk, q_def, mus, surfaces, [w for w in das.wraps[el] if w not in wrapped])
            if wrapped and wrapped[0] in (ELBOW_SPHERE, ANCONEUS_SPHERE):
                # Only between the two elbow via points: DAS4's ulna insertion of the long head
                # lies distal of the axis in this single-body forearm, so the segment from the
                # forearm via point to it passes the sphere too (on one body, it has no moment arm).
                k = len(mus["path"]) - 1
                mus["wraps"][0]["points"] = [k - 2, k - 1]
        for p in mus["path"]:
            p["location_m"] = r6(p["location_m"])
        NOTES[name] = mus.pop("_notes", [])
        model["muscles"].append(mus)
    for wname in sorted(set(SPHERE_WRAPS.values())):
        body, centre, Rb, radii = surfaces[wname]
        model["wrap_objects"].append({
            "name": wname, "body": body,
            "frame": {"translation_m": r6(centre), "rotation_xyz_rad": r6(xyz_from_rot(Rb), 12)},
            "shape": {"sphere": {"radius_m": radii[0]}}, "active": True})
    model["contacts"] = scapulothoracic_contacts(das, F, surfaces, model)
    model["ligaments"] = girdle_ligaments(model, F)
    add_limit_forces(model)
    return model, F


# Muscles that wrap a sphere instead of a via point placed at the default pose (which let the
# paths cut through the humeral head away from it: the middle deltoid's abduction arm fell to
# -0.16 cm at 80 deg of abduction, the supraspinatus adducted from 45 deg on, the infraspinatus
# rotated externally by 0.8 cm). A single sphere keeps B exact (envelope theorem,
# src/kinematics/wrap_path.rs) and H_m exact (the wrapped length's closed form,
# src/geometry/sphere.rs), but OpenSim's wrap geometry still costs every step. So only the
# muscles whose published moment arms (tests/data/moment_arms_published.csv) the via-point paths
# miss wrap, over the fewest coordinates: the humeral-head muscles from the
# scapula (gh only); the anterior deltoid (from the clavicle, it would add the four AC
# coordinates) and the subscapularis meet theirs with the via point and keep it. Teres minor,
# which DAS4 wraps over a cylinder on the posterior humeral head ("ter_min_cyl"), wraps the cuff's
# sphere: its external-rotation arm at gh 0 goes from 1.18 cm (straight) to 1.39 cm, against the
# 2.65 cm peak of Ackland & Pandy 2011. The anconeus wraps its own small sphere at the elbow
# centre (ANCONEUS_SPHERE, see EXTENSOR_R).
SPHERE_WRAPS = {
    "deltoid_acromial": "deltoid", "deltoid_spinal": "deltoid",
    "supraspinatus": "inf_sup_sub", "infraspinatus": "inf_sup_sub", "teres_minor": "inf_sup_sub",
    "triceps_long_head": "elbow_trochlea", "triceps_lateral_head": "elbow_trochlea",
    "triceps_medial_head": "elbow_trochlea", "anconeus": "elbow_lateral_condyle",
}
ELBOW_SPHERE = "elbow_trochlea"
ELBOW_SPHERE_R = 0.0174
ANCONEUS_SPHERE = "elbow_lateral_condyle"
ANCONEUS_SPHERE_R = 0.009


# Scapulothoracic contact (DAS: Blana et al. 2008; the Delft shoulder model's gliding plane): the
# scapula's medial border, trigonum spinae TS and angulus inferior AI (DAS4 markers), is held on
# one thorax ellipsoid, which pushes on them along its normal. Its shape is DAS4's thorax ellipsoid
# "serr_ant" (translation (0, -0.1486, 0.0591) m, dimensions (0.147, 0.2079, 0.0944) m, no
# rotation), on which DAS4's TS and AI sit 28-60 mm off at this model's default pose. The
# ellipsoid is therefore refitted as the Delft model's thorax ellipsoid is (van der Helm 1994,
# J Biomech 27:551; Garner & Pandy 1999, Comput Methods Biomech Biomed Engin 2:107: an ellipsoid
# through the scapular contact points): DAS4's axis ratios kept, a common scale factor s of its
# radii and a shift of its centre found so that TS and AI lie on the surface at the default pose,
# the smallest such change (minimum norm of (centre shift, (s - 1) x mean radius), by
# Gauss-Newton on the two surface equations).
CONTACT_MARKERS = ("TS", "AI")


def fit_thorax_ellipsoid(points, centre, radii):
    """(centre, radii) of the ellipsoid s*radii about centre + dc through every point (two here),
    with the smallest |(dc, (s - 1) * mean(radii))|: minimum-norm Newton steps on the surface
    equations f_i = sum(((p_i - c)_a / (s r_a))^2) - 1 = 0."""
    rbar = sum(radii) / 3.0
    x = [0.0, 0.0, 0.0, 0.0]  # dc (m) and (s - 1) * rbar (m)
    for _ in range(50):
        c = vadd(centre, x[:3])
        sc = 1.0 + x[3] / rbar
        F, J = [], []
        for p in points:
            d = vsub(p, c)
            F.append(sum((d[a] / (sc * radii[a])) ** 2 for a in range(3)) - 1.0)
            row = [-2.0 * d[a] / (sc * radii[a]) ** 2 for a in range(3)]
            row.append(-2.0 * sum((d[a] / radii[a]) ** 2 for a in range(3)) / sc ** 3 / rbar)
            J.append(row)
        if max(abs(f) for f in F) < 1e-12:
            break
        # x <- x - J^T (J J^T)^-1 F (two equations: the 2x2 system by hand).
        dot4 = lambda u, v: sum(ui * vi for ui, vi in zip(u, v))  # noqa: E731  (dot() is 3-D)
        a, b, d_ = dot4(J[0], J[0]), dot4(J[0], J[1]), dot4(J[1], J[1])
        det = a * d_ - b * b
        assert abs(det) > 1e-18, "contact points give a singular fit"
        y0 = (d_ * F[0] - b * F[1]) / det
        y1 = (-b * F[0] + a * F[1]) / det
        x = [x[k] - (J[0][k] * y0 + J[1][k] * y1) for k in range(4)]
    else:
        raise AssertionError("thorax ellipsoid fit did not converge: %r" % F)
    return vadd(centre, x[:3]), [(1.0 + x[3] / rbar) * r for r in radii]


def scapulothoracic_contacts(das, F, surfaces, model):
    body, centre, Rb, radii = surfaces["serr_ant"]
    assert body == "thorax", body
    # The format wants an ellipsoid aligned with the ground axes: Rb (ellipsoid axes -> ours)
    # must be a signed permutation; radii follow the permutation.
    radii_ours = [0.0, 0.0, 0.0]
    for i in range(3):
        js = [j for j in range(3) if abs(abs(Rb[i][j]) - 1.0) < 1e-12]
        assert len(js) == 1 and all(abs(Rb[i][j]) < 1e-12 for j in range(3) if j != js[0]), Rb
        radii_ours[i] = radii[js[0]]
    fk = MyFk(model)
    X0 = fk.bodies([c["default"] for c in model["coordinates"]])
    local, ground = [], []
    for name in CONTACT_MARKERS:
        das_body, loc = das.markers[name]
        ours, pt = F.das_point(das_body, loc)
        assert ours == "scapula", (name, ours)
        local.append(pt)
        ground.append(fk.point(X0, ours, pt))
    centre_fit, radii_fit = fit_thorax_ellipsoid(ground, centre, radii_ours)
    # Rounding to the file's 6 decimals (1 um) keeps the points within 1e-5 mm of the surface.
    return [{"name": name, "body": "scapula", "point_m": r6(pt), "centre_m": r6(centre_fit), "radii_m": r6(radii_fit)}
            for name, pt in zip(CONTACT_MARKERS, local)]


# ----------------------------------------------------------------------------- passive structures

# Girdle ligaments (tension-only, straight), in the clavicle frame at q = 0 (z along the clavicle
# from the SC to the AC joint centre, x anterior, y up; the scapula frame has the same axes at the
# AC joint centre). Clavicular footprints from the lateral end (the AC joint centre, z = L):
# trapezoid centre 25.4 mm, medial edge of the conoid tuberosity 47.2 mm (Rios et al. 2007, Am J
# Sports Med 35:811, male dry osteology), on the undersurface (5 mm below the axis; the conoid
# tubercle posterior, 8 mm). Lengths at rest: conoid 15.1 mm, trapezoid 11.5 mm (Lee et al. 1997,
# Am J Sports Med 25:858); both run straight down (the clavicle frame's -y) to the coracoid (the
# trapezoid's anterolateral obliquity is left out). Superior AC ligament: from 7.6 mm medial
# to the clavicle's lateral end (Renfree et al. 2003, J Shoulder Elbow Surg 12:355) to 5 mm lateral
# on the acromion, both 5 mm above the joint centre.
# Stiffness: the intact coracoclavicular complex 103 N/mm (Harris et al. 2000, Am J Sports Med
# 28:103, uniaxial tension, conoid and trapezoid not significantly different), half to each
# bundle. No linear stiffness of the AC capsule alone was found; it is given the same 51.5 N/mm
# (an assumption). Slack length: the length at the default pose (taut only beyond rest), with a
# 1 mm toe region (13 % of the 7.7 mm elongation to failure in Harris et al. 2000).
CC_STIFFNESS_N_PER_M = 103.0e3 / 2.0
LIGAMENT_TOE_M = 0.001
TRAPEZOID_FROM_LATERAL_END_M = 0.0254
CONOID_FROM_LATERAL_END_M = 0.0472
CONOID_LENGTH_M = 0.0151
TRAPEZOID_LENGTH_M = 0.0115
AC_LIGAMENT_CLAVICLE_FROM_END_M = 0.0076
LIGAMENT_UNDERSURFACE_M = 0.005


def girdle_ligaments(model, F):
    fk = MyFk(model)
    q0 = [c["default"] for c in model["coordinates"]]
    X0 = fk.bodies(q0)
    for c, v in zip(model["coordinates"], q0):
        assert not c["name"].startswith("ac_") or v == 0.0, "the scapula frame is the clavicle's at q = 0"
    L = norm(vsub(F.origin["scapula"], F.origin["clavicle"]))

    def on_scapula(p_ground):
        R, o = X0["scapula"]
        return mvec(mT(R), vsub(p_ground, o))

    conoid_c = [-0.008, -LIGAMENT_UNDERSURFACE_M, L - CONOID_FROM_LATERAL_END_M]
    trap_c = [0.0, -LIGAMENT_UNDERSURFACE_M, L - TRAPEZOID_FROM_LATERAL_END_M]
    Rc, _ = X0["clavicle"]
    down = mvec(Rc, [0.0, -1.0, 0.0])
    conoid_g = fk.point(X0, "clavicle", conoid_c)
    trap_g = fk.point(X0, "clavicle", trap_c)
    conoid_s = on_scapula(vadd(conoid_g, vscale(down, CONOID_LENGTH_M)))
    trap_s = on_scapula(vadd(trap_g, vscale(down, TRAPEZOID_LENGTH_M)))
    ac_c = [0.0, 0.005, L - AC_LIGAMENT_CLAVICLE_FROM_END_M]
    ac_s = [0.0, 0.005, 0.005]
    out = []
    for name, pc, ps in (("conoid", conoid_c, conoid_s), ("trapezoid", trap_c, trap_s), ("ac_superior", ac_c, ac_s)):
        pc, ps = r6(pc), r6(ps)
        rest = norm(vsub(fk.point(X0, "scapula", ps), fk.point(X0, "clavicle", pc)))
        out.append({"name": name, "body_a": "clavicle", "point_a_m": pc, "body_b": "scapula", "point_b_m": ps,
                    "stiffness_n_per_m": CC_STIFFNESS_N_PER_M, "slack_length_m": round(rest, 9), "toe_m": LIGAMENT_TOE_M})
    return out


# Soft range limits (OpenSim CoordinateLimitForce) on every revolute coordinate at its range:
# OpenSim's property defaults, upper and lower stiffness 1 N.m/deg (57.2958 N.m/rad), transition
# 0.1 deg (0.00174533 rad), damping 0.001 N.m/(deg/s) (0.0572958 N.m.s/rad). The slides (+-5 mm
# joint translations, carried by the joint-contact rows of the force QP) get none.
LIMIT_STIFFNESS_NM_PER_RAD = 180.0 / math.pi
LIMIT_TRANSITION_RAD = 0.1 * math.pi / 180.0
LIMIT_DAMPING_NMS_PER_RAD = 0.001 * 180.0 / math.pi


def add_limit_forces(model):
    for c in model["coordinates"]:
        if c["kind"] == "revolute":
            c["limit_force"] = {"lower_stiffness": LIMIT_STIFFNESS_NM_PER_RAD, "upper_stiffness": LIMIT_STIFFNESS_NM_PER_RAD,
                                "transition": LIMIT_TRANSITION_RAD, "damping": LIMIT_DAMPING_NMS_PER_RAD}


def torus_centres(das, frames):
    """DAS4's WrapTorus objects (tendon loops of the wrist retinacula on the proximal carpal row):
    centre in our body axes."""
    root = ET.parse(das.path).getroot()
    out = {}
    for b in root.iter("Body"):
        ws = b.find("WrapObjectSet")
        if ws is None or ws.find("objects") is None:
            continue
        for w in ws.find("objects"):
            if w.tag == "WrapTorus":
                out[w.get("name")] = frames.das_point(b.get("name"), floats(w.find("translation").text))
    return out


RETINACULUM_PROXIMAL_M = 0.08


def add_retinaculum_vias(F, mus, wrap_names, tori):
    """A wrist tendon runs through its DAS4 torus (the retinacular pulley on the carpus) and,
    proximal to it, parallel to the forearm. Without wrapping this becomes two via points, in
    wrist-frame coordinates (x proximal along the forearm, y the flexion axis, z volar):
    one on the hand at the torus's (y, z) at the level of the flexion axis (x = 0; DAS4's torus
    centres lie 0.2-1.6 cm distal of it), one on the forearm at the same (y, z),
    RETINACULUM_PROXIMAL_M proximal. DAS4's own forearm points within 9 cm of the wrist, which
    lie on the other side of the axis in this single-body forearm, are dropped. The wrist
    flexion moment arm is then the tendon's dorso-volar offset z at the retinaculum."""
    for name in wrap_names:
        if name not in tori:
            continue
        body, loc = tori[name]
        t = vadd(F.origin[body], mvec(F.E[body], loc))  # thorax, q = 0
        w = F.to_body("hand", t)  # wrist frame at q = 0
        v_hand = [0.0, w[1], w[2]]
        v_fore_thorax = vadd(F.origin["hand"], mvec(F.E["hand"], [RETINACULUM_PROXIMAL_M, w[1], w[2]]))
        v_fore = F.to_body("forearm", v_fore_thorax)

        def wx(p):
            return F.to_body("hand", vadd(F.origin[p["body"]], mvec(F.E[p["body"]], p["location_m"])))[0]
        mus["path"] = [p for p in mus["path"] if not (p["body"] == "forearm" and wx(p) < RETINACULUM_PROXIMAL_M + 0.01)]
        k = next(i for i, p in enumerate(mus["path"]) if p["body"] == body)
        mus["path"].insert(k, {"body": "hand", "location_m": v_hand})
        mus["path"].insert(k, {"body": "forearm", "location_m": v_fore})
        mus.setdefault("_notes", []).append("retinacular via points for DAS4 torus '%s'" % name)


def elbow_to(F, body, p_elbow):
    """A point in elbow-frame coordinates at q = 0 (x proximal along the forearm axis, y posterior,
    z the flexion axis; = forearm body axes at q = 0) -> `body` axes."""
    return F.to_body(body, vadd(F.origin["forearm"], mvec(F.E["forearm"], p_elbow)))


def add_extensor_vias(F, mus, R, ahead_deg):
    """Two via points about the elbow axis (see EXTENSOR_R), before the ulna insertion."""
    mus.setdefault("_notes", []).append("elbow extensor via points (humerus, forearm axis), R = %.4f m, %g deg" % (R, ahead_deg))
    a = math.radians(ahead_deg)
    # Flexion turns forearm points from +x towards +y (posterior): the humerus point lies
    # ahead_deg on the other side of the axis so that the chord lengthens from extension on.
    v_h = elbow_to(F, "humerus", [R * math.cos(a), -R * math.sin(a), 0.0])
    v_f = [R, 0.0, 0.0]
    mus["path"].insert(len(mus["path"]) - 1, {"body": "humerus", "location_m": v_h})
    mus["path"].insert(len(mus["path"]) - 1, {"body": "forearm", "location_m": v_f})


def add_flexor_via(F, mus, dist, angle):
    """One humerus via point before the insertion, at `dist` from the elbow centre and `angle`
    anterior of the humeral axis, in the plane of the insertion (its z along the flexion axis)."""
    mus.setdefault("_notes", []).append("anterior humeral via point %.3f m from the elbow centre" % dist)
    ins = mus["path"][-1]
    z = F.to_body("forearm", vadd(F.origin[ins["body"]], mvec(F.E[ins["body"]], ins["location_m"])))[2]
    v_h = elbow_to(F, "humerus", [dist * math.cos(angle), -dist * math.sin(angle), z])
    mus["path"].insert(len(mus["path"]) - 1, {"body": "humerus", "location_m": v_h})


def add_elbow_vias(F, mus, vias):
    """The ELBOW_VIAS of one muscle, after its origin."""
    mus.setdefault("_notes", []).append("elbow via points fitted to Pigeon et al. 1996 (ELBOW_VIAS)")

    def elbow_z(p):
        return F.to_body("forearm", vadd(F.origin[p["body"]], mvec(F.E[p["body"]], p["location_m"])))[2]
    pts = []
    for body, x, y, z in vias:
        if z == "origin":
            z = elbow_z(mus["path"][0])
        pts.append({"body": body, "location_m": elbow_to(F, body, [x, y, z])})
    mus["path"][1:1] = pts


def add_brachialis_vias(F, mus):
    mus.setdefault("_notes", []).append("anterior distal-humerus via point and forearm-axis via point")
    ins = mus["path"][-1]["location_m"]
    a = BRACHIALIS_VIA_ANGLE
    v_h = elbow_to(F, "humerus", [BRACHIALIS_VIA_R * math.cos(a), -BRACHIALIS_VIA_R * math.sin(a), 0.0])
    mus["path"].insert(len(mus["path"]) - 1, {"body": "humerus", "location_m": v_h})
    mus["path"].insert(len(mus["path"]) - 1, {"body": "forearm", "location_m": [ins[0], 0.0, 0.0]})


# ----------------------------------------------------------------------------- checks (print only)


def check(model):
    fk = MyFk(model)
    cs = model["coordinates"]
    q0 = [c["default"] for c in cs]
    idx = fk.cidx
    print("y at defaults:", ["%.4f" % v for v in fk.y(q0)])
    published = {"biceps_long_head": ("elbow_rz", 0.047), "biceps_short_head": ("elbow_rz", 0.047),
            "brachialis": ("elbow_rz", 0.026), "brachioradialis": ("elbow_rz", 0.077),
            "triceps_long_head": ("elbow_rz", -0.023),
            "extensor_carpi_radialis_brevis": ("wrist_ry", -0.016), "extensor_carpi_radialis_longus": ("wrist_ry", -0.015),
            "flexor_carpi_radialis": ("wrist_ry", 0.016), "flexor_carpi_ulnaris": ("wrist_ry", 0.014)}
    for m in model["muscles"]:
        if m["name"] not in published:
            continue
        c, ref = published[m["name"]]
        lo, hi = cs[idx[c]]["min"], cs[idx[c]]["max"]
        rs = []
        for k in range(41):
            q = list(q0)
            q[idx[c]] = lo + (hi - lo) * k / 40
            rs.append(fk.moment_arm(q, m, c))
        peak = max(rs, key=abs) if ref > 0 else min(rs)
        print("%-34s %-9s peak %+.4f published %+.4f ratio %.2f  min %+.4f max %+.4f" % (
            m["name"], c, peak, ref, peak / ref, min(rs), max(rs)))
    # lengths at per-coordinate sweeps and random poses against x_path
    import random
    rnd = random.Random(1)
    poses = []
    for _ in range(400):
        poses.append([rnd.uniform(c["min"], c["max"]) for c in cs])
    for m in model["muscles"]:
        L = [fk.length(q, m) for q in poses]
        L0 = fk.length(q0, m)
        x_path = m["params"]["x_path_m"] * m.get("length_scale", 1.0)
        flag = "  <-- above x_path" if max(L) > x_path else ""
        print("%-34s L0 %.3f min %.3f max %.3f x_path %.3f opt %.3f%s" % (
            m["name"], L0, min(L), max(L), x_path,
            (m["params"]["tendon_length_m"] + m["params"]["optimal_fascicle_length_m"]) * m.get("length_scale", 1.0), flag))


# ----------------------------------------------------------------------------- output

# Field order of each object, as the Rust model format (src/model/format.rs) serialises it, so
# that this script writes byte for byte what `armstiff model --fit-lengths` writes (serde_json
# pretty printing). Keys are the JSON paths of the objects ("[]" for a list entry); None marks a
# field serialised as null when absent, and a field absent from the dict is left out.
FIELD_ORDER = {
    "": ["name", "description", "sources", "ground", "gravity_m_s2", "subject", "bodies", "joints",
         "coordinates", "markers", "marker_coordinates", "wrap_objects", "muscles", "contacts", "ligaments"],
    ".subject": ["height_m", "mass_kg"],
    ".bodies[]": ["name", "mass_kg", "com_m", "inertia_kg_m2"],
    ".joints[]": ["name", "parent", "child", "parent_frame", "child_frame", "transforms"],
    ".joints[].parent_frame": ["translation_m", "rotation_xyz_rad"],
    ".joints[].child_frame": ["translation_m", "rotation_xyz_rad"],
    ".joints[].transforms[]": ["type", "axis", "coordinate", ("function", None)],
    ".coordinates[]": ["name", "kind", "min", "max", "default", "locked", "clamped", "description", "limit_force"],
    ".coordinates[].limit_force": ["lower_limit", "upper_limit", "lower_stiffness", "upper_stiffness", "transition", "damping"],
    ".markers[]": ["name", "body", "location_m"],
    ".marker_coordinates[]": ["name", ("position", None), ("orientation", None)],
    ".marker_coordinates[].position": ["marker", "axis"],
    ".marker_coordinates[].orientation": ["body", "axis", "cluster_rotation_xyz_rad"],
    ".wrap_objects[]": ["name", "body", "frame", "shape", "active"],
    ".wrap_objects[].frame": ["translation_m", "rotation_xyz_rad"],
    ".wrap_objects[].shape": ["sphere"],
    ".wrap_objects[].shape.sphere": ["radius_m"],
    ".muscles[]": ["name", "params", "path", "wraps", "length_scale"],
    ".muscles[].wraps[]": ["wrap_object", "points", "method"],
    ".muscles[].params": ["mass_kg", "tendon_length_m", "optimal_fascicle_length_m", "pcsa_m2", "phi0_n",
                          "x_path_m", "x_max_rel", "u_r", "slow_fraction", "fast_fraction", "pennation_rad"],
    ".muscles[].path[]": ["body", "location_m"],
    ".contacts[]": ["name", "body", "point_m", "centre_m", "radii_m"],
    ".ligaments[]": ["name", "body_a", "point_a_m", "body_b", "point_b_m", "stiffness_n_per_m", "slack_length_m", "toe_m"],
}


# Fields the format holds as integers (path-point indices).
INTEGER_FIELDS = {".muscles[].wraps[].points[]"}


def canonical(v, path=""):
    """v with objects in FIELD_ORDER and every number a float except the INTEGER_FIELDS."""
    if isinstance(v, dict):
        order = FIELD_ORDER.get(path)
        if order is None:
            raise ValueError("no field order for %s" % path)
        names = [f if isinstance(f, str) else f[0] for f in order]
        extra = set(v) - set(names)
        if extra:
            raise ValueError("fields %s of %s are not in FIELD_ORDER" % (sorted(extra), path))
        out = {}
        for f in order:
            if isinstance(f, str):
                if f in v:
                    out[f] = canonical(v[f], path + "." + f)
            else:
                out[f[0]] = canonical(v[f[0]], path + "." + f[0]) if f[0] in v else f[1]
        return out
    if isinstance(v, list):
        return [canonical(x, path + "[]") for x in v]
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return v
    if path in INTEGER_FIELDS:
        return int(v)
    return float(v)


def rust_float(x):
    """x as serde_json (ryu) writes an f64: the shortest round-trip digits (as Python's repr),
    positional for decimal exponents -5 < k <= 16, else d.ddde-N or d.ddde+N (no zero padding)."""
    if not math.isfinite(x):
        raise ValueError("JSON has no %r" % x)
    r = repr(abs(x))
    mant, _, exp = r.partition("e")
    ip, _, fp = mant.partition(".")
    digits = (ip + fp).lstrip("0")
    point = len(ip) + (int(exp) if exp else 0)  # decimal point after this many digits of ip+fp
    point -= len(ip + fp) - len((ip + fp).lstrip("0"))
    digits = digits.rstrip("0")
    sign = "-" if x < 0 or (x == 0 and math.copysign(1.0, x) < 0) else ""
    if not digits:
        return sign + "0.0"
    n, kk = len(digits), point
    if 0 <= kk - n and kk <= 16:
        s = digits + "0" * (kk - n) + ".0"
    elif 0 < kk <= 16:
        s = digits[:kk] + "." + digits[kk:]
    elif -5 < kk <= 0:
        s = "0." + "0" * (-kk) + digits
    else:
        e = ("e+%d" if kk > 0 else "e%d") % (kk - 1)
        s = (digits if n == 1 else digits[0] + "." + digits[1:]) + e
    return sign + s


def rust_json(v, indent=0):
    """v as serde_json::to_string_pretty writes it (two-space indent, every list entry on its line)."""
    pad, inner = "  " * indent, "  " * (indent + 1)
    if isinstance(v, dict):
        if not v:
            return "{}"
        items = [inner + json.dumps(k, ensure_ascii=False) + ": " + rust_json(x, indent + 1) for k, x in v.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(v, list):
        if not v:
            return "[]"
        return "[\n" + ",\n".join(inner + rust_json(x, indent + 1) for x in v) + "\n" + pad + "]"
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return rust_float(v)
    if isinstance(v, int):
        return str(v)
    return json.dumps(v, ensure_ascii=False)


def carry_over_length_scales(model, path):
    """Copies each muscle's `length_scale` from the model file at `path` (when it exists): the
    scales are fitted to this geometry by `armstiff model --fit-lengths`, not generated here."""
    if not os.path.exists(path):
        return
    with open(path, encoding="utf-8") as f:
        old = {m["name"]: m.get("length_scale", 1.0) for m in json.load(f).get("muscles", [])}
    for m in model["muscles"]:
        s = old.get(m["name"], 1.0)
        if s != 1.0:
            m["length_scale"] = s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    crate = os.path.dirname(here)
    ap.add_argument("--osim", default=os.path.join(crate, "..", "shared", "models", "das4_v4.osim"))
    ap.add_argument("--out", default=os.path.join(crate, "resources", "default_arm.json"))
    ap.add_argument("--check", action="store_true", help="print moment arms and lengths")
    a = ap.parse_args()
    das = Das4(a.osim)
    model, _ = build(das)
    carry_over_length_scales(model, a.out)
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    text = rust_json(canonical(model)) + "\n"
    with open(a.out, "w", encoding="utf-8") as f:
        f.write(text)
    print("wrote", a.out, file=sys.stderr)
    if a.check:
        for name, notes in NOTES.items():
            print("%-32s %s" % (name, "; ".join(notes) if notes else "DAS4 points only"))
        check(model)


if __name__ == "__main__":
    main()
