"""Private helpers shared by the modules of the package (not part of the public API).

One home for the generic numerics and the input validation that several modules need (the
pvlib-python ``tools`` pattern); the public modules re-export what users call:

* **Validation** -- :func:`check_number`, :func:`check_int`, :func:`check_range`,
  :func:`check_choice` and :func:`field_error` write the package's one-line messages
  ``"<field>: got <value> [unit]; allowed: <what is allowed>"`` (GUIDE: bad input gets one clear
  line naming the field and the allowed range); :func:`rule_error` writes the same line for a
  rule stated in words.  Each raises the exception class it is given
  (:class:`trackmodel.params.ParameterError`, :class:`trackmodel.inputs.InputError`, ...), by
  default :class:`TrackmodelError`, the package's one base (a :class:`ValueError`).
* **The first crossing of sampled values** -- :func:`first_crossing_sampled`, for values known
  only at sampled speeds (interpolation between the two samples that bracket the first
  crossing, linear or log-log; re-exported as :func:`trackmodel.metrics.first_crossing_sampled`);
  a function that can be evaluated anywhere goes to the one speed search,
  :func:`trackmodel.search.first_crossing`.
* **Piecewise-linear evaluation** -- :func:`pwl_eval`, the right-continuous value and slope of a
  piecewise-linear function with jumps, and :func:`chord_slope`, its segments' slopes (roads,
  station inputs; used by :mod:`trackmodel.inputs` and :mod:`trackmodel.roadgrid`).
* **Files** -- :func:`atomic_write_text`, :func:`atomic_write_texts` (several files as one),
  :func:`check_writable` (a destination checked before any work: one line naming the option),
  :func:`current_umask`.
"""
from __future__ import annotations

import contextlib
import math
import numbers
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

__all__ = ["TrackmodelError", "atomic_write_text", "atomic_write_texts", "check_writable", "current_umask",
           "field_error", "rule_error", "check_number", "check_int",
           "check_range", "check_choice", "first_crossing_sampled",
           "pwl_eval", "chord_slope"]


def current_umask() -> int:
    """The process's file-creation mask (read without changing it for long)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: "str | Path", text: str) -> Path:
    """Write ``text`` to ``path`` through a temporary file in the same folder, then rename.

    A failure never leaves a half-written file; the file gets the permissions of an ordinary
    new file under the user's umask (``mkstemp`` alone would make it ``0600``).

    Parameters
    ----------
    path : str or Path
        The file to write (its folder is created if missing).
    text : str
        The contents (written as UTF-8 with ``\\n`` line ends).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    atomic_write_texts({path: text})
    return path


def atomic_write_texts(files: "Mapping[str | Path, str]") -> list[Path]:
    """Write several files as one: all of them, or (after a failure) none of the new ones.

    Every text is written to a temporary file beside its destination, then the temporaries
    are renamed in turn.  A failure while writing removes the temporaries; a failure during
    the renames also puts back what the earlier renames replaced (a file that was there
    before is restored, a new one removed), so the destinations hold either all the new
    files or what they held before.  Only a kill between two renames (SIGKILL, power loss)
    can leave a mix; each file is whole either way.

    Parameters
    ----------
    files : mapping of path to str
        The files to write (their folders are created if missing) and their contents
        (written as UTF-8 with ``\\n`` line ends).

    Returns
    -------
    list of Path
        The paths, in the order given.
    """
    paths = [Path(f) for f in files]
    temps: list[Path] = []
    saved: dict[Path, Path | None] = {}      # destination -> a hard link to its old file
    done: list[Path] = []
    try:
        for path, text in zip(paths, files.values()):
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name, suffix=".tmp")
            temps.append(Path(tmp))
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
            os.chmod(tmp, 0o666 & ~current_umask())
        if len(paths) > 1:
            for path in paths:                 # keep the old files until every rename is done
                saved[path] = None
                if path.is_file():
                    keep = Path(tempfile.mktemp(dir=path.parent, prefix="." + path.name,
                                                suffix=".old"))
                    try:
                        os.link(path, keep)
                    except OSError:            # a file system without hard links
                        shutil.copy2(path, keep)
                    saved[path] = keep
        for tmp, path in zip(temps, paths):
            os.replace(tmp, path)
            done.append(path)
    except BaseException:
        for path in reversed(done):            # undo the renames made
            old = saved.get(path)
            with contextlib.suppress(OSError):    # the first error is the one raised
                if old is not None:
                    os.replace(old, path)
                else:
                    path.unlink()
        for tmp in temps:
            tmp.unlink(missing_ok=True)
        raise
    finally:
        for old in saved.values():
            if old is not None:
                old.unlink(missing_ok=True)
    return paths


