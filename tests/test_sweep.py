"""The streaming sweep: the same extrema as the existing exact path (``trackmodel run``,
``Response.extrema``, ``validity.check_response``), and the same bytes on any engine.

Expected values come from the full-history solver path that the rest of the suite checks
against ``solve_ivp`` (tests/test_solver.py); the streaming reduction must reproduce it.
"""
import os
import subprocess
import sys

import numpy as np
import pytest

import trackmodel as tm
from trackmodel import validity
from trackmodel.parallel import HTTP_ADDRESS
from trackmodel.pipeline import run_case
from trackmodel.solver import _stream
from trackmodel.sweep import sweep
from trackmodel.timeresp import Reduction
from trackmodel.validity import SWEEP_REDUCTION, sweep_table


def table(speeds_mps, **kw):
    """The ``trackmodel sweep`` table of the reference set on the hill."""
    return sweep_table(sweep(None, tm.hill(), speeds_mps, reduce=SWEEP_REDUCTION, **kw), None)

KMH = np.array([1.0, 3.0, 17.5, 40.0, 97.0])


def cli(*args, env=None):
    """Run the console entry point in a subprocess (no scheduler from the caller's shell)."""
    e = {k: v for k, v in os.environ.items() if k != "DASK_SCHEDULER_ADDRESS"}
    e.update(env or {})
    p = subprocess.run([sys.executable, "-m", "trackmodel.cli", *args], capture_output=True,
                       text=True, timeout=300, env=e)
    return p.returncode, p.stdout, p.stderr


def test_sweep_extrema_equal_trackmodel_run():
    df = table(KMH / 3.6, chunk=2)    # chunks mix speeds of different run lengths
    for v, row in zip(KMH, df.itertuples()):
        m = run_case("hill", speed_kmh=v).metrics
        for key in ("hull_accel_min", "hull_accel_max", "t_hull_accel_min", "t_hull_accel_max"):
            assert getattr(row, key) == pytest.approx(m[key], rel=1e-12, abs=1e-12), (v, key)


def test_sweep_contact_margins_equal_check_response(ref):
    df = table(KMH / 3.6)
    static = tm.static_equilibrium(ref)["track_load_N"]
    for v, row in zip(KMH, df.itertuples()):
        r = tm.simulate(ref, tm.hill(), v / 3.6,
                        outputs=validity.VALIDITY_OUTPUTS + ("y_o_ddot",))
        rep = validity.check_response(r)
        assert row.t_end_s == pytest.approx(r.t[-1])
        assert row.min_track_force_N == pytest.approx(rep.min_force_N.min(), rel=1e-12)
        assert row.min_force_station == np.argmin(rep.min_force_N[0]) + 1
        assert row.force_margin == pytest.approx((rep.min_force_N[0] / static).min(), rel=1e-12)
        y = r["y_o_ddot"][0]
        assert row.hull_accel_rms == pytest.approx(np.sqrt(np.mean(y * y)), rel=1e-12)


