"""The notebook runner and the build plan: what happens on bad input and when a notebook raises.

These run the real scripts (``scripts/run_notebook.py``, ``scripts/build_book.py``) as
subprocesses, on small notebooks written here, with the project's ``trackride`` kernel.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from notebook_runner import ROOT, needs_kernel, notebook, run

pytestmark = pytest.mark.slow   # runs the notebook runner and planner in subprocesses

PLANNER = ROOT / "scripts" / "build_book.py"


GOOD = """
(demo-{{tag}})=
# Demo at {{speed_kmh}} km/h

```{code-cell} ipython3
:tags: [parameters]

speed_kmh = 1.0
params = "reference"
```

```{code-cell} ipython3
import json, pathlib
pathlib.Path("metrics.json").write_text(json.dumps({"speed_kmh": speed_kmh, "params": params}))
```
"""

FAILING = """
# Fails at {{speed_kmh}} km/h

```{code-cell} ipython3
:tags: [parameters]

speed_kmh = 1.0
```

```{code-cell} ipython3
x = 1
```

```{code-cell} ipython3
raise ValueError(f"boom at {speed_kmh}")
```
"""


@needs_kernel
def test_good_run_injects_parameters_and_fills_placeholders(tmp_path):
    nb = notebook(tmp_path, "demo", GOOD)
    out = tmp_path / "out" / "demo" / "v12p5"
    r = run(nb, "--speed", "12.5", "--out", out)
    assert r.returncode == 0, r.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics == {"speed_kmh": 12.5, "params": "reference"}
    executed = json.loads((out / "demo.ipynb").read_text())
    md = "".join("".join(c["source"]) for c in executed["cells"] if c["cell_type"] == "markdown")
    assert "(demo-v12p5)=" in md and "Demo at 12.5 km/h" in md and "{{" not in md
    assert "start_time" not in json.dumps(executed["metadata"])   # no timestamps
    assert not list(out.parent.glob(".*"))                         # no temporary folders left
    assert "ok" in r.stdout and "demo" in r.stdout


@needs_kernel
def test_failing_notebook_names_notebook_speed_and_cell_and_keeps_last_good_run(tmp_path):
    nb = notebook(tmp_path, "failing", FAILING)
    out = tmp_path / "gen" / "failing" / "v30"
    out.mkdir(parents=True)
    (out / "fig_x.csv").write_text("t,y\n0,1\n")               # the last good run's output
    r = run(nb, "--speed", "30", "--out", out)
    assert r.returncode == 1
    err = r.stderr
    lines = nb.read_text().splitlines()
    raise_line = next(i for i, ln in enumerate(lines, 1) if ln.startswith("raise ValueError"))
    assert "notebook failing" in err and "30 km/h" in err
    assert f"failing.md:{raise_line}" in err and "code cell 3" in err
    assert "ValueError: boom at 30.0" in err
    assert (out / "fig_x.csv").read_text() == "t,y\n0,1\n"       # untouched
    assert sorted(p.name for p in out.parent.iterdir()) == ["v30"]  # nothing half-written


@pytest.mark.parametrize("speed", ["0", "-5", "151", "nan", "fast"])
def test_bad_speed_is_one_line_exit_2(tmp_path, speed):
    nb = notebook(tmp_path, "demo", GOOD)
    r = run(nb, "--speed", speed, "--out", tmp_path / "o")
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "speed" in r.stderr
    assert not (tmp_path / "o").exists()


def test_speed_for_a_run_once_notebook_is_refused(tmp_path):
    nb = notebook(tmp_path, "once", "# Once\n\n```{code-cell} ipython3\nx = 1\n```\n")
    r = run(nb, "--speed", "10", "--out", tmp_path / "o")
    assert r.returncode == 2 and "runs once" in r.stderr


def test_bad_parameter_file_is_one_line_exit_2(tmp_path):
    nb = notebook(tmp_path, "demo", GOOD)
    bad = tmp_path / "bad.toml"
    bad.write_text("M_o = -1.0\n")
    r = run(nb, "--speed", "10", "--params", bad, "--out", tmp_path / "o")
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "M_o" in r.stderr and "bad.toml" in r.stderr


def test_unknown_notebook_is_exit_2(tmp_path):
    r = run("no_such_notebook", "--out", tmp_path / "o")
    assert r.returncode == 2 and "no_such_notebook" in r.stderr


# -- the plan (config/speeds.toml) ------------------------------------------------------------
def plan(tmp_path: Path, config_text: str, *extra):
    cfg = tmp_path / "speeds.toml"
    cfg.write_text(config_text, encoding="utf-8")
    src = tmp_path / "book"
    return subprocess.run([sys.executable, str(PLANNER), "plan", "--src", str(src),
                           "--config", str(cfg), *extra], cwd=ROOT, capture_output=True,
                          text=True, timeout=120), src


@pytest.mark.parametrize("text, field", [
    ("[hill]\nspeeds_kmh = [10, 200]\n", "speeds_kmh"),
    ("[hill]\nspeeds_kmh = [10, 10]\n", "speeds_kmh"),
    ("[hill]\nspeed = [10]\n", "speed"),
    ("[results]\nneeds = [\"hill\"]\n", "needs"),
    ("[hill\n", "not valid TOML"),
    ("[hill]\nslow = -5\n", "slow"),
    ("[hill]\nslow = \"yes\"\n", "slow"),
])
def test_bad_config_is_one_line_exit_2(tmp_path, text, field):
    r, src = plan(tmp_path, text)
    assert r.returncode == 2, r.stdout + r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert "speeds.toml" in r.stderr and field in r.stderr


def test_plan_writes_one_rule_per_run_and_missing_notebooks_fail_in_strict_mode(tmp_path):
    text = ("[hill]\npart = \"Hill\"\nspeeds_kmh = [10, 8.5]\n"
            "[results]\nneeds = [\"hill\"]\n"
            "[not_written_yet]\n")
    r, src = plan(tmp_path, text)
    assert r.returncode == 0, r.stderr
    assert "not_written_yet" in r.stdout                       # a note, not an error
    runs = json.loads((src / "generated" / ".make" / "runs.json").read_text())
    assert [(x["notebook"], x["tag"]) for x in runs] == [("hill", "v10"), ("hill", "v8p5"),
                                                         ("results", "once")]
    mk = (src / "generated" / ".make" / "runs.mk").read_text()
    results_rule = next(ln for ln in mk.splitlines() if "results/once/results.ipynb:" in ln)
    assert "hill/v10/hill.ipynb" in results_rule and "hill/v8p5/hill.ipynb" in results_rule
    r2, _ = plan(tmp_path, text, "--strict")
    assert r2.returncode == 2 and "not_written_yet" in r2.stderr


def test_plan_starts_the_longest_runs_first(tmp_path):
    # make -j starts BOOK_RUNS in list order: runs with a time (s) longest first, then the
    # slow = true ones (counted as 10 s), then the rest, each group in config order
    text = ("[hill]\nspeeds_kmh = [10, 25]\n[results]\nslow = true\n"
            "[terrain]\nslow = 12\n[amcp]\nslow = 50\n")
    r, src = plan(tmp_path, text)
    assert r.returncode == 0, r.stderr
    mk = (src / "generated" / ".make" / "runs.mk").read_text()
    order = next(ln for ln in mk.splitlines() if ln.startswith("BOOK_RUNS")).split()[2:]
    assert [x.split("/")[-3] + "/" + x.split("/")[-2] for x in order] == [
        "amcp/once", "terrain/once", "results/once", "hill/v10", "hill/v25"]


def test_spec_of_one_notebook_changes_only_when_its_entry_changes(tmp_path):
    r, src = plan(tmp_path, "[hill]\nspeeds_kmh = [10]\n[terrain]\nspeeds_kmh = [10]\n")
    assert r.returncode == 0, r.stderr
    make_dir = src / "generated" / ".make"
    before = {n: (make_dir / f"{n}.spec").stat().st_mtime_ns for n in ("hill", "terrain")}
    os.utime(make_dir / "terrain.spec", ns=(1, 1))            # mark: must stay untouched
    r, _ = plan(tmp_path, "[hill]\nspeeds_kmh = [10, 25]\n[terrain]\nspeeds_kmh = [10]\n")
    assert r.returncode == 0, r.stderr
    assert (make_dir / "terrain.spec").stat().st_mtime_ns == 1
    assert (make_dir / "hill.spec").stat().st_mtime_ns >= before["hill"]
    assert "25" in (make_dir / "hill.spec").read_text()


TWINS = """
# Two cells that start alike

