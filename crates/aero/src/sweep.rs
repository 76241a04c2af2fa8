//! Points and superposed sweeps over (Mach, α, β, δe1, δe2, δr).
//!
//! Local-inclination methods are exactly additive over components: a component's Cp depends
//! only on its own panels and the free stream. The fixed airframe depends on (Mach, α, β) only;
//! the left wing also on δe1, the right wing on δe2, the tail on δr. A sweep therefore builds
//! the airframe once and each moving surface once per value of its own deflection (the geometry
//! pass), evaluates every component once per (Mach, α, β) and per own deflection, and combines:
//! the paper's 9 × 13 × 13 × 9 × 9 × 5 grid costs 1521 × (airframe + 9 wing + 9 wing + 5 tail)
//! component evaluations instead of 616 005 whole-vehicle ones.
//!
//! The combination adds the per-component sums in the fixed component order, exactly as
//! [`point_with`] does, so a superposed row equals the direct evaluation at the same point to
//! round-off (bit-identical when the mesh of a moving surface depends only on its own
//! deflection, as it must).
//!
//! Parallelism (feature `rayon`): over (Mach, α, β) triples with an order-preserving collect;
//! each triple is evaluated serially. Output is identical for any thread count.

use crate::coefficients::{Coefficients, Condition};
use crate::error::{Error, Result};
use crate::kernel::{BodySums, GroupSums, PanelSet, velocity_direction_geometry};
use crate::rates::{RateDerivatives, add_rate_sums, group_rate_sums};
use crate::source::push_component;

pub use crate::laws::{ConstantCp, PlainNewtonian, PressureLaws};
pub use crate::point::{PreparedState, point_report, point_with};
pub use crate::report::{AeroPoint, AeroPointReport, PointInputs};
pub use crate::source::{
    ComponentPanels, DeflectionsRad, MeshSource, Moves, PartKind, SurfaceMesh, validate_deflections,
};

/// The control deflections (radians): geometry's [`Deflections`], the one definition
/// (δe1 port wing, δe2 starboard wing, + trailing edge down; δr tail, + trailing edge to port).
pub use ahv_geometry::mesh::Deflections;

/// The axes of a tensor-grid sweep (SI, radians). Row order: nested as listed, Mach outermost,
/// δr innermost.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepAxes {
    /// Mach numbers.
    pub mach: Vec<f64>,
    /// Angles of attack \[rad\].
    pub alpha_rad: Vec<f64>,
    /// Sideslip angles \[rad\].
    pub beta_rad: Vec<f64>,
    /// Left-wing deflections \[rad\].
    pub de1_rad: Vec<f64>,
    /// Right-wing deflections \[rad\].
    pub de2_rad: Vec<f64>,
    /// Tail deflections \[rad\].
    pub dr_rad: Vec<f64>,
}

impl SweepAxes {
    /// The axes from interface units (Mach, then α, β, δe1, δe2, δr in degrees): the one
    /// conversion the front ends share.
    pub fn from_deg(
        mach: &[f64],
        alpha_deg: &[f64],
        beta_deg: &[f64],
        de1_deg: &[f64],
        de2_deg: &[f64],
        dr_deg: &[f64],
    ) -> Self {
        let rad = |v: &[f64]| v.iter().map(|x| x.to_radians()).collect::<Vec<_>>();
        Self {
            mach: mach.to_vec(),
            alpha_rad: rad(alpha_deg),
            beta_rad: rad(beta_deg),
            de1_rad: rad(de1_deg),
            de2_rad: rad(de2_deg),
            dr_rad: rad(dr_deg),
        }
    }

    /// Number of rows (the product of the axis lengths).
    pub fn rows(&self) -> usize {
        self.mach.len()
            * self.alpha_rad.len()
            * self.beta_rad.len()
            * self.de1_rad.len()
            * self.de2_rad.len()
            * self.dr_rad.len()
    }

