"""A user's own vehicle: the example parameter file ``examples/fv432.toml`` (a British FV432
APC, 15.3 t, stations asymmetric about the centroid, dampers at stations 1, 2 and 5, a rebound
stop and a damper blow-off knee) loads, documents every value, and gives the statics of a rigid
hull on springs; and the words that a book built for it reads that were wrong for it before
(damping words in zeta order, overdamped modes of three like damped wheels, the contact model's
stops and damper limits, the envelope of the set's own wheel)."""
import sys
from pathlib import Path

import numpy as np
import pytest

import trackmodel as tm
from trackmodel import reporting as rp
from trackmodel.frequency import overdamped_stations
from trackmodel.model import static_equilibrium
from trackmodel.params import FIELDS, G, sources

ROOT = Path(__file__).resolve().parent.parent
FV432 = ROOT / "examples" / "fv432.toml"
sys.path.insert(0, str(ROOT / "notebooks"))


@pytest.fixture(scope="module")
def fv432():
    return tm.load_params(FV432)


# -- the example file ------------------------------------------------------------------------
def test_the_example_file_gives_every_key_with_a_source_or_a_reasoned_guess(fv432):
    assert fv432.name == "fv432"
    src = sources(FV432)
    given = {f for f in FIELDS if f in src}
    assert given == set(FIELDS)                        # every key, the optional ones included
    for field, text in src.items():
        assert "Source:" in text or "GUESS, because" in text or "GUESS from" in text, field
    assert fv432.has_bump_stop and fv432.has_rebound_stop and fv432.has_damper_limit
    assert fv432.D[2] == fv432.D[3] == 0.0 and min(fv432.D[0], fv432.D[1], fv432.D[4]) > 0


def test_the_example_vehicle_rests_on_its_stations_as_a_rigid_hull_on_equal_springs(fv432):
    # equal springs in series with equal track springs under a rigid hull: the spring loads are
    # linear in L, F_i = a + b L_i, with sum F = M_o g and sum L F = 0 (no pitch moment), so
    # b = W sum L / ((sum L)^2 - n sum L^2) and a = -b sum L^2 / sum L (hand-worked: 17.11 kN at
    # the front station, 11.21 kN at the rear one)
    L = np.asarray(fv432.L)
    W, n = fv432.M_o * G, L.size
    b = W * L.sum() / (L.sum() ** 2 - n * (L ** 2).sum())
    a = -b * (L ** 2).sum() / L.sum()
    st = static_equilibrium(fv432)
    np.testing.assert_allclose(st["spring_load_N"], a + b * L, rtol=1e-9)
    np.testing.assert_allclose(st["track_load_N"], a + b * L + np.asarray(fv432.M_w) * G,
                               rtol=1e-9)
    assert st["spring_load_N"][0] == pytest.approx(17111, abs=1)
    assert st["spring_load_N"][4] == pytest.approx(11211, abs=1)
    # the centroid sits ahead of mid-span: the front station carries the most
    assert np.argmax(st["track_load_N"]) == 0


# -- the words it showed wrong -----------------------------------------------------------------
def test_the_damping_words_of_a_range_run_from_light_to_heavy():
    import pandas as pd
    t = pd.DataFrame([("pitch", 1.17, 0.38), ("wheel hop", 25.76, 0.993),
                      ("wheel hop", 25.76, 0.0736), ("wheel hop", 25.76, 0.0741)],
                     columns=["label", "f_n_Hz", "zeta"])
    # alphabetical order said "heavily damped to lightly damped" for zeta = 0.074-0.99
    assert rp.modes_text(t).endswith(
        "the wheels hop at 25.8 Hz in three modes (zeta = 0.074-0.99, lightly damped to "
        "heavily damped).")


