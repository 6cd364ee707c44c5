"""Private helpers shared by the modules of the package (not part of the public API).

One home for the generic numerics and the input validation that several modules need (the
pvlib-python ``tools`` pattern); the public modules re-export what users call:

* **Validation** -- :func:`check_number`, :func:`check_int`, :func:`check_range`,
  :func:`check_choice` and :func:`field_error` write the package's one-line messages
  ``"<field>: got <value> [unit]; allowed: <what is allowed>"`` (GUIDE: bad input gets one clear
  line naming the field and the allowed range).  Each raises the exception class it is given
  (:class:`trackmodel.params.ParameterError`, :class:`trackmodel.inputs.InputError`, ...; all
  subclasses of :class:`ValueError`).
* **The first crossing of sampled values** -- :func:`first_crossing_sampled`, for values known
  only at sampled speeds (interpolation between the two samples that bracket the first
  crossing, linear or log-log; re-exported as :func:`trackmodel.metrics.first_crossing_sampled`);
  a function that can be evaluated anywhere goes to the one speed search,
  :func:`trackmodel.search.first_crossing`.
* **Piecewise-linear evaluation** -- :func:`pwl_eval`, the right-continuous value and slope of a
  piecewise-linear function with jumps (roads, station inputs; used by
  :mod:`trackmodel.inputs`, and by :mod:`trackmodel.contact` under its old name
  ``trackmodel.inputs._pwl_eval``).
* **Files** -- :func:`atomic_write_text`, :func:`current_umask`.
* **Threads** -- :func:`resolve_threads` and :func:`thread_map`: independent pieces of one call
  (chunks of cases of :func:`trackmodel.simulate`) on the standard library's
  :class:`concurrent.futures.ThreadPoolExecutor`, for compiled code that releases the GIL.
  Each piece runs in a copy of the caller's context (:mod:`contextvars`: the solver's unit of
  work travels with it) and may not start threads of its own; :func:`single_threaded` holds a
  block (a dask task) to one thread.  :func:`fresh_array`: a large output array for several
  threads to fill, mapped without numpy's huge-page advice.
"""
from __future__ import annotations

import contextlib
import contextvars
import math
import mmap
import numbers
import os
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor, wait
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

__all__ = ["atomic_write_text", "current_umask", "field_error", "check_number", "check_int",
           "check_range", "check_choice", "first_crossing_sampled",
           "pwl_eval", "fresh_array", "resolve_threads", "single_threaded", "thread_map"]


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
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name, suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.chmod(tmp, 0o666 & ~current_umask())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


# -- validation: one line naming the field, the value and what is allowed --------------------
def _shown(value: Any, fmt: str) -> str:
    if fmt == "g" and isinstance(value, numbers.Real) and not isinstance(value, bool):
        return format(float(value), "g")
    if fmt == "s":
        return str(value)
    return repr(value)


