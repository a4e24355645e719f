//! The squeeze-force linear programs of softgrasp-core, solved by its own simplex
//! (`softgrasp_core::lp`, the baseline) and by two maintained pure-Rust solvers: `microlp`
//! (sparse revised simplex) and `clarabel` (interior point). Prints, per problem, each
//! solver's median time per solve (building its problem included), the ratio to the baseline
//! measured in the same run, its objective's relative difference from a reference (the
//! closed form where the thesis has one, otherwise the baseline's) and its largest constraint
//! violation.
//!
//! Run (from the repository root):
//!
//! ```text
//! cargo run --release --manifest-path benchmarks/lp/Cargo.toml
//! ```
//!
//! `--quick` (after `--`) runs fewer repetitions (a smoke test, not a measurement).

use std::hint::black_box;
use std::time::{Duration, Instant};

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};
use softgrasp_core::equilibrium::planar::squeeze_program_parts;
use softgrasp_core::equilibrium::{
    CylinderGrasp, FingerContact, ForceModel, Load, effective_half_angle, least_squeeze,
    min_normal_force_closed_form,
};
use softgrasp_core::lp::{LinearProgram, LpOutcome, Relation};
use softgrasp_core::patch::PressureProfile;

/// `min cᵀx, A_eq x = b_eq, A_le x ≤ b_le, x ≥ 0` with dense rows.
#[derive(Clone)]
struct Program {
    c: Vec<f64>,
    eq: Vec<(Vec<f64>, f64)>,
    le: Vec<(Vec<f64>, f64)>,
}

#[derive(Debug)]
enum Answer {
    Optimal { objective: f64, x: Vec<f64> },
    Infeasible,
    Failed(String),
}

impl Program {
    fn n(&self) -> usize {
        self.c.len()
    }

    /// Largest violation of `A_eq x = b_eq`, `A_le x ≤ b_le`, `x ≥ 0`.
    fn violation(&self, x: &[f64]) -> f64 {
        let dot = |r: &[f64]| r.iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
        let eq = self.eq.iter().map(|(r, b)| (dot(r) - b).abs());
        let le = self.le.iter().map(|(r, b)| (dot(r) - b).max(0.0));
        let bounds = x.iter().map(|v| (-v).max(0.0));
        eq.chain(le).chain(bounds).fold(0.0, f64::max)
    }
}

// ---------------------------------------------------------------- the three solvers

fn solve_baseline(p: &Program) -> Answer {
    let mut lp = LinearProgram::new(p.c.clone());
    for (r, b) in &p.eq {
        lp.add_eq(r.clone(), *b).unwrap();
    }
    for (r, b) in &p.le {
        lp.add_le(r.clone(), *b).unwrap();
    }
    match lp.solve() {
        Ok(LpOutcome::Optimal { x, objective }) => Answer::Optimal { objective, x },
        Ok(LpOutcome::Infeasible) => Answer::Infeasible,
        Ok(LpOutcome::Unbounded) => Answer::Failed("unbounded".into()),
        Err(e) => Answer::Failed(e.to_string()),
    }
}

fn solve_microlp(p: &Program) -> Answer {
    use microlp::{ComparisonOp, Error, OptimizationDirection, Problem};
    let mut pb = Problem::new(OptimizationDirection::Minimize);
    let vars: Vec<_> =
        p.c.iter()
            .map(|&c| pb.add_var(c, (0.0, f64::INFINITY)))
            .collect();
    let terms = |r: &[f64]| -> Vec<(microlp::Variable, f64)> {
        r.iter()
            .zip(&vars)
            .filter(|(a, _)| **a != 0.0)
            .map(|(a, v)| (*v, *a))
            .collect()
    };
    for (r, b) in &p.eq {
        pb.add_constraint(terms(r), ComparisonOp::Eq, *b);
    }
    for (r, b) in &p.le {
        pb.add_constraint(terms(r), ComparisonOp::Le, *b);
    }
    match pb.solve() {
        Ok(out) => match out.into_solution() {
            Ok(sol) => Answer::Optimal {
                objective: sol.objective(),
                x: vars.iter().map(|v| sol.var_value(*v)).collect(),
            },
            Err(_) => Answer::Failed("interrupted".into()),
        },
        Err(Error::Infeasible) => Answer::Infeasible,
        Err(e) => Answer::Failed(format!("{e:?}")),
    }
}

