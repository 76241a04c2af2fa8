//! A model file as a JSBSim aircraft (issue 24): the files of a JSBSim root folder, as text.
//!
//! ```text
//! DIR/planet.xml                          the model's planet: a non-rotating sphere (R, μ, J2 = 0)
//! DIR/aircraft/NAME/NAME.xml              the aircraft (includes ../../planet.xml)
//! DIR/aircraft/NAME/Engines/ahv_throttle.xml, ahv_direct.xml   the throttle holder (no thrust)
//! DIR/aircraft/NAME/trim.xml              with a trim: the initial state (initialize v2.0)
//! DIR/scripts/NAME.xml                    with a trim: a script that flies 10 s from it
//! ```
//!
//! What the aircraft file holds, and how it reproduces the equations of `ahv` ([`crate::eom`]):
//! - **metrics and mass balance** in feet, slugs and pounds written by this module at full
//!   precision (JSBSim's own unit conversions are rounded to 6–8 digits): 1 ft = 0.3048 m,
//!   1 lbf = 0.45359237 kg × 9.80665 m/s², 1 slug = 1 lbf·s²/ft; the empty weight is written as
//!   `mass / slug × 32.174049` lbs, the factor JSBSim divides by. Centre of gravity, aerodynamic
//!   reference point and thrust point all at the origin: `ahv`'s moments are about the centre of
//!   mass. Inertia with `negated_crossproduct_inertia="false"`, so `<ixz>` is `ahv`'s I_xz
//!   (J_xz = −I_xz in the body frame, as [`crate::eom::Inertia`]).
//! - **the atmosphere of the model** as JSBSim functions of `position/h-sl-meters`
//!   (`ahv/atmosphere/*`): US76 from the layer table of `ahv_gas::atmosphere` (the same
//!   formulas and base pressures, so JSBSim's own standard atmosphere, whose constants differ in
//!   the sixth digit, e.g. M = 28.9645 for 28.9644, is not used), or the model file's exponential
//!   atmosphere; Mach and dynamic pressure follow from the airspeed `velocities/vt-fps`.
//! - **the inputs** `ahv/inputs/*` of [`ahv_fit::export::EXPORT_INPUTS`] from JSBSim properties:
//!   `aero/alpha-deg`, `aero/beta-deg`, the elevons δe1 = δe + δa and δe2 = δe − δa from
//!   `fcs/elevator-pos-deg` and `fcs/aileron-pos-deg`, `fcs/rudder-pos-deg`,
//!   `fcs/throttle-pos-norm` (δT), the altitude, and p̂ = p b/2V, q̂ = q c/2V, r̂ = r b/2V from
//!   the body rates relative to the local frame, as `ahv`'s (`ahv/frame/{p,q,r}-local-rad_sec`:
//!   JSBSim's `velocities/{p,q,r}-aero-rad_sec` less the rotation of the local frame, see
//!   below);
//! - **the twelve coefficients** as functions ([`ahv_fit::export::jsbsim`]), the totals of
//!   Eqs. 14–17 (`ahv/coefficients/c_lift` = c_lift_a + c_lift_e, ...), and the forces and
//!   moments q̄ S C_L (LIFT), q̄ S C_D (DRAG), q̄ S C_Y (SIDE), q̄ S b C_l, q̄ S c C_m,
//!   q̄ S b C_n in wind and body axes as Eqs. 35–43; the thrust q̄ S C_T as an external force
//!   along body x through the centre of mass, and the fuel flow as the property
//!   `ahv/fuel-flow-kg_s` (the mass stays constant, as in `ahv`);
//! - **the flight control system** of the contract: `fcs/elevator-cmd-norm` (+
//!   `fcs/pitch-trim-cmd-norm`) × 20° → `fcs/elevator-pos-deg`, `fcs/aileron-cmd-norm` (+ roll
//!   trim) × 20° → `fcs/aileron-pos-deg`, `fcs/rudder-cmd-norm` (+ yaw trim) × 10° →
//!   `fcs/rudder-pos-deg`, `fcs/throttle-cmd-norm` → `fcs/throttle-pos-norm` (δT); no limits,
//!   no actuator dynamics. JSBSim's trim moves the throttle only through an engine, so the
//!   aircraft has one electric engine of zero power on a direct thruster: it holds the throttle
//!   and gives no thrust.
//!
//! **Frames.** `ahv`'s body rates are those of Eqs. 27–29 (relative to the local NED frame, the
//! paper's form without the transport rate); JSBSim's are relative to the planet (here
//! inertial). The initial state is therefore written with `attitude_rate frame="LOCAL"`, from
//! which JSBSim adds the rotation of the local frame: level flight over the sphere has
//! q = −V/R in JSBSim (2.8e-4 rad/s nose-down at 1788 m/s) where `ahv` has q = 0. The rate
//! terms of an `ahv-model/2` model (`q_hat`, ...) see the rates relative to the local frame in
//! both codes, so that the exported aircraft is the model `ahv` flies (the rotation relative to
//! the air would be the inertial one: q̂ differs by c/2R, 2.9e-8 for the paper vehicle). What
//! remains different is Euler's equations: JSBSim's gyroscopic terms use the inertial rates,
//! `ahv`'s (Eqs. 24–26) the local ones, a difference of order p·V/R that vanishes in
//! longitudinal flight.

