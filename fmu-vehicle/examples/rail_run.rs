//! Runs the rail tank car (or the two-car train) through one of the thesis's Chapter 3
//! maneuvers with the rigid payload, prints a summary and the wall time, and writes the
//! time series as CSV:
//!
//! ```text
//! cargo run --release -p fmu-vehicle --example rail_run -- curving 60 [--csv out.csv] [--step 0.001] [--reuse] [--stop T]
//! cargo run --release -p fmu-vehicle --example rail_run -- traction
//! cargo run --release -p fmu-vehicle --example rail_run -- braking conventional|ecp
//! ```
//!
//! - `curving V`: one car on the track of Table 3.1 (scenes/tracks/) at V km/h from
//!   station 15 m until its centre reaches 845 m (railcar.md K4).
//! - `traction`: one car from rest, 0.3 m/s² to 20 km/h, for 40 s on tangent track.
//! - `braking S`: two cars braked from 40 km/h with system S until the lead car is at
//!   5 km/h, on tangent track.
//!
//! `--stop T`: ends the run at T seconds at the latest.
//! `--reuse`: the Newton matrix kept from sub-step to sub-step and dropped every 10 ms,
//! as railcar.fmu's `solver.reuse_jacobian` does at each communication step.
//!
//! CSV columns: t [s], station [m] and speed [m/s] of the lead car, the tank origin's
//! lateral offset [m], the leading wheelset's lateral displacement [m] and yaw [rad],
//! per wheel of it (left, right) the vertical load, tread and flange normal force [N],
//! L/V and ΔQ/Q₀, the coupler force [N], the driving force [N].

use std::io::Write;
use std::path::Path;
use std::sync::Arc;

use vehicle::rail::brake::{BrakeSystem, KMH};
use vehicle::rail::geometry::Layout;
use vehicle::rail::maneuver::Maneuver;
use vehicle::rail::profile::Profile;
use vehicle::rail::track::Track;
use vehicle::rail::{CarParams, RailRun, TrainOutput, TrainParams};

fn scene(rel: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes").join(rel)
}

/// A maneuver of the command line: the train, where it starts, when the run ends.
struct Case {
    cars: usize,
    track: Track,
    start: f64,
    maneuver: Maneuver,
    until: Box<dyn Fn(&TrainOutput) -> bool>,
}