```{code-cell} ipython3
:tags: [parameters]

speed_kmh = 1.0
```

```{code-cell} ipython3
rows = []
rows.append(1)
```

```{code-cell} ipython3
:tags: [second-twin]

rows = []
rows.append(1 / 0)
```
"""


@needs_kernel
def test_failing_cell_is_found_by_index_not_by_its_first_line(tmp_path):
    """Two cells start with `rows = []`; the failure in the second is reported there."""
    nb = notebook(tmp_path, "twins", TWINS)
    r = run(nb, "--speed", "20", "--out", tmp_path / "g" / "twins" / "v20")
    assert r.returncode == 1
    lines = nb.read_text().splitlines()
    second = [i for i, ln in enumerate(lines, 1) if ln == "rows = []"][1]
    assert f"twins.md:{second}" in r.stderr and "code cell 3" in r.stderr
    assert "second-twin" in r.stderr and "ZeroDivisionError" in r.stderr


@needs_kernel
def test_executed_notebook_is_tagged_for_readers(tmp_path):
    """Code folded behind a toggle; the defaults' parameters cell removed, the injected one shown."""
    nb = notebook(tmp_path, "demo", GOOD)
    out = tmp_path / "out" / "demo" / "v5"
    assert run(nb, "--speed", "5", "--out", out).returncode == 0
    cells = [c for c in json.loads((out / "demo.ipynb").read_text())["cells"]
             if c["cell_type"] == "code"]
    tags = [c["metadata"].get("tags", []) for c in cells]
    assert "remove-cell" in tags[0] and "parameters" in tags[0]
    assert "injected-parameters" in tags[1] and "hide-input" not in tags[1]
    assert all("hide-input" in t for t in tags[2:])


