"""The command line: outputs, and one-line errors with exit status 2 that write nothing.

The tests taking the ``cli`` fixture (``conftest.py``) run each case in this process
(``trackmodel.cli.main``, the fast set) and, in ``make test``, again as a subprocess; the others
run the console entry point as a subprocess (``test_version`` and ``test_closed_pipe_is_quiet``
keep one in the fast set).
"""
import json
import subprocess
import sys

import pytest

import trackmodel as tm
from trackmodel.cli import main


def run(*args):
    """Run the console entry point in a subprocess (as a user would); see also ``cli``."""
    p = subprocess.run([sys.executable, "-m", "trackmodel.cli", *args], capture_output=True,
                       text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def test_params_json_round_trip(cli, tmp_path):
    rc, out, err = cli("params", "--json")
    assert rc == 0
    d = json.loads(out)
    assert {k: d[k] for k in d["origin"]} == tm.reference_params().to_dict(include_optional=True)
    unset = {k for k, v in d["origin"].items() if v != "file"}
    assert unset == {"rebound_travel", "rebound_stiffness", "damper_knee_velocity",
                     "damper_blowoff_ratio"} and all(d[k] is None for k in unset)
    assert d["units"]["M_o"] == "kg"
    d["M_o"] = 4000.0
    f = tmp_path / "edited.json"
    f.write_text(json.dumps(d))
    rc, out, _ = cli("params", "--params", str(f), "--json")
    assert rc == 0 and json.loads(out)["M_o"] == 4000.0
    assert json.loads(out)["sources"]["M_o"].startswith("Half sprung mass")   # the file's own


@pytest.mark.slow
def test_run_hill_json_agrees_with_the_api(ref):
    rc, out, err = run("run", "hill", "--speed", "25", "--json")
    assert rc == 0, err
    d = json.loads(out)
    for key in ("speed_kmh", "hull_accel_min", "hull_accel_max", "settling_time"):
        assert key in d
    e = tm.simulate(ref, tm.hill(), 25 / 3.6).extrema("y_o_ddot")
    assert d["hull_accel_max"] == pytest.approx(e["max"][0], rel=1e-9)
    assert d["speed_kmh"] == 25.0


@pytest.mark.slow
def test_run_out_writes_timeseries_and_metrics(tmp_path):
    out = tmp_path / "o"
    rc, _, err = run("run", "terrain", "--speed", "10", "--out", str(out))
    assert rc == 0, err
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header[0] == "t" and header[1:] == list(tm.OUTPUT_NAMES)
    m = json.loads((out / "metrics.json").read_text())
    assert m["kind"] == "terrain" and m["speed_kmh"] == 10.0
    assert m["wheels"]["checked"] and m["wheels"]["model"] == "linear"  # written, not only printed
    assert sorted(p.name for p in out.iterdir()) == ["metrics.json", "timeseries.csv"]


@pytest.mark.slow
def test_hill_geometry_options_reach_the_model(ref):
    rc, out, err = run("run", "hill", "--speed", "25", "--beta-deg", "45", "--json")
    assert rc == 0, err
    e = tm.simulate(ref, tm.hill(beta_deg=45), 25 / 3.6).extrema("y_o_ddot")
    assert json.loads(out)["hull_accel_min"] == pytest.approx(e["min"][0], rel=1e-9)
    rc, _, err = run("run", "hill", "--speed", "25", "--beta-deg", "45", "--x3", "0.2")
    assert rc == 2 and "x3 or beta_deg" in err


@pytest.mark.slow
def test_amcp_model_option():
    rc, out, err = run("run", "hill", "--speed", "10", "--model", "amcp", "--json")
    assert rc == 0, err
    assert json.loads(out)["model"] == "amcp"


@pytest.mark.slow
def test_standard_inputs_run():
    for kind in ("step", "initial"):
        rc, out, err = run("run", kind, "--json")
        assert rc == 0, err
        assert json.loads(out)["kind"] == kind


def _strict(text):
    """Parse JSON refusing NaN, Infinity and -Infinity (which Python's json accepts)."""
    def refuse(name):
        raise AssertionError(f"not strict JSON: {name}")
    return json.loads(text, parse_constant=refuse)


@pytest.mark.slow
def test_critical_speed_json():
    rc, out, err = run("critical-speed", "hill", "--limit-g", "3.2", "--json")
    assert rc == 0, err
    d = _strict(out)
    lo, hi = d["bracket_kmh"]
    c = d["critical_speed_kmh"]
    assert c["censored"] is None and c["bound"] is None and lo <= c["value"] <= hi


@pytest.mark.slow
def test_critical_speed_not_reached_is_strict_json_with_a_bound():
    # 50 g: the block's peak grows about linearly with speed (4.4 g at 40 km/h, Table 1 of
    # the reference set), so it stays far below 50 g up to 100 km/h, the default search's top;
    # JSON says so with null and a flag, not Infinity
    rc, out, err = run("critical-speed", "hill", "--limit-g", "50", "--json")
    assert rc == 0, err
    d = _strict(out)
    assert d["critical_speed_kmh"] == {"value": None, "bound": 100.0, "censored": "above"}
    assert d["bracket_kmh"] is None
    rc, out, err = run("critical-speed", "hill", "--limit-g", "50")
    assert rc == 0 and "not reached up to 100 km/h" in out


@pytest.mark.slow
def test_critical_speed_already_reached_at_the_lowest_speed():
    # 0.01 g is exceeded at once (the block's corners give several g even at 1 km/h)
    rc, out, err = run("critical-speed", "hill", "--limit-g", "0.01", "--json")
    assert rc == 0, err
    d = _strict(out)
    assert d["critical_speed_kmh"]["censored"] == "below"
    assert d["critical_speed_kmh"]["bound"] == pytest.approx(1.0)
    rc, out, _ = run("critical-speed", "hill", "--limit-g", "0.01")
    assert "at or below 1 km/h (the lowest speed searched)" in out


@pytest.mark.slow
def test_run_hill_reports_lift_off_and_bump_stops(ref):
    from trackmodel.validity import check_response

    rc, out, err = run("run", "hill", "--speed", "25", "--json")
    assert rc == 0, err
    w = _strict(out)["wheels"]
    rep = check_response(tm.simulate(ref, tm.hill(), 25 / 3.6))      # the library's own check
    assert w["checked"] and w["model"] == "linear"
    assert w["lift_off"] == bool(rep.lift_off[0].any())
    assert w["lift_off_stations"] == [i + 1 for i in range(5) if rep.lift_off[0, i]]
    assert w["bump_stop"] == bool(rep.bump_stop[0].any())
    rc, out, _ = run("run", "hill", "--speed", "25")
    line = out.splitlines()[-1]
    assert line.startswith("wheels (linear model): ")
    assert ("lift off" in line or "lifts off" in line) == w["lift_off"]
    assert ("no bump stop is hit" in line) == (not w["bump_stop"])


@pytest.mark.slow
def test_run_hill_contact_reports_the_bump_stop_hits(ref):
    rc, out, err = run("run", "hill", "--speed", "25", "--contact", "unilateral", "--json")
    assert rc == 0, err
    d = _strict(out)
    w = d["wheels"]
    assert w["model"] == "unilateral" and w["lift_off"] == d["lift_off"]
    assert w["bump_stop_stations"] == [i + 1 for i, n in enumerate(d["bump_stop_hits"]) if n]


@pytest.mark.parametrize("args, fragment", [
    (["run", "hill", "--speed", "0"], "speed"),
    (["run", "hill", "--speed", "-5"], "speed"),
    (["run", "hill", "--speed", "nan"], "speed"),
    (["run", "hill", "--speed", "151"], "speed"),
    (["run", "hill", "--speed", "fast"], "speed"),
    (["run", "hill"], "--speed"),
    (["run", "bump", "--speed", "10"], "invalid choice"),
    (["params", "--params", "/nonexistent/p.toml"], "no such parameter file"),
    (["run", "hill", "--speed", "10", "--params", "nope"], "no shipped parameter set"),
    (["run", "terrain", "--speed", "10", "--terrain", "/nonexistent.csv"], "no such terrain"),
    (["critical-speed", "hill", "--limit-g", "-1"], "--limit-g"),
])
def test_errors_are_one_line_exit_2(cli, tmp_path, args, fragment):
    out = tmp_path / "never"
    rc, stdout, err = cli(*args, *(["--out", str(out)] if args[0] == "run" else []))
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], err
    assert "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("content, suffix, fragment", [
    ('{"M_o": 3700', ".json", "not valid JSON"),
    ('{"M_o": NaN}', ".json", "M_o"),
    ('{"Mo": 1}', ".json", "unknown parameter"),
    ('{"M_w": [1, 2, 3]}', ".json", "exactly 5"),
    ('{"K_w": [1e6, 1e6, 0, 1e6, 1e6]}', ".json", "K_w[3]"),
    ('{"L": [1, 2, 3, 4, 5]}', ".json", "strictly decreasing"),
    ('D = [0, 0, 0, 0, 0]\nD_w = [0, 0, 0, 0, 0]\n', ".toml", "not asymptotically stable"),
])
def test_bad_parameter_files(cli, tmp_path, content, suffix, fragment):
    f = tmp_path / f"bad{suffix}"
    f.write_text(content)
    out = tmp_path / "never"
    rc, _, err = cli("run", "hill", "--speed", "10", "--params", str(f), "--out", str(out))
    assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists()


