//! Wrapped muscle paths in the engine: derivatives against central
//! differences of the engine's own length (sphere wraps: B by the envelope
//! theorem; cylinders and several wraps: B by central differences; H_m in
//! both cases), contact is real at the tested poses, and evaluation stays
//! allocation-free.
#[path = "support/counting_alloc.rs"]
mod counting_alloc;
#[path = "support/packed.rs"]
mod packed;

#[global_allocator]
static GLOBAL: counting_alloc::Counting = counting_alloc::Counting;

use armstiff::model::default::default_model;
use armstiff::model::Model;
use serde_json::json;

/// A planar two-link arm (shoulder `sh` on ground, elbow `el` on `upper`),
/// triceps-like paths from the ground behind the elbow to the forearm over
/// a sphere, a cylinder, and both, each surface centred at the elbow.
fn model() -> Model {
    let params = serde_json::to_value(&default_model().spec.muscles[0].params).unwrap();
    let body = |n: &str| json!({"name": n, "mass_kg": 1.5, "com_m": [0.0, -0.15, 0.0], "inertia_kg_m2": [0.01, 0.002, 0.01, 0.0, 0.0, 0.0]});
    let path = || json!([{"body": "thorax", "location_m": [-0.03, -0.05, 0.005]}, {"body": "fore", "location_m": [-0.035, -0.02, 0.003]}]);
    let v = json!({
        "name": "wrap test", "ground": "thorax", "gravity_m_s2": [0.0, -9.81, 0.0],
        "subject": {"height_m": 1.75, "mass_kg": 70.0},
        "bodies": [body("upper"), body("fore")],
        "joints": [
            {"name": "shoulder", "parent": "thorax", "child": "upper", "transforms": [{"type": "rotation", "axis": [0.0, 0.0, 1.0], "coordinate": "sh"}]},
            {"name": "elbow", "parent": "upper", "child": "fore", "parent_frame": {"translation_m": [0.0, -0.3, 0.0]},
             "transforms": [{"type": "rotation", "axis": [0.0, 0.0, 1.0], "coordinate": "el"}]}
        ],
        "coordinates": [
            {"name": "sh", "kind": "revolute", "min": -1.0, "max": 1.0, "default": 0.0},
            {"name": "el", "kind": "revolute", "min": 0.0, "max": 2.5, "default": 0.5}
        ],
        "wrap_objects": [
            {"name": "ball", "body": "upper", "frame": {"translation_m": [0.0, -0.3, 0.0]}, "shape": {"sphere": {"radius_m": 0.03}}},
            {"name": "drum", "body": "upper", "frame": {"translation_m": [0.0, -0.3, 0.0], "rotation_xyz_rad": [0.0, 0.0, 0.3]},
             "shape": {"cylinder": {"radius_m": 0.03, "length_m": 0.1}}}
        ],
        "muscles": [
            {"name": "over_ball", "params": params, "path": path(), "wraps": [{"wrap_object": "ball"}]},
            {"name": "over_drum", "params": params, "path": path(), "wraps": [{"wrap_object": "drum"}]},
            {"name": "over_both", "params": params, "path": path(), "wraps": [{"wrap_object": "drum"}, {"wrap_object": "ball", "points": [0, 1]}]},
            {"name": "straight", "params": params, "path": path()}
        ]
    });
    Model::from_json_str(&v.to_string()).unwrap_or_else(|e| panic!("{e}"))
}

const POSES: [[f64; 2]; 4] = [[-0.2, 0.4], [0.1, 1.0], [0.2, 1.5], [-0.1, 0.7]];

fn lengths(m: &Model, q: &[f64]) -> Vec<f64> {
    let mut ws = m.workspace();
    m.evaluate_lengths(q, &mut ws).unwrap();
    ws.lengths.iter().copied().collect()
}

#[test]
fn the_wrapped_paths_touch_their_surfaces_at_the_test_poses() {
    let m = model();
    let mut ws = m.workspace();
    for q in POSES {
        for mi in 0..3 {
            let path = m.current_path(mi, &q, &mut ws).unwrap();
            assert!(path.iter().any(|(_, w)| w.is_some()), "{} does not wrap at {q:?}", m.muscles[mi].name);
        }
        m.evaluate_lengths(&q, &mut ws).unwrap();
        // A wrapped path is longer than the straight one.
        for mi in 0..3 {
            assert!(ws.lengths[mi] > ws.lengths[3] + 1e-5, "{} at {q:?}", m.muscles[mi].name);
        }
    }
    assert!(m.muscles[0].envelope_b && !m.muscles[1].envelope_b && !m.muscles[2].envelope_b);
}