fn solve_clarabel(p: &Program) -> Answer {
    clarabel_with(p, None)
}

/// Clarabel at tolerances 1e-12 (default 1e-8): its accuracy brought near the simplex's.
fn solve_clarabel_tight(p: &Program) -> Answer {
    clarabel_with(p, Some(1e-12))
}

fn clarabel_with(p: &Program, tol: Option<f64>) -> Answer {
    let n = p.n();
    let (m_eq, m_le) = (p.eq.len(), p.le.len());
    let m = m_eq + m_le + n;
    // Rows: equalities (zero cone), inequalities and −x ≤ 0 (non-negative cone): A x + s = b.
    let (mut colptr, mut rowval, mut nzval) = (vec![0usize], Vec::new(), Vec::new());
    for j in 0..n {
        for (i, (r, _)) in p.eq.iter().chain(&p.le).enumerate() {
            if r[j] != 0.0 {
                rowval.push(i);
                nzval.push(r[j]);
            }
        }
        rowval.push(m_eq + m_le + j);
        nzval.push(-1.0);
        colptr.push(rowval.len());
    }
    let a = CscMatrix::new(m, n, colptr, rowval, nzval);
    let mut b: Vec<f64> = p.eq.iter().chain(&p.le).map(|(_, b)| *b).collect();
    b.resize(m, 0.0);
    let pm = CscMatrix::<f64>::zeros((n, n));
    let cones = [ZeroConeT(m_eq), NonnegativeConeT(m_le + n)];
    let mut builder = DefaultSettingsBuilder::default();
    builder.verbose(false);
    if let Some(tol) = tol {
        builder
            .tol_gap_abs(tol)
            .tol_gap_rel(tol)
            .tol_feas(tol)
            .tol_ktratio(tol.sqrt());
    }
    let settings = builder.build().unwrap();
    let mut s = match DefaultSolver::new(&pm, &p.c, &a, &b, &cones, settings) {
        Ok(s) => s,
        Err(e) => return Answer::Failed(format!("{e:?}")),
    };
    s.solve();
    match s.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Answer::Optimal {
            objective: s.solution.obj_val,
            x: s.solution.x.clone(),
        },
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Answer::Infeasible,
        st => Answer::Failed(format!("{st:?}")),
    }
}

