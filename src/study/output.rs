//! The study's table and documents: columns and cells of `designs.csv`, the `study.json`
//! summary, and the chunk documents a run writes (and a rerun reads back) for resume.
//!
//! Columns, in order: `design`, each parameter under its configuration path, the metrics
//! ([`Study::columns`]), `status`. Per cruise point `k` (1-based) the columns end in `_k`; the
//! fixed-δT thrust trend's slopes are named by δT and Mach pair
//! (`thrust_mach_slope_n_phi_0p5_mach_5_6`). A value
//! the physics cannot give is an empty cell (JSON `null`) beside its status; floats are written
//! as Rust's shortest round-trip text, so a chunk read back gives the same bits, and the table
//! rendered from chunks read back is the same bytes as the one rendered from chunks in memory.

use super::metrics::{DesignResult, DesignStatus};
use super::{Error, Result, Study};
use crate::pipeline::{AeroGrid, EngineGrid};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One cell of the table.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// A number (`None`: an empty cell).
    Num(Option<f64>),
    /// A count.
    Count(Option<usize>),
    /// A status word (`None`: an empty cell).
    Word(Option<&'static str>),
    /// A yes/no (`true`, `false`; `None`: an empty cell).
    Flag(Option<bool>),
}

impl Cell {
    /// The cell's CSV text.
    pub fn text(&self) -> String {
        match self {
            Cell::Num(Some(v)) => format!("{v}"),
            Cell::Count(Some(n)) => n.to_string(),
            Cell::Word(Some(w)) => (*w).to_string(),
            Cell::Flag(Some(b)) => b.to_string(),
            _ => String::new(),
        }
    }

    /// The cell as a number: numbers and counts (flags are 1 / 0); `None` for words and empty
    /// cells.
    pub fn number(&self) -> Option<f64> {
        match self {
            Cell::Num(v) => *v,
            Cell::Count(n) => n.map(|n| n as f64),
            Cell::Flag(b) => b.map(|b| if b { 1.0 } else { 0.0 }),
            Cell::Word(_) => None,
        }
    }
}

fn num(v: Option<f64>) -> Cell {
    Cell::Num(v.filter(|x| x.is_finite()))
}

/// A Mach number as a column suffix: `6` → `6`, `6.5` → `6p5`.
fn mach_tag(m: f64) -> String {
    format!("{m}").replace('.', "p").replace('-', "m")
}

/// The results of one chunk of designs: the document a run writes to `chunks/` and a worker
/// returns to its client.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Chunk {
    /// The chunk's index.
    pub chunk: usize,
    /// Its first design.
    pub first_design: usize,
    /// Its designs in order.
    pub designs: Vec<DesignResult>,
}

impl Chunk {
    /// The chunk's document (JSON, one line and a newline).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default() + "\n"
    }
}

#[derive(Serialize)]
struct Grids {
    aero: AeroGrid,
    engine: EngineGrid,
    corridor_speeds_m_s: Vec<f64>,
    corridor_altitudes_km: Vec<f64>,
}

#[derive(Serialize)]
struct StudyDocument<'a> {
    study: &'a Study,
    grids: Grids,
    columns: Vec<String>,
    counts: BTreeMap<&'static str, usize>,
    designs: &'a [DesignResult],
}

impl Study {
    /// The file name of chunk `k` inside the output folder's `chunks/`.
    pub fn chunk_file_name(k: usize) -> String {
        format!("chunk_{k:06}.json")
    }

    /// The metric columns (without `design`, the parameters and `status`).
    pub fn metric_columns(&self) -> Vec<String> {
        let mut c: Vec<String> = ["volume_m3", "wetted_area_m2", "max_l_over_d"]
            .map(String::from)
            .to_vec();
        for &m in &self.mach {
            let t = mach_tag(m);
            c.push(format!("max_l_over_d_mach_{t}"));
            c.push(format!("alpha_max_l_over_d_deg_mach_{t}"));
        }
        for n in [
            "dcm_dalpha_per_deg",
            "dcn_dbeta_per_deg",
            "dcl_dbeta_per_deg",
            "corridor_area_m_s_km",
            "corridor_nodes_inside",
            "peak_heat_flux_w_m2",
        ] {
            c.push(n.into());
        }
        for k in 1..=self.cruise.len() {
            for n in [
                "trim_status",
                "alpha_deg",
                "de_deg",
                "phi",
                "short_period_pole",
                "inside_corridor",
                "engine_status",
                "isp_s",
                "fuel_flow_kg_s",
                "friction_share",
                "peak_heat_flux_w_m2",
                "afterbody_share",
            ] {
                c.push(format!("{n}_{k}"));
            }
        }
        for n in ["unstart_margin", "unstarted_points", "choked_points"] {
            c.push(n.into());
        }
        let t = &self.thrust_trend;
        for &phi in &t.phi {
            for w in t.mach.windows(2) {
                c.push(format!(
                    "thrust_mach_slope_n_phi_{}_mach_{}_{}",
                    mach_tag(phi),
                    mach_tag(w[0]),
                    mach_tag(w[1])
                ));
            }
        }
        c.push("thrust_mach_slope_min_n".into());
        c.push("thrust_rises_at_falling_rate".into());
        c
    }

