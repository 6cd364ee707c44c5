#!/usr/bin/env python3
"""Compile CPU time of the numba kernels on an empty cache, old code against new, side by side.

    .venv/bin/python benchmarks/bench_compile.py [--old main] [--repeat 1] [--parallel]

``old`` is the library of a git revision (``git archive`` of ``src/`` into a temporary
directory), ``new`` this worktree's ``src/``.  Each side runs in fresh processes with an empty
``NUMBA_CACHE_DIR`` (nothing cached, as on a fresh clone): the first call of each entry (a
linear simulate of the hill at 25 km/h, a streaming sweep with reductions, a contact simulate
without and with limits) is timed in CPU seconds of the process (``time.process_time``: the
machine is shared, wall time is not steady), and numba's compile events give each compiled
function's own CPU time (exclusive of the functions it compiles in turn).  A second process on
the same, now filled, cache times the warm path (loading the cached code).  ``--parallel``
also starts two cold processes at once on one empty cache (as ``make book`` runs two notebooks
at a time), and reports their CPU time against a single one, and a warm-up split by model
(a linear-only and a contact-only process at once) followed by a full process.  Not a test;
nothing is asserted.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CHILD = r"""
import json, os, sys, time
t0 = time.process_time()
import numpy as np
import numba
from numba.core import event
out = {"import_numba": time.process_time() - t0, "kernels": {}, "entries": {}}
stack = []

class L(event.Listener):
    def on_start(self, ev):
        stack.append([time.process_time(), 0.0])
    def on_end(self, ev):
        t_start, inner = stack.pop()
        total = time.process_time() - t_start
        if stack:
            stack[-1][1] += total
        d = ev.data["dispatcher"]
        name = d.py_func.__module__.split(".")[-1] + "." + d.py_func.__name__
        k = out["kernels"].setdefault(name, [0, 0.0])
        k[0] += 1
        k[1] += total - inner

event.register("numba:compile", L())
sys.path.insert(0, os.environ["BENCH_SCRIPTS"])
from warm_kernels import MODELS, cases    # the cases make book's warm-up runs
only = os.environ.get("BENCH_ONLY")         # "linear" or "contact": that model's cases only
for model in MODELS:
    if only and only != model:
        continue
    for name, f in cases(model):
        t = time.process_time()
        f()
        out["entries"][name] = time.process_time() - t
out["total"] = time.process_time() - t0
print("JSON" + json.dumps(out))
"""


def _child(src: Path, cache: str, env_extra=None) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(src), NUMBA_CACHE_DIR=cache, OPENBLAS_NUM_THREADS="1",
               BENCH_SCRIPTS=str(ROOT / "scripts"))
    env.update(env_extra or {})
    return subprocess.Popen([sys.executable, "-c", CHILD], env=env, stdout=subprocess.PIPE,
                            text=True)


def _result(p: subprocess.Popen) -> dict:
    so, _ = p.communicate()
    if p.returncode:
        raise SystemExit(f"child failed ({p.returncode})")
    return json.loads(next(ln for ln in so.splitlines() if ln.startswith("JSON"))[4:])


def _side(src: Path, parallel: bool) -> dict:
    with tempfile.TemporaryDirectory() as cache:
        cold = _result(_child(src, cache))
        warm = _result(_child(src, cache))
    res = {"cold": cold, "warm": warm}
    if parallel:
        with tempfile.TemporaryDirectory() as cache:
            ps = [_child(src, cache), _child(src, cache)]
            res["pair"] = [_result(p) for p in ps]
        with tempfile.TemporaryDirectory() as cache:     # a warm-up split by model, then a page
            ps = [_child(src, cache, {"BENCH_ONLY": m}) for m in ("linear", "contact")]
            res["warmup"] = [_result(p) for p in ps]
            res["after_warmup"] = _result(_child(src, cache))
    return res


def _old_src(rev: str, into: str) -> Path:
    tar = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "src"], check=True,
                         capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", into], input=tar, check=True)
    return Path(into) / "src"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", default="main", help="git revision of the old code (main)")
    ap.add_argument("--repeat", type=int, default=1, help="cold/warm runs per side (best kept)")
    ap.add_argument("--parallel", action="store_true", help="also two cold processes at once")
    a = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f}  ({time.strftime('%Y-%m-%d %H:%M')})")
    with tempfile.TemporaryDirectory() as tmp:
        old_src = _old_src(a.old, tmp)
        sides: dict[str, list[dict]] = {"old": [], "new": []}
        for _ in range(a.repeat):          # alternating, so a load change favours neither
            sides["old"].append(_side(old_src, a.parallel))
            sides["new"].append(_side(ROOT / "src", a.parallel))

    def best(side, *path):
        vals = []
        for r in sides[side]:
            v = r
            for p in path:
                v = v.get(p, {}) if isinstance(v, dict) else {}
            vals.append(v if isinstance(v, (int, float)) else float("nan"))
        return min(vals)

    print(f"\n{'CPU seconds (best of %d)' % a.repeat:48s} {'old':>8s} {'new':>8s}")
    names = sorted(set(sides["old"][0]["cold"]["kernels"]) | set(sides["new"][0]["cold"]["kernels"]))
    print("compile, per function (own time; [n] specialisations):")
    for n in names:
        cells = []
        for s in ("old", "new"):
            k = sides[s][0]["cold"]["kernels"].get(n)
            v = min((r["cold"]["kernels"].get(n, [0, float("nan")])[1] for r in sides[s]))
            cells.append(f"{v:6.2f} [{k[0]}]" if k else f"{'-':>10s}")
        print(f"  {n:46s} {cells[0]:>10s} {cells[1]:>10s}")
    for tag, label in (("cold", "first call, empty cache"), ("warm", "first call, warm cache")):
        print(f"{label}:")
        for e in sides["old"][0][tag]["entries"]:
            print(f"  {e:46s} {best('old', tag, 'entries', e):8.2f} {best('new', tag, 'entries', e):8.2f}")
        print(f"  {'import numba':46s} {best('old', tag, 'import_numba'):8.2f} "
              f"{best('new', tag, 'import_numba'):8.2f}")
        print(f"  {'process total':46s} {best('old', tag, 'total'):8.2f} {best('new', tag, 'total'):8.2f}")
    if a.parallel:
        print("two cold processes at once on one empty cache (CPU s of each):")
        for s in ("old", "new"):
            pair = sides[s][0]["pair"]
            print(f"  {s}: {pair[0]['total']:.2f} + {pair[1]['total']:.2f}  (one alone: "
                  f"{sides[s][0]['cold']['total']:.2f})")
        print("warm-up split by model (a linear and a contact process at once, one empty cache),")
        print("then one full process (CPU s):")
        for s in ("old", "new"):
            w = sides[s][0]["warmup"]
            print(f"  {s}: linear {w[0]['total']:.2f} + contact {w[1]['total']:.2f}, then "
                  f"{sides[s][0]['after_warmup']['total']:.2f}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
