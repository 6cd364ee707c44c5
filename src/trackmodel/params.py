"""Vehicle parameter sets: one typed, validated data class and its loaders.

The names follow the article's nomenclature (section 11) and every value is SI:

========  =======  ===========================================================
name      unit     meaning
========  =======  ===========================================================
``M_o``   kg       half of the sprung (hull) mass, i.e. one side of the vehicle
``J_o``   kg m^2   half of the hull pitch inertia about its centroid
``M_w``   kg       unsprung mass at each road-wheel station (list of 5)
``K_w``   N/m      lumped track/tyre vertical stiffness at each station (5)
``D_w``   N s/m    lumped track/tyre vertical damping at each station (5)
``k``     N/m      suspension stiffness at each station (5)
``D``     N s/m    suspension damping at each station (5)
``L``     m        signed distance of each station from the hull centroid,
                   forward positive; station 1 is the front one (5)
========  =======  ===========================================================

Optional keys of the contact model (:mod:`trackmodel.contact`; the linear model ignores them),
each a scalar (all stations) or a list of 5, or absent / ``null`` for none (no stop, no limit):

==========================  =====  =======================================================
``bump_travel``             m      jounce travel from the static position to the bump stop
                                   (> 0)
``bump_stiffness``          N/m    stiffness of the bump stop once engaged (> 0)
``rebound_travel``          m      rebound (extension) travel from the static position to
                                   the rebound stop (> 0)
``rebound_stiffness``       N/m    stiffness of the rebound stop once engaged (> 0)
``damper_knee_velocity``    m/s    damper velocity beyond which the damper's force grows
                                   more slowly (the blow-off knee, > 0)
``damper_blowoff_ratio``    -      slope of the damper's force beyond the knee, as a
                                   fraction of ``D`` (0 to 1; 1 = no limit)
==========================  =====  =======================================================

A stop's travel needs its stiffness, and the damper's knee velocity its ratio (the second key
alone defines nothing).

Optional scalars of the vehicle's geometry that pages use (the 7-DOF model itself ignores them),
the reference set's value where a file leaves them out:

================  =====  =================================================================
``driver_x``      m      signed distance of the driver's seat from the hull centroid, forward
                         positive (the ride pages, :mod:`trackmodel.comfort`; default
                         :data:`DEFAULT_DRIVER_X`)
``hull_length``   m      hull length, as drawn with the mode shapes (> 0; default
                         :data:`DEFAULT_HULL_LENGTH`)
``wheel_radius``  m      road-wheel radius, for the wheel-envelope road (> 0; default
                         :data:`DEFAULT_WHEEL_RADIUS`)
================  =====  =================================================================

Named parameter sets live as TOML files in ``trackmodel/data/params/``; each file holds the
values, a ``[units]`` table (the SI unit of each value, checked against :data:`UNITS` on loading)
and a ``[sources]`` table (where each value comes from, read by :func:`sources`).  A user's file
may carry the same two tables (both optional).  The article publishes only ``k`` and ``D``
(section 4); the ``reference`` set chooses the others from public sources (see its
``[sources]`` table):

* ``M_o = 3700 kg``: FV101 Scorpion / Tosan combat mass 8 t, less 10 unsprung stations, halved.
* ``J_o = 7330 kg m^2``: uniform box of the hull envelope (4.4 m x 2.1 m) with mass ``M_o``.
* ``M_w = 60.7 kg``: Project Chrono M113 road wheel (35.6 kg) plus a third of its arm (75.3 kg).
* ``K_w = 2e6 N/m``: middle of the 1e6-3e6 N/m range of lumped track stiffness in such models.
* ``D_w = 2 kN s/m``: an assumption (wheel-hop damping ratio about 0.09 from the track alone).
* ``k = 110 kN/m`` and ``D = 20 kN s/m`` at stations 1 and 5, 0 elsewhere: the article.
* ``L = 1.2, 0.6, 0, -0.6, -1.2 m``: 2.4 m first-to-last station (FV101), equal spacing assumed.
* ``bump_travel = 0.20 m``, ``bump_stiffness = 1.1e6 N/m``: assumptions (see ``reference.toml``).
* ``driver_x = 1.5 m``: an assumption (the FV101 driver sits in the front of the 4.4 m hull).
* ``hull_length = 4.4 m``: the FV101 hull envelope (as for ``J_o``); ``wheel_radius = 0.305 m``:
  Project Chrono's M113 road wheel (the FV101 figure is not published).

A second real vehicle ships as ``m113``: an M113-class armoured personnel carrier derived from
Project Chrono's open M113 model and published M113 data (see ``m113.toml``'s ``[sources]``).
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from ._tools import TrackmodelError, check_number, field_error, rule_error

__all__ = [
    "N_STATIONS",
    "ParameterError",
    "VehicleParams",
    "PER_STATION",
    "SCALARS",
    "OPTIONAL",
    "SCALAR_OPTIONAL",
    "DEFAULT_DRIVER_X",
    "DEFAULT_HULL_LENGTH",
    "DEFAULT_WHEEL_RADIUS",
    "ORIGINS",
    "available_sets",
    "load_params",
    "params_from_dict",
    "reference_params",
    "sources",
    "parameter_sources",
    "describe",
    "set_file",
    "UNITS",
    "MEANINGS",
]

N_STATIONS = 5
SCALARS = ("M_o", "J_o")
PER_STATION = ("M_w", "K_w", "D_w", "k", "D", "L")
OPTIONAL = ("bump_travel", "bump_stiffness", "rebound_travel", "rebound_stiffness",
            "damper_knee_velocity", "damper_blowoff_ratio")
"""Optional per-station keys of the contact model (scalar or list of 5, or None for none)."""
PAIRED = (("bump_travel", "bump_stiffness"), ("rebound_travel", "rebound_stiffness"),
          ("damper_knee_velocity", "damper_blowoff_ratio"))
"""Optional keys of which the first needs the second (a stop, the damper limit); the second
alone defines nothing."""
SCALAR_OPTIONAL = ("driver_x", "hull_length", "wheel_radius")
"""Optional scalar geometry keys the pages use (the reference set's value where a file omits
them)."""
FIELDS = SCALARS + PER_STATION + OPTIONAL + SCALAR_OPTIONAL
DEFAULT_DRIVER_X = 1.5
"""The driver seat's position [m] where a set gives none: the reference set's ``driver_x``
(an assumption, see ``reference.toml``; a test checks that the two agree)."""
DEFAULT_HULL_LENGTH = 4.4
"""The hull length [m] where a set gives none: the reference set's ``hull_length``."""
DEFAULT_WHEEL_RADIUS = 0.305
"""The road-wheel radius [m] where a set gives none: the reference set's ``wheel_radius``."""