use crate::eom::{Controls, State, body_from_ned};
use ahv_fit::AnyModel;
use ahv_fit::export::{self, Lowered, number};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// 1 ft \[m\] (exact).
pub const FT_M: f64 = 0.3048;
/// 1 lbf \[N\] (exact: 0.45359237 kg × g0).
pub const LBF_N: f64 = 0.453_592_37 * 9.806_65;
/// 1 slug \[kg\] = 1 lbf·s²/ft.
pub const SLUG_KG: f64 = LBF_N / FT_M;
/// JSBSim's pounds per slug (`FGJSBBase::slugtolb`): the mass is the empty weight over it.
const JSBSIM_SLUGTOLB: f64 = 32.174_049;

/// The initial state of the export: a state and its controls (`ahv trim`'s solution).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JsbsimInit {
    /// The state (SI, radians; `radius_m` from the planet's centre).
    pub state: State,
    /// The controls.
    pub controls: Controls,
}

/// The files of a JSBSim export and what JSBSim needs to use them.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct JsbsimFiles {
    /// Every file: path relative to the root folder, text.
    pub files: Vec<(String, String)>,
    /// The aircraft's name (`FGFDMExec::LoadModel`, `fdm.load_model(NAME)`).
    pub aircraft: String,
    /// The aircraft file, relative to the root folder.
    pub aircraft_file: String,
    /// The initialization file's name in the aircraft folder (`fdm.load_ic("trim", True)`).
    pub init: Option<String>,
    /// The initialization file, relative to the root folder.
    pub init_file: Option<String>,
    /// The planet file, relative to the root folder (the aircraft includes it).
    pub planet: String,
    /// The script that flies from the initial state, relative to the root folder.
    pub script: Option<String>,
    /// The control properties and their values at the initial state (null without one).
    pub properties: BTreeMap<String, Option<f64>>,
}

/// The contract's command properties and their scale to the surface (deg, or 1 for δT).
pub const CONTROL_PROPERTIES: [(&str, &str, f64); 4] = [
    ("fcs/elevator-cmd-norm", "fcs/elevator-pos-deg", 20.0),
    ("fcs/aileron-cmd-norm", "fcs/aileron-pos-deg", 20.0),
    ("fcs/rudder-cmd-norm", "fcs/rudder-pos-deg", 10.0),
    ("fcs/throttle-cmd-norm", "fcs/throttle-pos-norm", 1.0),
];

/// The command values (the [`CONTROL_PROPERTIES`] order) of controls: δe/20°, δa/20°, δr/10°, δT.
pub fn command_values(u: &Controls) -> [f64; 4] {
    let de = 0.5 * (u.de1_rad + u.de2_rad);
    let da = 0.5 * (u.de1_rad - u.de2_rad);
    [
        de.to_degrees() / 20.0,
        da.to_degrees() / 20.0,
        u.dr_rad.to_degrees() / 10.0,
        u.phi,
    ]
}

fn f(v: f64) -> String {
    number(v)
}

/// Text for an XML element or comment: `&`, `<`, `>` escaped, and no `--` (which may not
/// appear in a comment).
fn text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace("--", "- -")
}

