//! Models that leave `ahv` (issue 24): a model file as a JSBSim aircraft or as C99, written to
//! a folder. The generators are the libraries' ([`ahv_fit::export::c`],
//! [`ahv_dynamics::jsbsim`]); this module trims when asked, writes the files atomically
//! ([`crate::io::atomic_write`]) and returns the report that `ahv export ... --json` prints and
//! `ahv.export_jsbsim` / `ahv.export_c` return. See `docs/export.md`.

use ahv_dynamics::eom::{Vehicle6Dof, VehicleOptions};
use ahv_dynamics::jsbsim::{JsbsimInit, generate};
use ahv_dynamics::trim::{TrimOptions, TrimReport, trim};
use ahv_fit::AnyModel;
use std::collections::BTreeMap;
use std::path::Path;

/// Why an export failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The model cannot be exported (a table model, a bad name, ...).
    #[error(transparent)]
    Model(#[from] ahv_fit::Error),
    /// The trim for the initial state could not start or found no equilibrium.
    #[error(transparent)]
    Dynamics(#[from] ahv_dynamics::Error),
    /// Writing a file failed.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

impl Error {
    /// Whether the input was bad (exit code 2 at the command line).
    pub fn is_input(&self) -> bool {
        use ahv_dynamics::Error as D;
        match self {
            Error::Model(e) => matches!(e, ahv_fit::Error::Invalid { .. }),
            Error::Dynamics(e) => matches!(
                e,
                D::Invalid { .. } | D::Atmosphere(_) | D::NonPhysicalInertia { .. }
            ),
            Error::Io(_) => false,
        }
    }
}

/// The default name of an exported model (C symbol prefix, JSBSim aircraft).
pub const DEFAULT_NAME: &str = "ahv_model";

/// The report of a JSBSim export (`ahv export jsbsim --json`): paths relative to `root_dir`
/// except `root_dir` itself; `aircraft` and `init` as `FGFDMExec::LoadModel` and
/// `FGFDMExec::LoadIC(.., true)` take them.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct JsbsimReport {
    /// The root folder (as given).
    pub root_dir: String,
    /// The aircraft's name.
    pub aircraft: String,
    /// The aircraft file.
    pub aircraft_file: String,
    /// The initialization file's name in the aircraft folder (`trim`), with a trim.
    pub init: Option<String>,
    /// The initialization file.
    pub init_file: Option<String>,
    /// The planet file (included by the aircraft).
    pub planet: String,
    /// The script that flies 10 s from the initial state, with a trim.
    pub script: Option<String>,
    /// The contract's command properties and their values at the initial state.
    pub properties: BTreeMap<String, Option<f64>>,
    /// `ahv trim`'s report at the initial state (with `--speed-m-s`/`--altitude-km`).
    pub trim: Option<TrimReport>,
    /// Every file written.
    pub files: Vec<String>,
}

/// Writes the JSBSim root folder of `model` into `out` as the aircraft `name`; with
/// `trim_at = Some((speed_m_s, altitude_km))` also the initialization file at `ahv trim`'s
/// solution there (the default trim: all axes, the paper's limits).
///
/// # Errors
/// [`Error::Model`] for a table model or a bad name; [`Error::Dynamics`] for a bad trim point or
/// no equilibrium there ([`ahv_dynamics::Error::NoTrim`]); [`Error::Io`].
pub fn export_jsbsim(
    model: &AnyModel,
    out: &Path,
    name: &str,
    trim_at: Option<(f64, f64)>,
) -> Result<JsbsimReport, Error> {
    // Checked before the trim, so that a table model is refused for what it is.
    ahv_fit::export::check_name(name)?;
    ahv_fit::export::lower(model)?;
    let mut report = None;
    let init = match trim_at {
        None => None,
        Some((v, h_km)) => {
            let veh = Vehicle6Dof::from_model(model, &VehicleOptions::default())?;
            let t = trim(&veh, model, v, h_km * 1000.0, &TrimOptions::default())?;
            let (Some(state), Some(controls)) = (t.state, t.controls) else {
                return Err(ahv_dynamics::Error::NoTrim {
                    speed_m_s: v,
                    altitude_km: h_km,
                    status: t.status.as_str().to_string(),
                }
                .into());
            };
            report = Some(t.report());
            Some(JsbsimInit { state, controls })
        }
    };
    let g = generate(model, name, init.as_ref())?;
    for (rel, text) in &g.files {
        crate::io::atomic_write(&out.join(rel), text.as_bytes())?;
    }
    Ok(JsbsimReport {
        root_dir: out.display().to_string(),
        aircraft: g.aircraft,
        aircraft_file: g.aircraft_file,
        init: g.init,
        init_file: g.init_file,
        planet: g.planet,
        script: g.script,
        properties: g.properties,
        trim: report,
        files: g.files.into_iter().map(|f| f.0).collect(),
    })
}

/// The report of a C export (`ahv export c --json`).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CReport {
    /// The header, `OUT/NAME.h`.
    pub header: String,
    /// The source, `OUT/NAME.c`.
    pub source: String,
    /// The symbol prefix: `NAME_inputs`, `NAME_coefficients`, `NAME_eval`.
    pub name: String,
}

/// Writes `NAME.h` and `NAME.c` of `model` into `out`.
///
/// # Errors
/// [`Error::Model`] for a table model or a bad name; [`Error::Io`].
pub fn export_c(model: &AnyModel, out: &Path, name: &str) -> Result<CReport, Error> {
    let l = ahv_fit::export::lower(model)?;
    let files = ahv_fit::export::c::generate(&l, name)?;
    let header = out.join(format!("{name}.h"));
    let source = out.join(format!("{name}.c"));
    crate::io::atomic_write(&header, files.header.as_bytes())?;
    crate::io::atomic_write(&source, files.source.as_bytes())?;
    Ok(CReport {
        header: header.display().to_string(),
        source: source.display().to_string(),
        name: name.to_string(),
    })
}
