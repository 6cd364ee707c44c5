"""Parameter sets: loading, overriding, round trip and every validation rule."""
import json
import math

import pytest

import trackmodel as tm
from trackmodel.params import ParameterError, load_params, params_from_dict


def test_reference_has_article_values(ref):
    # Section 4 of the article: k_i = 110 kN/m, D = 20 kN.s/m at the first and last stations.
    assert ref.k == (110e3,) * 5
    assert ref.D == (20e3, 0.0, 0.0, 0.0, 20e3)
    assert ref.name == "reference"


def test_reference_set_records_a_source_and_unit_for_every_field():
    """The data, not comment text: the reference set's [sources] and [units] tables."""
    from trackmodel.params import FIELDS, UNITS, sources
    src = sources("reference")
    assert set(src) == set(FIELDS)
    for field in ("M_o", "J_o", "M_w", "K_w", "D_w", "k", "D", "L"):
        assert "Source:" in src[field], field
    for field in ("bump_travel", "bump_stiffness"):     # no published value: an assumption
        assert "ASSUMPTION" in src[field], field
    ref = load_params("reference")
    for field in ("rebound_travel", "rebound_stiffness", "damper_knee_velocity",
                  "damper_blowoff_ratio"):                 # not set, and the note says why
        assert getattr(ref, field) is None and src[field].startswith("NOT SET"), field
    assert "the article, section 4" in src["k"] and "the article, section 4" in src["D"]
    assert UNITS["J_o"] == "kg m²" and UNITS["K_w"] == "N/m"


@pytest.mark.parametrize("name", tm.params.available_sets())
def test_every_shipped_set_documents_each_value_it_sets(name):
    import tomllib
    from importlib import resources

    from trackmodel.params import FIELDS, UNITS
    data = tomllib.loads(resources.files("trackmodel.data.params").joinpath(f"{name}.toml")
                        .read_text(encoding="utf-8"))
    values = [k for k in data if k in FIELDS]
    # every value has its note; a note without a value only says why the key is not set
    assert values and set(values) <= set(data["sources"]), name
    for key in set(data["sources"]) - set(values):
        assert data["sources"][key].strip().startswith("NOT SET"), (name, key)
    assert all(data["sources"][k].strip() for k in values)
    assert data["units"] == {k: UNITS[k] for k in values}     # the model's SI units


def test_a_user_file_may_carry_sources_and_units(tmp_path, ref):
    from trackmodel.params import parameter_sources, sources
    f = tmp_path / "mine.toml"
    f.write_text('M_o = 5000.0\n[units]\nM_o = "kg"\nJ_o = "kg m^2"\n'
                 '[sources]\nM_o = "weighed on 2026-12-01"\n')
    p = load_params(f)
    assert p.M_o == 5000.0 and p.J_o == ref.J_o
    assert sources(f) == {"M_o": "weighed on 2026-12-01"}
    t = parameter_sources(f)
    assert t.loc["M_o", "source"] == "weighed on 2026-12-01"
    assert t.loc["M_o", "origin"] == "file" and t.loc["J_o", "origin"] == "reference"
    assert t.loc["J_o", "source"].startswith("Half pitch inertia")     # the reference's note
    g = tmp_path / "bare.toml"          # no tables at all: as before
    g.write_text("k = [1e5, 1e5, 1e5, 1e5, 1e5]\n")
    assert sources(g) == {}
    assert parameter_sources(g).loc["k", "source"] == "no source given in bare.toml"