/// Writes the JSBSim root folder's files for `model` as the aircraft `name`, with the initial
/// state `init` if given.
///
/// # Errors
/// [`ahv_fit::Error::Invalid`] for a table model, a bad `name` ([`export::check_name`]), a
/// non-finite constant, or a rotating planet (JSBSim could fly it, `ahv` cannot: the two would
/// not solve the same problem).
pub fn generate(
    model: &AnyModel,
    name: &str,
    init: Option<&JsbsimInit>,
) -> ahv_fit::Result<JsbsimFiles> {
    export::check_name(name)?;
    let lowered = export::lower(model)?;
    let env = crate::model::ForceModel::environment(model);
    if env.rotation_rad_s != 0.0 {
        return Err(ahv_fit::Error::invalid(
            "environment.rotation_rad_s",
            env.rotation_rad_s,
            "0 (ahv flies a non-rotating planet only)",
        ));
    }
    let v = model.vehicle();
    let functions = export::jsbsim::functions(&lowered, "ahv", 6)?;
    let aircraft_file = format!("aircraft/{name}/{name}.xml");
    let mut files = vec![
        ("planet.xml".to_string(), planet_xml(name, &env)),
        (
            aircraft_file.clone(),
            aircraft_xml(name, &lowered, v, &env, &functions),
        ),
        (
            format!("aircraft/{name}/Engines/ahv_throttle.xml"),
            ENGINE_XML.to_string(),
        ),
        (
            format!("aircraft/{name}/Engines/ahv_direct.xml"),
            THRUSTER_XML.to_string(),
        ),
    ];
    let mut properties = BTreeMap::new();
    let (mut init_name, mut init_file, mut script) = (None, None, None);
    match init {
        Some(i) => {
            for ((p, _, _), c) in CONTROL_PROPERTIES.iter().zip(command_values(&i.controls)) {
                properties.insert(p.to_string(), Some(c));
            }
            let file = format!("aircraft/{name}/trim.xml");
            files.push((file.clone(), init_xml(i, env.radius_m)));
            let s = format!("scripts/{name}.xml");
            files.push((s.clone(), script_xml(name, &i.controls)));
            init_name = Some("trim".to_string());
            init_file = Some(file);
            script = Some(s);
        }
        None => {
            for (p, _, _) in CONTROL_PROPERTIES {
                properties.insert(p.to_string(), None);
            }
        }
    }
    Ok(JsbsimFiles {
        files,
        aircraft: name.to_string(),
        aircraft_file,
        init: init_name,
        init_file,
        planet: "planet.xml".to_string(),
        script,
        properties,
    })
}

const ENGINE_XML: &str = r#"<?xml version="1.0"?>
<!-- Written by `ahv export jsbsim`: an electric engine of zero power. It gives no thrust (the
     thrust of the model is the external force ahv-thrust); it exists so that JSBSim's trim and
     scripts can move fcs/throttle-cmd-norm, which JSBSim ties to an engine. -->
<electric_engine name="ahv_throttle">
  <power unit="WATTS">0.0</power>
</electric_engine>
"#;

const THRUSTER_XML: &str = r#"<?xml version="1.0"?>
<!-- Written by `ahv export jsbsim`: the direct thruster of the zero-power engine. -->
<direct name="ahv_direct">
</direct>
"#;

fn planet_xml(name: &str, env: &crate::environment::Environment) -> String {
    let r_ft = env.radius_m / FT_M;
    format!(
        r#"<?xml version="1.0"?>
<!-- Written by `ahv export jsbsim` for the aircraft {name}: the planet that ahv flies, a
     non-rotating sphere of radius R = {r} m and gravitational parameter mu = {mu} m^3/s^2
     (gravity mu/r^2, no J2), in feet at full precision. -->
<planet name="{name}_planet">
  <semimajor_axis unit="FT">{r_ft}</semimajor_axis>
  <semiminor_axis unit="FT">{r_ft}</semiminor_axis>
  <rotation_rate unit="RAD/SEC">0.0</rotation_rate>
  <GM unit="FT3/SEC2">{gm}</GM>
  <J2>0.0</J2>
</planet>
"#,
        r = f(env.radius_m),
        mu = f(env.mu_m3_s2),
        r_ft = f(r_ft),
        gm = f(env.mu_m3_s2 / (FT_M * FT_M * FT_M)),
    )
}

/// `<property>` or `<value>` lines, for the function builder below.
fn prop(p: &str) -> String {
    format!("<property>{p}</property>")
}
fn val(v: f64) -> String {
    format!("<value>{}</value>", f(v))
}
fn op(tag: &str, args: &[String]) -> String {
    format!("<{tag}>{}</{tag}>", args.concat())
}
fn function(out: &mut String, pad: &str, name: &str, body: &str) {
    let _ = writeln!(out, "{pad}<function name=\"{name}\">{body}</function>");
}

