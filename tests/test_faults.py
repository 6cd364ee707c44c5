"""Faults of the machine around the model (issue 22): nothing lost, one line, exit status 2.

* outputs that cannot be written are refused before any work, and a write that fails midway
  leaves nothing half-written;
* an unreachable scheduler is reported within seconds; a worker killed during a sweep changes
  nothing; a cluster without workers fails in one line and writes nothing;
* a cell that hangs is reported like a cell that raises (notebook, speed, cell, the limit);
* the book's runs carry a manifest of their outputs, checked before the book is built.

A case refused before any work runs in this process in the fast set and again as a subprocess in
``make test`` (the ``cli``, ``notebook_step`` and ``book_step`` fixtures, ``tests/cli_runner.py``).
"""
from __future__ import annotations

import contextlib
import errno
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from cli_runner import IN_PROCESS, run_main, run_subprocess
from notebook_runner import RUNNER, needs_kernel, notebook
from notebook_runner import run as run_notebook

from trackmodel import _tools
from trackmodel.cli import main

ROOT = Path(__file__).resolve().parent.parent
BUILDER = ROOT / "scripts" / "build_book.py"


def cli_subprocess(*args, timeout=120):
    p = subprocess.run([sys.executable, "-m", "trackmodel.cli", *args], capture_output=True,
                       text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def one_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    return lines[0]


@pytest.fixture(params=IN_PROCESS)
def notebook_step(request, capfd):
    """``scripts/run_notebook.py ARGS`` -> (exit status, stdout, stderr), in this process or as
    a subprocess (``cli_runner.IN_PROCESS``); for runs refused before any work."""
    def run(*args, timeout=120):
        if request.param == "in-process":
            import run_notebook as runner
            return run_main(runner.main, args, capfd)
        return run_subprocess([sys.executable, str(RUNNER)], args, timeout, cwd=ROOT)
    return run


@pytest.fixture(params=IN_PROCESS)
def book_step(request, capfd):
    """``scripts/build_book.py ARGS`` -> (exit status, stdout, stderr), in this process or as a
    subprocess (``cli_runner.IN_PROCESS``)."""
    def run(*args, timeout=300):
        if request.param == "in-process":
            import build_book
            return run_main(build_book.main, args, capfd)
        return run_subprocess([sys.executable, str(BUILDER)], args, timeout)
    return run


# -- 1. outputs ------------------------------------------------------------------------------
@pytest.fixture
def a_file(tmp_path):
    f = tmp_path / "FILE"
    f.write_text("not a folder\n")
    return f


@pytest.mark.parametrize("args", [
    ["run", "hill", "--speed", "10", "--out", "{f}/x"],
    ["run", "step", "--out", "{f}"],
    ["sweep", "hill", "--n", "3", "--out", "{f}/s.csv"],
    ["sweep", "hill", "--n", "3", "--out", "{f}/deeper/s.csv"],
    ["uncertainty", "hill", "--samples", "2", "--samples-out", "{f}/s.csv"],
])
def test_an_output_that_cannot_be_written_is_one_line_exit_2(cli, a_file, args):
    rc, out, err = cli(*[x.format(f=a_file) for x in args])
    line = one_line(err)
    assert rc == 2 and "Traceback" not in err
    opt = next(x for x in args if x.startswith("--") and "out" in x)
    assert line.startswith(f"trackmodel: error: {opt}: cannot write "), line
    assert "is a file" in line
    assert a_file.read_text() == "not a folder\n"


def test_the_parent_is_a_file_in_the_issue_words(cli, a_file):
    rc, _, err = cli("run", "hill", "--speed", "10", "--out", f"{a_file}/x")
    assert rc == 2
    assert one_line(err) == f"trackmodel: error: --out: cannot write {a_file}/x: its parent is a file"


def test_a_folder_where_the_csv_should_go_is_refused(cli, tmp_path):
    rc, _, err = cli("sweep", "hill", "--n", "3", "--out", str(tmp_path))
    assert rc == 2 and "it is a folder, not a file" in one_line(err)


@pytest.mark.parametrize("args", [
    ["run", "hill", "--speed", "10", "--out", "{d}/o"],
    ["sweep", "hill", "--n", "3", "--out", "{d}/s.csv"],
    ["uncertainty", "hill", "--samples", "2", "--samples-out", "{d}/s.csv"],
])
def test_the_destination_is_checked_before_any_work(tmp_path, monkeypatch, capsys, args):
    """A folder the user may not write (os.access says no: the tests may run as root, who may
    write anywhere) is refused before the model runs: the work functions would raise."""
    locked = tmp_path / "locked"
    locked.mkdir()
    real = os.access
    monkeypatch.setattr(_tools.os, "access",
                        lambda p, mode, **kw: False if Path(p) == locked else real(p, mode, **kw))
    import trackmodel.pipeline as pipeline
    import trackmodel.sweep as sweep
    import trackmodel.uncertainty as uq

    def boom(*a, **k):
        raise AssertionError("the work started before the destination was checked")
    monkeypatch.setattr(pipeline, "run_case", boom)
    monkeypatch.setattr(sweep, "sweep", boom)
    monkeypatch.setattr(uq, "monte_carlo", boom)
    rc = main([x.format(d=locked) for x in args])
    err = capsys.readouterr().err
    assert rc == 2
    assert "cannot write" in one_line(err) and f"no permission to write {locked}" in err
    assert list(locked.iterdir()) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write a read-only folder")
def test_a_read_only_folder_is_refused(cli, tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        rc, _, err = cli("sweep", "hill", "--n", "3", "--out", str(ro / "s.csv"))
    finally:
        ro.chmod(0o700)
    assert rc == 2 and "no permission" in one_line(err)


def test_a_write_that_fails_midway_is_one_line_and_leaves_nothing(tmp_path, monkeypatch, capsys):
    """The disk fills while the CSV is written: one line, exit 2, no file, no temporary file."""
    def full(src, dst):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(dst))
    monkeypatch.setattr(_tools.os, "replace", full)
    out = tmp_path / "s.csv"
    rc = main(["sweep", "hill", "--n", "2", "--speed-min", "10", "--speed-max", "20",
               "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2
    assert one_line(err) == f"trackmodel: error: {out}: {os.strerror(errno.ENOSPC)}"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("before", [None, {"timeseries.csv": "old t\n", "metrics.json": "{}\n"}])
def test_run_out_writes_both_files_or_neither(tmp_path, monkeypatch, capsys, before):
    """``run --out`` writes timeseries.csv and metrics.json as a pair: the second destination
    turns unwritable after the check (its rename is refused), so neither new file stays and a
    folder's earlier pair is left as it was; one line, exit 2, no temporary file."""
    out = tmp_path / "o"
    out.mkdir()
    for name, text in (before or {}).items():
        (out / name).write_text(text)
    real = os.replace

    def refuse_metrics(src, dst):
        if Path(dst).name == "metrics.json":
            raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(dst))
        real(src, dst)
    monkeypatch.setattr(_tools.os, "replace", refuse_metrics)
    rc = main(["run", "step", "--out", str(out)])
    err = capsys.readouterr().err
    assert rc == 2
    assert one_line(err) == f"trackmodel: error: {out / 'metrics.json'}: {os.strerror(errno.EACCES)}"
    assert {f.name: f.read_text() for f in out.iterdir()} == (before or {})


def test_write_outputs_leaves_neither_file_when_the_second_cannot_be_written(tmp_path):
    """A real unwritable second destination (a folder named metrics.json): no timeseries.csv."""
    from trackmodel.pipeline import run_case, write_outputs

    res = run_case("step")
    (tmp_path / "metrics.json").mkdir()
    with pytest.raises(OSError):
        write_outputs(res, tmp_path)
    assert [f.name for f in tmp_path.iterdir()] == ["metrics.json"]
    assert list((tmp_path / "metrics.json").iterdir()) == []
    write_outputs(res, tmp_path / "fresh")                    # and a writable pair is written
    assert sorted(f.name for f in (tmp_path / "fresh").iterdir()) == ["metrics.json",
                                                                     "timeseries.csv"]


def test_make_run_output_root_that_is_a_file_is_one_line_exit_2(notebook_step, a_file):
    rc, out, err = notebook_step("hill", "--speed", "10", "--out-root", a_file)
    assert rc == 2, err
    line = one_line(err)
    assert line.startswith("run_notebook: error: --out-root: cannot write ") and "is a file" in line
    assert "[run" not in out             # refused before the run started


def test_book_source_under_a_file_is_one_line_exit_2(a_file):
    p = subprocess.run([sys.executable, str(BUILDER), "plan", "--src", f"{a_file}/book"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert "--src: cannot write" in one_line(p.stderr) and "is a file" in p.stderr


# -- 2. the cluster --------------------------------------------------------------------------
def _free_port() -> int:
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("command", [
    ["sweep", "hill", "--n", "3", "--out", "{d}/s.csv"],
    ["uncertainty", "hill", "--samples", "3", "--samples-out", "{d}/s.csv"],
])
def test_an_unreachable_scheduler_is_one_line_within_10_s(cli, tmp_path, command):
    address = f"tcp://127.0.0.1:{_free_port()}"      # nothing listens there
    t0 = time.monotonic()
    rc, _, err = cli(*[x.format(d=tmp_path) for x in command], "--scheduler", address,
                     timeout=60)
    elapsed = time.monotonic() - t0
    assert rc == 2
    line = one_line(err)
    assert address in line and "connection refused" in line, line
    assert elapsed < 10, f"{elapsed:.1f} s"
    assert list(tmp_path.iterdir()) == []


def test_an_unknown_scheduler_host_names_the_host(cli, tmp_path):
    rc, _, err = cli("sweep", "hill", "--n", "3", "--out", str(tmp_path / "s.csv"),
                     "--scheduler", "tcp://no-such-host.invalid:8786", timeout=60)
    assert rc == 2 and "unknown host 'no-such-host.invalid'" in one_line(err)


@pytest.mark.parametrize("value", ["0", "-1", "nan", "1e9"])
def test_bad_connect_timeout_is_one_line(cli, tmp_path, value):
    rc, _, err = cli("sweep", "hill", "--n", "3", "--out", str(tmp_path / "s.csv"),
                     "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", value)
    assert rc == 2 and one_line(err).startswith("trackmodel: error: --connect-timeout: got")


def test_connect_timeout_is_documented(cli):
    rc, out, _ = cli("sweep", "--help")
    assert rc == 0 and "--connect-timeout" in out


@pytest.mark.slow
def test_a_worker_killed_mid_sweep_changes_nothing(tmp_path):
    """SIGKILL to one worker process of the sweep's LocalCluster while chunks are running: dask
    reruns its chunks; the CSV is byte-identical to a one-process run."""
    import signal

    import psutil

    import re
    import threading

    args = ["hill", "--speed-min", "5", "--speed-max", "60", "--n", "96", "--chunk", "4"]
    one = tmp_path / "one.csv"
    rc, _, err = cli_subprocess("sweep", *args, "--quiet", "--out", str(one), timeout=600)
    assert rc == 0, err
    two = tmp_path / "two.csv"
    proc = subprocess.Popen([sys.executable, "-m", "trackmodel.cli", "sweep", *args,
                             "--workers", "2", "--out", str(two)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    err_chars: list[str] = []
    reader = threading.Thread(target=lambda: err_chars.extend(iter(lambda: proc.stderr.read(1),
                                                                    "")), daemon=True)
    reader.start()
    killed = None
    deadline = time.monotonic() + 300
    while killed is None and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
        done = [int(n) for n in re.findall(r"(\d+)/24", "".join(err_chars))]
        if not done or not 1 <= max(done) <= 20:
            continue                           # the cluster is starting: not mid-sweep yet
        for c in psutil.Process(proc.pid).children(recursive=True):
            try:                               # a worker process, running a chunk
                if "resource_tracker" not in " ".join(c.cmdline()):
                    killed = c.pid
                    os.kill(killed, signal.SIGKILL)
                    break
            except psutil.Error:
                pass
    proc.wait(timeout=600)
    reader.join(timeout=10)
    err = "".join(err_chars)
    assert killed is not None, "the sweep ended before a worker could be killed"
    assert proc.returncode == 0, err
    assert two.read_bytes() == one.read_bytes()


def test_a_cluster_without_workers_fails_in_one_line_and_writes_nothing(tmp_path, monkeypatch,
                                                                         capsys):
    from distributed import LocalCluster

    import trackmodel.parallel as parallel

    monkeypatch.setattr(parallel, "NO_WORKER_GRACE_S", 0.5)    # none will ever come
    out = tmp_path / "s.csv"
    with LocalCluster(n_workers=0, processes=True, host="127.0.0.1",
                      dashboard_address=parallel.HTTP_ADDRESS) as cluster:
        rc = main(["sweep", "hill", "--n", "3", "--out", str(out), "--quiet",
                   "--scheduler", cluster.scheduler_address])
    err = capsys.readouterr().err
    assert rc == 2
    line = one_line(err)
    assert cluster.scheduler_address in line and "no worker left" in line
    assert line.endswith("nothing written")
    assert list(tmp_path.iterdir()) == []


def _listener(mode: str):
    """A plain TCP server on 127.0.0.1 that is not a dask scheduler: it accepts and closes
    (``close``), answers with an HTTP error page (``junk``) or says nothing (``silent``, where
    dask's own handshake would wait for ever).  Returns (port, stop)."""
    import socket
    import threading

    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(16)
    srv.settimeout(0.2)
    stop = threading.Event()
    held = []

    def serve():
        while not stop.is_set():
            try:
                conn, _ = srv.accept()
            except OSError:
                continue
            if mode == "silent":
                held.append(conn)
                continue
            with conn:
                if mode == "junk":
                    conn.sendall(b"HTTP/1.1 400 Bad Request\r\nContent-Length: 4\r\n\r\njunk" * 4)
        for conn in held:
            conn.close()
        srv.close()

    threading.Thread(target=serve, daemon=True).start()
    return srv.getsockname()[1], stop


PORT_COMMANDS = [
    ["sweep", "hill", "--n", "3", "--out", "{d}/s.csv"],
    ["uncertainty", "hill", "--samples", "3", "--samples-out", "{d}/s.csv"],
]


@pytest.mark.parametrize("how, mode, command", [
    # every case in this process (fast) and as a subprocess (make test); one subprocess case in
    # the fast set: only there can the interpreter's exit print a ``Client.__del__`` traceback
    pytest.param(how, mode, command, id=f"{how}-{mode}-{command[0]}",
                 marks=[pytest.mark.slow] if how == "subprocess" and (mode, command[0]) != (
                     "junk", "sweep") else [])
    for how in ("in-process", "subprocess") for mode in ("close", "junk", "silent")
    for command in PORT_COMMANDS])
def test_a_port_where_no_dask_scheduler_listens_is_one_line(tmp_path, capfd, how, mode, command):
    """Something that is not dask listens: one line (no progress bar, no ``Client.__del__``
    traceback at exit), exit 2, within 10 s, nothing written."""
    def cli(*args, timeout):
        if how == "in-process":
            return run_main(main, args, capfd)
        return cli_subprocess(*args, timeout=timeout)

    port, stop = _listener(mode)
    address = f"tcp://127.0.0.1:{port}"
    try:
        t0 = time.monotonic()
        rc, _, err = cli(*[x.format(d=tmp_path) for x in command], "--scheduler", address,
                         *(["--connect-timeout", "1"] if mode == "silent" else []), timeout=60)
        elapsed = time.monotonic() - t0
    finally:
        stop.set()
    assert rc == 2, err
    line = one_line(err)
    said = {"close": "does not answer as a dask scheduler (it closed the connection)",
            "junk": "does not answer as a dask scheduler (what it sent is not dask's protocol",
            "silent": "no answer as a dask scheduler within 1 s (--connect-timeout)"}[mode]
    assert line.startswith(f"trackmodel: error: scheduler {address}: {said}"), line
    assert line.endswith("; nothing written")
    assert elapsed < 10, f"{elapsed:.1f} s"
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def local_cluster():
    """A LocalCluster of 2 single-threaded worker processes (each under a nanny, which restarts
    a killed one), its client, and the pid of each worker."""
    from distributed import Client, LocalCluster

    import trackmodel.parallel as parallel

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=parallel.HTTP_ADDRESS) as cluster, \
            Client(cluster, set_as_default=False) as client:
        client.wait_for_workers(2, timeout=60)
        yield cluster, client


def _kill_one_worker_mid_run(client, n_tasks: int, done_at_kill: list, timeout=120):
    """From a thread: once the first tasks are done and others still to run, SIGKILL the
    process of a worker that is running a task (its pid from the worker itself)."""
    import signal
    import threading

    def tasks_done(dask_scheduler=None):           # (tasks known, tasks done)
        states = [ts.state for ts in dask_scheduler.tasks.values()]
        return len(states), states.count("memory")

    def watch():
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            time.sleep(0.1)
            busy = {w: keys for w, keys in client.processing().items() if keys}
            known, done = client.run_on_scheduler(tasks_done)
            if busy and known >= n_tasks and done >= 1:
                worker = sorted(busy)[0]
                pid = client.run(os.getpid, workers=[worker])[worker]
                done_at_kill.append((done, pid))
                os.kill(pid, signal.SIGKILL)
                return

    t = threading.Thread(target=watch, daemon=True)
    t.start()
    return t


@pytest.mark.slow
def test_a_worker_killed_mid_sweep_on_a_local_cluster_changes_nothing(tmp_path, local_cluster):
    """``trackmodel sweep --scheduler`` on a 2-worker LocalCluster; one worker killed by its pid
    after the first chunks are done: dask reruns its chunks, the CSV is byte-identical to a
    one-process run."""
    cluster, client = local_cluster
    args = ["hill", "--speed-min", "5", "--speed-max", "60", "--n", "64", "--chunk", "4",
            "--quiet"]
    one = tmp_path / "one.csv"
    rc, _, err = cli_subprocess("sweep", *args, "--out", str(one), timeout=300)
    assert rc == 0, err
    done_at_kill: list = []
    watcher = _kill_one_worker_mid_run(client, 16, done_at_kill)
    two = tmp_path / "two.csv"
    rc, _, err = cli_subprocess("sweep", *args, "--scheduler", cluster.scheduler_address,
                                "--out", str(two), timeout=300)
    watcher.join(timeout=5)
    assert done_at_kill, "the sweep ended before a worker could be killed"
    assert done_at_kill[0][0] < 16, f"killed after {done_at_kill[0][0]} of 16 chunks"
    assert rc == 0, err
    assert two.read_bytes() == one.read_bytes()


@pytest.mark.slow
def test_a_worker_killed_mid_uncertainty_run_changes_nothing(tmp_path, local_cluster):
    """The Monte Carlo of the uncertainty page (trackmodel.uncertainty, chunks of 2 draws) on
    the LocalCluster, one worker killed by its pid mid-run: the samples file is byte-identical
    to the one of a one-process run."""
    import trackmodel.uncertainty as uq
    from trackmodel import priors as tp, propagation as pg
    from trackmodel._tools import atomic_write_text
    from trackmodel.params import load_params

    cluster, client = local_cluster
    priors = tp.load_priors("reference", base=load_params("reference"))
    settings = pg.UQSettings()

    def samples(map_fn, path):
        mc = uq.monte_carlo(16, 7, priors, settings, map_fn=map_fn, chunk_size=2)
        atomic_write_text(path, mc.frame().to_csv(index=False, float_format="%.17g",
                                                  lineterminator="\n"))
        return path.read_bytes()

    one = samples(uq.chunk_map(), tmp_path / "one.csv")
    done_at_kill: list = []
    watcher = _kill_one_worker_mid_run(client, 8, done_at_kill)
    two = samples(uq.chunk_map(scheduler=cluster.scheduler_address), tmp_path / "two.csv")
    watcher.join(timeout=5)
    assert done_at_kill, "the run ended before a worker could be killed"
    assert done_at_kill[0][0] < 8
    assert two == one


@pytest.mark.slow
def test_a_cluster_that_loses_every_worker_fails_in_one_line(tmp_path, monkeypatch, capsys):
    """Two workers without a nanny (nothing restarts them, as on a cluster of other machines),
    both killed by their pids mid-sweep: one line naming the scheduler, exit 2, no file."""
    import signal
    import threading

    from distributed import Client, LocalCluster

    import trackmodel.parallel as parallel

    monkeypatch.setattr(parallel, "NO_WORKER_GRACE_S", 2.0)
    out = tmp_path / "s.csv"
    with LocalCluster(n_workers=0, processes=True, host="127.0.0.1",
                      dashboard_address=parallel.HTTP_ADDRESS) as cluster, \
            Client(cluster, set_as_default=False) as client:
        workers = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker",
                                     cluster.scheduler_address, "--no-nanny", "--nthreads", "1",
                                     "--no-dashboard"], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL) for _ in range(2)]
        try:
            client.wait_for_workers(2, timeout=60)
            killed: list = []

            def kill_all_mid_run():
                deadline = time.monotonic() + 120
                while time.monotonic() < deadline:
                    time.sleep(0.02)
                    if any(client.processing().values()):
                        for w in workers:
                            os.kill(w.pid, signal.SIGKILL)
                            killed.append(w.pid)
                        return

            t = threading.Thread(target=kill_all_mid_run, daemon=True)
            t.start()
            rc = main(["sweep", "hill", "--speed-min", "5", "--speed-max", "60", "--n", "240",
                       "--chunk", "4", "--out", str(out), "--quiet",
                       "--scheduler", cluster.scheduler_address])
            t.join(timeout=5)
        finally:
            for w in workers:
                w.kill()
                w.wait(30)
    assert len(killed) == 2
    err = capsys.readouterr().err
    assert rc == 2
    line = one_line(err)
    assert cluster.scheduler_address in line and "no worker left" in line, line
    assert line.endswith("nothing written")
    assert list(tmp_path.iterdir()) == []


# -- 4. a cell that hangs --------------------------------------------------------------------
HANGING = """\
# Hangs at {{speed_kmh}} km/h

```{code-cell} ipython3
:tags: [parameters]

speed_kmh = 1.0
```

```{code-cell} ipython3
x = 1
```

```{code-cell} ipython3
import time  # waits for ever
time.sleep(3600)
```
"""


@needs_kernel
@pytest.mark.parametrize("how", [
    "option",
    # the same run, its timeout from $CELL_TIMEOUT: in make test; in the fast set,
    # test_the_cell_timeout_is_the_option_else_the_environment checks that reading
    pytest.param("environment", marks=pytest.mark.slow)])
def test_a_hanging_cell_is_reported_like_a_raised_error(tmp_path, how):
    nb = notebook(tmp_path, "hangs", HANGING)
    out = tmp_path / "gen" / "hangs" / "v30"
    out.mkdir(parents=True)
    (out / "fig_x.csv").write_text("t,y\n0,1\n")               # the last good run's output
    env = dict(os.environ)
    extra = []
    if how == "option":
        extra = ["--cell-timeout", "2"]
    else:
        env["CELL_TIMEOUT"] = "2"
    t0 = time.monotonic()
    p = run_notebook(nb, "--speed", "30", "--out", out, *extra, env=env)
    assert time.monotonic() - t0 < 200
    assert p.returncode == 2, p.stderr
    err = p.stderr
    assert "Traceback" not in err and len(err.splitlines()) == 3, err
    line = nb.read_text().splitlines().index("import time  # waits for ever") + 1
    first = err.splitlines()[0]
    assert "notebook hangs at speed 30 km/h, code cell 3" in first
    assert f"hangs.md:{line}: import time  # waits for ever" in first
    assert "timed out after 2 s" in first and "CELL_TIMEOUT" in first
    copy = Path(err.splitlines()[1].split(": ", 1)[1])
    assert copy.is_file() and "time.sleep(3600)" in copy.read_text()
    assert (out / "fig_x.csv").read_text() == "t,y\n0,1\n"       # untouched
    assert sorted(q.name for q in out.parent.iterdir()) == ["v30"]


def test_the_cell_timeout_is_the_option_else_the_environment(monkeypatch):
    """What the two ways of the hanging-cell test differ in: ``--cell-timeout`` first, then
    ``$CELL_TIMEOUT``, then the documented default of 600 s."""
    import run_notebook as runner

    monkeypatch.setenv("CELL_TIMEOUT", "4")
    assert runner.check_timeout(None) == runner.check_timeout("") == 4.0
    assert runner.check_timeout("7") == 7.0
    monkeypatch.setenv("CELL_TIMEOUT", "soon")
    with pytest.raises(runner.BadInput, match="cell timeout: got 'soon'"):
        runner.check_timeout(None)
    monkeypatch.delenv("CELL_TIMEOUT")
    assert runner.check_timeout(None) == 600.0


@pytest.mark.parametrize("value", ["0", "-3", "soon"])
def test_a_bad_cell_timeout_is_one_line_exit_2(notebook_step, tmp_path, value):
    nb = notebook(tmp_path, "hangs", HANGING)
    rc, _, err = notebook_step(nb, "--speed", "30", "--out", tmp_path / "o", "--cell-timeout",
                               value)
    assert rc == 2
    assert one_line(err).startswith("run_notebook: error: cell timeout: got")


def test_make_passes_cell_timeout_to_every_run():
    p = subprocess.run(["make", "-n", "run", "NOTEBOOK=hill", "SPEED=10", "CELL_TIMEOUT=7"],
                       cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert "scripts/run_notebook.py" in p.stdout and "--cell-timeout 7 " in p.stdout


# -- 3. the build's integrity ----------------------------------------------------------------
sys.path.insert(0, str(ROOT / "scripts"))


def _sha(path: Path) -> str:
    import hashlib
    return hashlib.sha256(path.read_bytes()).hexdigest()


@needs_kernel
def test_a_run_records_the_size_and_sha256_of_every_file_it_wrote(tmp_path):
    nb = notebook(tmp_path, "demo", HANGING.replace(
        "import time  # waits for ever\ntime.sleep(3600)",
        "open('fig_a.csv', 'w').write('x,y\\n1,2\\n')"))
    out = tmp_path / "gen" / "demo" / "v30"
    p = run_notebook(nb, "--speed", "30", "--out", out)
    assert p.returncode == 0, p.stderr
    import json
    files = json.loads((out / "_manifest.json").read_text())["files"]
    assert sorted(files) == ["_run.json", "demo.ipynb", "fig_a.csv"]   # its record included
    for name, entry in files.items():
        assert entry == {"size": (out / name).stat().st_size, "sha256": _sha(out / name)}
    assert files["fig_a.csv"]["size"] == len("x,y\n1,2\n")


def _fake_book(tmp_path: Path, speeds=(25,)) -> tuple[Path, Path]:
    """A book source with the runs of notebook hill already made (fake files, their manifest)."""
    from run_notebook import write_manifest

    config = tmp_path / "speeds.toml"
    config.write_text(f'[hill]\nspeeds_kmh = {list(speeds)}\npart = "Demo"\n')
    src = tmp_path / "book"
    for v in speeds:
        run = src / "generated" / "hill" / f"v{v}"
        run.mkdir(parents=True)
        (run / "hill.ipynb").write_text('{"cells": []}\n')
        (run / "metrics.json").write_text('{"speed_kmh": %d, "hull_accel_max": 12.5}\n' % v)
        (run / "fig_x.csv").write_text("t,y\n0,1\n1,2\n")
        write_manifest(run)
    return config, src


@pytest.mark.parametrize("fault, said", [
    (lambda run: (run / "metrics.json").write_bytes((run / "metrics.json").read_bytes()[:10]),
     "metrics.json changed since the run (10 bytes, the run wrote"),
    (lambda run: (run / "fig_x.csv").write_text("t,y\n0,1\n1,3\n"),
     "fig_x.csv changed since the run (sha256 differs)"),
    (lambda run: (run / "fig_x.csv").unlink(), "fig_x.csv is missing"),
    (lambda run: (run / "fig_extra.csv").write_text("a\n1\n"),
     "fig_extra.csv was not written by the run"),
    (lambda run: (run / "_manifest.json").unlink(), "no _manifest.json"),
])
def test_make_book_reruns_a_run_whose_outputs_changed_saying_which(book_step, tmp_path, fault,
                                                                  said):
    config, src = _fake_book(tmp_path, speeds=(25, 35))
    good = src / "generated" / "hill" / "v35"
    before = {f.name: f.read_bytes() for f in good.iterdir()}
    bad = src / "generated" / "hill" / "v25"
    fault(bad)
    rc, out, err = book_step("plan", "--src", src, "--config", config)
    assert rc == 0, err
    assert f"[plan] rerunning hill v25: {said}" in out, out
    assert not bad.exists()                          # make sees its notebook missing: reruns it
    assert {f.name: f.read_bytes() for f in good.iterdir()} == before   # an intact run stays
    assert "v35" not in out


def test_the_html_step_refuses_a_run_changed_after_the_plan(tmp_path):
    import build_book

    config, src = _fake_book(tmp_path)
    runs = [{"notebook": "hill", "tag": "v25"}]
    shas = build_book.check_runs(src, runs)
    assert _sha(src / "generated" / "hill" / "v25" / "fig_x.csv") in shas
    (src / "generated" / "hill" / "v25" / "metrics.json").write_text("{}")
    with pytest.raises(build_book.BadInput, match="v25: metrics.json changed since the run"):
        build_book.check_runs(src, runs)


def test_the_published_book_offers_only_data_the_runs_wrote(tmp_path):
    import build_book

    html = tmp_path / "html"
    (html / "_downloads" / "aa").mkdir(parents=True)
    (html / "_downloads" / "bb").mkdir(parents=True)
    (html / "_downloads" / "aa" / "fig_x.csv").write_text("t,y\n0,1\n")
    (html / "_downloads" / "bb" / "metrics.json").write_text('{"trunc')   # no run wrote this
    (html / "index.html").write_text("<p>new</p>")
    shas = {_sha(html / "_downloads" / "aa" / "fig_x.csv")}
    stale = build_book.unwritten_downloads(html, shas)
    assert stale == ["_downloads/bb/metrics.json"]
    out = tmp_path / "_build" / "html"
    out.parent.mkdir()
    build_book.publish(html, out, stale)
    assert (out / "_downloads" / "aa" / "fig_x.csv").is_file()
    assert not (out / "_downloads" / "bb" / "metrics.json").exists()


def _book(folder: Path, text: str) -> Path:
    """A two-page book whose pages both say ``text`` (whole when they agree)."""
    (folder / "sub").mkdir(parents=True, exist_ok=True)
    (folder / "index.html").write_text(text)
    (folder / "sub" / "page.html").write_text(text)
    return folder


KILL_AT = """
import os, sys
sys.path.insert(0, {scripts!r})
import build_book
calls = 0
real = os.replace
def replace(a, b):
    global calls
    real(a, b)
    calls += 1
    if calls == {k}:
        os._exit(9)          # killed right after this rename
os.replace = replace
build_book.publish(build_book.Path({built!r}), build_book.Path({out!r}))
"""


@pytest.mark.parametrize("legacy", [False, True])
def test_a_build_killed_while_publishing_leaves_a_whole_book(tmp_path, legacy):
    """Killed (os._exit) after each rename of the publication in turn: ``_build/html`` is always
    either the last good book or the new one, whole; the next publication completes."""
    import build_book

    out = tmp_path / "_build" / "html"
    for k in range(1, 4):
        shutil_rm(tmp_path / "_build")
        out.parent.mkdir(parents=True)
        if legacy:
            _book(out, "old")                           # a real folder, as older builds left it
        else:
            build_book.publish(_book(tmp_path / "b0", "old"), out)
        new = _book(tmp_path / f"b{k}", "new")
        p = subprocess.run([sys.executable, "-c", KILL_AT.format(
            scripts=str(ROOT / "scripts"), k=k, built=str(new), out=str(out))],
            capture_output=True, text=True, timeout=60)
        assert p.returncode in (0, 9), p.stderr
        if legacy and k == 1 and p.returncode == 9:
            # killed between the two renames of the one-time move to the link (Ctrl-C and
            # SIGTERM wait for both): the old book is whole beside, the next build publishes
            kept = [d for d in out.parent.glob(".html-*")
                    if (d / "index.html").read_text() == "old"]
            assert len(kept) == 1 and (kept[0] / "sub" / "page.html").read_text() == "old"
            build_book.publish(new, out)
            assert (out / "index.html").read_text() == "new"
            continue
        text = (out / "index.html").read_text()
        assert text in ("old", "new") and (out / "sub" / "page.html").read_text() == text
        build_book.publish(new, out)
        assert (out / "index.html").read_text() == "new"
        assert len(list(out.parent.glob(".html-*"))) == 1      # the old books are removed


PUBLISH_PAUSED = """
import os, shutil, sys, time
sys.path.insert(0, {scripts!r})
import build_book
mode, built, out, marker = sys.argv[1:5]

def pause():                  # the worst moment: tell the test, give it time to send SIGINT
    open(marker, "w").close()
    time.sleep(3)

if mode == "copy":            # SIGINT while the new book is half copied
    real_copytree, real_copy2 = shutil.copytree, shutil.copy2
    calls = []
    def copy2(a, b, **kw):
        real_copy2(a, b, **kw)
        calls.append(b)
        if len(calls) == 1:
            pause()
    shutil.copytree = lambda a, b, **kw: real_copytree(a, b, copy_function=copy2, **kw)
elif mode == "swap":          # SIGINT between the two renames of the move to the link
    real_replace = os.replace
    calls = []
    def replace(a, b):
        real_replace(a, b)
        calls.append(b)
        if len(calls) == 1:
            pause()
    os.replace = replace
build_book.publish(build_book.Path(built), build_book.Path(out))
"""


@contextlib.contextmanager
def _sigint_as_at_a_terminal():
    """The processes started inside get Ctrl-C's default action, as from an interactive shell.

    A shell that starts the tests in the background (``pytest ... &``, no job control) sets
    SIGINT to ignored, and the children inherit that: the Ctrl-C tests' children would sleep on.
    Python's own handler in this process (reset to the default by ``exec``) gives them the
    default; this process's handler is put back after.
    """
    import signal

    before = signal.getsignal(signal.SIGINT)
    if before == signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, before)


@pytest.mark.slow
@pytest.mark.parametrize("moment", ["copy", "swap"])
def test_sigint_to_makes_group_while_publishing_leaves_the_last_good_book(tmp_path, moment):
    """Ctrl-C (SIGINT to the process group of ``build_book.py locked -- make ...``, as the
    Makefile's book target runs it) at the worst moments of publishing: while the new book is
    half copied, and between the two renames of the one-time move of a real ``_build/html``
    folder to the link.  The published book is the last good one or the new one, whole; the
    lock is freed and the next build publishes.  Not covered here: a SIGINT during the runs
    or sphinx-build of a real ``make book`` (minutes long; they write only into the work
    folders, never into the published book)."""
    import signal

    import build_book

    out = tmp_path / "_build" / "html"
    out.parent.mkdir()
    if moment == "swap":
        _book(out, "old")                               # a real folder, as older builds left it
    else:
        build_book.publish(_book(tmp_path / "b0", "old"), out)
    new = _book(tmp_path / "b1", "new")
    driver = tmp_path / "driver.py"
    driver.write_text(PUBLISH_PAUSED.format(scripts=str(ROOT / "scripts")))
    makefile = tmp_path / "Makefile"
    makefile.write_text(f"publish:\n\t$(PY) {driver} $(MODE) {new} {out} {tmp_path / 'paused'}\n")
    lock = tmp_path / "book.lock"

    def build(mode: str, **kw):
        return subprocess.Popen([sys.executable, str(BUILDER), "locked", "--lock", str(lock),
                                 "--", "make", "--no-print-directory", "-f", str(makefile),
                                 "publish", f"PY={sys.executable}", f"MODE={mode}"],
                                cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, **kw)

    with _sigint_as_at_a_terminal():
        first = build(moment, start_new_session=True)
    deadline = time.monotonic() + 60
    while not (tmp_path / "paused").exists():
        assert first.poll() is None, first.communicate()
        assert time.monotonic() < deadline
        time.sleep(0.05)
    os.killpg(first.pid, signal.SIGINT)                  # Ctrl-C: make's whole group
    _, err = first.communicate(timeout=60)
    assert first.returncode != 0, err                    # interrupted, not finished
    text = (out / "index.html").read_text()
    assert (out / "sub" / "page.html").read_text() == text          # whole
    # half copied: the last good book; between the renames: both renames are done (Ctrl-C
    # waits for them), the new book
    assert text == ("old" if moment == "copy" else "new")
    again = build("clean")
    _, err = again.communicate(timeout=60)
    assert again.returncode == 0, err                    # the lock was freed with the group
    assert (out / "index.html").read_text() == "new"
    assert (out / "sub" / "page.html").read_text() == "new"
    assert len(list(out.parent.glob(".html-*"))) == 1    # the half copy and old books removed


def shutil_rm(path: Path) -> None:
    import shutil
    shutil.rmtree(path, ignore_errors=True)


def test_two_builds_in_one_checkout_never_interleave(tmp_path):
    """The second build refuses in one line while the first holds the lock, even after the
    first's wrapper is killed (make and its runs inherit the lock); then it may start."""
    import signal

    lock = tmp_path / "book.lock"
    sleeper = [sys.executable, "-c", "import time; time.sleep(30)", str(tmp_path)]   # this test's
    first = subprocess.Popen([sys.executable, str(BUILDER), "locked", "--lock", str(lock), "--",
                              *sleeper])
    try:
        deadline = time.monotonic() + 60
        while not (lock.exists() and lock.read_text().startswith("pid")):
            assert time.monotonic() < deadline
            time.sleep(0.1)
        second = subprocess.run([sys.executable, str(BUILDER), "locked", "--lock", str(lock),
                                 "--", "true"], capture_output=True, text=True, timeout=60)
        assert second.returncode == 2
        line = one_line(second.stderr)
        assert "another make book or make sweep is running" in line
        assert f"pid {first.pid}" in line
        first.send_signal(signal.SIGKILL)            # the wrapper dies, its child (make) runs on
        first.wait()
        again = subprocess.run([sys.executable, str(BUILDER), "locked", "--lock", str(lock),
                                "--", "true"], capture_output=True, text=True, timeout=60)
        assert again.returncode == 2
    finally:
        import psutil
        for c in psutil.process_iter(["cmdline"]):
            if c.info["cmdline"] == sleeper:
                c.kill()
                c.wait(10)
        if first.poll() is None:
            first.kill()
    done = subprocess.run([sys.executable, str(BUILDER), "locked", "--lock", str(lock), "--",
                           "true"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr


def test_sigint_to_the_build_group_passes_the_child_status_and_frees_the_lock(tmp_path):
    import signal

    lock = tmp_path / "book.lock"
    ready = tmp_path / "ready"                        # the child runs (its Ctrl-C handler set)
    with _sigint_as_at_a_terminal():
        first = subprocess.Popen([sys.executable, str(BUILDER), "locked", "--lock", str(lock),
                                  "--", sys.executable, "-c", "import pathlib, sys, time; "
                                  "pathlib.Path(sys.argv[1]).touch(); time.sleep(30)", str(ready)],
                                 start_new_session=True, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (ready.exists() and lock.read_text().startswith("pid")):
        assert first.poll() is None, first.communicate()
        assert time.monotonic() < deadline
        time.sleep(0.02)
    os.killpg(first.pid, signal.SIGINT)               # Ctrl-C: the whole group
    first.wait(timeout=60)
    assert first.returncode == 128 + signal.SIGINT   # the child's status: stopped by SIGINT
    done = subprocess.run([sys.executable, str(BUILDER), "locked", "--lock", str(lock), "--",
                           "true"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
