//! Joint stiffness R = rᵀK_M r + Γ and its bounds (Piovesan & Bortoletto 2020, Eqs. 7, 10–12). The Cartesian
//! stiffness at the markers is in [`super::cartesian`].
//!
//! # Sign conventions (derivation)
//! x (m) are the muscle–tendon lengths, q the generalized coordinates (rad or m). The moment
//! arms are r = −∂x/∂q (m×k, OpenSim's convention: a muscle that shortens as q_j grows has
//! r_mj > 0). Tensions Φ ≥ 0 do virtual work −Φᵀdx = Φᵀ r dq, so the generalized muscle
//! force is τ = rᵀΦ. The restoring joint stiffness is R = −∂τ/∂q:
//!
//! ∂τ_i/∂q_j = Σ_m (∂r_mi/∂q_j) Φ_m + Σ_m r_mi ∂Φ_m/∂q_j,
//! with ∂r_mi/∂q_j = −H_m,ij (H_m = ∂²x_m/∂q∂q) and ∂Φ_m/∂q_j = K_M,m ∂x_m/∂q_j = −K_M,m r_mj
//! (a stretched muscle pulls harder, dΦ/dx = K_M), hence
//!
//! R = rᵀ K_M r + Γ,  Γ = Σ_m Φ_m H_m,  K_M = diag(γ Φ_m / x₀_m)  (Piovesan & Bortoletto 2020, Eqs. 7, 11, 12).
//!
//! Piovesan & Bortoletto 2020 writes B = ∂x/∂q = −r and T = BᵀΦ = −τ: BᵀK_M B = rᵀK_M r and dT/dq = R, the same
//! matrix. R_min and R_max are the same formula with Φ_min and Φ_max, the muscle model at
//! u = 0 and u = 1 (Piovesan & Bortoletto 2020, §2.3, Fig. 6).
use crate::model::PackedHessians;
use nalgebra::DMatrix;
use std::fmt;
use crate::finite::all_finite;

/// Bad input of the stiffness computations.
#[derive(Clone, Debug, PartialEq)]
pub enum StiffnessError {
    /// A size does not match what the assembler was built for.
    Dimension {
        /// Name of the input that is wrong.
        what: &'static str,
        /// Size the assembler was built for.
        expected: usize,
        /// Size given.
        got: usize,
    },
    /// A NaN or infinite entry (index in column-major order for matrices).
    NonFinite {
        /// Name of the input that is wrong.
        what: &'static str,
        /// Index of the bad entry (0-based; messages name it 1-based).
        index: usize,
        /// The bad value.
        value: f64,
    },
    /// x₀ must be positive (m).
    NonPositiveLength {
        /// Index of the muscle (0-based; messages name it 1-based).
        muscle: usize,
        /// The given x₀, m.
        value: f64,
    },
    /// γ must be finite and positive (dimensionless).
    BadGamma(f64),
    /// Tensions are non-negative (N).
    NegativeForce {
        /// Name of the input that is wrong.
        what: &'static str,
        /// Index of the muscle (0-based; messages name it 1-based).
        muscle: usize,
        /// The given tension, N.
        value: f64,
    },
    /// A non-zero moment arm outside the muscle's declared crossings
    /// ([`StiffnessAssembler::with_crossings`]); `what` names the input.
    OutsideCrossings {
        /// Name of the input that is wrong.
        what: &'static str,
        /// Index of the muscle (0-based; messages name it 1-based).
        muscle: usize,
        /// Index of the coordinate (0-based; messages name it 1-based).
        coordinate: usize,
        /// The moment arm there, m (dimensionless on a prismatic coordinate).
        value: f64,
    },
    /// A crossing list names a coordinate ≥ k, or repeats one.
    BadCrossings {
        /// Index of the muscle (0-based; messages name it 1-based).
        muscle: usize,
        /// The coordinate named (0-based; messages name it 1-based).
        coordinate: usize,
    },
    /// Packed Hessians need an assembler with declared crossings, the same as theirs.
    PackedLayout {
        /// Number of muscles the assembler has crossings for.
        expected_blocks: usize,
        /// Number of blocks of the packed Hessians.
        got_blocks: usize,
    },
    /// W is singular or too ill-conditioned to invert (1-norm condition number; ∞ when a pivot
    /// vanished).
    SingularJacobian {
        /// 1-norm condition number of W (∞ when a pivot vanished).
        condition: f64,
        /// Largest condition number accepted.
        limit: f64,
    },
}

impl fmt::Display for StiffnessError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StiffnessError::Dimension { what, expected, got } => {
                write!(f, "{what}: expected size {expected}, got {got}")
            }
            StiffnessError::NonFinite { what, index, value } => {
                write!(f, "{what}[{}] is not finite ({value})", index + 1)
            }
            StiffnessError::NonPositiveLength { muscle, value } => {
                write!(f, "x0[{}] must be positive, got {value} m", muscle + 1)
            }
            StiffnessError::BadGamma(g) => write!(f, "gamma must be finite and positive, got {g}"),
            StiffnessError::NegativeForce { what, muscle, value } => {
                write!(f, "{what}[{}] is negative ({value} N); tensions are >= 0", muscle + 1)
            }
            StiffnessError::OutsideCrossings { what, muscle, coordinate, value } => write!(
                f,
                "{what} of muscle {}: entry {} = {value} lies outside the coordinates it crosses",
                muscle + 1,
                coordinate + 1
            ),
            StiffnessError::BadCrossings { muscle, coordinate } => write!(
                f,
                "crossings of muscle {}: coordinate {} is out of range or repeated",
                muscle + 1,
                coordinate + 1
            ),
            StiffnessError::PackedLayout { expected_blocks, got_blocks } => write!(
                f,
                "packed hessians: their {got_blocks} blocks do not match the crossings declared for the assembler's {expected_blocks} muscles (an assembler with crossings, on the same muscles' coordinates, is needed)"
            ),
            StiffnessError::SingularJacobian { condition, limit } => write!(
                f,
                "marker Jacobian W is singular: 1-norm condition number {condition:e} exceeds {limit:e}"
            ),
        }
    }
}

impl std::error::Error for StiffnessError {}

/// One step's data for [`StiffnessAssembler::assemble`].
#[derive(Clone, Copy, Debug)]
pub struct StiffnessInput<'a> {
    /// Moment arms r = −∂x/∂q (m×k; m revolute, dimensionless prismatic).
    pub moment_arms: &'a DMatrix<f64>,
    /// H_m = ∂²x_m/∂q∂q of the m muscles (m/rad² revolute, 1/m prismatic, mixed off-diagonal).
    pub hessians: Hessians<'a>,
    /// Estimated tensions Φ (m; N).
    pub phi: &'a [f64],
    /// Tensions at zero excitation Φ_min (m; N).
    pub phi_min: &'a [f64],
    /// Tensions at full excitation Φ_max (m; N).
    pub phi_max: &'a [f64],
    /// x₀ of Piovesan & Bortoletto 2020, Eq. 7 per muscle (m; > 0).
    pub x0: &'a [f64],
    /// Short-range stiffness factor γ (dimensionless; Piovesan, Pierobon & Mussa-Ivaldi 2012, Eq. 29 uses 24.5).
    pub gamma: f64,
}