@pytest.mark.parametrize("road", ["terrain", "mixed", "step"])
def test_streaming_reduce_equals_full_response(ref, road):
    soft = ref.replace(k=[80e3] * 5, D=[12e3, 0, 0, 0, 12e3])
    if road == "terrain":
        kw = dict(params=ref, road=tm.reference_terrain(spacing=0.05),
                  speed_mps=np.array([12.0, 30.0, 55.0]) / 3.6, t_end=3.0, dt=2e-3)
    elif road == "mixed":     # different parameter sets per case (not shared modal data)
        kw = dict(params=[ref, soft, soft, ref], road=tm.hill(),
                  speed_mps=np.array([5.0, 12.0, 33.0, 70.0]) / 3.6, t_end=3.0)
    else:
        kw = dict(params=[ref, soft], road=tm.step_input(0.05), t_end=2.0)
    outs = ("y_o_ddot", "theta_ddot", "defl_1")
    full = tm.simulate(**kw, outputs=list(outs) + ["P_tot_3"])
    # the streaming path of trackmodel.sweep.sweep (private: it also takes time histories)
    red = _stream(kw["params"], kw["road"], kw.get("speed_mps"),
                  Reduction(extrema=outs, minima=("P_tot_3",), rms=("theta_ddot",)),
                  t_end=kw["t_end"], dt=kw.get("dt", 1e-3), chunk=3)
    for nm in outs:
        e = full.extrema(nm)
        for key in ("max", "min", "t_max", "t_min"):
            np.testing.assert_allclose(red["extrema"][nm][key], e[key], rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(red["extrema"]["P_tot_3"]["min"], full["P_tot_3"].min(axis=1),
                               rtol=1e-12)
    y = full["theta_ddot"]
    np.testing.assert_allclose(red["rms"]["theta_ddot"], np.sqrt((y * y).mean(axis=1)),
                               rtol=1e-12)


def test_contact_sweep_equals_its_responses(ref):
    """The one sweep runs the contact model too: per case the extrema, RMS and event counts of
    that case's own Response (grouped by speed: each group one run of its slowest length)."""
    V = np.array([8.0, 25.0, 40.0]) / 3.6
    red = Reduction(extrema=("y_o_ddot",), rms=("y_o_ddot",))
    r = sweep(ref, tm.hill(), V[::-1], model="unilateral", reduce=red, settle=1.5,
              max_ratio=np.inf)
    span = tm.hill().x[-1] + ref.L[0] - ref.L[-1]
    resp = tm.simulate(ref, tm.hill(), V, model="unilateral", t_end=span / V[0] + 1.5,
                       outputs=["y_o_ddot"])
    e = resp.extrema("y_o_ddot")
    for key in ("max", "min", "t_max", "t_min"):
        np.testing.assert_array_equal(r["extrema"]["y_o_ddot"][key], e[key][::-1])
    np.testing.assert_array_equal(r["n_switches"], resp.n_switches[::-1])
    np.testing.assert_array_equal(r["airborne_s"], resp.airborne_s[::-1])
    assert r["n_switches"].min() > 0 and r["t_end"].tolist() == [span / V[0] + 1.5] * 3
    y = resp["y_o_ddot"]
    np.testing.assert_allclose(r["rms"]["y_o_ddot"], np.sqrt((y * y).mean(axis=1))[::-1],
                               rtol=1e-12)


def test_linear_sweep_counts_no_events_and_takes_a_reducer(ref):
    V = np.array([10.0, 30.0]) / 3.6
    r = sweep(ref, tm.hill(), V)
    assert r["n_switches"].tolist() == [0, 0] and not r["lift_off"].any()
    assert r["bump_stop_hits"].shape == (2, 5) and not r["bump_stop_hits"].any()
    peak = sweep(ref, tm.hill(), V, reduce=lambda resp: resp["y_o_ddot"].max(axis=1),
                 outputs=["y_o_ddot"], settle=2.0)
    span = tm.hill().x[-1] + ref.L[0] - ref.L[-1]
    full = tm.simulate(ref, tm.hill(), V[0], t_end=span / V[0] + 2.0, outputs=["y_o_ddot"])
    assert peak.shape == (2,) and peak[0] == full["y_o_ddot"][0].max()


@pytest.mark.parametrize("kw, fragment", [
    ({"model": "rigid"}, "model: got 'rigid'"),
    ({"settle": -1.0}, "settle: got -1"),
    ({"max_ratio": 0.5}, "max_ratio: got 0.5"),
])
def test_sweep_bad_input_is_one_line(ref, kw, fragment):
    with pytest.raises(ValueError) as e:
        sweep(ref, tm.hill(), [10.0], **kw)
    assert fragment in str(e.value) and "\n" not in str(e.value)


def test_chunk_size_changes_nothing_but_round_off():
    a = table(np.linspace(4, 60, 9) / 3.6, chunk=4)
    b = table(np.linspace(4, 60, 9) / 3.6, chunk=9)
    for c in a.columns:
        np.testing.assert_allclose(a[c], b[c], rtol=1e-12, atol=1e-12)


@pytest.mark.slow
def test_sweep_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path):
    out = tmp_path / "s.csv"
    cases = ((["--speed-min", "0"], "--speed-min"), (["--speed-max", "151"], "--speed-max"),
             (["--n", "0"], "--n"), (["--speed-min", "50", "--speed-max", "20"], "--speed-min"),
             (["--workers", "0"], "--workers"), (["--params", "nope.toml"], "nope"))
    for args, word in cases:
        rc, so, se = cli("sweep", "hill", *args, "--out", str(out), "--quiet")
        assert rc == 2 and word in se and len(se.strip().splitlines()) == 1, (args, se)
        assert not out.exists()


