//! Small helpers of opensim-core `OpenSim/Simulation/Wrap/WrapMath.cpp` and
//! `OpenSim/Common/SimmMacros.h`, with OpenSim's tolerances.
use super::V3;

/// SimmMacros ROUNDOFF_ERROR.
pub const ROUNDOFF_ERROR: f64 = 0.0000000000002;
/// WrapMath LINE_EPSILON.
const LINE_EPSILON: f64 = 0.00001;

/// SimmMacros DSIGN: +1 for a ≥ 0, else −1.
pub fn dsign(a: f64) -> i32 {
    if a >= 0.0 {
        1
    } else {
        -1
    }
}

pub fn equal_within_error(a: f64, b: f64) -> bool {
    (a - b).abs() <= ROUNDOFF_ERROR
}

/// Unit vector and norm; the zero vector when the norm is zero (Mtx::Normalize,
/// WrapMath::NormalizeOrZero).
pub fn normalize(v: V3) -> (V3, f64) {
    let n = v.norm();
    if n > 0.0 && n.is_finite() {
        (v / n, n)
    } else {
        (V3::zeros(), n)
    }
}

pub fn unit(v: V3) -> V3 {
    normalize(v).0
}

/// Closest point on the line through `line_pt` along `line` to `pt`, and its
/// parameter along the (non-normalised) `line` (GetClosestPointOnLineToPoint).
pub fn closest_point_on_line(pt: V3, line_pt: V3, line: V3) -> (V3, f64) {
    let (v1, mag) = normalize(pt - line_pt);
    let (v2, mag2) = normalize(line);
    let t = v1.dot(&v2) * mag;
    (line_pt + t * v2, t / mag2)
}

pub fn dist2_point_to_line(pt: V3, line_pt: V3, line: V3) -> f64 {
    let (c, _) = closest_point_on_line(pt, line_pt, line);
    (pt - c).norm_squared()
}

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Closest points of lines p1→p2 and p3→p4: (point on first, s along p1p2 in
/// units of |p2−p1|, point on second, t likewise); None when parallel
/// (WrapMath::IntersectLines).
pub fn intersect_lines(p1: V3, p2: V3, p3: V3, p4: V3) -> Option<(V3, f64, V3, f64)> {
    let (vec1, mag1) = normalize(p2 - p1);
    let (vec2, mag2) = normalize(p4 - p3);
    let cross = vec1.cross(&vec2);
    let denom = cross.norm_squared();
    if equal_within_error(denom, 0.0) {
        return None;
    }
    let d = p3 - p1;
    let mut mat = [[d[0], d[1], d[2]], [vec1[0], vec1[1], vec1[2]], [cross[0], cross[1], cross[2]]];
    let t = det3(mat) / denom;
    let p_int2 = p3 + t * vec2;
    mat[1] = [vec2[0], vec2[1], vec2[2]];
    let s = det3(mat) / denom;
    let p_int1 = p1 + s * vec1;
    Some((p_int1, s / mag1, p_int2, t / mag2))
}

/// Intersection of segment pt1→pt2 with the plane n·x + d = 0
/// (WrapMath::IntersectLineSegPlane).
pub fn intersect_seg_plane(pt1: V3, pt2: V3, plane: V3, d: f64) -> Option<V3> {
    let vec = pt2 - pt1;
    let dot = vec.dot(&plane);
    if dot.abs() < LINE_EPSILON {
        return None;
    }
    let t = (-d - plane.dot(&pt1)) / dot;
    if !(-LINE_EPSILON..=1.0 + LINE_EPSILON).contains(&t) {
        return None;
    }
    Some(pt1 + t * vec)
}

/// Rotates v by `angle` (rad) about the unit axis `axis` (right hand).
pub fn rotate_about(v: V3, axis: V3, angle: f64) -> V3 {
    let (s, c) = angle.sin_cos();
    v * c + axis.cross(&v) * s + axis * axis.dot(&v) * (1.0 - c)
}

/// acos clamped to [−1, 1] so that rounding never yields NaN.
pub fn acos_clamped(x: f64) -> f64 {
    x.clamp(-1.0, 1.0).acos()
}