/// The atmosphere functions `ahv/atmosphere/*` (see the module docs).
fn atmosphere_functions(env: &crate::environment::Environment, pad: &str) -> String {
    use crate::environment::AtmosphereModel;
    use ahv_gas::atmosphere::{G0_M_S2, GAMMA_US76, R_US76_J_KG_K, R0_M, us76_layers};
    let h = prop("position/h-sl-meters");
    let t = prop("ahv/atmosphere/temperature-k");
    let mut s = String::new();
    match env.atmosphere {
        AtmosphereModel::Us76 => {
            let _ = writeln!(
                s,
                "{pad}<!-- US Standard Atmosphere 1976 (ahv_gas::atmosphere): geopotential \
                 H = r0 z/(r0 + z), r0 = {r0} m; per layer T = Tb + Lb (H - Hb), \
                 p = pb (Tb/T)^(g0/(R Lb)) or pb exp(-g0 (H - Hb)/(R Tb)); R = {r} J/(kg K). -->",
                r0 = f(R0_M),
                r = f(R_US76_J_KG_K)
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/geopotential-altitude-m",
                &op(
                    "quotient",
                    &[
                        op("product", &[val(R0_M), h.clone()]),
                        op("sum", &[val(R0_M), h.clone()]),
                    ],
                ),
            );
            let hg = prop("ahv/atmosphere/geopotential-altitude-m");
            let layers = us76_layers();
            let temp = |l: &ahv_gas::atmosphere::Us76Layer| {
                op(
                    "sum",
                    &[
                        val(l.base_temperature_k),
                        op(
                            "product",
                            &[
                                val(l.lapse_rate_k_m),
                                op("difference", &[hg.clone(), val(l.base_geopotential_m)]),
                            ],
                        ),
                    ],
                )
            };
            let press = |l: &ahv_gas::atmosphere::Us76Layer| {
                if l.lapse_rate_k_m == 0.0 {
                    op(
                        "product",
                        &[
                            val(l.base_pressure_pa),
                            op(
                                "exp",
                                &[op(
                                    "quotient",
                                    &[
                                        op(
                                            "product",
                                            &[
                                                val(-G0_M_S2),
                                                op(
                                                    "difference",
                                                    &[hg.clone(), val(l.base_geopotential_m)],
                                                ),
                                            ],
                                        ),
                                        val(R_US76_J_KG_K * l.base_temperature_k),
                                    ],
                                )],
                            ),
                        ],
                    )
                } else {
                    op(
                        "product",
                        &[
                            val(l.base_pressure_pa),
                            op(
                                "pow",
                                &[
                                    op("quotient", &[val(l.base_temperature_k), t.clone()]),
                                    val(G0_M_S2 / (R_US76_J_KG_K * l.lapse_rate_k_m)),
                                ],
                            ),
                        ],
                    )
                }
            };
            // Nested from the lowest layer up: the highest layer whose base is below H.
            let piecewise = |g: &dyn Fn(&ahv_gas::atmosphere::Us76Layer) -> String| {
                let mut e = g(&layers[0]);
                for l in &layers[1..] {
                    e = op(
                        "ifthen",
                        &[op("ge", &[hg.clone(), val(l.base_geopotential_m)]), g(l), e],
                    );
                }
                e
            };
            function(
                &mut s,
                pad,
                "ahv/atmosphere/temperature-k",
                &piecewise(&temp),
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/pressure-pa",
                &piecewise(&press),
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/density-kg_m3",
                &op(
                    "quotient",
                    &[
                        prop("ahv/atmosphere/pressure-pa"),
                        op("product", &[val(R_US76_J_KG_K), t.clone()]),
                    ],
                ),
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/speed-of-sound-m_s",
                &op(
                    "sqrt",
                    &[op("product", &[val(GAMMA_US76 * R_US76_J_KG_K), t.clone()])],
                ),
            );
        }
        AtmosphereModel::Exponential {
            rho0_kg_m3,
            scale_height_m,
            speed_of_sound_m_s,
            reference_altitude_m,
        } => {
            let _ = writeln!(
                s,
                "{pad}<!-- The model's exponential atmosphere: rho = rho0 exp(-(h - h_ref)/H), \
                 constant speed of sound. -->"
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/density-kg_m3",
                &op(
                    "product",
                    &[
                        val(rho0_kg_m3),
                        op(
                            "exp",
                            &[op(
                                "quotient",
                                &[
                                    op("difference", &[val(reference_altitude_m), h.clone()]),
                                    val(scale_height_m),
                                ],
                            )],
                        ),
                    ],
                ),
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/speed-of-sound-m_s",
                &val(speed_of_sound_m_s),
            );
            function(
                &mut s,
                pad,
                "ahv/atmosphere/temperature-k",
                &val(speed_of_sound_m_s * speed_of_sound_m_s / (GAMMA_US76 * R_US76_J_KG_K)),
            );
        }
    }
    s
}