@pytest.mark.slow
def test_sweep_on_a_dask_cluster_is_bit_for_bit_the_single_process_run(tmp_path):
    distributed = pytest.importorskip("distributed")
    args = ["sweep", "hill", "--speed-min", "2", "--speed-max", "80", "--n", "24",
            "--chunk", "5", "--quiet"]
    rc, _, err = cli(*args, "--out", str(tmp_path / "single.csv"))
    assert rc == 0, err
    single = (tmp_path / "single.csv").read_bytes()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=HTTP_ADDRESS) as cluster:
        addr = cluster.scheduler_address
        assert addr.startswith("tcp://127.0.0.1:")
        rc, _, err = cli(*args, "--scheduler", addr, "--out", str(tmp_path / "dask.csv"))
        assert rc == 0, err
        rc, _, err = cli(*args, "--out", str(tmp_path / "env.csv"),
                         env={"DASK_SCHEDULER_ADDRESS": addr})
        assert rc == 0, err
        with distributed.Client(addr) as client:   # the work really reached both workers
            assert len(client.scheduler_info()["workers"]) == 2
    rc, _, err = cli(*args, "--workers", "2", "--out", str(tmp_path / "local.csv"))
    assert rc == 0, err
    assert (tmp_path / "dask.csv").read_bytes() == single
    assert (tmp_path / "env.csv").read_bytes() == single
    assert (tmp_path / "local.csv").read_bytes() == single
    lines = single.decode().splitlines()
    assert lines[0].startswith("speed_kmh,hull_accel_min,t_hull_accel_min,hull_accel_max")
    assert len(lines) == 25


@pytest.mark.slow
def test_design_map_on_a_dask_cluster_equals_the_single_process_map():
    distributed = pytest.importorskip("distributed")
    from trackmodel import design

    k, D = [70e3, 250e3], [8e3, 30e3]
    kw = dict(quantity="critical_speed", road="hill", progress=False, design_point=None,
              chunk_size=1, v_max=60 / 3.6, n_sweep=4)
    serial = design.design_map(k, D, **kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=HTTP_ADDRESS) as cluster:
        on_dask = design.design_map(k, D, scheduler=cluster.scheduler_address, **kw)
    np.testing.assert_array_equal(on_dask.speed_mps, serial.speed_mps)
    np.testing.assert_array_equal(on_dask.sweep_value, serial.sweep_value)


@pytest.mark.slow
def test_contact_sweep_gives_the_extrema_of_run(tmp_path):
    """`sweep --contact unilateral` = `run --contact unilateral` (the same exact contact solve)."""
    import json as _json
    import subprocess as _sp
    import sys as _sys

    import pandas as _pd

    out = tmp_path / "c.csv"
    p = _sp.run([_sys.executable, "-m", "trackmodel.cli", "sweep", "hill", "--speed-min", "10",
                 "--speed-max", "25", "--n", "2", "--contact", "unilateral", "--out", str(out),
                 "--quiet"], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    df = _pd.read_csv(out)
    for v, row in zip((10, 25), df.itertuples()):
        r = _sp.run([_sys.executable, "-m", "trackmodel.cli", "run", "hill", "--speed", str(v),
                     "--contact", "unilateral", "--json"], capture_output=True, text=True,
                    timeout=600)
        m = _json.loads(r.stdout)
        assert row.hull_accel_max == pytest.approx(m["hull_accel_max"], rel=1e-9, abs=1e-9)
        assert row.hull_accel_min == pytest.approx(m["hull_accel_min"], rel=1e-9, abs=1e-9)
        assert row.lift_off == 1