def test_three_like_damped_wheels_with_two_overdamped_motions(fv432):
    # three equal damped wheels coupled through the hull: two pairs of real eigenvalues (two
    # overdamped motions) for three wheels, whose third mode oscillates just under critical
    # damping: no single wheel may be called overdamped
    od = overdamped_stations(fv432)
    assert od["stations"] == [0, 1, 4] and len(od["real_eigenvalues"]) == 4
    assert od["hull_share"] > 0.15              # the hull holds 21 % of one of those motions
    assert rp.overdamped_text(od, fv432.D, fv432.M_w) == (
        "Four real eigenvalues (two overdamped motions) move the hull and the wheels of "
        "stations 1, 2 and 5, and the rest of their motion oscillates (the table of modes): "
        "each carries a suspension damper, 25 kN s/m on a wheel of 84 kg.")
    wheels_only = {"real_eigenvalues": [-1.0, -2.0], "stations": [0, 1, 4], "hull_share": 0.01}
    assert rp.overdamped_text(wheels_only, fv432.D, fv432.M_w).startswith(
        "Two real eigenvalues (one overdamped motion) move the wheels of stations 1, 2 and 5, "
        "and the rest")
    # the identified set: an overdamped bounce and one in-phase motion of all five wheels
    q = tm.load_params("identified")
    assert rp.overdamped_text(overdamped_stations(q), q.D, q.M_w).startswith(
        "Four real eigenvalues (two overdamped motions) move the hull and the wheels of every "
        "station")
    # a pair of real eigenvalues per named station: each is overdamped (unchanged)
    full = {"real_eigenvalues": [-1.0] * 6, "stations": [0, 1, 4]}
    assert rp.overdamped_text(full, fv432.D, fv432.M_w).startswith(
        "Stations 1, 2 and 5 are overdamped (six real eigenvalues)")


@pytest.mark.parametrize("flags, adds, where", [
    ((True, False, False), "(and adds the set's bump stops)",
     "a wheel lifts off or meets its bump stop"),
    ((True, True, True), "(and adds the set's bump and rebound stops and its dampers' blow-off "
     "knee)", "a wheel lifts off, meets its bump or rebound stop or a damper passes its "
     "blow-off knee"),
    ((False, True, False), "(and adds the set's rebound stops)",
     "a wheel lifts off or meets its rebound stop"),
    ((False, False, True), "(and adds the blow-off knee of the set's dampers)",
     "a wheel lifts off or a damper passes its blow-off knee"),
    ((False, False, False), "(the set has no stops and linear dampers, so it adds nothing else)",
     "a wheel lifts off"),
])
def test_contact_terms_name_what_the_set_defines(flags, adds, where):
    assert rp.contact_terms_text(*flags) == (adds, where)


def test_switches_say_how_many_are_stops_and_damper_limits():
    assert rp.switches_text(28) == "28 contact switches"
    assert rp.switches_text(1) == "1 contact switch"
    assert rp.switches_text(44, damper_hits=22) == (
        "44 switches, among them 22 damper-limit engagements")
    assert rp.switches_text(64, 3, 0, 20) == (
        "64 switches, among them 3 bump-stop and 20 damper-limit engagements")
    assert rp.switches_text(9, 1, 1, 1) == (
        "9 switches, among them 1 bump-stop, 1 rebound-stop and 1 damper-limit engagements")
    assert rp.switches_text(2, bump_hits=1) == "2 switches, among them 1 bump-stop engagement"


def test_the_contact_sentence_without_lift_off_names_the_damper_limits():
    # the FV432's terrain at 25 km/h: no wheel leaves the ground, yet the contact model's peak
    # is 10 % lower, through 44 switches of its damper limits: the sentence must say so
    from pages import shared
    lin = {"hull_accel_min": -3.06, "hull_accel_max": 3.48, "settling_time": 3.02}
    con = {"hull_accel_min": -2.75, "hull_accel_max": 3.13, "settling_time": 3.03,
           "lift_off": False, "n_switches": 44, "bump_stop_hits": [0] * 5,
           "rebound_stop_hits": [0] * 5, "damper_limit_hits": [5, 5, 0, 0, 12]}
    s = shared.contact_sentence({"linear": lin, "contact": con}, 25.0)
    assert s.startswith("At 25 km/h the contact model keeps every wheel on the ground (44 "
                        "switches, among them 22 damper-limit engagements); its maximum")
    quiet = {**con, "n_switches": 0, "damper_limit_hits": [0] * 5}
    assert "keeps every wheel on the ground; its maximum" in shared.contact_sentence(
        {"linear": lin, "contact": quiet}, 25.0)
    lifted = {**con, "lift_off": True}
    assert "lets wheels leave the ground (44 switches, among them 22 damper-limit" in \
        shared.contact_sentence({"linear": lin, "contact": lifted}, 25.0)


