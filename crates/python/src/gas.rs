//! Python wrappers of `ahv-gas` (perfect-gas relations) and the per-panel pressure methods of
//! `ahv_aero::methods`. Degrees at this interface (`_deg`), results as dicts with the Rust
//! field names; statuses are strings (`"attached"`, `"detached"`, `"ok"`, `"choked"`), never
//! exceptions. Bad input raises `ahv.InputError`.

use crate::errors::{gas_error, method_error};
use ahv::aero::methods::{self, MachConstants, Method};
use ahv::gas::oblique_shock::ShockStatus;
use ahv::gas::rayleigh::RayleighStatus;
use ahv::gas::{self as g, check_gamma, check_mach};
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn shock_status(s: ShockStatus) -> &'static str {
    match s {
        ShockStatus::Attached => "attached",
        ShockStatus::Detached => "detached",
    }
}

/// Oblique shock of a perfect gas, weak root.
///
/// The status is a string, never an exception: beyond the maximum deflection the shock
/// detaches and the numbers hold the state at θ_max (the caller chooses a fallback, e.g.
/// modified Newtonian). θ = 0 is the Mach wave (β = μ, all ratios 1, ``cp`` = 0).
///
/// Parameters
/// ----------
/// mach : float
///     Upstream Mach number M1 [1], >= 1.
/// theta_deg : float
///     Flow deflection θ [deg], 0 <= θ < 90 (a negative deflection is an expansion: use
///     ``prandtl_meyer_expand``).
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``status`` (``"attached"`` or ``"detached"``), ``beta_deg`` (shock angle to the
///     upstream flow [deg]), ``theta_deg`` (deflection of the state returned: θ, or θ_max
///     when detached [deg]), ``m2`` (downstream Mach number [1]), ``p2_p1``, ``rho2_rho1``,
///     ``t2_t1``, ``p02_p01`` (static pressure, density, temperature and total-pressure
///     ratios [1]) and ``cp`` (pressure coefficient behind the shock [1]).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range
///     (M1 < 1, θ < 0 or θ >= 90 deg, non-finite input, γ <= 1).
///
/// Examples
/// --------
///     >>> round(ahv.oblique_shock(2.0, 10.0)["beta_deg"], 2)
///     39.31
#[pyfunction]
#[pyo3(signature = (mach, theta_deg, gamma = 1.4))]
fn oblique_shock<'py>(
    py: Python<'py>,
    mach: f64,
    theta_deg: f64,
    gamma: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let s =
        g::oblique_shock::oblique_shock(mach, theta_deg.to_radians(), gamma).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("status", shock_status(s.status))?;
    d.set_item("beta_deg", s.beta_rad.to_degrees())?;
    d.set_item("theta_deg", s.theta_rad.to_degrees())?;
    d.set_item("m2", s.m2)?;
    d.set_item("p2_p1", s.p2_p1)?;
    d.set_item("rho2_rho1", s.rho2_rho1)?;
    d.set_item("t2_t1", s.t2_t1)?;
    d.set_item("p02_p01", s.p02_p01)?;
    d.set_item("cp", s.cp)?;
    Ok(d)
}

/// Maximum deflection for an attached oblique shock (NACA 1135 Eq. 168).
///
/// Parameters
/// ----------
/// mach : float
///     Upstream Mach number [1], >= 1.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// tuple of float
///     ``(theta_max_deg, beta_at_max_deg)``: the largest deflection with an attached shock
///     [deg] and the shock angle there [deg].
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, gamma = 1.4))]
fn oblique_theta_max_deg(mach: f64, gamma: f64) -> PyResult<(f64, f64)> {
    let (t, b) = g::oblique_shock::theta_max(mach, gamma).map_err(gas_error)?;
    Ok((t.to_degrees(), b.to_degrees()))
}

/// Normal shock of a perfect gas.
///
/// Parameters
/// ----------
/// mach : float
///     Upstream Mach number M1 [1], >= 1.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``p2_p1``, ``rho2_rho1``, ``t2_t1`` (static ratios across the shock [1]), ``m2``
///     (downstream Mach number [1]), ``p02_p01`` (total-pressure ratio [1]),
///     ``pitot_p02_p1`` (pitot pressure over upstream static pressure, Rayleigh pitot
///     formula [1]) and ``cp_max`` (stagnation pressure coefficient behind the shock, the
///     modified-Newtonian Cp_max [1]).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, gamma = 1.4))]
fn normal_shock<'py>(py: Python<'py>, mach: f64, gamma: f64) -> PyResult<Bound<'py, PyDict>> {
    let s = g::normal_shock::normal_shock(mach, gamma).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("p2_p1", s.p2_p1)?;
    d.set_item("rho2_rho1", s.rho2_rho1)?;
    d.set_item("t2_t1", s.t2_t1)?;
    d.set_item("m2", s.m2)?;
    d.set_item("p02_p01", s.p02_p01)?;
    d.set_item(
        "pitot_p02_p1",
        g::normal_shock::pitot_p02_over_p1(mach, gamma),
    )?;
    d.set_item("cp_max", g::normal_shock::cp_max(mach, gamma))?;
    Ok(d)
}