def test_the_parameters_table_lists_every_key_with_the_files_own_note_and_its_origin(tmp_path):
    """Issue 24: the note of a value equal to the reference's is kept; bump stops and the
    driver seat are listed; origin says file or reference."""
    from trackmodel.params import FIELDS, parameter_sources
    f = tmp_path / "mine.toml"
    f.write_text('k = [110e3, 110e3, 110e3, 110e3, 110e3]\nbump_travel = 0.1\n'
                 '[sources]\nk = "measured, same as the article"\nbump_travel = "manual"\n')
    t = parameter_sources(f)
    assert list(t.index) == list(FIELDS)
    assert t.loc["k", "source"] == "measured, same as the article"     # equal to the reference
    assert t.loc["bump_travel", "value (stations 1-5)"] == "0.1, 0.1, 0.1, 0.1, 0.1"
    assert (t.origin == "file").sum() == 2 and t.loc["driver_x", "origin"] == "reference"
    assert t.loc["driver_x", "value (stations 1-5)"] == "1.5"
    assert "FV101" in t.loc["driver_x", "source"]
    r = parameter_sources("reference")
    unset = ["rebound_travel", "rebound_stiffness", "damper_knee_velocity", "damper_blowoff_ratio"]
    assert (r.drop(unset).origin == "file").all() and list(r.index) == list(FIELDS)
    assert (r.loc[unset, "value (stations 1-5)"] == "none").all()
    assert r.loc[unset, "source"].str.startswith("NOT SET").all()
    i = parameter_sources("identified")         # a shipped set that omits the optional keys
    assert i.loc["M_o", "origin"] == "file" and i.loc["bump_travel", "origin"] == "reference"
    n = tmp_path / "nostop.toml"
    n.write_text("bump_travel = []\n")
    with pytest.raises(ParameterError, match="bump_travel"):
        parameter_sources(n)


def test_describe_is_strict_json_and_loads_again(tmp_path):
    from trackmodel.params import describe
    d = describe("m113")
    text = json.dumps(d, allow_nan=False)
    assert d["origin"]["driver_x"] == "file" and d["units"]["J_o"] == "kg m²"
    assert d["sources"]["k"].startswith("Suspension stiffness per station")
    f = tmp_path / "again.json"
    f.write_text(text)
    assert load_params(f) == load_params("m113")
    d["origin"]["k"] = "elsewhere"
    f.write_text(json.dumps(d))
    with pytest.raises(ParameterError, match="origin.k: got 'elsewhere'; allowed: file or "):
        load_params(f)


def test_driver_seat_is_an_optional_validated_key(tmp_path, ref):
    from trackmodel import comfort
    from trackmodel.params import DEFAULT_DRIVER_X
    assert ref.driver_x == 1.5 == DEFAULT_DRIVER_X == comfort.DRIVER_X_M    # today's value
    assert load_params("m113").driver_x == pytest.approx(0.0 + 2.006)       # Chrono: x 0, COM
    assert params_from_dict({"driver_x": -0.4}).driver_x == -0.4
    for bad, msg in (("nan", "driver_x: got nan; allowed: finite (m)"),
                     ('"front"', "driver_x: expected a number, got 'front'")):
        f = tmp_path / "seat.toml"
        f.write_text(f"driver_x = {bad}\n")
        with pytest.raises(ParameterError) as e:
            load_params(f)
        assert str(e.value) == f"{f}: {msg}" and "\n" not in str(e.value)


@pytest.mark.parametrize("text, fragment", [
    ('M_o = 5000.0\n[units]\nM_o = "t"\n', "units.M_o: got 't'; allowed: kg (the model's SI unit"),
    ('[sources]\nM_oo = "typo"\n', "sources.M_oo: unknown parameter"),
    ('[sources]\nM_o = 3\n', "sources.M_o: got 3; allowed: a string"),
    ('sources = "all mine"\n', "sources: got 'all mine'; allowed: a table"),
])
def test_bad_sources_or_units_table_is_one_line(tmp_path, text, fragment):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    with pytest.raises(ParameterError) as e:
        load_params(f)
    msg = str(e.value)
    assert fragment in msg and "\n" not in msg and msg.startswith(str(f))


def test_subset_overrides_defaults(tmp_path, ref):
    f = tmp_path / "v.toml"
    f.write_text("M_o = 5000.0\nk = [1e5, 1e5, 1e5, 1e5, 1e5]\n")
    p = load_params(f)
    assert p.M_o == 5000.0 and p.k == (1e5,) * 5
    assert p.J_o == ref.J_o and p.L == ref.L
    assert p.name == "v"


