//! Bounded muscle-force distribution: Φ_min ≤ Φ ≤ Φ_max with rᵀΦ = T, solved by Clarabel.
//!
//! # Formulation
//! Unknowns are the normalised forces z_i = Φ_i / φ₀_i (dimensionless; φ₀ is the maximal
//! isometric force of muscle i, N), so that every variable is O(1) whatever the muscle size.
//! Clarabel minimises ½ zᵀPz + cᵀz subject to A z + s = b, s in a cone. Two objectives:
//!
//! * [`QpMode::MinNorm`] — seed 001 §2.2's constrained pseudo-inverse, minimum Σ Φ_i²:
//!   P = diag((φ₀_i/φ̄)²), c = 0, with φ̄ the mean φ₀ (dividing by φ̄² only rescales the
//!   objective). Without active bounds this is the Moore–Penrose solution Φ = (rᵀ)⁺ T.
//! * [`QpMode::Hybrid`] — closest to the EMG-driven forces, Σ ((Φ_i − Φ_emg,i)/φ₀_i)²:
//!   P = I, c = −Φ_emg/φ₀.
//!
//! # Row scaling (mixed units)
//! Row j of rᵀΦ = T is in N·m for a revolute coordinate (r in m) and in N for a prismatic one
//! (r dimensionless). Each row is divided by its torque capacity s_j = Σ_i |r_ij| φ₀_i (same
//! unit as T_j), recomputed every step, so that every scaled row is dimensionless with
//! coefficients in [−1, 1]. A row no muscle crosses (s_j below 1e-12 of the largest s) is scaled
//! by 1 of its own unit instead.
//!
//! # Infeasible torques
//! When T lies outside the interval hull of the torques the bounds allow (row by row, a cheap
//! certain test of unreachability) or when Clarabel reports the equality-constrained problem
//! (almost) primal infeasible or fails on it, the same data are solved in penalised form: extra free variables
//! t_j = (rᵀΦ − T)_j / s_j and the objective gains ½ w Σ t_j², with w = [`DEFAULT_PENALTY_WEIGHT`]
//! = 1e6 by default. The forces part of the objective is O(m) with gradients O(1), so the
//! scaled residual differs from the bounded least-squares optimum by O(1/w) ≈ 1e-6 of the
//! joint's torque capacity (a fraction of a mN·m for an arm), while the conditioning of the KKT
//! system stays far from Clarabel's regularisation level. The torque thus obtained is the
//! closest, in the s-weighted least-squares sense, that the bounds allow. The bounds are hard
//! constraints in both forms, so the step never fails for infeasibility. For T far out of
//! reach the penalised form is shifted and w rescaled so that its data stay O(1) (see the
//! comment in [`ForceSolver::solve`]); the residual then keeps a relative accuracy ~1/w.
//!
//! Everything Clarabel needs is built in [`ForceSolver::new`]; a step only overwrites values with
//! Clarabel's data-updating API (`update_P/q/A/b`; presolve, zero-dropping and equilibration are
//! disabled so that updates are always accepted and our scaling is the only one).
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::DMatrix;
use std::fmt;

/// Default weight w of the torque-residual penalty (dimensionless, see the module docs).
pub const DEFAULT_PENALTY_WEIGHT: f64 = 1e6;

/// Clarabel's gap and feasibility tolerances. Its default 1e-8 is on the objective, which is
/// quadratic in the forces: near an optimum of value ~0 (Hybrid with reachable Φ_emg) that
/// leaves the forces off by ~1e-4 φ₀; 1e-11 brings them to ~1e-6 φ₀ for a few more iterations.
const TOLERANCE: f64 = 1e-11;

/// Relative size under which a row's torque capacity counts as "no muscle crosses".
const EMPTY_ROW_RATIO: f64 = 1e-12;

/// Which muscle-force distribution to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QpMode {
    /// Minimum Σ Φ² (seed 001's constrained Moore–Penrose pseudo-inverse).
    MinNorm,
    /// Minimum Σ ((Φ − Φ_emg)/φ₀)²: closest to the EMG-driven forces.
    Hybrid,
}

/// Why the equality had to be replaced by a penalty.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PenaltyCause {
    /// T is unreachable within the bounds: outside the interval hull of each row's reachable
    /// torques, or certified so by Clarabel.
    Infeasible,
    /// Clarabel stopped on the equality form with this status (numerical trouble).
    EqualityFailed(SolverStatus),
}

/// Why a solve failed although the inputs were valid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FailReason {
    /// Clarabel's status on the equality-constrained form (`Unsolved` when the interval hull
    /// of the reachable torques already showed T out of reach and that form was skipped).
    pub equality: SolverStatus,
    /// Clarabel's status on the penalised form.
    pub penalised: SolverStatus,
}

impl fmt::Display for FailReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Clarabel stopped with {} on the equality form and {} on the penalised form",
            self.equality, self.penalised
        )
    }
}

/// Outcome of the most recent solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QpStatus {
    /// rᵀΦ = T within Clarabel's tolerances and the bounds.
    Solved,
    /// T could not be met: forces are bounded and the torque is the least-squares closest.
    Penalised(PenaltyCause),
    /// Neither form could be solved; the forces of this step are not valid.
    Failed(FailReason),
}

impl QpStatus {
    /// Small integer for an FMU output: 0 solved, 1 penalised, 2 failed.
    pub fn code(&self) -> i32 {
        match self {
            QpStatus::Solved => 0,
            QpStatus::Penalised(_) => 1,
            QpStatus::Failed(_) => 2,
        }
    }
}

impl fmt::Display for QpStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QpStatus::Solved => write!(f, "solved"),
            QpStatus::Penalised(PenaltyCause::Infeasible) => {
                write!(f, "penalised (torques unreachable within the force bounds)")
            }
            QpStatus::Penalised(PenaltyCause::EqualityFailed(s)) => {
                write!(f, "penalised (equality form stopped with {s})")
            }
            QpStatus::Failed(r) => write!(f, "failed: {r}"),
        }
    }
}

/// What a successful solve reports besides the forces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QpReport {
    /// [`QpStatus::Solved`] or [`QpStatus::Penalised`].
    pub status: QpStatus,
    /// ‖rᵀΦ − T‖₂ (N·m; prismatic rows contribute N).
    pub torque_residual: f64,
    /// Clarabel iterations over both forms.
    pub iterations: u32,
    /// Clarabel solves run: 1 (equality form only, or penalised form only when the interval
    /// hull showed T out of reach) or 2 (equality form found infeasible, then penalised).
    pub clarabel_solves: u32,
    /// Largest distance (N) by which Clarabel's forces lay outside the bounds before being put
    /// back on them (interior-point round-off, of the order of the tolerance times φ₀).
    pub bound_correction: f64,
}

