r"""The linear model's time loop, compiled with numba: its only implementation.

The modal recurrence of :mod:`trackmodel.solver` fused with its outputs, in real arithmetic (a
complex mode as two reals):

* ``q_j = e^{lambda dt} q_{j-1} + sum_c (ds_c K_S + jump_c K_J) e^{lambda (t_j - t_c)}`` over
  the corners ``c`` of the step ``(t_{j-1}, t_j]`` (the kicks of the module docstring of
  :mod:`trackmodel.solver`, computed on the fly);
* ``y_j = W^T [Re q_j, Im q_j] + G_A^T h_j + G_R^T s_j + offset``.

``method='exact'`` and ``'zoh'`` and :func:`trackmodel.solver.simulate_ss` all run this loop,
with their own coefficients ``K_S``, ``K_J``, ``G_R`` and corner times
(:class:`trackmodel._exact._Engine`).

Layout (``recur``): the step loop outside, the cases innermost and contiguous (the state is
``[re/im of mode, case]``), so that the decay, the outputs ``W^T q`` (summed over the modes in
order, per case), the road terms and the reductions are plain loops over cases that LLVM
vectorises (no ``fastmath``: no contraction into FMA, no reassociation, so the numbers do not
depend on the vector width).  The corner kicks, a few per station and case, are a sparse pass
per step; the road segment of each (station, case) is updated only at its knots' grid indices
(a sorted list of events), and so are the road terms ``G_A^T h + G_R^T s + offset``, which are
linear in time between two events: each step adds their value at the last event plus their rate
times the time since (two operations per output and case instead of four per station).
The imaginary parts of real modes (round-off of the complex eigenvectors, read by no output)
are kept at zero and skipped, with the rows of the output matrix that are exactly zero.
Outputs are staged for 32 steps and written case by case (writing each step's values straight
into ``y``, whose case rows are ``n_t * n_outputs`` apart, thrashed the caches).  States are
kept every step (``qmode = 1``), every ``qmode`` steps or not at all.  A full response keeps
them every 64 grid points (2.7 MB for the 200-speed hill sweep instead of the 173 MB of a state
at every point); :meth:`trackmodel.timeresp.Response.extrema` rebuilds the state at the steps it
refines from the checkpoint before (``restate``), with the kernel's own operations in the same
order, so with the same numbers, bit for bit.  Streaming: grid extremes, sums of squares
and the ``nc`` largest grid local maxima per case are tracked in the same loop.
``peaks`` (grid extremes and local maxima of a stored response) and ``zoom`` (the exact
refinement inside steps, :func:`trackmodel._exact._zoom`) are compiled as well, and ``ride``
(the spectral ride sum of :class:`trackmodel.frequency.SpectralRide`).

The loop takes its data as a few tuples of arrays (running state, modal coefficients, corners,
output matrices, road, reductions, tracked maxima), unpacked once per call; each step of the
loop is a function of its own, inlined (:mod:`trackmodel._kernel_jit`).  A call costs about
5-10 us of dispatch plus 0.1-0.3 us per step for one case (measured against the earlier
60-argument kernel: the same).

Tested against independent references (``tests/test_kernel.py``, ``tests/test_solver.py``):
``solve_ivp`` broken at every corner, ``scipy.signal.lsim`` (zero-order hold for ``zoh``,
first-order hold where every corner is on the grid), the matrix exponential, a single-DOF
closed form and energy balance, the static gain; and for its own properties bit for bit (a
case's numbers do not depend on its chunk, rebuilt states equal kept ones).  The measurements
behind these choices are in ``benchmarks/RESULTS.md``.

numba is a declared dependency, imported on the first call (importing trackmodel does not pay
for it).  Compilation is cached on disk (``cache=True``): in ``NUMBA_CACHE_DIR`` if set, else in
``__pycache__`` next to :mod:`trackmodel._kernel_jit` when that directory is writable (an
editable install), else in numba's user-wide cache (``~/.cache/numba`` for a read-only
site-packages); where no cache can be written it compiles in memory on each process's first
call (4-17 s measured; about 1 s to import numba and load the cached code).
"""
from __future__ import annotations


__all__ = ["peaks", "recur_outputs", "restate", "ride_power", "zoom"]

_STATE: dict = {}


def _get() -> dict:
    """The compiled functions, compiled (or loaded from the cache) on first use."""
    if "recur" not in _STATE:
        from . import _kernel_jit as k
        _STATE["recur"] = {"recur": k.recur, "ride": k.ride, "restate": k.restate,
                           "peaks": k.peaks, "zoom": k.zoom}
    return _STATE["recur"]


def ride_power(*args) -> None:
    """Run the compiled spectral sum of :meth:`trackmodel.frequency.SpectralRide.evaluate`
    (arguments: :func:`trackmodel._kernel_jit.ride`)."""
    _get()["ride"](*args)


def peaks(*args) -> None:
    """Run the compiled scan for grid extremes and the largest grid local maxima of ``+y`` and
    ``-y`` (arguments: :func:`trackmodel._kernel_jit.peaks`)."""
    _get()["peaks"](*args)


def zoom(*args) -> None:
    """Run the compiled refinement of extrema inside steps (arguments:
    :func:`trackmodel._kernel_jit.zoom`)."""
    _get()["zoom"](*args)


def restate(*args) -> None:
    """Run the compiled re-propagation of stored checkpoints to given grid indices
    (arguments: :func:`trackmodel._kernel_jit.restate`)."""
    _get()["restate"](*args)


def recur_outputs(*args) -> None:
    """Run the compiled kernel (arguments:
    :func:`trackmodel._kernel_jit.recur`)."""
    _get()["recur"](*args)