def test_json_round_trip(tmp_path, ref):
    f = tmp_path / "full.json"
    f.write_text(ref.to_json())
    p = load_params(f)
    assert p == ref
    assert set(json.loads(ref.to_json())) == {"M_o", "J_o", "M_w", "K_w", "D_w", "k", "D", "L",
                                              "bump_travel", "bump_stiffness", "rebound_travel",
                                              "rebound_stiffness", "damper_knee_velocity",
                                              "damper_blowoff_ratio", "driver_x",
                                              "hull_length", "wheel_radius"}


def test_bump_stop_keys_scalar_list_or_none(tmp_path, ref):
    p = ref.replace(bump_travel=0.1, bump_stiffness=[1e6] * 5)
    assert p.bump_travel == (0.1,) * 5 and p.has_bump_stop
    f = tmp_path / "nostop.json"
    f.write_text('{"bump_travel": null}')
    q = load_params(f)
    assert not q.has_bump_stop and json.loads(q.to_json())["bump_travel"] is None
    assert load_params("identified").has_bump_stop      # inherited from the reference set


@pytest.mark.parametrize("changes, fragment", [
    ({"bump_travel": 0.0}, "bump_travel: got 0; allowed: finite and > 0 (m)"),
    ({"bump_travel": -0.1}, "bump_travel: got -0.1; allowed: finite and > 0 (m)"),
    ({"bump_stiffness": [1e6, 1e6, -1, 1e6, 1e6]}, "bump_stiffness[3]: got -1"),
    ({"bump_travel": [0.1, 0.1]}, "bump_travel: expected a list of exactly 5"),
    ({"bump_stiffness": None}, "bump_stiffness: required where bump_travel is set"),
])
def test_bump_stop_validation(ref, changes, fragment):
    with pytest.raises(ParameterError) as e:
        ref.replace(**changes)
    assert fragment in str(e.value)


def test_shipped_set_by_name():
    assert "reference" in tm.params.available_sets()
    assert load_params("reference") == tm.reference_params()
    with pytest.raises(ParameterError, match="no shipped parameter set named 'nope'"):
        load_params("nope")


@pytest.mark.parametrize("changes, field, fragment", [
    ({"M_o": 0.0}, "M_o", "> 0"),
    ({"M_o": -1.0}, "M_o", "> 0"),
    ({"J_o": math.nan}, "J_o", "finite"),
    ({"K_w": [1e6, 1e6, -1e6, 1e6, 1e6]}, "K_w[3]", "> 0"),
    ({"k": [1e5, 1e5, 1e5, 1e5, math.inf]}, "k[5]", "finite"),
    ({"M_w": [60.0] * 4}, "M_w", "exactly 5"),
    ({"D": [1.0, 0.0, 0.0, 0.0, -1.0]}, "D[5]", ">= 0"),
    ({"D_w": [1.0, 0.0, math.nan, 0.0, 1.0]}, "D_w[3]", "finite"),
    ({"L": [1.2, 0.6, 0.6, -0.6, -1.2]}, "L", "strictly decreasing"),
    ({"L": [-1.2, -0.6, 0.0, 0.6, 1.2]}, "L", "strictly decreasing"),
    ({"M_o": "heavy"}, "M_o", "expected a number"),
    ({"Mo": 3000.0}, "Mo", "unknown parameter"),
])
def test_validation_names_field_and_range(changes, field, fragment):
    with pytest.raises(ParameterError) as e:
        params_from_dict(changes)
    msg = str(e.value)
    assert msg.startswith(field) and fragment in msg and "\n" not in msg


def test_damping_zero_allowed(ref):
    p = ref.replace(D=[0.0] * 5, D_w=[0.0] * 5)
    assert p.D == (0.0,) * 5


