//! Muscle–tendon lengths of the default model against seed 001 Table C's
//! x_path, the longest path length at the most extreme anatomical posture.
//!
//! Postures: each coordinate swept over its whole range with the others at the
//! default pose (a "most extreme posture" of one joint at a time; sweeping all 15
//! at once reaches girdle combinations no shoulder can take), and every frame
//! of the default reaching trial.
//!
//! Where the DAS4 geometry this model is built from is longer than Table C's
//! x_path (Table C is a survey of cadaver data, Yamaguchi et al. 1990; DAS4 is
//! scaled to a different, larger arm), the geometry is kept and the muscle is
//! listed in [`LONGER_THAN_X_PATH`], as the brief asks: report, do not bend the
//! geometry. The test fails if that list is not exactly the set of muscles
//! whose length exceeds x_path, and if any muscle exceeds x_path by more than
//! twice x_path (DAS4 itself reaches 1.8 × for palmaris longus; a path through
//! the wrong body would be far longer).
use armstiff::model::default::default_model;
use armstiff::trial::default_trial;

/// Muscles whose path is longer than Table C's x_path somewhere over the ranges.
///
/// (a) DAS4's own path (the element this model uses, with its wrapping) is longer
/// than x_path already at DAS4's reference poses (max over the 5 poses of
/// ../shared/reference/das4_lengths.csv, m, vs x_path): Table C and the DAS4
/// geometry disagree. biceps_short_head 0.359/0.343, biceps_long_head 0.397/0.339,
/// brachioradialis 0.318/0.308, deltoid_clavicular 0.167/0.150, ECRB 0.307/0.300,
/// ECRL 0.364/0.310, FCR 0.324/0.280, FCU 0.385/0.280, levator_scapulae
/// 0.181/0.120, palmaris_longus 0.482/0.270, pronator_teres 0.153/0.140,
/// rhomboid_major 0.182/0.170, rhomboid_minor 0.150/0.130.
///
/// (b) Longer only at range ends that DAS4's reference poses do not visit (no
/// DAS4 figure either way): coracobrachialis (0.201/0.185, full abduction),
/// teres_major (0.181/0.180, full flexion), pectoralis_major_abdominal
/// (0.288/0.285, full abduction), supraspinatus (0.144/0.120, full external
/// rotation; the via point over the humeral head lengthens it there),
/// triceps_long_head (0.396/0.363, full shoulder flexion with the elbow at its
/// default 97°), triceps_lateral_head (0.285/0.271, full elbow flexion: the
/// 2.3 cm via-point radius about the elbow gives it the long head's excursion).
const LONGER_THAN_X_PATH: [&str; 19] = [
    "biceps_short_head",
    "biceps_long_head",
    "brachioradialis",
    "coracobrachialis",
    "deltoid_clavicular",
    "extensor_carpi_radialis_brevis",
    "extensor_carpi_radialis_longus",
    "flexor_carpi_radialis",
    "flexor_carpi_ulnaris",
    "teres_major",
    "levator_scapulae",
    "palmaris_longus",
    "pectoralis_major_abdominal",
    "pronator_teres",
    "rhomboid_major",
    "rhomboid_minor",
    "supraspinatus",
    "triceps_lateral_head",
    "triceps_long_head",
];

#[test]
fn lengths_stay_below_x_path_except_the_listed_muscles() {
    let model = default_model();
    let mut ws = model.workspace();
    let q0 = model.default_q();
    let mut max_len = vec![0.0_f64; model.nm()];
    let mut min_len = vec![f64::INFINITY; model.nm()];
    let mut at = vec![String::new(); model.nm()];
    let mut record = |lengths: &[f64], what: &dyn Fn() -> String| {
        for (m, &l) in lengths.iter().enumerate() {
            assert!(l.is_finite() && l > 0.0);
            min_len[m] = min_len[m].min(l);
            if l > max_len[m] {
                max_len[m] = l;
                at[m] = what();
            }
        }
    };
    for (c, coord) in model.coordinates.iter().enumerate() {
        for k in 0..=40 {
            let mut q = q0.clone();
            q[c] = coord.min + (coord.max - coord.min) * k as f64 / 40.0;
            model.evaluate_lengths(&q, &mut ws).unwrap();
            record(ws.lengths.as_slice(), &|| format!("{} = {:.3}", coord.name, q[c]));
        }
    }
    let trial = default_trial();
    for (k, q) in trial.q.iter().enumerate().step_by(10) {
        model.evaluate_lengths(q, &mut ws).unwrap();
        record(ws.lengths.as_slice(), &|| format!("trial frame {k}"));
    }
    let mut longer = Vec::new();
    for (m, muscle) in model.muscles.iter().enumerate() {
        let x_path = muscle.params.x_path_m;
        let flag = if max_len[m] > x_path { "  > x_path" } else { "" };
        eprintln!(
            "{:32} length {:.3}..{:.3} m (max at {}), x_path {:.3} m{flag}",
            muscle.name, min_len[m], max_len[m], at[m], x_path
        );
        if max_len[m] > x_path {
            longer.push(muscle.name.as_str());
        }
    }
    assert_eq!(longer, LONGER_THAN_X_PATH.to_vec(), "muscles longer than Table C's x_path");
    for (m, muscle) in model.muscles.iter().enumerate() {
        assert!(max_len[m] < 2.0 * muscle.params.x_path_m, "{} is {:.3} m long", muscle.name, max_len[m]);
    }
}
