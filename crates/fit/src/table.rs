//! Table models (`ahv-table/1`): the aerodynamic and engine databases themselves, flown by
//! multilinear interpolation over their axes instead of a fit.
//!
//! A [`Grid`] is a full tensor grid: axes (sorted, distinct values) and value columns, one value
//! per grid point, row-major with the last axis fastest (the order `ahv aero sweep` and
//! `ahv engine sweep` write). A point the engine could not produce (status other than `ok`:
//! choked, unstarted, ...) is a **hole** (`null` in the file). Interpolation at x, per axis
//! with ≥ 2 values: the cell `[a_i, a_{i+1}]` holding x (the first or last cell off the ends),
//! `t = (x − a_i)/(a_{i+1} − a_i)`, and the value `Σ_corners Π_axes (1 − t or t) · v_corner`
//! over the 2^k corners of the cell (multilinear: exact at the nodes, linear along each axis
//! between them). A corner whose weight is exactly zero is skipped, so that a node next to a
//! hole keeps its value; a corner with weight ≠ 0 that is a hole makes the result a hole
//! ([`Grid::interpolate`] returns `false`): the model never interpolates or extrapolates through
//! a hole. Off the ends of an axis the formula extrapolates linearly from the end cell (the
//! model's validity is the axes' range, and the simulation stops outside it). An axis with one
//! value is constant: the value does not depend on that input.
//!
//! A [`TableModel`] has an aero grid over [`AERO_AXES`] with [`AERO_COLUMNS`] and optionally an
//! engine grid over [`ENGINE_AXES`] with [`ENGINE_COLUMNS`], and forms the totals of the paper's
//! Eqs. 14–17: C_L = c_lift + c_lift_e, C_D = c_drag + c_drag_e, C_m = c_pitch + c_pitch_e,
//! C_T = c_thrust_c + c_thrust_n (without an engine grid, thrust and fuel flow are zero and the
//! engine parts absent). Angles in degrees, altitude in km (the databases' units).

use crate::error::{Error, Result};
use crate::model_data::{Interval, ModelInputs, VehicleData};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The format tag of a table model file.
pub const FORMAT_TABLE: &str = "ahv-table/1";

/// Axes of the aero grid (the input columns of `ahv aero sweep`).
pub const AERO_AXES: [&str; 6] = [
    "mach",
    "alpha_deg",
    "beta_deg",
    "de1_deg",
    "de2_deg",
    "dr_deg",
];
/// Value columns of the aero grid.
pub const AERO_COLUMNS: [&str; 6] = ["c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"];
/// Axes of the engine grid (the input columns of `ahv engine sweep`).
pub const ENGINE_AXES: [&str; 5] = ["mach", "alpha_deg", "beta_deg", "altitude_km", "phi"];
/// Value columns of the engine grid.
pub const ENGINE_COLUMNS: [&str; 6] = [
    "c_thrust_c",
    "c_thrust_n",
    "c_lift_e",
    "c_drag_e",
    "c_pitch_e",
    "fuel_flow_kg_s",
];

/// One axis of a grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// The input's name (with its unit).
    pub name: String,
    /// Strictly increasing values.
    pub values: Vec<f64>,
}

#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridFile {
    axes: Vec<Axis>,
    /// Column name → one value per grid point (`null`: a hole).
    columns: BTreeMap<String, Vec<Option<f64>>>,
}

/// A full tensor grid of values with holes (see the module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GridFile", into = "GridFile")]
pub struct Grid {
    axes: Vec<Axis>,
    names: Vec<String>,
    /// Point-major values: `values[point * names.len() + column]`, NaN for a hole.
    values: Vec<f64>,
    /// Row-major strides of the axes (last axis 1).
    strides: Vec<usize>,
}

impl TryFrom<GridFile> for Grid {
    type Error = Error;
    fn try_from(f: GridFile) -> Result<Grid> {
        let (names, cols): (Vec<String>, Vec<Vec<Option<f64>>>) = f.columns.into_iter().unzip();
        Grid::new(f.axes, names, cols)
    }
}

