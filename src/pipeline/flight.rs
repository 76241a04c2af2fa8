//! The flyable model ([`FlightModel`]): any coefficient model with its 6-DOF vehicle, and the
//! trim, corridor, linearization and simulation steps on it; the table model of two databases.

use super::*;
use crate::operability::ScramjetOperability;
use ahv_dynamics::corridor::{
    Boundary, CorridorCell, CorridorOptions, EngineOperability, boundaries, corridor_point_with,
    corridor_with,
};
use ahv_dynamics::eom::{Vehicle6Dof, VehicleOptions};
use ahv_dynamics::linearize::{Linearization, linearize};
use ahv_dynamics::lqr::{LqrController, LqrWeights};
use ahv_dynamics::scenario::{StepCommand, TrackingController};
use ahv_dynamics::simulate::{Controller, OpenLoop, Sample, SimOptions, SimResult, simulate};
use ahv_dynamics::trim::{TrimOptions, TrimResult, trim};
use ahv_fit::{AnyModel, Grid, Model, TableModel, VehicleData};
use ahv_scramjet::{Engine, EngineStatus};

/// How the simulation step controls the vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Control {
    /// The LQR designed on the linearization at trim (`ahv simulate --controller lqr`).
    Lqr,
    /// The trim controls held (open loop).
    None,
    /// The LQR tracking a commanded altitude and speed step by reference feedforward
    /// (`ahv simulate --altitude-step-m DH --speed-step-m-s DV`; see
    /// `ahv_dynamics::scenario`).
    Track(StepCommand),
}

impl Control {
    /// The word of the log's `controller` metadata: `lqr`, `none` or `lqr_tracking`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Control::Lqr => "lqr",
            Control::None => "none",
            Control::Track(_) => "lqr_tracking",
        }
    }
}

/// A model with its 6-DOF vehicle, and optionally the engine whose operability bounds Eq. 48.
#[derive(Clone, Debug)]
pub struct FlightModel {
    /// The coefficient model (fitted, published, an `ahv-model/2` file or a table model): the
    /// paper's structure (`AnyModel::Terms`) keeps its compiled kernel.
    pub model: AnyModel,
    /// The 6-DOF vehicle built from the model's vehicle data.
    pub vehicle: Vehicle6Dof,
    /// The scramjet whose operability joins the corridor's Eq. 48 (a fitted model's own engine;
    /// `None` for the paper's published model, whose Eq. 48 is its Mach range).
    pub engine: Option<ScramjetOperability>,
}

impl FlightModel {
    /// The 6-DOF vehicle of `model` (of any kind) with `opts`, in the model's environment
    /// (step `model`).
    pub fn new(
        model: impl Into<AnyModel>,
        opts: &VehicleOptions,
        engine: Option<Engine>,
    ) -> Result<FlightModel> {
        let model = model.into();
        let vehicle = Vehicle6Dof::from_model(&model, opts).map_err(Error::wrap(Step::Model))?;
        Ok(FlightModel {
            model,
            vehicle,
            engine: engine.map(ScramjetOperability),
        })
    }

    fn operability(&self) -> Option<&dyn EngineOperability> {
        self.engine.as_ref().map(|e| e as &dyn EngineOperability)
    }

    /// Level, wings-level trim at `point` with `opts` (step `trim`); "no trim" is the result's
    /// status, not an error.
    pub fn trim_with(&self, point: FlightPoint, opts: &TrimOptions) -> Result<TrimResult> {
        trim(
            &self.vehicle,
            &self.model,
            point.speed_m_s,
            point.altitude_km * 1e3,
            opts,
        )
        .map_err(Error::wrap(Step::Trim))
    }

    /// Level trim at `point` with the default options (all axes).
    pub fn trim(&self, point: FlightPoint) -> Result<TrimResult> {
        self.trim_with(point, &TrimOptions::default())
    }

