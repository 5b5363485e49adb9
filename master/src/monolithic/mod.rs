//! The monolithic mode: the scene's liquid and truck (our two FMUs' models, linked
//! as Rust libraries) solved as one system on one time grid. Each internal step is
//! one Newton solve over all unknowns, with no FMI boundary between the models. It is
//! the reference that the co-simulation error is measured against (DESIGN.md,
//! coupling notes).
//!
//! The scene is the coupled one, run with `scheme = "monolithic"` (or `master run
//! --monolithic`). Parameters, outputs and the CSV columns are the same, so the two
//! CSV files compare column by column. The connections must be the tank port
//! (`vehicle.tank.*` → `fluid.tank.*`, `fluid.wrench.*` → `vehicle.wrench.*`), which
//! the system replaces with [`link::TankLink`].

mod build;
mod link;

use std::time::Instant;

use dynamics::GeneralizedAlpha;

pub use build::Monolithic;
pub use link::{Carrier, TankLink};

use crate::output::{Progress, Report};
use crate::run::{steps, Options, Outcome, Rows, RunError};
use crate::scene::Plan;

/// Runs `plan` monolithically (see the module doc).
pub fn run(plan: &Plan, opts: &Options) -> Outcome {
    let clock = Instant::now();
    let mut out = Outcome {
        columns: plan.probes.iter().map(|p| p.label.clone()).collect(),
        ..Outcome::default()
    };
    out.report = Report {
        scheme: "monolithic".into(),
        acceleration: "-".into(),
        order: plan.participants.iter().map(|p| p.name.clone()).collect(),
        start_time: plan.start,
        end_time: plan.start,
        ..Report::default()
    };
    match Runner::new(plan, opts) {
        Ok(mut r) => {
            let result = r.run(&mut out);
            out.report.csv = r.rows.csv_path.clone();
            r.rows.finish(&mut out.report, &mut out.error);
            out.error = result.err().or(out.error.take());
            out.rows = std::mem::take(&mut r.rows.kept);
        }
        Err(e) => out.error = Some(e),
    }
    out.report.wall = clock.elapsed();
    out
}

/// The FMUs must be ours (first: a stale build's GUID would fail every link below)
/// and the connections the tank port, each way.
fn check_links(plan: &Plan) -> Result<(), String> {
    let (fluid, _) = build::find_ours(plan)?;
    let is_fluid = |p: usize| p == fluid;
    for l in &plan.links {
        let (from, to) = (&l.from, &l.to);
        let same = from.name == to.name;
        let motion = from.name.starts_with("tank.") && !is_fluid(from.participant);
        let wrench = from.name.starts_with("wrench.") && is_fluid(from.participant);
        if !(same && (motion || wrench) && is_fluid(to.participant) != is_fluid(from.participant)) {
            return Err(format!(
                "connection {} → {}: the monolithic mode joins the models at the tank port \
                 only (vehicle.tank.* → fluid.tank.*, fluid.wrench.* → vehicle.wrench.*)",
                plan.label(from),
                plan.label(to)
            ));
        }
    }
    let plotted = plan.plot.iter().flat_map(|spec| &spec.probes);
    if plan.probes.iter().chain(plotted).any(|p| p.derived.is_some()) {
        return Err("derived signals ([[derive]]) are not computed in the monolithic mode".into());
    }
    Ok(())
}

struct Runner<'a> {
    plan: &'a Plan,
    mono: Monolithic,
    integrator: GeneralizedAlpha,
    rows: Rows,
    progress: Progress,
}

impl<'a> Runner<'a> {
    fn new(plan: &'a Plan, opts: &Options) -> Result<Runner<'a>, RunError> {
        check_links(plan).map_err(RunError::Monolithic)?;
        let mut mono = Monolithic::new(plan).map_err(RunError::Monolithic)?;
        let fail = |cause| RunError::MonolithicSolver { stage: "integrator".into(), cause };
        let mut integrator = GeneralizedAlpha::new(&mono.system, mono.params).map_err(fail)?;
        integrator.initialize(&mut mono.system, &mut mono.state).map_err(fail)?;
        let rows = Rows::new(plan, opts)?;
        let progress = Progress::new(steps(plan), opts.progress);
        Ok(Runner { plan, mono, integrator, rows, progress })
    }

    fn run(&mut self, out: &mut Outcome) -> Result<(), RunError> {
        let (start, step, stop) = (self.plan.start, self.plan.step, self.plan.stop);
        self.record(start)?;
        let before = self.integrator.stats().newton_iterations;
        let mut last = before;
        for n in 0..steps(self.plan) {
            let t1 = (start + (n + 1) as f64 * step).min(stop);
            let Monolithic { system, state, .. } = &mut self.mono;
            let result = self.integrator.integrate_to(system, state, t1 - start);
            self.progress.step(t1);
            if let Err(e) = result {
                self.progress.finish();
                let stage = format!("step to t = {t1} s");
                return Err(RunError::MonolithicSolver { stage, cause: e });
            }
            let total = self.integrator.stats().newton_iterations;
            out.report.iterations.push((total - last) as u32);
            last = total;
            out.report.end_time = t1;
            self.record(t1)?;
        }
        self.progress.finish();
        out.report.completed = true;
        Ok(())
    }

    /// The outputs at the current state, written by the models' own code.
    fn record(&mut self, t: f64) -> Result<(), RunError> {
        let row = self.sample().map_err(RunError::Monolithic)?;
        self.rows.write(t, &row)
    }

    fn sample(&mut self) -> Result<Vec<f64>, String> {
        let m = &mut self.mono;
        let (liquid, truck) = m.split(&m.state);
        let text = |e: fmi2::slave::ModelError| e.to_string();
        m.vehicle.model.write_truck_outputs(&truck, &mut m.vehicle.values).map_err(text)?;
        let motion = m.system.b.tank_motion(&truck.point());
        let side = &mut m.fluid;
        side.liquid.set_state(&liquid, motion);
        fluid::model::write_ancf_outputs(&side.config, &mut side.liquid, &mut side.values)
            .map_err(text)?;
        let row = self.rows.probes.iter().map(|p| {
            let values = if p.participant == m.fluid.participant {
                &m.fluid.values
            } else {
                &m.vehicle.values
            };
            let i = p.vr as usize;
            match p.base {
                fmi2::description::BaseType::Real => values.real[i],
                fmi2::description::BaseType::Integer => f64::from(values.integer[i]),
                fmi2::description::BaseType::Boolean => f64::from(u8::from(values.boolean[i])),
                fmi2::description::BaseType::String => f64::NAN,
            }
        });
        Ok(row.collect())
    }
}
