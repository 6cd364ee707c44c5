"""numba's two decorators of the library's compiled kernels (:mod:`trackmodel._kernel_jit`,
:mod:`trackmodel._contact_kernel`): one cache rule, one import of numba.

Compilation is cached on disk (``cache=True``, numba's own locator): in ``NUMBA_CACHE_DIR`` if
set, else beside the sources (``__pycache__``) where that is writable, else in numba's
user-wide cache; where no cache location can be written the kernels compile in memory in each
process (4-17 s measured; ``make book`` fills the cache once first,
``scripts/warm_kernels.py``).  numba is a dependency of trackmodel: if it cannot be imported,
importing a kernel fails with one line saying so.
"""
from __future__ import annotations

from ._tools import rule_error

try:
    import numba
except Exception as exc:      # noqa: BLE001 - any failure to import is the same fault
    raise rule_error("numba", f"cannot be imported ({type(exc).__name__}: {exc})",
                     "numba installed, a dependency of trackmodel (pip install numba)",
                     error=ImportError) from None


def _probe():   # pragma: no cover - compiled only to learn whether caching works here
    return 0


try:           # cached on disk where a cache location can be written, else in memory
    numba.njit(cache=True)(_probe)
    CACHE = True
except Exception:
    CACHE = False


def jit(fn):
    """``numba.njit`` of a kernel (no GIL, no bounds checks), cached per :data:`CACHE`."""
    return numba.njit(cache=CACHE, nogil=True, boundscheck=False)(fn)


def jit_inline(fn):
    """:func:`jit`, inlined into its callers (numba IR inlining): a step of a time loop or a
    switching function called many times per step costs no call and its data tuples are not
    passed by value (a call per step was 0.75 us more per step, 3x a single case's kernel)."""
    return numba.njit(cache=CACHE, nogil=True, boundscheck=False, inline="always")(fn)