@pytest.mark.parametrize("content, fragment", [
    ("x_m,height\n0,0\n1,0\n2,0\n3,0\n", "missing column z_m"),
    ("x_m,z_m\n0,0\n1,0\n1,0.1\n3,0\n", "strictly increasing"),
    ("x_m,z_m\n0,0\n1,nan\n2,0\n3,0\n", "non-finite"),
    ("x_m,z_m\n0,0\n1,0\n2,0\n", "at least 4 points"),
])
def test_bad_terrain_files(cli, tmp_path, content, fragment):
    f = tmp_path / "t.csv"
    f.write_text(content)
    rc, _, err = cli("run", "terrain", "--speed", "10", "--terrain", str(f))
    assert rc == 2 and fragment in err, err


def test_main_returns_status_in_process(capsys):
    assert main(["run", "hill", "--speed", "0"]) == 2
    assert "speed" in capsys.readouterr().err


# -- the rough edges a new user hits (issue 9) ----------------------------------------------------
def test_version():
    rc, out, _ = run("--version")
    assert rc == 0 and out.startswith("trackmodel ") and tm.__version__ in out


def test_params_option_has_help(cli):
    for cmd in ("params", "run", "critical-speed"):
        rc, out, _ = cli(cmd, "--help")
        assert rc == 0 and "shipped name" in out, cmd


