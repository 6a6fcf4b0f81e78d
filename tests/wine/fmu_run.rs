//! A minimal FMI 2.0 / 3.0 co-simulation importer, built with plain `rustc` for Linux and for
//! Windows, so that an FMU's Windows DLL under wine can be compared with its Linux library
//! (tests/python/test_fmu_windows.py). It reads a plan of Float64 inputs per step, runs the
//! binary, and writes its Float64, Int32 and Boolean outputs after each step, in that order, as
//! raw little-endian f64 (integers and booleans are exact in f64).
//!
//! Both builds parse the plan's decimal numbers with Rust's own (correctly rounded) parser, so
//! they feed the FMU bit-identical inputs whatever their C libraries do.
//!
//! Plan (text, whitespace-separated):
//! ```text
//! h <step size in s>
//! in <number of values> <value reference>... ;
//! out <number of values> <value reference>... ;     (Float64 outputs)
//! iout <number of values> <value reference>... ;    (Int32 outputs)
//! bout <number of values> <value reference>... ;    (Boolean outputs)
//! steps <N>
//! <N lines, each with the input values of one step>
//! ```
//! For FMI 2.0 every value reference is one value; for FMI 3.0 a reference names a whole array,
//! and the number of values is the sum of the arrays' sizes.
use std::ffi::{c_char, c_void, CStr, CString};
use std::io::Write;

type C = *mut c_void;

#[repr(C)]
struct Callbacks2 {
    logger: Option<unsafe extern "C" fn(C, *const c_char, i32, *const c_char, *const c_char, *const c_char)>,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> C>,
    free: Option<unsafe extern "C" fn(C)>,
    step_finished: *const c_void,
    environment: C,
}

// The FMU logs every message as the format "%s" with the text as its one variadic argument.
// Stable Rust cannot define a C-variadic function, but on x86-64 (System V and Windows alike) a
// pointer passed as the first variadic argument sits where a sixth fixed argument would.
unsafe extern "C" fn logger2(_: C, _: *const c_char, status: i32, _: *const c_char, format: *const c_char, text: *const c_char) {
    let format = unsafe { CStr::from_ptr(format) };
    let msg = if format.to_bytes() == b"%s" { unsafe { CStr::from_ptr(text) } } else { format };
    eprintln!("FMU (status {status}): {}", msg.to_string_lossy());
}

unsafe extern "C" fn logger3(_: C, status: i32, _: *const c_char, msg: *const c_char) {
    eprintln!("FMU (status {status}): {}", unsafe { CStr::from_ptr(msg) }.to_string_lossy());
}

