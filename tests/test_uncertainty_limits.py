"""The contact study with assumed damper limits and rebound stops (trackmodel.priors bases,
trackmodel.propagation.limit_priors / limit_bases / envelope, uncertainty.joined_monte_carlo,
reporting.uq_limits) and the one force-margin definition.

Expected values come from the priors file's own numbers times the set's values, from separate
contact runs of hand-built sets, from a finite difference of the suspension deflection (the
damper velocity), or from hand-worked cases; never from the code under test.
"""
import math

import numpy as np
import pytest

from trackmodel import hill, simulate
from trackmodel import priors as tp, propagation as pg, reporting as rp, uncertainty as uq
from trackmodel.censored import above, below, exact
from trackmodel.model import static_equilibrium
from trackmodel.params import load_params
from trackmodel.validity import FORCE_OUTPUTS

BASES = {"damper_velocity": 5.0, "travel": 0.2, "k": 1.0e5}


def test_limits_priors_are_the_files_fractions_of_the_bases():
    """Each basis factor's range is its file's [a, b] times the basis value; the absolute
    blow-off ratio keeps its numbers; the radius is relative to the set's own; every source
    says the value is assumed or borrowed."""
    p = load_params("m113")
    pr = tp.load_priors("limits", base=p, bases=BASES)
    f = {x.name: x for x in pr.factors}
    assert (f["v_knee"].lo, f["v_knee"].hi) == pytest.approx((0.5, 5.0))
    assert (f["s_rebound"].lo, f["s_rebound"].hi) == pytest.approx((0.06, 0.2))
    assert (f["k_rebound"].lo, f["k_rebound"].hi) == pytest.approx((3e5, 3e6))
    assert (f["r_blowoff"].lo, f["r_blowoff"].hi) == (0.1, 0.6)
    assert (f["R_wheel"].lo, f["R_wheel"].hi) == pytest.approx((0.8 * p.wheel_radius,
                                                                1.15 * p.wheel_radius))
    for name in ("v_knee", "r_blowoff", "s_rebound", "k_rebound"):
        assert f[name].source.startswith("ASSUMED, none published"), name
    # no set defines them: no own value, shown as NaN (not a number a page could quote)
    ref = pr.reference_values()
    assert all(math.isnan(v) for v in ref[:4]) and ref[4] == p.wheel_radius
    assert "x damper_velocity" in pr.frame().set_index("factor").loc["v_knee", "relative"]


@pytest.mark.parametrize("body, field", [
    ('basis = "speed"', "factors.a.basis"),
    ('basis = "k"\ndist = "triangular"', "factors.a.relative"),
])
def test_bad_basis_names_the_field(tmp_path, body, field):
    text = ('[factors.a]\nparam = "rebound_stiffness"\napply = "all_stations"\nunit = "N/m"\n'
            'relative = [3.0, 30.0]\nsource = "assumed"\n' + body + "\n")
    if "dist" not in body:
        text += 'dist = "uniform"\n'
    path = tmp_path / "x.toml"
    path.write_text(text)
    with pytest.raises(tp.PriorError) as e:
        tp.load_priors(path, base="reference", bases=BASES)
    assert field in str(e.value) and "\n" not in str(e.value)


def test_a_basis_without_its_value_is_one_line():
    with pytest.raises(tp.PriorError) as e:
        tp.load_priors("limits", base="reference")
    assert "factors.v_knee.basis" in str(e.value) and "\n" not in str(e.value)


def test_joined_priors_draws_set_every_station():
    """A joined draw sets the unknowns as before and the assumed values at every station of a
    set that has none; joining priors of another base or with a shared name is refused."""
    p = load_params("reference")
    main = tp.load_priors("reference", base=p)
    lim = tp.load_priors("limits", base=p, bases=BASES)
    j = main.joined(lim)
    assert j.names == main.names + lim.names
    row = np.concatenate([main.reference_values(), [1.0, 0.3, 0.12, 1.1e6, 0.3]])
    q = j.to_params(row)[0]
    assert q.damper_knee_velocity == (1.0,) * 5 and q.damper_blowoff_ratio == (0.3,) * 5
    assert q.rebound_travel == (0.12,) * 5 and q.rebound_stiffness == (1.1e6,) * 5
    assert q.wheel_radius == 0.3 and q.M_o == p.M_o and q.L == p.L
    with pytest.raises(tp.PriorError, match="also in"):
        main.joined(main)
    with pytest.raises(tp.PriorError, match="same base set"):
        main.joined(tp.load_priors("limits", base="m113", bases=BASES))