def check_writable(path: "str | Path", field: str, *, folder: bool = False,
                   error: type | None = None) -> Path:
    """Check that ``path`` can be written, before any work: one line naming ``field``.

    The checks :func:`atomic_write_text` (and a folder replaced by a rename) would fail later:
    an existing part of the path that is a file where a folder is needed, a file asked for
    where a folder is (or the reverse), and a folder (the nearest existing one, where the
    missing ones would be created) that the user may not write.

    Parameters
    ----------
    path : str or Path
        The file (or, with ``folder=True``, the folder) to be written.
    field : str
        The option named in the message (``'--out'``).
    folder : bool
        ``path`` is a folder to write into (default: a file).
    error : type, optional
        Exception class raised (default :class:`TrackmodelError`, a ``ValueError``).

    Returns
    -------
    Path
        ``path``, unchanged.

    Raises
    ------
    error
        ``"<field>: cannot write <path>: <reason>"``.
    """
    path = Path(path)
    error = error or TrackmodelError

    def fail(reason: str):
        raise error(f"{field}: cannot write {path}: {reason}")

    if path.exists() or path.is_symlink():
        if folder and not path.is_dir():
            fail("it is a file, not a folder")
        if not folder and path.is_dir():
            fail("it is a folder, not a file")
        target = path if folder else path.parent
    else:
        target = path.parent
    # the nearest existing ancestor: the folders below it would be created
    missing = not target.exists()
    while not target.exists() and not target.is_symlink() and target != target.parent:
        target = target.parent
    if not target.is_dir():
        fail("its parent is a file" if target == path.parent else f"{target} is a file, not a "
             "folder")
    if not os.access(target, os.W_OK | os.X_OK):
        fail(f"{'no permission to create folders in' if missing else 'no permission to write'}"
             f" {target}")
    return path


# -- validation: one line naming the field, the value and what is allowed --------------------
class TrackmodelError(ValueError):
    """Bad input to trackmodel: one line ``"<field>: got <value>; allowed: <what is allowed>"``.

    The base of the package's exceptions (:class:`trackmodel.params.ParameterError`,
    :class:`trackmodel.inputs.InputError`, :class:`trackmodel.timeresp.SolverError`,
    :class:`trackmodel.priors.PriorError`); a :class:`ValueError`, so ``except ValueError``
    catches it too.
    """


def rule_error(field: str, problem: str | None, allowed: str, *,
               error: type[Exception] = TrackmodelError) -> Exception:
    """The exception for input that breaks a rule: ``"<field>: <problem>; allowed: <allowed>"``.

    For a value that is simply out of range use :func:`field_error` (``"got <value>"``); this
    form states what is wrong in words (``"unknown output 'x'"``, ``"missing"``), or, with
    ``problem=None``, only what is allowed (``"<field>: allowed: <allowed>"``).

    Parameters
    ----------
    field : str
        The name the user wrote (a parameter key, ``--option``, argument name).
    problem : str or None
        What is wrong, in words; None to state only what is allowed.
    allowed : str
        What is allowed, in words or as a range.
    error : type
        Exception class to build (default :class:`TrackmodelError`).

    Returns
    -------
    Exception
        An instance of ``error`` (to ``raise``), its message one line.
    """
    head = f"{field}: {problem}; " if problem is not None else f"{field}: "
    return error(f"{head}allowed: {allowed}")


def _shown(value: Any, fmt: str) -> str:
    if fmt == "g" and isinstance(value, numbers.Real) and not isinstance(value, bool):
        return format(float(value), "g")
    if fmt == "s":
        return str(value)
    return repr(value)


def field_error(field: str, value: Any, allowed: str, *, unit: str | None = None,
                error: type[Exception] = TrackmodelError, fmt: str = "r") -> Exception:
    """The exception for a bad value: ``"<field>: got <value>[ <unit>]; allowed: <allowed>"``.

    Parameters
    ----------
    field : str
        The name the user wrote (a parameter key, ``--option``, argument name).
    value : object
        The value received, shown with ``repr`` (``fmt='r'``), ``format(value, 'g')``
        (``fmt='g'``, numbers only) or ``str`` (``fmt='s'``).
    allowed : str
        What is allowed, in words or as a range (``"finite and > 0"``, ``"0 < speed <= 150"``).
    unit : str, optional
        Unit written after the value (e.g. ``'m'``, ``'km/h'``).
    error : type
        Exception class to build (default :class:`TrackmodelError`).
    fmt : {'r', 'g', 's'}
        How the value is shown (see ``value``).

    Returns
    -------
    Exception
        An instance of ``error`` (to ``raise``), its message one line.
    """
    got = _shown(value, fmt) + (f" {unit}" if unit else "")
    return rule_error(field, f"got {got}", allowed, error=error)