def test_compare_models_rolls_the_sets_own_wheel_over_the_road(monkeypatch):
    from trackmodel import pipeline
    big = tm.reference_params().replace(wheel_radius=0.5, name="big-wheel")
    monkeypatch.setattr(pipeline, "MODEL_VARIANTS",
                        {"linear, wheel envelope": {"contact": "linear", "envelope": "default"}})
    got = pipeline.compare_models("hill", 25.0, big)["linear, wheel envelope"]
    own = pipeline.run_case("hill", 25.0, big, envelope=0.5).metrics
    other = pipeline.run_case("hill", 25.0, big, envelope=0.305).metrics
    assert got["hull_accel_max"] == own["hull_accel_max"]
    assert got["hull_accel_max"] != pytest.approx(other["hull_accel_max"], rel=1e-3)


def test_the_contact_page_names_every_stop_and_limit_the_set_has():
    # unchanged for the shipped sets (bump stops only) and for a set without stops
    assert rp.set_stops_text("reference", True) == "the set `reference` and its bump stops"
    assert rp.set_stops_text("bare", False) == "the set `bare`, which has no bump stop"
    assert rp.set_stops_text("fv432", True, True, True) == (
        "the set `fv432`, its bump and rebound stops and its dampers' blow-off knee")
    assert rp.set_stops_text("x", True, True) == "the set `x` and its bump and rebound stops"
    assert rp.set_stops_text("x", True, False, True) == (
        "the set `x`, its bump stops and its dampers' blow-off knee")
    assert rp.set_stops_text("x", False, True) == "the set `x` (no bump stop) and its rebound stops"
    assert rp.set_stops_text("x", False, False, True) == (
        "the set `x` (no bump stop) and its dampers' blow-off knee")
    assert rp.more_terms_text("reference", False, False) == (
        "The set `reference` defines no rebound stop and no damper limit: a wheel off the "
        "ground may extend without limit and the dampers are linear.")
    assert rp.more_terms_text("fv432", True, True) == (
        "The set `fv432` also defines a rebound stop and a damper blow-off knee: the model has "
        "them too (the last section gives their forces), and every number of this page "
        "includes them.")
    assert rp.more_terms_text("x", True, False).startswith(
        "The set `x` also defines a rebound stop: the model has it too (the last section gives "
        "its force)")
    assert rp.more_terms_text("x", False, True).startswith(
        "The set `x` also defines a damper blow-off knee: the model has it too")


def test_a_crossing_counts_the_rebound_and_damper_limit_engagements_of_a_set_with_them():
    tail = "The wheels are off the ground for 0.998 s in total (summed over the stations); "
    assert rp.crossing_switches_text(25, 64, None, 0.998, 2).endswith(
        tail + "the bump stops engage twice.")
    assert rp.crossing_switches_text(25, 64, None, 0.998, 2, 0, 30).endswith(
        tail + "the bump stops engage twice, the rebound stops 0 times and the damper limits "
        "30 times.")
    assert rp.crossing_switches_text(25, 64, None, 0.998, 2, None, 30).endswith(
        tail + "the bump stops engage twice and the damper limits 30 times.")


