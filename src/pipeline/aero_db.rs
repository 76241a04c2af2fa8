//! The aerodynamic database: columnar coefficients over an [`AeroGrid`], with optional rate and
//! viscous columns, and the functions that compute it.

use super::*;
use ahv_aero::config::MethodLaws;
use ahv_aero::rates::RateDerivatives;
use ahv_aero::sweep::{MeshSource, SweepRow as AeroRow};
use ahv_aero::viscous::ViscousConfig;
use ahv_fit::Table;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// An aerodynamic database: its grid and one column per coefficient, in row order.
#[derive(Clone, Debug)]
pub struct AeroDatabase {
    /// The axes.
    pub grid: AeroGrid,
    /// `c_lift, c_drag, c_side, c_roll, c_pitch, c_yaw` ([`AERO_COEFFICIENTS`] order), wind
    /// axes for the forces, body axes for the moments (the aero crate's conventions).
    pub coefficients: [Vec<f64>; 6],
    /// Panels per row that fell back to another method (0 almost everywhere).
    pub fallback_panels: Vec<usize>,
    /// With skin friction (a viscous database): its altitude axis (outermost, before Mach),
    /// the friction part of c_drag per row, and the settings. `None`: inviscid.
    pub viscous: Option<ViscousColumns>,
    /// With rate derivatives (`ahv aero sweep --rates`): one column per
    /// [`RateDerivatives::NAMES`] entry and the step. `None`: no rate columns.
    pub rates: Option<RateColumns>,
}

/// The rate-derivative columns of an [`AeroDatabase`] (`ahv_aero::rates`): per row, the
/// derivatives of the six coefficients in p̂ = p b/2V, q̂ = q c/2V, r̂ = r b/2V.
#[derive(Clone, Debug, PartialEq)]
pub struct RateColumns {
    /// The central-difference step in each non-dimensional rate.
    pub rate_step: f64,
    /// One column per name of [`RateDerivatives::NAMES`], in that order.
    pub columns: Vec<Vec<f64>>,
}

impl RateColumns {
    fn from_rows(rate_step: f64, rows: &[RateDerivatives]) -> RateColumns {
        let mut columns = vec![Vec::with_capacity(rows.len()); RateDerivatives::NAMES.len()];
        for r in rows {
            for (col, v) in columns.iter_mut().zip(r.values()) {
                col.push(v);
            }
        }
        RateColumns { rate_step, columns }
    }
}

/// The viscous part of an [`AeroDatabase`]: rows run over `altitude_km` outermost, then the
/// grid's axes.
#[derive(Clone, Debug, PartialEq)]
pub struct ViscousColumns {
    /// Altitudes \[km\] (US76), the outermost axis.
    pub altitude_km: Vec<f64>,
    /// The skin-friction part of `c_drag` (included in it), per row.
    pub c_drag_friction: Vec<f64>,
    /// The viscous settings (its `altitude_m` is the first altitude's).
    pub config: ViscousConfig,
}

/// The row-major strides of a tensor grid.
pub(super) fn strides(lens: &[usize]) -> Vec<usize> {
    let mut s = vec![1; lens.len()];
    for k in (0..lens.len().saturating_sub(1)).rev() {
        s[k] = s[k + 1] * lens[k + 1];
    }
    s
}

impl AeroDatabase {
    fn from_rows(grid: AeroGrid, rows: Vec<AeroRow>) -> AeroDatabase {
        let mut coefficients: [Vec<f64>; 6] = Default::default();
        for c in &mut coefficients {
            c.reserve_exact(rows.len());
        }
        let mut fallback_panels = Vec::with_capacity(rows.len());
        for r in &rows {
            for (col, v) in coefficients.iter_mut().zip(r.coefficients.six()) {
                col.push(v);
            }
            fallback_panels.push(r.fallback_panels);
        }
        AeroDatabase {
            grid,
            coefficients,
            fallback_panels,
            viscous: None,
            rates: None,
        }
    }