/// Isentropic stagnation ratios and area ratio at a Mach number.
///
/// Parameters
/// ----------
/// mach : float
///     Mach number [1], >= 0.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``t0_over_t``, ``p0_over_p``, ``rho0_over_rho`` (total over static temperature,
///     pressure and density [1]) and ``area_ratio`` (A/A* [1]; ``None`` at M = 0).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, gamma = 1.4))]
fn isentropic_ratios<'py>(py: Python<'py>, mach: f64, gamma: f64) -> PyResult<Bound<'py, PyDict>> {
    check_gamma(gamma).map_err(gas_error)?;
    check_mach("mach", mach, 0.0).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("t0_over_t", g::isentropic::t0_over_t(mach, gamma))?;
    d.set_item("p0_over_p", g::isentropic::p0_over_p(mach, gamma))?;
    d.set_item("rho0_over_rho", g::isentropic::rho0_over_rho(mach, gamma))?;
    let a = if mach > 0.0 {
        Some(g::isentropic::area_ratio(mach, gamma))
    } else {
        None
    };
    d.set_item("area_ratio", a)?;
    Ok(d)
}

/// Mach number for an isentropic area ratio A/A*.
///
/// Parameters
/// ----------
/// area_ratio : float
///     A/A* [1], >= 1.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
/// branch : {"supersonic", "subsonic"}, default "supersonic"
///     Which of the two roots.
///
/// Returns
/// -------
/// float
///     The Mach number [1] on ``branch``.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range;
///     an unknown ``branch`` names the allowed values.
#[pyfunction]
#[pyo3(signature = (area_ratio, gamma = 1.4, branch = "supersonic"))]
fn mach_from_area_ratio(area_ratio: f64, gamma: f64, branch: &str) -> PyResult<f64> {
    let b = match branch {
        "subsonic" => g::isentropic::Branch::Subsonic,
        "supersonic" => g::isentropic::Branch::Supersonic,
        other => {
            return Err(crate::errors::InputError::new_err(format!(
                "branch = {other:?}: allowed \"subsonic\" or \"supersonic\""
            )));
        }
    };
    g::isentropic::mach_from_area_ratio(area_ratio, gamma, b).map_err(gas_error)
}

/// Prandtl–Meyer angle ν(M).
///
/// Parameters
/// ----------
/// mach : float
///     Mach number [1], >= 1.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// float
///     ν [deg].
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, gamma = 1.4))]
fn prandtl_meyer_nu_deg(mach: f64, gamma: f64) -> PyResult<f64> {
    check_gamma(gamma).map_err(gas_error)?;
    check_mach("mach", mach, 1.0).map_err(gas_error)?;
    Ok(g::prandtl_meyer::nu(mach, gamma).to_degrees())
}

/// Inverse Prandtl–Meyer function: the Mach number M with ν(M) = ``nu_deg``.
///
/// Parameters
/// ----------
/// nu_deg : float
///     Prandtl–Meyer angle ν [deg], >= 0.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// float or None
///     M [1]; ``None`` at or past ν_max (vacuum).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (nu_deg, gamma = 1.4))]
fn prandtl_meyer_mach(nu_deg: f64, gamma: f64) -> PyResult<Option<f64>> {
    g::prandtl_meyer::mach_from_nu(nu_deg.to_radians(), gamma).map_err(gas_error)
}

/// Prandtl–Meyer expansion of a supersonic flow by a turn.
///
/// Parameters
/// ----------
/// mach : float
///     Upstream Mach number [1], >= 1.
/// turn_deg : float
///     Turning angle away from the flow [deg], >= 0.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``m2`` (downstream Mach number [1]; ``None`` at vacuum), ``p2_p1``, ``t2_t1``
///     (static pressure and temperature ratios [1]) and ``vacuum`` (bool: the turn reaches
///     or passes ν_max).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, turn_deg, gamma = 1.4))]
fn prandtl_meyer_expand<'py>(
    py: Python<'py>,
    mach: f64,
    turn_deg: f64,
    gamma: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let e = g::prandtl_meyer::expand(mach, turn_deg.to_radians(), gamma).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("m2", e.m2)?;
    d.set_item("p2_p1", e.p2_p1)?;
    d.set_item("t2_t1", e.t2_t1)?;
    d.set_item("vacuum", e.vacuum)?;
    Ok(d)
}