/// The H_m as [`StiffnessInput`] takes them.
#[derive(Clone, Copy, Debug)]
pub enum Hessians<'a> {
    /// m matrices k×k. Symmetric: Γ is summed over the lower triangle (all entries are still
    /// checked finite unless crossings are declared).
    Dense(&'a [DMatrix<f64>]),
    /// The lower triangles of the crossings' blocks ([`PackedHessians`], e.g. a packed model
    /// workspace's), for an assembler built [`with_crossings`](StiffnessAssembler::with_crossings)
    /// on the same crossings (checked). The same sums as `Dense`, bit for bit.
    Packed(&'a PackedHessians),
}

/// Preallocated assembly of K_M, Γ and R for an estimate and its two bounds.
#[derive(Clone, Debug)]
pub struct StiffnessAssembler {
    m: usize,
    k: usize,
    k_m: [Vec<f64>; 3],
    gamma_mat: [DMatrix<f64>; 3],
    joint: [DMatrix<f64>; 3],
    nonzero: Vec<usize>,
    /// One muscle's moment arms at its crossings (scratch, k).
    arms: Vec<f64>,
    /// The three force sets' sums side by side (lanes EST, MIN, MAX and a zero pad), k×k
    /// column-major: one muscle's term adds to all three in one vector operation, the same
    /// products and sums lane by lane as three separate matrices.
    lanes: Vec<Lanes>,
    /// The lane sums run compiled for AVX2 (the CPU has AVX2 and FMA).
    avx2: bool,
    /// Per muscle the coordinates it crosses (sorted), concatenated; `cross_start[i]..cross_start[i + 1]`.
    /// None: dense (every coordinate).
    crossings: Option<Crossings>,
}

/// The crossing pattern of [`StiffnessAssembler::with_crossings`].
#[derive(Clone, Debug)]
struct Crossings {
    coords: Vec<usize>,
    start: Vec<usize>,
    /// The same pattern as an m×k mask, column-major like the moment arms ([`outside_mask`]).
    outside: Vec<u64>,
}

/// Whether some `v[i]` is non-zero where `outside[i]` (from [`outside_mask`]) marks a value
/// outside a declared sparsity pattern. The test is on the bits: x ≠ 0 (NaN included, −0 not)
/// exactly when x's bits without the sign are not all zero, so one AND and one OR an entry
/// decide it, in integer lanes (a per-entry float compare and bool mask cost four times that).
pub(super) fn nonzero_outside(v: &[f64], outside: &[u64]) -> bool {
    v.iter().zip(outside).fold(0u64, |bad, (&x, &mask)| bad | (x.to_bits() & mask)) != 0
}

/// The mask of [`nonzero_outside`] for a pattern given as `inside` flags: the bits of |x| where
/// a value must be zero, none where it may be anything.
pub(super) fn outside_mask(inside: &[bool]) -> Vec<u64> {
    inside.iter().map(|&ok| if ok { 0 } else { !(1u64 << 63) }).collect()
}

/// Copies the lower triangle of a column-major k×k matrix onto its upper triangle. Γ and R are
/// summed over one triangle: half the work, and symmetric bit for bit (the two triangles would
/// otherwise round the same sum in different orders).
pub(super) fn mirror_lower(a: &mut [f64], k: usize) {
    if k == 15 {
        return mirror_lower_fixed::<15>(a);
    }
    for b in 0..k {
        // Column b below the diagonal goes to row b of the columns right of b.
        let (head, tail) = a.split_at_mut((b + 1) * k);
        for (col, &v) in tail.chunks_exact_mut(k).zip(&head[b * k + b + 1..]) {
            col[b] = v;
        }
    }
}

/// [`mirror_lower`] for the default arm's k = 15: fixed-size columns, so the indices need no
/// checks and the copies unroll (the general loop costs ~14 instructions an entry).
// A transpose: each index addresses both a column and a row, which iterators cannot express.
#[allow(clippy::needless_range_loop)]
fn mirror_lower_fixed<const K: usize>(a: &mut [f64]) {
    let (cols, _) = a.as_chunks_mut::<K>();
    let Some(cols) = cols.get_mut(..K) else { return };
    for b in 0..K {
        for r in b + 1..K {
            cols[r][b] = cols[b][r];
        }
    }
}

fn first_non_finite(what: &'static str, v: &[f64]) -> Result<(), StiffnessError> {
    match v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        Some((index, &value)) => Err(StiffnessError::NonFinite { what, index, value }),
        None => Ok(()),
    }
}

pub(super) fn check_vec(what: &'static str, v: &[f64], n: usize) -> Result<(), StiffnessError> {
    if v.len() != n {
        return Err(StiffnessError::Dimension { what, expected: n, got: v.len() });
    }
    if all_finite(v) {
        return Ok(());
    }
    first_non_finite(what, v)
}

pub(super) fn check_mat(what: &'static str, a: &DMatrix<f64>, rows: usize, cols: usize) -> Result<(), StiffnessError> {
    if a.nrows() != rows {
        return Err(StiffnessError::Dimension { what, expected: rows, got: a.nrows() });
    }
    if a.ncols() != cols {
        return Err(StiffnessError::Dimension { what, expected: cols, got: a.ncols() });
    }
    if all_finite(a.as_slice()) {
        return Ok(());
    }
    first_non_finite(what, a.as_slice())
}

/// An entry of the three force sets (EST, MIN, MAX) and a pad lane: the width of one 256-bit
/// vector.
type Lanes = [f64; 4];

/// acc += x·v lane by lane (x·v then the sum: no fused multiply-add, as in scalar Rust).
#[inline(always)]
fn add_scaled(acc: &mut Lanes, x: f64, v: &Lanes) {
    for l in 0..4 {
        acc[l] += x * v[l];
    }
}

/// Γ's lower triangle for the three force sets (`sets`: Φ, Φ_min, Φ_max) into `acc` (zero on
/// entry): Σ_m Φ_m H_m over each muscle's crossings block, or over the whole lower triangle
/// without declared crossings.
#[inline(always)]
fn geometric_lanes(acc: &mut [Lanes], hessians: Hessians<'_>, sets: [&[f64]; 3], crossings: Option<&Crossings>, k: usize) {
    let hessians = match (hessians, crossings) {
        (Hessians::Dense(hs), _) => hs,
        (Hessians::Packed(packed), Some(c)) => {
            // The same terms in the same order per entry as the dense crossings' blocks below.
            // `assemble` has checked the sets' lengths and the blocks' count (m).
            for (i, ((&est, &min), &max)) in sets[0].iter().zip(sets[1]).zip(sets[2]).enumerate() {
                let p = [est, min, max, 0.0];
                let cols = &c.coords[c.start[i]..c.start[i + 1]];
                let mut block = packed.block(i).iter();
                for (ib, &b) in cols.iter().enumerate() {
                    let acc_col = &mut acc[b * k..(b + 1) * k];
                    for (&a, &hv) in cols[ib..].iter().zip(&mut block) {
                        add_scaled(&mut acc_col[a], hv, &p);
                    }
                }
            }
            return;
        }
        // `assemble` refuses packed Hessians without crossings.
        (Hessians::Packed(_), None) => return,
    };
    for (i, h) in hessians.iter().enumerate() {
        let p = [sets[0][i], sets[1][i], sets[2][i], 0.0];
        let hs = h.as_slice();
        // The lower triangle only (rows a ≥ b of column b), mirrored by the caller: H_m is
        // symmetric, so the upper triangle would repeat the same sums.
        match crossings {
            None => {
                for b in 0..k {
                    let span = b * k + b..(b + 1) * k;
                    for (c, &hv) in acc[span.clone()].iter_mut().zip(&hs[span]) {
                        add_scaled(c, hv, &p);
                    }
                }
            }
            Some(c) => {
                // Only the crossings' block of H_m is non-zero (declared, see `with_crossings`).
                let cols = &c.coords[c.start[i]..c.start[i + 1]];
                for (ib, &b) in cols.iter().enumerate() {
                    let (h_col, acc_col) = (&hs[b * k..(b + 1) * k], &mut acc[b * k..(b + 1) * k]);
                    // `cols` is sorted: from ib on, a ≥ b.
                    for &a in &cols[ib..] {
                        add_scaled(&mut acc_col[a], h_col[a], &p);
                    }
                }
            }
        }
    }
}