    /// The CSV header of [`AeroDatabase::to_csv`]: [`Self::CSV_HEADER`], or for a viscous
    /// database [`Self::CSV_HEADER_VISCOUS`]; with rate columns, their names
    /// ([`RateDerivatives::NAMES`]) before `fallback_panels`.
    pub fn csv_header(&self) -> String {
        let base = if self.viscous.is_some() {
            Self::CSV_HEADER_VISCOUS
        } else {
            Self::CSV_HEADER
        };
        match &self.rates {
            None => base.to_string(),
            Some(_) => {
                let head = base.trim_end().trim_end_matches("fallback_panels");
                format!(
                    "{head}{},fallback_panels\n",
                    RateDerivatives::NAMES.join(",")
                )
            }
        }
    }

    /// Every column but `fallback_panels`, in the order of [`Self::csv_header`] (the wheel's
    /// sweep dict): the axes on every row, the coefficients, and for a viscous database
    /// `altitude_km` first and `c_drag_friction` after the coefficients.
    pub fn float_columns(&self) -> Vec<(&'static str, Vec<f64>)> {
        let mut out = Vec::with_capacity(15);
        if let Some(v) = &self.viscous {
            let per = self.grid.rows();
            let col = (0..self.rows())
                .map(|i| v.altitude_km[i / per])
                .collect::<Vec<_>>();
            out.push(("altitude_km", col));
        }
        for (k, name) in AERO_AXES.iter().enumerate() {
            out.push((*name, self.axis_column(k)));
        }
        for (name, c) in AERO_COEFFICIENTS.iter().zip(&self.coefficients) {
            out.push((*name, c.clone()));
        }
        if let Some(v) = &self.viscous {
            out.push(("c_drag_friction", v.c_drag_friction.clone()));
        }
        if let Some(r) = &self.rates {
            for (name, c) in RateDerivatives::NAMES.iter().zip(&r.columns) {
                out.push((*name, c.clone()));
            }
        }
        out
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.fallback_panels.len()
    }

    /// The value of axis `k` ([`AERO_AXES`] order) on every row.
    pub fn axis_column(&self, k: usize) -> Vec<f64> {
        let axes = self.grid.axes();
        let lens: Vec<usize> = axes.iter().map(|a| a.len()).collect();
        let s = strides(&lens);
        (0..self.rows())
            .map(|i| axes[k][(i / s[k]) % lens[k]])
            .collect()
    }