@pytest.mark.parametrize("name", ["reference", "m113"])
def test_limit_bases_against_a_finite_difference(name):
    """The damper velocity basis is the largest rate of the damped stations' deflection at
    25 km/h (here by a central difference of the deflection outputs, 1 ms grid, to 2 %); the
    travel and stiffness are the set's own mean bump travel and k."""
    p = load_params(name)
    b = pg.limit_bases(p)
    r = simulate(p, hill(), [25.0 / 3.6], model="unilateral", dt=1e-3)
    damped = [i for i in range(5) if p.D[i] > 0]
    rate = max(np.abs(np.gradient(r[f"defl_{i + 1}"][0], r.t)).max() for i in damped)
    assert b["damper_velocity"] == pytest.approx(rate, rel=0.02)
    assert b["travel"] == pytest.approx(np.mean(p.bump_travel))
    assert b["k"] == pytest.approx(np.mean(p.k))


@pytest.mark.parametrize("name", ["reference", "m113"])
def test_joined_draws_are_separate_contact_runs_on_the_envelope(name):
    """Two draws with assumed limits: the first columns are the run's draws, and each draw's
    peaks are those of a separate contact run of the set built by hand (the run's unknowns, the
    assumed values at every station) on the envelope of its own wheel radius."""
    p = load_params(name)
    main = tp.load_priors(tp.default_priors(p), base=p)
    mc = uq.monte_carlo(3, 5, main, pg.UQSettings(limits_g=()))
    lim = pg.limit_priors(p)
    s = pg.UQSettings(model="unilateral", limits_g=(), speeds_kmh=(25.0, 40.0), envelope=True)
    got = uq.joined_monte_carlo(mc, lim, 2, 9, s)
    assert np.array_equal(got.values[:, :main.dim], mc.values[:2])
    for i in range(2):
        base = main.to_params(mc.values[i])[0]
        v = dict(zip(lim.names, got.values[i, main.dim:]))
        q = base.replace(name="hand", damper_knee_velocity=(v["v_knee"],) * 5,
                         damper_blowoff_ratio=(v["r_blowoff"],) * 5,
                         rebound_travel=(v["s_rebound"],) * 5,
                         rebound_stiffness=(v["k_rebound"],) * 5, wheel_radius=v["R_wheel"])
        e = simulate(q, hill().envelope(v["R_wheel"]), np.array([25.0, 40.0]) / 3.6,
                     model="unilateral", outputs=["y_o_ddot"]).extrema("y_o_ddot")
        np.testing.assert_allclose([got.results["hull_accel_max_v25"][i],
                                    got.results["hull_accel_min_v40"][i]],
                                   [e["max"][0], e["min"][1]], rtol=1e-9)
    with pytest.raises(ValueError, match="^n: "):
        uq.joined_monte_carlo(mc, lim, 4, 9, s)


def test_force_margin_is_the_track_force_over_its_static_share():
    """The linear model's force margin (validity's one definition) against a direct simulation
    of the track forces over the same length and step."""
    p = load_params("reference")
    s = pg.UQSettings()
    V = np.array([0.8, 5.0]) / 3.6
    got = pg.LinearModel().force_margin([p, p], s.road, V, s)
    for v, g in zip(V, got):
        t_end = (float(s.road.x[-1]) + p.L[0] - p.L[-1]) / v + s.settle
        r = simulate(p, s.road, [v], t_end=t_end, dt=s.dt_force, outputs=list(FORCE_OUTPUTS))
        st = static_equilibrium(p)["track_load_N"]
        want = min((r[n][0] / st[i]).min() for i, n in enumerate(FORCE_OUTPUTS))
        assert g == pytest.approx(want, rel=1e-9, abs=1e-12)