# which rule applies to each field: "positive" (> 0), "nonnegative" (>= 0), or "position"
_RULES = {
    "M_o": "positive",
    "J_o": "positive",
    "M_w": "positive",
    "K_w": "positive",
    "k": "positive",
    "D_w": "nonnegative",
    "D": "nonnegative",
    "L": "position",
    "bump_travel": "positive",
    "bump_stiffness": "positive",
    "rebound_travel": "positive",
    "rebound_stiffness": "positive",
    "damper_knee_velocity": "positive",
    "damper_blowoff_ratio": "fraction",
    "driver_x": "position",
    "hull_length": "positive",
    "wheel_radius": "positive",
}
UNITS: dict[str, str] = {"M_o": "kg", "J_o": "kg m²", "M_w": "kg", "K_w": "N/m",
                         "D_w": "N s/m", "k": "N/m", "D": "N s/m", "L": "m",
                         "bump_travel": "m", "bump_stiffness": "N/m", "rebound_travel": "m",
                         "rebound_stiffness": "N/m", "damper_knee_velocity": "m/s",
                         "damper_blowoff_ratio": "-", "driver_x": "m",
                         "hull_length": "m", "wheel_radius": "m"}
"""Unit of each field (SI), as shown in tables; the ``[units]`` table of a file must agree."""
META = ("sources", "units", "origin")
"""Tables of a parameter file that describe the values rather than set them (``origin``: where
``trackmodel params --json`` says each value came from; ignored on loading)."""
ORIGINS = ("file", "reference")
"""Where a value of a set comes from: its own file, or the reference set (a key it omits)."""


class ParameterError(TrackmodelError):
    """A parameter file or value is invalid.  The message is one line naming the field."""


