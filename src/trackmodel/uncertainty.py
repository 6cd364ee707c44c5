r"""How sure are the numbers: uncertainty of the headline results over the unpublished parameters.

The article publishes only the suspension stiffness and damping (section 4).  Every other
parameter of the model is a sourced guess (``data/params/reference.toml``).  This module puts a
documented distribution on each (:mod:`trackmodel.priors`, data in ``data/priors/*.toml``),
draws parameter sets from it and propagates them to the book's headline numbers:

* the Table 1 peaks: minimum and maximum hull vertical acceleration on the hill at each article
  speed (10, 25, 30, 40 km/h), exact between grid points
  (:meth:`trackmodel.timeresp.Response.extrema`);
* the critical speeds at 3.2 g and 4 g: lowest speed at which the exact peak ``|hull
  acceleration|`` on the hill reaches the limit (as :func:`trackmodel.metrics.critical_speed`);
* the lift-off speed: 0 where a wheel lifts even at rest on the hill
  (:func:`trackmodel.validity.rest_minimum`, exact), else the lowest speed at which any
  station's total track force ``P_tot_i`` turns
  negative on the hill (as :func:`trackmodel.validity.validity_limit_speed`, criterion
  ``'lift_off'``; grid extrema of the force, which has a direct feed-through);
* the ride-limited speed: lowest speed at which the absorbed power at the hull centroid on an
  ISO 8608 class D road reaches the NRMM 6 W (spectral route,
  :func:`trackmodel.frequency.ride_limited_speed`, as on the design-map page).

Propagation is plain Monte Carlo (:func:`monte_carlo`, seeded :class:`numpy.random.Generator`,
reproducible) and the global sensitivity is the Sobol first- and total-order indices of SALib
(Saltelli's scheme, :func:`sobol_indices`), over the same factors.

The modules: :mod:`trackmodel.priors` (the factors, their loading and the parameter sets of a
draw), :mod:`trackmodel.propagation` (the settings, the models and the chunked evaluation of the
draws) and this one (the studies over the draws: Monte Carlo, Sobol, quantiles with their
censored draws, the paired model comparisons).

Assumed damper limits and rebound stops
---------------------------------------
No shipped set defines a damper knee or a rebound stop, and none is published; the contact
model's study over them (:func:`joined_monte_carlo`) joins the first draws of a run with
draws of the assumed, set-relative priors of :func:`trackmodel.propagation.limit_priors`
(``data/priors/limits.toml``: knee, blow-off ratio, rebound travel and stiffness, the wheel
envelope's radius), on the wheel envelope (``UQSettings(envelope=True)``).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from . import censored
from .parallel import run_chunks
from .params import (N_STATIONS, OPTIONAL, PER_STATION, SCALAR_OPTIONAL, SCALARS, VehicleParams,
                     params_from_dict)
from .priors import Priors, load_priors
from .propagation import SampleChunk, UQSettings, evaluate, evaluate_chunk
from ._tools import field_error

__all__ = ["censor", "censored_quantiles", "censored_columns", "search_range", "monte_carlo",
           "sobol_indices", "quantile_table", "convergence", "reference_values",
           "param_columns", "params_from_row", "sample_frame", "MCResult", "SobolResult",
           "salib_problem", "chunk_map", "paired_changes", "joined_monte_carlo"]

# -- parameter columns of a sample ---------------------------------------------------------
def param_columns() -> list[str]:
    """``M_o``, ``J_o``, ``M_w_1`` .. ``M_w_5``, ..., ``L_5``: the keys of ``trackmodel params
    --json``, one column per key and station.

    Returns
    -------
    list of str
        The scalar fields, then each per-station field with the station number 1..5 appended
        (SI units of :class:`trackmodel.params.VehicleParams`).
    """
    cols = list(SCALARS)
    for f in PER_STATION:
        cols += [f"{f}_{i}" for i in range(1, N_STATIONS + 1)]
    return cols


def _param_row(p: VehicleParams) -> dict:
    """:func:`param_columns` of ``p``, then its optional keys that it sets (its stops, damper
    limits and geometry: e.g. the draws of the ``limits`` priors), so that a row rebuilds it."""
    d = p.to_dict(include_optional=True)
    row = {k: d[k] for k in SCALARS}
    for f in PER_STATION + OPTIONAL:
        for i, v in enumerate(d[f] or (), 1):
            row[f"{f}_{i}"] = v
    row.update({k: d[k] for k in SCALAR_OPTIONAL if d[k] is not None})
    return row


def params_from_row(row: Mapping, name: str = "row",
                    base: "VehicleParams | None" = None) -> VehicleParams:
    """The parameter set of one row of a samples table (columns :func:`param_columns`).

    Parameters
    ----------
    row : mapping of str to float
        At least every column of :func:`param_columns`, in SI units (e.g. a row of
        :func:`sample_frame` or of ``samples.csv``); the optional keys of
        :data:`trackmodel.params.OPTIONAL` (``<key>_1`` .. ``<key>_5``) and
        :data:`trackmodel.params.SCALAR_OPTIONAL` are read where the row has them (not
        empty); other keys are ignored.
    name : str
        Name of the set (free text; default ``'row'``).
    base : VehicleParams, optional
        The set that gives the keys the row does not hold (e.g. the bump stops of the
        contact model); default the reference set.

    Returns
    -------
    VehicleParams
        The validated set.

    Raises
    ------
    trackmodel.params.ParameterError
        If a value is outside its allowed range (one line naming the field).
    """
    data = {k: float(row[k]) for k in SCALARS}
    for f in PER_STATION:
        data[f] = [float(row[f"{f}_{i}"]) for i in range(1, N_STATIONS + 1)]

    def given(k):
        return k in row and row[k] is not None and not (isinstance(row[k], float)
                                                         and math.isnan(row[k]))
    for f in OPTIONAL:
        if all(given(f"{f}_{i}") for i in range(1, N_STATIONS + 1)):
            data[f] = [float(row[f"{f}_{i}"]) for i in range(1, N_STATIONS + 1)]
    data.update({k: float(row[k]) for k in SCALAR_OPTIONAL if given(k)})
    return params_from_dict(data, base=base, name=name)


def sample_frame(values: np.ndarray, priors: Priors, results: Mapping[str, np.ndarray]):
    """One row per sample: ``sample``, the factor values, every parameter, every quantity.

    Parameters
    ----------
    values : numpy.ndarray, shape (n, d)
        Factor values, one column per factor of ``priors`` [factor units].
    priors : Priors
        The priors that turn them into parameter sets.
    results : mapping of str to array (n,)
        Quantities of the same samples (as :func:`~trackmodel.propagation.evaluate`): [m/s^2] for the hull
        acceleration extrema, [km/h] for the speeds.

    Returns
    -------
    pandas.DataFrame
        Columns ``sample`` (0..n-1), ``factor_<name>`` [factor units], the
        :func:`param_columns` [SI], then one column per key of ``results``.
    """
    plist = priors.to_params(values)
    rows = []
    for i, p in enumerate(plist):
        r = {"sample": i}
        r.update({f"factor_{n}": float(values[i, j]) for j, n in enumerate(priors.names)})
        r.update(_param_row(p))
        r.update({k: float(v[i]) for k, v in results.items()})
        rows.append(r)
    return pd.DataFrame(rows)


# -- Monte Carlo and Sobol -----------------------------------------------------------------
@dataclass
class MCResult:
    """A Monte Carlo run: ``values`` (n, d) factor draws, ``results`` quantity -> (n,)."""

    priors: Priors
    settings: UQSettings
    seed: int
    values: np.ndarray
    results: dict
    elapsed_s: float = math.nan

    @property
    def n(self) -> int:
        """Number of draws."""
        return self.values.shape[0]

    def frame(self):
        """The run as a table, one row per draw (see :func:`sample_frame`).

        Returns
        -------
        pandas.DataFrame
            ``sample``, the factor values, every parameter [SI] and every quantity.
        """
        return sample_frame(self.values, self.priors, self.results)


def monte_carlo(n: int, seed: int = 0, priors: Priors | None = None,
                settings: UQSettings | None = None, **kw) -> MCResult:
    """``n`` seeded draws from the priors propagated to every quantity (reproducible: the same
    ``n`` and ``seed`` give the same draws, and the first ``m`` draws of a run of ``n > m`` are
    the run of ``m``).

    Parameters
    ----------
    n : int
        Number of draws, an integer >= 1.
    seed : int
        Seed of the :class:`numpy.random.Generator` (default 0).
    priors : Priors, optional
        The priors (default :func:`~trackmodel.priors.load_priors`, the ``'reference'`` priors).
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).
    **kw
        Passed to :func:`~trackmodel.propagation.evaluate`: ``chunk_size``, ``map_fn``, ``progress``,
        ``critical_on``.

    Returns
    -------
    MCResult
        The draws (n, d) [factor units], the quantities (n,) ([m/s^2], [km/h]; the critical
        speeds (critical_on,) if given), the seed and the wall time [s].

    Raises
    ------
    ValueError
        If ``n`` is not an integer >= 1.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise field_error("samples", n, "an integer >= 1")
    pr = load_priors() if priors is None else priors
    s = UQSettings() if settings is None else settings
    t0 = time.perf_counter()
    vals = pr.sample(n, np.random.default_rng(seed))
    res = evaluate(vals, pr, s, **kw)
    return MCResult(pr, s, int(seed), vals, res, time.perf_counter() - t0)


