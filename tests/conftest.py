"""Shared test helpers: an independent reference integration of the linear model, and a command
line run in this process or as a subprocess (the ``cli`` fixture)."""
from __future__ import annotations

import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import trackmodel as tm
from cli_runner import IN_PROCESS, run_main, run_subprocess


def ivp_response(p, inputs, t_eval, rtol=1e-10, atol=1e-12, x0=None):
    """Outputs of the consistent model by ``solve_ivp`` (DOP853), broken at every input corner.

    Independent of trackmodel.solver: it uses only the state-space matrices and the inputs'
    values at interval midpoints, integrating ``x' = A x + B u(t)`` piece by piece.
    Returns (n_t, n_outputs).
    """
    ss = tm.state_space(p)
    t_eval = np.asarray(t_eval, float)
    brk = np.unique(np.concatenate([[t_eval[0]], inputs.corner_times(), [t_eval[-1]]]))
    brk = brk[(brk >= t_eval[0]) & (brk <= t_eval[-1])]
    x = np.zeros(14) if x0 is None else np.asarray(x0, float).copy()
    X = np.empty((t_eval.size, 14))
    done = np.zeros(t_eval.size, bool)
    for lo, hi in zip(brk[:-1], brk[1:]):
        mid = 0.5 * (lo + hi)
        a_m, s_m = inputs.values([mid])
        a_m, s_m = a_m[:, 0], s_m[:, 0]

        def f(tt, xx, a_m=a_m, s_m=s_m, mid=mid):
            u = np.empty(10)
            u[0::2] = a_m + s_m * (tt - mid)
            u[1::2] = s_m
            return ss.A @ xx + ss.B @ u

        sel = (t_eval >= lo) & (t_eval <= hi) & ~done
        te = t_eval[sel]
        inner = te[te < hi]                      # hi itself is always evaluated last
        sol = solve_ivp(f, (lo, hi), x, method="DOP853", rtol=rtol, atol=atol,
                        t_eval=np.concatenate([inner, [hi]]))
        if sel.any():
            cols = sol.y[:, :inner.size] if inner.size == te.size else sol.y
            X[sel] = cols.T
            done |= sel
        x = sol.y[:, -1]
    a, s = inputs.values(t_eval)
    u = np.empty((t_eval.size, 10))
    u[:, 0::2], u[:, 1::2] = a.T, s.T
    return X @ ss.C.T + u @ ss.D.T + ss.y_offset


@pytest.fixture(scope="session")
def ref():
    return tm.reference_params()


# -- a command line run in this process (fast) or as a user runs it (a subprocess, slow) ----------
@pytest.fixture(params=IN_PROCESS)
def cli(request, capfd):
    """``trackmodel ARGS`` -> (exit status, stdout, stderr), in this process or a subprocess
    (``python -m trackmodel.cli``; see :data:`IN_PROCESS`).  Called ``cli(*args, timeout=120)``."""
    from trackmodel.cli import main

    def run(*args, timeout=120):
        if request.param == "in-process":
            return run_main(main, args, capfd)
        return run_subprocess([sys.executable, "-m", "trackmodel.cli"], args, timeout)
    return run
