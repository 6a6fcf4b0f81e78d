//! Prints the wrapped path of one muscle of an .osim model at a pose:
//! `cargo run --example osim_path -- MODEL.osim MUSCLE coord=deg,...`
use armstiff::osim::{path::current_path, muscle_length, read_osim, ImportOptions, PathWorkspace};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        return Err("usage: osim_path MODEL.osim MUSCLE [coord=deg,...]".into());
    }
    let (m, _) = read_osim(&args[1], ImportOptions { allow_unsupported: true })?;
    let mi = m.muscle_index(&args[2]).ok_or("unknown muscle")?;
    let mut q = m.default_q();
    if let Some(p) = args.get(3) {
        for kv in p.split(',') {
            let (k, v) = kv.split_once('=').ok_or("pose: name=deg")?;
            let i = m.coordinate_index(k).ok_or("unknown coordinate")?;
            q[i] = v.parse::<f64>()?.to_radians();
        }
    }
    let mut ws = PathWorkspace::new();
    println!("L {:.9}", muscle_length(&m, mi, &q, &mut ws).length_m);
    for (i, (p, w)) in current_path(&m, mi, &q, &mut ws).iter().enumerate() {
        println!("{i} {:?} [{:.6}, {:.6}, {:.6}]", w, p[0], p[1], p[2]);
    }
    Ok(())
}