    /// The level trim a step starts from (linearization, simulation); an error of `step`
    /// ([`Cause::NoTrim`], not bad input) when there is no equilibrium. The front ends' one
    /// "no equilibrium to start from".
    pub fn start(&self, point: FlightPoint, step: Step) -> Result<TrimResult> {
        let t = self.trim(point).map_err(|e| Error { step, ..e })?;
        if t.state.is_none() || t.controls.is_none() {
            return Err(Error {
                step,
                cause: Cause::NoTrim {
                    speed_m_s: point.speed_m_s,
                    altitude_km: point.altitude_km,
                    status: t.status.as_str(),
                },
            });
        }
        Ok(t)
    }

    /// The corridor over a speed × altitude grid (step `corridor`), on the current rayon pool.
    pub fn corridor(
        &self,
        speeds_m_s: &[f64],
        altitudes_km: &[f64],
        opts: &CorridorOptions,
    ) -> Result<Vec<CorridorCell>> {
        let alts: Vec<f64> = altitudes_km.iter().map(|h| h * 1e3).collect();
        corridor_with(
            &self.vehicle,
            &self.model,
            speeds_m_s,
            &alts,
            opts,
            self.operability(),
        )
        .map_err(Error::wrap(Step::Corridor))
    }

    /// One corridor check point (step `corridor`).
    pub fn corridor_point(
        &self,
        point: FlightPoint,
        opts: &CorridorOptions,
    ) -> Result<CorridorCell> {
        corridor_point_with(
            &self.vehicle,
            &self.model,
            point.speed_m_s,
            point.altitude_km * 1e3,
            opts,
            self.operability(),
        )
        .map_err(Error::wrap(Step::Corridor))
    }

    /// The corridor's boundary lines (Fig. 7) from a grid of cells.
    pub fn boundaries(
        &self,
        cells: &[CorridorCell],
        speeds_m_s: &[f64],
        altitudes_km: &[f64],
        opts: &CorridorOptions,
    ) -> Vec<Boundary> {
        let alts: Vec<f64> = altitudes_km.iter().map(|h| h * 1e3).collect();
        boundaries(&self.vehicle, &self.model, cells, speeds_m_s, &alts, opts)
    }

    /// Trim at `point`, then the linearization there (step `linearization`).
    pub fn linearize(&self, point: FlightPoint) -> Result<(TrimResult, Linearization)> {
        let t = self.start(point, Step::Linearization)?;
        let (x0, u0) = (t.state.unwrap_or_default(), t.controls.unwrap_or_default());
        let lin = linearize(&self.vehicle, &self.model, &x0, &u0)
            .map_err(Error::wrap(Step::Linearization))?;
        Ok((t, lin))
    }

    /// Trim at `point`, then a simulation from there with `control` (step `simulation`);
    /// `sink` sees every logged sample.
    pub fn simulate(
        &self,
        point: FlightPoint,
        control: Control,
        opts: &SimOptions,
        sink: &mut dyn FnMut(&Sample) -> ahv_dynamics::Result<()>,
    ) -> Result<(TrimResult, SimResult)> {
        let t = self.start(point, Step::Simulation)?;
        let res = self.simulate_from(&t, control, opts, sink)?;
        Ok((t, res))
    }

    /// A simulation from the trim `t` (which must hold a state) with `control`.
    pub fn simulate_from(
        &self,
        t: &TrimResult,
        control: Control,
        opts: &SimOptions,
        sink: &mut dyn FnMut(&Sample) -> ahv_dynamics::Result<()>,
    ) -> Result<SimResult> {
        let (Some(x0), Some(u0)) = (t.state, t.controls) else {
            return Err(Error {
                step: Step::Simulation,
                cause: Cause::NoTrim {
                    speed_m_s: t.speed_m_s,
                    altitude_km: t.altitude_m / 1e3,
                    status: t.status.as_str(),
                },
            });
        };
        let w = Error::wrap(Step::Simulation);
        match control {
            Control::Lqr => {
                let lin = linearize(&self.vehicle, &self.model, &x0, &u0).map_err(w)?;
                let mut c = LqrController::design(&lin, &x0, &u0, &LqrWeights::default())
                    .map_err(Error::wrap(Step::Simulation))?;
                self.simulate_with(&x0, &mut c, opts, sink)
            }
            Control::None => self.simulate_with(&x0, &mut OpenLoop(u0), opts, sink),
            Control::Track(cmd) => {
                let mut c = self.tracking(t, cmd)?;
                self.simulate_with(&x0, &mut c, opts, sink)
            }
        }
    }

