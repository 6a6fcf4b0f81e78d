//! The checked-in `modelDescription/*.xml` must equal what the code generates.
use fmu_build::{checked_in_model_descriptions, model_description, workspace_root, PackageSpec};

#[test]
fn checked_in_model_descriptions_match_the_generated_ones() {
    let dir = workspace_root().join("modelDescription");
    for (kind, fmi, name) in checked_in_model_descriptions() {
        let (generated, _) =
            model_description(&PackageSpec::builtin(kind, fmi, Default::default())).unwrap();
        let path = dir.join(name);
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == generated,
            "{} differs from the generated modelDescription (or is missing).\n\
             Regenerate with: cargo run -p fmu_build -- --write-model-descriptions",
            path.display()
        );
    }
}
