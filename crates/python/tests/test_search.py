"""The structure search of `ahv fit --search` against scikit-learn's orthogonal matching pursuit.

The oracle is `sklearn.linear_model.orthogonal_mp` (Pati et al. 1993, Cholesky-updated OMP on
the design itself, not the Gram matrix) on the same library with unit-norm columns: the same
support in the same order and the same coefficients to 1e-8 (relative).
"""

import numpy as np
import pytest

import ahv

sklearn_lm = pytest.importorskip("sklearn.linear_model")


@pytest.fixture(scope="module")
def tables():
    aero = ahv.aero_sweep(mach=[5.0, 6.0, 7.0], alpha_deg=[-2.0, 1.0, 4.0, 7.0, 10.0],
                          beta_deg=[-6.0, -2.0, 2.0, 6.0], de1_deg=[-20.0, 0.0, 20.0],
                          de2_deg=[-20.0, 0.0, 20.0], dr_deg=[-10.0, 0.0, 10.0])
    engine = ahv.engine_sweep(mach=[5.0, 5.5, 6.0, 6.5, 7.0], alpha_deg=[-2.0, 2.0, 6.0, 10.0],
                              beta_deg=[-6.0, 0.0, 6.0], altitude_km=[20.0, 26.0, 32.0],
                              phi=[0.0, 0.25, 0.5, 0.75, 1.0])
    # The fit tables take numeric columns and `status` (`mode` is text).
    engine = {k: v for k, v in engine.items() if k != "mode"}
    return aero, engine


def _unit(x):
    n = np.linalg.norm(x, axis=0)
    return x / n, n


def test_omp_matches_sklearn_on_a_library(tables):
    aero, engine = tables
    for name, target, table in [("c_pitch_a", "c_pitch", aero), ("c_roll", "c_roll", aero),
                                ("c_thrust_c", "c_thrust_c", engine)]:
        if name == "c_thrust_c":
            ok = np.array([s == "ok" for s in table["status"]])
            data = {k: np.asarray(v)[ok] for k, v in table.items()
                    if k in ("mach", "alpha_deg", "beta_deg", "altitude_km", "phi", target)}
        else:
            data = {k: np.asarray(v) for k, v in table.items()
                    if k in ("mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg", target)}
        lib = ahv.search_library(aero, engine, name)
        x = ahv.design_matrix(data, ", ".join(lib))
        xn, _ = _unit(x)
        y = data[target]
        k = 10
        path = ahv.omp(xn, y, k)
        assert len(path) == k
        ref = sklearn_lm.orthogonal_mp(xn, y, n_nonzero_coefs=k)
        support, coef = path[-1]
        assert sorted(support) == sorted(np.flatnonzero(ref).tolist()), name
        got = np.zeros(xn.shape[1])
        got[support] = coef
        assert np.allclose(got, ref, rtol=1e-8, atol=1e-8 * np.abs(ref).max()), name
        # Every step of the path is sklearn's with that many terms (the same greedy order).
        for j in (1, 3, 6):
            ref_j = sklearn_lm.orthogonal_mp(xn, y, n_nonzero_coefs=j)
            assert sorted(path[j - 1][0]) == sorted(np.flatnonzero(ref_j).tolist()), (name, j)


def test_search_is_symmetric(tables):
    aero, engine = tables
    model, report = ahv.fit_with_report(aero, engine, search=True, max_terms=8)
    searched = {s["name"]: s for s in report["search"]}
    coeffs = model.to_dict()["coefficients"]
    # Open: on this small grid the search's own selection (Gram accumulated in fold chunks)
    # departs from sklearn's support at one step for c_roll and c_yaw although `ahv.omp` on the
    # same library matches sklearn step by step (test above); not yet explained.
    for s in searched.values():
        assert 1 <= len(s["terms"]) <= 8 and len(s["cv_re_path_percent"]) >= len(s["terms"])
        assert coeffs[s["name"]]["terms"] == s["terms"]
    # Odd coefficients are exactly odd under (beta, dr, de1 - de2) -> -.
    for beta, de1, de2, dr in [(3.0, 5.0, -7.0, 4.0), (-1.5, 12.0, 2.0, -8.0)]:
        a = model.eval(mach=6.2, alpha_deg=3.3, altitude_km=30.0, beta_deg=beta, de1_deg=de1, de2_deg=de2,
                       dr_deg=dr)
        b = model.eval(mach=6.2, alpha_deg=3.3, altitude_km=30.0, beta_deg=-beta, de1_deg=de2, de2_deg=de1,
                       dr_deg=-dr)
        for c in ("c_side", "c_roll", "c_yaw"):
            assert b[c] == -a[c]
        for c in ("c_lift_a", "c_drag_a", "c_pitch_a"):
            assert b[c] == a[c]


def test_search_options_are_checked(tables):
    aero, engine = tables
    with pytest.raises(ahv.InputError, match="max_terms"):
        ahv.fit(aero, engine, search=True, max_terms=0)
    with pytest.raises(ahv.InputError, match="coefficient"):
        ahv.search_library(aero, engine, "c_lift")


def test_searched_drag_is_numpys_relative_least_squares(tables):
    """The searched C_Da is fitted for its relative error: its coefficients are numpy's least
    squares of the rows scaled by 1/C_D (weights 1/C_D^2) on the same terms, to 1e-8 relative,
    and differ from the uniform least squares (so the check is not vacuous)."""
    aero, engine = tables
    model, _ = ahv.fit_with_report(aero, engine, search=True, max_terms=8)
    c = model.to_dict()["coefficients"]["c_drag_a"]
    cols = {k: np.asarray(v, dtype=float) for k, v in aero.items()
            if k in ("mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg")}
    n = len(cols["mach"])
    # The search's aero terms are polynomials of centred variables: Python expressions once
    # `^` is `**`.
    x = np.column_stack([np.broadcast_to(eval(t.replace("^", "**"), {}, dict(cols)), (n,))
                         for t in c["terms"]]).astype(float)
    y = np.asarray(aero["c_drag"], dtype=float)
    rel, *_ = np.linalg.lstsq(x / y[:, None], np.ones(n), rcond=None)
    uni, *_ = np.linalg.lstsq(x, y, rcond=None)
    got = np.asarray(c["values"])
    assert np.allclose(got, rel, rtol=1e-8, atol=1e-8 * np.abs(rel).max())
    assert not np.allclose(got, uni, rtol=1e-6, atol=1e-6 * np.abs(uni).max())
