//! The engine database: status and value columns over an [`EngineGrid`], and the function
//! that computes it.

use super::*;
use ahv_fit::Table;
use ahv_scramjet::{Engine, EngineStatus};
use std::collections::BTreeMap;

/// An engine database: its grid, the status of every row and the value columns, `None` where
/// the status leaves a value undefined (never NaN).
#[derive(Clone, Debug)]
pub struct EngineDatabase {
    /// The axes.
    pub grid: EngineGrid,
    /// Status per row (`ok`, `choked`, ...).
    pub status: Vec<EngineStatus>,
    /// Combustion mode per row (`scram`, `ram`; `None` unless the status is `ok`).
    pub mode: Vec<Option<ahv_scramjet::EngineMode>>,
    /// [`ENGINE_VALUES`] columns in that order.
    pub values: Vec<Vec<Option<f64>>>,
    /// The dual-mode isolator's unstart margin per row
    /// ([`ahv_scramjet::EnginePoint::unstart_margin`]: 1 in scram mode, 0 at the isolator's
    /// limit, negative beyond it; `None` at other statuses and for the perfect-gas levels).
    /// Not a CSV column (the database's CSV is the contract of `ahv engine sweep`); the design
    /// studies' `unstart_margin` is its smallest value.
    pub unstart_margin: Vec<Option<f64>>,
}

impl EngineDatabase {
    fn from_rows(grid: EngineGrid, rows: &[ahv_scramjet::SweepRow]) -> EngineDatabase {
        let status = rows.iter().map(|r| r.status).collect();
        let mode = rows.iter().map(|r| r.mode).collect();
        let pick: [fn(&ahv_scramjet::SweepRow) -> Option<f64>; 13] = [
            |r| r.c_thrust_c,
            |r| r.c_thrust_n,
            |r| r.c_lift_e,
            |r| r.c_drag_e,
            |r| r.c_pitch_e,
            |r| r.fuel_flow_kg_s,
            |r| r.thrust_uninstalled_n,
            |r| r.thrust_afterbody_n,
            |r| r.thrust_n,
            |r| r.isp_s,
            |r| r.air_mass_flow_kg_s,
            |r| Some(r.dynamic_pressure_pa),
            |r| r.phi_choke,
        ];
        let values = pick.iter().map(|f| rows.iter().map(f).collect()).collect();
        let unstart_margin = rows.iter().map(|r| r.unstart_margin).collect();
        EngineDatabase {
            grid,
            status,
            mode,
            values,
            unstart_margin,
        }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.status.len()
    }

    /// Rows with status `ok`.
    pub fn ok_rows(&self) -> usize {
        self.status
            .iter()
            .filter(|s| **s == EngineStatus::Ok)
            .count()
    }

    /// The value of axis `k` ([`ENGINE_AXES`] order) on row `i`.
    pub fn axis_value(&self, k: usize, i: usize) -> f64 {
        let axes = self.grid.axes();
        let lens: Vec<usize> = axes.iter().map(|a| a.len()).collect();
        let s = strides(&lens);
        axes[k][(i / s[k]) % lens[k]]
    }

    /// A value column by name ([`ENGINE_VALUES`]).
    pub fn column(&self, name: &str) -> Option<&[Option<f64>]> {
        ENGINE_VALUES
            .iter()
            .position(|n| *n == name)
            .map(|k| self.values[k].as_slice())
    }

    /// The fit crate's table of the rows with status `ok`: the axes, and every value column
    /// that is defined on all of those rows (a column with an undefined value on an `ok` row is
    /// left out, as `ahv fit` leaves out a column with an empty cell).
    pub fn ok_table(&self) -> Result<Table> {
        let ok: Vec<usize> = (0..self.rows())
            .filter(|&i| self.status[i] == EngineStatus::Ok)
            .collect();
        let mut cols = BTreeMap::new();
        for (k, name) in ENGINE_AXES.iter().enumerate() {
            cols.insert(
                name.to_string(),
                ok.iter().map(|&i| self.axis_value(k, i)).collect(),
            );
        }
        for (name, c) in ENGINE_VALUES.iter().zip(&self.values) {
            let col: Option<Vec<f64>> =
                ok.iter().map(|&i| c[i].filter(|v| v.is_finite())).collect();
            if let Some(col) = col {
                cols.insert(name.to_string(), col);
            }
        }
        Table::new(cols).map_err(Error::wrap(Step::Fit))
    }

    /// The value columns defined on every row whatever its status (the free stream's).
    pub const ALWAYS_DEFINED: [&'static str; 1] = ["dynamic_pressure_pa"];

    /// CSV header of [`EngineDatabase::to_csv`] (the contract's columns, then the extras; the
    /// last, `mode`, is `scram`/`ram` on `ok` rows and empty otherwise).
    pub const CSV_HEADER: &'static str = "mach,alpha_deg,beta_deg,altitude_km,phi,c_thrust_c,c_thrust_n,c_lift_e,c_drag_e,c_pitch_e,fuel_flow_kg_s,status,thrust_uninstalled_n,thrust_afterbody_n,thrust_n,isp_s,air_mass_flow_kg_s,dynamic_pressure_pa,phi_choke,mode";

    /// The database as the CSV of `ahv engine sweep`: shortest round-trip text, an empty cell
    /// where a value is undefined.
    pub fn to_csv(&self) -> Vec<u8> {
        let mut out = String::with_capacity(self.rows() * 200);
        out += Self::CSV_HEADER;
        out += "\n";
        let cell = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x}"));
        for i in 0..self.rows() {
            let mut cells: Vec<String> = (0..5)
                .map(|k| format!("{}", self.axis_value(k, i)))
                .collect();
            for c in &self.values[..6] {
                cells.push(cell(c[i]));
            }
            cells.push(self.status[i].as_str().to_string());
            for c in &self.values[6..] {
                cells.push(cell(c[i]));
            }
            cells.push(self.mode[i].map_or("", |m| m.as_str()).to_string());
            out += &cells.join(",");
            out += "\n";
        }
        out.into_bytes()
    }
}

/// The engine database of `engine` on `grid` (step `engine database`), on the current rayon
/// pool in chunks of rows (order-preserving: the same for any thread count); `progress(n)` is
/// called after each chunk with the rows done so far.
pub fn engine_database(
    engine: &Engine,
    grid: &EngineGrid,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<EngineDatabase> {
    use rayon::prelude::*;
    grid.check()
        .map_err(|e| Error::at(Step::EngineDatabase)(e.cause))?;
    let axes = grid.sweep_axes();
    let n = axes.len();
    const CHUNK: usize = 4096;
    let mut rows = Vec::with_capacity(n);
    for start in (0..n).step_by(CHUNK) {
        let end = (start + CHUNK).min(n);
        let part: std::result::Result<Vec<_>, _> = (start..end)
            .into_par_iter()
            .map(|k| {
                let s = axes.state(k);
                engine
                    .point_for_table(&s)
                    .map(|p| ahv_scramjet::SweepRow::from_point(s, &p))
            })
            .collect();
        rows.extend(part.map_err(Error::wrap(Step::EngineDatabase))?);
        progress(end);
    }
    Ok(EngineDatabase::from_rows(grid.clone(), &rows))
}