@pytest.mark.parametrize("text, suffix, fragment", [
    ("{not json", ".json", "not valid JSON"),
    ("M_o = = 3", ".toml", "not valid TOML"),
    ("[1, 2]", ".json", "top level"),
    ("M_o = 1", ".yaml", "must end in .json or .toml"),
])
def test_bad_files(tmp_path, text, suffix, fragment):
    f = tmp_path / f"p{suffix}"
    f.write_text(text)
    with pytest.raises(ParameterError, match=fragment) as e:
        load_params(f)
    assert str(f) in str(e.value)


def test_missing_file(tmp_path):
    with pytest.raises(ParameterError, match="no such parameter file"):
        load_params(tmp_path / "absent.toml")


def test_nan_in_json_file_rejected(tmp_path):
    f = tmp_path / "p.json"
    f.write_text('{"M_o": NaN}')
    with pytest.raises(ParameterError, match="M_o"):
        load_params(f)


def test_the_m113_set_is_chrono_s_m113_converted_as_its_sources_say():
    """The shipped APC: values re-derived here by hand from Project Chrono's M113 numbers and
    published data (not from the file), its stability and its two hull modes against the
    uncoupled closed forms (spring k in series with the track K_w)."""
    import math

    import numpy as np

    from trackmodel import frequency
    p = load_params("m113")
    assert p.name == "m113"
    lever = 0.288                                   # horizontal arm lever [m]
    assert p.k == pytest.approx((2.5e4 / lever**2,) * 5, rel=1e-3)      # 301.4 kN/m
    arm_inertia = 0.77 + 75.26 * (math.hypot(0.288, 0.134) / 2) ** 2     # about the pivot
    assert p.M_w == pytest.approx((35.56 + arm_inertia / lever**2,) * 5, abs=0.05)
    assert p.M_o == pytest.approx((12300 - 10 * p.M_w[0]) / 2, abs=0.5)
    assert p.J_o == pytest.approx(p.M_o * 27287.61 / 7819.24, rel=1e-3)
    chrono_x = (-0.655, -1.322, -1.989, -2.656, -3.322)
    assert p.L == pytest.approx(tuple(x + 2.006 for x in chrono_x), abs=1e-9)
    assert p.L[0] + p.L[4] == pytest.approx(0.035)            # not symmetric, as the source
    assert all(d > 0 for d in p.D)                            # a damper at every station
    assert p.D[0] == p.D[1] == p.D[4] > p.D[2] == p.D[3] == pytest.approx(5e2 / lever**2, 1e-3)
    m = frequency.modes(p)
    assert np.all(np.real(m["eigenvalues"]) < 0)              # stable
    ks = 1 / (1 / p.k[0] + 1 / p.K_w[0])
    f_bounce = math.sqrt(5 * ks / p.M_o) / (2 * math.pi)
    f_pitch = math.sqrt(ks * sum(x * x for x in p.L) / p.J_o) / (2 * math.pi)
    t = frequency.mode_table(p).set_index("label")
    assert t.loc["bounce", "f_n_Hz"] == pytest.approx(f_bounce, rel=0.02)
    assert t.loc["pitch", "f_n_Hz"] == pytest.approx(f_pitch, rel=0.02)


