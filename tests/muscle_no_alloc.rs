//! `MuscleBank::step` allocates nothing after construction (counted by a global allocator).
//! Only allocations on the test's own thread count: the harness allocates on others.
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use armstiff::muscle::table_c::table_c;
use armstiff::muscle::{MuscleBank, MuscleOptions, MuscleParams};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTING.with(Cell::get) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn step_does_not_allocate() {
    let muscles = table_c();
    let named: Vec<(&str, &MuscleParams)> = muscles.iter().map(|(n, p)| (*n, p)).collect();
    let mut bank = MuscleBank::new_named(&named, MuscleOptions::default()).unwrap();
    let n = muscles.len();
    let mut x: Vec<f64> = muscles.iter().map(|(_, p)| p.optimal_fascicle_length_m + p.tendon_length_m).collect();
    let v = vec![0.01; n];
    let mut u = vec![0.4; n];
    u[3] = 1.2; // clamped and reported, still no allocation
    let h = 4e-4;
    bank.step(&x, &v, &u, h).unwrap();
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    for _ in 0..200 {
        for xi in x.iter_mut() {
            *xi += 0.01 * h;
        }
        let r = bank.step(&x, &v, &u, h).unwrap();
        assert_eq!(r.clamped_excitations, 1);
    }
    COUNTING.with(|c| c.set(false));
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "step allocated {} times", after - before);
    assert!(bank.force().iter().all(|f| f.is_finite() && *f > 0.0));
}