type Solver = (&'static str, fn(&Program) -> Answer);
const SOLVERS: [Solver; 4] = [
    ("lp.rs", solve_baseline),
    ("microlp", solve_microlp),
    ("clarabel", solve_clarabel),
    ("clar-1e-12", solve_clarabel_tight),
];

// ---------------------------------------------------------------- the problems

/// The planar program of `equilibrium::planar::least_squeeze`, from the core itself (unit
/// load, unit length); returns it and the load scale (`N* = objective × scale`).
fn planar_program(fingers: &[FingerContact], load: &Load) -> (Program, f64) {
    let (lp, scale) = squeeze_program_parts(fingers, load)
        .expect("valid thesis grasp")
        .expect("a non-zero load");
    let (c, rows) = lp.parts();
    let (mut eq, mut le) = (Vec::new(), Vec::new());
    for (row, rel, rhs) in rows {
        match rel {
            Relation::Eq => eq.push((row.clone(), *rhs)),
            Relation::Le => le.push((row.clone(), *rhs)),
        }
    }
    (
        Program {
            c: c.to_vec(),
            eq,
            le,
        },
        scale,
    )
}

struct Finger3 {
    /// Patch centre direction (unit), i.e. minus the inward normal at the patch centre.
    dir: [f64; 3],
    /// Angular radius of the patch (radians) on the unit sphere.
    omega: f64,
    n_points: usize,
    mu: f64,
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Two unit vectors completing `d` to an orthonormal frame.
fn frame(d: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if d[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let u = unit(cross(d, helper));
    (u, cross(d, u))
}

/// The 3-D squeeze-force program (the planar one lifted to six wrench rows): fingers on a unit
/// sphere, each a sunflower patch of points with inward normals, every point's Coulomb cone
/// replaced by `k` unit edges, squeeze axis the inward normal at the patch centre, load
/// `force` and `torque` (about the centre) of unit size.
///
/// `squeeze = false` gives instead the program of `grasp::squeeze_forces` (the least total
/// normal force): edges of unit normal force `ν + μ t`, objective the sum of their
/// coefficients, the six wrench rows only.
fn spatial_program(
    fingers: &[Finger3],
    k: usize,
    force: [f64; 3],
    torque: [f64; 3],
    squeeze: bool,
) -> Program {
    let n_edge: usize = fingers.iter().map(|f| f.n_points * k).sum();
    let nv = n_edge + usize::from(squeeze);
    let s_var = n_edge;
    let mut c = vec![f64::from(!squeeze); nv];
    if squeeze {
        c[s_var] = 1.0;
    }
    let mut rows = vec![vec![0.0; nv]; 6];
    let mut le = Vec::new();
    let mut col = 0;
    let golden = std::f64::consts::PI * (3.0 - 5.0_f64.sqrt());
    for f in fingers {
        let d = unit(f.dir);
        let (u, v) = frame(d);
        let axis = [-d[0], -d[1], -d[2]];
        let mut sq = vec![0.0; nv];
        if squeeze {
            sq[s_var] = -1.0;
        }
        for i in 0..f.n_points {
            let r = f.omega * ((i as f64 + 0.5) / f.n_points as f64).sqrt();
            let phi = i as f64 * golden;
            let t = [
                phi.cos() * u[0] + phi.sin() * v[0],
                phi.cos() * u[1] + phi.sin() * v[1],
                phi.cos() * u[2] + phi.sin() * v[2],
            ];
            let p: [f64; 3] = std::array::from_fn(|a| r.cos() * d[a] + r.sin() * t[a]);
            let nu = [-p[0], -p[1], -p[2]];
            let (t1, t2) = frame(nu);
            let h = if squeeze { 1.0_f64.hypot(f.mu) } else { 1.0 };
            for j in 0..k {
                let psi = 2.0 * std::f64::consts::PI * j as f64 / k as f64;
                let e: [f64; 3] = std::array::from_fn(|a| {
                    (nu[a] + f.mu * (psi.cos() * t1[a] + psi.sin() * t2[a])) / h
                });
                let m = cross(p, e);
                for a in 0..3 {
                    rows[a][col] = e[a];
                    rows[3 + a][col] = m[a];
                }
                sq[col] = axis.iter().zip(&e).map(|(x, y)| x * y).sum();
                col += 1;
            }
        }
        if squeeze {
            le.push((sq, 0.0));
        }
    }
    let b = [
        -force[0], -force[1], -force[2], -torque[0], -torque[1], -torque[2],
    ];
    Program {
        c,
        eq: rows.into_iter().zip(b).collect(),
        le,
    }
}

struct Case {
    name: String,
    program: Program,
    /// Exact optimum where known (the thesis's closed form), in the program's units.
    exact: Option<f64>,
}

impl Case {
    /// The case `name` of `program`, its size appended to the name.
    fn new(name: &str, program: Program, exact: Option<f64>) -> Self {
        let (vars, rows) = (program.n(), program.eq.len() + program.le.len());
        Self {
            name: format!("{name} ({vars} var, {rows} row)"),
            program,
            exact,
        }
    }
}

fn thesis_case(
    name: &str,
    model: ForceModel,
    n_points: usize,
    theta: f64,
    load_angle: f64,
) -> Case {
    // Table 8's 30A fingertip: μ = 0.8310, s = 0.399 cm, R = 3 cm; W = 0.0255 kg × g.
    let (w, mu, s, r) = (0.0255 * 9.81, 0.8310, 0.399, 3.0);
    let mut g = CylinderGrasp::new(w, mu, s, r);
    g.n_points = n_points;
    g.load_angle = load_angle;
    let fingers = g.fingers(model, theta).unwrap().unwrap();
    let (program, scale) = planar_program(&fingers, &g.load());
    // The formulation above must be the kernel's: compare with `least_squeeze` itself.
    let kernel = least_squeeze(&fingers, &g.load()).unwrap();
    let exact = if model == ForceModel::FREE && g.is_vertical() {
        let beta = effective_half_angle(model, mu, s, r).unwrap().unwrap();
        let n = min_normal_force_closed_form(w, beta, theta);
        n.is_finite().then_some(n / scale)
    } else {
        None
    };
    if let (Some(k), Answer::Optimal { objective, .. }) = (&kernel, solve_baseline(&program)) {
        assert!(
            (k.min_squeeze / scale - objective).abs() <= 1e-12,
            "{name}: benchmark program differs from least_squeeze"
        );
    }
    Case::new(name, program, exact)
}

fn cases() -> Vec<Case> {
    use std::f64::consts::FRAC_PI_2;
    let down = -FRAC_PI_2;
    let pair = |n, omega, mu, elev: f64| {
        [1.0, -1.0].map(|sx: f64| Finger3 {
            dir: [sx * elev.cos(), 0.0, elev.sin()],
            omega,
            n_points: n,
            mu,
        })
    };
    let five = |n| -> Vec<Finger3> {
        (0..5)
            .map(|i| {
                let az = 2.0 * std::f64::consts::PI * i as f64 / 5.0;
                let el: f64 = if i % 2 == 0 { 0.15 } else { -0.1 };
                Finger3 {
                    dir: [az.cos() * el.cos(), az.sin() * el.cos(), el.sin()],
                    omega: 0.15,
                    n_points: n,
                    mu: 0.5,
                }
            })
            .collect()
    };
    // A spatial case: `k` edges per cone, the load `(force, torque)`, least squeeze (or,
    // with `squeeze` false, least total normal force).
    let spatial = |name: &str, fingers: &[Finger3], k, (force, torque), squeeze| {
        Case::new(
            name,
            spatial_program(fingers, k, force, torque, squeeze),
            None,
        )
    };
    let (two, five) = (pair(45, 0.2, 0.8, 0.3), five(64));
    let weight = ([0.0, 0.0, -1.0], [0.0; 3]);
    let two_load = ([0.2, 0.1, -1.0], [0.02, 0.03, 0.01]);
    let five_load = ([0.3, -0.2, -1.0], [0.05, 0.02, 0.1]);
    vec![
        thesis_case("2-D thesis, free, 2x8 pts", ForceModel::FREE, 8, 0.3, down),
        thesis_case(
            "2-D thesis, free, 2x33 pts",
            ForceModel::FREE,
            33,
            0.3,
            down,
        ),
        thesis_case(
            "2-D thesis, free, tilted load",
            ForceModel::FREE,
            33,
            0.3,
            down + 0.4,
        ),
        thesis_case(
            "2-D thesis, Hertz, 2x33 pts",
            ForceModel::elastic(PressureProfile::Hertz),
            33,
            0.3,
            down,
        ),
        thesis_case(
            "2-D thesis, free, slips (infeasible)",
            ForceModel::FREE,
            33,
            0.8,
            down,
        ),
        thesis_case("2-D free, 2x201 pts", ForceModel::FREE, 201, 0.3, down),
        spatial("3-D 2 patches x 45 pts x 8 edges", &two, 8, weight, true),
        spatial("3-D 2 x 45 x 8, load + torque", &two, 8, two_load, true),
        spatial("3-D 2 x 45 x 16 edges", &two, 16, weight, true),
        spatial(
            "3-D 5 fingers x 64 pts x 8 edges",
            &five,
            8,
            five_load,
            true,
        ),
        spatial("3-D 5 x 64 x 8, weight only", &five, 8, weight, true),
        spatial(
            "3-D total normal force, 2 x 45 x 8",
            &two,
            8,
            two_load,
            false,
        ),
        spatial(
            "3-D total normal force, 5 x 64 x 8",
            &five,
            8,
            five_load,
            false,
        ),
    ]
}

// ---------------------------------------------------------------- timing

/// Median seconds per call of `f` over `batches` batches of calls, each batch at least
/// `min_batch` long (the median resists the other jobs on a shared machine).
fn time_it(mut f: impl FnMut(), batches: usize, min_batch: Duration) -> f64 {
    f();
    let t = Instant::now();
    f();
    let once = t.elapsed().as_secs_f64().max(1e-9);
    let reps = ((min_batch.as_secs_f64() / once).ceil() as usize).max(1);
    let mut per: Vec<f64> = (0..batches)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() / reps as f64
        })
        .collect();
    per.sort_by(f64::total_cmp);
    per[per.len() / 2]
}

fn fmt_time(s: f64) -> String {
    if s < 1e-3 {
        format!("{:.1} µs", s * 1e6)
    } else {
        format!("{:.2} ms", s * 1e3)
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    // `--loop CASE SOLVER`: solve one problem for 5 s (for a profiler), print nothing else.
    if let Some(i) = args.iter().position(|a| a == "--loop") {
        let case = cases()
            .into_iter()
            .find(|c| c.name.contains(&args[i + 1]))
            .unwrap();
        let (_, solve) = SOLVERS.iter().find(|s| s.0 == args[i + 2]).unwrap();
        let t = Instant::now();
        let mut n = 0u64;
        while t.elapsed() < Duration::from_secs(5) {
            black_box(solve(black_box(&case.program)));
            n += 1;
        }
        println!("{} solves, {:.1} µs each", n, 5e6 / n as f64);
        return;
    }
    let quick = args.iter().any(|a| a == "--quick");
    let (batches, min_batch) = if quick {
        (3, Duration::from_millis(5))
    } else {
        (11, Duration::from_millis(40))
    };
    let load = || {
        std::fs::read_to_string("/proc/loadavg")
            .map(|l| l.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
            .unwrap_or_else(|_| "?".into())
    };
    println!("load average at start: {}", load());
    println!(
        "time = median per solve (problem building included); ratio = time / lp.rs time (same run);"
    );
    println!("Δobj = |objective − reference| / |reference|, reference = closed form (*) or lp.rs;");
    println!("viol = largest violation of Ax = b, Ax ≤ b, x ≥ 0 (unit load)\n");
    println!(
        "{:<52} {:<9} {:>10} {:>7} {:>9} {:>9}",
        "problem", "solver", "time", "ratio", "Δobj", "viol"
    );
    let mut summary: Vec<(String, Vec<f64>)> = Vec::new();
    for case in cases() {
        let p = &case.program;
        let base = solve_baseline(p);
        let reference = case.exact.or(match &base {
            Answer::Optimal { objective, .. } => Some(*objective),
            _ => None,
        });
        let mut base_time = f64::NAN;
        let mut ratios = Vec::new();
        for (k, (name, solve)) in SOLVERS.iter().enumerate() {
            let answer = solve(p);
            let t = time_it(|| drop(black_box(solve(black_box(p)))), batches, min_batch);
            if k == 0 {
                base_time = t;
            }
            let (dobj, viol) = match &answer {
                Answer::Optimal { objective, x } => (
                    reference.map_or("-".to_string(), |r| {
                        format!("{:.1e}", (objective - r).abs() / r.abs().max(1e-300))
                    }),
                    format!("{:.1e}", p.violation(x)),
                ),
                Answer::Infeasible => ("infeas.".to_string(), "-".to_string()),
                Answer::Failed(e) => (format!("FAILED: {e}"), "-".to_string()),
            };
            let label = if k == 0 {
                case.name.clone() + if case.exact.is_some() { " *" } else { "" }
            } else {
                String::new()
            };
            println!(
                "{:<52} {:<9} {:>10} {:>7.2} {:>9} {:>9}",
                label,
                name,
                fmt_time(t),
                t / base_time,
                dobj,
                viol
            );
            ratios.push(t / base_time);
        }
        summary.push((case.name.clone(), ratios));
    }
    println!("\nload average at end: {}", load());
    let geo = |k: usize| {
        (summary.iter().map(|(_, r)| r[k].ln()).sum::<f64>() / summary.len() as f64).exp()
    };
    println!(
        "\ngeometric-mean time ratio vs lp.rs: microlp {:.2}, clarabel {:.2}, clarabel at 1e-12 {:.2}",
        geo(1),
        geo(2),
        geo(3)
    );
}
