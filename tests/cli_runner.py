"""Test helpers for a command line's ``main(argv)``: run in this process with its output
captured as a subprocess would give it, or run as a subprocess.  The ``cli`` fixture of
``conftest.py`` runs ``trackmodel`` both ways; ``test_faults.py`` and ``test_figdata_tool.py``
run the scripts both ways with them.
"""
from __future__ import annotations

import logging
import subprocess
import sys

import pytest

IN_PROCESS = ["in-process", pytest.param("subprocess", marks=pytest.mark.slow)]
"""The two ways a command-line test runs: in this process (``main(argv)``, the fast set) and,
in ``make test`` only (marked slow: an interpreter start and the imports, about a second each),
as a user runs it, a subprocess (its exit status, and nothing printed at the interpreter's exit).
Each test's every case runs both ways.  A few subprocess runs stay in the fast set, so that the
entry points of ``trackmodel``, ``build_book.py`` and ``run_notebook.py`` are always run
(``trackmodel --version`` and a closed pipe in ``test_cli.py``; the lock, a hanging cell and one
cluster fault in ``test_faults.py``)."""


class _LastResort(logging.StreamHandler):
    """Python's last-resort handler: a record that no handler of its logger's chain takes."""

    def emit(self, record):
        lg = logging.getLogger(record.name)
        while lg is not logging.root:
            if lg.handlers or not lg.propagate:
                return
            lg = lg.parent
        super().emit(record)


def _stream_handlers() -> list[logging.StreamHandler]:
    """The handlers of every logger that write to a stream (not a file, not pytest's capture)."""
    loggers = [logging.getLogger()] + [lg for lg in logging.Logger.manager.loggerDict.values()
                                       if isinstance(lg, logging.Logger)]
    return [h for lg in loggers for h in lg.handlers if type(h) is logging.StreamHandler]


def run_main(main, args, capfd) -> tuple[int, str, str]:
    """``main(args)`` in this process: (exit status, stdout, stderr), as a subprocess would give.

    ``capfd`` captures at the file descriptors; the log goes where a fresh interpreter would
    print it: the handlers a library made at import (dask's, on its own loggers) write to the
    captured stderr for the call, and a record no such handler takes, WARNING and above, is
    printed as Python's last-resort handler prints it (under pytest the root logger has pytest's
    handlers instead).  An ``argparse`` exit (``SystemExit``) is a status.
    """
    capfd.readouterr()                                   # what the test printed before
    cap_out, cap_err = sys.stdout, sys.stderr            # capfd's, closed after the test
    moved = {h: h.stream for h in _stream_handlers()}
    for h, stream in moved.items():
        h.setStream(cap_out if stream in (sys.__stdout__, cap_out) else cap_err)
    last_resort = _LastResort(cap_err)
    last_resort.setLevel(logging.WARNING)
    root = logging.getLogger()
    if not any(type(h) is logging.StreamHandler for h in root.handlers):
        root.addHandler(last_resort)
    try:
        rc = main([str(a) for a in args])
    except SystemExit as exc:                            # argparse: --help, a usage error
        rc = exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 1
        if isinstance(exc.code, str):
            cap_err.write(exc.code + "\n")
    finally:
        root.removeHandler(last_resort)
        for h in _stream_handlers():                     # made during the call: not on capfd's
            if h in moved:
                h.setStream(moved[h])
            elif h.stream in (cap_out, cap_err):
                h.setStream(sys.__stdout__ if h.stream is cap_out else sys.__stderr__)
    out, err = capfd.readouterr()
    return rc, out, err


def run_subprocess(argv0: list[str], args, timeout=120, **kw) -> tuple[int, str, str]:
    """``argv0 + args`` in a fresh interpreter: (exit status, stdout, stderr)."""
    p = subprocess.run([*argv0, *map(str, args)], capture_output=True, text=True, timeout=timeout,
                       **kw)
    return p.returncode, p.stdout, p.stderr