/// [`geometric_lanes`] compiled for AVX2: one 256-bit multiply and add an entry.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn geometric_lanes_avx2(acc: &mut [Lanes], hessians: Hessians<'_>, sets: [&[f64]; 3], crossings: Option<&Crossings>, k: usize) {
    geometric_lanes(acc, hessians, sets, crossings, k);
}

/// Adds rᵀK_M r = Σ_i K_i r_iᵀ r_i (`km`: K_M of the three force sets) to the lower triangle in
/// `acc`, over each muscle's non-zero moment arms (few per muscle), gathered once per muscle into
/// `arms` (slices: no index checks in the inner loops). `nonzero` and `arms` are scratch (k).
#[inline(always)]
fn muscle_lanes(acc: &mut [Lanes], r: &DMatrix<f64>, km: [&[f64]; 3], crossings: Option<&Crossings>, scratch: (&mut [usize], &mut [f64]), m: usize, k: usize) {
    let (nonzero, arms) = scratch;
    let rs = r.as_slice();
    for i in 0..m {
        let cols: &[usize] = match crossings {
            Some(c) => &c.coords[c.start[i]..c.start[i + 1]],
            None => {
                let mut nnz = 0;
                for j in 0..k {
                    if rs[j * m + i] != 0.0 {
                        nonzero[nnz] = j;
                        nnz += 1;
                    }
                }
                &nonzero[..nnz]
            }
        };
        let arms = &mut arms[..cols.len()];
        for (x, &c) in arms.iter_mut().zip(cols) {
            *x = rs[c * m + i];
        }
        // The three force sets in one pass (each entry gets the same single term per muscle).
        let km = [km[0][i], km[1][i], km[2][i], 0.0];
        // Lower triangle (a ≥ c: `cols` is sorted), mirrored by the caller.
        for (ic, (&c, &rc)) in cols.iter().zip(arms.iter()).enumerate() {
            let kc = km.map(|x| x * rc);
            let acc_col = &mut acc[c * k..(c + 1) * k];
            for (&a, &ra) in cols[ic..].iter().zip(&arms[ic..]) {
                add_scaled(&mut acc_col[a], ra, &kc);
            }
        }
    }
}

/// [`muscle_lanes`] compiled for AVX2.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn muscle_lanes_avx2(acc: &mut [Lanes], r: &DMatrix<f64>, km: [&[f64]; 3], crossings: Option<&Crossings>, scratch: (&mut [usize], &mut [f64]), m: usize, k: usize) {
    muscle_lanes(acc, r, km, crossings, scratch, m, k);
}

/// Which of the three force sets.
const EST: usize = 0;
const MIN: usize = 1;
const MAX: usize = 2;

impl StiffnessAssembler {
    /// Buffers for `m` muscles and `k` coordinates.
    pub fn new(m: usize, k: usize) -> Self {
        let z = || DMatrix::zeros(k, k);
        Self {
            m,
            k,
            k_m: [vec![0.0; m], vec![0.0; m], vec![0.0; m]],
            gamma_mat: [z(), z(), z()],
            joint: [z(), z(), z()],
            nonzero: vec![0; k],
            arms: vec![0.0; k],
            lanes: vec![[0.0; 4]; k * k],
            avx2: crate::cpu::has_avx2_fma(),
            crossings: None,
        }
    }

    /// Buffers for `m` muscles and `k` coordinates, muscle i crossing only `crossings[i]` (the
    /// coordinates its path spans; the model's `Muscle::coordinates`). R, Γ then cost per muscle
    /// only the crossings' block. Its moment arms outside them must be zero
    /// ([`StiffnessError::OutsideCrossings`] otherwise, a cheap m×k test). Its H_m outside
    /// crossings × crossings is not read: the caller declares it zero, as the model's path
    /// derivatives are by construction (`Muscle::coordinates` lists the coordinates of the very
    /// motions the path is differentiated over; `tests/model_derivatives.rs` checks it). Inside the
    /// block a non-finite H_m entry of the lower triangle (the one summed) is still a
    /// [`StiffnessError::NonFinite`]. The results equal the dense assembler's (the same sums in the
    /// same order, without the zero terms).
    pub fn with_crossings(m: usize, k: usize, crossings: &[Vec<usize>]) -> Result<Self, StiffnessError> {
        if crossings.len() != m {
            return Err(StiffnessError::Dimension { what: "crossings", expected: m, got: crossings.len() });
        }
        let mut coords = Vec::new();
        let mut start = Vec::with_capacity(m + 1);
        for (i, c) in crossings.iter().enumerate() {
            start.push(coords.len());
            let mut seen = vec![false; k];
            let mut sorted = c.clone();
            sorted.sort_unstable();
            for &j in &sorted {
                if j >= k || seen[j] {
                    return Err(StiffnessError::BadCrossings { muscle: i, coordinate: j });
                }
                seen[j] = true;
            }
            coords.extend_from_slice(&sorted);
        }
        start.push(coords.len());
        let mut inside = vec![false; m * k];
        for i in 0..m {
            for &j in &coords[start[i]..start[i + 1]] {
                inside[j * m + i] = true;
            }
        }
        let mut asm = Self::new(m, k);
        asm.crossings = Some(Crossings { coords, start, outside: outside_mask(&inside) });
        Ok(asm)
    }