@dataclass(frozen=True)
class VehicleParams:
    """Parameters of one side of the 7-DOF half-vehicle model (SI units, see module docstring).

    Per-station values are tuples of 5 floats, station 1 (front) first.  Instances are immutable
    and validated on construction; use :meth:`replace` to derive a modified set.
    """

    M_o: float
    J_o: float
    M_w: tuple[float, ...]
    K_w: tuple[float, ...]
    D_w: tuple[float, ...]
    k: tuple[float, ...]
    D: tuple[float, ...]
    L: tuple[float, ...]
    bump_travel: tuple[float, ...] | None = None
    bump_stiffness: tuple[float, ...] | None = None
    rebound_travel: tuple[float, ...] | None = None
    rebound_stiffness: tuple[float, ...] | None = None
    damper_knee_velocity: tuple[float, ...] | None = None
    damper_blowoff_ratio: tuple[float, ...] | None = None
    driver_x: float = DEFAULT_DRIVER_X
    hull_length: float = DEFAULT_HULL_LENGTH
    wheel_radius: float = DEFAULT_WHEEL_RADIUS
    name: str = dataclasses.field(default="custom", compare=False)

    def __post_init__(self) -> None:
        for f in FIELDS:
            value = getattr(self, f)
            if f in SCALARS or f in SCALAR_OPTIONAL:
                object.__setattr__(self, f, _check_scalar(f, value))
            elif f in OPTIONAL:
                object.__setattr__(self, f, _check_optional(f, value))
            else:
                object.__setattr__(self, f, _check_list(f, value))
        L = self.L
        for i in range(N_STATIONS - 1):
            if not L[i] > L[i + 1]:
                raise ParameterError(
                    f"L: must be strictly decreasing from front (station 1) to rear (station 5), "
                    f"got L[{i + 1}]={L[i]:g} m and L[{i + 2}]={L[i + 1]:g} m")
        for first, second in PAIRED:   # the second alone sets nothing (no stop, no limit)
            if getattr(self, first) is not None and getattr(self, second) is None:
                raise rule_error(second, f"required where {first} is set",
                                 f"{_allowed_words(second)}, a scalar or a list of 5",
                                 error=ParameterError)

    # -- conversions -------------------------------------------------------------------------
    def to_dict(self, include_optional: bool = False) -> dict[str, Any]:
        """The set in the file schema: scalars as floats, per-station values as lists of 5.

        The optional keys (:data:`OPTIONAL`, :data:`SCALAR_OPTIONAL`) are included with
        ``include_optional=True`` (``None`` where absent: JSON ``null``); by default the dict
        holds the linear model's eight fields.
        """
        out: dict[str, Any] = {}
        for f in FIELDS:
            if (f in OPTIONAL or f in SCALAR_OPTIONAL) and not include_optional:
                continue
            v = getattr(self, f)
            if v is None:
                out[f] = None
            else:
                out[f] = (float(v) if f in SCALARS or f in SCALAR_OPTIONAL
                          else [float(x) for x in v])
        return out

    def to_json(self) -> str:
        """JSON text of the full set, optional keys included (stable key order), loadable again
        by :func:`load_params`."""
        return json.dumps(self.to_dict(include_optional=True), indent=2)

    @property
    def has_bump_stop(self) -> bool:
        """True if a bump stop is defined (``bump_travel`` set)."""
        return self.bump_travel is not None

    @property
    def has_rebound_stop(self) -> bool:
        """True if a rebound stop is defined (``rebound_travel`` set)."""
        return self.rebound_travel is not None

    @property
    def has_damper_limit(self) -> bool:
        """True if the dampers have a force limit (``damper_knee_velocity`` set)."""
        return self.damper_knee_velocity is not None

    def digest(self) -> str:
        """SHA-256 (hex, first 16 digits) of every value in the file schema, optional keys
        included (stops, damper limits, driver seat, hull length, wheel radius): two sets
        have the same digest exactly when they have the same values, whatever their name or
        file format.  The pages tell the article's vehicle from a user's by it."""
        text = json.dumps(self.to_dict(include_optional=True), sort_keys=True,
                          separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]

    def replace(self, **changes: Any) -> "VehicleParams":
        """A validated copy with some fields changed (``name`` defaults to ``'custom'``)."""
        changes.setdefault("name", "custom")
        return dataclasses.replace(self, **changes)

    @property
    def static_load_N(self) -> float:
        """Weight carried by the five track stations of one side, (M_o + sum M_w) g [N]."""
        return (self.M_o + sum(self.M_w)) * G