def test_cli_params_json_says_value_unit_source_and_origin(tmp_path, capsys):
    from trackmodel.cli import main
    f = tmp_path / "mine.toml"
    f.write_text('M_o = 3700.0\n[sources]\nM_o = "weighed"\n')      # equal to the reference's
    assert main(["params", "--params", str(f), "--json"]) == 0
    d = json.loads(capsys.readouterr().out, parse_constant=lambda c: pytest.fail(c))
    assert d["M_o"] == 3700.0 and d["sources"]["M_o"] == "weighed"      # the file's own note
    assert d["origin"]["M_o"] == "file" and d["origin"]["driver_x"] == "reference"
    assert d["units"]["driver_x"] == "m" and d["driver_x"] == 1.5
    f.write_text("driver_x = inf\n")
    assert main(["params", "--params", str(f), "--json"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err == f"trackmodel: error: {f}: driver_x: got inf; allowed: finite (m)\n"


def test_geometry_keys_default_to_the_reference_sets_values(ref):
    """The pages' fixed geometry is a parameter: the reference set's values are today's
    constants, so the reference book does not change; the M113 has its own."""
    from trackmodel.frequency import HULL_HALF_LENGTH_M
    from trackmodel.inputs import ROAD_WHEEL_RADIUS_M
    from trackmodel.params import DEFAULT_HULL_LENGTH, DEFAULT_WHEEL_RADIUS, VehicleParams
    assert ref.hull_length == DEFAULT_HULL_LENGTH == 2 * HULL_HALF_LENGTH_M
    assert ref.wheel_radius == DEFAULT_WHEEL_RADIUS == ROAD_WHEEL_RADIUS_M
    bare = VehicleParams(**ref.to_dict())         # built without them: the same defaults
    assert (bare.driver_x, bare.hull_length, bare.wheel_radius) == (1.5, 4.4, 0.305)
    m = load_params("m113")
    assert m.hull_length == pytest.approx(191.5 * 0.0254, abs=1e-3) and m.wheel_radius == 0.305
    for key in ("hull_length", "wheel_radius"):
        with pytest.raises(ParameterError, match=f"{key}: got 0; allowed: finite and > 0"):
            params_from_dict({key: 0.0})


@pytest.mark.parametrize("change, fragment", [
    ({"damper_knee_velocity": -1.0, "damper_blowoff_ratio": 0.3},
     "damper_knee_velocity: got -1"),
    ({"damper_knee_velocity": 1.0, "damper_blowoff_ratio": 1.5}, "damper_blowoff_ratio: got 1.5"),
    ({"damper_knee_velocity": 1.0, "damper_blowoff_ratio": [0.3, 0.3, -0.1, 0.3, 0.3]},
     "damper_blowoff_ratio[3]: got -0.1"),
    ({"rebound_travel": 0.1}, "rebound_stiffness: required where rebound_travel is set"),
    ({"damper_knee_velocity": 1.0}, "damper_blowoff_ratio: required where damper_knee_velocity"),
    ({"damper_knee_velocity": 0.0, "damper_blowoff_ratio": 0.3}, "damper_knee_velocity: got 0"),
    ({"rebound_travel": 0.0, "rebound_stiffness": 1e6}, "rebound_travel: got 0"),
])
def test_stops_and_damper_limits_bad_input_is_one_line(ref, change, fragment):
    with pytest.raises(ParameterError) as exc:
        ref.replace(**change)
    msg = str(exc.value)
    assert msg.startswith(fragment) and "\n" not in msg and "allowed:" in msg


def test_damper_limit_ratio_bounds_are_allowed(ref):
    for r in (0.0, 1.0):        # a flat force beyond the knee; no limit at all
        p = ref.replace(damper_knee_velocity=0.5, damper_blowoff_ratio=r)
        assert p.damper_blowoff_ratio == (r,) * 5 and p.has_damper_limit
    assert not ref.has_damper_limit and not ref.has_rebound_stop


@pytest.mark.parametrize("changes", [
    {"driver_x": 1.2}, {"wheel_radius": 0.3}, {"hull_length": 5.0},
    {"rebound_travel": (0.12,) * 5, "rebound_stiffness": (2e6,) * 5},
    {"damper_knee_velocity": (1.0,) * 5, "damper_blowoff_ratio": (0.3,) * 5},
    {"bump_travel": (0.2,) * 5, "bump_stiffness": (3e6,) * 5}])
def test_digest_covers_every_key(ref, changes):
    """A set that differs from the reference in an optional key only (its stops, damper
    limits or driver seat) is another vehicle: another digest, so the pages that tell the
    article's vehicle by its digest (the priors, the AMCP page) do not take it for it."""
    from trackmodel.priors import default_priors
    other = ref.replace(**changes)
    assert other.digest() != ref.digest()
    assert default_priors(other) == "relative" and default_priors(ref) == "reference"
    assert ref.replace(name="renamed").digest() == ref.digest()        # the name is no value
    assert params_from_dict(json.loads(other.to_json())).digest() == other.digest()