def test_closed_pipe_is_quiet():
    """`trackmodel params --json | head -1` ends quietly (no BrokenPipeError traceback)."""
    p = subprocess.run(f"{sys.executable} -m trackmodel.cli params --json | head -1",
                       shell=True, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0 and p.stdout.strip() == "{"
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr


@pytest.mark.slow
def test_outputs_follow_the_umask(tmp_path):
    import os
    import stat

    out = tmp_path / "o"
    p = subprocess.run(f"umask 022 && {sys.executable} -m trackmodel.cli run step --out {out}",
                       shell=True, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    for f in ("timeseries.csv", "metrics.json"):
        assert stat.S_IMODE(os.stat(out / f).st_mode) == 0o644, f


def test_no_doubled_prefix_in_errors(cli):
    rc, _, err = cli("params", "--params", "no_such_set")
    assert rc == 2 and err.count("params:") <= 1 and len(err.strip().splitlines()) == 1


# -- the contact model (issue 11) ------------------------------------------------------------
@pytest.mark.slow
def test_run_hill_contact_json_has_the_contact_keys(ref):
    rc, out, err = run("run", "hill", "--speed", "25", "--contact", "unilateral", "--json")
    assert rc == 0, err
    d = json.loads(out)
    for key in ("hull_accel_min", "hull_accel_max", "t_hull_accel_min", "t_hull_accel_max",
                "settling_time", "contact", "lift_off", "airborne_s", "bump_stop_hits"):
        assert key in d
    assert d["contact"] == "unilateral" and len(d["airborne_s"]) == 5
    r = tm.simulate(ref, tm.hill(), 25 / 3.6, model="unilateral")
    assert d["lift_off"] == bool(r.lift_off[0])
    assert d["airborne_s"] == pytest.approx(list(r.airborne_s[0]), abs=1e-12)
    assert d["hull_accel_max"] == pytest.approx(r.extrema("y_o_ddot")["max"][0], rel=1e-12)


@pytest.mark.slow
def test_run_linear_stays_the_default():
    rc, out, _ = run("run", "hill", "--speed", "10", "--json")
    assert rc == 0 and "contact" not in json.loads(out)


@pytest.mark.slow
def test_run_envelope_changes_the_road_not_the_model(ref):
    rc, out, err = run("run", "hill", "--speed", "25", "--envelope", "0.305", "--json")
    assert rc == 0, err
    d = json.loads(out)
    e = tm.simulate(ref, tm.hill().envelope(0.305), 25 / 3.6).extrema("y_o_ddot")
    assert d["wheel_path"] == "envelope"
    assert d["hull_accel_max"] == pytest.approx(e["max"][0], rel=1e-9)


@pytest.mark.parametrize("args, fragment", [
    (("run", "hill", "--speed", "10", "--envelope", "-0.3"), "envelope: got -0.3"),
    (("run", "hill", "--speed", "10", "--contact", "unilateral", "--bridging", "5"),
     "bridging: got 5 m; allowed: 0 < span <= 2.4 m"),
    (("critical-speed", "hill", "--contact", "unilateral", "--bridging", "0"),
     "bridging: got 0.0; allowed: finite and > 0"),
    (("run", "hill", "--speed", "10", "--contact", "sticky"), "--contact"),
    (("run", "step", "--contact", "unilateral"), "apply to hill and terrain"),
])
def test_contact_bad_input_one_line_exit_2(cli, args, fragment):
    rc, out, err = cli(*args)
    assert rc == 2 and out == ""
    assert fragment in err and err.count("\n") == 1


def test_bump_travel_not_positive_is_rejected(cli, tmp_path):
    f = tmp_path / "stop.json"
    f.write_text('{"bump_travel": 0}')
    rc, out, err = cli("run", "hill", "--speed", "10", "--contact", "unilateral",
                       "--params", str(f))
    assert rc == 2 and out == ""
    assert "bump_travel: got 0; allowed: finite and > 0 (m)" in err and err.count("\n") == 1
    rc, out, _ = cli("params", "--json")
    d = json.loads(out)
    assert d["bump_travel"] == [0.2] * 5 and d["bump_stiffness"] == [1.1e6] * 5


# -- compare_models reuses the linear case a page has already run -----------------------------
def test_compare_models_reuses_the_linear_case_unchanged(monkeypatch):
    from trackmodel import pipeline
    res = pipeline.run_case("hill", 25.0)
    fresh = pipeline.run_case("hill", 25.0).metrics       # an independent run of the same case
    calls = []
    real = pipeline.run_case

    def counting(*args, **kw):
        calls.append(kw.get("contact"))
        return real(*args, **kw)

    monkeypatch.setattr(pipeline, "run_case", counting)
    # the other variants are not what this test is about: skip their (slow) runs
    monkeypatch.setattr(pipeline, "MODEL_VARIANTS", {"linear": {"contact": "linear"}})
    out = pipeline.compare_models("hill", 25.0, linear=res)
    assert calls == [] and out["linear"] == fresh
    out["linear"]["hull_accel_max"] = 0.0                  # a copy: the case's metrics stay
    assert res.metrics["hull_accel_max"] == fresh["hull_accel_max"]


@pytest.mark.parametrize("case", [
    lambda p: p.run_case("hill", 30.0),                                    # another speed
    lambda p: p.run_case("hill", 25.0, hill_kw={"beta_deg": 45.0}),        # another road
    lambda p: p.run_case("hill", 25.0, "identified"),                      # another set
    lambda p: p.run_case("hill", 25.0, dt=2e-3),                           # another grid
    lambda p: p.run_case("hill", 25.0, envelope=0.305),                    # another wheel path
])
def test_compare_models_refuses_a_case_that_is_not_its_linear_variant(case):
    from trackmodel import pipeline
    with pytest.raises(tm.InputError, match="linear: got a case") as e:
        pipeline.compare_models("hill", 25.0, linear=case(pipeline))
    assert "\n" not in str(e.value)


def test_run_contact_json_counts_the_damper_limit_and_rebound_stop_hits(cli, tmp_path):
    """Issue 20: a set with a damper knee and a rebound stop; the JSON counts their
    engagements per station (a set without them: zeros, the same keys)."""
    f = tmp_path / "limited.toml"
    f.write_text("damper_knee_velocity = 1.0\ndamper_blowoff_ratio = 0.2\n"
                 "rebound_travel = 0.05\nrebound_stiffness = 1.1e6\n")
    rc, out, err = cli("run", "hill", "--speed", "25", "--contact", "unilateral", "--json",
                       "--params", str(f))
    assert rc == 0, err
    d = _strict(out)
    for key in ("damper_limit_hits", "rebound_stop_hits"):
        assert len(d[key]) == 5 and all(isinstance(n, int) for n in d[key])
    # the reference set's dampers are at stations 1 and 5 only: only they can pass a knee
    assert d["damper_limit_hits"][0] > 0 and d["damper_limit_hits"][1:4] == [0, 0, 0]
    assert sum(d["rebound_stop_hits"]) > 0


@pytest.mark.parametrize("text, fragment", [
    ("damper_knee_velocity = -1.0\ndamper_blowoff_ratio = 0.2\n", "damper_knee_velocity: got -1"),
    ("damper_knee_velocity = 1.0\ndamper_blowoff_ratio = 1.2\n", "damper_blowoff_ratio: got 1.2"),
    ("rebound_travel = 0.1\n", "rebound_stiffness: required where rebound_travel is set"),
])
def test_run_contact_bad_limits_one_line_exit_2(cli, tmp_path, text, fragment):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    out_file = tmp_path / "out.json"
    rc, out, err = cli("run", "hill", "--speed", "25", "--contact", "unilateral",
                       "--params", str(f), "--out", str(out_file))
    assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1
    assert not out_file.exists() and list(tmp_path.iterdir()) == [f]