G = 9.80665  # standard gravity [m/s^2]


def _number(field: str, value: Any, where: str = "") -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"{field}{where}: expected a number, got {value!r}")
    return float(value)


_BOUNDS = {"positive": (0.0, True), "nonnegative": (0.0, False), "position": (None, True),
           "fraction": (0.0, False)}
_ALLOWED = {"positive": "finite and > 0", "nonnegative": "finite and >= 0",
            "position": "finite", "fraction": "from 0 to 1"}


def _ascii_unit(field: str) -> str:
    return UNITS[field].replace("²", "^2")


def _allowed_words(field: str) -> str:
    return f"{_ALLOWED[_RULES[field]]} ({_ascii_unit(field)})"


def _check_value(field: str, x: float, where: str = "") -> float:
    lo, lo_open = _BOUNDS[_RULES[field]]
    hi = 1.0 if _RULES[field] == "fraction" else None
    return check_number(x, f"{field}{where}", lo=lo, lo_open=lo_open, hi=hi,
                        allowed=_allowed_words(field), error=ParameterError, fmt="g")


def _check_scalar(field: str, value: Any) -> float:
    return _check_value(field, _number(field, value))


def _check_optional(field: str, value: Any) -> tuple[float, ...] | None:
    """An optional per-station key: None, a scalar (broadcast to 5 stations) or a list of 5."""
    if value is None:
        return None
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return (_check_value(field, float(value)),) * N_STATIONS
    return _check_list(field, value)


def _check_list(field: str, value: Any) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise ParameterError(f"{field}: expected a list of {N_STATIONS} numbers, got {value!r}")
    if len(value) != N_STATIONS:
        raise ParameterError(
            f"{field}: expected a list of exactly {N_STATIONS} values (one per station), "
            f"got {len(value)}")
    return tuple(_check_value(field, _number(field, v, f"[{i + 1}]"), f"[{i + 1}]")
                 for i, v in enumerate(value))


# -- loading ---------------------------------------------------------------------------------
_DATA = "trackmodel.data.params"


def available_sets() -> list[str]:
    """Names of the parameter sets shipped with the package (e.g. ``'reference'``)."""
    files = resources.files(_DATA)
    return sorted(p.name[:-5] for p in files.iterdir() if p.name.endswith(".toml"))


def _read_mapping(path: Path) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ParameterError(f"{path}: no such parameter file") from None
    except OSError as exc:
        raise ParameterError(f"{path}: cannot read ({exc.strerror})") from None
    suffix = path.suffix.lower()
    try:
        if suffix == ".json":
            data = json.loads(text, parse_constant=lambda c: float(c))
        elif suffix == ".toml":
            data = tomllib.loads(text)
        else:
            raise ParameterError(f"{path}: parameter files must end in .json or .toml")
    except json.JSONDecodeError as exc:
        raise ParameterError(f"{path}: not valid JSON (line {exc.lineno}: {exc.msg})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"{path}: not valid TOML ({exc})") from None
    if not isinstance(data, dict):
        raise ParameterError(f"{path}: expected a table/object of parameters at top level")
    return data


def _builtin_mapping(name: str) -> dict[str, Any]:
    res = resources.files(_DATA).joinpath(f"{name}.toml")
    if not res.is_file():
        raise ParameterError(
            f"params: no shipped parameter set named {name!r}; available: "
            + ", ".join(available_sets()))
    return tomllib.loads(res.read_text(encoding="utf-8"))


def _split_meta(data: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, str]]:
    """The values of a parameter mapping, and its ``[sources]`` table, both checked.

    The ``[units]`` table, if present, must give each field its SI unit (:data:`UNITS`; ``^2``
    may stand for ``²``): the file documents its units, it cannot change them.
    """
    values = {k: v for k, v in data.items() if k not in META}
    for table in META:
        meta = data.get(table, {})
        if not isinstance(meta, Mapping):
            raise field_error(table, meta, f"a table of {{field = text}} for fields among "
                              f"{', '.join(FIELDS)}", error=ParameterError)
        for key, text in meta.items():
            if key not in FIELDS:
                raise ParameterError(f"{table}.{key}: unknown parameter; allowed keys: "
                                     + ", ".join(FIELDS))
            if table == "origin":
                if text not in ORIGINS:
                    raise field_error(f"origin.{key}", text, " or ".join(ORIGINS),
                                      error=ParameterError)
                continue
            if not isinstance(text, str):
                raise field_error(f"{table}.{key}", text, "a string", error=ParameterError)
            if table == "units" and text.replace("^2", "²") != UNITS[key]:
                raise field_error(f"units.{key}", text, f"{_ascii_unit(key)} (the model's SI "
                                  "unit; convert the value instead)", error=ParameterError)
    return values, dict(data.get("sources", {}))