@pytest.mark.parametrize("flags, text", [
    ((True, False, False), "wheels may leave the ground, bump stops act"),
    ((False, False, False), "wheels may leave the ground; the set has no stops and linear dampers"),
    ((True, True, True), "wheels may leave the ground; the set's bump and rebound stops and its "
     "dampers' blow-off knee act"),
    ((False, True, False), "wheels may leave the ground; the set's rebound stops act"),
    ((False, False, True), "wheels may leave the ground; the set's dampers' blow-off knee acts"),
])
def test_the_contact_map_caption_names_what_acts_in_the_sets_contact_model(flags, text):
    assert rp.contact_model_terms_text(*flags) == text


def test_the_model_is_named_by_what_acts_in_the_sets_contact_model(ref, fv432):
    # hand-written: the reference set has bump stops only; the FV432 file also a rebound stop
    # and a damper knee; a set with none of them says so
    assert rp.model_text("linear", fv432) == ("the article's linear model (every wheel held on "
                                              "the ground)")
    assert rp.model_text("unilateral", ref) == ("the contact model (wheels may leave the ground, "
                                                "bump stops act)")
    assert rp.model_text("unilateral", fv432) == (
        "the contact model (wheels may leave the ground; the set's bump and rebound stops and "
        "its dampers' blow-off knee act)")
    bare = tm.VehicleParams(**{f: getattr(ref, f) for f in ("M_o", "J_o", "M_w", "K_w", "D_w",
                                                             "k", "D", "L")})
    assert rp.model_text("unilateral", bare).endswith("the set has no stops and linear dampers)")
    with pytest.raises(ValueError, match="model: got 'rigid'; allowed: linear, unilateral"):
        rp.model_text("rigid", ref)


def test_the_contact_maps_difference_says_none_and_all_in_words():
    # the FV432's map: every common point differs by 13.5 km/h or more
    assert rp.model_difference_text([13.5, 49.5], [], 0, 81, 100.0).endswith(
        "by +13.5 to +49.5 km/h, by less than 0.5 km/h at none of them.")
    assert rp.model_difference_text([0.1, -0.2], [], 0, 81, 100.0).endswith(
        "by less than 0.5 km/h at all of them.")
    assert rp.model_difference_text([0.1], [], 0, 81, 100.0).endswith(
        "by less than 0.5 km/h at 1 of them.")


def test_the_example_vehicle_crosses_the_hill_with_finite_exact_peaks(fv432):
    # a cheap run of the book's study case for the user's file, by path: finite peaks, the
    # wheel lift-off the linear check reports, strict-JSON metrics
    import json
    from trackmodel.pipeline import run_case
    m = run_case("hill", 25.0, FV432).metrics
    assert m["params"] == "fv432"
    assert np.isfinite([m["hull_accel_min"], m["hull_accel_max"], m["settling_time"]]).all()
    assert m["hull_accel_min"] < 0 < m["hull_accel_max"]
    json.dumps(m, allow_nan=False, default=str)


def test_the_paired_change_of_the_critical_speed_reads_as_a_clause():
    # the FV432's results page: the table cell '(27 draws); 3 contact only, 14 linear only,
    # 56 neither' stood in a sentence
    pc = {"pct": np.array([-20.9, 54.8]), "n_exact": 27, "other_only": 3, "linear_only": 14,
          "neither": 56}
    assert rp.paired_change_clause(pc, "3.2 g") == (
        "-20.9 to +54.8 % over the 27 draws in which both reach 3.2 g; of the others, 3 reach it "
        "only with the contact model, 14 only with the linear model and 56 with neither model")
    assert rp.paired_change_clause({**pc, "other_only": 0, "linear_only": 1, "neither": 0},
                                   "4 g").endswith("; of the others, 1 reaches it only with the "
                                                   "linear model")
    assert rp.paired_change_clause({**pc, "n_exact": 1, "other_only": 0, "linear_only": 0,
                                    "neither": 0}, "4 g") == (
        "-20.9 to +54.8 % over the 1 draw in which both reach 4 g")
    assert rp.paired_change_clause({**pc, "n_exact": 0, "other_only": 0, "linear_only": 0},
                                   "4 g") == (
        "nothing: no draw reaches 4 g with both models; of the draws, 56 reach it with neither "
        "model")