impl From<Grid> for GridFile {
    fn from(g: Grid) -> GridFile {
        let n = g.names.len();
        let columns = g
            .names
            .iter()
            .enumerate()
            .map(|(c, name)| {
                let col = (0..g.points())
                    .map(|p| Some(g.values[p * n + c]).filter(|v| !v.is_nan()))
                    .collect();
                (name.clone(), col)
            })
            .collect();
        GridFile {
            axes: g.axes,
            columns,
        }
    }
}

impl Grid {
    /// A grid from its axes and columns (each column one value per point, row-major, last axis
    /// fastest; `None` a hole).
    ///
    /// # Errors
    /// [`Error::Invalid`] for an empty or unsorted axis, a non-finite value, or a column of the
    /// wrong length.
    pub fn new(
        axes: Vec<Axis>,
        names: Vec<String>,
        columns: Vec<Vec<Option<f64>>>,
    ) -> Result<Grid> {
        if axes.is_empty() {
            return Err(Error::invalid("axes", "[]", "at least one axis"));
        }
        for a in &axes {
            if a.values.is_empty() {
                return Err(Error::invalid(
                    format!("axis {}", a.name),
                    "[]",
                    "at least one value",
                ));
            }
            if let Some(k) = a.values.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    format!("axis {}[{k}]", a.name),
                    a.values[k],
                    "a finite number",
                ));
            }
            if a.values.windows(2).any(|w| w[1] <= w[0]) {
                return Err(Error::invalid(
                    format!("axis {}", a.name),
                    format!("{:?}", a.values),
                    "strictly increasing values",
                ));
            }
        }
        let mut strides = vec![1usize; axes.len()];
        for k in (0..axes.len() - 1).rev() {
            strides[k] = strides[k + 1] * axes[k + 1].values.len();
        }
        let points = strides[0] * axes[0].values.len();
        let n = names.len();
        let mut values = vec![f64::NAN; points * n];
        for (c, (name, col)) in names.iter().zip(&columns).enumerate() {
            if col.len() != points {
                return Err(Error::invalid(
                    format!("column {name} length"),
                    col.len(),
                    format!("one value per grid point ({points})"),
                ));
            }
            for (p, v) in col.iter().enumerate() {
                match v {
                    Some(v) if !v.is_finite() => {
                        return Err(Error::invalid(
                            format!("column {name}[{p}]"),
                            v,
                            "a finite number or null (a hole)",
                        ));
                    }
                    Some(v) => values[p * n + c] = *v,
                    None => {}
                }
            }
        }
        Ok(Grid {
            axes,
            names,
            values,
            strides,
        })
    }

    /// A grid from scattered rows that together form a full tensor grid: `coords[k]` is the
    /// column of axis `axis_names[k]`, `columns[c]` the column of `names[c]` (`None`: a hole),
    /// every row one grid point. The axes are the distinct coordinates, sorted.
    ///
    /// # Errors
    /// [`Error::Invalid`] for columns of different lengths, a non-finite coordinate, a grid
    /// point given twice, or a grid point missing (the rows do not form a full grid).
    pub fn from_rows(
        axis_names: &[&str],
        coords: &[&[f64]],
        names: &[&str],
        columns: &[Vec<Option<f64>>],
    ) -> Result<Grid> {
        let rows = coords.first().map_or(0, |c| c.len());
        if rows == 0 {
            return Err(Error::invalid("rows", 0, "at least one row"));
        }
        for (n, c) in axis_names.iter().zip(coords) {
            if c.len() != rows {
                return Err(Error::invalid(
                    format!("column {n} length"),
                    c.len(),
                    format!("{rows} (the rows)"),
                ));
            }
            if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    format!("column {n} row {}", k + 1),
                    c[k],
                    "a finite number",
                ));
            }
        }
        let axes: Vec<Axis> = axis_names
            .iter()
            .zip(coords)
            .map(|(n, c)| {
                let mut v = c.to_vec();
                v.sort_by(f64::total_cmp);
                v.dedup();
                Axis {
                    name: n.to_string(),
                    values: v,
                }
            })
            .collect();
        let mut strides = vec![1usize; axes.len()];
        for k in (0..axes.len() - 1).rev() {
            strides[k] = strides[k + 1] * axes[k + 1].values.len();
        }
        let points = strides[0] * axes[0].values.len();
        let mut index = vec![usize::MAX; points];
        for r in 0..rows {
            let mut p = 0;
            for (k, a) in axes.iter().enumerate() {
                // Present by construction of the axis.
                let i = a
                    .values
                    .binary_search_by(|v| v.total_cmp(&coords[k][r]))
                    .unwrap_or(0);
                p += i * strides[k];
            }
            if index[p] != usize::MAX {
                let at: Vec<String> = axis_names
                    .iter()
                    .zip(coords)
                    .map(|(n, c)| format!("{n} = {}", c[r]))
                    .collect();
                return Err(Error::invalid(
                    format!("row {}", r + 1),
                    at.join(", "),
                    format!("each grid point once (also row {})", index[p] + 1),
                ));
            }
            index[p] = r;
        }
        if let Some(p) = index.iter().position(|&r| r == usize::MAX) {
            let at: Vec<String> = axes
                .iter()
                .zip(&strides)
                .map(|(a, s)| format!("{} = {}", a.name, a.values[(p / s) % a.values.len()]))
                .collect();
            return Err(Error::invalid(
                "grid",
                format!("no row at {}", at.join(", ")),
                "a full grid: every combination of the axis values (a point the physics could \
                 not produce is a row with its status, not a missing row)",
            ));
        }
        let cols: Vec<Vec<Option<f64>>> = columns
            .iter()
            .map(|c| index.iter().map(|&r| c.get(r).copied().flatten()).collect())
            .collect();
        for (n, c) in names.iter().zip(columns) {
            if c.len() != rows {
                return Err(Error::invalid(
                    format!("column {n} length"),
                    c.len(),
                    format!("{rows} (the rows)"),
                ));
            }
        }
        Grid::new(axes, names.iter().map(|s| s.to_string()).collect(), cols)
    }

    /// The axes.
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// The value column names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of grid points.
    pub fn points(&self) -> usize {
        self.strides[0] * self.axes[0].values.len()
    }

    /// Number of holes (points with at least one missing value).
    pub fn holes(&self) -> usize {
        let n = self.names.len().max(1);
        self.values
            .chunks(n)
            .filter(|c| c.iter().any(|v| v.is_nan()))
            .count()
    }

    /// The range of each axis.
    pub fn ranges(&self) -> Vec<(String, Interval)> {
        self.axes
            .iter()
            .map(|a| {
                let (lo, hi) = (a.values[0], a.values[a.values.len() - 1]);
                (a.name.clone(), Interval::new(lo, hi))
            })
            .collect()
    }

    /// Multilinear interpolation at `x` (one coordinate per axis) into `out` (one value per
    /// column); `false` when a corner with nonzero weight is a hole (then `out` is unspecified).
    pub fn interpolate(&self, x: &[f64], out: &mut [f64]) -> bool {
        const MAX_AXES: usize = 8;
        let k = self.axes.len().min(MAX_AXES);
        let n = self.names.len();
        let mut base = 0usize;
        // Per axis: the stride to the upper node (0 for a one-value axis) and the weights.
        let mut step = [0usize; MAX_AXES];
        let mut t = [0.0f64; MAX_AXES];
        for j in 0..k {
            let a = &self.axes[j].values;
            let xj = x.get(j).copied().unwrap_or(0.0);
            if a.len() == 1 {
                continue;
            }
            let i = a
                .partition_point(|v| *v <= xj)
                .saturating_sub(1)
                .min(a.len() - 2);
            t[j] = (xj - a[i]) / (a[i + 1] - a[i]);
            base += i * self.strides[j];
            step[j] = self.strides[j];
        }
        for o in out.iter_mut().take(n) {
            *o = 0.0;
        }
        // Only the axes with a fractional position span two nodes; an axis at a node (t = 0,
        // e.g. β = 0 or δr = 0 on a symmetric grid) contributes the factor 1 − t = 1 to every
        // corner with nonzero weight. Enumerating the corners of the active axes only, in
        // increasing order of the full corner index, visits the same corners in the same order
        // with the same products as the full 2^k loop: the same bits, 2^(k − active) times
        // fewer corners.
        let mut active = [0usize; MAX_AXES];
        let mut na = 0;
        for j in 0..k {
            if step[j] != 0 && t[j] != 0.0 {
                active[na] = j;
                na += 1;
            }
        }
        for corner in 0..(1usize << na) {
            let mut w = 1.0;
            let mut p = base;
            for (b, &j) in active[..na].iter().enumerate() {
                if (corner >> b) & 1 == 1 {
                    w *= t[j];
                    p += step[j];
                } else {
                    w *= 1.0 - t[j];
                }
            }
            if w == 0.0 {
                continue;
            }
            let v = &self.values[p * n..(p + 1) * n];
            if v.iter().any(|v| v.is_nan()) {
                return false;
            }
            for (o, v) in out.iter_mut().zip(v) {
                *o += w * v;
            }
        }
        true
    }
}

