//! Muscle path length of an imported model at q, with OpenSim's path
//! algorithm (opensim-core `OpenSim/Simulation/Model/GeometryPath.cpp`,
//! `applyWrapObjects`, `calcPathLength`, `calcPathLengthChange`): the active
//! points (conditional points by their coordinate range), then up to 8 passes
//! over the path wraps, each choosing the segment of its point range that
//! wraps mandatorily or with the least length change.
use super::ir::{OsimModel, OsimMuscle, PointKind, WrapShape};
use super::kinematics::{body_poses, fixed_frame_pose, point_in_ground, Pose};
use crate::geometry::{wrap_cylinder, wrap_ellipsoid, wrap_sphere, WrapResult, WrapStatus, V3};
use nalgebra::Point3;

/// One point of the current path, in ground (m).
#[derive(Clone, Copy, Debug)]
struct CurPoint {
    ground: V3,
    /// Index of the original path point, or None for a wrap tangent point.
    original: Option<usize>,
    /// For tangent points: index of the path wrap and of its wrap object,
    /// and (second tangent point only) the surface length before it.
    wrap: Option<(usize, usize)>,
    /// 0 for the first tangent point of its wrap, 1 for the second.
    tangent: usize,
    surface_length_m: f64,
}

/// OpenSim 4.6 caches a point's ground location at its first use within a
/// realization (`Point::getLocationInGround`); the wrap tangent points move
/// during the wrap passes, but path lengths and length changes keep using the
/// location first cached. The wrap computations themselves use the current
/// location. This reproduces OpenSim's lengths exactly (verified against
/// OpenSim 4.6 for arm26 TRIlong, whose three wraps interact).
fn cached_ground(p: &CurPoint, cache: &mut [Option<V3>]) -> V3 {
    match p.wrap {
        None => p.ground,
        Some((pw, _)) => *cache[2 * pw + p.tangent].get_or_insert(p.ground),
    }
}

/// OpenSim's ConditionalPathPoint::isActive: the range widened by 1e-5.
pub const CONDITIONAL_TOLERANCE: f64 = 1e-5;

fn conditional_active(value: f64, range: &[f64; 2]) -> bool {
    value >= range[0] - CONDITIONAL_TOLERANCE && value <= range[1] + CONDITIONAL_TOLERANCE
}

/// Evaluation result of one muscle.
#[derive(Clone, Debug, PartialEq)]
pub struct PathState {
    /// m
    pub length_m: f64,
    /// Number of path wraps in contact (names: [`active_wrap_names`]).
    pub n_active_wraps: usize,
    /// Number of points of the current path (OpenSim's `getCurrentPath` size).
    pub n_current_points: usize,
}

/// Workspace reused across evaluations (no allocation after the first call
/// for a given muscle).
#[derive(Default)]
pub struct PathWorkspace {
    poses: Vec<Pose>,
    path: Vec<CurPoint>,
    cache: Vec<Option<V3>>,
    qq: Vec<f64>,
}

impl PathWorkspace {
    pub fn new() -> Self {
        Self::default()
    }
    /// Body poses of the last evaluation.
    pub fn poses(&self) -> &[Pose] {
        &self.poses
    }
}

/// Length (m) of muscle `m` at q (rad / m, model order).
pub fn muscle_length(model: &OsimModel, muscle: usize, q: &[f64], ws: &mut PathWorkspace) -> PathState {
    body_poses(model, q, &mut ws.poses);
    muscle_length_at_poses(model, &model.muscles[muscle], q, ws)
}

/// Moment arms r = −∂L/∂q (m or dimensionless for prismatic q) of muscle `m`
/// for every coordinate, by central differences with step h (rad or m).
pub fn moment_arms_fd(model: &OsimModel, muscle: usize, q: &[f64], h: f64, ws: &mut PathWorkspace, out: &mut [f64]) {
    let mut qq = std::mem::take(&mut ws.qq);
    qq.clear();
    qq.extend_from_slice(q);
    for (i, o) in out.iter_mut().enumerate() {
        qq[i] = q[i] + h;
        let lp = muscle_length(model, muscle, &qq, ws).length_m;
        qq[i] = q[i] - h;
        let lm = muscle_length(model, muscle, &qq, ws).length_m;
        qq[i] = q[i];
        *o = -(lp - lm) / (2.0 * h);
    }
    ws.qq = qq;
}