    /// Every column of `designs.csv`.
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["design".to_string()];
        c.extend(self.parameters.iter().map(|p| p.path.clone()));
        c.extend(self.metric_columns());
        c.push("status".into());
        c
    }

    /// The metric cells of a design ([`Study::metric_columns`] order); empty cells for a design
    /// that did not run.
    pub fn metric_cells(&self, d: &DesignResult) -> Vec<Cell> {
        let Some(m) = &d.metrics else {
            return self
                .metric_columns()
                .iter()
                .map(|_| Cell::Num(None))
                .collect();
        };
        let mut c = vec![
            num(Some(m.volume_m3)),
            num(Some(m.wetted_area_m2)),
            num(m.max_l_over_d),
        ];
        for &mach in &self.mach {
            let l = m.l_over_d.iter().find(|l| l.mach == mach);
            c.push(num(l.and_then(|l| l.max_l_over_d)));
            c.push(num(l.and_then(|l| l.alpha_deg)));
        }
        c.push(num(Some(m.derivatives.dcm_dalpha_per_deg)));
        c.push(num(Some(m.derivatives.dcn_dbeta_per_deg)));
        c.push(num(Some(m.derivatives.dcl_dbeta_per_deg)));
        c.push(num(Some(m.corridor_area_m_s_km)));
        c.push(Cell::Count(Some(m.corridor_nodes_inside)));
        c.push(num(m.peak_heat_flux_w_m2));
        for k in 0..self.cruise.len() {
            match m.cruise.get(k) {
                Some(p) => {
                    c.push(Cell::Word(Some(p.trim_status.as_str())));
                    c.push(num(p.alpha_deg));
                    c.push(num(p.de_deg));
                    c.push(num(p.phi));
                    c.push(num(p.short_period_pole_per_s));
                    c.push(Cell::Flag(Some(p.inside_corridor)));
                    c.push(Cell::Word(p.engine_status.map(|s| s.as_str())));
                    c.push(num(p.isp_s));
                    c.push(num(p.fuel_flow_kg_s));
                    c.push(num(p.friction_share));
                    c.push(num(p.peak_heat_flux_w_m2));
                    c.push(num(p.afterbody_share));
                }
                None => c.extend(std::iter::repeat_n(Cell::Num(None), 12)),
            }
        }
        let g = m.engine_grid.as_ref();
        c.push(num(g.and_then(|g| g.unstart_margin)));
        c.push(Cell::Count(g.map(|g| g.unstarted_points)));
        c.push(Cell::Count(g.map(|g| g.choked_points)));
        let t = &self.thrust_trend;
        for &phi in &t.phi {
            let trend = m.thrust_trend.iter().find(|x| x.phi == phi);
            for j in 0..t.mach.len().saturating_sub(1) {
                c.push(num(trend.and_then(|x| x.slopes_n.get(j).copied().flatten())));
            }
        }
        c.push(num(m.thrust_mach_slope_min_n()));
        c.push(Cell::Flag(m.thrust_rises_at_falling_rate));
        c
    }

    /// A metric of a design by column name (`None`: no such metric column).
    pub fn metric(&self, d: &DesignResult, name: &str) -> Option<Cell> {
        let k = self.metric_columns().iter().position(|c| c == name)?;
        self.metric_cells(d).into_iter().nth(k)
    }

    /// `designs.csv`: the header and one row per design, in the order given.
    pub fn designs_csv(&self, designs: &[DesignResult]) -> String {
        let mut out = self.columns().join(",");
        out.push('\n');
        for d in designs {
            let mut row = vec![d.design.to_string()];
            row.extend(d.parameters.iter().map(|v| num(Some(*v)).text()));
            row.extend(self.metric_cells(d).iter().map(Cell::text));
            row.push(d.status.as_str().to_string());
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }

    /// `study.json`: the study (with its resolved base configuration and designs), the grids of
    /// its fidelity, the columns, the count of designs per status, and every design's result.
    pub fn study_json(&self, designs: &[DesignResult]) -> String {
        let (corridor_speeds_m_s, corridor_altitudes_km) = self.fidelity.corridor_axes();
        let mut counts = BTreeMap::new();
        for s in [
            DesignStatus::Ok,
            DesignStatus::InvalidConfig,
            DesignStatus::Failed,
        ] {
            counts.insert(s.as_str(), designs.iter().filter(|d| d.status == s).count());
        }
        let doc = StudyDocument {
            study: self,
            grids: Grids {
                aero: self.fidelity.aero_grid(),
                engine: self.fidelity.engine_grid(),
                corridor_speeds_m_s,
                corridor_altitudes_km,
            },
            columns: self.columns(),
            counts,
            designs,
        };
        serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n"
    }

    /// Reads chunk `k`'s document and checks that it belongs to this study (its index, its
    /// designs and their parameter values, bit for bit).
    pub fn read_chunk(&self, k: usize, text: &str) -> Result<Chunk> {
        let r = self.chunk_range(k)?;
        let what = format!("chunk {k}");
        let bad = |why: String| Error::Document {
            what: what.clone(),
            why,
        };
        let c: Chunk = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        if c.chunk != k || c.first_design != r.start || c.designs.len() != r.len() {
            return Err(bad(format!(
                "holds chunk {} from design {} ({} designs); expected chunk {k} from design {} \
                 ({} designs)",
                c.chunk,
                c.first_design,
                c.designs.len(),
                r.start,
                r.len()
            )));
        }
        for (d, i) in c.designs.iter().zip(r) {
            let same = d.design == i
                && d.parameters.len() == self.designs[i].len()
                && d.parameters
                    .iter()
                    .zip(&self.designs[i])
                    .all(|(a, b)| a.to_bits() == b.to_bits());
            if !same {
                return Err(bad(format!("design {i} differs from the study's")));
            }
        }
        Ok(c)
    }

    /// The designs of every chunk in order (`chunks[k]` is chunk `k`).
    pub fn collect(&self, chunks: &[Chunk]) -> Result<Vec<DesignResult>> {
        if chunks.len() != self.chunk_count() {
            return Err(Error::Document {
                what: "chunks".into(),
                why: format!(
                    "{} given, the study has {}",
                    chunks.len(),
                    self.chunk_count()
                ),
            });
        }
        let mut out = Vec::with_capacity(self.design_count());
        for (k, c) in chunks.iter().enumerate() {
            if c.chunk != k {
                return Err(Error::Document {
                    what: format!("chunk {k}"),
                    why: format!("holds chunk {}", c.chunk),
                });
            }
            out.extend(c.designs.iter().cloned());
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::metrics::DesignResult;

    #[test]
    fn cells_print_as_the_contract_says() {
        assert_eq!(Cell::Num(Some(0.1)).text(), "0.1");
        assert_eq!(Cell::Num(None).text(), "");
        assert_eq!(num(Some(f64::NAN)).text(), "", "never NaN in a cell");
        assert_eq!(Cell::Flag(Some(true)).text(), "true");
        assert_eq!(Cell::Word(Some("trimmed")).text(), "trimmed");
        assert_eq!(Cell::Flag(Some(false)).number(), Some(0.0));
        assert_eq!(mach_tag(6.0), "6");
        assert_eq!(mach_tag(6.5), "6p5");
    }

    #[test]
    fn a_design_that_did_not_run_has_empty_cells_and_its_status() {
        let s = Study::from_toml_str(
            "[study]\nsampling = \"grid\"\n[[parameter]]\npath = \"vehicle.wing.span_m\"\nvalues = [-1.0]\n",
            &|_| Err(std::io::Error::other("no file")),
        )
        .unwrap();
        let d = s.evaluate(0, &s.designs[0]);
        assert_eq!(d.status, DesignStatus::InvalidConfig);
        assert!(d.error.as_deref().unwrap().contains("vehicle.wing.span_m"));
        let csv = s.designs_csv(std::slice::from_ref(&d));
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 2);
        assert!(lines[0].starts_with("design,vehicle.wing.span_m,volume_m3,"));
        assert!(
            lines[0].contains(",trim_status_1,alpha_deg_1,de_deg_1,phi_1,short_period_pole_1,")
        );
        assert!(lines[0].ends_with(",status"));
        let cells: Vec<&str> = lines[1].split(',').collect();
        assert_eq!(cells.len(), s.columns().len());
        assert_eq!(cells[0], "0");
        assert_eq!(cells[1], "-1");
        assert!(cells[2..cells.len() - 1].iter().all(|c| c.is_empty()));
        assert_eq!(cells[cells.len() - 1], "invalid_config");
        // The chunk round trip, and chunks that are not the study's.
        let c = Chunk {
            chunk: 0,
            first_design: 0,
            designs: vec![d.clone()],
        };
        let back = s.read_chunk(0, &c.to_json()).unwrap();
        assert_eq!(back, c);
        assert!(s.read_chunk(0, "{").is_err());
        assert!(s.read_chunk(1, &c.to_json()).is_err());
        let mut other = d;
        other.parameters = vec![-2.0];
        let c2 = Chunk {
            designs: vec![other],
            ..c.clone()
        };
        let e = s.read_chunk(0, &c2.to_json()).unwrap_err();
        assert!(e.to_string().contains("differs"), "{e}");
        let all = s.collect(&[back]).unwrap();
        assert_eq!(all.len(), 1);
        let json: serde_json::Value = serde_json::from_str(&s.study_json(&all)).unwrap();
        assert_eq!(json["counts"]["invalid_config"], 1);
        assert_eq!(json["designs"][0]["metrics"], serde_json::Value::Null);
        assert_eq!(json["columns"].as_array().unwrap().len(), s.columns().len());
        let _ = DesignResult::clone(&all[0]);
    }
}
