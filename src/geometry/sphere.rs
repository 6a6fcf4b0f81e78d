//! Wrapping over a sphere centred at the origin of its frame, following
//! opensim-core `OpenSim/Simulation/Wrap/WrapSphere.cpp` (`wrapLine`).
use super::wrap_math::{acos_clamped, closest_point_on_line, dsign, unit};
use super::{Quadrant, WrapResult, WrapStatus, V3};

/// Wraps segment p1→p2 (sphere frame, m) over a sphere of `radius_m`.
///
/// OpenSim quirks kept on purpose so that lengths agree with OpenSim: the
/// status is `Wrapped` (never `Mandatory`), and a far-side wrap has the
/// negative surface length −r(2π − θ) that `WrapSphere.cpp` computes. One
/// deviation: when the line passes within 1e-5 of the centre OpenSim reuses
/// the previous call's tangent points; this stateless function reports NoWrap.
pub fn wrap_sphere(p1: V3, p2: V3, radius_m: f64, quadrant: Quadrant) -> WrapResult {
    let r = radius_m;
    let (wrap_axis, wrap_sign) = quadrant.axis_sign();
    let mut status = WrapStatus::Wrapped;
    let mut far_side_wrap = false;
    let p1m = p1;
    let p2m = p2;
    let ri = p1 - p2;
    let mp = -p2;
    if p1m.norm() < r || p2m.norm() < r {
        return WrapResult::none(WrapStatus::InsideRadius);
    }
    let a = ri.dot(&ri);
    let b = -2.0 * mp.dot(&ri);
    let c = mp.dot(&mp) - r * r;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return WrapResult::none(WrapStatus::NoWrap);
    }
    let l1 = (-b + disc.sqrt()) / (2.0 * a);
    let l2 = (-b - disc.sqrt()) / (2.0 * a);
    let strictly_inside = |l: f64| 0.0 < l && l < 1.0;
    if !strictly_inside(l1) || !strictly_inside(l2) || l1 < l2 {
        return WrapResult::none(WrapStatus::NoWrap);
    }
    let p1p2 = unit(p1 - p2);
    let np2 = unit(p2m);
    let hp2 = p1p2.cross(&np2);
    if hp2.norm() < 0.00001 {
        return WrapResult::none(WrapStatus::NoWrap);
    }
    let n = unit(hp2);
    let candidates = |p: V3| -> (V3, V3) {
        let y = unit(-p);
        let z = n.cross(&y);
        let dist = p.norm();
        let ang = (r / dist).asin();
        let (s, c) = ang.sin_cos();
        let reach = dist * c;
        (p + (y * c - z * s) * reach, p + (y * c + z * s) * reach)
    };
    let (r1a, r1b) = candidates(p1);
    let (r2a, r2b) = candidates(p2);
    let (r1am, r1bm, r2am, r2bm) = (unit(r1a), unit(r1b), unit(r2a), unit(r2b));
    let j1 = r1am.dot(&r2am);
    let j2 = r1am.dot(&r2bm);
    let j3 = r1bm.dot(&r2am);
    let j4 = r1bm.dot(&r2bm);
    let (mut r1, mut r2) = if j1 > j2 && j1 > j3 && j1 > j4 {
        (r1a, r2a)
    } else if j2 > j3 && j2 > j4 {
        (r1a, r2b)
    } else if j3 > j4 {
        (r1b, r2a)
    } else {
        (r1b, r2b)
    };
    if wrap_sign != 0 {
        let on = |v: V3| dsign(v[wrap_axis]) == wrap_sign;
        if on(p1) || on(p2) {
            let (mm, tt) = closest_point_on_line(V3::zeros(), p1, p1 - p2);
            let tt = -tt;
            if mm.norm_squared() < r * r && tt > 0.0 && tt < 1.0 {
                status = WrapStatus::Mandatory;
            } else if dsign(p1[wrap_axis]) != dsign(p2[wrap_axis]) && !on(mm) {
                status = WrapStatus::Wrapped;
            } else {
                return WrapResult::none(WrapStatus::NoWrap);
            }
        }
        if !on(p1) || !on(p2) {
            let mut wrapaxis = V3::zeros();
            wrapaxis[wrap_axis] = wrap_sign as f64;
            let sum_musc = unit(-p1 - p2);
            let (r11, r22);
            if r1am.dot(&sum_musc) > r1bm.dot(&sum_musc) {
                (r1, r11) = (r1a, r1b);
            } else {
                (r1, r11) = (r1b, r1a);
            }
            if r2am.dot(&sum_musc) > r2bm.dot(&sum_musc) {
                (r2, r22) = (r2a, r2b);
            } else {
                (r2, r22) = (r2b, r2a);
            }
            let sum_musc = unit((r1 - p1) + (r2 - p2));
            if sum_musc.dot(&wrapaxis) < 0.0 {
                r1 = r11;
                r2 = r22;
            }
            let sum_musc = (r1 - p1) + (r2 - p2);
            let sum_r = r1 + r2;
            if sum_r.dot(&sum_musc) < 0.0 {
                far_side_wrap = true;
            }
        }
    }
    let mut angle = acos_clamped(unit(r1).dot(&unit(r2)));
    if far_side_wrap {
        angle = -(2.0 * std::f64::consts::PI - angle);
    }
    WrapResult { status, r1, r2, surface_length_m: r * angle }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unconstrained_wrap_is_the_great_circle_arc_between_tangent_points() {
        let p1 = V3::new(-2.0, 0.5, 0.0);
        let p2 = V3::new(2.0, 0.5, 0.0);
        let w = wrap_sphere(p1, p2, 1.0, Quadrant::All);
        assert_eq!(w.status, WrapStatus::Wrapped);
        // Tangent points on the unit circle in the z = 0 plane with (r − p)·r = 0.
        for (rt, p) in [(w.r1, p1), (w.r2, p2)] {
            assert!((rt.norm() - 1.0).abs() < 1e-12);
            assert!((rt - p).dot(&rt).abs() < 1e-12);
            assert!(rt[2].abs() < 1e-12 && rt[1] > 0.0);
        }
        let arc = w.r1.dot(&w.r2).acos();
        assert!((w.surface_length_m - arc).abs() < 1e-12);
    }

    #[test]
    fn missing_and_inside_segments() {
        assert_eq!(wrap_sphere(V3::new(-2.0, 1.5, 0.0), V3::new(2.0, 1.5, 0.0), 1.0, Quadrant::All).status, WrapStatus::NoWrap);
        assert_eq!(wrap_sphere(V3::new(0.0, 0.5, 0.0), V3::new(2.0, 1.5, 0.0), 1.0, Quadrant::All).status, WrapStatus::InsideRadius);
    }
}