fn muscle_length_at_poses(model: &OsimModel, m: &OsimMuscle, q: &[f64], ws: &mut PathWorkspace) -> PathState {
    let poses = &ws.poses;
    let path = &mut ws.path;
    path.clear();
    let cache = &mut ws.cache;
    cache.clear();
    cache.resize(2 * m.wraps.len(), None);
    let active = |k: &PointKind| match k {
        PointKind::Conditional { coordinate, range } => conditional_active(q[*coordinate], range),
        _ => true,
    };
    for (i, p) in m.points.iter().enumerate() {
        if !active(&p.kind) {
            continue;
        }
        let loc = match &p.kind {
            PointKind::Moving { coordinates, functions } => {
                [functions[0].value(q[coordinates[0]]), functions[1].value(q[coordinates[1]]), functions[2].value(q[coordinates[2]])]
            }
            _ => p.location_m,
        };
        path.push(CurPoint { ground: point_in_ground(&p.frame, loc, poses), original: Some(i), wrap: None, tangent: 0, surface_length_m: 0.0 });
    }
    let n_wraps = m.wraps.len();
    if n_wraps > 0 && !path.is_empty() {
        apply_wraps(model, m, q, poses, path, cache);
    }
    let length_m = path_length(path, cache);
    let n_active_wraps = (0..m.wraps.len()).filter(|&k| path.iter().any(|p| p.wrap.map(|(pw, _)| pw) == Some(k))).count();
    PathState { length_m, n_active_wraps, n_current_points: path.len() }
}

fn path_length(path: &[CurPoint], cache: &mut [Option<V3>]) -> f64 {
    let mut len = 0.0;
    for w in path.windows(2) {
        match (w[0].wrap, w[1].wrap) {
            (Some((_, o1)), Some((_, o2))) if o1 == o2 => len += w[1].surface_length_m,
            _ => len += (cached_ground(&w[1], cache) - cached_ground(&w[0], cache)).norm(),
        }
    }
    len
}

fn apply_wraps(model: &OsimModel, m: &OsimMuscle, q: &[f64], poses: &[Pose], path: &mut Vec<CurPoint>, cache: &mut [Option<V3>]) {
    let n = m.wraps.len();
    let single_wrap = n == 1;
    let mut order = [0usize; 64];
    let mut result = [WrapStatus::NoWrap; 64];
    let n = n.min(64);
    for (i, o) in order.iter_mut().enumerate().take(n) {
        *o = i;
    }
    let max_iterations = if n < 2 { 1 } else { 8 };
    let mut last_length = f64::INFINITY;
    let is_active = |i: usize| match &m.points[i].kind {
        PointKind::Conditional { coordinate, range } => conditional_active(q[*coordinate], range),
        _ => true,
    };
    for kk in 0..max_iterations {
        for i in 0..n {
            result[i] = WrapStatus::NoWrap;
            let pw_index = order[i];
            let pw = &m.wraps[pw_index];
            let wo = &model.wrap_objects[pw.wrap_object];
            remove_wrap_points(path, pw_index);
            if !wo.active {
                continue;
            }
            let n_pts = m.points.len();
            let wrap_start = if pw.range[0] < 1 { 0 } else { (pw.range[0] - 1) as usize };
            let wrap_end = if pw.range[1] < 1 { n_pts - 1 } else { ((pw.range[1] - 1) as usize).min(n_pts - 1) };
            let Some(jfwd) = (wrap_start..=wrap_end).find(|&j| is_active(j)) else { return };
            let Some(jrev) = (wrap_start..=wrap_end).rev().find(|&j| is_active(j)) else { return };
            let start = path.iter().position(|p| p.original == Some(jfwd));
            let end = path.iter().position(|p| p.original == Some(jrev));
            let (Some(start), Some(end)) = (start, end) else { return };
            let x_wrap = fixed_frame_pose(&wo.frame, poses);
            let x_inv = x_wrap.inverse();
            let mut best: Option<(usize, WrapResult)> = None;
            let mut min_change = f64::INFINITY;
            for pt1 in start..end {
                let pt2 = pt1 + 1;
                let same_object = matches!((path[pt1].wrap, path[pt2].wrap), (Some((_, a)), Some((_, b))) if a == b);
                if same_object {
                    continue;
                }
                let a = (x_inv * Point3::from(path[pt1].ground)).coords;
                let b = (x_inv * Point3::from(path[pt2].ground)).coords;
                let wr = match wo.shape {
                    WrapShape::Cylinder { radius_m, length_m } => wrap_cylinder(a, b, radius_m, length_m, wo.quadrant, single_wrap),
                    WrapShape::Ellipsoid { radii_m } => wrap_ellipsoid(a, b, V3::from(radii_m), wo.quadrant, pw.method),
                    WrapShape::Sphere { radius_m } => wrap_sphere(a, b, radius_m, wo.quadrant),
                };
                result[i] = wr.status;
                match wr.status {
                    WrapStatus::Mandatory => {
                        best = Some((pt1, wr));
                        break;
                    }
                    WrapStatus::Wrapped => {
                        let r1g = (x_wrap * Point3::from(wr.r1)).coords;
                        let r2g = (x_wrap * Point3::from(wr.r2)).coords;
                        let g1 = cached_ground(&path[pt1], cache);
                        let g2 = cached_ground(&path[pt2], cache);
                        let straight = (g2 - g1).norm();
                        let wrapped = (r1g - g1).norm() + wr.surface_length_m + (g2 - r2g).norm();
                        let change = wrapped - straight;
                        if change < min_change {
                            best = Some((pt1, wr));
                            min_change = change;
                        }
                    }
                    _ => {}
                }
            }
            if let Some((pt1, wr)) = best {
                let r1g = (x_wrap * Point3::from(wr.r1)).coords;
                let r2g = (x_wrap * Point3::from(wr.r2)).coords;
                let id = Some((pw_index, pw.wrap_object));
                path.insert(pt1 + 1, CurPoint { ground: r1g, original: None, wrap: id, tangent: 0, surface_length_m: 0.0 });
                path.insert(pt1 + 2, CurPoint { ground: r2g, original: None, wrap: id, tangent: 1, surface_length_m: wr.surface_length_m });
            }
        }
        let length = path_length(path, cache);
        if (length - last_length).abs() < 0.0005 {
            break;
        }
        last_length = length;
        if kk == 0 && n > 1 && result[0] == WrapStatus::NoWrap && result[1] == WrapStatus::InsideRadius {
            order.swap(0, 1);
            remove_wrap_points(path, 0);
        }
    }
}