extern "C" {
    fn calloc(n: usize, size: usize) -> C;
    fn free(p: C);
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> C {
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn release(p: C) {
    unsafe { free(p) }
}

#[cfg(unix)]
mod dl {
    use std::ffi::{c_char, c_int, c_void};
    extern "C" {
        fn dlopen(file: *const c_char, flags: c_int) -> *mut c_void;
        fn dlsym(lib: *mut c_void, name: *const c_char) -> *mut c_void;
    }
    pub unsafe fn open(path: *const c_char) -> *mut c_void {
        unsafe { dlopen(path, 2) } // RTLD_NOW
    }
    pub unsafe fn sym(lib: *mut c_void, name: *const c_char) -> *mut c_void {
        unsafe { dlsym(lib, name) }
    }
}

#[cfg(windows)]
mod dl {
    use std::ffi::{c_char, c_void};
    #[link(name = "kernel32")]
    extern "system" {
        fn LoadLibraryA(file: *const c_char) -> *mut c_void;
        fn GetProcAddress(lib: *mut c_void, name: *const c_char) -> *mut c_void;
    }
    pub unsafe fn open(path: *const c_char) -> *mut c_void {
        unsafe { LoadLibraryA(path) }
    }
    pub unsafe fn sym(lib: *mut c_void, name: *const c_char) -> *mut c_void {
        unsafe { GetProcAddress(lib, name) }
    }
}

macro_rules! func {
    ($lib:expr, $name:literal, $ty:ty) => {{
        let p = unsafe { dl::sym($lib, concat!($name, "\0").as_ptr().cast()) };
        if p.is_null() {
            return Err(format!("{} not found in the library", $name));
        }
        unsafe { std::mem::transmute::<*mut c_void, $ty>(p) }
    }};
}

fn ok(what: &str, status: i32) -> Result<(), String> {
    if status == 0 { Ok(()) } else { Err(format!("{what} returned status {status}")) }
}

struct Plan {
    h: f64,
    n_in: usize,
    in_vrs: Vec<u32>,
    n_out: usize,
    out_vrs: Vec<u32>,
    n_int: usize,
    int_vrs: Vec<u32>,
    n_bool: usize,
    bool_vrs: Vec<u32>,
    rows: Vec<Vec<f64>>,
}

struct Words<'a>(std::str::SplitWhitespace<'a>);

impl<'a> Words<'a> {
    fn next(&mut self, what: &str) -> Result<&'a str, String> {
        self.0.next().ok_or_else(|| format!("plan: {what} is missing"))
    }
    fn keyword(&mut self, k: &str) -> Result<(), String> {
        let w = self.next(k)?;
        if w == k { Ok(()) } else { Err(format!("plan: expected `{k}`, found `{w}`")) }
    }
    fn num(&mut self, what: &str) -> Result<f64, String> {
        let w = self.next(what)?;
        w.parse().map_err(|e| format!("plan: {what} `{w}` is not a number ({e})"))
    }
    fn count(&mut self, what: &str) -> Result<usize, String> {
        let w = self.next(what)?;
        w.parse().map_err(|e| format!("plan: {what} `{w}` is not a count ({e})"))
    }
    /// `k <number of values> <value reference>... ;`
    fn refs(&mut self, k: &str) -> Result<(usize, Vec<u32>), String> {
        self.keyword(k)?;
        let n = self.count(k)?;
        let mut vrs = Vec::new();
        loop {
            let w = self.next(k)?;
            if w == ";" {
                return Ok((n, vrs));
            }
            vrs.push(w.parse().map_err(|e| format!("plan: `{w}` is not a value reference ({e})"))?);
        }
    }
}

fn read_plan(text: &str) -> Result<Plan, String> {
    let mut w = Words(text.split_whitespace());
    w.keyword("h")?;
    let h = w.num("h")?;
    let (n_in, in_vrs) = w.refs("in")?;
    let (n_out, out_vrs) = w.refs("out")?;
    let (n_int, int_vrs) = w.refs("iout")?;
    let (n_bool, bool_vrs) = w.refs("bout")?;
    w.keyword("steps")?;
    let steps = w.count("steps")?;
    let mut rows = Vec::with_capacity(steps);
    for _ in 0..steps {
        rows.push((0..n_in).map(|_| w.num("an input value")).collect::<Result<Vec<_>, _>>()?);
    }
    Ok(Plan { h, n_in, in_vrs, n_out, out_vrs, n_int, int_vrs, n_bool, bool_vrs, rows })
}

