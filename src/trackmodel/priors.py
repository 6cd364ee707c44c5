r"""Priors of the uncertainty study: documented distributions of the unpublished parameters.

A priors file (``data/priors/*.toml``, or a user's file) gives each uncertain quantity a
:class:`Factor`: its distribution, how it sets the fields of a :class:`~trackmodel.params.VehicleParams`
and its source.  :func:`load_priors` reads and validates one against a base set and returns the
joint :class:`Priors` (independent factors), which draws factor values and turns them into
parameter sets (:meth:`Priors.to_params`).  The propagation of the draws is
:mod:`trackmodel.propagation`, the studies over them :mod:`trackmodel.uncertainty`.

A factor's range is absolute (``lo``, ``mode``, ``hi`` in its unit), relative to the set's own
value (``relative = [a, b]``), or relative to a property of the set named by ``basis``
(``relative`` times the set's value of one of :data:`BASES`: for the optional keys a set need
not define, e.g. a damper knee as a fraction of the set's own damper velocity).  SI units.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from .params import FIELDS, N_STATIONS, VehicleParams, load_params, reference_params
from ._tools import TrackmodelError, field_error, rule_error

__all__ = ["PriorError", "Factor", "Priors", "load_priors", "available_priors", "default_priors",
           "DISTRIBUTIONS", "APPLY", "BASES"]

_DATA = "trackmodel.data.priors"
DISTRIBUTIONS = ("uniform", "triangular", "loguniform")
APPLY = ("scalar", "radius_of_gyration", "all_stations", "span", "centroid_offset")
BASES = ("damper_velocity", "travel", "k")
"""What a factor's ``basis`` may name (its range is ``relative`` times the base set's value of
it, given to :func:`load_priors` as ``bases``): the set's largest damper velocity at 25 km/h on
the hill [m/s], its suspension travel [m] and its mean suspension stiffness ``k`` [N/m]
(:func:`trackmodel.propagation.limit_bases` computes all three)."""


class PriorError(TrackmodelError):
    """A priors file is invalid (one line naming the file, the factor and the field)."""


def _stations_at(base: Sequence[float] | None, v: float) -> list[float]:
    """Station 1 at ``v``, the others in the base set's ratio to station 1 (``v`` at every
    station where the set has one value for all, a zero at station 1, or no value)."""
    if base is None:
        return [float(v)] * N_STATIONS
    b0 = float(base[0])
    if b0 == 0:
        return [float(v)] * N_STATIONS
    return [float(v) * (float(x) / b0) for x in base]


@dataclass(frozen=True)
class Factor:
    """One uncertain quantity: its distribution, how it sets the parameters, and its source.

    ``lo``, ``hi`` bound the support (unit ``unit``); ``mode`` is the triangular mode (for the
    other shapes it is the reference value, for display only); ``relative`` the file's ``[a,
    b]`` where the range was stated relative to the base set (None: stated absolutely);
    ``basis`` the property of the set it is relative to (one of :data:`BASES`; None: the set's
    own value of the field).
    """

    name: str
    param: str
    apply: str
    dist: str
    lo: float
    hi: float
    mode: float
    unit: str
    source: str
    relative: tuple | None = None
    basis: str | None = None

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF: values [unit] of uniform numbers ``u`` in [0, 1].

        Parameters
        ----------
        u : array_like of float
            Probabilities in [0, 1] [-], any shape.

        Returns
        -------
        numpy.ndarray
            The factor's values at those probabilities, same shape as ``u``, in the factor's
            unit ``unit`` (e.g. kg, N/m, m).
        """
        u = np.asarray(u, float)
        a, b = self.lo, self.hi
        if self.dist == "uniform":
            return a + (b - a) * u
        if self.dist == "loguniform":
            return np.exp(math.log(a) + (math.log(b) - math.log(a)) * u)
        c = (self.mode - a) / (b - a)                        # triangular
        return np.where(u < c, a + np.sqrt(u * (b - a) * (self.mode - a)),
                        b - np.sqrt((1 - u) * (b - a) * (b - self.mode)))

    def moments(self) -> tuple[float, float]:
        """Mean and standard deviation of the distribution [unit] (closed forms).

        Returns
        -------
        tuple of float
            ``(mean, sd)`` in the factor's unit ``unit``.
        """
        a, b, c = self.lo, self.hi, self.mode
        if self.dist == "uniform":
            return (a + b) / 2, (b - a) / math.sqrt(12)
        if self.dist == "triangular":
            m = (a + b + c) / 3
            var = (a * a + b * b + c * c - a * b - a * c - b * c) / 18
            return m, math.sqrt(var)
        la, lb = math.log(a), math.log(b)
        m = (b - a) / (lb - la)
        m2 = (b * b - a * a) / (2 * (lb - la))
        return m, math.sqrt(max(m2 - m * m, 0.0))