fn remove_wrap_points(path: &mut Vec<CurPoint>, pw_index: usize) {
    if let Some(j) = path.iter().position(|p| p.wrap.map(|(pw, _)| pw) == Some(pw_index)) {
        path.remove(j);
        if j < path.len() {
            path.remove(j);
        }
    }
}

/// The current path of muscle `m` at q after wrapping (ground, m), each point
/// with the wrap object it is a tangent point of (None for a path point).
/// For diagnostics and drawing; allocates.
pub fn current_path(model: &OsimModel, muscle: usize, q: &[f64], ws: &mut PathWorkspace) -> Vec<([f64; 3], Option<String>)> {
    muscle_length(model, muscle, q, ws);
    ws.path.iter().map(|p| ([p.ground[0], p.ground[1], p.ground[2]], p.wrap.map(|(_, o)| model.wrap_objects[o].name.clone()))).collect()
}

/// Names of the wrap objects in contact with the path of the last
/// evaluation in `ws` (of muscle `muscle`), in path order. Allocates.
pub fn active_wrap_names(model: &OsimModel, ws: &PathWorkspace) -> Vec<String> {
    ws.path.iter().filter(|p| p.tangent == 0).filter_map(|p| p.wrap.map(|(_, o)| model.wrap_objects[o].name.clone())).collect()
}

/// H = ∂²L/∂q∂q (m/rad², row-major n×n in `out`) of muscle `muscle` by
/// central second differences with step h — the stencil of the OpenSim
/// reference tables (diagonal (L₊ − 2L₀ + L₋)/h², off-diagonal
/// (L₊₊ − L₊₋ − L₋₊ + L₋₋)/4h²). OpenSim's wrapped lengths are not smooth
/// enough for an analytic Hessian to mean more than this.
pub fn length_hessian_fd(model: &OsimModel, muscle: usize, q: &[f64], h: f64, ws: &mut PathWorkspace, out: &mut [f64]) {
    let n = q.len();
    let mut qq = std::mem::take(&mut ws.qq);
    qq.clear();
    qq.extend_from_slice(q);
    let l0 = muscle_length(model, muscle, &qq, ws).length_m;
    for i in 0..n {
        qq[i] = q[i] + h;
        let lp = muscle_length(model, muscle, &qq, ws).length_m;
        qq[i] = q[i] - h;
        let lm = muscle_length(model, muscle, &qq, ws).length_m;
        qq[i] = q[i];
        out[i * n + i] = (lp - 2.0 * l0 + lm) / (h * h);
        for j in 0..i {
            let mut corner = |si: f64, sj: f64, qq: &mut Vec<f64>| {
                qq[i] = q[i] + si * h;
                qq[j] = q[j] + sj * h;
                let l = muscle_length(model, muscle, qq, ws).length_m;
                qq[i] = q[i];
                qq[j] = q[j];
                l
            };
            let v = (corner(1.0, 1.0, &mut qq) - corner(1.0, -1.0, &mut qq) - corner(-1.0, 1.0, &mut qq) + corner(-1.0, -1.0, &mut qq)) / (4.0 * h * h);
            out[i * n + j] = v;
            out[j * n + i] = v;
        }
    }
    ws.qq = qq;
}