    /// Checks every axis is non-empty and every value is allowed (see [`Condition::validate`],
    /// [`validate_deflections`]); at most 10⁸ rows.
    pub fn validate(&self) -> Result<()> {
        for (name, axis) in [
            ("mach", &self.mach),
            ("alpha_deg", &self.alpha_rad),
            ("beta_deg", &self.beta_rad),
            ("de1_deg", &self.de1_rad),
            ("de2_deg", &self.de2_rad),
            ("dr_deg", &self.dr_rad),
        ] {
            if axis.is_empty() {
                return Err(Error::invalid(name, "[]", "at least one value"));
            }
        }
        let rows = self.rows();
        if rows > 100_000_000 {
            return Err(Error::invalid("rows", rows, "at most 1e8"));
        }
        for &mach in &self.mach {
            for &alpha_rad in &self.alpha_rad {
                for &beta_rad in &self.beta_rad {
                    Condition {
                        mach,
                        alpha_rad,
                        beta_rad,
                    }
                    .validate()?;
                }
            }
        }
        let n = self
            .de1_rad
            .len()
            .max(self.de2_rad.len())
            .max(self.dr_rad.len());
        for i in 0..n {
            let g = |v: &Vec<f64>| v.get(i).copied().unwrap_or(0.0);
            validate_deflections(&Deflections {
                de1_rad: g(&self.de1_rad),
                de2_rad: g(&self.de2_rad),
                dr_rad: g(&self.dr_rad),
            })?;
        }
        Ok(())
    }
}

/// One row of a sweep (inputs in SI/radians, as in [`SweepAxes`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepRow {
    /// Mach number.
    pub mach: f64,
    /// α \[rad\].
    pub alpha_rad: f64,
    /// β \[rad\].
    pub beta_rad: f64,
    /// δe1 \[rad\].
    pub de1_rad: f64,
    /// δe2 \[rad\].
    pub de2_rad: f64,
    /// δr \[rad\].
    pub dr_rad: f64,
    /// Whole-vehicle coefficients.
    pub coefficients: Coefficients,
    /// Panels that used a fallback in this row.
    pub fallback_panels: usize,
    /// The skin-friction part of `coefficients` (zero for inviscid laws).
    pub friction: Coefficients,
    /// Altitude \[m\] of a viscous sweep's row (`None` for inviscid sweeps).
    pub altitude_m: Option<f64>,
}

/// The geometry pass of a superposed sweep: the fixed airframe once, each moving surface once
/// per value of its own deflection.
struct Prepared<C> {
    /// Per component: (moves, choice).
    comps: Vec<(Moves, C)>,
    fixed: PanelSet,
    /// Group index in `fixed` per component (fixed ones).
    fixed_group: Vec<Option<usize>>,
    /// Per deflection axis (De1, De2, Dr), per axis value: panel set and group per component.
    moving: [Vec<(PanelSet, Vec<Option<usize>>)>; 3],
}

fn axis_index(m: Moves) -> Option<usize> {
    match m {
        Moves::Fixed => None,
        Moves::De1 => Some(0),
        Moves::De2 => Some(1),
        Moves::Dr => Some(2),
    }
}

