//! Path lengths of imported OpenSim models (OpenSim-faithful wrapping):
//! all six arm26 muscles, and all 164 DAS4 elements, at one pose.
use armstiff::osim::{muscle_length, read_osim, ImportOptions, PathWorkspace};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;

fn shared() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/models");
    d.is_dir().then_some(d)
}

fn bench(c: &mut Criterion) {
    let Some(dir) = shared() else {
        eprintln!("skipped: ../shared/models not found");
        return;
    };
    for (file, label) in [("arm26.osim", "arm26: 6 muscle lengths"), ("das4_v4.osim", "das4: 164 element lengths")] {
        let (m, _) = read_osim(dir.join(file), ImportOptions { allow_unsupported: true }).expect("model imports");
        let mut q = m.default_q();
        if let Some(i) = m.coordinate_index("r_shoulder_elev") {
            q[i] = 1.2;
        }
        let mut ws = PathWorkspace::new();
        c.bench_function(label, |b| {
            b.iter(|| {
                let mut total = 0.0;
                for i in 0..m.muscles.len() {
                    total += muscle_length(&m, i, black_box(&q), &mut ws).length_m;
                }
                total
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
