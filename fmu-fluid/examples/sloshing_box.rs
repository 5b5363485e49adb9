//! The sloshing box of the thesis's Sec. 4.6.1 (Table 4.1, Figs. 4.6–4.7): a 1 m cube
//! of water in a box whose five walls hold it, the box shaken sideways, each mesh of
//! Table 4.1 run through the same maneuver; the vertical position of a top corner
//! node over time and the CPU time of each run.
//!
//! ```sh
//! cargo run --release -p fmu-fluid --example sloshing_box -- OUT_DIR \
//!     [--duration 4] [--step 0.01] [--amplitude 0.1] [--omega 8] \
//!     [--ancf 1,2,3,4] [--ffr 3,4,5,6,8] [--conditions exact|translations] [--rotation-penalty 0] \
//!     [--linear-solver ldlt|lu]
//! ```
//!
//! The forcing f(t) = 0.1 sin(8t) of the thesis is read as the box's displacement
//! along x in metres: its acceleration −0.1·64 sin(8t) peaks at 0.65 g, driving the
//! cube above its first mode (5.5 rad/s) into "significant sloshing". The liquid sees
//! only that acceleration (the tank frame is the box).
//!
//! Walls: the ANCF meshes have their wall coordinates fixed ([`LiquidBody::box_tank`],
//! the matching continuity conditions); the ANCF/FFR meshes, in fluid.fmu's ancf-ffr
//! element, theirs held exactly ([`WallConditions::Exact`]; the reference conditions of
//! Table 4.2, `translations`, leave that element statically unstable on 8 × 1 × 4). Each run uses the
//! integrator fluid.fmu uses (generalized-alpha, ρ∞ = 0.8, steps halved on a Newton
//! failure, the LDLᵀ of the Newton matrix's symmetric part as for any box; `--linear-solver
//! lu` the exact LU instead). `--ancf n` is an n × n × n mesh, `--ancf 8x1x8` one of 8 × 1 × 8.
//!
//! OUT_DIR gets `summary.csv` (one row a mesh) and `<kind>_<nx>x<ny>x<nz>.csv` (time,
//! corner z and its rise, the centre of mass's x shift, the same two from linear
//! potential theory ([`ForcedBox`], valid for small amplitudes), det J, volume error,
//! kinetic energy, Newton iterations).

use std::error::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use dynamics::{GeneralizedAlpha, LinearSolver, Params, State, System};
use fluid::ancf_fidelity::{Coordinates, FfrPenalties, FFR_PENALTIES, RHO_INF};
use fluid::liquid::{
    potential::ForcedBox, settle, BoxMesh, LiquidBody, LiquidParams, SettleParams, WallConditions,
    NODE_DOFS,
};

/// Edge of the liquid cube \[m\].
const SIDE: f64 = 1.0;

/// The study's settings, from the command line.
struct Study {
    out: PathBuf,
    duration: f64,
    step: f64,
    amplitude: f64,
    omega: f64,
    ancf: Vec<[usize; 3]>,
    ffr: Vec<[usize; 3]>,
    conditions: WallConditions,
    /// [`LiquidParams::rotation_penalty`] \[Pa\].
    rotation_penalty: f64,
    linear_solver: LinearSolver,
}

impl Study {
    /// The forcing, and the linear theory of the cube's response to it.
    fn forcing(&self) -> ForcedBox {
        ForcedBox::new(SIDE, SIDE, self.amplitude, self.omega)
    }
}

/// A mesh of the study.
#[derive(Clone, Copy, Debug)]
enum Kind {
    Ancf,
    Ffr(WallConditions),
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Ancf => "ancf",
            Kind::Ffr(_) => "ffr",
        }
    }

    /// Coordinates a node has (Table 4.1 counts all of them).
    fn node_dofs(self) -> usize {
        match self {
            Kind::Ancf => NODE_DOFS,
            Kind::Ffr(_) => fluid::liquid::ffr::FFR_NODE_DOFS,
        }
    }
}

/// What one run measured.
struct Run {
    kind: Kind,
    counts: [usize; 3],
    coordinates: usize,
    free: usize,
    /// Seconds of the shaking, single-threaded (the settle left out).
    cpu: f64,
    rows: String,
    peak: f64,
    min_det: f64,
    max_volume_error: f64,
    newton: usize,
}

impl Run {
    /// "nxXnyXnz".
    fn mesh(&self) -> String {
        let [nx, ny, nz] = self.counts;
        format!("{nx}x{ny}x{nz}")
    }

