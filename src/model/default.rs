//! The default arm model (seed 001: 15 coordinates, 15 marker coordinates, 39
//! muscles), embedded at compile time from `resources/default_arm.json`, which
//! `tools/make_default_model.py` generates from DAS4 geometry, de Leva (1996)
//! inertia and seed 001 Table C (see the README section "The default arm model").
use super::compile::Model;
use std::sync::OnceLock;

/// The default model file, JSON (SI units).
pub const DEFAULT_MODEL_JSON: &str = include_str!("../../resources/default_arm.json");

/// The default model, parsed and validated once per process.
///
/// The embedded file is fixed at compile time and `tests/default_model_*.rs`
/// load it through this function, so a file that failed validation could not
/// pass the test suite; the `expect` below can only fire on a build whose
/// tests fail.
pub fn default_model() -> Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL
        .get_or_init(|| Model::from_json_str(DEFAULT_MODEL_JSON).expect("resources/default_arm.json is valid (tests/default_model_*.rs)"))
        .clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_model_has_the_seed_dimensions() {
        let m = default_model();
        assert_eq!((m.nq(), m.ny(), m.nm()), (15, 15, 39));
    }
}
