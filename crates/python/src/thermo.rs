//! Python wrappers of `ahv_gas::thermo` (NASA-7 species and ideal-gas mixtures) and
//! `ahv_gas::equilibrium` (hydrogen–air equilibrium). Compositions are dicts of mole fractions
//! by Cantera's species names; results are dicts with the Rust field names. Bad input raises
//! `ahv.InputError`; non-convergence is `status = "not_converged"`, not an exception.

use crate::errors::gas_error;
use ahv::gas::equilibrium::{self as eq, Equilibrium, EquilibriumStatus};
use ahv::gas::thermo::{Mixture, N_SPECIES, Species};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::BTreeMap;

fn species(name: &str) -> PyResult<Species> {
    Species::from_name(name).ok_or_else(|| {
        let known: Vec<&str> = Species::ALL.iter().map(|s| s.name()).collect();
        crate::errors::InputError::new_err(format!(
            "species = {name:?} is unknown: allowed {}",
            known.join(", ")
        ))
    })
}

fn mixture(moles: BTreeMap<String, f64>) -> PyResult<Mixture> {
    let mut n = [0.0; N_SPECIES];
    for (name, v) in &moles {
        n[species(name)?.index()] += v;
    }
    Mixture::from_moles(n).map_err(gas_error)
}

fn fractions<'py>(py: Python<'py>, m: &Mixture) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for s in Species::ALL {
        d.set_item(s.name(), m.x(s))?;
    }
    Ok(d)
}

fn equilibrium_dict<'py>(py: Python<'py>, e: &Equilibrium) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(
        "status",
        match e.status {
            EquilibriumStatus::Converged => "converged",
            EquilibriumStatus::NotConverged => "not_converged",
        },
    )?;
    d.set_item("t_k", e.t_k)?;
    d.set_item("p_pa", e.p_pa)?;
    d.set_item("mole_fractions", fractions(py, &e.mixture)?)?;
    d.set_item("frozen_h2_mole_fraction", e.frozen_h2_mole_fraction)?;
    d.set_item("molar_mass_kg_mol", e.mixture.molar_mass_kg_mol())?;
    d.set_item("h_j_kg", e.h_j_kg())?;
    d.set_item("cp_frozen_j_kg_k", e.cp_frozen_j_kg_k())?;
    d.set_item("gamma_frozen", e.gamma_frozen())?;
    d.set_item("sound_speed_frozen_m_s", e.sound_speed_frozen_m_s())?;
    d.set_item("iterations", e.iterations)?;
    Ok(d)
}

/// NASA-7 thermodynamic properties of one species.
///
/// Parameters
/// ----------
/// name : str
///     Cantera's species name (``"N2"``, ``"O2"``, ``"H2"``, ``"H2O"``, ...).
/// t_k : float
///     Temperature [K], within the NASA-7 fit's range.
///
/// Returns
/// -------
/// dict
///     ``cp_j_mol_k`` [J/(mol K)], ``h_j_mol`` (with the enthalpy of formation) [J/mol],
///     ``s0_j_mol_k`` (at 1 atm) [J/(mol K)] and ``molar_mass_kg_mol`` [kg/mol].
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range;
///     an unknown species names the known ones.
#[pyfunction]
fn thermo_species<'py>(py: Python<'py>, name: &str, t_k: f64) -> PyResult<Bound<'py, PyDict>> {
    let s = species(name)?;
    ahv::gas::thermo::check_temperature("t_k", t_k).map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item("cp_j_mol_k", s.cp_j_mol_k(t_k))?;
    d.set_item("h_j_mol", s.h_j_mol(t_k))?;
    d.set_item("s0_j_mol_k", s.s0_j_mol_k(t_k))?;
    d.set_item("molar_mass_kg_mol", s.molar_mass_kg_mol())?;
    Ok(d)
}