/// Bad input or setup of the force solver.
#[derive(Clone, Debug, PartialEq)]
pub enum QpError {
    /// A size does not match what the solver was built for.
    Dimension { what: &'static str, expected: usize, got: usize },
    /// A NaN or infinite entry.
    NonFinite { what: &'static str, index: usize, value: f64 },
    /// φ₀ must be positive (N).
    NonPositivePhi0 { muscle: usize, value: f64 },
    /// Tensions cannot be negative (N).
    NegativeBound { muscle: usize, value: f64 },
    /// Φ_min above Φ_max (N).
    BoundsInverted { muscle: usize, min: f64, max: f64 },
    /// The penalty weight must be finite and positive.
    BadPenaltyWeight(f64),
    /// `Hybrid` needs Φ_emg.
    MissingEmg,
    /// A declared crossing names a coordinate that does not exist.
    BadCrossing { muscle: usize, coordinate: usize, coordinates: usize },
    /// A non-zero moment arm (m or dimensionless) where the crossings say there is none.
    OutsideCrossings { muscle: usize, coordinate: usize, value: f64 },
    /// Clarabel refused the problem at setup or update.
    Setup(String),
    /// Valid inputs, but Clarabel could not solve either form.
    Failed(FailReason),
}

impl fmt::Display for QpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QpError::Dimension { what, expected, got } => {
                write!(f, "{what}: expected size {expected}, got {got}")
            }
            QpError::NonFinite { what, index, value } => {
                write!(f, "{what}[{index}] is not finite ({value})")
            }
            QpError::NonPositivePhi0 { muscle, value } => {
                write!(f, "phi0[{muscle}] must be positive, got {value} N")
            }
            QpError::NegativeBound { muscle, value } => {
                write!(f, "phi_min[{muscle}] is negative ({value} N); tensions are >= 0")
            }
            QpError::BoundsInverted { muscle, min, max } => {
                write!(f, "muscle {muscle}: phi_min {min} N is above phi_max {max} N")
            }
            QpError::BadPenaltyWeight(w) => {
                write!(f, "penalty weight must be finite and positive, got {w}")
            }
            QpError::MissingEmg => write!(f, "hybrid mode needs phi_emg"),
            QpError::BadCrossing { muscle, coordinate, coordinates } => write!(
                f,
                "crossings of muscle {muscle} name coordinate {coordinate}, but there are {coordinates}"
            ),
            QpError::OutsideCrossings { muscle, coordinate, value } => write!(
                f,
                "moment arm of muscle {muscle} at coordinate {coordinate} is {value}, outside its declared crossings"
            ),
            QpError::Setup(s) => write!(f, "Clarabel setup: {s}"),
            QpError::Failed(r) => write!(f, "force QP failed: {r}"),
        }
    }
}

impl std::error::Error for QpError {}

/// Configuration fixed for the life of a [`ForceSolver`].
#[derive(Clone, Debug, PartialEq)]
pub struct ForceSolverConfig {
    /// Objective.
    pub mode: QpMode,
    /// Maximal isometric force φ₀ per muscle (N, > 0; seed 001 Table C).
    pub phi0_n: Vec<f64>,
    /// Penalty weight w (dimensionless, see the module docs).
    pub penalty_weight: f64,
    /// Clarabel iteration limit per form.
    pub max_iter: u32,
    /// Clarabel's iterative refinement of each KKT solve. Off by default: at this size
    /// (39×15) it more than doubles the solve time, and every test here (random problems,
    /// torques up to 1e6 times out of reach) meets its tolerances without it.
    pub iterative_refinement: bool,
    /// Per muscle, the coordinates whose moment arm can be non-zero (the joints its path
    /// crosses); `None` for all. Clarabel then factorises only these entries, which makes the
    /// solve faster; a non-zero moment arm outside the pattern is an error.
    pub crossings: Option<Vec<Vec<usize>>>,
}

impl ForceSolverConfig {
    /// `mode` with the default penalty weight and iteration limit.
    pub fn new(mode: QpMode, phi0_n: Vec<f64>) -> Self {
        Self {
            mode,
            phi0_n,
            penalty_weight: DEFAULT_PENALTY_WEIGHT,
            max_iter: 100,
            iterative_refinement: false,
            crossings: None,
        }
    }
}

/// One step's data.
#[derive(Clone, Copy, Debug)]
pub struct QpProblem<'a> {
    /// Moment arms r = −∂x/∂q (m×k; m for revolute, dimensionless for prismatic coordinates).
    pub moment_arms: &'a DMatrix<f64>,
    /// Generalized forces to produce, T (k; N·m revolute, N prismatic).
    pub torque: &'a [f64],
    /// Lower force bounds Φ_min (m; N, ≥ 0), e.g. the muscle model at u = 0.
    pub phi_min: &'a [f64],
    /// Upper force bounds Φ_max (m; N), e.g. the muscle model at u = 1.
    pub phi_max: &'a [f64],
    /// EMG-driven forces Φ_emg (m; N); required in `Hybrid`, ignored in `MinNorm`.
    pub phi_emg: Option<&'a [f64]>,
}

/// Muscle-force solver for m muscles and k coordinates, re-used across steps.
pub struct ForceSolver {
    m: usize,
    k: usize,
    mode: QpMode,
    phi0: Vec<f64>,
    penalty_weight: f64,
    equality: DefaultSolver<f64>,
    penalised: DefaultSolver<f64>,
    // Values in Clarabel's CSC order, rewritten every step.
    a_eq: Vec<f64>,
    a_pen: Vec<f64>,
    b: Vec<f64>,
    b_pen: Vec<f64>,
    t0: Vec<f64>,
    q_eq: Vec<f64>,
    q_pen: Vec<f64>,
    p_pen: Vec<f64>,
    row_scale: Vec<f64>,
    row_lo: Vec<f64>,
    row_hi: Vec<f64>,
    // Sparsity of the moment-arm block: coordinates per muscle, the same as an m×k mask
    // (row-major), and where each muscle's column starts in the CSC values.
    cross: Vec<Vec<usize>>,
    crosses: Vec<bool>,
    col_start: Vec<usize>,
    phi: Vec<f64>,
    torque_error: Vec<f64>,
    last_status: QpStatus,
}

impl fmt::Debug for ForceSolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ForceSolver")
            .field("muscles", &self.m)
            .field("coordinates", &self.k)
            .field("mode", &self.mode)
            .field("last_status", &self.last_status)
            .finish()
    }
}