#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TableFile {
    format: String,
    #[serde(default)]
    source: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    description: String,
    vehicle: VehicleData,
    aero: Grid,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    engine: Option<Grid>,
}

/// The eight quantities the dynamics need, from a table model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TableOutputs {
    /// C_L = c_lift + c_lift_e.
    pub c_lift: f64,
    /// C_D = c_drag + c_drag_e.
    pub c_drag: f64,
    /// C_Y.
    pub c_side: f64,
    /// C_l.
    pub c_roll: f64,
    /// C_m = c_pitch + c_pitch_e.
    pub c_pitch: f64,
    /// C_n.
    pub c_yaw: f64,
    /// C_T = c_thrust_c + c_thrust_n.
    pub c_thrust: f64,
    /// Fuel flow \[kg/s\].
    pub fuel_flow_kg_s: f64,
}

/// A table model in memory (see the module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TableFile", into = "TableFile")]
pub struct TableModel {
    /// Where the model comes from (the database files).
    pub source: String,
    /// Free text.
    pub description: String,
    /// Vehicle data.
    pub vehicle: VehicleData,
    aero: Grid,
    engine: Option<Grid>,
}

impl TryFrom<TableFile> for TableModel {
    type Error = Error;
    fn try_from(f: TableFile) -> Result<TableModel> {
        if f.format != FORMAT_TABLE {
            return Err(Error::invalid(
                "format",
                format!("{:?}", f.format),
                format!("{FORMAT_TABLE:?}"),
            ));
        }
        let mut m = TableModel::new(f.source, f.vehicle, f.aero, f.engine)?;
        m.description = f.description;
        Ok(m)
    }
}