    /// A coefficient column by name ([`AERO_COEFFICIENTS`], or with rate columns one of
    /// [`RateDerivatives::NAMES`]).
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        if let Some(k) = AERO_COEFFICIENTS.iter().position(|n| *n == name) {
            return Some(self.coefficients[k].as_slice());
        }
        let r = self.rates.as_ref()?;
        RateDerivatives::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|k| r.columns[k].as_slice())
    }

    /// The fit crate's table of this database: the six axes (degrees, as on the grid) and the
    /// six coefficients, every row (and a viscous database's `altitude_km`, `c_drag_friction`).
    pub fn table(&self) -> Result<Table> {
        let cols: BTreeMap<String, Vec<f64>> = self
            .float_columns()
            .into_iter()
            .map(|(name, c)| (name.to_string(), c))
            .collect();
        Table::new(cols).map_err(Error::wrap(Step::Fit))
    }

    /// CSV header of [`AeroDatabase::to_csv`] (the contract's columns, then `fallback_panels`).
    pub const CSV_HEADER: &'static str = "mach,alpha_deg,beta_deg,de1_deg,de2_deg,dr_deg,c_lift,c_drag,c_side,c_roll,c_pitch,c_yaw,fallback_panels\n";

    /// CSV header of a viscous database (`ahv aero sweep --viscous`): the altitude axis first,
    /// `c_drag_friction` after the six coefficients.
    pub const CSV_HEADER_VISCOUS: &'static str = "altitude_km,mach,alpha_deg,beta_deg,de1_deg,de2_deg,dr_deg,c_lift,c_drag,c_side,c_roll,c_pitch,c_yaw,c_drag_friction,fallback_panels\n";

    /// The database as the CSV of `ahv aero sweep`: axis values and coefficients as their
    /// shortest round-trip text. Rows are formatted in blocks on the current rayon pool and
    /// concatenated in order: the bytes do not depend on the thread count.
    pub fn to_csv(&self) -> Vec<u8> {
        use rayon::prelude::*;
        let axes = self.grid.axes();
        let text: Vec<Vec<String>> = axes
            .iter()
            .map(|v| v.iter().map(|x| format!("{x}")).collect())
            .collect();
        let lens: Vec<usize> = axes.iter().map(|a| a.len()).collect();
        let s = strides(&lens);
        let n = self.rows();
        let per = self.grid.rows();
        let alt_text: Option<Vec<String>> = self
            .viscous
            .as_ref()
            .map(|v| v.altitude_km.iter().map(|x| format!("{x}")).collect());
        let header = self.csv_header();
        let header = header.as_str();
        const BLOCK: usize = 8192;
        let blocks: Vec<String> = (0..n.div_ceil(BLOCK))
            .into_par_iter()
            .map(|b| {
                let lo = b * BLOCK;
                let hi = (lo + BLOCK).min(n);
                let mut out = String::with_capacity((hi - lo) * 160);
                for idx in lo..hi {
                    if let Some(alt) = &alt_text {
                        out.push_str(&alt[idx / per]);
                        out.push(',');
                    }
                    for (k, names) in text.iter().enumerate() {
                        out.push_str(&names[(idx / s[k]) % lens[k]]);
                        out.push(',');
                    }
                    for c in &self.coefficients {
                        let _ = write!(out, "{},", c[idx]);
                    }
                    if let Some(v) = &self.viscous {
                        let _ = write!(out, "{},", v.c_drag_friction[idx]);
                    }
                    if let Some(r) = &self.rates {
                        for c in &r.columns {
                            let _ = write!(out, "{},", c[idx]);
                        }
                    }
                    let _ = writeln!(out, "{}", self.fallback_panels[idx]);
                }
                out
            })
            .collect();
        let mut out =
            Vec::with_capacity(header.len() + blocks.iter().map(String::len).sum::<usize>());
        out.extend_from_slice(header.as_bytes());
        for b in &blocks {
            out.extend_from_slice(b.as_bytes());
        }
        out
    }
}

