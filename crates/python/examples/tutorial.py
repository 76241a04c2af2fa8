"""The ahv wheel from a vehicle to a closed-loop step response, in scientific-Python form.

Run it with ``python tutorial.py [OUT_DIR]`` (it writes PNG figures there; the test
``tests/test_tutorial.py`` runs it). Needs ``pip install ahv[all]`` (xarray, pandas,
python-control, matplotlib).

1. The default vehicle (Table 1 of Li, Lin & Xu 2011) and its panel aerodynamics and scramjet
   on coarse grids, as labelled ``xarray.Dataset``s.
2. The twelve fits of Eqs. 2-13 on those tables (``ahv.fit`` takes the sweeps as returned).
3. Trim at Table 6 point 1 (1788.2 m/s, 24.4 km), the linearization as numpy matrices and a
   ``control.StateSpace``.
4. A +200 m altitude step flown by the built-in LQR, its time histories as an xarray Dataset
   and a figure.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import ahv  # noqa: E402
import ahv.plot  # noqa: E402

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

# 1. The vehicle and its databases (the quick grids of `ahv study`).
vehicle = ahv.Vehicle.default()
aero = ahv.aero_sweep(vehicle, mach=[5.0, 6.0, 7.0], alpha_deg=list(np.arange(-2.0, 10.1, 2.0)),
                      beta_deg=[-6.0, -3.0, 0.0, 3.0, 6.0], de1_deg=[-20.0, -10.0, 0.0, 10.0, 20.0],
                      de2_deg=[-20.0, -10.0, 0.0, 10.0, 20.0], dr_deg=[-10.0, 0.0, 10.0])
engine = ahv.engine_sweep(vehicle, mach=[5.0, 5.5, 6.0, 6.5, 7.0], alpha_deg=list(np.arange(-2.0, 10.1, 2.0)),
                          beta_deg=[-6.0, 0.0, 6.0], altitude_km=[20.0, 25.0, 30.0, 35.0],
                          phi=[0.0, 0.25, 0.5, 0.75, 1.0])
aero_ds = ahv.labelled.to_dataset(aero, source="ahv.aero_sweep", vehicle=vehicle)
print(aero_ds["c_lift"].sel(beta_deg=0.0, de1_deg=0.0, de2_deg=0.0, dr_deg=0.0))
ahv.plot.aero_curves(aero).savefig(out / "aero.png")
ahv.plot.engine(engine, quantity="thrust_n", at={"alpha_deg": 2.0, "beta_deg": 0.0, "altitude_km": 25.0}
                ).savefig(out / "engine.png")

# 2. The fits (the engine's word column `mode` is left out, as `ahv fit` leaves it out).
model, report = ahv.fit_with_report(aero, engine)
print({k: round(v, 3) for k, v in report["re_percent"].items()} if isinstance(report["re_percent"], dict)
      else report["re_percent"])

# 3. Trim and linearization. The vehicle's own fitted model; the paper's published model
#    where its own does not trim at the point (the trim status says why).
t = ahv.trim(model, speed_m_s=1788.2, altitude_km=24.4)
print("own model at Table 6 point 1:", t["status"])
flown = model if t["status"] == "trimmed" else ahv.Model.paper()
lin = ahv.linearize(flown, speed_m_s=1788.2, altitude_km=24.4)
print("eigenvalues [1/s]:", np.round(lin.eigenvalues, 4))
sys_ = lin.to_control()
print(sys_)

# 4. The closed-loop altitude step and its plot.
sim = ahv.simulate(flown, speed_m_s=1788.2, altitude_km=24.4, duration_s=40.0, dt_s=2e-3, rate_hz=5.0,
                   altitude_step_m=200.0, step_time_s=2.0)
print(sim["status"], sim["tracking"]["altitude_error_m"])
ds = sim.to_dataset()
print(ds["altitude_m"].isel(t_s=-1).item())
ahv.plot.time_history(sim).savefig(out / "step_response.png")