/// Ideal-gas (frozen) mixture properties.
///
/// Parameters
/// ----------
/// moles : dict of str to float
///     Mole numbers by Cantera's species names (``{"N2": 0.79, "O2": 0.21}``; normalised
///     here) [mol, any scale].
/// t_k : float
///     Temperature [K].
/// p_pa : float
///     Pressure [Pa], > 0.
///
/// Returns
/// -------
/// dict
///     ``cp_j_kg_k`` [J/(kg K)], ``h_j_kg`` [J/kg], ``s_j_kg_k`` [J/(kg K)], ``gamma`` [1],
///     ``molar_mass_kg_mol`` [kg/mol] and ``sound_speed_m_s`` [m/s].
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range
///     (unknown species, negative or all-zero moles, temperature outside the fits,
///     ``p_pa`` <= 0).
#[pyfunction]
#[pyo3(signature = (moles, *, t_k, p_pa))]
fn thermo_mixture<'py>(
    py: Python<'py>,
    moles: BTreeMap<String, f64>,
    t_k: f64,
    p_pa: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let m = mixture(moles)?;
    ahv::gas::thermo::check_temperature("t_k", t_k).map_err(gas_error)?;
    if !(p_pa.is_finite() && p_pa > 0.0) {
        return Err(crate::errors::InputError::new_err(format!(
            "p_pa = {p_pa} is out of range: allowed > 0"
        )));
    }
    let d = PyDict::new(py);
    d.set_item("cp_j_kg_k", m.cp_j_kg_k(t_k))?;
    d.set_item("h_j_kg", m.h_j_kg(t_k))?;
    d.set_item("s_j_kg_k", m.s_j_kg_k(t_k, p_pa))?;
    d.set_item("gamma", m.gamma(t_k))?;
    d.set_item("molar_mass_kg_mol", m.molar_mass_kg_mol())?;
    d.set_item("sound_speed_m_s", m.sound_speed_m_s(t_k))?;
    Ok(d)
}

/// Chemical equilibrium at fixed temperature and pressure.
///
/// The elements of ``moles`` reach equilibrium, except a fraction 1 − ``eta_c`` of the H2,
/// which stays frozen (unburnt).
///
/// Parameters
/// ----------
/// moles : dict of str to float
///     Mole numbers by Cantera's species names (``{"N2": 0.79, "O2": 0.21}``; normalised
///     here) [mol, any scale].
/// t_k : float
///     Temperature [K].
/// p_pa : float
///     Pressure [Pa], > 0.
/// eta_c : float, default 1.0
///     Combustion efficiency [1], 0 to 1.
///
/// Returns
/// -------
/// dict
///     ``status`` (``"converged"`` or ``"not_converged"``: non-convergence is a status, not
///     an exception), ``t_k`` [K], ``p_pa`` [Pa], ``mole_fractions`` (dict of species name
///     to mole fraction [1]), ``frozen_h2_mole_fraction`` [1], ``molar_mass_kg_mol``
///     [kg/mol], ``h_j_kg`` [J/kg], ``cp_frozen_j_kg_k`` [J/(kg K)], ``gamma_frozen`` [1],
///     ``sound_speed_frozen_m_s`` [m/s] and ``iterations``.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (moles, *, t_k, p_pa, eta_c = 1.0))]
fn equilibrium_tp<'py>(
    py: Python<'py>,
    moles: BTreeMap<String, f64>,
    t_k: f64,
    p_pa: f64,
    eta_c: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let m = mixture(moles)?;
    let e = py
        .detach(|| eq::equilibrium_tp(&m, t_k, p_pa, eta_c))
        .map_err(gas_error)?;
    equilibrium_dict(py, &e)
}