    fn elements(&self) -> usize {
        self.counts.iter().product()
    }

    /// Its line of summary.csv.
    fn summary_row(&self) -> String {
        format!(
            "{},{},{},{},{},{:.3},{:.6},{:.6},{:.3e},{}\n",
            self.kind.name(),
            self.mesh(),
            self.elements(),
            self.coordinates,
            self.free,
            self.cpu,
            self.peak,
            self.min_det,
            self.max_volume_error,
            self.newton
        )
    }

    /// One line for the terminal (summary.csv has the rest).
    fn report(&self) -> String {
        let (kind, mesh, cpu, peak) = (self.kind.name(), self.mesh(), self.cpu, self.peak);
        format!(
            "{kind} {mesh}: {cpu:.1} s CPU, corner rise {peak:.4} m, det J ≥ {:.4}",
            self.min_det
        )
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let study = parse(std::env::args().skip(1).collect())?;
    std::fs::create_dir_all(&study.out)?;
    let meshes = study
        .ancf
        .iter()
        .map(|&c| (Kind::Ancf, c))
        .chain(study.ffr.iter().map(|&c| (Kind::Ffr(study.conditions), c)));
    let mut summary = String::from(
        "kind,mesh,elements,coordinates,free,cpu_s,peak_corner_rise_m,min_det,max_volume_error,newton\n",
    );
    for (kind, counts) in meshes {
        let run = run(&study, kind, counts)?;
        std::fs::write(study.out.join(format!("{}_{}.csv", kind.name(), run.mesh())), &run.rows)?;
        summary.push_str(&run.summary_row());
        eprintln!("{}", run.report());
    }
    std::fs::write(study.out.join("summary.csv"), summary)?;
    Ok(())
}

/// The liquid cube meshed `counts` as `kind`, in a box 1 m long and wide with room
/// above it.
fn body(
    study: &Study,
    kind: Kind,
    counts: [usize; 3],
) -> Result<(LiquidBody, BoxMesh), Box<dyn Error>> {
    let block = BoxMesh::in_box_tank(SIDE, SIDE, 2.0 * SIDE, SIDE, counts);
    let params =
        LiquidParams { rotation_penalty: study.rotation_penalty, ..LiquidParams::default() };
    let body = match kind {
        Kind::Ancf => LiquidBody::box_tank(&block, params)?,
        Kind::Ffr(conditions) => {
            // fluid.fmu's ancf-ffr element: one pressure an element, stabilized.
            let penalties = FfrPenalties { rotation: study.rotation_penalty, ..FFR_PENALTIES };
            let params = Coordinates::AncfFfr.liquid_params(params, penalties);
            LiquidBody::box_tank_ffr(&block, params, conditions)?
        }
    };
    Ok((body, block))
}

/// Settles the mesh hydrostatically, then shakes it for the duration; the CPU time
/// counts the shaking only (the settle is the same for every maneuver).
fn run(study: &Study, kind: Kind, counts: [usize; 3]) -> Result<Run, Box<dyn Error>> {
    let (mut body, block) = body(study, kind, counts)?;
    let theory = study.forcing();
    // The top corner on the edge x = y = min: on two walls, it moves only vertically.
    let corner = block.node(0, 0, counts[2]) * NODE_DOFS + 2;
    let mut q = body.reference_coordinates();
    settle(&mut body, &mut q, &SettleParams::default())?;
    let z0 = body.global_coordinates(&q)[corner];
    let x0 = body.observe(&q, &vec![0.0; q.len()])?.centre_of_mass.x;
    let params = Params {
        h: study.step,
        h_min: study.step / 1024.0,
        rho_inf: RHO_INF,
        linear_solver: study.linear_solver,
        ..Params::default()
    };
    let v = vec![0.0; q.len()];
    let mut state = State::for_system(&body, 0.0, &q, &v)?;
    let mut integrator = GeneralizedAlpha::new(&body, params)?;
    body.set_motion(theory.tank_motion(0.0));
    integrator.initialize(&mut body, &mut state)?;
    let mut rows = String::from(
        "time,corner_z,corner_rise,com_x_shift,theory_rise,theory_com_x_shift,min_det,volume_error,kinetic_energy,newton\n",
    );
    let (mut peak, mut min_det, mut max_volume_error, mut newton) = (0.0f64, f64::MAX, 0.0f64, 0);
    let steps = (study.duration / study.step).round() as usize;
    let start = Instant::now();
    for k in 0..=steps {
        let t = k as f64 * study.step;
        if k > 0 {
            body.set_motion(theory.tank_motion(t));
            let report = integrator
                .integrate_to(&mut body, &mut state, t)
                .map_err(|e| format!("{} {counts:?} at t = {t:.3} s: {e}", kind.name()))?;
            newton += report.newton_iterations as usize;
        }
        let z = body.global_coordinates(&state.q)[corner];
        let o = body.observe(&state.q, &state.v)?;
        peak = peak.max((z - z0).abs());
        min_det = min_det.min(o.min_det);
        max_volume_error = max_volume_error.max(o.volume_error.abs());
        writeln!(
            rows,
            "{t:.6},{z:.9},{:.9},{:.9},{:.9},{:.9},{:.6},{:.3e},{:.6e},{newton}",
            z - z0,
            o.centre_of_mass.x - x0,
            theory.wall_elevation(t),
            theory.centre_of_mass_shift(t),
            o.min_det,
            o.volume_error,
            o.kinetic_energy
        )?;
    }
    let cpu = start.elapsed().as_secs_f64();
    let coordinates = body.mesh().node_count() * kind.node_dofs();
    let free = body.n_q();
    Ok(Run { kind, counts, coordinates, free, cpu, rows, peak, min_det, max_volume_error, newton })
}

fn parse(args: Vec<String>) -> Result<Study, Box<dyn Error>> {
    let usage = "usage: sloshing_box OUT_DIR [--duration S] [--step S] [--amplitude M] \
                 [--omega RAD_S] [--ancf n,..] [--ffr n,..] [--conditions translations|exact] \
                 [--rotation-penalty PA] [--linear-solver ldlt|lu]";
    let mut it = args.into_iter();
    let out = it.next().ok_or(usage)?;
    let mut study = Study {
        out: Path::new(&out).to_path_buf(),
        duration: 4.0,
        step: 0.01,
        amplitude: 0.1,
        omega: 8.0,
        ancf: [1, 2, 3, 4].map(|n| [n; 3]).to_vec(),
        ffr: [3, 4, 5, 6, 8].map(|n| [n; 3]).to_vec(),
        conditions: WallConditions::Exact,
        rotation_penalty: 0.0,
        linear_solver: LinearSolver::SymmetricLdlt,
    };
    while let Some(flag) = it.next() {
        let value = it.next().ok_or(format!("{flag} needs a value; {usage}"))?;
        let number = |v: &str| v.parse::<f64>().map_err(|e| format!("{flag} {v}: {e}"));
        let list = |v: &str| -> Result<Vec<[usize; 3]>, String> {
            v.split(',')
                .filter(|s| !s.is_empty())
                .map(|s| mesh(s).ok_or(format!("{flag} {s}: n or nxXnyXnz")))
                .collect()
        };
        match flag.as_str() {
            "--duration" => study.duration = number(&value)?,
            "--step" => study.step = number(&value)?,
            "--amplitude" => study.amplitude = number(&value)?,
            "--omega" => study.omega = number(&value)?,
            "--rotation-penalty" => study.rotation_penalty = number(&value)?,
            "--ancf" => study.ancf = list(&value)?,
            "--ffr" => study.ffr = list(&value)?,
            "--conditions" => {
                study.conditions = match value.as_str() {
                    "translations" => WallConditions::Translations,
                    "exact" => WallConditions::Exact,
                    other => {
                        return Err(format!("--conditions {other}: translations or exact").into())
                    }
                }
            }
            "--linear-solver" => {
                study.linear_solver = match value.as_str() {
                    "ldlt" => LinearSolver::SymmetricLdlt,
                    "lu" => LinearSolver::Lu,
                    other => return Err(format!("--linear-solver {other}: ldlt or lu").into()),
                }
            }
            other => return Err(format!("unknown option {other}; {usage}").into()),
        }
    }
    if !(study.step > 0.0 && study.duration > 0.0) {
        return Err(format!("--step and --duration must be positive; {usage}").into());
    }
    Ok(study)
}

/// A mesh "n" (n × n × n) or "nxXnyXnz", every count positive.
fn mesh(s: &str) -> Option<[usize; 3]> {
    let counts: Vec<usize> = s.split('x').map(|c| c.parse().ok()).collect::<Option<_>>()?;
    let counts = match counts[..] {
        [n] => [n; 3],
        [nx, ny, nz] => [nx, ny, nz],
        _ => return None,
    };
    (!counts.contains(&0)).then_some(counts)
}