fn prepare<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    axes: &SweepAxes,
) -> Result<Prepared<L::Choice>> {
    let reference = source.reference();
    let base = source.components(&Deflections::default())?;
    let comps: Vec<(Moves, L::Choice)> = base
        .iter()
        .map(|c| (c.moves, laws.choice(&c.name, c.kind)))
        .collect();
    let mut fixed = PanelSet::new();
    let mut fixed_group = vec![None; base.len()];
    for (c, comp) in base.iter().enumerate() {
        if comp.moves == Moves::Fixed {
            fixed_group[c] = Some(push_component(&mut fixed, c, comp, &reference)?);
        }
    }
    let mut moving: [Vec<(PanelSet, Vec<Option<usize>>)>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for (ax, values) in [&axes.de1_rad, &axes.de2_rad, &axes.dr_rad]
        .into_iter()
        .enumerate()
    {
        let any = comps.iter().any(|(m, _)| axis_index(*m) == Some(ax));
        for &val in values {
            let mut d = Deflections::default();
            match ax {
                0 => d.de1_rad = val,
                1 => d.de2_rad = val,
                _ => d.dr_rad = val,
            }
            let mut set = PanelSet::new();
            let mut groups = vec![None; base.len()];
            if any {
                let built = source.components(&d)?;
                if built.len() != base.len()
                    || built
                        .iter()
                        .zip(&base)
                        .any(|(a, b)| a.name != b.name || a.moves != b.moves)
                {
                    return Err(Error::invalid(
                        "mesh source",
                        "components differ between deflection states",
                        "the same component names and order for every deflection",
                    ));
                }
                for (c, comp) in built.iter().enumerate() {
                    if axis_index(comp.moves) == Some(ax) {
                        groups[c] = Some(push_component(&mut set, c, comp, &reference)?);
                    }
                }
            }
            moving[ax].push((set, groups));
        }
    }
    Ok(Prepared {
        comps,
        fixed,
        fixed_group,
        moving,
    })
}

/// All rows of one (Mach, α, β) triple, in (δe1, δe2, δr) nested order.
/// With `rate_step`, also the rows' rate derivatives into `rates_out` (the same superposition:
/// per component, then added in component order).
#[allow(clippy::too_many_arguments)]
fn triple_rows<L: PressureLaws>(
    prep: &Prepared<L::Choice>,
    laws: &L,
    k: &L::AtMach,
    axes: &SweepAxes,
    mach: f64,
    alpha_rad: f64,
    beta_rad: f64,
    rate_step: Option<f64>,
    out: &mut Vec<SweepRow>,
    rates_out: &mut Vec<RateDerivatives>,
) {
    let v = velocity_direction_geometry(alpha_rad, beta_rad);
    let nc = prep.comps.len();
    // Per component: the sums of the fixed component, or per axis value of the moving one.
    let mut fixed_sums: Vec<GroupSums> = vec![GroupSums::default(); nc];
    let mut moving_sums: [Vec<Vec<GroupSums>>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for (c, &(moves, choice)) in prep.comps.iter().enumerate() {
        // Only fixed components have a group in `prep.fixed`.
        if let (None, Some(g)) = (axis_index(moves), prep.fixed_group[c]) {
            fixed_sums[c] = laws.integrate(k, choice, &prep.fixed, g, v);
        }
    }
    for (ax, per_value) in prep.moving.iter().enumerate() {
        moving_sums[ax] = per_value
            .iter()
            .map(|(set, groups)| {
                let mut sums = vec![GroupSums::default(); nc];
                for (c, g) in groups.iter().enumerate() {
                    if let Some(g) = *g {
                        sums[c] = laws.integrate(k, prep.comps[c].1, set, g, v);
                    }
                }
                sums
            })
            .collect();
    }
    for (i1, &de1) in axes.de1_rad.iter().enumerate() {
        for (i2, &de2) in axes.de2_rad.iter().enumerate() {
            for (i3, &dr) in axes.dr_rad.iter().enumerate() {
                let idx = [i1, i2, i3];
                let mut total = BodySums::default();
                let mut friction = BodySums::default();
                let mut fallback_panels = 0;
                for (c, &(moves, _)) in prep.comps.iter().enumerate() {
                    let s = match axis_index(moves) {
                        None => &fixed_sums[c],
                        Some(ax) => &moving_sums[ax][idx[ax]][c],
                    };
                    total.add(&s.sums);
                    friction.add(&s.friction);
                    fallback_panels += s.fallback_panels;
                }
                out.push(SweepRow {
                    mach,
                    alpha_rad,
                    beta_rad,
                    de1_rad: de1,
                    de2_rad: de2,
                    dr_rad: dr,
                    coefficients: Coefficients::from_body(&total, alpha_rad, beta_rad),
                    fallback_panels,
                    friction: Coefficients::from_body(&friction, alpha_rad, beta_rad),
                    altitude_m: None,
                });
            }
        }
    }
    if let Some(h) = rate_step {
        triple_rates(prep, laws, k, axes, alpha_rad, beta_rad, v, h, rates_out);
    }
}

/// The rate derivatives of one (Mach, α, β) triple's rows, in row order.
#[allow(clippy::too_many_arguments)]
fn triple_rates<L: PressureLaws>(
    prep: &Prepared<L::Choice>,
    laws: &L,
    k: &L::AtMach,
    axes: &SweepAxes,
    alpha_rad: f64,
    beta_rad: f64,
    v: [f64; 3],
    h: f64,
    rates_out: &mut Vec<RateDerivatives>,
) {
    let nc = prep.comps.len();
    let zero = [BodySums::default(); 3];
    let mut fixed_rates = vec![zero; nc];
    for (c, &(moves, choice)) in prep.comps.iter().enumerate() {
        if let (None, Some(g)) = (axis_index(moves), prep.fixed_group[c]) {
            fixed_rates[c] = group_rate_sums(laws, k, choice, &prep.fixed, g, v, h);
        }
    }
    let moving_rates: Vec<Vec<Vec<[BodySums; 3]>>> = prep
        .moving
        .iter()
        .map(|per_value| {
            per_value
                .iter()
                .map(|(set, groups)| {
                    let mut d = vec![zero; nc];
                    for (c, g) in groups.iter().enumerate() {
                        if let Some(g) = *g {
                            d[c] = group_rate_sums(laws, k, prep.comps[c].1, set, g, v, h);
                        }
                    }
                    d
                })
                .collect()
        })
        .collect();
    for i1 in 0..axes.de1_rad.len() {
        for i2 in 0..axes.de2_rad.len() {
            for i3 in 0..axes.dr_rad.len() {
                let idx = [i1, i2, i3];
                let mut d = zero;
                for (c, &(moves, _)) in prep.comps.iter().enumerate() {
                    let s = match axis_index(moves) {
                        None => &fixed_rates[c],
                        Some(ax) => &moving_rates[ax][idx[ax]][c],
                    };
                    add_rate_sums(&mut d, s);
                }
                rates_out.push(RateDerivatives::from_body(&d, alpha_rad, beta_rad, h));
            }
        }
    }
}

/// A superposed sweep over the tensor grid `axes` with the pressure laws `laws`, in row order
/// (Mach outermost, δr innermost). With the `rayon` feature it runs on the current rayon pool
/// (the caller's `pool.install`); the result does not depend on the number of threads.
pub fn sweep_with<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    axes: &SweepAxes,
) -> Result<Vec<SweepRow>> {
    sweep_with_progress(source, laws, axes, &|_| {})
}

/// As [`sweep_with`], calling `progress(n)` (from any worker thread) each time `n` more rows
/// are done, e.g. to advance a progress bar.
pub fn sweep_with_progress<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    axes: &SweepAxes,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<SweepRow>> {
    Ok(sweep_with_rates(source, laws, axes, None, progress)?.0)
}

/// As [`sweep_with_progress`]; with `rate_step` also every row's rate derivatives
/// ([`crate::rates`], central differences of that step), in row order, superposed as the
/// coefficients are. Without it the rows are [`sweep_with_progress`]'s, bit for bit.
pub fn sweep_with_rates<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    axes: &SweepAxes,
    rate_step: Option<f64>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<(Vec<SweepRow>, Option<Vec<RateDerivatives>>)> {
    axes.validate()?;
    if let Some(h) = rate_step {
        crate::rates::validate_step(h)?;
    }
    let prep = prepare(source, laws, axes)?;
    let per_mach: Vec<L::AtMach> = map_ordered(&axes.mach, |&m| laws.at_mach(m))
        .into_iter()
        .collect::<Result<_>>()?;
    let triples: Vec<(usize, usize, usize)> = (0..axes.mach.len())
        .flat_map(|i| {
            (0..axes.alpha_rad.len())
                .flat_map(move |j| (0..axes.beta_rad.len()).map(move |k| (i, j, k)))
        })
        .collect();
    let per_triple = axes.de1_rad.len() * axes.de2_rad.len() * axes.dr_rad.len();
    let blocks: Vec<(Vec<SweepRow>, Vec<RateDerivatives>)> = map_ordered(&triples, |&(i, j, k)| {
        let mut out = Vec::with_capacity(per_triple);
        let mut rates = Vec::with_capacity(if rate_step.is_some() { per_triple } else { 0 });
        triple_rows(
            &prep,
            laws,
            &per_mach[i],
            axes,
            axes.mach[i],
            axes.alpha_rad[j],
            axes.beta_rad[k],
            rate_step,
            &mut out,
            &mut rates,
        );
        progress(out.len());
        (out, rates)
    });
    let mut rows = Vec::with_capacity(axes.rows());
    let mut rates = rate_step.map(|_| Vec::with_capacity(axes.rows()));
    for (b, r) in blocks {
        rows.extend(b);
        if let Some(all) = &mut rates {
            all.extend(r);
        }
    }
    Ok((rows, rates))
}

/// Order-preserving map, in parallel with the `rayon` feature.
fn map_ordered<T: Sync, U: Send>(items: &[T], f: impl Fn(&T) -> U + Sync + Send) -> Vec<U> {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        items.par_iter().map(f).collect()
    }
    #[cfg(not(feature = "rayon"))]
    {
        items.iter().map(f).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::ToyVehicle;

    fn axes_deg(m: &[f64], a: &[f64], b: &[f64], d1: &[f64], d2: &[f64], dr: &[f64]) -> SweepAxes {
        let r = |v: &[f64]| v.iter().map(|x| x.to_radians()).collect::<Vec<_>>();
        SweepAxes {
            mach: m.to_vec(),
            alpha_rad: r(a),
            beta_rad: r(b),
            de1_rad: r(d1),
            de2_rad: r(d2),
            dr_rad: r(dr),
        }
    }

    fn rel_close(a: &Coefficients, b: &Coefficients, tol: f64) -> bool {
        let scale = a
            .six()
            .iter()
            .chain(b.six().iter())
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        a.six()
            .iter()
            .zip(b.six())
            .all(|(x, y)| (x - y).abs() <= tol * scale)
    }

    #[test]
    fn superposed_sweep_equals_direct_points() {
        // Superposition is exact for local-inclination methods: 1e-12 relative (round-off; the
        // component sums are added in the same order, so in practice the bits agree).
        let toy = ToyVehicle { n: 4 };
        let axes = axes_deg(
            &[5.0],
            &[-2.0, 4.0],
            &[-3.0, 0.0, 5.0],
            &[-20.0, 0.0, 15.0],
            &[-10.0, 20.0],
            &[-10.0, 0.0, 10.0],
        );
        let rows = sweep_with(&toy, &PlainNewtonian, &axes).unwrap();
        assert_eq!(rows.len(), axes.rows());
        for row in &rows {
            let p = point_with(
                &toy,
                &PlainNewtonian,
                &Condition {
                    mach: row.mach,
                    alpha_rad: row.alpha_rad,
                    beta_rad: row.beta_rad,
                },
                &Deflections {
                    de1_rad: row.de1_rad,
                    de2_rad: row.de2_rad,
                    dr_rad: row.dr_rad,
                },
            )
            .unwrap();
            assert!(
                rel_close(&p.total, &row.coefficients, 1e-12),
                "{row:?} vs {:?}",
                p.total
            );
            assert_eq!(p.fallback_panels, row.fallback_panels);
        }
    }

    #[cfg(feature = "rayon")]
    #[test]
    fn sweep_is_thread_count_independent() {
        let toy = ToyVehicle { n: 3 };
        let axes = axes_deg(
            &[5.0, 6.0],
            &[0.0, 5.0],
            &[-2.0, 2.0],
            &[0.0, 10.0],
            &[-5.0, 5.0],
            &[0.0, 5.0],
        );
        let run = |t: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap();
            pool.install(|| sweep_with(&toy, &PlainNewtonian, &axes).unwrap())
        };
        let one = run(1);
        for t in [2, 3] {
            let other = run(t);
            let bits = |r: &[SweepRow]| {
                r.iter()
                    .flat_map(|x| x.coefficients.six().map(f64::to_bits))
                    .collect::<Vec<_>>()
            };
            assert_eq!(bits(&one), bits(&other));
        }
    }

    #[test]
    fn row_order_is_nested_mach_outermost() {
        let toy = ToyVehicle { n: 1 };
        let axes = axes_deg(
            &[5.0, 7.0],
            &[0.0, 1.0],
            &[0.0],
            &[0.0, 1.0],
            &[0.0],
            &[0.0, 2.0],
        );
        let rows = sweep_with(
            &toy,
            &ConstantCp {
                windward: 0.1,
                leeward: 0.0,
            },
            &axes,
        )
        .unwrap();
        let m: Vec<f64> = rows.iter().map(|r| r.mach).collect();
        assert_eq!(
            m,
            [
                5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 7.0, 7.0, 7.0, 7.0, 7.0, 7.0, 7.0, 7.0
            ]
        );
        let dr: Vec<f64> = rows
            .iter()
            .take(4)
            .map(|r| r.dr_rad.to_degrees().round())
            .collect();
        assert_eq!(dr, [0.0, 2.0, 0.0, 2.0]);
        let de1: Vec<f64> = rows
            .iter()
            .take(4)
            .map(|r| r.de1_rad.to_degrees().round())
            .collect();
        assert_eq!(de1, [0.0, 0.0, 1.0, 1.0]);
    }

    fn toy_point(a: f64, b: f64, d1: f64, d2: f64, dr: f64) -> AeroPoint {
        point_with(
            &ToyVehicle { n: 4 },
            &PlainNewtonian,
            &Condition {
                mach: 6.0,
                alpha_rad: a.to_radians(),
                beta_rad: b.to_radians(),
            },
            &Deflections {
                de1_rad: d1.to_radians(),
                de2_rad: d2.to_radians(),
                dr_rad: dr.to_radians(),
            },
        )
        .unwrap()
    }

    #[test]
    fn control_signs_follow_the_contract() {
        let base = toy_point(2.0, 0.0, 0.0, 0.0, 0.0).total;
        // Symmetric vehicle, β = 0, symmetric controls: no side force, roll or yaw.
        assert!(
            base.c_side.abs() < 1e-14 && base.c_roll.abs() < 1e-14 && base.c_yaw.abs() < 1e-14,
            "{base:?}"
        );
        // Elevators down (aft of the reference): more lift, nose down.
        let e = toy_point(2.0, 0.0, 5.0, 5.0, 0.0).total;
        assert!(e.c_lift > base.c_lift && e.c_pitch < base.c_pitch);
        // Left elevator down, right up: left wing lifts, right wing down: c_roll > 0.
        assert!(toy_point(2.0, 0.0, 5.0, -5.0, 0.0).total.c_roll > 0.0);
        // Rudder trailing edge to port: tail pushed to starboard, nose left: c_yaw < 0.
        assert!(toy_point(2.0, 0.0, 0.0, 0.0, 5.0).total.c_yaw < 0.0);
        // Sideslip (air from starboard) on an aft fin: weathercock stability c_yaw > 0.
        assert!(toy_point(2.0, 3.0, 0.0, 0.0, 0.0).total.c_yaw > 0.0);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let toy = ToyVehicle { n: 1 };
        let c = Condition {
            mach: 0.5,
            alpha_rad: 0.0,
            beta_rad: 0.0,
        };
        let e = point_with(&toy, &PlainNewtonian, &c, &Deflections::default()).unwrap_err();
        assert!(e.to_string().contains("mach"), "{e}");
        let mut axes = axes_deg(&[6.0], &[0.0], &[0.0], &[0.0], &[0.0], &[0.0]);
        axes.dr_rad.clear();
        assert!(sweep_with(&toy, &PlainNewtonian, &axes).is_err());
        axes.dr_rad.push(100f64.to_radians());
        assert!(
            sweep_with(&toy, &PlainNewtonian, &axes)
                .unwrap_err()
                .to_string()
                .contains("dr_deg")
        );
    }
}