@dataclass(frozen=True)
class Priors:
    """The joint prior: independent :class:`Factor` s applied to a base parameter set."""

    name: str
    factors: tuple[Factor, ...]
    base: VehicleParams
    fixed: tuple[str, ...]
    fixed_source: str

    @property
    def names(self) -> list[str]:
        """The factor names, in the order of :attr:`factors` (the columns of the samples)."""
        return [f.name for f in self.factors]

    @property
    def dim(self) -> int:
        """Number of factors ``d``."""
        return len(self.factors)

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Factor values (n, d) of uniform numbers (n, d) in [0, 1].

        Parameters
        ----------
        u : array_like of float, shape (n, d) or (d,)
            Probabilities in [0, 1] [-], one column per factor (in the order of
            :attr:`factors`); a single row may be given as (d,).

        Returns
        -------
        numpy.ndarray, shape (n, d)
            Column ``j`` is :meth:`Factor.ppf` of factor ``j`` [factor ``j``'s unit].

        Raises
        ------
        ValueError
            If ``u`` does not have one column per factor.
        """
        u = np.atleast_2d(np.asarray(u, float))
        if u.shape[1] != self.dim:
            raise ValueError(f"u: expected {self.dim} columns (one per factor), got {u.shape[1]}")
        return np.column_stack([f.ppf(u[:, j]) for j, f in enumerate(self.factors)])

    def sample(self, n: int, rng: "np.random.Generator | int | None" = None) -> np.ndarray:
        """``n`` independent draws (n, d) [factor units] from a seeded Generator.

        Parameters
        ----------
        n : int
            Number of draws, >= 0.
        rng : numpy.random.Generator, int or None
            The generator, or a seed for :func:`numpy.random.default_rng` (None: fresh,
            unseeded entropy; the draws are then not reproducible).

        Returns
        -------
        numpy.ndarray, shape (n, d)
            One row per draw, one column per factor [factor units].
        """
        rng = np.random.default_rng(rng)
        return self.ppf(rng.random((int(n), self.dim)))

    def reference_values(self) -> np.ndarray:
        """The factor values (d,) of the base set itself (the single sourced value).

        Returns
        -------
        numpy.ndarray, shape (d,)
            One value per factor [factor units]: the base set's field for ``'scalar'`` and
            ``'all_stations'`` (station 1; NaN where the set has none, e.g. no damper knee),
            ``sqrt(J_o / M_o)`` [m] for
            ``'radius_of_gyration'``, ``L_1 - L_5`` [m] for ``'span'`` and ``-(L_1 + L_5) / 2``
            [m] for ``'centroid_offset'``.
        """
        return np.array([_own_value(f.apply, f.param, self.base) for f in self.factors], float)

    def to_params(self, values: np.ndarray, name: str = "sample") -> list[VehicleParams]:
        """Validated parameter sets, one per row of factor values (``base.replace(...)``).

        Parameters
        ----------
        values : array_like of float, shape (n, d) or (d,)
            Factor values, one column per factor [factor units] (e.g. from :meth:`sample` or
            :meth:`ppf`).
        name : str
            Prefix of the sets' names (free text; default ``'sample'``): row ``i`` is named
            ``f"{name}{i}"``.

        Returns
        -------
        list of VehicleParams
            One set per row (SI units): the base set with each factor applied as its ``apply``
            says; an ``'all_stations'`` factor sets station 1 and the other stations keep the
            base set's ratio to it; the stations keep their relative spacing, scaled to the
            span and shifted by the centroid offset; ``J_o = M_o r^2`` when the radius of
            gyration ``r`` [m] is a factor.  Every factor at the base set's own value
            (:meth:`reference_values`) gives the base set back.

        Raises
        ------
        trackmodel.params.ParameterError
            If a resulting set is invalid (one line naming the field).
        """
        values = np.atleast_2d(np.asarray(values, float))
        b = self.base
        # the stations about the middle of the running gear (L1 + L5 = 0); a draw scales them
        # to its span and puts that middle at -offset from the centroid
        Lsym = np.asarray(b.L) - (b.L[0] + b.L[-1]) / 2
        span0 = Lsym[0] - Lsym[-1]
        out = []
        for i, row in enumerate(values):
            ch: dict = {}
            r_g, span, off = None, span0, -(b.L[0] + b.L[-1]) / 2
            for f, v in zip(self.factors, row):
                v = float(v)
                if f.apply == "scalar":
                    ch[f.param] = v
                elif f.apply == "radius_of_gyration":
                    r_g = v
                elif f.apply == "all_stations":
                    ch[f.param] = _stations_at(getattr(b, f.param), v)
                elif f.apply == "span":
                    span = v
                else:
                    off = v
            if r_g is not None:
                ch["J_o"] = ch.get("M_o", b.M_o) * r_g * r_g
            ch["L"] = [float(x) for x in Lsym * (span / span0) - off]
            out.append(b.replace(name=f"{name}{i}", **ch))
        return out

    def joined(self, other: "Priors") -> "Priors":
        """These priors and another's factors on the same base set (independent).

        Parameters
        ----------
        other : Priors
            Priors on the same base set (same :meth:`~trackmodel.params.VehicleParams.digest`),
            with factor names of their own.

        Returns
        -------
        Priors
            This set's factors, then ``other``'s (the columns of a draw in that order), named
            ``'<name>+<other name>'``, with this one's fixed fields.

        Raises
        ------
        PriorError
            If the bases differ or a factor name is in both.
        """
        if other.base.digest() != self.base.digest():
            raise rule_error(f"priors {other.name}: base", f"set {other.base.name!r}, not "
                             f"{self.base.name!r}", "priors on the same base set",
                             error=PriorError)
        both = sorted(set(self.names) & set(other.names))
        if both:
            raise rule_error(f"priors {other.name}: factors.{both[0]}", f"also in {self.name}",
                             "factor names of its own", error=PriorError)
        return Priors(f"{self.name}+{other.name}", self.factors + other.factors, self.base,
                      self.fixed, self.fixed_source)

    def frame(self):
        """The priors as a table: factor, parameter, shape, range, mode, mean, sd, source.

        Returns
        -------
        pandas.DataFrame
            One row per factor: ``factor``, ``sets``, ``how``, ``unit``, ``shape``, ``low``,
            ``mode`` (NaN unless triangular), ``high``, ``mean``, ``sd``, ``reference`` (the
            base set's value) and ``source``; values in the factor's ``unit``; and, if a
            factor is stated relative to the base set, ``relative`` (its ``a to b``, empty for
            the absolute ones).
        """
        ref = self.reference_values()
        rows = []
        for f, r in zip(self.factors, ref):
            m, s = f.moments()
            rows.append({"factor": f.name, "sets": f.param, "how": f.apply, "unit": f.unit,
                         "shape": f.dist, "low": f.lo, "mode": f.mode if f.dist == "triangular"
                         else math.nan, "high": f.hi, "mean": m, "sd": s, "reference": r,
                         "source": f.source})
            if any(g.relative is not None for g in self.factors):
                rows[-1]["relative"] = ("" if f.relative is None else
                                        f"{f.relative[0]:g} to {f.relative[1]:g}"
                                        + (f" x {f.basis}" if f.basis else ""))
        return pd.DataFrame(rows)


def available_priors() -> list[str]:
    """Names of the shipped priors (``'reference'``).

    Returns
    -------
    list of str
        The stems of ``data/priors/*.toml``, sorted.
    """
    return sorted(p.name[:-5] for p in resources.files(_DATA).iterdir()
                  if p.name.endswith(".toml"))


def default_priors(params: "VehicleParams | str | None" = None) -> str:
    """The shipped priors a build of ``params`` uses when none is named.

    Parameters
    ----------
    params : VehicleParams, str or None
        The build's set, anything :func:`trackmodel.params.load_params` accepts.

    Returns
    -------
    str
        ``'reference'`` (the absolute ranges of the article's vehicle) for the reference set
        (the same values), ``'relative'`` (ranges around the set's own values) for any other.
    """
    p = load_params(params)
    return "reference" if p.digest() == reference_params().digest() else "relative"


def _own_value(apply: str, param: str, b: VehicleParams) -> float:
    """The base set's own value of a factor (as :meth:`Priors.reference_values`)."""
    if apply == "scalar":
        return float(getattr(b, param))
    if apply == "radius_of_gyration":
        return math.sqrt(b.J_o / b.M_o)
    if apply == "all_stations":
        v = getattr(b, param)
        return math.nan if v is None else float(v[0])
    if apply == "span":
        return float(b.L[0] - b.L[-1])
    return -(b.L[0] + b.L[-1]) / 2


def _factor(name: str, d: Mapping, base: VehicleParams, bases: Mapping[str, float]) -> Factor:
    def num(key, v=None):
        v = d.get(key) if v is None else v
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise field_error(f"factors.{name}.{key}", v, "a finite number", error=PriorError)
        return float(v)

    for key in ("param", "apply", "dist", "unit", "source"):
        if not isinstance(d.get(key), str) or not d.get(key):
            raise rule_error(f"factors.{name}.{key}", "missing", "a non-empty string", error=PriorError)
    if d["param"] not in FIELDS:
        raise field_error(f"factors.{name}.param", d['param'], ', '.join(FIELDS), error=PriorError)
    if d["apply"] not in APPLY:
        raise field_error(f"factors.{name}.apply", d['apply'], ', '.join(APPLY), error=PriorError)
    if d["dist"] not in DISTRIBUTIONS:
        raise field_error(f"factors.{name}.dist", d["dist"], ", ".join(DISTRIBUTIONS), error=PriorError)
    rel = None
    if "relative" in d:
        r = d["relative"]
        absolute = [k for k in ("lo", "hi", "mode") if k in d]
        if absolute:
            raise field_error(f"factors.{name}.{absolute[0]}", "a value beside 'relative'",
                              "either lo, hi (and mode) or relative = [low, high]", fmt="s",
                              error=PriorError)
        if not isinstance(r, list) or len(r) != 2:
            raise field_error(f"factors.{name}.relative", r, "[low, high]", error=PriorError)
        rel = (num("relative", r[0]), num("relative", r[1]))
        basis = d.get("basis")
        if basis is not None and basis not in BASES:
            raise field_error(f"factors.{name}.basis", basis, ", ".join(BASES), error=PriorError)
        if basis is not None and not bases.get(basis, 0) > 0:
            raise rule_error(f"factors.{name}.basis", f"no value of {basis!r} given",
                             "bases[basis] > 0 (trackmodel.propagation.limit_bases)",
                             error=PriorError)
        own = _own_value(d["apply"], d["param"], base) if basis is None else float(bases[basis])
        if basis is not None:                        # a factor of the set's property
            lo, hi = own * rel[0], own * rel[1]
            mode = (lo + hi) / 2 if d["dist"] != "loguniform" else math.sqrt(lo * hi)
            if d["dist"] == "triangular" or not 0 < rel[0] < rel[1]:
                raise field_error(f"factors.{name}.relative", list(rel), "0 < low < high, a "
                                  "uniform or loguniform shape beside 'basis'", error=PriorError)
        elif d["apply"] == "centroid_offset":        # a fraction of the span, added
            span = float(base.L[0] - base.L[-1])
            lo, hi = own + rel[0] * span, own + rel[1] * span
        else:                                        # a factor of the set's own value
            if not own > 0:                          # also NaN: the set has no value
                raise field_error(f"factors.{name}.relative", f"{own:g} {d['unit']} in the set "
                                  f"{base.name!r}", "an absolute range (lo, hi)", fmt="s",
                                  error=PriorError)
            lo, hi = own * rel[0], own * rel[1]
        if basis is None:
            mode = own
        if basis is None and (not rel[0] < rel[1] or not lo <= mode <= hi):
            one = "0" if d["apply"] == "centroid_offset" else "1"
            raise field_error(f"factors.{name}.relative", list(rel), f"low < high, low <= {one} <= "
                              "high (the set's own value)", error=PriorError)
    else:
        lo, hi, mode = num("lo"), num("hi"), num("mode")
    if not lo < hi or not lo <= mode <= hi:
        raise rule_error(f"factors.{name}", f"got lo={lo:g}, mode={mode:g}, hi={hi:g}",
                         "lo <= mode <= hi and lo < hi", error=PriorError)
    if d["dist"] == "loguniform" and lo <= 0:
        raise rule_error(f"factors.{name}.lo", f"got {lo:g}", "> 0 for 'loguniform'", error=PriorError)
    if d["apply"] != "centroid_offset" and lo <= 0:
        raise rule_error(f"factors.{name}.lo", f"got {lo:g}", f"> 0 ({d['unit']})", error=PriorError)
    return Factor(name, d["param"], d["apply"], d["dist"], lo, hi, mode, d["unit"], d["source"],
                  rel, d.get("basis") if rel is not None else None)


def load_priors(name: str = "reference", base: "VehicleParams | str | None" = None,
                bases: Mapping[str, float] | None = None) -> Priors:
    """Priors from ``data/priors/<name>.toml`` or a priors file (see the shipped files'
    comments for every source).

    A factor states its range either absolutely (``lo``, ``hi`` and ``mode``, in its unit: the
    article's vehicle in ``reference.toml``) or relative to the base set (``relative = [a,
    b]``: from ``a`` to ``b`` times the set's own value, or, for a ``'centroid_offset'``, the
    set's own offset plus ``a`` to ``b`` times its span; the mode is the set's own value;
    ``relative.toml``), or, with ``basis`` naming one of :data:`BASES`, from ``a`` to ``b``
    times that property of the set (given in ``bases``; a uniform or log-uniform shape, whose
    display ``mode`` is the range's middle; ``limits.toml``).

    Parameters
    ----------
    name : str or path
        Name of a shipped priors file, one of :func:`available_priors` (default
        ``'reference'``), or the path of a ``.toml`` priors file.
    base : VehicleParams, str or None
        The base parameter set, anything :func:`trackmodel.params.load_params` accepts (SI
        units); it provides every field the factors do not set, among them the fixed ``k``
        [N/m] and ``D`` [N s/m], and the own values of the relative factors.  None (default):
        the file's ``base`` entry (default ``'reference'``).
    bases : mapping of str to float, optional
        The base set's value of each :data:`BASES` entry a factor's ``basis`` names (e.g.
        :func:`trackmodel.propagation.limit_bases`; [m/s], [m], [N/m]); needed only by such
        factors.

    Returns
    -------
    Priors
        The factors (independent), the base set, the fixed fields and their source; ``name``
        is the file's stem.

    Raises
    ------
    PriorError
        One line naming the file, the factor and the field, if the file is invalid, cannot be
        read or ``name`` is not shipped.
    """
    text = str(name)
    path = Path(text)
    if path.suffix.lower() == ".toml" or "/" in text or path.exists():
        label = path.name
        try:
            raw = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise PriorError(f"priors {label}: cannot read ({exc.strerror})") from None
    else:
        res = resources.files(_DATA).joinpath(f"{text}.toml")
        if not res.is_file():
            raise PriorError(f"priors: no shipped priors named {text!r}; available: "
                             + ", ".join(available_priors()))
        label, raw = f"{text}.toml", res.read_text(encoding="utf-8")
    try:
        data = tomllib.loads(raw)
    except tomllib.TOMLDecodeError as exc:
        raise PriorError(f"priors {label}: not valid TOML ({exc})") from None
    b = load_params(data.get("base", "reference") if base is None else base)
    try:
        facs = data.get("factors", {})
        if not isinstance(facs, Mapping) or not facs:
            raise PriorError("factors: no [factors.*] tables")
        facs = tuple(_factor(k, v if isinstance(v, Mapping) else {}, b, bases or {})
                     for k, v in facs.items())
    except PriorError as exc:
        raise PriorError(f"priors {label}: {exc}") from None
    return Priors(path.stem if label == path.name else text, facs, b,
                  tuple(data.get("fixed", ())), str(data.get("fixed_source", "")))