/// Adiabatic constant-pressure flame of H2–air (21 % O2, 79 % N2).
///
/// Parameters
/// ----------
/// phi : float
///     Equivalence ratio [1].
/// t_k : float
///     Temperature of the reactants [K].
/// p_pa : float
///     Pressure [Pa], > 0.
/// eta_c : float, default 1.0
///     Combustion efficiency [1], 0 to 1 (a fraction 1 − ``eta_c`` of the H2 frozen).
///
/// Returns
/// -------
/// dict
///     The dict of ``equilibrium_tp`` for the products:
///     ``status`` (``"converged"`` or ``"not_converged"``: non-convergence is a status, not
///     an exception), ``t_k`` [K], ``p_pa`` [Pa], ``mole_fractions`` (dict of species name
///     to mole fraction [1]), ``frozen_h2_mole_fraction`` [1], ``molar_mass_kg_mol``
///     [kg/mol], ``h_j_kg`` [J/kg], ``cp_frozen_j_kg_k`` [J/(kg K)], ``gamma_frozen`` [1],
///     ``sound_speed_frozen_m_s`` [m/s] and ``iterations``.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (*, phi, t_k, p_pa, eta_c = 1.0))]
fn h2_air_flame<'py>(
    py: Python<'py>,
    phi: f64,
    t_k: f64,
    p_pa: f64,
    eta_c: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let e = py
        .detach(|| eq::adiabatic_flame_h2_air(phi, t_k, p_pa, eta_c))
        .map_err(gas_error)?;
    equilibrium_dict(py, &e)
}

/// Constant-area supersonic burner with equilibrium H2–air products.
///
/// The library's ``ahv_gas::equilibrium::rayleigh_h2_air``: air enters at ``air_t_k``,
/// ``air_p_pa``, ``air_velocity_m_s``; H2 at ``fuel_t_k`` is injected with zero axial
/// momentum at equivalence ratio ``phi`` and burns with efficiency ``eta_c``.
///
/// Parameters
/// ----------
/// air_t_k : float
///     Static temperature of the air [K].
/// air_p_pa : float
///     Static pressure of the air [Pa], > 0.
/// air_velocity_m_s : float
///     Velocity of the air [m/s] (supersonic).
/// phi : float
///     Equivalence ratio [1].
/// fuel_t_k : float, default 300.0
///     Temperature of the injected H2 [K].
/// eta_c : float, default 1.0
///     Combustion efficiency [1], 0 to 1.
///
/// Returns
/// -------
/// dict
///     ``status`` (``"ok"``, or ``"choked"``: then the values are the sonic state),
///     ``fuel_air_ratio`` [1], ``velocity_m_s`` [m/s], ``density_kg_m3`` [kg/m³],
///     ``mach_frozen`` [1], ``total_enthalpy_j_kg`` [J/kg] and ``exit`` (the dict of
///     ``equilibrium_tp`` for the exit state).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input, naming the field, its value and the allowed range.
#[pyfunction]
#[pyo3(signature = (*, air_t_k, air_p_pa, air_velocity_m_s, phi, fuel_t_k = 300.0, eta_c = 1.0))]
fn rayleigh_h2_air<'py>(
    py: Python<'py>,
    air_t_k: f64,
    air_p_pa: f64,
    air_velocity_m_s: f64,
    phi: f64,
    fuel_t_k: f64,
    eta_c: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = py
        .detach(|| eq::rayleigh_h2_air(air_t_k, air_p_pa, air_velocity_m_s, phi, fuel_t_k, eta_c))
        .map_err(gas_error)?;
    let d = PyDict::new(py);
    d.set_item(
        "status",
        match r.status {
            ahv::gas::rayleigh::RayleighStatus::Ok => "ok",
            ahv::gas::rayleigh::RayleighStatus::Choked => "choked",
        },
    )?;
    d.set_item("fuel_air_ratio", r.fuel_air_ratio)?;
    d.set_item("velocity_m_s", r.velocity_m_s)?;
    d.set_item("density_kg_m3", r.density_kg_m3)?;
    d.set_item("mach_frozen", r.mach_frozen)?;
    d.set_item("total_enthalpy_j_kg", r.total_enthalpy_j_kg)?;
    d.set_item("exit", equilibrium_dict(py, &r.exit)?)?;
    Ok(d)
}

/// Registers the thermo functions.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(thermo_species, m)?)?;
    m.add_function(wrap_pyfunction!(thermo_mixture, m)?)?;
    m.add_function(wrap_pyfunction!(equilibrium_tp, m)?)?;
    m.add_function(wrap_pyfunction!(h2_air_flame, m)?)?;
    m.add_function(wrap_pyfunction!(rayleigh_h2_air, m)?)?;
    Ok(())
}