def field_error(field: str, value: Any, allowed: str, *, unit: str | None = None,
                error: type[Exception] = ValueError, fmt: str = "r") -> Exception:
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
        Exception class to build (default :class:`ValueError`).
    fmt : {'r', 'g', 's'}
        How the value is shown (see ``value``).

    Returns
    -------
    Exception
        An instance of ``error`` (to ``raise``), its message one line.
    """
    got = _shown(value, fmt) + (f" {unit}" if unit else "")
    return error(f"{field}: got {got}; allowed: {allowed}")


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
                 allowed: str | None = None, error: type[Exception] = ValueError,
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
        Exception class raised (default :class:`ValueError`).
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
              allowed: str | None = None, error: type[Exception] = ValueError,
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
        Exception class raised (default :class:`ValueError`).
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
                error: type[Exception] = ValueError) -> tuple[float, float]:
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
        Exception class raised (default :class:`ValueError`).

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
                 error: type[Exception] = ValueError) -> Any:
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
        Exception class raised (default :class:`ValueError`).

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
    dt = tk[jj + 1] - tk[jj]
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(dt > 0, (zk[jj + 1] - zk[jj]) / np.where(dt > 0, dt, 1.0), 0.0)
    slope = np.where(inside, slope, 0.0)
    val = np.where(inside, zk[jj] + slope * (t - tk[jj]), np.where(j < 0, zk[0], zk[-1]))
    return val, slope


# -- threads ---------------------------------------------------------------------------------
THREADS_ENV = "TRACKMODEL_THREADS"
"""Environment variable: the default number of threads of one solver call (an integer >= 1;
unset: the cores this process may run on)."""

_THREAD_CAP: contextvars.ContextVar = contextvars.ContextVar("trackmodel_thread_cap",
                                                              default=None)
_POOLS: dict = {}
_POOLS_LOCK = threading.Lock()


def available_cores() -> int:
    """The number of CPUs this process may run on (its affinity mask where the system has one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:       # not Linux
        return max(1, os.cpu_count() or 1)


def resolve_threads(threads: "int | None", exc: type = ValueError) -> int:
    """The number of threads a call may use.

    Parameters
    ----------
    threads : int or None
        Asked for (an integer >= 1); ``None``: ``$TRACKMODEL_THREADS`` if set, else
        :func:`available_cores`.
    exc : type
        Exception class raised for a bad value (one line naming the field).

    Returns
    -------
    int
        ``threads``, at most 1 inside :func:`single_threaded` (a dask task, a piece of
        :func:`thread_map`).
    """
    if threads is None:
        env = os.environ.get(THREADS_ENV, "").strip()
        if env:
            try:
                threads = int(env)
            except ValueError:
                raise field_error(THREADS_ENV, env, "an integer >= 1", error=exc) from None
            if threads < 1:
                raise field_error(THREADS_ENV, env, "an integer >= 1", error=exc)
        else:
            threads = available_cores()
    else:
        threads = check_int(threads, "threads", lo=1, error=exc, integral_float=False)
    cap = _THREAD_CAP.get()
    return int(threads if cap is None else min(threads, cap))


@contextlib.contextmanager
def single_threaded():
    """Within the block, :func:`resolve_threads` gives 1: for work that already runs beside
    other work (a dask task on a worker, a piece of :func:`thread_map`).

    Yields
    ------
    None
    """
    token = _THREAD_CAP.set(1)
    try:
        yield
    finally:
        _THREAD_CAP.reset(token)


FRESH_MIN_BYTES = 1 << 22
"""From this size [bytes] (numpy's own threshold for the huge-page advice), :func:`fresh_array`
maps fresh memory itself."""


def fresh_array(shape: tuple, dtype=float) -> np.ndarray:
    """An uninitialised C-contiguous array for several threads to fill: a large one in fresh
    anonymous memory of its own, with no huge-page advice.

    numpy advises the kernel to back an array of 4 MiB or more with huge pages
    (``madvise(MADV_HUGEPAGE)``).  Measured on a 2-core KVM machine (Linux 6.18, THP
    ``enabled=madvise``): when two threads of one process first write such an array, one of
    them often stalls in the page faults (52 ms instead of 16 for one half of the 200-speed
    solver call; never in one thread alone, nor in two processes).  An array mapped here
    (:class:`mmap.mmap`) takes ordinary pages: a steady cost, spread over the threads that
    first write it.

    Parameters
    ----------
    shape : tuple of int
        The shape.
    dtype : data-type
        The element type (default float).

    Returns
    -------
    ndarray
        Writable, uninitialised (zero for a mapped one); its memory is released with it.
    """
    dtype = np.dtype(dtype)
    count = int(np.prod(shape, dtype=np.int64))
    if count * dtype.itemsize < FRESH_MIN_BYTES:
        return np.empty(shape, dtype)
    buf = mmap.mmap(-1, count * dtype.itemsize)
    return np.frombuffer(buf, dtype=dtype, count=count).reshape(shape)


def _pool(threads: int) -> ThreadPoolExecutor:
    # one pool per process and size: a child made by fork inherits the pool but not its
    # threads (work given to it would wait forever), so it makes its own
    key = (os.getpid(), threads)
    with _POOLS_LOCK:
        pool = _POOLS.get(key)
        if pool is None:
            pool = _POOLS[key] = ThreadPoolExecutor(threads, thread_name_prefix="trackmodel")
        return pool


def _piece(fn: Callable, item):
    _THREAD_CAP.set(1)           # in the piece's own copy of the caller's context
    return fn(item)


def thread_map(fn: Callable, items: Iterable, threads: int) -> list:
    """``[fn(x) for x in items]``, on up to ``threads`` threads, in order.

    Threads pay only where ``fn`` spends its time in code that releases the GIL (the compiled
    kernel, ``nogil``); the results are those of the loop whatever ``threads`` is, as long as
    each ``fn(x)`` depends on ``x`` only.

    Parameters
    ----------
    fn : callable
        A function of one item.  Each call runs in a copy of the caller's context
        (:func:`contextvars.copy_context`), with :func:`resolve_threads` capped at 1.
    items : iterable
        The items.
    threads : int
        Threads at most (1: a plain loop in this thread).

    Returns
    -------
    list
        ``fn(x)`` for each item, in order; an exception raised by a call is re-raised (the
        first in the order of the items) once every call has ended.
    """
    items = list(items)
    if threads <= 1 or len(items) <= 1:
        return [fn(x) for x in items]
    pool = _pool(min(int(threads), len(items)))
    futures = [pool.submit(contextvars.copy_context().run, _piece, fn, x) for x in items]
    wait(futures)                # none still running when this returns or raises
    return [f.result() for f in futures]