    /// The tracking controller of a commanded step from the trim `t` (step `simulation`): the
    /// LQR at `t`, the trim at the commanded point, the 1-cosine reference between them
    /// (`ahv_dynamics::scenario`). A commanded point that does not trim is an input error
    /// naming its status.
    pub fn tracking(&self, t: &TrimResult, cmd: StepCommand) -> Result<TrackingController> {
        TrackingController::design(&self.vehicle, &self.model, t, cmd, &LqrWeights::default())
            .map_err(Error::wrap(Step::Simulation))
    }

    /// A simulation from `x0` with any controller (step `simulation`).
    pub fn simulate_with(
        &self,
        x0: &ahv_dynamics::State,
        controller: &mut dyn Controller,
        opts: &SimOptions,
        sink: &mut dyn FnMut(&Sample) -> ahv_dynamics::Result<()>,
    ) -> Result<SimResult> {
        simulate(&self.vehicle, &self.model, x0, controller, opts, sink)
            .map_err(Error::wrap(Step::Simulation))
    }
}

/// The table model (`ahv-table/1`) of an aero and an engine database with `vehicle`: the
/// databases themselves, interpolated multilinearly, instead of a fit. Engine rows whose status
/// is not `ok` (choked, unstarted, ...) are holes. As `ahv model table` of the same databases
/// written to CSV (the same grid values: the CSV holds shortest round-trip text).
///
/// # Errors
/// Step `model`: a database that is not a full grid (`ahv_fit::Grid::from_rows`).
pub fn table_model(
    aero: &AeroDatabase,
    engine: Option<&EngineDatabase>,
    vehicle: VehicleData,
    source: &str,
) -> Result<TableModel> {
    let w = Error::wrap(Step::Model);
    let ax: Vec<Vec<f64>> = (0..6).map(|k| aero.axis_column(k)).collect();
    let ax_refs: Vec<&[f64]> = ax.iter().map(Vec::as_slice).collect();
    let cols: Vec<Vec<Option<f64>>> = ahv_fit::table::AERO_COLUMNS
        .iter()
        .map(|n| {
            aero.column(n)
                .map(|c| {
                    c.iter()
                        .map(|&v| Some(v).filter(|v| v.is_finite()))
                        .collect()
                })
                .unwrap_or_else(|| vec![None; aero.rows()])
        })
        .collect();
    let a = Grid::from_rows(
        &ahv_fit::table::AERO_AXES,
        &ax_refs,
        &ahv_fit::table::AERO_COLUMNS,
        &cols,
    )
    .map_err(w)?;
    let e = match engine {
        None => None,
        Some(db) => {
            let n = db.rows();
            let ax: Vec<Vec<f64>> = (0..5)
                .map(|k| (0..n).map(|i| db.axis_value(k, i)).collect())
                .collect();
            let ax_refs: Vec<&[f64]> = ax.iter().map(Vec::as_slice).collect();
            let cols: Vec<Vec<Option<f64>>> = ahv_fit::table::ENGINE_COLUMNS
                .iter()
                .map(|name| {
                    let c = db.column(name);
                    (0..n)
                        .map(|i| {
                            if db.status[i] != EngineStatus::Ok {
                                return None;
                            }
                            c.and_then(|c| c[i]).filter(|v| v.is_finite())
                        })
                        .collect()
                })
                .collect();
            Some(
                Grid::from_rows(
                    &ahv_fit::table::ENGINE_AXES,
                    &ax_refs,
                    &ahv_fit::table::ENGINE_COLUMNS,
                    &cols,
                )
                .map_err(Error::wrap(Step::Model))?,
            )
        }
    };
    TableModel::new(source, vehicle, a, e).map_err(Error::wrap(Step::Model))
}

/// The published model's flyable form: the paper's Eqs. 2–13 in `readings` with its Table 2
/// vehicle, no engine operability (Eq. 48 is its Mach range).
pub fn paper_flight(readings: &ahv_fit::Readings) -> Result<FlightModel> {
    FlightModel::new(Model::paper(readings), &VehicleOptions::default(), None)
}