def _bound_words(field: str, lo, hi, lo_open: bool, hi_open: bool, fmt_b: str = "g") -> str:
    if lo is not None and hi is not None:
        return (f"{format(lo, fmt_b)} {'<' if lo_open else '<='} {field} "
                f"{'<' if hi_open else '<='} {format(hi, fmt_b)}")
    if lo is not None:
        return f"finite and {'>' if lo_open else '>='} {format(lo, fmt_b)}"
    if hi is not None:
        return f"finite and {'<' if hi_open else '<='} {format(hi, fmt_b)}"
    return "finite"


def check_number(value: Any, field: str, *, lo: float | None = None, hi: float | None = None,
                 lo_open: bool = True, hi_open: bool = False, unit: str | None = None,
                 allowed: str | None = None, error: type[Exception] = TrackmodelError,
                 fmt: str = "r") -> float:
    """A finite real number within optional bounds, as a float; else one clear error line.

    Parameters
    ----------
    value : object
        What was received (a number, or anything :class:`float` accepts except a bool).
    field : str
        Name of the field in the message.
    lo, hi : float, optional
        Bounds, in the unit of the value; ``None`` for none.
    lo_open, hi_open : bool
        Whether each bound is excluded (default: ``lo < value <= hi``).
    unit : str, optional
        Unit written after the value in the message.
    allowed : str, optional
        The "allowed" text; by default built from the bounds (``"finite and > 0"``,
        ``"0 < field <= 90"``).
    error : type
        Exception class raised (default :class:`TrackmodelError`).
    fmt : {'r', 'g', 's'}
        How the value is shown in the message (see :func:`field_error`).

    Returns
    -------
    float
        The value, in its unit.
    """
    words = allowed if allowed is not None else _bound_words(field, lo, hi, lo_open, hi_open)
    if isinstance(value, bool):
        raise field_error(field, value, words, unit=unit, error=error)
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise field_error(field, value, words, error=error) from None
    ok = math.isfinite(x)
    if ok and lo is not None:
        ok = x > lo if lo_open else x >= lo
    if ok and hi is not None:
        ok = x < hi if hi_open else x <= hi
    if not ok:
        raise field_error(field, value, words, unit=unit, error=error, fmt=fmt)
    return x


def check_int(value: Any, field: str, *, lo: int | None = None, hi: int | None = None,
              allowed: str | None = None, error: type[Exception] = TrackmodelError,
              integral_float: bool = True) -> int:
    """An integer within optional inclusive bounds; else one clear error line.

    Parameters
    ----------
    value : object
        What was received (an integer, or an integral float such as ``5.0`` if
        ``integral_float``; never a bool).
    field : str
        Name of the field in the message.
    lo, hi : int, optional
        Inclusive bounds [-]; ``None`` for none.
    allowed : str, optional
        The "allowed" text; by default ``"an integer >= lo"`` or ``"an integer in [lo, hi]"``.
    error : type
        Exception class raised (default :class:`TrackmodelError`).
    integral_float : bool
        Accept a float with an integral value (default True; False for counts such as a seed,
        a chunk size or a number of processes, where a float is a mistake).

    Returns
    -------
    int
        The value.
    """
    if allowed is None:
        if lo is not None and hi is not None:
            allowed = f"an integer in [{lo}, {hi}]"
        elif lo is not None:
            allowed = f"an integer >= {lo}"
        elif hi is not None:
            allowed = f"an integer <= {hi}"
        else:
            allowed = "an integer"
    integral = (isinstance(value, numbers.Integral) or
                (integral_float and isinstance(value, float) and value.is_integer()))
    if isinstance(value, bool) or not integral:
        raise field_error(field, value, allowed, error=error)
    n = int(value)
    if (lo is not None and n < lo) or (hi is not None and n > hi):
        raise field_error(field, value, allowed, error=error)
    return n


def check_range(lo: Any, hi: Any, field: str, *, unit: str | None = None, positive: bool = True,
                error: type[Exception] = TrackmodelError) -> tuple[float, float]:
    """A finite interval ``(lo, hi)`` with ``lo < hi`` (and ``0 < lo`` if ``positive``).

    Parameters
    ----------
    lo, hi : float
        The ends of the interval, in the unit of the field.
    field : str
        Name of the pair in the message (e.g. ``'v_min, v_max'``).
    unit : str, optional
        Unit written after the pair in the message.
    positive : bool
        Also require ``lo > 0`` (default True).
    error : type
        Exception class raised (default :class:`TrackmodelError`).

    Returns
    -------
    tuple of float
        ``(lo, hi)``.
    """
    names = [s.strip() for s in field.split(",")]
    a, b = names if len(names) == 2 else ("lo", "hi")
    words = f"0 < {a} < {b}" if positive else f"finite, {a} < {b}"
    try:
        x, y = float(lo), float(hi)
    except (TypeError, ValueError):
        raise field_error(field, (lo, hi), words, unit=unit, error=error) from None
    if not (math.isfinite(x) and math.isfinite(y) and x < y and (x > 0 or not positive)):
        raise field_error(field, (lo, hi), words, unit=unit, error=error)
    return x, y