impl From<TableModel> for TableFile {
    fn from(m: TableModel) -> TableFile {
        TableFile {
            format: FORMAT_TABLE.to_string(),
            source: m.source,
            description: m.description,
            vehicle: m.vehicle,
            aero: m.aero,
            engine: m.engine,
        }
    }
}

/// `g` with its axes checked (names and order `axes`) and its columns put in the order
/// `columns` (every one present; others dropped).
fn check_grid(g: Grid, what: &str, axes: &[&str], columns: &[&str]) -> Result<Grid> {
    let have: Vec<&str> = g.axes.iter().map(|a| a.name.as_str()).collect();
    if have != axes {
        return Err(Error::invalid(
            format!("{what}.axes"),
            have.join(", "),
            axes.join(", "),
        ));
    }
    let mut index = Vec::with_capacity(columns.len());
    for c in columns {
        let k = g.names.iter().position(|n| n == c).ok_or_else(|| {
            Error::invalid(
                format!("{what}.columns"),
                g.names.join(", "),
                format!("the columns {}", columns.join(", ")),
            )
        })?;
        index.push(k);
    }
    let n = g.names.len();
    let values = (0..g.points())
        .flat_map(|p| index.iter().map(move |&k| (p, k)))
        .map(|(p, k)| g.values[p * n + k])
        .collect();
    Ok(Grid {
        names: columns.iter().map(|s| s.to_string()).collect(),
        values,
        ..g
    })
}

/// What `ahv model table --json` prints (beside `out`): the grid sizes and the engine's holes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TableSummary {
    /// Nodes of the aero grid.
    pub aero_points: usize,
    /// Nodes of the engine grid (`None` without an engine).
    pub engine_points: Option<usize>,
    /// Engine nodes without a value (rows that were not `ok`).
    pub engine_holes: Option<usize>,
}