/// Taylor–Maccoll conical flow over a cone at zero incidence.
///
/// Parameters
/// ----------
/// mach : float
///     Free-stream Mach number [1], > 1.
/// cone_deg : float
///     Cone half-angle [deg].
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``status`` (``"attached"`` or ``"detached"``), ``cone_deg`` (half-angle [deg]),
///     ``shock_deg`` (conical shock angle [deg]), ``cp`` (surface pressure coefficient
///     [1]), ``mach_surface`` (Mach number on the surface [1]), ``p_surface_over_p_inf``
///     and ``t_surface_over_t_inf`` (surface over free-stream pressure and temperature
///     [1]).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, cone_deg, gamma = 1.4))]
fn taylor_maccoll<'py>(
    py: Python<'py>,
    mach: f64,
    cone_deg: f64,
    gamma: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let c = g::cone::taylor_maccoll(mach, cone_deg.to_radians(), gamma).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("status", shock_status(c.status))?;
    d.set_item("cone_deg", c.cone_half_angle_rad.to_degrees())?;
    d.set_item("shock_deg", c.shock_angle_rad.to_degrees())?;
    d.set_item("cp", c.cp)?;
    d.set_item("mach_surface", c.mach_surface)?;
    d.set_item("p_surface_over_p_inf", c.p_surface_over_p_inf)?;
    d.set_item("t_surface_over_t_inf", c.t_surface_over_t_inf)?;
    Ok(d)
}

/// Cone pressure coefficients from the per-Mach Taylor–Maccoll table.
///
/// Parameters
/// ----------
/// mach : float
///     Free-stream Mach number [1], > 1.
/// cone_deg : sequence of float
///     Cone half-angles [deg].
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// list of float or None
///     Cp [1] for each angle of ``cone_deg``; ``None`` beyond the detachment angle.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, cone_deg, gamma = 1.4))]
fn cone_table_cp(
    py: Python<'_>,
    mach: f64,
    cone_deg: Vec<f64>,
    gamma: f64,
) -> PyResult<Vec<Option<f64>>> {
    let t = py
        .detach(|| g::cone::ConeTable::new(mach, gamma))
        .map_err(gas_error)?;
    Ok(cone_deg.iter().map(|d| t.cp(d.to_radians())).collect())
}

/// Rayleigh flow: heat addition in a constant-area duct.
///
/// Parameters
/// ----------
/// mach : float
///     Inlet Mach number M1 [1], > 0.
/// tt2_over_tt1 : float
///     Total-temperature ratio of the heat addition [1].
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``status`` (``"ok"``, or ``"choked"`` when the heat addition exceeds the sonic
///     limit), ``m2`` (exit Mach number [1]), ``p2_p1``, ``t2_t1``, ``pt2_pt1`` (static
///     pressure, static temperature and total-pressure ratios [1]) and ``tt_choke_over_tt1``
///     (the total-temperature ratio that chokes the duct [1]).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, tt2_over_tt1, gamma = 1.4))]
fn rayleigh_heat_addition<'py>(
    py: Python<'py>,
    mach: f64,
    tt2_over_tt1: f64,
    gamma: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = g::rayleigh::heat_addition(mach, tt2_over_tt1, gamma).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item(
        "status",
        match r.status {
            RayleighStatus::Ok => "ok",
            RayleighStatus::Choked => "choked",
        },
    )?;
    d.set_item("m2", r.m2)?;
    d.set_item("p2_p1", r.p2_p1)?;
    d.set_item("t2_t1", r.t2_t1)?;
    d.set_item("pt2_pt1", r.pt2_pt1)?;
    d.set_item("tt_choke_over_tt1", r.tt_choke_over_tt1)?;
    Ok(d)
}

/// Rayleigh-flow ratios to the sonic (star) state.
///
/// Parameters
/// ----------
/// mach : float
///     Mach number [1], >= 0.
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``tt_over_tt_star``, ``p_over_p_star``, ``t_over_t_star``, ``pt_over_pt_star`` [1].
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (mach, gamma = 1.4))]
fn rayleigh_ratios<'py>(py: Python<'py>, mach: f64, gamma: f64) -> PyResult<Bound<'py, PyDict>> {
    check_gamma(gamma).map_err(gas_error)?;
    check_mach("mach", mach, 0.0).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("tt_over_tt_star", g::rayleigh::tt_over_tt_star(mach, gamma))?;
    d.set_item("p_over_p_star", g::rayleigh::p_over_p_star(mach, gamma))?;
    d.set_item("t_over_t_star", g::rayleigh::t_over_t_star(mach, gamma))?;
    d.set_item("pt_over_pt_star", g::rayleigh::pt_over_pt_star(mach, gamma))?;
    Ok(d)
}

