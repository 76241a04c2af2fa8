//! `ahv export jsbsim | c` (issue 24): a model file as a JSBSim aircraft or as C99 code.

use crate::util::{input_error, print_json, print_text};
use ahv::export::{DEFAULT_NAME, Error, export_c, export_jsbsim};
use ahv::fit::AnyModel;
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// `ahv export` subcommands.
#[derive(Subcommand)]
pub(crate) enum ExportCommand {
    /// Write a JSBSim root folder: the aircraft, its planet and, with a trim point, the
    /// initial state at `ahv trim`'s solution.
    #[command(long_about = JSBSIM_LONG, after_help = JSBSIM_AFTER)]
    Jsbsim(JsbsimArgs),
    /// Write NAME.h and NAME.c: the twelve coefficients as a C99 function (only <math.h>).
    #[command(long_about = C_LONG, after_help = C_AFTER)]
    C(CArgs),
}

const JSBSIM_LONG: &str = "Write a JSBSim root folder for an ahv-model/1 or ahv-model/2 file \
(a table model is refused: it is data on a grid, not expressions): DIR/aircraft/NAME/NAME.xml \
(metrics, mass balance with Ixz, the twelve coefficients as JSBSim functions summed as Eqs. \
14-17 into lift, drag, side force and the three moments, the thrust q S C_T as an external force \
along body x, the fuel flow as the property ahv/fuel-flow-kg_s), the model's atmosphere as JSBSim \
functions (US76 with ahv's constants, or the file's exponential one), DIR/planet.xml (the \
non-rotating sphere of radius R and gravitational parameter mu that ahv flies, no J2; the \
aircraft includes it) and a throttle-holding engine of zero power.\n\nThe flight control system \
is the contract that scripts rely on: fcs/elevator-cmd-norm (+ fcs/pitch-trim-cmd-norm) x 20 deg \
-> fcs/elevator-pos-deg (both elevons, (de1 + de2)/2), fcs/aileron-cmd-norm x 20 deg -> \
fcs/aileron-pos-deg ((de1 - de2)/2), fcs/rudder-cmd-norm x 10 deg -> fcs/rudder-pos-deg, \
fcs/throttle-cmd-norm -> fcs/throttle-pos-norm (dT, 0-1).\n\nWith --speed-m-s and --altitude-km \
also DIR/aircraft/NAME/trim.xml, the initial state at `ahv trim`'s solution there (attitude, \
speed, altitude to full precision; body rates zero relative to the local frame, so JSBSim flies \
q = -V/R nose-down over the sphere), and DIR/scripts/NAME.xml, which sets the trim controls and \
flies 10 s. See docs/export.md for what is and is not carried over.";

const JSBSIM_AFTER: &str = "Examples:
  ahv model paper --out paper.json
  ahv export jsbsim --model paper.json --out jsb --speed-m-s 1788.2 --altitude-km 24.4 --json
  JSBSim --root=jsb --script=scripts/ahv_model.xml

--json prints root_dir, aircraft (the name JSBSim loads), aircraft_file, init (the name of the \
initialization file in the aircraft folder), init_file, planet, script, properties (the command \
properties and their values at the initial state), trim (the report of `ahv trim --json`) and \
files; paths relative to root_dir.";

const C_LONG: &str = "Write OUT/NAME.h and OUT/NAME.c for an ahv-model/1 or ahv-model/2 file \
(a table model is refused): C99 with no dependency beyond <math.h>, for Simulink S-functions and \
embedded targets.\n\n  typedef struct { double mach, alpha_deg, beta_deg, de1_deg, de2_deg, \
dr_deg, altitude_km, phi, p_hat, q_hat, r_hat, speed_m_s, dynamic_pressure_pa; } NAME_inputs;\n  \
typedef struct { double c_lift_a, c_drag_a, c_side, c_roll, c_pitch_a, c_yaw, c_thrust_c, \
c_thrust_n, c_lift_e, c_drag_e, c_pitch_e, fuel_flow; } NAME_coefficients;\n  int \
NAME_eval(const NAME_inputs *in, NAME_coefficients *out); /* 0, or 1 outside the validity box \
*/\n\nAngles in degrees whatever the model file uses inside, fuel flow in kg/s. An ahv-model/2 \
model's c_lift, c_drag, c_pitch, c_thrust go to c_lift_a, c_drag_a, c_pitch_a, c_thrust_c (the \
engine parts are zero). The arithmetic is the model's in its order: compiled without \
-ffast-math the values equal ahv's to the last bits (glibc).";