def joined_monte_carlo(mc: MCResult, extra: Priors, n: int, seed: int,
                       settings: UQSettings | None = None, **kw) -> MCResult:
    """The first ``n`` draws of a Monte Carlo run, each joined by a draw of further priors, and
    propagated (paired with the run: draw ``i`` has the run's factor values of draw ``i``).

    Parameters
    ----------
    mc : MCResult
        The run whose first draws are kept (its priors and base set).
    extra : Priors
        Further independent factors on the same base set (e.g.
        :func:`trackmodel.propagation.limit_priors`).
    n : int
        Number of draws, 1 <= n <= ``mc.n``.
    seed : int
        Seed of the :class:`numpy.random.Generator` of ``extra``'s draws (the same ``seed`` and
        a larger ``n`` extend the draws).
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).
    **kw
        Passed to :func:`~trackmodel.propagation.evaluate`.

    Returns
    -------
    MCResult
        Priors ``mc.priors.joined(extra)``, the draws (n, d + d_extra) [factor units] and
        their quantities ([m/s^2], [km/h]), the seed of ``extra``'s draws and the wall time [s].

    Raises
    ------
    ValueError
        If ``n`` is not an integer in 1..``mc.n``.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 1 <= n <= mc.n:
        raise field_error("n", n, f"an integer 1..{mc.n}")
    s = UQSettings() if settings is None else settings
    t0 = time.perf_counter()
    pr = mc.priors.joined(extra)
    vals = np.column_stack([mc.values[:n], extra.sample(n, np.random.default_rng(seed))])
    res = evaluate(vals, pr, s, **kw)
    return MCResult(pr, s, int(seed), vals, res, time.perf_counter() - t0)


def _quantiles(v: np.ndarray, q) -> list[float]:
    """Quantiles (linear interpolation between order statistics) with NaN read as "not reached
    on the grid", i.e. above every finite value: a quantile that needs one of them is +inf
    (shown as "above the grid")."""
    v = np.asarray(v, float)
    if v.size == 0:
        return [math.nan for _ in q]
    w = np.sort(np.where(np.isfinite(v), v, np.inf))
    out = []
    for x in q:
        pos = float(x) * (w.size - 1)
        lo, hi = int(math.floor(pos)), int(math.ceil(pos))
        if not np.isfinite(w[hi]):
            out.append(math.inf)
        else:
            out.append(float(w[lo] + (pos - lo) * (w[hi] - w[lo])))
    return out


def quantile_table(results: Mapping[str, np.ndarray], q=(0.05, 0.5, 0.95),
                   reference: Mapping[str, float] | None = None):
    """Quantiles of each quantity; a sample where a limit is not reached on the grid (NaN)
    counts as above every reached value, so a quantile among those is +inf.

    Parameters
    ----------
    results : mapping of str to array_like (n,)
        Quantity name -> one value per sample (as :func:`~trackmodel.propagation.evaluate`; [m/s^2] or
        [km/h]).
    q : sequence of float
        Probabilities in [0, 1] [-] (default 0.05, 0.5, 0.95); linear interpolation between
        order statistics.
    reference : mapping of str to float, optional
        A value per quantity to show beside the quantiles (e.g. :func:`reference_values`), in
        the quantity's unit; it must hold every key of ``results``.

    Returns
    -------
    pandas.DataFrame
        Index the quantity; columns ``q5``, ``q50``, ``q95`` (for the default ``q``), ``n``,
        ``n_not_reached`` and, if given, ``reference``.
    """
    rows = {}
    for k, v in results.items():
        v = np.asarray(v, float)
        r = dict(zip([f"q{100 * x:g}" for x in q], _quantiles(v, q)))
        r["n"] = int(v.size)
        r["n_not_reached"] = int(np.count_nonzero(~np.isfinite(v)))
        if reference is not None:
            r["reference"] = float(reference[k])
        rows[k] = r
    return pd.DataFrame(rows).T.rename_axis("quantity")


def search_range(key: str, settings: UQSettings | None = None) -> tuple[float, float] | None:
    """The speed range [km/h] searched for a quantity, or None for one that is not searched.

    Parameters
    ----------
    key : str
        A quantity of :func:`~trackmodel.propagation.quantity_names`.
    settings : UQSettings, optional
        The settings of the run (default ``UQSettings()``): ``crit_v``, ``lift_v``, ``ride_v``.

    Returns
    -------
    tuple of float or None
        ``(lowest, highest)`` speed searched [km/h]; None for the hull acceleration extrema.
    """
    s = UQSettings() if settings is None else settings
    if key.startswith("critical_speed_"):
        return float(s.crit_v[0]), float(s.crit_v[-1])
    if key == "lift_off_kmh":
        return float(s.lift_v[0]), float(s.lift_v[-1])
    if key == "ride_limited_kmh":
        return float(s.ride_v[0]), float(s.ride_v[1])
    return None


def censor(key: str, values, settings: UQSettings | None = None) -> list:
    """Each draw's value of a quantity as a :class:`trackmodel.censored.Censored` [km/h or
    m/s^2].

    Parameters
    ----------
    key : str
        A quantity of :func:`~trackmodel.propagation.quantity_names`.
    values : array_like of float (n,)
        The draws as :func:`~trackmodel.propagation.evaluate` gives them: [km/h] for the speeds (NaN: not
        reached by
        the top of the search; the lowest speed searched where already reached there), [m/s^2]
        for the hull acceleration extrema.
    settings : UQSettings, optional
        The settings of the run (:func:`search_range`).

    Returns
    -------
    list of Censored
        ``above(top)`` for NaN, ``below(lowest)`` for a value at the lowest speed searched
        (within 1e-9 relative), else ``exact``; the extrema are always exact, and so is a
        lift-off speed of 0 (a wheel lifts at rest, :func:`~trackmodel.propagation.evaluate_chunk`).
    """
    rng = search_range(key, settings)
    out = []
    for v in np.asarray(values, float):
        if rng is not None and not math.isfinite(v):
            out.append(censored.above(rng[1]))
        elif key == "lift_off_kmh" and v == 0.0:       # a wheel lifts at rest: exactly 0
            out.append(censored.exact(0.0))
        elif rng is not None and v <= rng[0] * (1 + 1e-9):
            out.append(censored.below(rng[0]))
        else:
            out.append(censored.exact(v))
    return out


def censored_quantiles(key: str, values, settings: UQSettings | None = None,
                       q=(0.05, 0.5, 0.95)) -> dict:
    """The quantiles of a quantity's draws as censored values (:func:`trackmodel.censored.quantiles`
    over :func:`censor`: linear interpolation between order statistics, as
    :func:`quantile_table`), for :func:`trackmodel.reporting.censoring.censored_interval_text`.

    A quantile whose interpolation uses a draw not reached by the top of the search is
    ``above(top)``; one that uses a draw reached already at the lowest speed searched is
    ``below(lowest)``.

    Parameters
    ----------
    key : str
        A quantity of :func:`~trackmodel.propagation.quantity_names`.
    values : array_like of float (n,), n >= 1
        Its draws as :func:`~trackmodel.propagation.evaluate` gives them ([km/h] or [m/s^2]; NaN: not
        reached).
    settings : UQSettings, optional
        The settings of the run (:func:`search_range`).
    q : sequence of float
        Probabilities in [0, 1] [-] (default 0.05, 0.5, 0.95).

    Returns
    -------
    dict
        ``n``, ``n_above``, ``n_below``, ``above_bound``, ``below_bound`` [km/h] (None where no
        draw is censored on that side) and ``quantiles``: ``{q: Censored}``.
    """
    if not len(values):
        raise field_error(key, "no draws", "at least one", fmt="s")
    # a speed is never below 0: a draw at the floor lies above one that lifts at rest (0)
    return censored.quantiles(censor(key, values, settings), q,
                              lower=0.0 if search_range(key, settings) is not None else None)


def censored_columns(table: pd.DataFrame, settings: UQSettings | None = None) -> pd.DataFrame:
    """A quantile table for a CSV file: each censored quantile as (value, bound, flag) columns.

    :func:`quantile_table` and :func:`convergence` keep a quantile beyond the top of a search as
    ``inf`` (it orders and plots); a file holds no ``inf``. Every quantile column (``q5``,
    ``contact_q95``, ``q50_linear``, ...) of a row whose quantity is searched
    (:func:`search_range`) gets ``<column>_bound`` and ``<column>_censored`` beside it: an
    ``inf`` becomes an empty value, the top of the search and ``'above'``; a value at the
    lowest speed searched an empty value, that speed and ``'below'``.

    Parameters
    ----------
    table : pandas.DataFrame
        Rows of quantities (index or column ``quantity``), quantile columns [km/h or m/s^2].
    settings : UQSettings, optional
        The settings of the run (default ``UQSettings()``), for the searched ranges.

    Returns
    -------
    pandas.DataFrame
        A copy with the quantity as a column and the bound and flag columns added.
    """
    import re

    t = table.reset_index() if "quantity" not in table.columns else table.copy()
    cols = [c for c in t.columns if re.search(r"(^|_)q\d+(_|$)", str(c))]
    for c in cols:
        v = t[c].to_numpy(float, copy=True)
        bound, flag = np.full(v.size, np.nan), np.full(v.size, "", dtype=object)
        for i, key in enumerate(t["quantity"]):
            rng = search_range(key, settings)
            if rng is None:
                continue
            cz = censor(key, [v[i]], settings)[0]
            if cz.censored:
                v[i], bound[i], flag[i] = np.nan, cz.bound, cz.flag
        at = t.columns.get_loc(c) + 1
        t[c] = v
        t.insert(at, f"{c}_censored", flag)
        t.insert(at, f"{c}_bound", bound)
    return t


def convergence(results: Mapping[str, np.ndarray], sizes: Sequence[int], q=(0.05, 0.5, 0.95)):
    """The quantiles of each quantity over the first ``m`` samples, for each ``m`` in ``sizes``.

    Parameters
    ----------
    results : mapping of str to array_like (n,)
        Quantity name -> one value per sample, in draw order (as :func:`~trackmodel.propagation.evaluate`;
        [m/s^2] or
        [km/h]); NaN (not reached) as in :func:`quantile_table`.
    sizes : sequence of int
        Numbers of leading samples, each >= 1 (a size above ``n`` uses all ``n``).
    q : sequence of float
        Probabilities in [0, 1] [-] (default 0.05, 0.5, 0.95).

    Returns
    -------
    pandas.DataFrame
        Long format: ``quantity``, ``n_samples``, then one column per quantile (``q5``,
        ``q50``, ``q95`` for the default ``q``) in the quantity's unit.
    """
    rows = []
    for k, v in results.items():
        v = np.asarray(v, float)
        for m in sizes:
            rows.append({"quantity": k, "n_samples": int(m),
                         **dict(zip([f"q{100 * x:g}" for x in q], _quantiles(v[:m], q)))})
    return pd.DataFrame(rows)


def reference_values(priors: Priors | None = None, settings: UQSettings | None = None
                     ) -> dict[str, float]:
    """Every quantity for the single sourced set (the base of the priors), same settings.

    Parameters
    ----------
    priors : Priors, optional
        The priors (default :func:`~trackmodel.priors.load_priors`); the factor values are
        :meth:`~trackmodel.priors.Priors.reference_values`.
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).

    Returns
    -------
    dict of str to float
        One value per quantity of :attr:`UQSettings.names`: [m/s^2] for the hull acceleration
        extrema, [km/h] for the speeds (NaN: not reached on the grid).
    """
    pr = load_priors() if priors is None else priors
    s = UQSettings() if settings is None else settings
    r = evaluate_chunk(SampleChunk(pr.reference_values()[None, :], pr, s))
    return {k: float(r[k][0]) for k in s.names}


def salib_problem(priors: Priors) -> dict:
    """The SALib problem of the priors, on the unit hypercube (the inverse CDFs are applied to
    SALib's samples by :meth:`~trackmodel.priors.Priors.ppf`, so each factor keeps its documented shape).

    Parameters
    ----------
    priors : Priors
        The priors whose factors are the problem's variables.

    Returns
    -------
    dict
        ``num_vars`` (d), ``names`` (the factor names) and ``bounds`` ([0, 1] for each, [-]).
    """
    return {"num_vars": priors.dim, "names": priors.names, "bounds": [[0.0, 1.0]] * priors.dim}


@dataclass
class SobolResult:
    """Sobol indices: ``indices`` long DataFrame (quantity, factor, S1, S1_conf, ST, ST_conf),
    ``n_base`` the Saltelli base sample, ``n_evaluations`` = n_base (d + 2) (no second-order
    indices)."""

    indices: object
    n_base: int
    n_evaluations: int
    values: np.ndarray
    results: dict
    elapsed_s: float = math.nan


def sobol_indices(n_base: int = 64, seed: int = 0, priors: Priors | None = None,
                  settings: UQSettings | None = None, **kw) -> SobolResult:
    """First-order and total Sobol indices of every quantity (SALib, Saltelli's scheme).

    SALib's scrambled Sobol sequence (``SALib.sample.sobol.sample``, ``calc_second_order=False``,
    ``n_base (d + 2)`` evaluations) is mapped through the priors' inverse CDFs and evaluated;
    ``SALib.analyze.sobol.analyze`` gives S1, ST and their bootstrap 95 % confidence half-widths.
    A sample where a quantity is NaN (limit not reached) is replaced by the grid's top speed for
    that quantity's analysis (stated in the page).

    Parameters
    ----------
    n_base : int
        Saltelli base sample size, >= 1; a power of 2 keeps the Sobol sequence balanced
        (scipy's Sobol generator warns otherwise; default 64).
    seed : int
        Seed of SALib's scrambling and of its bootstrap (default 0).
    priors : Priors, optional
        The priors (default :func:`~trackmodel.priors.load_priors`).
    settings : UQSettings, optional
        What is computed and how (default ``UQSettings()``).
    **kw
        Passed to :func:`~trackmodel.propagation.evaluate`: ``chunk_size``, ``map_fn``, ``progress``.

    Returns
    -------
    SobolResult
        The indices per quantity and factor ([-], with 95 % confidence half-widths), the
        ``n_base (d + 2)`` factor vectors [factor units] and their quantities ([m/s^2],
        [km/h]), and the wall time [s].  A quantity that does not vary over the sample gets
        all indices 0.
    """
    # SALib stays a local import (a measured import cost): `python -X importtime -c "import
    # trackmodel.uncertainty; import SALib.analyze.sobol"` gives SALib.analyze.sobol 3.3-3.9 s
    # on top of this module's imports (2-core machine at a load of 4.5), which every user of
    # the module (the CLI's Monte Carlo, the bench) would pay without computing a Sobol index
    from SALib.analyze import sobol as sobol_analyze
    from SALib.sample import sobol as sobol_sample

    pr = load_priors() if priors is None else priors
    s = UQSettings() if settings is None else settings
    t0 = time.perf_counter()
    prob = salib_problem(pr)
    u = sobol_sample.sample(prob, int(n_base), calc_second_order=False, seed=int(seed))
    u = np.clip(u, 1e-12, 1 - 1e-12)
    vals = pr.ppf(u)
    res = evaluate(vals, pr, s, **kw)
    tops = {"lift_off_kmh": s.lift_v[-1], "ride_limited_kmh": s.ride_v[1]}
    rows = []
    for k, y in res.items():
        y = np.asarray(y, float)
        y = np.where(np.isfinite(y), y, tops.get(k, s.crit_v[-1]))
        if np.ptp(y) == 0:
            for n in pr.names:
                rows.append({"quantity": k, "factor": n, "S1": 0.0, "S1_conf": 0.0, "ST": 0.0,
                             "ST_conf": 0.0})
            continue
        a = sobol_analyze.analyze(prob, y, calc_second_order=False, seed=int(seed))
        for j, n in enumerate(pr.names):
            rows.append({"quantity": k, "factor": n, "S1": float(a["S1"][j]),
                         "S1_conf": float(a["S1_conf"][j]), "ST": float(a["ST"][j]),
                         "ST_conf": float(a["ST_conf"][j])})
    return SobolResult(pd.DataFrame(rows), int(n_base), int(vals.shape[0]), vals, res,
                       time.perf_counter() - t0)


# -- engines and the two models side by side ------------------------------------------------
def chunk_map(workers: int = 1, scheduler: str | None = None, progress: bool = False,
              connect_timeout_s: float | None = None) -> Callable:
    """A ``map_fn`` for :func:`~trackmodel.propagation.evaluate` on :func:`trackmodel.parallel.run_chunks`.

    Parameters
    ----------
    workers : int
        Local worker processes (1: this process; > 1: a dask LocalCluster for the call).
    scheduler : str, optional
        Address of an existing dask scheduler (default ``$DASK_SCHEDULER_ADDRESS``).
    progress : bool
        A tqdm bar of the chunks done, on stderr (default False).
    connect_timeout_s : float, optional
        How long [s] to wait for the scheduler (see :func:`trackmodel.parallel.run_chunks`).

    Returns
    -------
    callable
        ``map_fn(func, chunks) -> list`` of the chunks' results in order; the chunks depend on
        the problem only, so the engine changes the time, never a bit of the result.
    """
    def map_fn(func, chunks):
        return run_chunks(func, list(chunks), workers=workers, scheduler=scheduler,
                          progress=progress, unit="chunk", connect_timeout_s=connect_timeout_s)

    return map_fn


def paired_changes(linear: Mapping[str, np.ndarray], other: Mapping[str, np.ndarray]
                   ) -> pd.DataFrame:
    """Per-draw relative change of each quantity from the linear model to another model, over
    the draws both computed (the first ``n`` of the same seeded draws).

    Parameters
    ----------
    linear : mapping of str to array (n_lin,)
        The linear model's quantities in draw order ([m/s^2] or [km/h]; NaN: not reached).
    other : mapping of str to array (n,)
        Another model's quantities of the first ``n <= n_lin`` draws (same keys or a subset).

    Returns
    -------
    pandas.DataFrame
        Index the quantities of ``other``; columns ``n`` (draws), ``linear_lo``,
        ``linear_hi``, ``other_lo``, ``other_hi`` (smallest and largest value over those
        draws, in the quantity's unit; inf where a draw does not reach the limit),
        ``change_lo_pct``, ``change_hi_pct`` (smallest and largest ``100 (other - linear) /
        linear`` over the draws where both are finite [%], the book's convention of
        :func:`trackmodel.reporting.compare.pct_diff`: -50 % is half the magnitude, whatever the sign;
        NaN if none) and
        ``n_compared`` (those draws).
    """
    rows = {}
    for k, v in other.items():
        b = np.asarray(v, float)
        a = np.asarray(linear[k], float)[:b.size]
        ok = np.isfinite(a) & np.isfinite(b) & (a != 0)
        ch = 100.0 * (b[ok] - a[ok]) / a[ok]
        aa = np.where(np.isfinite(a), a, np.inf)
        bb = np.where(np.isfinite(b), b, np.inf)
        rows[k] = {"n": int(b.size), "linear_lo": float(aa.min()), "linear_hi": float(aa.max()),
                   "other_lo": float(bb.min()), "other_hi": float(bb.max()),
                   "change_lo_pct": float(ch.min()) if ch.size else math.nan,
                   "change_hi_pct": float(ch.max()) if ch.size else math.nan,
                   "n_compared": int(ok.sum())}
    return pd.DataFrame(rows).T.rename_axis("quantity")