impl TableModel {
    /// The grid sizes ([`TableSummary`]).
    pub fn summary(&self) -> TableSummary {
        TableSummary {
            aero_points: self.aero.points(),
            engine_points: self.engine.as_ref().map(Grid::points),
            engine_holes: self.engine.as_ref().map(Grid::holes),
        }
    }

    /// A table model of an aero grid (axes [`AERO_AXES`], columns [`AERO_COLUMNS`], in these
    /// orders) and optionally an engine grid ([`ENGINE_AXES`], [`ENGINE_COLUMNS`]).
    ///
    /// # Errors
    /// [`Error::Invalid`] for other axes, missing columns, or bad vehicle data. Columns are put
    /// in the orders above (a file lists them in any order).
    pub fn new(
        source: impl Into<String>,
        vehicle: VehicleData,
        aero: Grid,
        engine: Option<Grid>,
    ) -> Result<TableModel> {
        vehicle.check()?;
        let aero = check_grid(aero, "aero", &AERO_AXES, &AERO_COLUMNS)?;
        let engine = match engine {
            Some(e) => Some(check_grid(e, "engine", &ENGINE_AXES, &ENGINE_COLUMNS)?),
            None => None,
        };
        Ok(TableModel {
            source: source.into(),
            description: String::new(),
            vehicle,
            aero,
            engine,
        })
    }

    /// The aero grid.
    pub fn aero(&self) -> &Grid {
        &self.aero
    }

    /// The engine grid, if any.
    pub fn engine(&self) -> Option<&Grid> {
        self.engine.as_ref()
    }

    /// The range of each input over both grids (the intersection where both have an axis).
    pub fn validity(&self) -> BTreeMap<String, Interval> {
        let mut out: BTreeMap<String, Interval> = BTreeMap::new();
        let grids = std::iter::once(&self.aero).chain(self.engine.as_ref());
        for (name, r) in grids.flat_map(Grid::ranges) {
            out.entry(name)
                .and_modify(|v| *v = Interval::new(v.min.max(r.min), v.max.min(r.max)))
                .or_insert(r);
        }
        out
    }

    /// The totals at `x`, or `None` where a grid has a hole in the interpolation cell.
    pub fn eval(&self, x: &ModelInputs) -> Option<TableOutputs> {
        let mut a = [0.0; 6];
        let xa = [
            x.mach,
            x.alpha_deg,
            x.beta_deg,
            x.de1_deg,
            x.de2_deg,
            x.dr_deg,
        ];
        if !self.aero.interpolate(&xa, &mut a) {
            return None;
        }
        let mut e = [0.0; 6];
        if let Some(g) = &self.engine {
            let xe = [x.mach, x.alpha_deg, x.beta_deg, x.altitude_km, x.phi];
            if !g.interpolate(&xe, &mut e) {
                return None;
            }
        }
        Some(TableOutputs {
            c_lift: a[0] + e[2],
            c_drag: a[1] + e[3],
            c_side: a[2],
            c_roll: a[3],
            c_pitch: a[4] + e[4],
            c_yaw: a[5],
            c_thrust: e[0] + e[1],
            fuel_flow_kg_s: e[5],
        })
    }

    /// Parses a table model file from JSON text.
    ///
    /// # Errors
    /// [`Error::Json`] or the errors of [`Self::new`] and [`Grid::new`].
    pub fn from_json_str(text: &str) -> Result<TableModel> {
        Ok(serde_json::from_str(text)?)
    }

