#!/usr/bin/env python3
"""Run one book notebook (MyST markdown) with papermill, at one speed, into one output folder.

    python scripts/run_notebook.py NOTEBOOK [--speed KMH] [--params FILE|NAME]
                                   [--priors FILE|NAME] [--out DIR]

NOTEBOOK is a name (``hill`` -> ``notebooks/hill.md``) or a path to a MyST-markdown notebook.

What it does, in order:

1. checks the inputs (the speed, the parameter set, the priors, the notebook's ``parameters``
   cell) and exits with status 2 and one line on stderr if one is bad;
2. reads the notebook with jupytext (in memory: no ``.ipynb`` is ever written next to the source),
   fills the placeholders ``{{speed_kmh}}``, ``{{tag}}`` and ``{{params}}`` in its markdown cells
   (figure labels and titles unique per speed), and sets the ``trackride`` kernel;
3. executes it with papermill in a temporary sibling folder of ``--out`` (working directory = that
   folder, so every file the notebook writes lands beside the executed notebook), injecting the
   parameters that its ``parameters`` cell declares: ``speed_kmh`` (km/h), ``params`` and
   ``priors`` (empty unless ``--priors`` names a file or a shipped name: the notebook then
   chooses, :func:`trackmodel.uncertainty.default_priors`);
4. on success replaces ``--out`` by the new folder in one rename; on failure removes the temporary
   folder (the previous good run stays), names the notebook, the speed and the failing cell with
   its line in the source, and exits with status 1.

The layout of the outputs is described in ``book/LAYOUT.md``.
"""
from __future__ import annotations

import argparse
import ast
import json
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
KERNEL = "trackride"
CELL_TIMEOUT_S = 600
EXIT_BAD_INPUT = 2
EXIT_NOTEBOOK_FAILED = 1
INPUT_DIR = "_input"     # a user's parameter file, copied into the run (not figure data)


class BadInput(Exception):
    """Invalid command-line input: reported as one line, exit status 2."""


def tag_for(speed_kmh: float | None) -> str:
    """Folder name of a run: ``v10`` for 10 km/h, ``v8p05`` for 8.05 km/h, ``once`` without speed."""
    if speed_kmh is None:
        return "once"
    return "v" + f"{float(speed_kmh):g}".replace(".", "p").replace("-", "m")


def speed_text(speed_kmh: float) -> str:
    return f"{float(speed_kmh):g}"


def resolve_notebook(arg: str) -> Path:
    p = Path(arg)
    if p.suffix == "" and "/" not in arg:
        p = NOTEBOOKS / f"{arg}.md"
    if not p.is_file():
        known = ", ".join(sorted(q.stem for q in NOTEBOOKS.glob("*.md")))
        raise BadInput(f"notebook: no such notebook {arg!r} ({p}); known: {known}")
    return p.resolve()


def check_params(value: str) -> str:
    """Validate the parameter set now (one clear line) and return what the notebook gets."""
    from trackmodel.params import ParameterError, load_params

    path = Path(value)
    arg = str(path.resolve()) if path.is_file() else value
    try:
        p = load_params(arg)
        from trackmodel.model import state_space
        import numpy as np
        lam = np.linalg.eigvals(state_space(p).A)
        if np.any(lam.real >= 0):
            raise BadInput(f"params {value}: the model is not asymptotically stable (largest real "
                           f"part of an eigenvalue {lam.real.max():.3g} 1/s); allowed: all < 0")
    except ParameterError as exc:
        msg = str(exc).splitlines()[0]
        raise BadInput(msg if msg.startswith("params") else f"params: {msg}") from None
    return arg


def check_priors(value: str, params: str) -> str:
    """Validate a priors file or shipped name against the build's set (one clear line) and
    return what the notebook gets (a file as its absolute path, '' for none)."""
    if not value:
        return ""
    from trackmodel.uncertainty import PriorError, load_priors

    path = Path(value)
    arg = str(path.resolve()) if path.is_file() else value
    try:
        load_priors(arg, base=params)
    except PriorError as exc:
        raise BadInput(str(exc).splitlines()[0]) from None
    return arg


