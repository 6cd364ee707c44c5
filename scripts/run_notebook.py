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
   chooses, :func:`trackmodel.priors.default_priors`);
4. on success records every file of the run (name, size, sha256) in ``_manifest.json``
   (the book build checks it) and replaces ``--out`` by the new folder in one rename; on
   failure removes the temporary folder (the previous good run stays), names the notebook, the
   speed and the failing cell with its line in the source, and exits with status 1.  A cell that
   runs longer than the cell timeout (``--cell-timeout``, ``$CELL_TIMEOUT``, default 600 s;
   ``make book CELL_TIMEOUT=...``) or a kernel that dies is reported the same way (the limit,
   the saved copy), exit status 2.

The output folder is checked first (``--out``/``--out-root``: one line, exit 2, before any work).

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
MANIFEST = "_manifest.json"   # every file the run wrote: size and sha256 (not figure data)


def file_sha256(path: Path) -> str:
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def run_files(run_dir: Path) -> list[str]:
    """Every file of a run folder (relative POSIX paths, sorted), the manifest excluded."""
    return sorted(q.relative_to(run_dir).as_posix() for q in run_dir.rglob("*")
                  if q.is_file() and q.name != MANIFEST)


def write_manifest(run_dir: Path) -> Path:
    """Record every file of a finished run (name, size [bytes], sha256) in ``_manifest.json``:
    the build checks it before it publishes the run (scripts/build_book.py)."""
    files = {name: {"size": (run_dir / name).stat().st_size,
                    "sha256": file_sha256(run_dir / name)} for name in run_files(run_dir)}
    path = run_dir / MANIFEST
    path.write_text(json.dumps({"files": files}, indent=1, sort_keys=True) + "\n",
                    encoding="utf-8")
    return path


def manifest_problem(run_dir: Path) -> str | None:
    """Why a run folder is not what its run wrote (a reason naming the file), or None."""
    path = run_dir / MANIFEST
    try:
        files = json.loads(path.read_text(encoding="utf-8"))["files"]
        if not isinstance(files, dict):
            raise ValueError
    except FileNotFoundError:
        return f"no {MANIFEST} (a run of an older build, or interrupted)"
    except (OSError, ValueError, KeyError, TypeError):
        return f"its {MANIFEST} is unreadable"
    present = set(run_files(run_dir))
    for name in sorted(files):
        if name not in present:
            return f"{name} is missing"
        f = run_dir / name
        try:
            if f.stat().st_size != files[name]["size"]:
                return (f"{name} changed since the run ({f.stat().st_size} bytes, the run wrote "
                        f"{files[name]['size']})")
            if file_sha256(f) != files[name]["sha256"]:
                return f"{name} changed since the run (sha256 differs)"
        except (OSError, KeyError, TypeError):
            return f"{name} is unreadable or not in the manifest's format"
    extra = sorted(present - set(files))
    if extra:
        return f"{extra[0]} was not written by the run"
    return None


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
    from trackmodel.priors import PriorError, load_priors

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