def check_choice(value: Any, field: str, choices: Iterable, *,
                 error: type[Exception] = TrackmodelError) -> Any:
    """One of a fixed set of values; else ``"<field>: got 'x'; allowed: a, b, c"``.

    Parameters
    ----------
    value : object
        What was received.
    field : str
        Name of the field in the message.
    choices : iterable
        The allowed values (shown with ``str``, comma separated).
    error : type
        Exception class raised (default :class:`TrackmodelError`).

    Returns
    -------
    object
        The value, unchanged.
    """
    choices = tuple(choices)
    if value not in choices:
        raise field_error(field, value, ", ".join(str(c) for c in choices), error=error)
    return value


# -- the first crossing of sampled values ---------------------------------------------------
def first_crossing_sampled(x, y, limit: float, scale: str = "linear") -> float:
    """The first ``x`` at which sampled values ``y`` reach ``limit``, interpolated.

    The interpolation rule: let ``i`` be the first sample with ``y[i] >= limit``.  If there is
    none the result is NaN (the limit is not reached over the samples); if ``i == 0`` it is
    ``x[0]`` (already reached at the first sample, so the crossing is at or below it); otherwise
    ``(y, x)`` is interpolated between samples ``i - 1`` and ``i`` at ``y = limit``, linearly
    (``scale='linear'``) or linearly in ``(log y, log x)`` (``scale='loglog'``, for a quantity
    that grows as a power of ``x``, such as a power or an RMS against speed; needs positive
    values).  A crossing that starts and ends between two samples is missed: the result is no
    finer than the sampling.

    Parameters
    ----------
    x : array_like (n,)
        Increasing abscissae (e.g. speeds, in any unit: the result is in the same unit).
    y : array_like (n,)
        Values at ``x``, in the unit of ``limit``.
    limit : float
        The level to reach, in the unit of ``y``.
    scale : {'linear', 'loglog'}
        Interpolation between the two bracketing samples (default ``'linear'``).

    Returns
    -------
    float
        The crossing, in the unit of ``x`` (NaN if never reached, ``x[0]`` if reached at once).
    """
    check_choice(scale, "scale", ("linear", "loglog"))
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    i = np.nonzero(y >= limit)[0]
    if i.size == 0:
        return np.nan
    j = i[0]
    if j == 0:
        return x[0]
    if scale == "linear":
        return float(np.interp(limit, [y[j - 1], y[j]], [x[j - 1], x[j]]))
    return float(np.exp(np.interp(np.log(limit), np.log(y[j - 1:j + 1]), np.log(x[j - 1:j + 1]))))


# -- piecewise-linear functions --------------------------------------------------------------
def pwl_eval(tk: np.ndarray, zk: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Right-continuous value and right slope of a piecewise-linear function with jumps.

    Parameters
    ----------
    tk : ndarray (n,)
        Knots, non-decreasing (a repeated knot makes a jump), in the unit of ``t`` (s or m).
    zk : ndarray (n,)
        Values at the knots (any unit, e.g. m).
    t : ndarray
        Points at which to evaluate, in the unit of ``tk``.

    Returns
    -------
    value, slope : ndarray (shape of ``t``)
        ``z(t)`` (the value after a jump; constant beyond the ends) and its right-hand slope
        (unit of ``zk`` per unit of ``tk``; 0 beyond the ends).
    """
    if tk.size == 1:
        return np.full(t.shape, zk[0]), np.zeros(t.shape)
    j = np.searchsorted(tk, t, side="right") - 1  # last knot <= t
    inside = (j >= 0) & (j < tk.size - 1)
    jj = np.clip(j, 0, tk.size - 2)
    slope = np.where(inside, chord_slope(zk[jj + 1] - zk[jj], tk[jj + 1] - tk[jj]), 0.0)
    val = np.where(inside, zk[jj] + slope * (t - tk[jj]), np.where(j < 0, zk[0], zk[-1]))
    return val, slope


def chord_slope(dz: np.ndarray, dh: np.ndarray) -> np.ndarray:
    """Slope of segments, 0 for a zero-length one (a jump).

    Parameters
    ----------
    dz : ndarray
        Rise of each segment (any unit, e.g. m).
    dh : ndarray
        Length of each segment, >= 0 (s or m), broadcastable to ``dz``.

    Returns
    -------
    ndarray
        ``dz / dh`` where ``dh > 0``, else 0.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(dh > 0, dz / np.where(dh > 0, dh, 1.0), 0.0)
