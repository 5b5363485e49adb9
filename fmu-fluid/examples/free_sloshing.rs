//! Free sloshing of fluid.fmu's continuum liquid: the tank held at a steady acceleration
//! (the liquid settled under it, or pushed from rest with `--from-rest`), released, and
//! left at rest. Prints the first mode's
//! frequency and damping ratio fitted to the centre of mass, against linear potential
//! theory and against the boundary-layer damping the wall law is meant to give, and
//! whether the liquid levels. The study behind docs/validation.md's wall-law tables.
//!
//! ```sh
//! cargo run --release -p fmu-fluid --example free_sloshing -- [--tank truck|rail|box] \
//!     [--fill 0.5] [--mesh 6,4,2] [--axis lateral|longitudinal] [--accel 0.5] \
//!     [--hold 0.3] [--from-rest] [--duration 16] [--interval 0.005] [--friction 0] \
//!     [--layer-frequency 0] [--viscosity 1e-3] [--contact-damping 3e8]
//!     [--volume-damping 1e4] [--tolerance 1e-6] [--solver-step 2e-3] [--fresh-matrix] [--ffr] [--modes 0] [--csv OUT.csv]
//!     [--record OUT.csv (analyse an earlier record instead of running)]
//! ```

use std::error::Error;
use std::fmt::Write as _;
use std::time::Instant;

use fluid::analysis::{Release, ReleaseRecord, Sample};
use fluid::ancf_fidelity::{AncfSetup, Coordinates, WallLayer, FFR_PENALTIES, NEWTON_TOLERANCE};
use fluid::liquid::{ContactParams, LiquidParams, STANDARD_GRAVITY};
use fluid::tank::{SloshAxis, TankShape};

struct Options {
    shape: TankShape,
    fill: f64,
    mesh: [usize; 3],
    axis: SloshAxis,
    accel: f64,
    hold: f64,
    from_rest: bool,
    duration: f64,
    interval: f64,
    friction: f64,
    layer_frequency: f64,
    viscosity: f64,
    contact_damping: f64,
    volume_damping: f64,
    coordinates: Coordinates,
    modes: usize,
    tolerance: f64,
    step: f64,
    fresh_matrix: bool,
    csv: Option<String>,
    /// Analyse this earlier record instead of running.
    record: Option<String>,
}

fn parse() -> Result<Options, Box<dyn Error>> {
    let mut o = Options {
        shape: TankShape::truck(),
        fill: 0.5,
        mesh: [6, 4, 2],
        axis: SloshAxis::Lateral,
        accel: 0.5,
        hold: 0.3,
        from_rest: false,
        duration: 16.0,
        interval: 0.005,
        friction: 0.0,
        layer_frequency: 0.0,
        viscosity: LiquidParams::default().viscosity,
        contact_damping: ContactParams::default().damping,
        volume_damping: LiquidParams::default().volume_damping,
        coordinates: Coordinates::Ancf,
        modes: 0,
        tolerance: NEWTON_TOLERANCE,
        step: 2e-3,
        fresh_matrix: false,
        csv: None,
        record: None,
    };
    let mut mesh_given = false;
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--tank" => {
                o.shape = match value()?.as_str() {
                    "truck" => TankShape::truck(),
                    "rail" => TankShape::rail_car(),
                    "box" => TankShape::Box { length: 2.0, width: 1.0, height: 1.0 },
                    other => return Err(format!("--tank {other}: truck, rail or box").into()),
                }
            }
            "--fill" => o.fill = value()?.parse()?,
            "--mesh" => {
                let v: Vec<usize> =
                    value()?.split(',').map(str::parse).collect::<Result<_, _>>()?;
                o.mesh = v.try_into().map_err(|_| "--mesh takes three counts")?;
                mesh_given = true;
            }
            "--axis" => {
                o.axis = match value()?.as_str() {
                    "lateral" => SloshAxis::Lateral,
                    "longitudinal" => SloshAxis::Longitudinal,
                    other => return Err(format!("--axis {other}").into()),
                }
            }
            "--accel" => o.accel = value()?.parse()?,
            "--hold" => o.hold = value()?.parse()?,
            "--duration" => o.duration = value()?.parse()?,
            "--interval" => o.interval = value()?.parse()?,
            "--friction" => o.friction = value()?.parse()?,
            "--layer-frequency" => o.layer_frequency = value()?.parse()?,
            "--viscosity" => o.viscosity = value()?.parse()?,
            "--contact-damping" => o.contact_damping = value()?.parse()?,
            "--volume-damping" => o.volume_damping = value()?.parse()?,
            "--ffr" => o.coordinates = Coordinates::AncfFfr,
            "--from-rest" => o.from_rest = true,
            "--modes" => o.modes = value()?.parse()?,
            "--tolerance" => o.tolerance = value()?.parse()?,
            "--solver-step" => o.step = value()?.parse()?,
            "--fresh-matrix" => o.fresh_matrix = true,
            "--csv" => o.csv = Some(value()?),
            "--record" => o.record = Some(value()?),
            other => return Err(format!("unknown option {other}").into()),
        }
    }
    if !mesh_given {
        o.mesh = match o.shape {
            TankShape::Cylinder { .. } => [6, 4, 2],
            TankShape::EllipsoidalEnds { .. } => [4, 4, 2],
            TankShape::Box { .. } => [8, 4, 4],
        };
    }
    Ok(o)
}