def sources(source: "str | Path | None" = None) -> dict[str, str]:
    """Where each value of a parameter set comes from: its ``[sources]`` table.

    Parameters
    ----------
    source : str or path, optional
        The name of a shipped set (default ``'reference'``) or the path of a ``.toml``/``.json``
        parameter file.

    Returns
    -------
    dict of str
        Field name -> source text, for the fields the table documents (a user's file without
        a ``[sources]`` table gives an empty dict).
    """
    text = "reference" if source is None else str(source)
    path = Path(text)
    if path.suffix.lower() in (".json", ".toml") or "/" in text or path.exists():
        return _split_meta(_read_mapping(path))[1]
    return _split_meta(_builtin_mapping(text))[1]


def params_from_dict(data: Mapping[str, Any], base: VehicleParams | None = None,
                     name: str = "custom") -> VehicleParams:
    """Build a validated set from a mapping holding any subset of the fields.

    Missing fields come from ``base`` (default: the reference set).  Unknown keys are rejected so
    that a typo is never silently ignored.  The description tables :data:`META` (``sources``,
    ``units``) may be present; they are checked and set no value.

    Parameters
    ----------
    data : mapping
        Field name -> value (SI units, see :data:`UNITS`; per-station fields as lists of 5).
    base : VehicleParams, optional
        Where the missing fields come from (default: the reference set).
    name : str
        Name of the new set.

    Returns
    -------
    VehicleParams
        The validated set.
    """
    data, _ = _split_meta(data)
    unknown = sorted(set(data) - set(FIELDS))
    if unknown:
        raise ParameterError(
            f"{unknown[0]}: unknown parameter; allowed keys: " + ", ".join(FIELDS))
    base = reference_params() if base is None else base
    merged = base.to_dict(include_optional=True)
    merged.update(data)
    return VehicleParams(**merged, name=name)


def load_params(source: "str | Path | Mapping[str, Any] | VehicleParams | None" = None
                ) -> VehicleParams:
    """Load a parameter set.

    Parameters
    ----------
    source
        ``None`` for the reference set; the name of a shipped set (``'reference'``,
        ``'identified'``, ...); the path of a ``.json`` or ``.toml`` file holding any subset of
        the fields (the rest come from the reference set); a mapping of the same; or a
        :class:`VehicleParams`, returned as is.

    Raises
    ------
    ParameterError
        One line naming the file, the field, the value and the allowed range.
    """
    if source is None:
        return reference_params()
    if isinstance(source, VehicleParams):
        return source
    if isinstance(source, Mapping):
        return params_from_dict(source)
    text = str(source)
    path = Path(text)
    if path.suffix.lower() not in (".json", ".toml") and "/" not in text and not path.exists():
        if text == "reference":
            return reference_params()
        return params_from_dict(_builtin_mapping(text), name=text)
    data = _read_mapping(path)
    try:
        return params_from_dict(data, name=path.stem)
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None


MEANINGS: dict[str, str] = {
    "M_o": "half sprung (hull) mass", "J_o": "half hull pitch inertia",
    "M_w": "unsprung mass per station", "K_w": "track/tyre stiffness per station",
    "D_w": "track/tyre damping per station", "k": "suspension stiffness per station",
    "D": "suspension damping per station", "L": "station position, forward positive",
    "bump_travel": "jounce travel to the bump stop (contact model)",
    "bump_stiffness": "bump-stop stiffness (contact model)",
    "rebound_travel": "rebound travel to the rebound stop (contact model)",
    "rebound_stiffness": "rebound-stop stiffness (contact model)",
    "damper_knee_velocity": "damper velocity at the blow-off knee (contact model)",
    "damper_blowoff_ratio": "damper slope beyond the knee, fraction of D (contact model)",
    "driver_x": "driver seat position, forward positive",
    "hull_length": "hull length (mode-shape drawings)",
    "wheel_radius": "road-wheel radius (wheel-envelope road)"}