/// The input functions `ahv/inputs/*` (see the module docs).
fn input_functions(v: &ahv_fit::VehicleData, pad: &str) -> String {
    let mut s = String::new();
    let speed = prop("ahv/inputs/speed_m_s");
    function(
        &mut s,
        pad,
        "ahv/inputs/speed_m_s",
        &op("product", &[prop("velocities/vt-fps"), val(FT_M)]),
    );
    function(
        &mut s,
        pad,
        "ahv/inputs/mach",
        &op(
            "quotient",
            &[speed.clone(), prop("ahv/atmosphere/speed-of-sound-m_s")],
        ),
    );
    function(
        &mut s,
        pad,
        "ahv/inputs/dynamic_pressure_pa",
        &op(
            "product",
            &[
                val(0.5),
                prop("ahv/atmosphere/density-kg_m3"),
                speed.clone(),
                speed.clone(),
            ],
        ),
    );
    function(&mut s, pad, "ahv/inputs/alpha_deg", &prop("aero/alpha-deg"));
    function(&mut s, pad, "ahv/inputs/beta_deg", &prop("aero/beta-deg"));
    let (de, da) = (prop("fcs/elevator-pos-deg"), prop("fcs/aileron-pos-deg"));
    function(
        &mut s,
        pad,
        "ahv/inputs/de1_deg",
        &op("sum", &[de.clone(), da.clone()]),
    );
    function(
        &mut s,
        pad,
        "ahv/inputs/de2_deg",
        &op("difference", &[de, da]),
    );
    function(
        &mut s,
        pad,
        "ahv/inputs/dr_deg",
        &prop("fcs/rudder-pos-deg"),
    );
    function(
        &mut s,
        pad,
        "ahv/inputs/altitude_km",
        &op("quotient", &[prop("position/h-sl-meters"), val(1000.0)]),
    );
    function(
        &mut s,
        pad,
        "ahv/inputs/phi",
        &prop("fcs/throttle-pos-norm"),
    );
    // The rotation of the local (NED) frame over the sphere, in NED axes [rad/s]
    // (Stevens & Lewis 1.5-14a, as JSBSim's initialization uses it), and the body rates
    // relative to it: ω_b/l = ω_b/e − C_bn ω_l/e, with C_bn = R1(φ) R2(θ) R3(ψ).
    let (vn, ve) = (
        prop("velocities/v-north-fps"),
        prop("velocities/v-east-fps"),
    );
    let r = prop("position/radius-to-vehicle-ft");
    function(
        &mut s,
        pad,
        "ahv/frame/omega-north-rad_sec",
        &op("quotient", &[ve.clone(), r.clone()]),
    );
    function(
        &mut s,
        pad,
        "ahv/frame/omega-east-rad_sec",
        &op("quotient", &[op("product", &[val(-1.0), vn]), r.clone()]),
    );
    function(
        &mut s,
        pad,
        "ahv/frame/omega-down-rad_sec",
        &op(
            "quotient",
            &[
                op(
                    "product",
                    &[val(-1.0), ve, op("tan", &[prop("position/lat-gc-rad")])],
                ),
                r,
            ],
        ),
    );
    let trig = |f: &str, a: &str| op(f, &[prop(&format!("attitude/{a}-rad"))]);
    let (sp, cp) = (trig("sin", "phi"), trig("cos", "phi"));
    let (st, ct) = (trig("sin", "theta"), trig("cos", "theta"));
    let (ss, cs) = (trig("sin", "psi"), trig("cos", "psi"));
    let m = |a: &[&String]| {
        op(
            "product",
            &a.iter().map(|x| (*x).clone()).collect::<Vec<_>>(),
        )
    };
    let rows = [
        [
            m(&[&ct, &cs]),
            m(&[&ct, &ss]),
            op("product", &[val(-1.0), st.clone()]),
        ],
        [
            op("difference", &[m(&[&sp, &st, &cs]), m(&[&cp, &ss])]),
            op("sum", &[m(&[&sp, &st, &ss]), m(&[&cp, &cs])]),
            m(&[&sp, &ct]),
        ],
        [
            op("sum", &[m(&[&cp, &st, &cs]), m(&[&sp, &ss])]),
            op("difference", &[m(&[&cp, &st, &ss]), m(&[&sp, &cs])]),
            m(&[&cp, &ct]),
        ],
    ];
    let omega = [
        prop("ahv/frame/omega-north-rad_sec"),
        prop("ahv/frame/omega-east-rad_sec"),
        prop("ahv/frame/omega-down-rad_sec"),
    ];
    for ((axis, row), (hat, len)) in
        ["p", "q", "r"]
            .iter()
            .zip(rows)
            .zip([("p_hat", v.b_m), ("q_hat", v.c_m), ("r_hat", v.b_m)])
    {
        let transport = op(
            "sum",
            &row.iter()
                .zip(&omega)
                .map(|(c, w)| op("product", &[c.clone(), w.clone()]))
                .collect::<Vec<_>>(),
        );
        function(
            &mut s,
            pad,
            &format!("ahv/frame/{axis}-local-rad_sec"),
            &op(
                "difference",
                &[prop(&format!("velocities/{axis}-aero-rad_sec")), transport],
            ),
        );
        function(
            &mut s,
            pad,
            &format!("ahv/inputs/{hat}"),
            &op(
                "quotient",
                &[
                    op(
                        "product",
                        &[
                            prop(&format!("ahv/frame/{axis}-local-rad_sec")),
                            val(0.5 * len),
                        ],
                    ),
                    speed.clone(),
                ],
            ),
        );
    }
    s
}

