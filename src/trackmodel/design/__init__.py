r"""Design maps: critical speed and ride-limited speed over a grid of suspension stiffness k and
damping D.

The package's functions are written in three modules and imported here, so that
``trackmodel.design.<name>`` is the one address the pages use: :mod:`trackmodel.design.grid`
(the design point, the grid's parameter sets, the batched peak acceleration),
:mod:`trackmodel.design.maps` (the maps in chunks, with the linear and the contact model) and
:mod:`trackmodel.design.figures` (drawing and reading a map).

The article's previous work optimised ``k`` and ``D`` (section 4: k = 110 kN/m, D = 20 kN s/m at
stations 1 and 5, :data:`DESIGN_POINT`).  A map shows how the speed limits move around the
build's own suspension: its design point (:func:`design_point`) is the base set's ``k`` and ``D``.

Grid convention
---------------
A grid point ``(k, D)`` is the base parameter set (default: the reference set) with its
springs and dampers **scaled together**, keeping its own per-station pattern
(:func:`grid_params`): station ``i`` has ``k * k_i / max(k_base)`` and ``D * D_i / max(D_base)``.
The axes therefore show the base set's largest station stiffness and damping.  For the
reference set (equal springs, dampers ``D_1 = D_5`` alone, as in the article's eqs. (1) and
(6)-(14)) a grid point is ``k`` at all five stations and ``D`` at stations 1 and 5; for a set
with a damper at every station, all its dampers scale.  :func:`default_grid` carries the
article's ranges about its design point (40-300 kN/m, 4-60 kN s/m) to the base set's own
``k`` and ``D`` (the same factors), so the reference set keeps the article's grid exactly.

The design point's critical speed is :func:`trackmodel.metrics.critical_speed` of the base set
itself with :data:`RESULTS_SEARCH` (the results page's search), so the map and the results page
quote the same number (:func:`design_critical_speed`).

Quantities
----------
``'critical_speed'``
    Lowest speed at which the exact peak ``|hull vertical acceleration|`` on a road (the hill or
    the terrain) reaches ``limit_mps2`` (the article's 3.2 g by default), as in
    :func:`trackmodel.metrics.critical_speed`.
``'ride_limited_speed'``
    NRMM ride-limited speed: lowest speed at which the absorbed power at the hull centroid (or at
    ``x_d``) on an ISO 8608 road reaches 6 W, by the spectral route
    (:func:`trackmodel.frequency.ride_limited_speed`).

Algorithm (critical speed), all grid points of a chunk together
---------------------------------------------------------------
1. Sweep: ``n_sweep`` speeds for every grid point in batched solver calls (cases of similar
   speed share one call, :func:`trackmodel.sweep.sweep`); the exact peak of each
   response from :meth:`~trackmodel.timeresp.Response.extrema`.
2. Bracket: the first sweep interval whose upper end reaches the limit.
3. Refine: batched Illinois false position (:func:`trackmodel.search.first_crossing`): one
   solver call per iteration for all unconverged grid points, each at its own speed, until the
   bracket is narrower than ``xtol`` (default 0.05 km/h), typically 3-5 iterations.

No scalar root finder runs per grid point.  An earlier crossing between two sweep speeds (the
peak rising over the limit and back) is missed, as in ``metrics.critical_speed``.

Parallel engines
----------------
:func:`design_map` splits the grid into chunks (:class:`MapChunk`, picklable), evaluates each
with the pure function :func:`evaluate_chunk`, and runs them with
:func:`trackmodel.parallel.run_chunks`: in this process by default (``workers=1``), on a dask
``LocalCluster`` of ``workers`` processes, or on an existing dask cluster (``scheduler=
"tcp://HOST:PORT"`` or ``$DASK_SCHEDULER_ADDRESS``).  The chunks depend on the grid and
``chunk_size`` only, so the map is identical whatever the engine.  ``map_fn(func, chunks)``
(results in the order of ``chunks``) still overrides the engine, e.g. a thread pool's ``map``.
"""
from __future__ import annotations

from .grid import (DESIGN_POINT, QUANTITIES, CRITICAL_LIMIT_MPS2, RESULTS_SEARCH, grid_params, design_point,
                   is_article_pattern, article_point_on_map, design_critical_speed, default_grid, peak_accel)
from .maps import (map_slices, MapChunk, evaluate_chunk, DesignMap, design_map, make_chunks, ContactMapChunk,
                   evaluate_contact_chunk, contact_critical_speed_map, map_model, peak_slices)
from .figures import (axis_labels, map_words, contact_comparison, contact_frame, draw_contact_panels,
                      map_summary, log_ticks, draw_map)

__all__ = ["DESIGN_POINT", "QUANTITIES", "CRITICAL_LIMIT_MPS2", "RESULTS_SEARCH", "grid_params",
           "design_point", "is_article_pattern", "article_point_on_map", "design_critical_speed",
           "map_slices", "MapChunk",
           "evaluate_chunk", "DesignMap", "design_map", "default_grid", "make_chunks",
           "peak_accel", "ContactMapChunk", "evaluate_contact_chunk",
           "contact_critical_speed_map", "map_model", "axis_labels",
           "peak_slices", "map_words", "contact_comparison", "contact_frame",
           "draw_contact_panels", "map_summary",
           "log_ticks", "draw_map"]