fn main() -> Result<(), Box<dyn Error>> {
    let o = parse()?;
    let base = LiquidParams {
        viscosity: o.viscosity,
        volume_damping: o.volume_damping,
        ..LiquidParams::default()
    };
    let params = o.coordinates.liquid_params(base, FFR_PENALTIES);
    let layer = WallLayer::new(&o.shape, o.fill, STANDARD_GRAVITY, &params, o.layer_frequency)?;
    let setup = AncfSetup {
        coordinates: o.coordinates,
        shape: o.shape,
        fill: o.fill,
        counts: o.mesh,
        params,
        contact: ContactParams {
            friction: o.friction,
            wall_shear: layer.shear,
            damping: o.contact_damping,
            ..ContactParams::default()
        },
        step: o.step,
        tolerance: o.tolerance,
        reuse_jacobian: !o.fresh_matrix,
        modes: o.modes,
        gravity: fluid::liquid::standard_gravity(),
    };
    let release = Release {
        setup,
        axis: o.axis,
        acceleration: o.accel,
        hold: o.hold,
        from_rest: o.from_rest,
        duration: o.duration,
        interval: o.interval,
    };
    let clock = Instant::now();
    let record = match &o.record {
        Some(path) => read_csv(path)?,
        None => release.run()?,
    };
    let seconds = clock.elapsed().as_secs_f64();
    report(&o, &layer, &record, seconds)?;
    if let (Some(path), None) = (&o.csv, &o.record) {
        std::fs::write(path, csv(&record))?;
    }
    Ok(())
}

fn report(
    o: &Options,
    layer: &WallLayer,
    r: &ReleaseRecord,
    seconds: f64,
) -> Result<(), Box<dyn Error>> {
    let theory = o.shape.sloshing_mode(o.fill, STANDARD_GRAVITY, o.axis)?;
    let nu = o.viscosity / LiquidParams::default().density;
    let fit = r.fit()?;
    println!(
        "{:?}, fill {}, mesh {:?}, {:?} axis, mu {}, layer tuned to {:.3} rad/s (shear {:.3} Pa s/m); {:.1} s",
        o.shape, o.fill, o.mesh, o.axis, o.friction, layer.omega, layer.shear, seconds
    );
    println!(
        "  frequency {:.4} rad/s against potential theory {:.4} ({:+.2} %)",
        fit.natural_frequency(),
        theory.omega,
        100.0 * (fit.natural_frequency() / theory.omega - 1.0)
    );
    println!(
        "  damping ratio {:.3e}; the layer's estimate from the potential mode {:.3e} \
         (the mode's own boundary layer {:.3e})",
        fit.damping_ratio(),
        theory.damping_with_layer(nu, layer.omega),
        theory.boundary_layer_damping(nu)
    );
    let level = r.leveling()?;
    println!(
        "  released at {:.2} mm off rest; the mean over the second half ({} periods) {:+.4} mm \
         off ({:+.2} % of the largest excursion)",
        1e3 * level.initial,
        level.periods,
        1e3 * level.mean_offset,
        100.0 * level.mean_offset / level.largest,
    );
    println!(
        "  from the energy's decay: damping ratio {:.3e}; largest rise of the sloshing energy {:.2e} of its start",
        r.energy_damping()?,
        r.energy_growth()
    );
    let mut modes = r.modes()?;
    modes.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    let shown: Vec<String> = modes
        .iter()
        .take(6)
        .map(|m| format!("{:.3} rad/s ζ {:.2e} A {:.2e}", m.omega, m.damping_ratio(), m.amplitude))
        .collect();
    println!("  centre-of-mass modes (pencil, largest first): {}", shown.join("; "));
    let peaks = r.force_peaks(8);
    let shown: Vec<String> = peaks.iter().map(|p| format!("{p:.0}")).collect();
    println!("  force peaks [N]: {}", shown.join(", "));
    println!(
        "  smallest det J {:.4}, largest |volume error| {:.2e}",
        r.min_det(),
        r.max_volume_error()
    );
    Ok(())
}

/// A record written by `--csv`.
fn read_csv(path: &str) -> Result<ReleaseRecord, Box<dyn Error>> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines();
    let header = lines.next().ok_or(format!("{path} is empty"))?;
    let rest_energy = header.rsplit(',').next().unwrap_or("").parse()?;
    let mut samples = Vec::new();
    for line in lines {
        let v: Vec<f64> = line.split(',').map(str::parse).collect::<Result<_, _>>()?;
        let [time, com, force, kinetic_energy, energy, min_det, volume_error] =
            <[f64; 7]>::try_from(v).map_err(|_| format!("{path}: seven columns expected"))?;
        samples.push(Sample { time, com, force, kinetic_energy, energy, min_det, volume_error });
    }
    Ok(ReleaseRecord { samples, rest_energy })
}

fn csv(r: &ReleaseRecord) -> String {
    let mut out =
        format!("time,com,force,kinetic_energy,energy,min_det_j,volume_error,{}\n", r.rest_energy);
    for s in &r.samples {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{}",
            s.time, s.com, s.force, s.kinetic_energy, s.energy, s.min_det, s.volume_error
        );
    }
    out
}