fn aircraft_xml(
    name: &str,
    l: &Lowered,
    v: &ahv_fit::VehicleData,
    env: &crate::environment::Environment,
    coefficient_functions: &str,
) -> String {
    let p6 = "      ";
    let mut fns = String::new();
    fns.push_str(&atmosphere_functions(env, p6));
    fns.push_str(&input_functions(v, p6));
    fns.push_str(coefficient_functions);
    for (total, a, b) in [
        ("c_lift", "c_lift_a", "c_lift_e"),
        ("c_drag", "c_drag_a", "c_drag_e"),
        ("c_pitch", "c_pitch_a", "c_pitch_e"),
        ("c_thrust", "c_thrust_c", "c_thrust_n"),
    ] {
        function(
            &mut fns,
            p6,
            &format!("ahv/coefficients/{total}"),
            &op(
                "sum",
                &[
                    prop(&format!("ahv/coefficients/{a}")),
                    prop(&format!("ahv/coefficients/{b}")),
                ],
            ),
        );
    }
    function(
        &mut fns,
        p6,
        "ahv/fuel-flow-kg_s",
        &prop("ahv/coefficients/fuel_flow"),
    );
    let q = prop("ahv/inputs/dynamic_pressure_pa");
    let force = |c: &str, k: f64| {
        op(
            "product",
            &[q.clone(), val(k), prop(&format!("ahv/coefficients/{c}"))],
        )
    };
    let s_lbf = v.s_m2 / LBF_N;
    let axis = |axis: &str, fname: &str, c: &str, k: f64| {
        format!(
            "    <axis name=\"{axis}\">\n      <function name=\"aero/ahv/{fname}\">{}</function>\n    </axis>\n",
            force(c, k)
        )
    };
    let mut axes = String::new();
    axes.push_str(&axis("DRAG", "drag-lbs", "c_drag", s_lbf));
    axes.push_str(&axis("SIDE", "side-lbs", "c_side", s_lbf));
    axes.push_str(&axis("LIFT", "lift-lbs", "c_lift", s_lbf));
    let m_lbf_ft = v.s_m2 / (LBF_N * FT_M);
    axes.push_str(&axis("ROLL", "roll-lbsft", "c_roll", m_lbf_ft * v.b_m));
    axes.push_str(&axis("PITCH", "pitch-lbsft", "c_pitch", m_lbf_ft * v.c_m));
    axes.push_str(&axis("YAW", "yaw-lbsft", "c_yaw", m_lbf_ft * v.b_m));
    let ft2 = FT_M * FT_M;
    let inertia = |i: f64| f(i / (SLUG_KG * ft2));
    let origin = "<x>0.0</x> <y>0.0</y> <z>0.0</z>";
    let mut fcs = String::new();
    for (channel, cmd, trim, pos, gain) in [
        (
            "pitch",
            "fcs/elevator-cmd-norm",
            Some("fcs/pitch-trim-cmd-norm"),
            "fcs/elevator-pos-deg",
            20.0,
        ),
        (
            "roll",
            "fcs/aileron-cmd-norm",
            Some("fcs/roll-trim-cmd-norm"),
            "fcs/aileron-pos-deg",
            20.0,
        ),
        (
            "yaw",
            "fcs/rudder-cmd-norm",
            Some("fcs/yaw-trim-cmd-norm"),
            "fcs/rudder-pos-deg",
            10.0,
        ),
        (
            "throttle",
            "fcs/throttle-cmd-norm",
            None,
            "fcs/throttle-pos-norm",
            1.0,
        ),
    ] {
        let _ = writeln!(fcs, "    <channel name=\"{channel}\">");
        let input = match trim {
            Some(t) => {
                let _ = writeln!(
                    fcs,
                    "      <summer name=\"fcs/ahv/{channel}-cmd-sum-norm\">\n        \
                     <input>{cmd}</input>\n        <input>{t}</input>\n      </summer>"
                );
                format!("fcs/ahv/{channel}-cmd-sum-norm")
            }
            None => cmd.to_string(),
        };
        let _ = writeln!(
            fcs,
            "      <pure_gain name=\"fcs/ahv/{channel}-pos\">\n        <input>{input}</input>\n        \
             <gain>{}</gain>\n        <output>{pos}</output>\n      </pure_gain>\n    </channel>",
            f(gain)
        );
    }
    format!(
        r#"<?xml version="1.0"?>
<!-- Written by `ahv export jsbsim` from the model "{src}" ({fmt}).
     The coefficients of the model (Li, Lin & Xu 2011, Eqs. 2-17) as JSBSim functions, in the
     model's atmosphere and on the model's planet (../../planet.xml); SI inside the functions,
     feet, slugs and pounds where JSBSim reads them. Contract properties: fcs/elevator-cmd-norm
     x 20 deg -> fcs/elevator-pos-deg (de = (de1 + de2)/2), fcs/aileron-cmd-norm x 20 deg ->
     fcs/aileron-pos-deg (da = (de1 - de2)/2), fcs/rudder-cmd-norm x 10 deg ->
     fcs/rudder-pos-deg, fcs/throttle-cmd-norm -> fcs/throttle-pos-norm (dT). -->
<fdm_config name="{name}" version="2.0" release="BETA">
  <fileheader>
    <author>ahv export jsbsim</author>
    <description>{src} ({fmt}): the control-oriented model of an air-breathing hypersonic vehicle</description>
  </fileheader>

  <planet file="../../planet.xml"/>

  <metrics>
    <wingarea unit="FT2">{s}</wingarea>
    <wingspan unit="FT">{b}</wingspan>
    <chord unit="FT">{c}</chord>
    <location name="AERORP" unit="IN">{origin}</location>
    <location name="EYEPOINT" unit="IN">{origin}</location>
    <location name="VRP" unit="IN">{origin}</location>
  </metrics>

  <mass_balance negated_crossproduct_inertia="false">
    <!-- mass {mass} kg; ix {ix}, iy {iy}, iz {iz}, ixz {ixz} kg m^2 -->
    <ixx unit="SLUG*FT2">{jx}</ixx>
    <iyy unit="SLUG*FT2">{jy}</iyy>
    <izz unit="SLUG*FT2">{jz}</izz>
    <ixz unit="SLUG*FT2">{jxz}</ixz>
    <emptywt unit="LBS">{w}</emptywt>
    <location name="CG" unit="IN">{origin}</location>
  </mass_balance>

  <!-- JSBSim requires the element; the model has no ground contact. -->
  <ground_reactions>
  </ground_reactions>

  <propulsion>
    <engine file="ahv_throttle">
      <thruster file="ahv_direct">
        <location unit="IN">{origin}</location>
        <orient unit="DEG"><roll>0.0</roll> <pitch>0.0</pitch> <yaw>0.0</yaw></orient>
      </thruster>
    </engine>
  </propulsion>

  <flight_control name="ahv">
{fcs}  </flight_control>

  <aerodynamics>
{fns}{axes}  </aerodynamics>

  <external_reactions>
    <!-- Thrust q S C_T along body x through the centre of mass (Eqs. 8-9, 17). -->
    <force name="ahv-thrust" frame="BODY" unit="LBS">
      <function>{thrust}</function>
      <location unit="IN">{origin}</location>
      <direction>{dir}</direction>
    </force>
  </external_reactions>
</fdm_config>
"#,
        src = text(&l.source),
        fmt = l.format,
        s = f(v.s_m2 / ft2),
        b = f(v.b_m / FT_M),
        c = f(v.c_m / FT_M),
        mass = f(v.mass_kg),
        ix = f(v.ix_kg_m2),
        iy = f(v.iy_kg_m2),
        iz = f(v.iz_kg_m2),
        ixz = f(v.ixz_kg_m2),
        jx = inertia(v.ix_kg_m2),
        jy = inertia(v.iy_kg_m2),
        jz = inertia(v.iz_kg_m2),
        jxz = inertia(v.ixz_kg_m2),
        w = f(v.mass_kg / SLUG_KG * JSBSIM_SLUGTOLB),
        thrust = force("c_thrust", s_lbf),
        dir = "<x>1.0</x> <y>0.0</y> <z>0.0</z>",
    )
}