def check_speed(value) -> float:
    from trackmodel.inputs import InputError
    from trackmodel.pipeline import check_speed_kmh

    try:
        return check_speed_kmh(value)
    except InputError as exc:
        raise BadInput(str(exc).splitlines()[0]) from None


def declared_parameters(nb) -> tuple[int | None, set[str]]:
    """Index of the cell tagged ``parameters`` and the names it assigns."""
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code" and "parameters" in cell.get("metadata", {}).get("tags", []):
            names: set[str] = set()
            try:
                tree = ast.parse(cell.source)
            except SyntaxError:
                return i, names
            for node in tree.body:
                targets = node.targets if isinstance(node, ast.Assign) else (
                    [node.target] if isinstance(node, ast.AnnAssign) else [])
                for t in targets:
                    if isinstance(t, ast.Name):
                        names.add(t.id)
            return i, names
    return None, set()


def fill_placeholders(nb, values: dict[str, str]) -> None:
    pattern = re.compile(r"\{\{\s*(" + "|".join(map(re.escape, values)) + r")\s*\}\}")
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = pattern.sub(lambda m: values[m.group(1)], cell.source)


def code_cell_lines(md_text: str) -> list[int]:
    """Line number (1-based) in the .md source of the first code line of each code cell, in
    order (the fence's line for an empty cell); options (``:tags:``) and blanks are skipped."""
    out: list[int] = []
    lines = md_text.splitlines()
    n = 0
    while n < len(lines):
        if lines[n].strip().startswith("```{code-cell}"):
            fence, n = n + 1, n + 1
            first = None
            while n < len(lines) and not lines[n].strip().startswith("```"):
                st = lines[n].strip()
                if first is None and st and not st.startswith(":"):
                    first = n + 1
                n += 1
            out.append(first or fence)
        n += 1
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebook", help="notebook name (notebooks/<name>.md) or path")
    ap.add_argument("--speed", default=None, help="vehicle speed [km/h] (parameter speed_kmh)")
    ap.add_argument("--params", default="reference",
                    help="parameter file (.toml/.json) or shipped set name (default: reference)")
    ap.add_argument("--priors", default="",
                    help="priors file (.toml) or shipped name for the uncertainty page "
                         "(default: none named; the page uses the reference priors for the "
                         "reference set, priors relative to the set for any other)")
    ap.add_argument("--out", default=None,
                    help="output folder (default: book/generated/<notebook>/<tag>)")
    ap.add_argument("--out-root", default=None,
                    help="put the run in <out-root>/<notebook>/<tag> (instead of --out)")
    ap.add_argument("--progress", default="", help="label printed with the progress lines")
    a = ap.parse_args(argv)

    try:
        path = resolve_notebook(a.notebook)
        name = path.stem
        speed = None if a.speed in (None, "") else check_speed(a.speed)
        params = check_params(a.params)
        priors = check_priors(a.priors, params)
        tag = tag_for(speed)
        if a.out:
            out = Path(a.out)
        else:
            out = Path(a.out_root or ROOT / "book" / "generated") / name / tag
        import jupytext

        md_text = path.read_text(encoding="utf-8")
        nb = jupytext.reads(md_text, fmt="md:myst")
        p_index, declared = declared_parameters(nb)
        if speed is not None and "speed_kmh" not in declared:
            raise BadInput(f"speed: notebook {name} has no parameter speed_kmh (it runs once); "
                           "allowed: no --speed")
        if speed is None and "speed_kmh" in declared:
            raise BadInput(f"speed: notebook {name} needs --speed (it declares speed_kmh)")
    except BadInput as exc:
        sys.stderr.write(f"run_notebook: error: {exc}\n")
        return EXIT_BAD_INPUT

    # a user's parameter file is copied into the run (``_input/<file name>``) and the notebook
    # gets that relative path: the run is self-contained and no page shows a path of this machine
    params_file = Path(params) if os.sep in params else None
    params_arg = f"{INPUT_DIR}/{params_file.name}" if params_file else params
    priors_file = Path(priors) if os.sep in priors else None   # the same, for a priors file
    priors_arg = f"{INPUT_DIR}/{priors_file.name}" if priors_file else priors
    parameters = {}
    if speed is not None:
        parameters["speed_kmh"] = speed
    if "params" in declared:
        parameters["params"] = params_arg
    if "priors" in declared and priors:
        parameters["priors"] = priors_arg
    from trackmodel.params import load_params
    build_set = load_params(params)
    fill_placeholders(nb, {"speed_kmh": "" if speed is None else speed_text(speed), "tag": tag,
                           "params": build_set.name})
    nb.metadata["kernelspec"] = {"name": KERNEL, "display_name": "Python (trackride)",
                                 "language": "python"}
    nb.metadata.pop("jupytext", None)

    label = f"{name} @ {speed_text(speed)} km/h" if speed is not None else name
    prefix = f"[run{(' ' + a.progress) if a.progress else ''}]"
    print(f"{prefix} {label} ...", flush=True)
    t0 = time.monotonic()

    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    from trackmodel._tools import current_umask

    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    os.chmod(tmp, 0o777 & ~current_umask())   # mkdtemp makes 0700; a run follows the umask
    for src_file, arg in ((params_file, params_arg), (priors_file, priors_arg)):
        if src_file:
            (tmp / INPUT_DIR).mkdir(exist_ok=True)
            shutil.copyfile(src_file, tmp / arg)
    env_backup = dict(os.environ)
    os.environ["PYTHONPATH"] = os.pathsep.join(
        [str(NOTEBOOKS)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
    os.environ.setdefault("PYTHONHASHSEED", "0")
    os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
    os.environ["JUPYTER_PLATFORM_DIRS"] = "1"
    os.environ["TRACKRIDE_RUN_TAG"] = tag
    # the build's parameter set, recorded by booktools.save_json in every run's metrics.json
    os.environ["TRACKRIDE_PARAMS_NAME"] = build_set.name
    os.environ["TRACKRIDE_PARAMS_DIGEST"] = build_set.digest()
    os.environ["TRACKRIDE_PARAMS_SOURCE"] = params_file.name if params_file else "shipped"
    import logging
    import papermill
    from papermill.exceptions import PapermillExecutionError

    logging.getLogger("papermill").setLevel(logging.ERROR)
    target = tmp / f"{name}.ipynb"
    try:
        papermill.execute_notebook(nb, str(target), parameters=parameters, kernel_name=KERNEL,
                                   language="python", progress_bar=False, log_output=False,
                                   request_save_on_cell_execute=False, cwd=str(tmp),
                                   execution_timeout=CELL_TIMEOUT_S,
                                   kernel_manager_class=_ipc_kernel_manager(),
                                   # the kernel's own log (shutdown chatter); cell errors are
                                   # reported from the notebook's outputs, not from this log
                                   extra_arguments=["--IPKernelApp.log_level=CRITICAL"])
    except PapermillExecutionError as exc:
        # papermill's index counts its injected parameters cell (right after the notebook's own
        # parameters cell): map it back to the source notebook's cell, by index, not by text
        idx = exc.cell_index
        if parameters:
            if p_index is not None and idx > p_index:
                idx -= 1
        src_cell = nb.cells[idx] if 0 <= idx < len(nb.cells) else None
        src_index = (sum(1 for c in nb.cells[:idx] if c.cell_type == "code")
                     if src_cell is not None and src_cell.cell_type == "code" else None)
        lines = code_cell_lines(md_text)
        line = lines[src_index] if src_index is not None and src_index < len(lines) else None
        tags = src_cell.get("metadata", {}).get("tags", []) if src_cell is not None else []
        where = f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}"
        where += f":{line}" if line else ""
        if tags:
            where += f", tags {','.join(tags)}"
        failed = Path(tempfile.gettempdir()) / f"trackride-failed-{name}-{tag}.ipynb"
        if target.exists():
            shutil.copyfile(target, failed)
        shutil.rmtree(tmp, ignore_errors=True)
        first = next((ln for ln in (exc.source or "").splitlines() if ln.strip()), "")
        speed_msg = f"at speed {speed_text(speed)} km/h" if speed is not None else "(run once)"
        sys.stderr.write(
            f"{prefix} FAILED: notebook {name} {speed_msg}, code cell "
            f"{'?' if src_index is None else src_index + 1} "
            f"({where}: {first.strip()[:70]}): {exc.ename}: "
            f"{str(exc.evalue).splitlines()[0] if exc.evalue else ''}\n"
            f"{prefix}   executed copy with the traceback: {failed}\n"
            f"{prefix}   the previous good run (if any) is left in {out}\n")
        return EXIT_NOTEBOOK_FAILED
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        os.environ.clear()
        os.environ.update(env_backup)

    # the run's own record, _run.json (status, time, versions, BLAS kernel): scripts/edition.py
    import edition
    edition.write_run_record(tmp, edition.run_record(
        name, tag, speed, {"name": build_set.name, "digest": build_set.digest(),
                           "file": params_file.name if params_file else "shipped"},
        time.monotonic() - t0))
    _strip_volatile(target)
    old = None
    if out.exists():
        old = out.parent / f".{out.name}.old-{os.getpid()}"
        os.replace(out, old)
    os.replace(tmp, out)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
    files = sorted(p.name for p in out.iterdir())
    print(f"{prefix} {label} ok ({time.monotonic() - t0:.1f} s) -> "
          f"{out.relative_to(ROOT) if out.is_relative_to(ROOT) else out}: {', '.join(files)}",
          flush=True)
    return 0


def _ipc_kernel_manager():
    """A kernel manager talking to the kernel over local IPC sockets (no TCP port, no warning)."""
    from jupyter_client.manager import AsyncKernelManager
    from traitlets import CaselessStrEnum

    class IPCKernelManager(AsyncKernelManager):
        transport = CaselessStrEnum(["tcp", "ipc"], default_value="ipc", config=True)

    return IPCKernelManager


READER_TAGS = ("hide-input", "remove-input", "remove-cell", "hide-cell", "hide-output",
               "remove-output")


def _for_readers(data: dict) -> None:
    """What the book shows of an executed notebook: results first, code a click away.

    Every code cell without a display tag of its own gets ``hide-input`` (its code collapsed
    behind a toggle, its output shown); the notebook's own ``parameters`` cell (its defaults) is
    removed from the page, so the parameters appear once, in full view, as papermill injected
    them for this run.
    """
    for cell in data.get("cells", []):
        if cell.get("cell_type") != "code":
            continue
        tags = cell.setdefault("metadata", {}).setdefault("tags", [])
        if "parameters" in tags and "injected-parameters" not in tags:
            tags.append("remove-cell")
        elif "injected-parameters" not in tags and not any(t in tags for t in READER_TAGS):
            tags.append("hide-input")


def _strip_volatile(nb_path: Path) -> None:
    """Drop papermill's timestamps and durations so that identical runs give identical notebooks;
    tag the cells for readers (:func:`_for_readers`)."""
    data = json.loads(nb_path.read_text(encoding="utf-8"))
    _for_readers(data)
    pm = data.get("metadata", {}).get("papermill", {})
    for key in ("start_time", "end_time", "duration", "input_path", "output_path"):
        pm.pop(key, None)
    for cell in data.get("cells", []):
        cpm = cell.get("metadata", {}).get("papermill", {})
        for key in ("start_time", "end_time", "duration"):
            cpm.pop(key, None)
        cell.get("metadata", {}).get("execution", {}).clear()
    nb_path.write_text(json.dumps(data, indent=1, sort_keys=True, ensure_ascii=False) + "\n",
                       encoding="utf-8")


if __name__ == "__main__":
    sys.exit(main())