fn main() {
    if let Err(e) = run() {
        eprintln!("rail_run: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag =
        |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let step: f64 =
        flag("--step").map_or(Ok(1e-3), |s| s.parse().map_err(|_| format!("--step {s}")))?;
    let gauge = Layout::default().gauge;
    let table = || {
        Track::from_file(&scene("tracks/thesis_table_3_1.txt"), gauge).map_err(|e| e.to_string())
    };
    let Case { cars, track, start, maneuver, until } = match args.first().map(String::as_str) {
        Some("curving") => {
            let v: f64 =
                args.get(1).and_then(|s| s.parse().ok()).ok_or("curving needs a speed in km/h")?;
            Case {
                cars: 1,
                track: table()?,
                start: 15.0,
                maneuver: Maneuver::ConstantSpeed { speed: v * KMH },
                until: Box::new(|o| o.cars[0].station > 845.0),
            }
        }
        Some("traction") => {
            let m = Maneuver::Traction { acceleration: 0.3, speed: 20.0 * KMH };
            let until = Box::new(|o: &TrainOutput| o.t >= 40.0);
            Case { cars: 1, track: Track::tangent(300.0, gauge), start: 20.0, maneuver: m, until }
        }
        Some("braking") => {
            let m = Maneuver::Braking { speed: 40.0 * KMH };
            let until = Box::new(|o: &TrainOutput| o.cars[0].speed <= 5.0 * KMH);
            Case { cars: 2, track: Track::tangent(400.0, gauge), start: 30.0, maneuver: m, until }
        }
        _ => {
            return Err(
                "give curving V, traction or braking conventional|ecp (see the doc comment)".into(),
            )
        }
    };
    let mut params = TrainParams {
        cars: vec![CarParams::default(); cars],
        layout: Layout::default(),
        contact: Default::default(),
        wheel: Profile::from_file(&scene("profiles/freight_wheel_1in20.txt"))
            .map_err(|e| e.to_string())?,
        rail: Profile::from_file(&scene("profiles/uic60.txt")).map_err(|e| e.to_string())?,
        track: Arc::new(track),
        start,
        maneuver,
        brakes: Default::default(),
        coupler: Default::default(),
    };
    if args.first().map(String::as_str) == Some("braking") {
        params.brakes.system = match args.get(1).map(String::as_str) {
            Some("ecp") => BrakeSystem::Ecp,
            _ => BrakeSystem::Conventional,
        };
    }
    let stop: f64 = flag("--stop")
        .map_or(Ok(f64::INFINITY), |s| s.parse().map_err(|_| format!("--stop {s}")))?;
    let reuse = args.iter().any(|a| a == "--reuse");
    let mut run = if reuse {
        let train = vehicle::rail::Train::new(params)?;
        let solver =
            vehicle::solver::Solver::reusing_jacobian(step, 0.8).map_err(|e| e.to_string())?;
        let state = train.initial_state();
        let mut run = RailRun::resume(train, solver, state);
        run.initialize().map_err(|e| e.to_string())?;
        run
    } else {
        RailRun::new(params, step, 0.8).map_err(|e| e.to_string())?
    };
    let mut csv = match flag("--csv") {
        Some(p) => Some(std::fs::File::create(&p).map_err(|e| format!("{p}: {e}"))?),
        None => None,
    };
    if let Some(f) = csv.as_mut() {
        let head = "t,station,speed,tank_lateral,ws1_lateral,ws1_yaw,Q_left,tread_left,flange_left,LV_left,dQ_left,\
                    Q_right,tread_right,flange_right,LV_right,dQ_right,coupler,traction";
        writeln!(f, "{head}").map_err(|e| e.to_string())?;
    }
    let t0 = std::time::Instant::now();
    let mut peaks = [0.0_f64; 6];
    let mut end = None;
    for i in 1.. {
        if reuse {
            run.forget_matrix();
        }
        if let Err(e) = run.advance_to(i as f64 * 0.01) {
            end = Some(e.to_string());
            break;
        }
        let o = run.outputs().map_err(|e| e.to_string())?;
        let (c, w) = (&o.cars[0], &o.cars[0].wheelsets[0]);
        let [l, r] = w.wheels;
        let coupler = o.couplers.first().copied().unwrap_or(0.0);
        for (p, x) in peaks.iter_mut().zip([
            l.flange.normal,
            r.flange.normal,
            l.l_over_v,
            r.l_over_v,
            c.tank_lateral.abs(),
            coupler.abs(),
        ]) {
            *p = p.max(x);
        }
        if let Some(f) = csv.as_mut() {
            let row = [
                o.t,
                c.station,
                c.speed,
                c.tank_lateral,
                w.lateral,
                w.yaw,
                l.vertical,
                l.tread.normal,
                l.flange.normal,
                l.l_over_v,
                l.unloading,
                r.vertical,
                r.tread.normal,
                r.flange.normal,
                r.l_over_v,
                r.unloading,
                coupler,
                o.traction,
            ];
            let line: Vec<String> = row.iter().map(|x| format!("{x:.6e}")).collect();
            writeln!(f, "{}", line.join(",")).map_err(|e| e.to_string())?;
        }
        if until(&o) || o.t >= stop - 1e-9 {
            break;
        }
    }
    let wall = t0.elapsed().as_secs_f64();
    let st = run.solver_stats();
    println!(
        "integrator: {} sub-steps ({} rejected), {} Newton iterations, {} residuals, {} factorizations",
        st.steps, st.rejections, st.newton_iterations, st.residual_evaluations, st.factorizations
    );
    println!(
        "{}: {} at t = {:.2} s in {wall:.1} s wall ({:.2} s per simulated s, step {step} s); leading wheelset: \
         flange force left {:.0} N, right {:.0} N; L/V left {:.3}, right {:.3}; tank lateral offset up to {:.1} mm; \
         coupler force up to {:.0} N",
        args.join(" "),
        end.unwrap_or_else(|| "ended".into()),
        run.state.t,
        wall / run.state.t,
        peaks[0],
        peaks[1],
        peaks[2],
        peaks[3],
        peaks[4] * 1e3,
        peaks[5]
    );
    Ok(())
}