fn init_xml(i: &JsbsimInit, planet_radius_m: f64) -> String {
    let x = &i.state;
    let (smu, cmu) = x.mu_rad.sin_cos();
    let (schi, cchi) = x.chi_rad.sin_cos();
    let v = x.v_m_s / FT_M;
    // Body rates relative to the local frame, in local (NED) axes.
    let c_bn = body_from_ned(x.phi_rad, x.theta_rad, x.psi_rad);
    let w_n = c_bn.transpose() * nalgebra::Vector3::new(x.p_rad_s, x.q_rad_s, x.r_rad_s);
    let c = command_values(&i.controls);
    format!(
        r#"<?xml version="1.0"?>
<!-- Written by `ahv export jsbsim`: the initial state at ahv's trim (altitude {h} m, speed
     {vm} m/s), to full precision. Body rates are given relative to the local frame, as ahv's
     (JSBSim adds the rotation of the local frame over the sphere: q = -V/R in level flight).
     The controls are not part of a JSBSim initialization file; set them with
       fcs/elevator-cmd-norm = {c0}
       fcs/aileron-cmd-norm = {c1}
       fcs/rudder-cmd-norm = {c2}
       fcs/throttle-cmd-norm = {c3}
     (the script ../../scripts/ does). -->
<initialize name="trim" version="2.0">
  <position frame="ECEF">
    <latitude unit="RAD">{lat}</latitude>
    <longitude unit="RAD">{lon}</longitude>
    <radius unit="FT">{r}</radius>
  </position>
  <orientation unit="RAD" frame="LOCAL">
    <roll>{phi}</roll>
    <pitch>{theta}</pitch>
    <yaw>{psi}</yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x>{vn}</x>
    <y>{ve}</y>
    <z>{vd}</z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="LOCAL">
    <x>{wx}</x>
    <y>{wy}</y>
    <z>{wz}</z>
  </attitude_rate>
</initialize>
"#,
        h = f(x.radius_m - planet_radius_m),
        vm = f(x.v_m_s),
        c0 = f(c[0]),
        c1 = f(c[1]),
        c2 = f(c[2]),
        c3 = f(c[3]),
        lat = f(x.latitude_rad),
        lon = f(x.longitude_rad),
        r = f(x.radius_m / FT_M),
        phi = f(x.phi_rad),
        theta = f(x.theta_rad),
        psi = f(x.psi_rad),
        vn = f(v * cmu * cchi),
        ve = f(v * cmu * schi),
        vd = f(-v * smu),
        wx = f(w_n[0]),
        wy = f(w_n[1]),
        wz = f(w_n[2]),
    )
}