const C_AFTER: &str = "Examples:
  ahv export c --model model.json --out c --name hsv
  gcc -std=c99 -O2 -c c/hsv.c

--json prints header, source and name.";

/// Arguments of `ahv export jsbsim`.
#[derive(Args)]
pub(crate) struct JsbsimArgs {
    /// Model file (ahv-model/1 or ahv-model/2).
    #[arg(long, value_name = "FILE")]
    model: PathBuf,
    /// The JSBSim root folder to write (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Aircraft name (a C identifier).
    #[arg(long, default_value = DEFAULT_NAME)]
    name: String,
    /// Trim speed [m/s] of the initial state (with --altitude-km).
    #[arg(
        long = "speed-m-s",
        requires = "altitude_km",
        allow_hyphen_values = true
    )]
    speed_m_s: Option<f64>,
    /// Trim altitude [km] of the initial state (with --speed-m-s).
    #[arg(
        long = "altitude-km",
        requires = "speed_m_s",
        allow_hyphen_values = true
    )]
    altitude_km: Option<f64>,
    /// Print the report as JSON (see below).
    #[arg(long)]
    json: bool,
}

/// Arguments of `ahv export c`.
#[derive(Args)]
pub(crate) struct CArgs {
    /// Model file (ahv-model/1 or ahv-model/2).
    #[arg(long, value_name = "FILE")]
    model: PathBuf,
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Symbol prefix and file name (a C identifier).
    #[arg(long, default_value = DEFAULT_NAME)]
    name: String,
    /// Print the report as JSON (`header`, `source`, `name`).
    #[arg(long)]
    json: bool,
}

fn export_error(e: Error) -> anyhow::Error {
    if e.is_input() {
        input_error(e.to_string())
    } else {
        anyhow::Error::new(e)
    }
}

fn load(path: &PathBuf) -> Result<AnyModel> {
    AnyModel::load(path).map_err(|e| input_error(format!("--model {}: {e}", path.display())))
}

pub(crate) fn run(c: ExportCommand) -> Result<()> {
    match c {
        ExportCommand::Jsbsim(a) => {
            let model = load(&a.model)?;
            let at = a.speed_m_s.zip(a.altitude_km);
            let r = export_jsbsim(&model, &a.out, &a.name, at).map_err(export_error)?;
            if a.json {
                print_json(&serde_json::to_value(&r).context("serializing the report")?)
            } else {
                let mut s = format!(
                    "JSBSim root {}: aircraft {} ({}), planet {}",
                    r.root_dir, r.aircraft, r.aircraft_file, r.planet
                );
                if let (Some(i), Some(t)) = (&r.init_file, &r.trim) {
                    s.push_str(&format!(
                        "\ninitial state {i} at ahv trim ({}): alpha {} deg, de {} deg, phi {}",
                        t.status.as_str(),
                        crate::util::fmt_opt(t.alpha_deg),
                        crate::util::fmt_opt(t.de_deg),
                        crate::util::fmt_opt(t.phi)
                    ));
                    for (k, v) in &r.properties {
                        s.push_str(&format!("\n  {k} = {}", crate::util::fmt_opt(*v)));
                    }
                }
                print_text(&s)
            }
        }
        ExportCommand::C(a) => {
            let model = load(&a.model)?;
            let r = export_c(&model, &a.out, &a.name).map_err(export_error)?;
            if a.json {
                print_json(&serde_json::to_value(&r).context("serializing the report")?)
            } else {
                print_text(&format!("wrote {} and {}", r.header, r.source))
            }
        }
    }
}
