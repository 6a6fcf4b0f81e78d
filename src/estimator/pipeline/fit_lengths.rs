//! Consistency of a model's muscle paths with its muscle parameters.
//!
//! Table C of seed 001 gives each muscle's tendon and optimal fascicle lengths
//! from the subject's anatomy. A model whose path geometry is much shorter or
//! longer than that anatomy leaves muscles with no force equilibrium (path
//! shorter than tendon + shortest fascicle) or beyond the fascicle range: the
//! default arm model does so for teres_major and trapezius_lower (paths of
//! 6.6 and 9.4 cm at the default pose against 16 and 24 cm of tendon + L₀) and
//! levator_scapulae and palmaris_longus (too long) along the default trial.
//!
//! Fix, as OpenSim scales muscle lengths with a model: a muscle whose fascicle
//! at the model's default pose would lie outside [`FASCICLE_RANGE`] (in L₀)
//! gets its tendon and optimal fascicle lengths (and x_path) scaled by one
//! factor s, keeping their ratio, so that its fascicle lies on the nearest end
//! ℓ of that range there: s = x(q₀) / (L_T + ℓ L₀ cos α) (the smallest change
//! that makes the muscle usable, leaving it room to lengthen or shorten along
//! a movement). Every other muscle keeps its Table C lengths.
use crate::model::Model;

/// Fascicle lengths at the default pose (in L₀) accepted without scaling: the
/// ascending and descending limbs of the force–length curve where the
/// Virtual Muscle model still develops a usable force (Brown, Cheng & Loeb 1996).
pub const FASCICLE_RANGE: (f64, f64) = (0.5, 1.5);

/// Scales the muscle lengths of `model` in place (compiled muscles and the file);
/// returns s per muscle (1 where unchanged).
pub(super) fn fit_muscle_lengths(model: &mut Model) -> Vec<f64> {
    let nm = model.nm();
    let mut ws = model.workspace();
    let q0 = model.default_q();
    let mut scales = vec![1.0; nm];
    if model.evaluate_lengths(&q0, &mut ws).is_err() {
        return scales;
    }
    for (m, s) in scales.iter_mut().enumerate() {
        let p = &model.muscles[m].params;
        let x = ws.lengths[m];
        let fascicle_cos = p.optimal_fascicle_length_m * p.pennation_rad.cos();
        if !(x.is_finite() && x > 0.0 && fascicle_cos > 0.0) {
            continue;
        }
        let rel = (x - p.tendon_length_m) / fascicle_cos;
        let target = rel.clamp(FASCICLE_RANGE.0, FASCICLE_RANGE.1);
        if target != rel {
            *s = x / (p.tendon_length_m + target * fascicle_cos);
        }
    }
    for (m, &s) in scales.iter().enumerate() {
        if s != 1.0 {
            for p in [&mut model.muscles[m].params, &mut model.spec.muscles[m].params] {
                p.tendon_length_m *= s;
                p.optimal_fascicle_length_m *= s;
                p.x_path_m *= s;
            }
        }
    }
    scales
}