fn script_xml(name: &str, u: &Controls) -> String {
    let mut sets = String::new();
    for ((p, _, _), c) in CONTROL_PROPERTIES.iter().zip(command_values(u)) {
        let _ = writeln!(sets, "    <property value=\"{}\">{p}</property>", f(c));
    }
    format!(
        r#"<?xml version="1.0"?>
<!-- Written by `ahv export jsbsim`: {name} from ahv's trim, the trim controls held, 10 s.
     Run from the root folder with the JSBSim program: JSBSim, option root = ., option
     script = scripts/{name}.xml (two dashes may not appear in an XML comment). The controls are
     set when the script loads, before the initial condition is run, so that the first step
     already flies them. -->
<runscript name="{name} from ahv trim">
  <use aircraft="{name}" initialize="trim"/>
  <run start="0.0" end="10.0" dt="0.001">
{sets}  </run>
</runscript>
"#
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use ahv_fit::{Model, Readings};

    #[test]
    fn the_paper_model_writes_every_file_with_exact_units() {
        let m = AnyModel::Terms(Model::paper(&Readings::default()));
        let out = generate(&m, "paper", None).unwrap();
        let names: Vec<&str> = out.files.iter().map(|f| f.0.as_str()).collect();
        assert_eq!(
            names,
            [
                "planet.xml",
                "aircraft/paper/paper.xml",
                "aircraft/paper/Engines/ahv_throttle.xml",
                "aircraft/paper/Engines/ahv_direct.xml"
            ]
        );
        let a = &out.files[1].1;
        // S = 0.2986 m² in ft², the mass as JSBSim reads it back.
        assert!(a.contains(&format!(
            "<wingarea unit=\"FT2\">{}</wingarea>",
            f(0.2986 / (FT_M * FT_M))
        )));
        let w: f64 = a
            .split("<emptywt unit=\"LBS\">")
            .nth(1)
            .and_then(|s| s.split('<').next())
            .and_then(|s| s.parse().ok())
            .unwrap();
        assert!((w / JSBSIM_SLUGTOLB * SLUG_KG / 671.33 - 1.0).abs() < 1e-15);
        // 1 slug = 14.59390294 kg (NIST).
        assert!((SLUG_KG - 14.593_902_94).abs() < 1e-8);
        assert!(out.properties.values().all(Option::is_none));
        assert!(generate(&m, "bad name", None).is_err());
    }
}
