"""The dual-mode engine level (combustor = "dual_mode") against Cantera (gri30).

Burner-entry and burner-exit states of the default engine at the corners of the Table 3 grid
(Mach 5 and 7, 25 and 35 km, alpha 0, delta_T 0.5 and 1), scram and ram:
- energy: the products' total enthalpy at the burner exit, with Cantera's thermo for 21/79 air
  at the isolator entry, H2 at 300 K and the complete-combustion products at the exit
  temperature, closes to 1e-6 relative (ours uses the same NASA-7 data);
- ram-mode isolator exit: Cantera's h_air(T3) + u3^2/2 equals h_air(T2) + u2^2/2 to 1e-6;
- dissociation (the level's stated weakness): Cantera's HP equilibrium of the same reactants
  at the same enthalpy and pressure is colder than our complete-combustion exit (eta_c = 1 on
  both sides), by 0.9-1.2 % at delta_T 0.5 and 10.7-17.7 % at delta_T 1 on this grid (bounds
  2 % and 20 %; printed with -s).
"""

import pytest

import ahv

ct = pytest.importorskip("cantera")

# η_c = 1: Cantera's equilibrium burns all the fuel; the level's default 0.95 freezes 5 %.
# DUAL: the default chemistry, complete combustion to the exit; EQUILIBRIUM: `equilibrium_exit`.
DUAL = '[engine]\ncombustor = "dual_mode"\ncombustion_efficiency = 1.0\n'
EQUILIBRIUM = DUAL + 'burner_chemistry = "equilibrium_exit"\n'
AIR = "O2:0.21, N2:0.79"
R_INLET = 287.05  # the perfect-gas inlet's R; the duct keeps rho, u, p


@pytest.fixture(scope="module")
def gas():
    return ct.Solution("gri30.yaml")


def stations(p):
    return {s["name"]: s for s in p["stations"]}


def air_h(gas, t_k):
    gas.TPX = t_k, 1e5, AIR
    return gas.enthalpy_mass


def duct_t2(gas, st):
    """The duct's air temperature at the isolator entry: same rho and p, 21/79 air's R."""
    gas.TPX = 300.0, 1e5, AIR
    r_mix = ct.gas_constant / gas.mean_molecular_weight
    return st["isolator_inlet"]["t_k"] * R_INLET / r_mix


def complete_products(phi, eta=1.0):
    h2 = 0.42 * phi
    burnt = min(eta * h2, 0.42)
    return {"N2": 0.79, "O2": 0.21 - 0.5 * burnt, "H2O": burnt, "H2": h2 - burnt}


def total_enthalpy(gas, p, t2, u2):
    """The stream's total enthalpy per kg of products with Cantera's thermo: 21/79 air at the
    isolator entry (t2, u2) and H2 at 300 K, mixed at the point's fuel/air ratio."""
    gas.TP = 300.0, 1e5
    gas.X = "H2:1"
    h_fuel = gas.enthalpy_mass
    f = p["fuel_flow_kg_s"] / p["air_mass_flow_kg_s"]
    return (air_h(gas, t2) + 0.5 * u2**2 + f * h_fuel) / (1.0 + f)


@pytest.mark.parametrize("mach", [5.0, 7.0])
@pytest.mark.parametrize("altitude_km", [25.0, 35.0])
@pytest.mark.parametrize("phi", [0.5, 1.0])
def test_burner_states_against_cantera(gas, mach, altitude_km, phi):
    p = ahv.engine_point(DUAL, mach=mach, altitude_km=altitude_km, phi=phi)
    assert p["status"] == "ok"
    assert p["mode"] in ("scram", "ram")
    st = stations(p)
    t2 = duct_t2(gas, st)
    u2 = st["isolator_inlet"]["velocity_m_s"]
    ht = total_enthalpy(gas, p, t2, u2)
    ex = st["combustor_exit"]
    gas.TPX = ex["t_k"], ex["p_pa"], complete_products(phi)
    h4 = gas.enthalpy_mass + 0.5 * ex["velocity_m_s"] ** 2
    assert h4 == pytest.approx(ht, rel=1e-6)
    if p["mode"] == "ram":
        # Thermal throat and the isolator's energy balance with Cantera's air.
        assert ex["mach"] == pytest.approx(1.0, rel=1e-9)
        ci = st["combustor_inlet"]
        lhs = air_h(gas, ci["t_k"]) + 0.5 * ci["velocity_m_s"] ** 2
        assert lhs == pytest.approx(air_h(gas, t2) + 0.5 * u2**2, rel=1e-6)
        assert 1.0 < p["isolator_pressure_ratio"] < 26.0
    # Dissociation: equilibrium at the same static enthalpy and pressure is colder.
    gas.TP = 300.0, ex["p_pa"]
    gas.set_equivalence_ratio(phi, "H2", AIR)
    gas.HP = ht - 0.5 * ex["velocity_m_s"] ** 2, ex["p_pa"]
    gas.equilibrate("HP")
    excess = ex["t_k"] / gas.T - 1.0
    print(f"M {mach} h {altitude_km} phi {phi} {p['mode']}: T4 {ex['t_k']:.0f} K, "
          f"equilibrium {gas.T:.0f} K ({100 * excess:.1f} %)")
    # Observed on this grid: 0.9–1.2 % at δT 0.5, 10.7–17.7 % at δT 1.
    assert -1e-3 < excess < (0.02 if phi < 0.75 else 0.20)