fn run2(lib: C, resource: &str, guid: &str, plan: &Plan, out: &mut Vec<f64>) -> Result<(), String> {
    let instantiate = func!(lib, "fmi2Instantiate",
        unsafe extern "C" fn(*const c_char, i32, *const c_char, *const c_char, *const Callbacks2, i32, i32) -> C);
    let setup = func!(lib, "fmi2SetupExperiment", unsafe extern "C" fn(C, i32, f64, f64, i32, f64) -> i32);
    let enter = func!(lib, "fmi2EnterInitializationMode", unsafe extern "C" fn(C) -> i32);
    let exit = func!(lib, "fmi2ExitInitializationMode", unsafe extern "C" fn(C) -> i32);
    let set_real = func!(lib, "fmi2SetReal", unsafe extern "C" fn(C, *const u32, usize, *const f64) -> i32);
    let get_real = func!(lib, "fmi2GetReal", unsafe extern "C" fn(C, *const u32, usize, *mut f64) -> i32);
    let get_integer = func!(lib, "fmi2GetInteger", unsafe extern "C" fn(C, *const u32, usize, *mut i32) -> i32);
    let get_boolean = func!(lib, "fmi2GetBoolean", unsafe extern "C" fn(C, *const u32, usize, *mut i32) -> i32);
    let do_step = func!(lib, "fmi2DoStep", unsafe extern "C" fn(C, f64, f64, i32) -> i32);
    let terminate = func!(lib, "fmi2Terminate", unsafe extern "C" fn(C) -> i32);
    let free_instance = func!(lib, "fmi2FreeInstance", unsafe extern "C" fn(C));
    if plan.n_in != plan.in_vrs.len()
        || plan.n_out != plan.out_vrs.len()
        || plan.n_int != plan.int_vrs.len()
        || plan.n_bool != plan.bool_vrs.len()
    {
        return Err("plan: FMI 2.0 has one value per value reference".into());
    }
    let callbacks = Callbacks2 {
        logger: Some(logger2),
        allocate: Some(allocate),
        free: Some(release),
        step_finished: std::ptr::null(),
        environment: std::ptr::null_mut(),
    };
    let name = CString::new("wine_check").unwrap();
    let guid = CString::new(guid).map_err(|e| e.to_string())?;
    let uri = CString::new(resource).map_err(|e| e.to_string())?;
    let c = unsafe { instantiate(name.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), &callbacks, 0, 0) };
    if c.is_null() {
        return Err("fmi2Instantiate returned NULL".into());
    }
    let stop = plan.h * plan.rows.len() as f64;
    ok("fmi2SetupExperiment", unsafe { setup(c, 0, 0.0, 0.0, 1, stop) })?;
    ok("fmi2EnterInitializationMode", unsafe { enter(c) })?;
    ok("fmi2ExitInitializationMode", unsafe { exit(c) })?;
    let mut y = vec![0.0; plan.n_out];
    let mut ints = vec![0i32; plan.n_int];
    let mut bools = vec![0i32; plan.n_bool];
    for (k, u) in plan.rows.iter().enumerate() {
        ok("fmi2SetReal", unsafe { set_real(c, plan.in_vrs.as_ptr(), plan.in_vrs.len(), u.as_ptr()) })?;
        ok(&format!("fmi2DoStep {k}"), unsafe { do_step(c, k as f64 * plan.h, plan.h, 1) })?;
        ok("fmi2GetReal", unsafe { get_real(c, plan.out_vrs.as_ptr(), plan.out_vrs.len(), y.as_mut_ptr()) })?;
        ok("fmi2GetInteger", unsafe { get_integer(c, plan.int_vrs.as_ptr(), plan.int_vrs.len(), ints.as_mut_ptr()) })?;
        ok("fmi2GetBoolean", unsafe { get_boolean(c, plan.bool_vrs.as_ptr(), plan.bool_vrs.len(), bools.as_mut_ptr()) })?;
        out.extend_from_slice(&y);
        out.extend(ints.iter().chain(&bools).map(|&i| f64::from(i)));
    }
    ok("fmi2Terminate", unsafe { terminate(c) })?;
    unsafe { free_instance(c) };
    Ok(())
}

type Log3 = unsafe extern "C" fn(C, i32, *const c_char, *const c_char);

