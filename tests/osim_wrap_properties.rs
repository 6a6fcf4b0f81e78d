//! Properties of the wrap geometry on random segments: a segment that passes
//! through the surface wraps, its tangent points lie on the surface, the
//! straight parts are tangent there, and the wrapped path is never shorter
//! than the straight one.
use armstiff::geometry::{wrap_cylinder, wrap_ellipsoid, wrap_sphere, Quadrant, WrapMethod, WrapStatus, V3};
use proptest::prelude::*;

fn point() -> impl Strategy<Value = V3> {
    (1.5f64..4.0, 0.0f64..std::f64::consts::TAU, -1.0f64..1.0).prop_map(|(r, a, z)| V3::new(r * a.cos(), r * a.sin(), z))
}

fn total(p1: V3, p2: V3, r1: V3, r2: V3, surface: f64) -> f64 {
    (r1 - p1).norm() + surface + (p2 - r2).norm()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn sphere_wraps_are_tangent_and_longer_than_the_chord(p1 in point(), p2 in point()) {
        let w = wrap_sphere(p1, p2, 1.0, Quadrant::All);
        let d = p2 - p1;
        let t = (-p1.dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        let inside = t > 0.0 && t < 1.0;
        let closest = (p1 + t * d).norm();
        // A segment clearly through the sphere must wrap and one clearly outside must not;
        // within 0.1 % of the radius either answer is right (the chord grazes the surface).
        if inside && closest < 0.999 {
            prop_assert!(w.wraps(), "closest approach {closest} through the unit sphere but no wrap");
        } else if !inside || closest > 1.001 {
            prop_assert!(!w.wraps(), "closest approach {closest} (t = {t}) outside the unit sphere but wrapped");
        }
        if w.wraps() {
            for (r, p) in [(w.r1, p1), (w.r2, p2)] {
                prop_assert!((r.norm() - 1.0).abs() < 1e-9);
                prop_assert!((r - p).dot(&r).abs() < 1e-9, "tangent at {:?}", r);
            }
            prop_assert!(total(p1, p2, w.r1, w.r2, w.surface_length_m) >= d.norm() - 1e-12);
        }
    }

    #[test]
    fn cylinder_wraps_touch_the_surface_and_are_longer_than_the_chord(p1 in point(), p2 in point()) {
        let w = wrap_cylinder(p1, p2, 1.0, 20.0, Quadrant::All, true);
        if w.status == WrapStatus::Mandatory {
            for r in [w.r1, w.r2] {
                prop_assert!(((r[0] * r[0] + r[1] * r[1]).sqrt() - 1.0).abs() < 1e-9);
            }
            prop_assert!(total(p1, p2, w.r1, w.r2, w.surface_length_m) >= (p2 - p1).norm() - 1e-12);
        } else {
            prop_assert!(w.status == WrapStatus::NoWrap || w.status == WrapStatus::InsideRadius);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn ellipsoid_wraps_touch_the_surface_and_are_longer_than_the_chord(p1 in point(), p2 in point()) {
        let radii = V3::new(1.0, 0.8, 1.2);
        let w = wrap_ellipsoid(p1, p2, radii, Quadrant::All, WrapMethod::Hybrid);
        if w.wraps() {
            for r in [w.r1, w.r2] {
                prop_assert!((r.component_div(&radii).norm() - 1.0).abs() < 1e-3, "{:?}", r);
            }
            prop_assert!(total(p1, p2, w.r1, w.r2, w.surface_length_m) >= (p2 - p1).norm() - 1e-9);
        }
    }
}

/// The case proptest found in CI: the chord passes 0.99982 of the radius from the
/// centre, so it does cut the sphere, and the wrap must be tangent like any other.
#[test]
fn a_chord_grazing_the_sphere_wraps_tangentially() {
    let p1 = V3::new(1.2517466590827153, -2.4197933559554823, -0.9587003914153478);
    let p2 = V3::new(-1.1820627377486785, 3.6747760766675572, -0.9716240025385043);
    let w = wrap_sphere(p1, p2, 1.0, Quadrant::All);
    assert!(w.wraps());
    for (r, p) in [(w.r1, p1), (w.r2, p2)] {
        assert!((r.norm() - 1.0).abs() < 1e-9, "{r:?}");
        assert!((r - p).dot(&r).abs() < 1e-9, "tangent at {r:?}");
    }
    assert!(total(p1, p2, w.r1, w.r2, w.surface_length_m) >= (p2 - p1).norm() - 1e-12);
}