fn settings(max_iter: u32, refine: bool) -> Result<DefaultSettings<f64>, QpError> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .equilibrate_enable(false)
        .max_iter(max_iter)
        .tol_gap_abs(TOLERANCE)
        .tol_gap_rel(TOLERANCE)
        .tol_feas(TOLERANCE)
        .iterative_refinement_enable(refine)
        .build()
        .map_err(|e| QpError::Setup(e.to_string()))
}

/// Constraint matrix: column i holds the moment-arm entries of muscle i in rows `cross[i]`
/// (equality rows 0..k), then +1 in row k+i (upper bound) and −1 in row k+m+i (lower bound);
/// with `extra`, k trailing columns carry −1 in row j (penalty variable t_j).
fn constraint_pattern(m: usize, k: usize, cross: &[Vec<usize>], extra: bool) -> CscMatrix<f64> {
    let ncols = if extra { m + k } else { m };
    let mut colptr = Vec::with_capacity(ncols + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for (i, rows) in cross.iter().enumerate() {
        for &j in rows {
            rowval.push(j);
            nzval.push(1.0);
        }
        rowval.push(k + i);
        nzval.push(1.0);
        rowval.push(k + m + i);
        nzval.push(-1.0);
        colptr.push(rowval.len());
    }
    if extra {
        for j in 0..k {
            rowval.push(j);
            nzval.push(-1.0);
            colptr.push(rowval.len());
        }
    }
    CscMatrix::new(k + 2 * m, ncols, colptr, rowval, nzval)
}

fn diagonal(values: &[f64]) -> CscMatrix<f64> {
    let n = values.len();
    CscMatrix::new(n, n, (0..=n).collect(), (0..n).collect(), values.to_vec())
}

impl ForceSolver {
    /// Builds both Clarabel problems for `m` muscles and `k` coordinates.
    pub fn new(m: usize, k: usize, config: &ForceSolverConfig) -> Result<Self, QpError> {
        if config.phi0_n.len() != m {
            return Err(QpError::Dimension { what: "phi0", expected: m, got: config.phi0_n.len() });
        }
        for (i, &p) in config.phi0_n.iter().enumerate() {
            if !p.is_finite() {
                return Err(QpError::NonFinite { what: "phi0", index: i, value: p });
            }
            if p <= 0.0 {
                return Err(QpError::NonPositivePhi0 { muscle: i, value: p });
            }
        }
        let w = config.penalty_weight;
        if !(w.is_finite() && w > 0.0) {
            return Err(QpError::BadPenaltyWeight(w));
        }
        let mean = config.phi0_n.iter().sum::<f64>() / m.max(1) as f64;
        let p_diag: Vec<f64> = match config.mode {
            QpMode::MinNorm => config.phi0_n.iter().map(|p| (p / mean) * (p / mean)).collect(),
            QpMode::Hybrid => vec![1.0; m],
        };
        let mut p_pen_diag = p_diag.clone();
        p_pen_diag.extend(std::iter::repeat_n(w, k));
        let p_pen = p_pen_diag.clone();
        let cones_eq = [SupportedConeT::ZeroConeT(k), SupportedConeT::NonnegativeConeT(2 * m)];
        let b = vec![0.0; k + 2 * m];
        let cross: Vec<Vec<usize>> = match &config.crossings {
            None => vec![(0..k).collect(); m],
            Some(c) => {
                if c.len() != m {
                    return Err(QpError::Dimension { what: "crossings", expected: m, got: c.len() });
                }
                let mut out = Vec::with_capacity(m);
                for (i, row) in c.iter().enumerate() {
                    if let Some(&j) = row.iter().find(|&&j| j >= k) {
                        return Err(QpError::BadCrossing { muscle: i, coordinate: j, coordinates: k });
                    }
                    let mut row = row.clone();
                    row.sort_unstable();
                    row.dedup();
                    out.push(row);
                }
                out
            }
        };
        let mut crosses = vec![false; m * k];
        let mut col_start = Vec::with_capacity(m);
        let mut start = 0;
        for (i, row) in cross.iter().enumerate() {
            for &j in row {
                crosses[i * k + j] = true;
            }
            col_start.push(start);
            start += row.len() + 2;
        }
        let a_eq = constraint_pattern(m, k, &cross, false);
        let a_pen = constraint_pattern(m, k, &cross, true);
        let q_eq = vec![0.0; m];
        let q_pen = vec![0.0; m + k];
        let setup = |e: clarabel::solver::SolverError| QpError::Setup(e.to_string());
        let equality = DefaultSolver::new(
            &diagonal(&p_diag),
            &q_eq,
            &a_eq,
            &b,
            &cones_eq,
            settings(config.max_iter, config.iterative_refinement)?,
        )
        .map_err(setup)?;
        let penalised = DefaultSolver::new(
            &diagonal(&p_pen_diag),
            &q_pen,
            &a_pen,
            &b,
            &cones_eq,
            settings(config.max_iter, config.iterative_refinement)?,
        )
        .map_err(setup)?;
        Ok(Self {
            m,
            k,
            mode: config.mode,
            phi0: config.phi0_n.clone(),
            penalty_weight: w,
            equality,
            penalised,
            a_eq: a_eq.nzval.clone(),
            a_pen: a_pen.nzval.clone(),
            b_pen: b.clone(),
            t0: vec![0.0; k],
            b,
            q_eq,
            q_pen,
            p_pen,
            row_scale: vec![1.0; k],
            row_lo: vec![0.0; k],
            row_hi: vec![0.0; k],
            cross,
            crosses,
            col_start,
            phi: vec![0.0; m],
            torque_error: vec![0.0; k],
            last_status: QpStatus::Solved,
        })
    }

    /// Number of muscles m.
    pub fn muscles(&self) -> usize {
        self.m
    }

    /// Number of coordinates k.
    pub fn coordinates(&self) -> usize {
        self.k
    }

    /// The objective this solver was built for.
    pub fn mode(&self) -> QpMode {
        self.mode
    }

    /// Penalty weight w in use.
    pub fn penalty_weight(&self) -> f64 {
        self.penalty_weight
    }

    /// Forces Φ of the last successful solve (N), within the bounds.
    pub fn forces(&self) -> &[f64] {
        &self.phi
    }

    /// rᵀΦ − T of the last successful solve (N·m revolute, N prismatic).
    pub fn torque_error(&self) -> &[f64] {
        &self.torque_error
    }

    /// Per-row torque capacities s_j = Σ_i |r_ij| φ₀_i used to scale the last problem.
    pub fn row_scale(&self) -> &[f64] {
        &self.row_scale
    }

    /// Status of the last solve, including [`QpStatus::Failed`].
    pub fn last_status(&self) -> QpStatus {
        self.last_status
    }

    fn validate(&self, p: &QpProblem<'_>) -> Result<(), QpError> {
        let (m, k) = (self.m, self.k);
        let r = p.moment_arms;
        if r.nrows() != m {
            return Err(QpError::Dimension { what: "moment_arms rows", expected: m, got: r.nrows() });
        }
        if r.ncols() != k {
            return Err(QpError::Dimension { what: "moment_arms columns", expected: k, got: r.ncols() });
        }
        check_vec("torque", p.torque, k)?;
        check_vec("phi_min", p.phi_min, m)?;
        check_vec("phi_max", p.phi_max, m)?;
        if let Some((index, &value)) = r.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(QpError::NonFinite { what: "moment_arms (column-major)", index, value });
        }
        for j in 0..k {
            for i in 0..m {
                if r[(i, j)] != 0.0 && !self.crosses[i * k + j] {
                    return Err(QpError::OutsideCrossings { muscle: i, coordinate: j, value: r[(i, j)] });
                }
            }
        }
        for i in 0..m {
            let (lo, hi) = (p.phi_min[i], p.phi_max[i]);
            if lo < 0.0 {
                return Err(QpError::NegativeBound { muscle: i, value: lo });
            }
            if lo > hi {
                return Err(QpError::BoundsInverted { muscle: i, min: lo, max: hi });
            }
        }
        if self.mode == QpMode::Hybrid {
            let emg = p.phi_emg.ok_or(QpError::MissingEmg)?;
            check_vec("phi_emg", emg, m)?;
        }
        Ok(())
    }

    /// Solves one step. Infeasible torques give [`QpStatus::Penalised`], never an error; an error
    /// means bad input or a numerical failure of Clarabel on both forms.
    pub fn solve(&mut self, p: &QpProblem<'_>) -> Result<QpReport, QpError> {
        self.validate(p)?;
        let (m, k) = (self.m, self.k);
        let r = p.moment_arms;

        let mut largest = 0.0f64;
        for j in 0..k {
            let s: f64 = (0..m).map(|i| r[(i, j)].abs() * self.phi0[i]).sum();
            self.row_scale[j] = s;
            largest = largest.max(s);
        }
        for s in self.row_scale.iter_mut() {
            if *s <= EMPTY_ROW_RATIO * largest || *s == 0.0 {
                *s = 1.0;
            }
        }
        // Column i of A holds r_ij φ₀_i / s_j in its rows, then +1 and −1 (see constraint_pattern).
        for (i, rows) in self.cross.iter().enumerate() {
            for (n, &j) in rows.iter().enumerate() {
                let v = r[(i, j)] * self.phi0[i] / self.row_scale[j];
                self.a_eq[self.col_start[i] + n] = v;
                self.a_pen[self.col_start[i] + n] = v;
            }
        }
        for j in 0..k {
            self.b[j] = p.torque[j] / self.row_scale[j];
        }
        for i in 0..m {
            self.b[k + i] = p.phi_max[i] / self.phi0[i];
            self.b[k + m + i] = -p.phi_min[i] / self.phi0[i];
        }
        if let (QpMode::Hybrid, Some(emg)) = (self.mode, p.phi_emg) {
            for (i, e) in emg.iter().enumerate() {
                self.q_eq[i] = -e / self.phi0[i];
                self.q_pen[i] = self.q_eq[i];
            }
        }

        // Interval hull [lo_j, hi_j] of each row's reachable scaled torques. T outside it is
        // certainly out of reach (the reachable set lies inside the hull), so the equality form
        // is skipped; inside it Clarabel decides.
        self.row_lo.fill(0.0);
        self.row_hi.fill(0.0);
        for (i, rows) in self.cross.iter().enumerate() {
            for (n, &j) in rows.iter().enumerate() {
                let a = self.a_eq[self.col_start[i] + n];
                let (x, y) = (a * p.phi_min[i] / self.phi0[i], a * p.phi_max[i] / self.phi0[i]);
                self.row_lo[j] += x.min(y);
                self.row_hi[j] += x.max(y);
            }
        }
        let mut rho = 0.0f64;
        for j in 0..k {
            let clamped = self.b[j].clamp(self.row_lo[j], self.row_hi[j]);
            self.t0[j] = clamped - self.b[j];
            rho = rho.max(self.t0[j].abs());
        }

        let upd = |e: clarabel::solver::DataUpdateError| QpError::Setup(e.to_string());
        let mut iterations = 0;
        let mut clarabel_solves = 0;
        let eq_status = if rho > 0.0 {
            SolverStatus::Unsolved
        } else {
            self.equality.update_A(&self.a_eq).map_err(upd)?;
            self.equality.update_b(&self.b).map_err(upd)?;
            if self.mode == QpMode::Hybrid {
                self.equality.update_q(&self.q_eq).map_err(upd)?;
            }
            self.equality.solve();
            clarabel_solves += 1;
            iterations += self.equality.solution.iterations;
            self.equality.solution.status
        };

        let status = if matches!(eq_status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
            self.phi.copy_from_slice(&self.equality.solution.x);
            QpStatus::Solved
        } else {
            // The residual t of an unreachable T can be ~1e4 (in units of the torque capacity)
            // while everything else is O(1); Clarabel then mistakes the problem for infeasible.
            // So t = t₀ + t̂ with t₀_j = clamp(T_j, lo_j, hi_j) − T_j from the hull above: the
            // rows keep O(1) right-hand sides clamp(T), the penalty becomes
            // ½w t̂² + w t₀·t̂ + const, and w is divided by ρ = ‖t₀‖∞ when ρ > 1 so that the
            // gradient w·t, hence the duals, stay O(w) (the forces' share of the objective
            // stays ~1/w of the residual's).
            self.b_pen.copy_from_slice(&self.b);
            for j in 0..k {
                self.b_pen[j] += self.t0[j];
            }
            let w_eff = self.penalty_weight / rho.max(1.0);
            for j in 0..k {
                self.p_pen[m + j] = w_eff;
                self.q_pen[m + j] = w_eff * self.t0[j];
            }
            self.penalised.update_P(&self.p_pen).map_err(upd)?;
            self.penalised.update_q(&self.q_pen).map_err(upd)?;
            self.penalised.update_A(&self.a_pen).map_err(upd)?;
            self.penalised.update_b(&self.b_pen).map_err(upd)?;
            self.penalised.solve();
            clarabel_solves += 1;
            iterations += self.penalised.solution.iterations;
            let pen_status = self.penalised.solution.status;
            if !matches!(pen_status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
                let reason = FailReason { equality: eq_status, penalised: pen_status };
                self.last_status = QpStatus::Failed(reason);
                return Err(QpError::Failed(reason));
            }
            self.phi.copy_from_slice(&self.penalised.solution.x[..m]);
            let cause = match eq_status {
                SolverStatus::Unsolved | SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                    PenaltyCause::Infeasible
                }
                other => PenaltyCause::EqualityFailed(other),
            };
            QpStatus::Penalised(cause)
        };

        // Back from z to Φ (N); interior-point round-off may leave Φ a hair outside the box.
        let mut correction = 0.0f64;
        for i in 0..m {
            let phi = self.phi[i] * self.phi0[i];
            let clipped = phi.clamp(p.phi_min[i], p.phi_max[i]);
            correction = correction.max((phi - clipped).abs());
            self.phi[i] = clipped;
        }
        let mut sq = 0.0;
        for j in 0..k {
            let t: f64 = (0..m).map(|i| r[(i, j)] * self.phi[i]).sum();
            self.torque_error[j] = t - p.torque[j];
            sq += self.torque_error[j] * self.torque_error[j];
        }
        self.last_status = status;
        Ok(QpReport { status, torque_residual: sq.sqrt(), iterations, clarabel_solves, bound_correction: correction })
    }
}