def check_timeout(value) -> float:
    """The cell timeout [s]: ``value``, else ``$CELL_TIMEOUT``, else :data:`CELL_TIMEOUT_S`."""
    if value in (None, ""):
        value = os.environ.get("CELL_TIMEOUT") or CELL_TIMEOUT_S
    try:
        t = float(value)
    except (TypeError, ValueError):
        t = float("nan")
    if not (0 < t <= 86400):
        raise BadInput(f"cell timeout: got {value!r}; allowed: seconds, 0 < t <= 86400 "
                       "(CELL_TIMEOUT=..., --cell-timeout)")
    return t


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
    ap.add_argument("--cell-timeout", default=None,
                    help=f"longest time [s] one cell may run (default {CELL_TIMEOUT_S}, or "
                         "$CELL_TIMEOUT; make book CELL_TIMEOUT=...); a cell that passes it is "
                         "reported like a cell that raises, exit status 2")
    a = ap.parse_args(argv)

    try:
        path = resolve_notebook(a.notebook)
        name = path.stem
        speed = None if a.speed in (None, "") else check_speed(a.speed)
        params = check_params(a.params)
        priors = check_priors(a.priors, params)
        timeout = check_timeout(a.cell_timeout)
        tag = tag_for(speed)
        if a.out:
            out = Path(a.out)
        else:
            out = Path(a.out_root or ROOT / "book" / "generated") / name / tag
        # the destination first, before any work (a folder replaced by one rename)
        from trackmodel._tools import check_writable
        check_writable(out, "--out-root" if a.out_root and not a.out else "--out", folder=True,
                       error=BadInput)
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
    from nbclient.exceptions import CellTimeoutError, DeadKernelError
    from papermill.exceptions import PapermillExecutionError

    # papermill's log (nbclient's too: "Timeout waiting for execute reply"): a failure is
    # reported below in one place, from the notebook's outputs
    logging.getLogger("papermill").setLevel(logging.CRITICAL)
    target = tmp / f"{name}.ipynb"
    try:
        papermill.execute_notebook(nb, str(target), parameters=parameters, kernel_name=KERNEL,
                                   language="python", progress_bar=False, log_output=False,
                                   # saved as each cell starts: a cell that hangs
                                   # leaves a copy that shows where it stopped
                                   request_save_on_cell_execute=True, cwd=str(tmp),
                                   execution_timeout=timeout,
                                   kernel_manager_class=_ipc_kernel_manager(),
                                   # the kernel's own log (shutdown chatter); cell errors are
                                   # reported from the notebook's outputs, not from this log
                                   extra_arguments=["--IPKernelApp.log_level=CRITICAL"])
    except (PapermillExecutionError, CellTimeoutError, DeadKernelError) as exc:
        if isinstance(exc, PapermillExecutionError):
            idx = exc.cell_index
            what = (f"{exc.ename}: "
                    f"{str(exc.evalue).splitlines()[0] if exc.evalue else ''}")
            status = EXIT_NOTEBOOK_FAILED
        else:
            # a cell that hangs (or a kernel that died) is a fault of the run, not of the code:
            # the saved copy tells which cell was running, the last one papermill started
            idx = _last_started_cell(target)
            what = (f"timed out after {timeout:g} s (the cell timeout: make book "
                    f"CELL_TIMEOUT=seconds, run_notebook.py --cell-timeout)"
                    if isinstance(exc, CellTimeoutError) else
                    f"the kernel died ({str(exc).splitlines()[0][:80]})")
            status = EXIT_BAD_INPUT
        src_index, where, first = _locate(nb, idx, bool(parameters), p_index, md_text, path)
        failed = Path(tempfile.gettempdir()) / f"trackride-failed-{name}-{tag}.ipynb"
        copy_note = ("executed copy with the traceback"
                     if isinstance(exc, PapermillExecutionError) else "executed copy, as it stopped")
        if target.exists():
            shutil.copyfile(target, failed)
        else:
            copy_note = "no executed copy was saved; would have been"
        shutil.rmtree(tmp, ignore_errors=True)
        speed_msg = f"at speed {speed_text(speed)} km/h" if speed is not None else "(run once)"
        sys.stderr.write(
            f"{prefix} FAILED: notebook {name} {speed_msg}, code cell "
            f"{'?' if src_index is None else src_index + 1} "
            f"({where}: {first[:70]}): {what}\n"
            f"{prefix}   {copy_note}: {failed}\n"
            f"{prefix}   the previous good run (if any) is left in {out}\n")
        return status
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
    write_manifest(tmp)                        # last: every file of the run, as written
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


def _last_started_cell(executed: Path) -> int:
    """Index (in the executed notebook) of the last cell papermill started: the one running
    when the run stopped (-1 if none is recorded)."""
    try:
        cells = json.loads(executed.read_text(encoding="utf-8")).get("cells", [])
    except (OSError, ValueError):
        return -1
    started = [i for i, c in enumerate(cells)
               if c.get("metadata", {}).get("papermill", {}).get("start_time")]
    return started[-1] if started else -1


def _locate(nb, idx: int, injected: bool, p_index, md_text: str, path: Path):
    """The source notebook's code cell (0-based among code cells, or None), ``file:line[, tags]``
    and its first line, for cell ``idx`` of the executed notebook.

    papermill's index counts its injected parameters cell (right after the notebook's own
    parameters cell): it is mapped back to the source notebook's cell, by index, not by text.
    """
    if injected and p_index is not None and idx > p_index:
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
    first = next((ln.strip() for ln in (src_cell.source if src_cell is not None else "")
                  .splitlines() if ln.strip()), "")
    return src_index, where, first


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