fn run3(lib: C, resource: &str, token: &str, plan: &Plan, out: &mut Vec<f64>) -> Result<(), String> {
    let instantiate = func!(lib, "fmi3InstantiateCoSimulation",
        unsafe extern "C" fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, *const u32, usize, C, Option<Log3>, *const c_void) -> C);
    let enter = func!(lib, "fmi3EnterInitializationMode", unsafe extern "C" fn(C, bool, f64, f64, bool, f64) -> i32);
    let exit = func!(lib, "fmi3ExitInitializationMode", unsafe extern "C" fn(C) -> i32);
    let set = func!(lib, "fmi3SetFloat64", unsafe extern "C" fn(C, *const u32, usize, *const f64, usize) -> i32);
    let get = func!(lib, "fmi3GetFloat64", unsafe extern "C" fn(C, *const u32, usize, *mut f64, usize) -> i32);
    let get_int32 = func!(lib, "fmi3GetInt32", unsafe extern "C" fn(C, *const u32, usize, *mut i32, usize) -> i32);
    let get_boolean = func!(lib, "fmi3GetBoolean", unsafe extern "C" fn(C, *const u32, usize, *mut bool, usize) -> i32);
    let do_step = func!(lib, "fmi3DoStep",
        unsafe extern "C" fn(C, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> i32);
    let terminate = func!(lib, "fmi3Terminate", unsafe extern "C" fn(C) -> i32);
    let free_instance = func!(lib, "fmi3FreeInstance", unsafe extern "C" fn(C));
    let name = CString::new("wine_check").unwrap();
    let token = CString::new(token).map_err(|e| e.to_string())?;
    let path = CString::new(resource).map_err(|e| e.to_string())?;
    let c = unsafe {
        instantiate(name.as_ptr(), token.as_ptr(), path.as_ptr(), false, true, false, false,
            std::ptr::null(), 0, std::ptr::null_mut(), Some(logger3), std::ptr::null())
    };
    if c.is_null() {
        return Err("fmi3InstantiateCoSimulation returned NULL".into());
    }
    let stop = plan.h * plan.rows.len() as f64;
    ok("fmi3EnterInitializationMode", unsafe { enter(c, false, 0.0, 0.0, true, stop) })?;
    ok("fmi3ExitInitializationMode", unsafe { exit(c) })?;
    let mut y = vec![0.0; plan.n_out];
    let mut ints = vec![0i32; plan.n_int];
    let mut bools = vec![false; plan.n_bool];
    let (mut event, mut terminate_now, mut early) = (false, false, false);
    let mut last = 0.0;
    for (k, u) in plan.rows.iter().enumerate() {
        ok("fmi3SetFloat64", unsafe { set(c, plan.in_vrs.as_ptr(), plan.in_vrs.len(), u.as_ptr(), u.len()) })?;
        let status = unsafe {
            do_step(c, k as f64 * plan.h, plan.h, true, &mut event, &mut terminate_now, &mut early, &mut last)
        };
        ok(&format!("fmi3DoStep {k}"), status)?;
        ok("fmi3GetFloat64", unsafe { get(c, plan.out_vrs.as_ptr(), plan.out_vrs.len(), y.as_mut_ptr(), y.len()) })?;
        ok("fmi3GetInt32", unsafe { get_int32(c, plan.int_vrs.as_ptr(), plan.int_vrs.len(), ints.as_mut_ptr(), ints.len()) })?;
        ok("fmi3GetBoolean", unsafe { get_boolean(c, plan.bool_vrs.as_ptr(), plan.bool_vrs.len(), bools.as_mut_ptr(), bools.len()) })?;
        out.extend_from_slice(&y);
        out.extend(ints.iter().map(|&i| f64::from(i)).chain(bools.iter().map(|&b| f64::from(u8::from(b)))));
    }
    ok("fmi3Terminate", unsafe { terminate(c) })?;
    unsafe { free_instance(c) };
    Ok(())
}

fn run(args: &[String]) -> Result<(), String> {
    let [_, version, lib_path, resource, token, plan_path, out_path] = args else {
        return Err(format!(
            "usage: {} <2|3> <binary> <resource URI (2) or path (3)> <guid or token> <plan> <output.f64>",
            args.first().map_or("fmu_run", |s| s.as_str())
        ));
    };
    let plan = read_plan(&std::fs::read_to_string(plan_path).map_err(|e| format!("{plan_path}: {e}"))?)?;
    let path = CString::new(lib_path.as_str()).map_err(|e| e.to_string())?;
    let lib = unsafe { dl::open(path.as_ptr()) };
    if lib.is_null() {
        return Err(format!("cannot load {lib_path}"));
    }
    let mut out = Vec::with_capacity(plan.rows.len() * (plan.n_out + plan.n_int + plan.n_bool));
    match version.as_str() {
        "2" => run2(lib, resource, token, &plan, &mut out)?,
        "3" => run3(lib, resource, token, &plan, &mut out)?,
        v => return Err(format!("FMI version `{v}`: expected 2 or 3")),
    }
    let bytes: Vec<u8> = out.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::File::create(out_path)
        .and_then(|mut f| f.write_all(&bytes))
        .map_err(|e| format!("{out_path}: {e}"))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Err(e) = run(&args) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