@pytest.mark.parametrize("mach", [5.0, 7.0])
@pytest.mark.parametrize("altitude_km", [25.0, 35.0])
@pytest.mark.parametrize("phi", [0.5, 1.0])
def test_equilibrium_exit_against_cantera(gas, mach, altitude_km, phi):
    """`burner_chemistry = "equilibrium_exit"`: the burner exit is Cantera's HP equilibrium.

    At the exit's static enthalpy (the total enthalpy of the stream, from Cantera's thermo,
    minus u^2/2) and pressure, Cantera's `equilibrate("HP")` of the same reactants gives the
    exit temperature within 0.3 % and the exit's gas constant p/(rho T) within 0.2 % (its
    molar mass, i.e. the dissociated composition; gri30 carries HO2, H2O2, N, NO2, N2O, ...
    beyond our eight species).
    """
    p = ahv.engine_point(EQUILIBRIUM, mach=mach, altitude_km=altitude_km, phi=phi)
    assert p["status"] == "ok"
    st = stations(p)
    t2 = duct_t2(gas, st)
    u2 = st["isolator_inlet"]["velocity_m_s"]
    ht = total_enthalpy(gas, p, t2, u2)
    ex = st["combustor_exit"]
    gas.TP = 300.0, ex["p_pa"]
    gas.set_equivalence_ratio(phi, "H2", AIR)
    gas.HP = ht - 0.5 * ex["velocity_m_s"] ** 2, ex["p_pa"]
    gas.equilibrate("HP")
    print(f"M {mach} h {altitude_km} phi {phi} {p['mode']}: T4 {ex['t_k']:.1f} K, "
          f"Cantera {gas.T:.1f} K, x_OH {gas['OH'].X[0]:.2e}")
    assert ex["t_k"] == pytest.approx(gas.T, rel=3e-3)
    # The frozen gas constant of the exit is that of Cantera's equilibrium mixture.
    r_ct = ct.gas_constant / gas.mean_molecular_weight
    assert ex["p_pa"] / (ex["density_kg_m3"] * ex["t_k"]) == pytest.approx(r_ct, rel=2e-3)
    # Complete combustion (the other chemistry) is hotter at the same point.
    c = stations(ahv.engine_point(DUAL, mach=mach, altitude_km=altitude_km, phi=phi))
    assert c["combustor_exit"]["t_k"] > ex["t_k"]


def test_sweep_has_a_mode_column():
    d = ahv.engine_sweep(DUAL, mach=[5.0, 7.0], alpha_deg=[0.0], beta_deg=[0.0],
                         altitude_km=[30.0], phi=[0.0, 1.0])
    assert d["status"] == ["ok"] * 4
    assert d["mode"] == ["scram", "ram", "scram", "scram"]
    # The default level is dual mode; the perfect-gas constant-area level chokes at δT 1.
    default = ahv.engine_sweep(mach=[5.0], alpha_deg=[0.0], beta_deg=[0.0],
                               altitude_km=[30.0], phi=[0.0, 1.0])
    assert default["status"] == ["ok", "ok"]
    assert default["mode"] == ["scram", "ram"]
    perfect = ahv.engine_sweep('[engine]\ncombustor = "rayleigh"\n', mach=[5.0], alpha_deg=[0.0],
                               beta_deg=[0.0], altitude_km=[30.0], phi=[0.0, 1.0])
    assert perfect["status"] == ["ok", "choked"]
    assert perfect["mode"] == ["scram", None]


@pytest.mark.parametrize("mach", [5.0, 7.0])
@pytest.mark.parametrize("altitude_km", [25.0, 35.0])
def test_isolator_limit_is_cantera_airs_normal_shock(gas, mach, altitude_km):
    """The isolator's limit (`isolator_limit_pressure_ratio`) is the normal shock of the
    thermally perfect air at the isolator entry: mass, momentum and energy across a constant
    area, solved here with Cantera's 21/79 air (ideal gas, frozen) on the subsonic branch, to
    1e-6. The margin of a scram point is 1; of a ram point (limit - p3/p2)/(limit - 1)."""
    from scipy.optimize import brentq

    lean = ahv.engine_point(DUAL, mach=mach, altitude_km=altitude_km, phi=0.2)
    st = stations(lean)
    t2 = duct_t2(gas, st)
    u2 = st["isolator_inlet"]["velocity_m_s"]
    p2 = st["isolator_inlet"]["p_pa"]
    gas.TPX = t2, p2, AIR
    rho2, h2 = gas.density, gas.enthalpy_mass
    g_flux, f_mom, h_tot = rho2 * u2, p2 + rho2 * u2**2, h2 + 0.5 * u2**2

    def energy(u3):
        gas.DPX = g_flux / u3, f_mom - g_flux * u3, AIR
        return gas.enthalpy_mass + 0.5 * u3**2 - h_tot

    u3 = brentq(energy, 0.05 * u2, 0.45 * u2, xtol=1e-12 * u2)
    limit = (f_mom - g_flux * u3) / p2
    assert lean["isolator_limit_pressure_ratio"] == pytest.approx(limit, rel=1e-6)
    assert lean["mode"] == "scram" and lean["unstart_margin"] == 1.0
    # The limit is the entry's: the same at any delta_T (the inlet does not see the burner).
    rich = ahv.engine_point(DUAL, mach=mach, altitude_km=altitude_km, phi=1.0)
    assert rich["isolator_limit_pressure_ratio"] == lean["isolator_limit_pressure_ratio"]
    if rich["mode"] == "ram":
        pi = rich["isolator_pressure_ratio"]
        assert rich["unstart_margin"] == pytest.approx((limit - pi) / (limit - 1.0), rel=1e-6)
