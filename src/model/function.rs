//! Compiled scalar functions of one coordinate with exact first and second
//! derivatives (the joint-transform functions of the model format).
use super::format::FunctionSpec;

/// f(x), f′(x), f″(x).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FunctionValue {
    pub value: f64,
    pub d1: f64,
    pub d2: f64,
}

/// A compiled function; tables are validated (x strictly increasing, ≥ 2 points).
#[derive(Clone, Debug, PartialEq)]
pub enum Function {
    Linear { slope: f64, intercept: f64 },
    Constant { value: f64 },
    /// Natural cubic spline: knots x, values y, second derivatives m at the knots.
    Spline { x: Vec<f64>, y: Vec<f64>, m: Vec<f64> },
    PiecewiseLinear { x: Vec<f64>, y: Vec<f64> },
    /// OpenSim's SimmSpline (coefficients as `OpenSim/Common/SimmSpline.cpp`).
    SimmSpline(crate::osim::function::SimmSpline),
}

impl Function {
    /// Compiles a validated spec.
    pub fn from_spec(spec: Option<&FunctionSpec>) -> Function {
        match spec {
            None => Function::Linear { slope: 1.0, intercept: 0.0 },
            Some(FunctionSpec::Linear { slope, intercept }) => Function::Linear { slope: *slope, intercept: *intercept },
            Some(FunctionSpec::Constant { value }) => Function::Constant { value: *value },
            Some(FunctionSpec::Spline { x, y }) => Function::Spline { m: natural_spline_moments(x, y), x: x.clone(), y: y.clone() },
            Some(FunctionSpec::PiecewiseLinear { x, y }) => Function::PiecewiseLinear { x: x.clone(), y: y.clone() },
            Some(FunctionSpec::SimmSpline { x, y }) => Function::SimmSpline(crate::osim::function::SimmSpline::new(x.clone(), y.clone())),
        }
    }

    /// Whether the function is the identity (lets the engine skip the chain rule).
    pub fn is_identity(&self) -> bool {
        matches!(self, Function::Linear { slope, intercept } if *slope == 1.0 && *intercept == 0.0)
    }

    /// Value and derivatives at `x`. Tables are extrapolated linearly with the
    /// end slopes (f″ = 0 outside). At a piecewise-linear knot the right-hand slope is used.
    pub fn eval(&self, x: f64) -> FunctionValue {
        match self {
            Function::Linear { slope, intercept } => FunctionValue { value: slope * x + intercept, d1: *slope, d2: 0.0 },
            Function::Constant { value } => FunctionValue { value: *value, d1: 0.0, d2: 0.0 },
            Function::SimmSpline(sp) => {
                let (value, d1, d2) = sp.value_and_derivatives(x);
                FunctionValue { value, d1, d2 }
            }
            Function::PiecewiseLinear { x: xs, y: ys } => {
                let k = segment(xs, x);
                let s = (ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k]);
                FunctionValue { value: ys[k] + s * (x - xs[k]), d1: s, d2: 0.0 }
            }
            Function::Spline { x: xs, y: ys, m } => {
                let n = xs.len();
                if x < xs[0] || x > xs[n - 1] {
                    let (k, xe, ye) = if x < xs[0] { (0, xs[0], ys[0]) } else { (n - 2, xs[n - 1], ys[n - 1]) };
                    let h = xs[k + 1] - xs[k];
                    let t = if x < xs[0] { 0.0 } else { 1.0 };
                    let s = spline_slope(ys[k], ys[k + 1], m[k], m[k + 1], h, t);
                    return FunctionValue { value: ye + s * (x - xe), d1: s, d2: 0.0 };
                }
                let k = segment(xs, x);
                let h = xs[k + 1] - xs[k];
                let a = (xs[k + 1] - x) / h;
                let b = (x - xs[k]) / h;
                let value = a * ys[k] + b * ys[k + 1] + ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h * h / 6.0;
                let d1 = (ys[k + 1] - ys[k]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m[k] + (3.0 * b * b - 1.0) / 6.0 * h * m[k + 1];
                let d2 = a * m[k] + b * m[k + 1];
                FunctionValue { value, d1, d2 }
            }
        }
    }
}

fn spline_slope(y0: f64, y1: f64, m0: f64, m1: f64, h: f64, b: f64) -> f64 {
    let a = 1.0 - b;
    (y1 - y0) / h - (3.0 * a * a - 1.0) / 6.0 * h * m0 + (3.0 * b * b - 1.0) / 6.0 * h * m1
}

/// Index k of the segment [x_k, x_{k+1}] holding `x` (end segments outside).
fn segment(xs: &[f64], x: f64) -> usize {
    let n = xs.len();
    let mut lo = 0;
    let mut hi = n - 1;
    if x <= xs[0] {
        return 0;
    }
    if x >= xs[n - 1] {
        return n - 2;
    }
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if xs[mid] <= x {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Second derivatives at the knots of the natural cubic spline (m₀ = m_last = 0),
/// by the tridiagonal (Thomas) algorithm.
fn natural_spline_moments(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        let h0 = x[i] - x[i - 1];
        let h1 = x[i + 1] - x[i];
        let a = h0 / 6.0;
        let b = (h0 + h1) / 3.0;
        let cc = h1 / 6.0;
        let r = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
        let denom = b - a * c[i - 1];
        c[i] = cc / denom;
        d[i] = (r - a * d[i - 1]) / denom;
    }
    for i in (1..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_derivatives(f: &Function, xs: &[f64]) {
        let h = 1e-5;
        for &x in xs {
            let v = f.eval(x);
            let d1 = (f.eval(x + h).value - f.eval(x - h).value) / (2.0 * h);
            let d2 = (f.eval(x + h).d1 - f.eval(x - h).d1) / (2.0 * h);
            assert!((v.d1 - d1).abs() < 1e-7, "d1 at {x}: {} vs {d1}", v.d1);
            assert!((v.d2 - d2).abs() < 1e-5, "d2 at {x}: {} vs {d2}", v.d2);
        }
    }

    #[test]
    fn spline_interpolates_knots_and_has_exact_derivatives() {
        let f = Function::from_spec(Some(&FunctionSpec::Spline { x: vec![0.0, 0.5, 1.2, 2.0], y: vec![0.0, 0.3, -0.1, 0.4] }));
        for (x, y) in [(0.0, 0.0), (0.5, 0.3), (1.2, -0.1), (2.0, 0.4)] {
            assert!((f.eval(x).value - y).abs() < 1e-14);
        }
        assert!(f.eval(0.0).d2.abs() < 1e-14 && f.eval(2.0).d2.abs() < 1e-12, "natural end conditions");
        check_derivatives(&f, &[-0.3, 0.1, 0.7, 1.5, 1.99, 2.5]);
    }

    #[test]
    fn spline_through_a_line_is_the_line() {
        let f = Function::from_spec(Some(&FunctionSpec::Spline { x: vec![0.0, 1.0, 3.0], y: vec![1.0, 3.0, 7.0] }));
        let v = f.eval(2.2);
        assert!((v.value - 5.4).abs() < 1e-13 && (v.d1 - 2.0).abs() < 1e-13 && v.d2.abs() < 1e-13);
    }

    #[test]
    fn piecewise_linear_interpolates_and_extrapolates() {
        let f = Function::from_spec(Some(&FunctionSpec::PiecewiseLinear { x: vec![0.0, 1.0, 2.0], y: vec![0.0, 2.0, 1.0] }));
        assert_eq!(f.eval(0.5).value, 1.0);
        assert_eq!(f.eval(1.5).d1, -1.0);
        assert_eq!(f.eval(3.0).value, 0.0);
    }
}