#[test]
fn wrapped_b_matches_central_differences_of_the_length() {
    let m = model();
    let mut ws = m.workspace();
    let h = 1e-6;
    let mut worst = [0.0f64; 4];
    for q in POSES {
        m.evaluate(&q, &mut ws).unwrap();
        for j in 0..2 {
            let (mut qp, mut qm) = (q, q);
            qp[j] += h;
            qm[j] -= h;
            let (lp, lm) = (lengths(&m, &qp), lengths(&m, &qm));
            for mi in 0..4 {
                let fd = (lp[mi] - lm[mi]) / (2.0 * h);
                worst[mi] = worst[mi].max((ws.b[(mi, j)] - fd).abs());
            }
        }
    }
    eprintln!("worst |B − FD| (m/rad): {worst:?}");
    // Envelope theorem (exact) for the sphere; OpenSim's h = 1e-4 stencil for the others.
    assert!(worst[0] < 1e-8, "{worst:?}");
    assert!(worst[1] < 1e-6 && worst[2] < 1e-6, "{worst:?}");
    assert!(worst[3] < 1e-8, "{worst:?}");
}

#[test]
fn wrapped_hessians_match_second_differences_of_the_length() {
    let m = model();
    let mut ws = m.workspace();
    // Not the engine's step (1e-4), so the comparison is not with itself.
    let h = 3e-4;
    let mut worst = [0.0f64; 4];
    for q in POSES {
        m.evaluate(&q, &mut ws).unwrap();
        let l0 = lengths(&m, &q);
        for i in 0..2 {
            for j in 0..2 {
                let at = |si: f64, sj: f64| {
                    let mut qq = q;
                    qq[i] += si * h;
                    qq[j] += sj * h;
                    lengths(&m, &qq)
                };
                let fd: Vec<f64> = if i == j {
                    let (p, n) = (at(1.0, 0.0), at(-1.0, 0.0));
                    (0..4).map(|k| (p[k] - 2.0 * l0[k] + n[k]) / (h * h)).collect()
                } else {
                    let (pp, pm, mp, mm) = (at(1.0, 1.0), at(1.0, -1.0), at(-1.0, 1.0), at(-1.0, -1.0));
                    (0..4).map(|k| (pp[k] - pm[k] - mp[k] + mm[k]) / (4.0 * h * h)).collect()
                };
                for k in 0..4 {
                    let hk = &ws.length_hessians[k];
                    assert_eq!(hk[(i, j)], hk[(j, i)], "H_{k} symmetric");
                    worst[k] = worst[k].max((hk[(i, j)] - fd[k]).abs());
                }
            }
        }
    }
    eprintln!("worst |H − FD²| (m/rad²): {worst:?}");
    assert!(worst.iter().all(|&w| w < 1e-4), "{worst:?}");
}

/// Wrapped paths (envelope B, difference B and H_m) and a straight one, packed.
#[test]
fn packed_hessians_of_wrapped_paths_are_the_dense_blocks_bit_for_bit() {
    let m = model();
    for q in POSES {
        packed::assert_packed_matches_dense(&m, &q);
    }
}

#[test]
fn evaluating_wrapped_paths_does_not_allocate() {
    let m = model();
    // Dense and packed H_m (the packed form takes the wrapped paths' dense scratch out and back).
    for mut ws in [m.workspace(), m.packed_workspace()] {
        m.evaluate(&POSES[0], &mut ws).unwrap();
        let (n, bytes) = counting_alloc::count(|| {
            for q in POSES {
                m.evaluate(&q, &mut ws).unwrap();
                m.evaluate_lengths(&q, &mut ws).unwrap();
                m.evaluate_muscles(&q, &mut ws).unwrap();
            }
        });
        assert_eq!((n, bytes), (0, 0), "allocations on the per-step path");
    }
}

#[test]
fn wrap_json_round_trips() {
    let m = model();
    let back = Model::from_json_str(&m.to_json()).unwrap();
    assert_eq!(back.spec, m.spec);
    assert_eq!(back.muscles[2].wraps, m.muscles[2].wraps);
}