    /// The model file as JSON (compact: the grids are large; trailing newline).
    pub fn to_json_string(&self) -> String {
        let mut s = serde_json::to_string(self).unwrap_or_default();
        s.push('\n');
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A 3 × 4 grid of f(x, y) = 1 + 2x − 3y + 0.5xy (bilinear: interpolation is exact).
    fn bilinear() -> Grid {
        let xs = [0.0, 1.0, 3.0];
        let ys = [-1.0, 0.0, 2.0, 5.0];
        let f = |x: f64, y: f64| 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * y;
        let (mut cx, mut cy, mut v) = (vec![], vec![], vec![]);
        // Rows in any order: reversed.
        for &x in xs.iter().rev() {
            for &y in ys.iter().rev() {
                cx.push(x);
                cy.push(y);
                v.push(Some(f(x, y)));
            }
        }
        Grid::from_rows(&["x", "y"], &[&cx, &cy], &["f"], &[v]).unwrap()
    }

    #[test]
    fn exact_at_nodes() {
        let g = bilinear();
        let mut out = [0.0];
        for &x in &[0.0, 1.0, 3.0] {
            for &y in &[-1.0, 0.0, 2.0, 5.0] {
                assert!(g.interpolate(&[x, y], &mut out));
                // One product of weight 1 with the node value: exact.
                assert_eq!(out[0], 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * y);
            }
        }
    }

    proptest! {
        /// Bilinear data is reproduced between the nodes (round-off only: 1e-12).
        #[test]
        fn bilinear_reproduced_between_nodes(x in 0.0f64..3.0, y in -1.0f64..5.0) {
            let mut out = [0.0];
            prop_assert!(bilinear().interpolate(&[x, y], &mut out));
            let want = 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * y;
            prop_assert!((out[0] - want).abs() < 1e-12 * (1.0 + want.abs()));
        }

        /// Along one axis between two nodes the value is linear in the coordinate.
        #[test]
        fn linear_between_nodes(s in 0.0f64..1.0) {
            let g = bilinear();
            let (mut a, mut b, mut m) = ([0.0], [0.0], [0.0]);
            g.interpolate(&[1.0, 0.3], &mut a);
            g.interpolate(&[3.0, 0.3], &mut b);
            g.interpolate(&[1.0 + 2.0 * s, 0.3], &mut m);
            prop_assert!((m[0] - (a[0] + s * (b[0] - a[0]))).abs() < 1e-12);
        }
    }

    /// A 3 × 2 × 4 × 3 grid of a nonlinear function of four variables, two columns.
    fn four_axes() -> Grid {
        let ax: [&[f64]; 4] = [
            &[0.0, 1.0, 3.0],
            &[-2.0, 2.0],
            &[-1.0, 0.0, 0.5, 4.0],
            &[5.0, 6.0, 9.0],
        ];
        let mut cols: Vec<Vec<f64>> = vec![vec![]; 4];
        let (mut f, mut g) = (vec![], vec![]);
        for &a in ax[0] {
            for &b in ax[1] {
                for &c in ax[2] {
                    for &d in ax[3] {
                        for (col, v) in cols.iter_mut().zip([a, b, c, d]) {
                            col.push(v);
                        }
                        f.push(Some((a * b).sin() + c * c * d.sqrt()));
                        g.push(Some((a - c).exp() / (1.0 + d * b * b)));
                    }
                }
            }
        }
        let c: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
        Grid::from_rows(&["a", "b", "c", "d"], &c, &["f", "g"], &[f, g]).unwrap()
    }

    /// The definition: the sum over all 2^k corners of the product of the axis weights (in
    /// axis order) times the corner's values, in increasing order of the corner index.
    fn interpolate_by_definition(g: &Grid, x: &[f64]) -> Vec<f64> {
        let n = g.names.len();
        let mut out = vec![0.0; n];
        let k = g.axes.len();
        for corner in 0..(1usize << k) {
            let (mut w, mut p) = (1.0, 0usize);
            for (j, (&xj, axis)) in x.iter().zip(&g.axes).enumerate() {
                let a = &axis.values;
                let i = a
                    .partition_point(|v| *v <= xj)
                    .saturating_sub(1)
                    .min(a.len() - 2);
                let t = (xj - a[i]) / (a[i + 1] - a[i]);
                let up = (corner >> j) & 1 == 1;
                w *= if up { t } else { 1.0 - t };
                p += (i + usize::from(up)) * g.strides[j];
            }
            if w == 0.0 {
                continue;
            }
            for (o, v) in out.iter_mut().zip(&g.values[p * n..(p + 1) * n]) {
                *o += w * v;
            }
        }
        out
    }

    proptest! {
        /// Skipping the axes that sit on a node gives the bits of the full 2^k corner sum,
        /// with coordinates on nodes (either end of an interval), between them and outside.
        #[test]
        fn active_axes_only_give_the_bits_of_the_definition(
            pick in proptest::collection::vec((0usize..5, -0.5f64..1.5), 4),
        ) {
            let g = four_axes();
            let x: Vec<f64> = pick
                .iter()
                .zip(&g.axes)
                .map(|(&(i, s), a)| {
                    let v = &a.values;
                    if i < v.len() { v[i] } else { v[0] + s * (v[v.len() - 1] - v[0]) }
                })
                .collect();
            let mut out = [0.0; 2];
            prop_assert!(g.interpolate(&x, &mut out));
            let want = interpolate_by_definition(&g, &x);
            prop_assert_eq!(out[0].to_bits(), want[0].to_bits());
            prop_assert_eq!(out[1].to_bits(), want[1].to_bits());
        }
    }

    #[test]
    fn holes_are_not_interpolated_through() {
        let xs = [0.0, 0.0, 1.0, 1.0, 2.0, 2.0];
        let ys = [0.0, 1.0, 0.0, 1.0, 0.0, 1.0];
        let v = vec![Some(0.0), Some(1.0), Some(2.0), None, Some(4.0), Some(5.0)];
        let g = Grid::from_rows(&["x", "y"], &[&xs, &ys], &["f"], &[v]).unwrap();
        let mut out = [0.0];
        assert!(g.interpolate(&[0.5, 0.0], &mut out) && out[0] == 1.0);
        // The node (1, 0) beside the hole (1, 1) keeps its value.
        assert!(g.interpolate(&[1.0, 0.0], &mut out) && out[0] == 2.0);
        assert!(!g.interpolate(&[0.5, 0.5], &mut out));
        assert!(!g.interpolate(&[1.5, 0.9], &mut out));
        assert!(!g.interpolate(&[1.0, 1.0], &mut out));
        assert_eq!(g.holes(), 1);
    }

    #[test]
    fn incomplete_or_duplicate_rows_are_errors() {
        let e = Grid::from_rows(
            &["x", "y"],
            &[&[0.0, 1.0, 1.0], &[0.0, 0.0, 1.0]],
            &["f"],
            &[vec![Some(1.0); 3]],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("x = 0") && e.contains("y = 1"), "{e}");
        let e = Grid::from_rows(&["x"], &[&[0.0, 0.0]], &["f"], &[vec![Some(1.0); 2]])
            .unwrap_err()
            .to_string();
        assert!(e.contains("once"), "{e}");
    }

    #[test]
    fn table_model_round_trips_through_json_with_columns_in_any_order() {
        let axes: Vec<Axis> = AERO_AXES
            .iter()
            .map(|n| Axis {
                name: n.to_string(),
                values: if *n == "alpha_deg" {
                    vec![0.0, 2.0]
                } else {
                    vec![0.0]
                },
            })
            .collect();
        let names: Vec<String> = AERO_COLUMNS.iter().rev().map(|s| s.to_string()).collect();
        // Column k (reversed order) holds k + point index.
        let cols: Vec<Vec<Option<f64>>> = (0..6)
            .map(|k| vec![Some(k as f64), Some(k as f64 + 1.0)])
            .collect();
        let g = Grid::new(axes, names, cols).unwrap();
        let m = TableModel::new("t", VehicleData::paper(43.0), g, None).unwrap();
        let x = ModelInputs {
            alpha_deg: 1.0,
            ..Default::default()
        };
        let o = m.eval(&x).unwrap();
        // c_yaw was written first (k = 0), c_lift last (k = 5): midway between the nodes.
        assert_eq!((o.c_yaw, o.c_lift, o.c_thrust), (0.5, 5.5, 0.0));
        let back = TableModel::from_json_str(&m.to_json_string()).unwrap();
        assert_eq!(back.eval(&x), Some(o));
        assert_eq!(back.to_json_string(), m.to_json_string());
    }

    #[test]
    fn one_value_axis_is_constant_and_json_round_trips() {
        let g = Grid::from_rows(
            &["x", "y"],
            &[&[0.0, 1.0], &[2.0, 2.0]],
            &["f"],
            &[vec![Some(1.0), None]],
        )
        .unwrap();
        let mut out = [0.0];
        assert!(g.interpolate(&[0.0, 7.0], &mut out) && out[0] == 1.0);
        let text = serde_json::to_string(&g).unwrap();
        assert!(text.contains("null"));
        let back: Grid = serde_json::from_str(&text).unwrap();
        assert_eq!(back.holes(), 1);
        assert_eq!(serde_json::to_string(&back).unwrap(), text);
    }
}