/// The aerodynamic database of any mesh source (the vehicle, or a user STL) with the pressure
/// laws `laws` on `grid` (step `aero database`): a superposed panel sweep on the current rayon
/// pool, the same for any thread count. `progress(n)` is called as `n` more rows are done.
pub fn aero_database<S: MeshSource + ?Sized, L: ahv_aero::sweep::PressureLaws>(
    source: &S,
    laws: &L,
    grid: &AeroGrid,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<AeroDatabase> {
    aero_database_with_rates(source, laws, grid, None, progress)
}

/// As [`aero_database`]; with `rate_step` the database also holds the rate derivatives of
/// every row ([`RateColumns`], `ahv aero sweep --rates`; central differences of that step in
/// the non-dimensional rates, `ahv_aero::rates`).
pub fn aero_database_with_rates<S: MeshSource + ?Sized, L: ahv_aero::sweep::PressureLaws>(
    source: &S,
    laws: &L,
    grid: &AeroGrid,
    rate_step: Option<f64>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<AeroDatabase> {
    grid.check()
        .map_err(|e| Error::at(Step::AeroDatabase)(e.cause))?;
    let (rows, rates) =
        ahv_aero::sweep::sweep_with_rates(source, laws, &grid.sweep_axes(), rate_step, progress)
            .map_err(Error::wrap(Step::AeroDatabase))?;
    let mut db = AeroDatabase::from_rows(grid.clone(), rows);
    if let (Some(h), Some(r)) = (rate_step, rates) {
        db.rates = Some(RateColumns::from_rows(h, &r));
    }
    Ok(db)
}

/// The viscous aerodynamic database (skin friction in every coefficient, see
/// `ahv_aero::viscous`) of any mesh source with the inviscid laws `laws` and the viscous
/// settings `viscous` on `grid` at each of `altitudes_km` (the outermost axis; step `aero
/// database`): a superposed sweep per altitude on the current rayon pool, the same for any
/// thread count.
pub fn viscous_aero_database<S: MeshSource + ?Sized>(
    source: &S,
    laws: &MethodLaws,
    viscous: &ViscousConfig,
    altitudes_km: &[f64],
    grid: &AeroGrid,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<AeroDatabase> {
    viscous_aero_database_with_rates(source, laws, viscous, altitudes_km, grid, None, progress)
}

/// As [`viscous_aero_database`]; with `rate_step` also the rate derivatives of every row (of
/// the pressures; see [`aero_database_with_rates`]).
pub fn viscous_aero_database_with_rates<S: MeshSource + ?Sized>(
    source: &S,
    laws: &MethodLaws,
    viscous: &ViscousConfig,
    altitudes_km: &[f64],
    grid: &AeroGrid,
    rate_step: Option<f64>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<AeroDatabase> {
    grid.check()
        .map_err(|e| Error::at(Step::AeroDatabase)(e.cause))?;
    check_axis("altitude_km", altitudes_km).map_err(|e| Error::at(Step::AeroDatabase)(e.cause))?;
    let alts_m: Vec<f64> = altitudes_km.iter().map(|h| h * 1000.0).collect();
    let (rows, rates) = ahv_aero::viscous::sweep_viscous_with_rates(
        source,
        laws,
        viscous,
        &alts_m,
        &grid.sweep_axes(),
        rate_step,
        progress,
    )
    .map_err(Error::wrap(Step::AeroDatabase))?;
    let c_drag_friction = rows.iter().map(|r| r.friction.c_drag).collect();
    let mut db = AeroDatabase::from_rows(grid.clone(), rows);
    db.viscous = Some(ViscousColumns {
        altitude_km: altitudes_km.to_vec(),
        c_drag_friction,
        config: ViscousConfig {
            altitude_m: alts_m[0],
            ..*viscous
        },
    });
    if let (Some(h), Some(r)) = (rate_step, rates) {
        db.rates = Some(RateColumns::from_rows(h, &r));
    }
    Ok(db)
}

/// The largest L/D per Mach of a longitudinal sweep's `rows` (Mach outermost, one row per α of
/// `alphas_deg`, β and deflections fixed), and the α where it occurs; `None` where the drag
/// vanishes on every α. Ties keep the smallest α.
pub fn max_l_over_d(rows: &[AeroRow], machs: &[f64], alphas_deg: &[f64]) -> Vec<MachLiftToDrag> {
    let n = alphas_deg.len();
    machs
        .iter()
        .enumerate()
        .map(|(i, &mach)| {
            let best = rows
                .get(i * n..(i + 1) * n)
                .unwrap_or(&[])
                .iter()
                .zip(alphas_deg)
                .filter_map(|(r, &al)| {
                    let c = &r.coefficients;
                    (c.c_drag.abs() > 1e-12)
                        .then(|| (c.c_lift / c.c_drag, al))
                        .filter(|(v, _)| v.is_finite())
                })
                .fold(None, |acc: Option<(f64, f64)>, x| match acc {
                    Some(b) if b.0 >= x.0 => Some(b),
                    _ => Some(x),
                });
            MachLiftToDrag {
                mach,
                max_l_over_d: best.map(|b| b.0),
                alpha_deg: best.map(|b| b.1),
            }
        })
        .collect()
}

/// The largest L/D at one Mach number.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MachLiftToDrag {
    /// Mach number.
    pub mach: f64,
    /// The largest L/D on the α axis (`None` where the drag vanishes on every α).
    pub max_l_over_d: Option<f64>,
    /// The α where it occurs \[deg\].
    pub alpha_deg: Option<f64>,
}