    /// Computes everything for one step; no allocation.
    pub fn assemble(&mut self, inp: &StiffnessInput<'_>) -> Result<(), StiffnessError> {
        let (m, k) = (self.m, self.k);
        check_mat("moment_arms", inp.moment_arms, m, k)?;
        match inp.hessians {
            Hessians::Dense(hs) => {
                if hs.len() != m {
                    return Err(StiffnessError::Dimension { what: "hessians", expected: m, got: hs.len() });
                }
                for h in hs {
                    self.check_hessian(h)?;
                }
            }
            Hessians::Packed(p) => {
                // Their layout follows from their crossings.
                if !self.crossings.as_ref().is_some_and(|c| p.has_crossings(&c.coords, &c.start)) {
                    return Err(StiffnessError::PackedLayout { expected_blocks: m, got_blocks: p.len() });
                }
            }
        }
        let sets = [("phi", inp.phi), ("phi_min", inp.phi_min), ("phi_max", inp.phi_max)];
        for (what, v) in sets {
            check_vec(what, v, m)?;
            if let Some((muscle, &value)) = v.iter().enumerate().find(|(_, x)| **x < 0.0) {
                return Err(StiffnessError::NegativeForce { what, muscle, value });
            }
        }
        check_vec("x0", inp.x0, m)?;
        if let Some((muscle, &value)) = inp.x0.iter().enumerate().find(|(_, x)| **x <= 0.0) {
            return Err(StiffnessError::NonPositiveLength { muscle, value });
        }
        if !(inp.gamma.is_finite() && inp.gamma > 0.0) {
            return Err(StiffnessError::BadGamma(inp.gamma));
        }
        let r = inp.moment_arms;
        // A branch-free scan of the mask first (it vectorises); muscle by muscle only to name
        // the first offender.
        if let Some(c) = self.crossings.as_ref().filter(|c| nonzero_outside(r.as_slice(), &c.outside)) {
            for i in 0..m {
                let cols = &c.coords[c.start[i]..c.start[i + 1]];
                let mut next = cols.iter().peekable();
                for j in 0..k {
                    let value = r.as_slice()[j * m + i];
                    if next.peek() == Some(&&j) {
                        next.next();
                    } else if value != 0.0 {
                        return Err(StiffnessError::OutsideCrossings { what: "moment_arms", muscle: i, coordinate: j, value });
                    }
                }
            }
        }

        for (s, (_, phi)) in sets.iter().enumerate() {
            for i in 0..m {
                self.k_m[s][i] = inp.gamma * phi[i] / inp.x0[i];
            }
        }
        // Γ for the three force sets in one pass over the Hessians.
        let acc = &mut self.lanes[..];
        acc.fill([0.0; 4]);
        let sets = [inp.phi, inp.phi_min, inp.phi_max];
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: `avx2` is set only where the CPU has AVX2 (`cpu::has_avx2_fma`).
            unsafe { geometric_lanes_avx2(acc, inp.hessians, sets, self.crossings.as_ref(), k) }
        } else {
            geometric_lanes(acc, inp.hessians, sets, self.crossings.as_ref(), k);
        }
        #[cfg(not(target_arch = "x86_64"))]
        geometric_lanes(acc, inp.hessians, sets, self.crossings.as_ref(), k);
        for (s, g) in self.gamma_mat.iter_mut().enumerate() {
            for (x, l) in g.as_mut_slice().iter_mut().zip(acc.iter()) {
                *x = l[s];
            }
            mirror_lower(g.as_mut_slice(), k);
        }
        // Finite Φ and finite H give a finite Γ (short of overflow, also worth refusing): so a
        // non-finite Γ is the one sign of a bad H entry, found only then.
        if self.crossings.is_some() && !self.gamma_mat.iter().all(|g| all_finite(g.as_slice())) {
            self.find_bad_hessian(inp.hessians)?;
            for g in &self.gamma_mat {
                first_non_finite("geometric stiffness (overflow)", g.as_slice())?;
            }
        }
        // R = Γ + rᵀK_M r: the muscle terms go on in the lanes, after Γ's sums (the same order as
        // adding them to a copy of Γ).
        let acc = &mut self.lanes[..];
        let km = [&self.k_m[EST][..], &self.k_m[MIN][..], &self.k_m[MAX][..]];
        let scratch = (&mut self.nonzero[..], &mut self.arms[..]);
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: as above.
            unsafe { muscle_lanes_avx2(acc, r, km, self.crossings.as_ref(), scratch, m, k) }
        } else {
            muscle_lanes(acc, r, km, self.crossings.as_ref(), scratch, m, k);
        }
        #[cfg(not(target_arch = "x86_64"))]
        muscle_lanes(acc, r, km, self.crossings.as_ref(), scratch, m, k);
        for (s, j) in self.joint.iter_mut().enumerate() {
            for (x, l) in j.as_mut_slice().iter_mut().zip(acc.iter()) {
                *x = l[s];
            }
            mirror_lower(j.as_mut_slice(), k);
        }
        Ok(())
    }

    /// H_m is k×k, and finite unless crossings are declared: then only the block is used, and a
    /// non-finite entry there is found from the non-finite result ([`Self::find_bad_hessian`]).
    fn check_hessian(&self, h: &DMatrix<f64>) -> Result<(), StiffnessError> {
        let k = self.k;
        if self.crossings.is_some() && h.nrows() == k && h.ncols() == k {
            return Ok(());
        }
        check_mat("hessian", h, k, k)
    }

    /// The first non-finite entry in some muscle's crossing block (column-major index; packed:
    /// of the lower triangle).
    fn find_bad_hessian(&self, hessians: Hessians<'_>) -> Result<(), StiffnessError> {
        let Some(c) = &self.crossings else { return Ok(()) };
        for i in 0..self.m {
            let cols = &c.coords[c.start[i]..c.start[i + 1]];
            let bad = |value: f64, a: usize, b: usize| if value.is_finite() { Ok(()) } else { Err(StiffnessError::NonFinite { what: "hessian", index: b * self.k + a, value }) };
            match hessians {
                Hessians::Dense(hs) => {
                    for &b in cols {
                        for &a in cols {
                            bad(hs[i][(a, b)], a, b)?;
                        }
                    }
                }
                Hessians::Packed(p) => {
                    let mut block = p.block(i).iter();
                    for (ib, &b) in cols.iter().enumerate() {
                        for (&a, &value) in cols[ib..].iter().zip(&mut block) {
                            bad(value, a, b)?;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Short-range muscle stiffness K_M = γΦ/x₀ of the estimate (m; N/m).
    pub fn muscle_stiffness(&self) -> &[f64] {
        &self.k_m[EST]
    }
    /// K_M at Φ_min (N/m).
    pub fn muscle_stiffness_min(&self) -> &[f64] {
        &self.k_m[MIN]
    }
    /// K_M at Φ_max (N/m).
    pub fn muscle_stiffness_max(&self) -> &[f64] {
        &self.k_m[MAX]
    }
    /// Γ = Σ Φ_m H_m of the estimate (k×k; N·m/rad for revolute pairs).
    pub fn geometric(&self) -> &DMatrix<f64> {
        &self.gamma_mat[EST]
    }
    /// Γ at Φ_min.
    pub fn geometric_min(&self) -> &DMatrix<f64> {
        &self.gamma_mat[MIN]
    }
    /// Γ at Φ_max.
    pub fn geometric_max(&self) -> &DMatrix<f64> {
        &self.gamma_mat[MAX]
    }
    /// Joint stiffness R of the estimate (k×k; N·m/rad revolute, N/m prismatic, N/rad mixed).
    pub fn joint(&self) -> &DMatrix<f64> {
        &self.joint[EST]
    }
    /// R at Φ_min.
    pub fn joint_min(&self) -> &DMatrix<f64> {
        &self.joint[MIN]
    }
    /// R at Φ_max.
    pub fn joint_max(&self) -> &DMatrix<f64> {
        &self.joint[MAX]
    }
    /// Adds the stiffness of structures whose force does not depend on the muscles' activation
    /// (the passive K_p = −∂τ_p/∂q of soft limits and ligaments, k×k) to R, R_min and R_max
    /// alike, after [`StiffnessAssembler::assemble`]. Allocation-free.
    pub fn add_passive(&mut self, k_p: &DMatrix<f64>) -> Result<(), StiffnessError> {
        if k_p.nrows() != self.k || k_p.ncols() != self.k {
            return Err(StiffnessError::Dimension { what: "passive stiffness", expected: self.k * self.k, got: k_p.len() });
        }
        for r in self.joint.iter_mut() {
            for (a, &b) in r.as_mut_slice().iter_mut().zip(k_p.as_slice()) {
                *a += b;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index loops mirror the formulas they check
mod tests {
    use super::*;
    use crate::estimator::test_rng::TestRng;
    use proptest::prelude::*;

    fn input<'a>(
        r: &'a DMatrix<f64>,
        h: &'a [DMatrix<f64>],
        phi: &'a [f64],
        lo: &'a [f64],
        hi: &'a [f64],
        x0: &'a [f64],
        gamma: f64,
    ) -> StiffnessInput<'a> {
        StiffnessInput { moment_arms: r, hessians: Hessians::Dense(h), phi, phi_min: lo, phi_max: hi, x0, gamma }
    }

    #[test]
    fn one_dof_two_muscles_by_hand() {
        let r = DMatrix::from_column_slice(2, 1, &[0.03, -0.02]);
        let h = [DMatrix::from_element(1, 1, 0.001), DMatrix::from_element(1, 1, -0.002)];
        let (phi, lo, hi, x0) = ([100.0, 50.0], [10.0, 5.0], [1000.0, 500.0], [0.1, 0.2]);
        let mut a = StiffnessAssembler::new(2, 1);
        a.assemble(&input(&r, &h, &phi, &lo, &hi, &x0, 23.4)).expect("assemble");
        // K_M = 23.4·100/0.1 = 23400 and 23.4·50/0.2 = 5850 N/m.
        assert!((a.muscle_stiffness()[0] - 23400.0).abs() < 1e-9);
        assert!((a.muscle_stiffness()[1] - 5850.0).abs() < 1e-9);
        // R = 0.03²·23400 + 0.02²·5850 + 100·0.001 − 50·0.002 = 21.06 + 2.34 + 0.1 − 0.1.
        assert!((a.geometric()[(0, 0)]).abs() < 1e-12);
        assert!((a.joint()[(0, 0)] - 23.4).abs() < 1e-9, "{}", a.joint()[(0, 0)]);
        // Bounds: R scales with Φ when all forces scale by 10 and 0.1.
        assert!((a.joint_max()[(0, 0)] - 234.0).abs() < 1e-9);
        assert!((a.joint_min()[(0, 0)] - 2.34).abs() < 1e-9);
    }

    #[test]
    fn two_dof_two_muscles_by_hand() {
        // Muscle 1 crosses both joints, muscle 2 only the second.
        let r = DMatrix::from_row_slice(2, 2, &[0.02, 0.01, 0.0, -0.03]);
        let h = [
            DMatrix::from_row_slice(2, 2, &[0.001, 0.0005, 0.0005, 0.002]),
            DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, -0.001]),
        ];
        let (phi, x0) = ([200.0, 100.0], [0.1, 0.05]);
        let mut a = StiffnessAssembler::new(2, 2);
        a.assemble(&input(&r, &h, &phi, &phi, &phi, &x0, 20.0)).expect("assemble");
        let (k1, k2) = (20.0 * 200.0 / 0.1, 20.0 * 100.0 / 0.05); // 40000, 40000 N/m
        let expect = [
            [0.02 * 0.02 * k1 + 200.0 * 0.001, 0.02 * 0.01 * k1 + 200.0 * 0.0005],
            [0.01 * 0.02 * k1 + 200.0 * 0.0005, 0.01 * 0.01 * k1 + 0.03 * 0.03 * k2 + 200.0 * 0.002 - 100.0 * 0.001],
        ];
        // 16.2, 8.1 / 8.1, 4 + 36 + 0.4 − 0.1 = 40.3
        for a_ in 0..2 {
            for c in 0..2 {
                assert!((a.joint()[(a_, c)] - expect[a_][c]).abs() < 1e-9, "R[{a_},{c}] = {}", a.joint()[(a_, c)]);
            }
        }
        assert!((a.joint()[(1, 1)] - 40.3).abs() < 1e-9);
    }

    #[test]
    fn joint_stiffness_is_symmetric_bit_for_bit_when_hessians_are() {
        let mut rng = TestRng::new(7);
        let (m, k) = (39, 15);
        let r = DMatrix::from_fn(m, k, |_, _| rng.uniform(-0.05, 0.05));
        let h: Vec<DMatrix<f64>> = (0..m)
            .map(|_| {
                let a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
                &a + a.transpose()
            })
            .collect();
        let phi_min: Vec<f64> = (0..m).map(|_| rng.uniform(0.0, 50.0)).collect();
        let phi: Vec<f64> = phi_min.iter().map(|p| p + rng.uniform(0.0, 400.0)).collect();
        let phi_max: Vec<f64> = phi.iter().map(|p| p + rng.uniform(0.0, 400.0)).collect();
        let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
        let mut a = StiffnessAssembler::new(m, k);
        a.assemble(&input(&r, &h, &phi, &phi_min, &phi_max, &x0, 23.4)).expect("assemble");
        // Summed over one triangle and mirrored: exactly symmetric, not just to rounding.
        for (what, mat) in [("R", a.joint()), ("R_min", a.joint_min()), ("R_max", a.joint_max()), ("Γ", a.geometric()), ("Γ_min", a.geometric_min()), ("Γ_max", a.geometric_max())] {
            assert_eq!(mat, &mat.transpose(), "{what} not symmetric");
        }
        // And the mirrored triangle is the sum itself: R = rᵀK_M r + Γ entry by entry.
        let rr = a.joint();
        let scale = rr.amax();
        for i in 0..k {
            for j in 0..k {
                let direct: f64 = (0..m).map(|n| 23.4 * phi[n] / x0[n] * r[(n, i)] * r[(n, j)] + phi[n] * h[n][(i, j)]).sum();
                assert!((rr[(i, j)] - direct).abs() <= 1e-12 * scale, "R[{i},{j}] {} vs {direct}", rr[(i, j)]);
            }
        }
    }

    // R_jj = Σ_m c_mj Φ_m with c_mj = γ r_mj²/x₀_m + H_m,jj is linear in Φ; when every c_mj ≥ 0
    // ("H terms small": H_m,jj ≥ −γ r_mj²/x₀_m) it is non-decreasing in each Φ_m, so
    // Φ_min ≤ Φ ≤ Φ_max componentwise gives R_min,jj ≤ R_jj ≤ R_max,jj.
    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn diagonal_between_bounds_when_hessian_terms_are_small(seed in 0u64..u64::MAX) {
            let mut rng = TestRng::new(seed);
            let (m, k) = (8, 4);
            let gamma = 23.4;
            let r = DMatrix::from_fn(m, k, |_, _| rng.uniform(-0.05, 0.05));
            let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
            let h: Vec<DMatrix<f64>> = (0..m)
                .map(|i| {
                    let mut a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
                    a = &a + a.transpose();
                    for j in 0..k {
                        let floor = -gamma * r[(i, j)] * r[(i, j)] / x0[i];
                        a[(j, j)] = a[(j, j)].max(floor * rng.uniform(0.0, 1.0));
                    }
                    a
                })
                .collect();
            let (lo, hi, phi) = force_sets(&mut rng, m);
            let mut a = StiffnessAssembler::new(m, k);
            a.assemble(&input(&r, &h, &phi, &lo, &hi, &x0, gamma)).expect("assemble");
            for j in 0..k {
                let (l, e, u) = (a.joint_min()[(j, j)], a.joint()[(j, j)], a.joint_max()[(j, j)]);
                let tol = 1e-12 * u.abs().max(1.0);
                prop_assert!(l <= e + tol && e <= u + tol, "joint {}: {} {} {}", j, l, e, u);
            }
        }
    }

    #[test]
    fn diagonal_can_leave_bounds_when_a_hessian_term_dominates() {
        // The property above needs H_jj ≥ −γr²/x₀: here γr²/x₀ = 23.4·1e-4/0.1 = 0.0234 < 0.1.
        let r = DMatrix::from_column_slice(1, 1, &[0.01]);
        let h = [DMatrix::from_element(1, 1, -0.1)];
        let mut a = StiffnessAssembler::new(1, 1);
        a.assemble(&input(&r, &h, &[100.0], &[10.0], &[1000.0], &[0.1], 23.4)).expect("assemble");
        assert!(a.joint()[(0, 0)] > a.joint_max()[(0, 0)]);
    }

    /// x_m(q) = L_m − Σ_j ρ_mj sin q_j − ½ Σ_ij β_m,ij q_i q_j, so r_mj = ρ_mj cos q_j + Σ_i β_m,ij q_i
    /// and H_m,ij = δ_ij ρ_mj sin q_j − β_m,ij; tensions Φ_m(x) = Φ_ref,m exp(γ(x_m − L_m)/x₀_m)
    /// have dΦ/dx = γΦ/x₀ = K_M exactly.
    struct Geometry {
        len: Vec<f64>,
        rho: DMatrix<f64>,
        beta: Vec<DMatrix<f64>>,
        phi_ref: Vec<f64>,
        x0: Vec<f64>,
        gamma: f64,
    }

    impl Geometry {
        fn lengths(&self, q: &[f64]) -> Vec<f64> {
            let (m, k) = self.rho.shape();
            (0..m)
                .map(|i| {
                    let mut x = self.len[i];
                    for j in 0..k {
                        x -= self.rho[(i, j)] * q[j].sin();
                        for a in 0..k {
                            x -= 0.5 * self.beta[i][(a, j)] * q[a] * q[j];
                        }
                    }
                    x
                })
                .collect()
        }
        fn moment_arms(&self, q: &[f64]) -> DMatrix<f64> {
            let (m, k) = self.rho.shape();
            DMatrix::from_fn(m, k, |i, j| self.rho[(i, j)] * q[j].cos() + (0..k).map(|a| self.beta[i][(a, j)] * q[a]).sum::<f64>())
        }
        fn hessians(&self, q: &[f64]) -> Vec<DMatrix<f64>> {
            let (m, k) = self.rho.shape();
            (0..m)
                .map(|i| DMatrix::from_fn(k, k, |a, j| -self.beta[i][(a, j)] + if a == j { self.rho[(i, j)] * q[j].sin() } else { 0.0 }))
                .collect()
        }
        fn tensions(&self, q: &[f64]) -> Vec<f64> {
            let x = self.lengths(q);
            (0..x.len()).map(|i| self.phi_ref[i] * (self.gamma * (x[i] - self.len[i]) / self.x0[i]).exp()).collect()
        }
        fn torque(&self, q: &[f64]) -> Vec<f64> {
            let r = self.moment_arms(q);
            let phi = self.tensions(q);
            (0..r.ncols()).map(|j| (0..r.nrows()).map(|i| r[(i, j)] * phi[i]).sum()).collect()
        }
    }

    fn geometry(rng: &mut TestRng, m: usize, k: usize) -> Geometry {
        Geometry {
            len: (0..m).map(|_| rng.uniform(0.1, 0.4)).collect(),
            rho: DMatrix::from_fn(m, k, |_, _| rng.uniform(-0.05, 0.05)),
            beta: (0..m)
                .map(|_| {
                    let a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
                    &a + a.transpose()
                })
                .collect(),
            phi_ref: (0..m).map(|_| rng.uniform(50.0, 500.0)).collect(),
            x0: (0..m).map(|_| rng.uniform(0.05, 0.3)).collect(),
            gamma: 23.4,
        }
    }

    #[test]
    fn test_geometry_derivatives_match_central_differences() {
        let mut rng = TestRng::new(8);
        let g = geometry(&mut rng, 3, 2);
        let q = [0.3, -0.4];
        let (r, h) = (g.moment_arms(&q), g.hessians(&q));
        let d = 1e-5;
        for j in 0..2 {
            let (mut qp, mut qm) = (q, q);
            qp[j] += d;
            qm[j] -= d;
            let (xp, xm) = (g.lengths(&qp), g.lengths(&qm));
            let (rp, rm) = (g.moment_arms(&qp), g.moment_arms(&qm));
            for i in 0..3 {
                let fd = -(xp[i] - xm[i]) / (2.0 * d);
                assert!((r[(i, j)] - fd).abs() < 1e-9, "r[{i},{j}] {} vs {fd}", r[(i, j)]);
                for a in 0..2 {
                    let fd = -(rp[(i, a)] - rm[(i, a)]) / (2.0 * d);
                    assert!((h[i][(a, j)] - fd).abs() < 1e-8, "H[{i}][{a},{j}] {} vs {fd}", h[i][(a, j)]);
                }
            }
        }
    }

    #[test]
    fn joint_stiffness_equals_minus_central_difference_of_torque() {
        let mut rng = TestRng::new(9);
        let (m, k) = (5, 3);
        for _ in 0..5 {
            let g = geometry(&mut rng, m, k);
            let q: Vec<f64> = (0..k).map(|_| rng.uniform(-0.8, 0.8)).collect();
            let (r, h, phi) = (g.moment_arms(&q), g.hessians(&q), g.tensions(&q));
            let mut a = StiffnessAssembler::new(m, k);
            a.assemble(&input(&r, &h, &phi, &phi, &phi, &g.x0, g.gamma)).expect("assemble");
            let d = 1e-6;
            for j in 0..k {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += d;
                qm[j] -= d;
                let (tp, tm) = (g.torque(&qp), g.torque(&qm));
                for i in 0..k {
                    let fd = -(tp[i] - tm[i]) / (2.0 * d);
                    let exact = a.joint()[(i, j)];
                    assert!((exact - fd).abs() < 1e-5 * a.joint().amax(), "R[{i},{j}] {exact} vs {fd}");
                }
            }
        }
    }

    /// Random moment arms and symmetric Hessians that vanish outside each muscle's crossings.
    fn sparse_case(rng: &mut TestRng, m: usize, k: usize) -> (Vec<Vec<usize>>, DMatrix<f64>, Vec<DMatrix<f64>>) {
        let crossings: Vec<Vec<usize>> = (0..m)
            .map(|i| {
                let first = (i * 5) % k;
                let n = 1 + i % 4;
                let mut c: Vec<usize> = (0..n).map(|t| (first + 3 * t) % k).collect();
                c.sort_unstable();
                c.dedup();
                c
            })
            .collect();
        let mut r = DMatrix::zeros(m, k);
        let mut h = vec![DMatrix::zeros(k, k); m];
        for (i, c) in crossings.iter().enumerate() {
            for (t, &a) in c.iter().enumerate() {
                // One crossing with an exactly zero moment arm (a pose where the arm vanishes).
                r[(i, a)] = if t == 1 && i % 3 == 0 { 0.0 } else { rng.uniform(-0.05, 0.05) };
                for &b in &c[..=t] {
                    let v = rng.uniform(-0.01, 0.01);
                    h[i][(a, b)] = v;
                    h[i][(b, a)] = v;
                }
            }
        }
        (crossings, r, h)
    }

    /// Random Φ_min, Φ_max and Φ between them for m muscles (N).
    fn force_sets(rng: &mut TestRng, m: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let lo: Vec<f64> = (0..m).map(|_| rng.uniform(0.0, 50.0)).collect();
        let hi: Vec<f64> = lo.iter().map(|l| l + rng.uniform(0.0, 1000.0)).collect();
        let phi: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
        (lo, hi, phi)
    }

    #[test]
    fn crossing_pattern_assembly_equals_the_dense_assembly() {
        let mut rng = TestRng::new(21);
        let (m, k) = (39, 15);
        for _ in 0..5 {
            let (crossings, r, h) = sparse_case(&mut rng, m, k);
            let (lo, hi, phi) = force_sets(&mut rng, m);
            let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
            let mut dense = StiffnessAssembler::new(m, k);
            let mut sparse = StiffnessAssembler::with_crossings(m, k, &crossings).expect("crossings");
            let inp = input(&r, &h, &phi, &lo, &hi, &x0, 24.5);
            dense.assemble(&inp).expect("dense");
            sparse.assemble(&inp).expect("sparse");
            for (a, b) in [
                (dense.joint(), sparse.joint()),
                (dense.joint_min(), sparse.joint_min()),
                (dense.joint_max(), sparse.joint_max()),
                (dense.geometric(), sparse.geometric()),
            ] {
                // The same sums in the same order, less the zero terms: equal values.
                assert_eq!(a, b);
            }
            assert_eq!(dense.muscle_stiffness(), sparse.muscle_stiffness());
        }
    }

    /// The three force sets share one lane vector an entry: each set's Γ and R must be the sums of
    /// one set alone, term by term in muscle order (here three scalar matrices, as before the
    /// lanes), bit for bit, from the AVX2 build of the sums and from the baseline one.
    #[test]
    fn lane_sums_equal_each_force_set_summed_alone_bit_for_bit() {
        let mut rng = TestRng::new(23);
        let (m, k) = (39, 15);
        for case in 0..4 {
            let (crossings, r, h) = sparse_case(&mut rng, m, k);
            let (lo, hi, phi) = force_sets(&mut rng, m);
            let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
            let gamma = 24.5;
            let inp = input(&r, &h, &phi, &lo, &hi, &x0, gamma);
            let sets = [&phi, &lo, &hi];
            for avx2 in [false, crate::cpu::has_avx2_fma()] {
                let mut asm = if case % 2 == 0 { StiffnessAssembler::new(m, k) } else { StiffnessAssembler::with_crossings(m, k, &crossings).expect("crossings") };
                asm.avx2 = avx2;
                asm.assemble(&inp).expect("assemble");
                let got = [(asm.geometric(), asm.joint()), (asm.geometric_min(), asm.joint_min()), (asm.geometric_max(), asm.joint_max())];
                for (s, (g_got, j_got)) in got.into_iter().enumerate() {
                    let mut g = DMatrix::<f64>::zeros(k, k);
                    for i in 0..m {
                        for b in 0..k {
                            for a in b..k {
                                g[(a, b)] += sets[s][i] * h[i][(a, b)];
                            }
                        }
                    }
                    let mut j = g.clone();
                    for i in 0..m {
                        let km = gamma * sets[s][i] / x0[i];
                        for c in 0..k {
                            for a in c..k {
                                if r[(i, c)] != 0.0 && r[(i, a)] != 0.0 {
                                    j[(a, c)] += r[(i, a)] * (km * r[(i, c)]);
                                }
                            }
                        }
                    }
                    for b in 0..k {
                        for a in b..k {
                            for (what, want, got) in [("geometric", g[(a, b)], g_got[(a, b)]), ("joint", j[(a, b)], j_got[(a, b)])] {
                                assert_eq!(want.to_bits(), got.to_bits(), "case {case}, avx2 {avx2}, set {s}, {what} ({a}, {b}): {got} against {want}");
                                assert_eq!(got.to_bits(), if what == "joint" { j_got[(b, a)] } else { g_got[(b, a)] }.to_bits(), "symmetric");
                            }
                        }
                    }
                }
            }
        }
    }

    /// The crossings' blocks of `h` packed (lower triangles, column by column, crossings sorted).
    fn packed_from(crossings: &[Vec<usize>], h: &[DMatrix<f64>]) -> PackedHessians {
        let mut packed = PackedHessians::from_crossings(crossings.iter().map(Vec::as_slice));
        for (i, hm) in h.iter().enumerate() {
            packed.pack_from_dense(i, hm);
        }
        packed
    }

    #[test]
    fn packed_hessians_give_the_dense_blocks_sums_bit_for_bit_and_their_layout_is_checked() {
        let mut rng = TestRng::new(24);
        let (m, k) = (39, 15);
        let bits = |a: &DMatrix<f64>| a.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for case in 0..4 {
            let (crossings, r, h) = sparse_case(&mut rng, m, k);
            let (lo, hi, phi) = force_sets(&mut rng, m);
            let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
            let packed = packed_from(&crossings, &h);
            let inp = input(&r, &h, &phi, &lo, &hi, &x0, 24.5);
            for avx2 in [false, crate::cpu::has_avx2_fma()] {
                let mut dense = StiffnessAssembler::with_crossings(m, k, &crossings).expect("crossings");
                let mut blocks = dense.clone();
                (dense.avx2, blocks.avx2) = (avx2, avx2);
                dense.assemble(&inp).expect("dense");
                blocks.assemble(&StiffnessInput { hessians: Hessians::Packed(&packed), ..inp }).expect("packed");
                let pairs = [
                    (dense.joint(), blocks.joint()),
                    (dense.joint_min(), blocks.joint_min()),
                    (dense.joint_max(), blocks.joint_max()),
                    (dense.geometric(), blocks.geometric()),
                    (dense.geometric_min(), blocks.geometric_min()),
                    (dense.geometric_max(), blocks.geometric_max()),
                ];
                for (n, (a, b)) in pairs.into_iter().enumerate() {
                    assert_eq!(bits(a), bits(b), "case {case}, avx2 {avx2}, matrix {n}");
                }
            }
        }
        let (crossings, r, h) = sparse_case(&mut rng, m, k);
        let ok = vec![10.0; m];
        let packed = packed_from(&crossings, &h);
        let inp = input(&r, &h, &ok, &ok, &ok, &ok, 24.5);
        let with = |p: &PackedHessians, asm: &mut StiffnessAssembler| asm.assemble(&StiffnessInput { hessians: Hessians::Packed(p), ..inp });
        let mut asm = StiffnessAssembler::with_crossings(m, k, &crossings).expect("crossings");
        with(&packed, &mut asm).expect("the layout of these crossings");
        let e = with(&packed, &mut StiffnessAssembler::new(m, k)).unwrap_err();
        assert!(matches!(e, StiffnessError::PackedLayout { expected_blocks: 39, got_blocks: 39 }), "{e:?}");
        assert!(e.to_string().contains("crossings declared for the assembler"), "{e}");
        let short = PackedHessians::from_crossings(crossings[..m - 1].iter().map(Vec::as_slice));
        assert!(matches!(with(&short, &mut asm), Err(StiffnessError::PackedLayout { got_blocks: 38, .. })));
        // Blocks of the same sizes over other coordinates are refused too.
        let mut other = crossings.clone();
        let spare = (0..k).find(|j| !other[0].contains(j)).expect("a coordinate muscle 0 does not cross");
        other[0][0] = spare;
        let moved = PackedHessians::from_crossings(other.iter().map(Vec::as_slice));
        assert!(matches!(with(&moved, &mut asm), Err(StiffnessError::PackedLayout { .. })));
        // A NaN in a block is named by its place in the k×k matrix: muscle 2's first diagonal entry.
        let mut bad = packed.clone();
        bad.block_mut(2)[0] = f64::NAN;
        let c0 = *crossings[2].iter().min().expect("muscle 2 crosses something");
        let e = with(&bad, &mut asm).unwrap_err();
        assert!(matches!(e, StiffnessError::NonFinite { what: "hessian", index, .. } if index == c0 * k + c0), "{e:?}");
    }

    #[test]
    fn entries_outside_the_crossings_and_bad_crossings_are_typed_errors() {
        let mut rng = TestRng::new(22);
        let (m, k) = (6, 5);
        let (crossings, r, h) = sparse_case(&mut rng, m, k);
        let ok = vec![10.0; m];
        let mut a = StiffnessAssembler::with_crossings(m, k, &crossings).expect("crossings");
        let outside = (0..k).find(|j| !crossings[2].contains(j)).expect("a coordinate muscle 2 does not cross");
        let mut r_bad = r.clone();
        r_bad[(2, outside)] = 1e-3;
        assert!(matches!(
            a.assemble(&input(&r_bad, &h, &ok, &ok, &ok, &ok, 24.5)),
            Err(StiffnessError::OutsideCrossings { what: "moment_arms", muscle: 2, coordinate, .. }) if coordinate == outside
        ));
        let inside = crossings[2][0];
        // H_m outside the block is declared zero and not read: a NaN there changes nothing.
        let mut clean = StiffnessAssembler::with_crossings(m, k, &crossings).expect("crossings");
        clean.assemble(&input(&r, &h, &ok, &ok, &ok, &ok, 24.5)).expect("clean");
        let mut h_out = h.clone();
        h_out[2][(outside, inside)] = f64::NAN;
        a.assemble(&input(&r, &h_out, &ok, &ok, &ok, &ok, 24.5)).expect("outside entries are not read");
        assert_eq!(a.joint(), clean.joint());
        // Inside it, a NaN or ∞ is named, also when the muscle's force is 0 (0·∞ is NaN).
        for (value, phi_zero) in [(f64::NAN, false), (f64::INFINITY, false), (f64::NEG_INFINITY, true)] {
            let mut h_bad = h.clone();
            h_bad[2][(inside, inside)] = value;
            let mut phi = ok.clone();
            if phi_zero {
                phi[2] = 0.0;
            }
            let e = a.assemble(&input(&r, &h_bad, &phi, &phi, &phi, &ok, 24.5)).unwrap_err();
            assert!(matches!(e, StiffnessError::NonFinite { what: "hessian", index, .. } if index == inside * k + inside), "{e:?}");
        }
        // The dense assembler reads and checks every entry.
        let mut dense = StiffnessAssembler::new(m, k);
        assert!(matches!(
            dense.assemble(&input(&r, &h_out, &ok, &ok, &ok, &ok, 24.5)),
            Err(StiffnessError::NonFinite { what: "hessian", index, .. }) if index == inside * k + outside
        ));
        assert!(a.assemble(&input(&r, &h, &ok, &ok, &ok, &ok, 24.5)).is_ok());
        let mut bad = crossings.clone();
        bad[1] = vec![0, k];
        assert!(matches!(StiffnessAssembler::with_crossings(m, k, &bad), Err(StiffnessError::BadCrossings { muscle: 1, coordinate }) if coordinate == k));
        bad[1] = vec![2, 2];
        assert!(matches!(StiffnessAssembler::with_crossings(m, k, &bad), Err(StiffnessError::BadCrossings { muscle: 1, coordinate: 2 })));
        assert!(matches!(StiffnessAssembler::with_crossings(m, k, &bad[..2]), Err(StiffnessError::Dimension { what: "crossings", .. })));
    }

    #[test]
    fn the_vectorised_finiteness_check_finds_every_position() {
        for n in [0usize, 1, 7, 8, 9, 225] {
            assert!(all_finite(&vec![1.5; n]));
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for at in 0..n {
                    let mut v = vec![-2.0; n];
                    v[at] = bad;
                    assert!(!all_finite(&v), "n {n} at {at} {bad}");
                    assert!(matches!(check_vec("v", &v, n), Err(StiffnessError::NonFinite { index, .. }) if index == at));
                }
            }
        }
        // Finite entries whose sum overflows (to +∞, or to NaN through +∞ − ∞) are finite.
        for v in [vec![f64::MAX; 9], vec![f64::MAX, f64::MAX, -f64::MAX, -f64::MAX, 1.0, 2.0, 3.0, 4.0, f64::MAX]] {
            assert!(all_finite(&v), "{v:?}");
            assert!(check_vec("v", &v, v.len()).is_ok());
        }
    }

    /// The bit test of `nonzero_outside` agrees with `x != 0.0` outside the pattern (−0 and +0 are
    /// zero; the smallest subnormal, NaN and ±∞ are not) and ignores every value inside it.
    #[test]
    fn the_outside_test_is_x_not_zero_outside_the_pattern_only() {
        let inside = [true, false, true, false, false, true, false, false, false];
        let mask = outside_mask(&inside);
        let values = [0.0, -0.0, f64::from_bits(1), -f64::from_bits(1), 1e-300, -3.5, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        assert!(!nonzero_outside(&[0.0; 9], &mask));
        for at in 0..inside.len() {
            for &x in &values {
                let mut v = [-0.0; 9];
                v[at] = x;
                assert_eq!(nonzero_outside(&v, &mask), !inside[at] && x != 0.0, "value {x:e} at {at}");
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let r = DMatrix::from_column_slice(2, 1, &[0.03, -0.02]);
        let h = [DMatrix::zeros(1, 1), DMatrix::zeros(1, 1)];
        let ok = [1.0, 1.0];
        let mut a = StiffnessAssembler::new(2, 1);
        assert!(matches!(
            a.assemble(&input(&r, &h, &[f64::NAN, 1.0], &ok, &ok, &ok, 23.4)),
            Err(StiffnessError::NonFinite { what: "phi", index: 0, .. })
        ));
        assert!(matches!(
            a.assemble(&input(&r, &h, &ok, &ok, &ok, &[0.1, 0.0], 23.4)),
            Err(StiffnessError::NonPositiveLength { muscle: 1, .. })
        ));
        assert!(matches!(a.assemble(&input(&r, &h, &ok, &ok, &ok, &ok, -1.0)), Err(StiffnessError::BadGamma(_))));
        assert!(matches!(
            a.assemble(&input(&r, &h, &ok, &[-1.0, 0.0], &ok, &ok, 23.4)),
            Err(StiffnessError::NegativeForce { what: "phi_min", muscle: 0, .. })
        ));
        assert!(matches!(
            a.assemble(&input(&r, &h[..1], &ok, &ok, &ok, &ok, 23.4)),
            Err(StiffnessError::Dimension { what: "hessians", .. })
        ));
        assert!(a.assemble(&input(&r, &h, &ok, &ok, &ok, &ok, 23.4)).is_ok());
    }
}