# -- the priors of the uncertainty page (make book PRIORS=...) --------------------------------
WITH_PRIORS = """
# Priors

```{code-cell} ipython3
:tags: [parameters]

params = "reference"
priors = ""
```

```{code-cell} ipython3
import json, pathlib
pathlib.Path("metrics.json").write_text(json.dumps({"params": params, "priors": priors,
    "copied": sorted(p.name for p in pathlib.Path("_input").glob("*"))
    if pathlib.Path("_input").is_dir() else []}))
```
"""


@needs_kernel
def test_priors_file_is_copied_and_injected_as_a_relative_path(tmp_path):
    nb = notebook(tmp_path, "withpriors", WITH_PRIORS)
    pri = tmp_path / "mine.toml"
    pri.write_text((ROOT / "src/trackmodel/data/priors/relative.toml").read_text())
    out = tmp_path / "o"
    r = run(nb, "--priors", pri, "--out", out)
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m == {"params": "reference", "priors": "_input/mine.toml", "copied": ["mine.toml"]}
    r = run(nb, "--out", out)                       # none named: the page's default stays
    assert json.loads((out / "metrics.json").read_text())["priors"] == ""


def test_bad_priors_file_is_one_line_exit_2(tmp_path):
    nb = notebook(tmp_path, "withpriors", WITH_PRIORS)
    bad = tmp_path / "badpriors.toml"
    bad.write_text('[factors.M_o]\nparam = "M_o"\napply = "nope"\n')
    for runner in (lambda: run(nb, "--priors", bad, "--out", tmp_path / "o"),
                   lambda: plan(tmp_path, "[hill]\nspeeds_kmh = [10]\n", "--priors", bad)[0]):
        r = runner()
        assert r.returncode == 2, r.stdout + r.stderr
        assert len(r.stderr.strip().splitlines()) == 1
        assert "badpriors.toml" in r.stderr and "factors.M_o" in r.stderr
    assert not (tmp_path / "o").exists()


def test_plan_records_priors_only_for_the_pages_that_declare_them(tmp_path):
    r, src = plan(tmp_path, "[hill]\nspeeds_kmh = [10]\n[uncertainty]\n", "--priors",
                  "relative")
    assert r.returncode == 0, r.stderr
    spec = {n: json.loads((src / "generated" / ".make" / f"{n}.spec").read_text())
            for n in ("hill", "uncertainty")}
    assert spec["uncertainty"]["priors"] == "relative" and "priors" not in spec["hill"]


def test_api_page_is_reread_when_the_library_is_newer(tmp_path, monkeypatch):
    """Sphinx re-reads a page only when its source changes; the API page's content is the
    library's docstrings, so the build marks it changed when any library file is newer."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("build_book_mod", PLANNER)
    bb = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bb)
    (tmp_path / "book").mkdir()
    (tmp_path / "src" / "trackmodel").mkdir(parents=True)
    api, lib = tmp_path / "book" / "api.md", tmp_path / "src" / "trackmodel" / "x.py"
    api.write_text("api")
    lib.write_text("x = 1")
    os.utime(api, (1000, 1000))
    os.utime(lib, (2000, 2000))
    monkeypatch.setattr(bb, "ROOT", tmp_path)
    monkeypatch.setattr(bb, "BOOK", tmp_path / "book")
    bb._refresh_api_page()
    assert api.stat().st_mtime > 2000                  # newer than the library: re-read
    os.utime(api, (3000, 3000))
    bb._refresh_api_page()
    assert api.stat().st_mtime == 3000                 # already newer: left alone


def test_warm_kernels_refuses_an_unknown_model_in_one_line():
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "warm_kernels.py"), "nonlinear"],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "model" in r.stderr and "nonlinear" in r.stderr and "linear, contact" in r.stderr