/// The names of the panel pressure methods.
///
/// Returns
/// -------
/// list of str
///     The names accepted by ``pressure_coefficient`` (and the ``[aero]`` section of a
///     configuration).
#[pyfunction]
fn pressure_methods() -> Vec<&'static str> {
    Method::ALL.iter().map(|m| m.name()).collect()
}

/// Panel pressure coefficient of one pressure method.
///
/// Parameters
/// ----------
/// method : str
///     A name of ``pressure_methods()``.
/// mach : float
///     Free-stream Mach number [1].
/// delta_deg : float
///     Impact angle of the panel [deg], -90 to 90 (> 0 windward).
/// gamma : float, default 1.4
///     Ratio of specific heats [1], > 1.
///
/// Returns
/// -------
/// dict
///     ``cp`` (pressure coefficient on the free-stream dynamic pressure [1]) and
///     ``fallback`` (bool: the method was outside its validity, a detached shock, an
///     expansion past ν_max, ..., and its documented fallback was used).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range;
///     an unknown ``method`` names the allowed ones.
#[pyfunction]
#[pyo3(signature = (method, mach, delta_deg, gamma = 1.4))]
fn pressure_coefficient<'py>(
    py: Python<'py>,
    method: &str,
    mach: f64,
    delta_deg: f64,
    gamma: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let m: Method = method.parse().map_err(method_error)?;
    if !delta_deg.is_finite() || delta_deg.abs() > 90.0 {
        return Err(gas_error(g::out_of_range(
            "delta_deg",
            delta_deg,
            "-90 <= delta_deg <= 90",
        )));
    }
    let k = py
        .detach(|| MachConstants::new(mach, gamma))
        .map_err(gas_error)?;
    let cp = methods::pressure_coefficient(m, delta_deg.to_radians(), &k);
    let d = PyDict::new(py);
    d.set_item("cp", cp.cp)?;
    d.set_item("fallback", cp.fallback)?;
    Ok(d)
}

/// The reference vectors of ``ahv_gas::cases``.
///
/// The published values the gas relations are tested against.
///
/// Returns
/// -------
/// list of dict
///     One dict per case: ``relation`` (str), ``inputs`` and ``expected`` (dicts of str to
///     float, the unit in each name), ``gamma`` [1], ``rel_tol`` [1] and ``source`` (the
///     reference).
#[pyfunction]
fn gas_cases<'py>(py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
    g::cases::all()
        .iter()
        .map(|c| {
            let d = PyDict::new(py);
            d.set_item("relation", c.relation)?;
            let inputs = PyDict::new(py);
            for &(k, v) in c.inputs {
                inputs.set_item(k, v)?;
            }
            let expected = PyDict::new(py);
            for &(k, v) in c.expected {
                expected.set_item(k, v)?;
            }
            d.set_item("inputs", inputs)?;
            d.set_item("expected", expected)?;
            d.set_item("gamma", c.gamma)?;
            d.set_item("rel_tol", c.rel_tol)?;
            d.set_item("source", c.source)?;
            Ok(d)
        })
        .collect()
}

/// Registers the gas functions.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(oblique_shock, m)?)?;
    m.add_function(wrap_pyfunction!(oblique_theta_max_deg, m)?)?;
    m.add_function(wrap_pyfunction!(normal_shock, m)?)?;
    m.add_function(wrap_pyfunction!(isentropic_ratios, m)?)?;
    m.add_function(wrap_pyfunction!(mach_from_area_ratio, m)?)?;
    m.add_function(wrap_pyfunction!(prandtl_meyer_nu_deg, m)?)?;
    m.add_function(wrap_pyfunction!(prandtl_meyer_mach, m)?)?;
    m.add_function(wrap_pyfunction!(prandtl_meyer_expand, m)?)?;
    m.add_function(wrap_pyfunction!(taylor_maccoll, m)?)?;
    m.add_function(wrap_pyfunction!(cone_table_cp, m)?)?;
    m.add_function(wrap_pyfunction!(rayleigh_heat_addition, m)?)?;
    m.add_function(wrap_pyfunction!(rayleigh_ratios, m)?)?;
    m.add_function(wrap_pyfunction!(pressure_methods, m)?)?;
    m.add_function(wrap_pyfunction!(pressure_coefficient, m)?)?;
    m.add_function(wrap_pyfunction!(gas_cases, m)?)?;
    Ok(())
}