fn check_vec(what: &'static str, v: &[f64], n: usize) -> Result<(), QpError> {
    if v.len() != n {
        return Err(QpError::Dimension { what, expected: n, got: v.len() });
    }
    if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(QpError::NonFinite { what, index, value });
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index loops mirror the formulas they check
mod tests {
    use super::*;
    use crate::estimator::test_rng::TestRng;
    use nalgebra::DVector;

    /// A random problem: each muscle crosses 1..=3 coordinates with moment arms of either sign
    /// (0.5–5 cm), φ₀ 100–1500 N, passive floor 0–5 % of φ₀, ceiling 20–100 % of φ₀.
    fn random_problem(rng: &mut TestRng, m: usize, k: usize) -> (DMatrix<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let mut r = DMatrix::zeros(m, k);
        for i in 0..m {
            let crossings = 1 + rng.below(3.min(k));
            for _ in 0..crossings {
                let j = rng.below(k);
                let sign = if rng.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
                r[(i, j)] = sign * rng.uniform(0.005, 0.05);
            }
        }
        // Every coordinate is crossed by at least two muscles of opposite sign.
        for j in 0..k {
            r[((2 * j) % m, j)] = 0.02;
            r[((2 * j + 1) % m, j)] = -0.02;
        }
        let phi0: Vec<f64> = (0..m).map(|_| rng.uniform(100.0, 1500.0)).collect();
        let lo: Vec<f64> = phi0.iter().map(|p| p * rng.uniform(0.0, 0.05)).collect();
        let hi: Vec<f64> = phi0.iter().map(|p| p * rng.uniform(0.2, 1.0)).collect();
        (r, phi0, lo, hi)
    }

    fn torque_of(r: &DMatrix<f64>, phi: &[f64]) -> Vec<f64> {
        (r.transpose() * DVector::from_column_slice(phi)).as_slice().to_vec()
    }

    fn assert_within_bounds(phi: &[f64], lo: &[f64], hi: &[f64]) {
        for i in 0..phi.len() {
            assert!(phi[i] >= lo[i] && phi[i] <= hi[i], "muscle {i}: {} outside [{}, {}]", phi[i], lo[i], hi[i]);
        }
    }

    /// Stationarity with bound multipliers: g = ∇cost + rλ vanishes on free muscles, is ≥ 0 at
    /// lower and ≤ 0 at upper bounds, with λ fitted by least squares on the free muscles.
    /// Returns false when fewer muscles are free than coordinates (λ not determined).
    fn check_kkt(r: &DMatrix<f64>, grad: &[f64], phi: &[f64], lo: &[f64], hi: &[f64], phi0: &[f64]) -> bool {
        let (m, k) = r.shape();
        let tol_active = |i: usize| 1e-6 * phi0[i];
        let free: Vec<usize> =
            (0..m).filter(|&i| phi[i] > lo[i] + tol_active(i) && phi[i] < hi[i] - tol_active(i)).collect();
        if free.len() < k {
            return false;
        }
        let rf = DMatrix::from_fn(free.len(), k, |a, j| r[(free[a], j)]);
        let gf = DVector::from_iterator(free.len(), free.iter().map(|&i| grad[i]));
        let lambda = -rf.clone().svd(true, true).solve(&gf, 1e-12).expect("svd solve");
        let g = DVector::from_column_slice(grad) + r * &lambda;
        let scale = grad.iter().map(|v| v.abs()).fold(1e-12, f64::max);
        for i in 0..m {
            let gi = g[i] / scale;
            if free.contains(&i) {
                assert!(gi.abs() < 1e-5, "free muscle {i}: stationarity {gi}");
            } else if phi[i] <= lo[i] + tol_active(i) {
                assert!(gi > -1e-5, "muscle {i} at lower bound with g = {gi}");
            } else {
                assert!(gi < 1e-5, "muscle {i} at upper bound with g = {gi}");
            }
        }
        true
    }

    #[test]
    fn min_norm_equals_moore_penrose_when_bounds_inactive() {
        let mut rng = TestRng::new(1);
        let (m, k) = (8, 3);
        let mut checked = 0;
        for _ in 0..200 {
            let (r, phi0, _, _) = random_problem(&mut rng, m, k);
            // Φ* = r c lies in range(r), so it is the minimum-norm solution of rᵀΦ = rᵀΦ*.
            let c = DVector::from_fn(k, |_, _| rng.uniform(-20000.0, 20000.0));
            let mut r = r;
            for i in 0..m {
                if (r.row(i) * &c)[0] < 0.0 {
                    r.row_mut(i).neg_mut();
                }
            }
            let star = &r * c;
            if star.min() < 20.0 {
                continue;
            }
            let t = torque_of(&r, star.as_slice());
            let pinv = r.transpose().pseudo_inverse(1e-12).expect("pinv");
            let mp = &pinv * DVector::from_column_slice(&t);
            let lo = vec![0.0; m];
            let hi = vec![1e5; m];
            let mut s = ForceSolver::new(m, k, &ForceSolverConfig::new(QpMode::MinNorm, phi0)).expect("new");
            let rep = s
                .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: None })
                .expect("solve");
            assert_eq!(rep.status, QpStatus::Solved);
            for i in 0..m {
                assert!((s.forces()[i] - mp[i]).abs() < 1e-6 * mp.amax(), "muscle {i}: {} vs MP {}", s.forces()[i], mp[i]);
            }
            checked += 1;
        }
        assert!(checked >= 10, "only {checked} cases had inactive bounds");
    }

    #[test]
    fn kkt_conditions_hold_on_random_feasible_problems() {
        let mut rng = TestRng::new(2);
        let (m, k) = (12, 4);
        let mut checked = 0;
        for case in 0..60 {
            let (r, phi0, lo, hi) = random_problem(&mut rng, m, k);
            let feas: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
            let t = torque_of(&r, &feas);
            let emg: Vec<f64> = (0..m).map(|i| rng.uniform(0.0, phi0[i])).collect();
            for mode in [QpMode::MinNorm, QpMode::Hybrid] {
                let mut s = ForceSolver::new(m, k, &ForceSolverConfig::new(mode, phi0.clone())).expect("new");
                let rep = s
                    .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: Some(&emg) })
                    .expect("solve");
                assert_eq!(rep.status, QpStatus::Solved, "case {case} {mode:?}");
                let phi = s.forces();
                assert_within_bounds(phi, &lo, &hi);
                let tnorm = t.iter().map(|v| v * v).sum::<f64>().sqrt();
                assert!(rep.torque_residual <= 1e-6 * tnorm, "case {case}: residual {}", rep.torque_residual);
                let grad: Vec<f64> = match mode {
                    QpMode::MinNorm => phi.to_vec(),
                    QpMode::Hybrid => (0..m).map(|i| (phi[i] - emg[i]) / (phi0[i] * phi0[i])).collect(),
                };
                if check_kkt(&r, &grad, phi, &lo, &hi, &phi0) {
                    checked += 1;
                }
            }
        }
        assert!(checked >= 60, "KKT checked on only {checked} solves");
    }

    #[test]
    fn hybrid_returns_emg_forces_that_already_meet_the_torque() {
        let mut rng = TestRng::new(3);
        let (m, k) = (10, 3);
        for _ in 0..20 {
            let (r, phi0, lo, hi) = random_problem(&mut rng, m, k);
            let emg: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
            let t = torque_of(&r, &emg);
            let mut s = ForceSolver::new(m, k, &ForceSolverConfig::new(QpMode::Hybrid, phi0.clone())).expect("new");
            let rep = s
                .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: Some(&emg) })
                .expect("solve");
            assert_eq!(rep.status, QpStatus::Solved);
            for i in 0..m {
                assert!((s.forces()[i] - emg[i]).abs() < 1e-6 * phi0[i], "muscle {i}: {} vs {}", s.forces()[i], emg[i]);
            }
        }
    }

    #[test]
    fn unreachable_torque_is_penalised_to_the_closest_bounded_torque() {
        // One coordinate, three flexors: the most they can do is Σ r Φ_max.
        let r = DMatrix::from_column_slice(3, 1, &[0.02, 0.03, 0.04]);
        let lo = [1.0, 2.0, 3.0];
        let hi = [100.0, 200.0, 300.0];
        let cap = 0.02 * 100.0 + 0.03 * 200.0 + 0.04 * 300.0;
        for mode in [QpMode::MinNorm, QpMode::Hybrid] {
            let mut s = ForceSolver::new(3, 1, &ForceSolverConfig::new(mode, vec![500.0, 600.0, 700.0])).expect("new");
            let t = [cap + 5.0];
            let rep = s
                .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: Some(&lo) })
                .expect("solve");
            assert_eq!(rep.status, QpStatus::Penalised(PenaltyCause::Infeasible));
            for i in 0..3 {
                assert!((s.forces()[i] - hi[i]).abs() < 1e-4, "{mode:?} muscle {i}: {}", s.forces()[i]);
            }
            assert!((rep.torque_residual - 5.0).abs() < 1e-4, "residual {}", rep.torque_residual);
            assert!((s.torque_error()[0] + 5.0).abs() < 1e-4);
        }
    }

    #[test]
    fn penalised_torque_satisfies_bounded_least_squares_optimality() {
        let mut rng = TestRng::new(4);
        let (m, k) = (9, 3);
        let mut penalised = 0;
        for case in 0..40 {
            let (r, phi0, lo, hi) = random_problem(&mut rng, m, k);
            // Up to 1e5 times beyond reach, where the shifted penalised form matters.
            let reach = [1.0, 1e2, 1e5][case % 3];
            let t: Vec<f64> = (0..k).map(|_| reach * rng.uniform(-200.0, 200.0)).collect();
            let mut s = ForceSolver::new(m, k, &ForceSolverConfig::new(QpMode::MinNorm, phi0.clone())).expect("new");
            let rep = s
                .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: None })
                .expect("solve");
            let phi = s.forces();
            assert_within_bounds(phi, &lo, &hi);
            if rep.status == QpStatus::Solved {
                continue;
            }
            assert_eq!(rep.status, QpStatus::Penalised(PenaltyCause::Infeasible));
            penalised += 1;
            // Gradient of ½‖(rᵀΦ − T)/s‖² in z = Φ/φ₀: h_i = Σ_j (r_ij φ₀_i / s_j)(e_j / s_j),
            // compared with the scaled residual's size (the penalty keeps ~1e-6 of it).
            let e = s.torque_error();
            let sc = s.row_scale();
            let size = (0..k).map(|j| (e[j] / sc[j]).abs()).fold(1.0, f64::max);
            for i in 0..m {
                let h: f64 = (0..k).map(|j| r[(i, j)] * phi0[i] / sc[j] * e[j] / sc[j]).sum::<f64>() / size;
                let at_lo = phi[i] <= lo[i] + 1e-6 * phi0[i];
                let at_hi = phi[i] >= hi[i] - 1e-6 * phi0[i];
                if at_lo && !at_hi {
                    assert!(h > -1e-4, "case {case}: muscle {i} at lower bound, h = {h}");
                } else if at_hi && !at_lo {
                    assert!(h < 1e-4, "case {case}: muscle {i} at upper bound, h = {h}");
                } else if !at_lo && !at_hi {
                    assert!(h.abs() < 1e-4, "case {case}: free muscle {i}, h = {h}");
                }
            }
        }
        assert!(penalised >= 20, "only {penalised} infeasible cases");
    }

    #[test]
    fn jointly_unreachable_torque_inside_the_row_hulls_is_found_by_clarabel() {
        // One muscle on two joints: each row alone can reach 2 N·m, but (2, 0) needs Φ = 100
        // and Φ = 0 at once. Least squares: min (0.02Φ − 2)² + (0.02Φ)² at Φ = 50 N.
        let r = DMatrix::from_row_slice(1, 2, &[0.02, 0.02]);
        let mut s = ForceSolver::new(1, 2, &ForceSolverConfig::new(QpMode::MinNorm, vec![100.0])).expect("new");
        let rep = s
            .solve(&QpProblem { moment_arms: &r, torque: &[2.0, 0.0], phi_min: &[0.0], phi_max: &[100.0], phi_emg: None })
            .expect("solve");
        assert_eq!(rep.status, QpStatus::Penalised(PenaltyCause::Infeasible));
        assert_eq!(rep.clarabel_solves, 2);
        assert!((s.forces()[0] - 50.0).abs() < 1e-4, "{}", s.forces()[0]);
        assert!((rep.torque_residual - 2f64.sqrt()).abs() < 1e-6, "{}", rep.torque_residual);
    }

    #[test]
    fn torque_a_million_times_out_of_reach_is_still_penalised() {
        let r = DMatrix::from_column_slice(3, 1, &[0.02, -0.03, 0.04]);
        let lo = [1.0, 2.0, 3.0];
        let hi = [100.0, 200.0, 300.0];
        let cap = 0.02 * 100.0 - 0.03 * 2.0 + 0.04 * 300.0;
        let mut s = ForceSolver::new(3, 1, &ForceSolverConfig::new(QpMode::MinNorm, vec![500.0; 3])).expect("new");
        let t = [1e6 * cap];
        let rep = s
            .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: None })
            .expect("solve");
        assert_eq!(rep.status, QpStatus::Penalised(PenaltyCause::Infeasible));
        assert_eq!(rep.clarabel_solves, 1, "outside the row hull: the equality form is skipped");
        let expect = [hi[0], lo[1], hi[2]];
        for i in 0..3 {
            assert!((s.forces()[i] - expect[i]).abs() < 1e-4 * hi[i], "muscle {i}: {}", s.forces()[i]);
        }
        assert!((rep.torque_residual - (t[0] - cap)).abs() < 1e-9 * t[0], "{}", rep.torque_residual);
    }

    /// Moment arms shaped like seed 001's arm: 39 muscles, 15 coordinates of which the last 3
    /// are prismatic (dimensionless r, a fraction of the line of action).
    fn arm_sized(rng: &mut TestRng) -> (DMatrix<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut r, phi0, lo, hi) = random_problem(rng, 39, 15);
        for i in 0..39 {
            for j in 12..15 {
                if r[(i, j)] != 0.0 {
                    r[(i, j)] = r[(i, j)].signum() * rng.uniform(0.1, 0.9);
                }
            }
        }
        (r, phi0, lo, hi)
    }

    #[test]
    fn arm_sized_problems_are_solved_within_bounds() {
        let mut rng = TestRng::new(5);
        for mode in [QpMode::MinNorm, QpMode::Hybrid] {
            let (r0, phi0, _, _) = arm_sized(&mut rng);
            let mut s = ForceSolver::new(39, 15, &ForceSolverConfig::new(mode, phi0.clone())).expect("new");
            for step in 0..10 {
                // Same solver across steps, new data each time (as along a trial).
                let (mut r, _, lo, hi) = arm_sized(&mut rng);
                for (a, b) in r.iter_mut().zip(r0.iter()) {
                    if *b == 0.0 {
                        *a = 0.0;
                    }
                }
                let feas: Vec<f64> = (0..39).map(|i| rng.uniform(lo[i], hi[i])).collect();
                let t = torque_of(&r, &feas);
                let emg: Vec<f64> = (0..39).map(|i| rng.uniform(0.0, hi[i])).collect();
                let rep = s
                    .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: Some(&emg) })
                    .expect("solve");
                assert_eq!(rep.status, QpStatus::Solved, "{mode:?} step {step}");
                assert_within_bounds(s.forces(), &lo, &hi);
                let tnorm = t.iter().map(|v| v * v).sum::<f64>().sqrt();
                assert!(rep.torque_residual < 1e-6 * tnorm, "{mode:?} step {step}: {}", rep.torque_residual);
                assert!(rep.iterations > 0);
                // Twice the achievable torque on every coordinate cannot be met.
                let big: Vec<f64> = t.iter().map(|v| 1e3 * v.signum() * v.abs().max(1.0)).collect();
                let rep = s
                    .solve(&QpProblem { moment_arms: &r, torque: &big, phi_min: &lo, phi_max: &hi, phi_emg: Some(&emg) })
                    .expect("solve");
                assert!(matches!(rep.status, QpStatus::Penalised(_)), "{mode:?} step {step}: {:?}", rep.status);
                assert_within_bounds(s.forces(), &lo, &hi);
            }
        }
    }

    #[test]
    fn uncrossed_coordinate_is_solved_at_zero_torque_and_penalised_otherwise() {
        let r = DMatrix::from_row_slice(3, 2, &[0.02, 0.0, -0.03, 0.0, 0.01, 0.0]);
        let lo = [0.0; 3];
        let hi = [500.0; 3];
        let mut s = ForceSolver::new(3, 2, &ForceSolverConfig::new(QpMode::MinNorm, vec![500.0; 3])).expect("new");
        let rep = s
            .solve(&QpProblem { moment_arms: &r, torque: &[1.0, 0.0], phi_min: &lo, phi_max: &hi, phi_emg: None })
            .expect("solve");
        assert_eq!(rep.status, QpStatus::Solved);
        assert!(rep.torque_residual < 1e-6);
        let rep = s
            .solve(&QpProblem { moment_arms: &r, torque: &[1.0, 2.0], phi_min: &lo, phi_max: &hi, phi_emg: None })
            .expect("solve");
        assert!(matches!(rep.status, QpStatus::Penalised(_)));
        assert!((rep.torque_residual - 2.0).abs() < 1e-4, "{}", rep.torque_residual);
    }

    #[test]
    fn pinned_muscles_with_equal_bounds_stay_pinned() {
        let r = DMatrix::from_column_slice(3, 1, &[0.02, -0.03, 0.04]);
        let lo = [50.0, 0.0, 0.0];
        let hi = [50.0, 400.0, 400.0];
        let mut s = ForceSolver::new(3, 1, &ForceSolverConfig::new(QpMode::MinNorm, vec![400.0; 3])).expect("new");
        let rep = s
            .solve(&QpProblem { moment_arms: &r, torque: &[3.0], phi_min: &lo, phi_max: &hi, phi_emg: None })
            .expect("solve");
        assert!(matches!(rep.status, QpStatus::Solved | QpStatus::Penalised(_)), "{:?}", rep.status);
        assert_eq!(s.forces()[0], 50.0);
        assert!(rep.torque_residual < 1e-5, "{}", rep.torque_residual);
    }

    #[test]
    fn iterative_refinement_gives_the_same_forces() {
        let mut rng = TestRng::new(6);
        let (r, phi0, lo, hi) = arm_sized(&mut rng);
        let feas: Vec<f64> = (0..39).map(|i| rng.uniform(lo[i], hi[i])).collect();
        let t = torque_of(&r, &feas);
        let p = QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: None };
        let plain = ForceSolverConfig::new(QpMode::MinNorm, phi0.clone());
        let refined = ForceSolverConfig { iterative_refinement: true, ..plain.clone() };
        let mut a = ForceSolver::new(39, 15, &plain).expect("new");
        let mut b = ForceSolver::new(39, 15, &refined).expect("new");
        assert_eq!(a.solve(&p).expect("solve").status, QpStatus::Solved);
        assert_eq!(b.solve(&p).expect("solve").status, QpStatus::Solved);
        for i in 0..39 {
            assert!((a.forces()[i] - b.forces()[i]).abs() < 1e-6 * phi0[i], "muscle {i}");
        }
    }

    #[test]
    fn declared_crossings_give_the_same_forces_as_the_dense_pattern() {
        let mut rng = TestRng::new(7);
        let (r, phi0, lo, hi) = arm_sized(&mut rng);
        let cross: Vec<Vec<usize>> = (0..39).map(|i| (0..15).filter(|&j| r[(i, j)] != 0.0).rev().collect()).collect();
        let feas: Vec<f64> = (0..39).map(|i| rng.uniform(lo[i], hi[i])).collect();
        let t = torque_of(&r, &feas);
        let big: Vec<f64> = t.iter().map(|v| 50.0 * v.signum() * v.abs().max(1.0)).collect();
        for mode in [QpMode::MinNorm, QpMode::Hybrid] {
            let dense = ForceSolverConfig::new(mode, phi0.clone());
            let sparse = ForceSolverConfig { crossings: Some(cross.clone()), ..dense.clone() };
            let mut a = ForceSolver::new(39, 15, &dense).expect("new");
            let mut b = ForceSolver::new(39, 15, &sparse).expect("new");
            for torque in [&t, &big] {
                let p = QpProblem { moment_arms: &r, torque, phi_min: &lo, phi_max: &hi, phi_emg: Some(&feas) };
                let (ra, rb) = (a.solve(&p).expect("dense"), b.solve(&p).expect("sparse"));
                assert_eq!(ra.status, rb.status);
                for i in 0..39 {
                    assert!((a.forces()[i] - b.forces()[i]).abs() < 1e-6 * phi0[i], "{mode:?} muscle {i}");
                }
            }
        }
        // A moment arm outside the declared crossings is refused.
        let mut r2 = r.clone();
        let (i, j) = (0..15).map(|j| (0, j)).find(|&(i, j)| r[(i, j)] == 0.0).expect("an uncrossed coordinate");
        r2[(i, j)] = 0.01;
        let cfg = ForceSolverConfig { crossings: Some(cross.clone()), ..ForceSolverConfig::new(QpMode::MinNorm, phi0.clone()) };
        let mut s = ForceSolver::new(39, 15, &cfg).expect("new");
        let p = QpProblem { moment_arms: &r2, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: None };
        assert!(matches!(s.solve(&p), Err(QpError::OutsideCrossings { muscle: 0, coordinate, .. }) if coordinate == j));
        let bad = ForceSolverConfig { crossings: Some(vec![vec![15]; 39]), ..cfg };
        assert!(matches!(ForceSolver::new(39, 15, &bad), Err(QpError::BadCrossing { coordinate: 15, .. })));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
        /// Whatever the torque, reachable or not: bounds hold, no error, and a Solved status
        /// means the torque is met.
        #[test]
        fn bounds_always_hold(seed in 0u64..u64::MAX, reach in 0.0f64..6.0, hybrid in proptest::bool::ANY) {
            let mut rng = TestRng::new(seed);
            let (m, k) = (12, 4);
            let (r, phi0, lo, hi) = random_problem(&mut rng, m, k);
            let feas: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
            let scale = 10f64.powf(reach) / 10.0;
            let t: Vec<f64> = torque_of(&r, &feas).iter().map(|v| v * scale).collect();
            let mode = if hybrid { QpMode::Hybrid } else { QpMode::MinNorm };
            let mut s = ForceSolver::new(m, k, &ForceSolverConfig::new(mode, phi0)).expect("new");
            let rep = s
                .solve(&QpProblem { moment_arms: &r, torque: &t, phi_min: &lo, phi_max: &hi, phi_emg: Some(&feas) })
                .expect("solve");
            for i in 0..m {
                proptest::prop_assert!(s.forces()[i] >= lo[i] && s.forces()[i] <= hi[i]);
            }
            let tnorm = t.iter().map(|v| v * v).sum::<f64>().sqrt();
            if rep.status == QpStatus::Solved {
                proptest::prop_assert!(rep.torque_residual <= 1e-6 * tnorm.max(1.0), "residual {}", rep.torque_residual);
            } else {
                proptest::prop_assert!(matches!(rep.status, QpStatus::Penalised(_)));
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let r = DMatrix::from_column_slice(2, 1, &[0.02, -0.03]);
        let mut s = ForceSolver::new(2, 1, &ForceSolverConfig::new(QpMode::Hybrid, vec![400.0; 2])).expect("new");
        let ok_lo = [0.0, 0.0];
        let ok_hi = [100.0, 100.0];
        let base = QpProblem { moment_arms: &r, torque: &[1.0], phi_min: &ok_lo, phi_max: &ok_hi, phi_emg: Some(&ok_lo) };
        assert!(matches!(s.solve(&QpProblem { torque: &[f64::NAN], ..base }), Err(QpError::NonFinite { what: "torque", .. })));
        assert!(matches!(
            s.solve(&QpProblem { phi_min: &[0.0, 200.0], ..base }),
            Err(QpError::BoundsInverted { muscle: 1, .. })
        ));
        assert!(matches!(s.solve(&QpProblem { phi_min: &[-1.0, 0.0], ..base }), Err(QpError::NegativeBound { muscle: 0, .. })));
        assert!(matches!(s.solve(&QpProblem { phi_emg: None, ..base }), Err(QpError::MissingEmg)));
        assert!(matches!(s.solve(&QpProblem { torque: &[1.0, 2.0], ..base }), Err(QpError::Dimension { what: "torque", .. })));
        assert!(matches!(
            ForceSolver::new(2, 1, &ForceSolverConfig::new(QpMode::MinNorm, vec![400.0, 0.0])),
            Err(QpError::NonPositivePhi0 { muscle: 1, .. })
        ));
        let msg = QpError::BoundsInverted { muscle: 4, min: 3.0, max: 2.0 }.to_string();
        assert!(msg.contains("muscle 4") && msg.contains('3') && msg.contains('2'), "{msg}");
        assert!(s.solve(&base).is_ok());
    }
}