# -- words ---------------------------------------------------------------------------------
def test_assumed_text_branches():
    t = rp.uq_limits_assumed_text("ref", False, False, "NOT SET (x)", "NOT SET", 48, 24)
    assert "defines no damper knee and no rebound stop" in t and "NOT SET" in t
    assert "none published" in t and "first 24 of them" in t and "first 48 draws" in t
    t = rp.uq_limits_assumed_text("u", False, False, None, "NOT SET", 10, 10)
    assert "its sources give no value" in t and "same 10 draws" in t
    t = rp.uq_limits_assumed_text("u", True, False, None, None, 10, 10)
    assert "defines a damper knee of its own" in t and "replace them" in t
    t = rp.uq_limits_assumed_text("u", True, True, None, None, 10, 10)
    assert "a damper knee and a rebound stop of its own" in t


def test_bases_text_numbers():
    t = rp.uq_limits_bases_text({"damper_velocity": 5.7346, "travel": 0.2, "k": 1.1e5}, 25.0,
                                0.305)
    assert "5.73 m/s" in t and "25 km/h" in t and "0.2 m" in t and "110 kN/m" in t
    assert "0.305 m" in t and "travel to the bump stop" in t
    t = rp.uq_limits_bases_text({"damper_velocity": 5.0, "travel": 0.2, "k": 1e5}, 25.0, 0.3,
                                has_bump_stop=False)
    assert "the 0.2 m suspension travel the book assumes for a set without a bump stop" in t


def test_end_change_cell_branches():
    assert rp.uq_end_change_cell(exact(40.0), exact(30.0)) == "-25.0 %"
    assert rp.uq_end_change_cell(exact(-20.0), exact(-30.0)) == "+50.0 %"   # magnitude grows
    assert rp.uq_end_change_cell(exact(0.0), exact(1.0)) == "from 0.0 to 1.0"
    assert rp.uq_end_change_cell(above(60.0), above(60.0)) == "not reached up to 60 (both)"
    assert rp.uq_end_change_cell(exact(42.1), above(60.0)) == "from 42.1 to not reached up to 60"
    assert rp.uq_end_change_cell(below(10.0), exact(12.0)).startswith("from at or below 10")


def test_change_text_branches():
    def row(lo, hi, lo2, hi2, na=0, nb=0, unit="m/s²"):
        return {"label": "x", "unit": unit, "lo_from": lo, "hi_from": hi, "lo_to": lo2,
                "hi_to": hi2, "n_above_from": na, "n_above_to": nb, "n": 10}

    t = rp.uq_limits_change_text([row(exact(30.0), exact(40.0), exact(15.0), exact(20.0))])
    assert "from [30.0, 40.0] m/s² to [15.0, 20.0] m/s²" in t and "-50.0 %" in t
    assert "both ends fall" in t and t.endswith(".")
    t = rp.uq_limits_change_text([row(exact(-30.0), exact(-20.0), exact(-44.0), exact(-25.0))])
    assert "both ends rise" in t
    t = rp.uq_limits_change_text([row(exact(30.0), exact(40.0), exact(25.0), exact(45.0))])
    assert "one end rises and one falls in magnitude, the interval widens" in t
    t = rp.uq_limits_change_text([row(exact(-30.0), exact(-10.0), exact(-25.0), exact(-12.0))])
    assert "the interval narrows" in t
    t = rp.uq_limits_change_text([row(exact(20.0), above(60.0), exact(30.0), above(60.0), 2, 7,
                                      "km/h")])
    assert "an end is censored" in t and "not reached in 7 of 10 draws with the limits, 2 without" in t
    assert rp.uq_limits_change_text([]) == ""


def test_sobol_text_branches():
    t = rp.uq_limits_sobol_text(12, 64, 0.5, 25.0)
    assert "896 contact evaluations" in t and "about 448 s" in t and "25 s" in t
    assert "ranks none" in t
    t = rp.uq_limits_sobol_text(2, 1, 0.5, 25.0)
    assert "4 contact evaluations" in t and "does not separate ranks" in t


def test_paired_change_cell_labels():
    pc = rp.paired_counts([exact(10.0), above(60.0), exact(5.0)],
                          [exact(9.0), exact(50.0), above(60.0)])
    assert rp.paired_change_cell(pc, labels=("with limits only", "without only")) == (
        "-10.0 % (1 draws); 1 with limits only, 1 without only")
    assert "1 contact only, 1 linear only" in rp.paired_change_cell(pc)