"""What each field is (the article's nomenclature, section 11)."""


def _set_mapping(source: "str | Path | None") -> tuple[VehicleParams, str, dict, dict]:
    """A set, the name of the file it is read from, the values that file gives and its notes."""
    p = load_params(source)
    text = "reference" if source is None else str(source)
    path = Path(text)
    if path.suffix.lower() in (".json", ".toml") or "/" in text or path.exists():
        given, own = _split_meta(_read_mapping(path))
        return p, path.name, given, own
    given, own = _split_meta(_builtin_mapping(text))
    return p, f"{text}.toml", given, own


def set_file(source: "str | Path | None" = None) -> str:
    """The name of the file a set is read from.

    Parameters
    ----------
    source : str or path, optional
        A shipped set's name (default ``'reference'``) or a user's ``.toml``/``.json`` file.

    Returns
    -------
    str
        ``'reference.toml'`` for the default, ``'m113.toml'`` for a shipped name, the file's
        own name (no folder) for a user's file.
    """
    return _set_mapping(source)[1]


def describe(source: "str | Path | None" = None) -> dict[str, Any]:
    """Every key of a set with its value, unit, source note and origin, as strict-JSON data.

    The result is itself a valid parameter file (the values at top level; ``units``,
    ``sources`` and ``origin`` are description tables, :data:`META`), so
    ``trackmodel params --json`` output can be edited and loaded again.

    Parameters
    ----------
    source : str or path, optional
        A shipped set's name (default ``'reference'``) or a user's ``.toml``/``.json`` file.

    Returns
    -------
    dict
        Field -> value (SI; per-station values as lists of 5; ``None`` for no bump stop), and
        the tables ``units`` (field -> SI unit), ``sources`` (field -> the note of the file the
        value comes from: the set's own note for every key its file gives, equal to the
        reference set's value or not; the reference set's note for a key the file leaves out;
        ``'no source given in <file>'`` where the file gives a value without a note) and
        ``origin`` (field -> ``'file'`` if the set's file gives the value, ``'reference'`` if
        the value is the reference set's default).
    """
    p, fname, given, own = _set_mapping(source)
    ref_src = sources("reference")
    values = p.to_dict(include_optional=True)
    src, origin = {}, {}
    for field in values:
        if field in given:
            origin[field] = "file"
            src[field] = own.get(field, "").strip() or f"no source given in {fname}"
        else:
            origin[field] = "reference"
            src[field] = ref_src.get(field, "").strip() or "no source given in reference.toml"
    return {**values, "units": {k: UNITS[k] for k in values}, "sources": src, "origin": origin}


def _shown(value: Any) -> str:
    if value is None:
        return "none"
    if isinstance(value, list):
        return ", ".join(f"{v:g}" for v in value)
    return f"{value:g}"


def parameter_sources(source: "str | Path | None" = None):
    """Each value of a set with its unit, meaning, origin and where it comes from.

    The table form of :func:`describe`: every key (the bump stop and the driver seat
    included), the note of the file the value comes from (the set's own note also where its
    value equals the reference set's), and whether the value is in the set's file
    (``origin`` ``'file'``) or is the reference set's default (``'reference'``).

    Parameters
    ----------
    source : str or path, optional
        A shipped set's name (default ``'reference'``) or a user's ``.toml``/``.json`` file.

    Returns
    -------
    pandas.DataFrame
        Index ``field``; columns ``meaning``, ``value (stations 1-5)``, ``unit``, ``origin``,
        ``source``.
    """
    # local import, measured: pandas adds about 0.6 s to `import trackmodel` (python -X
    # importtime; the package itself about 0.6 s), which the solver and the CLI do not need
    import pandas as pd

    d = describe(source)
    rows = [{"field": field, "meaning": MEANINGS.get(field, ""),
             "value (stations 1-5)": _shown(d[field]), "unit": d["units"][field],
             "origin": d["origin"][field], "source": d["sources"][field]}
            for field in d["origin"]]
    return pd.DataFrame(rows).set_index("field")


_REFERENCE: VehicleParams | None = None


def reference_params() -> VehicleParams:
    """The sourced reference set (``data/params/reference.toml``); see the module docstring."""
    global _REFERENCE
    if _REFERENCE is None:
        _REFERENCE = VehicleParams(**_split_meta(_builtin_mapping("reference"))[0],
                                   name="reference")
    return _REFERENCE
