"""Docstring check of the public API (issue 13, item 6).

Every function listed in a module's ``__all__`` must have a numpydoc ``Parameters`` section that
names every parameter of its signature (``self``/``cls`` aside; ``*args`` and ``**kwargs`` with
their stars, the keyword catch-all also as ``**kwargs`` or ``**kw``), each with a non-empty
description, and no parameter the signature lacks.  The docstrings are parsed by numpydoc's own
parser (:class:`numpydoc.docscrape.NumpyDocString`), the reference implementation of the format.

Units are not checked here (free text cannot be checked for them reliably); the review is.
Classes in ``__all__`` are not checked (their fields are documented as attributes).

To cover more modules, extend :data:`MODULES`.
"""
from __future__ import annotations

import importlib
import inspect
import warnings

import pytest
from numpydoc.docscrape import NumpyDocString

MODULES = [
    "trackmodel.comfort",
    "trackmodel.roughness",
    "trackmodel.article.settling_study",
    "trackmodel.article.amcp",
    "trackmodel.article.tables",
    "trackmodel.article.printed",
    "trackmodel.article.errata",
    "trackmodel.article.identify",
    "trackmodel.article.identify_checks",
    "trackmodel.article.identify_report",
    "trackmodel.frequency",
    "trackmodel.model",
    "trackmodel.metrics",
    "trackmodel.reporting.numbers",
    "trackmodel.reporting.compare",
    "trackmodel.reporting.intervals",
    "trackmodel.reporting.censoring",
    "trackmodel.reporting.ride",
    "trackmodel.reporting.contact_validity",
    "trackmodel.reporting.amcp",
    "trackmodel.reporting.design_maps",
    "trackmodel.reporting.results",
    "trackmodel.reporting.uncertainty",
    "trackmodel.reporting.vehicle",
    "trackmodel.reporting.response",
    "trackmodel.reporting.terrain",
    "trackmodel.reporting.lift_off",
    "trackmodel.reporting.paired",
    "trackmodel.reporting.unknowns",
    "trackmodel.censored",
    "trackmodel.search",
    "trackmodel.uncertainty",
    "trackmodel.article.identify_intervals",
    "trackmodel.article.numerics",
    "trackmodel.params",
    "trackmodel.inputs",
    "trackmodel.roadgrid",
    "trackmodel.pipeline",
    "trackmodel.validity",
    "trackmodel.sweep",
    "trackmodel.parallel",
    "trackmodel.cli",
    "trackmodel._tools",
    "trackmodel.contact",
    "trackmodel.modal",
    "trackmodel.design.grid",
    "trackmodel.design.maps",
    "trackmodel.design.figures",
    "trackmodel.solver",
    "trackmodel.timeresp",
]
"""Modules whose public functions (``__all__``) must pass :func:`docstring_problems`."""

_KW_ALIASES = ("**kwargs", "**kw")


def _signature_names(func) -> list[tuple[str, tuple[str, ...]]]:
    """Each parameter of ``func`` with the names its documentation may use."""
    out = []
    for p in inspect.signature(func).parameters.values():
        if p.name in ("self", "cls"):
            continue
        if p.kind is inspect.Parameter.VAR_POSITIONAL:
            out.append((f"*{p.name}", (f"*{p.name}",)))
        elif p.kind is inspect.Parameter.VAR_KEYWORD:
            out.append((f"**{p.name}", (f"**{p.name}",) + _KW_ALIASES))
        else:
            out.append((p.name, (p.name,)))
    return out


def docstring_problems(func) -> list[str]:
    """What is wrong with the numpydoc Parameters section of ``func`` (empty list: nothing).

    Parameters
    ----------
    func : callable
        The function to check (its signature is read with :func:`inspect.signature`).

    Returns
    -------
    list of str
        One line per problem, naming the parameter.
    """
    params = _signature_names(func)
    doc = inspect.getdoc(func)
    if not doc:
        return ["no docstring"] if params else []
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            parsed = NumpyDocString(doc)
    except Exception as exc:   # numpydoc raises ValueError on malformed sections
        return [f"docstring does not parse as numpydoc: {exc}"]
    problems = [f"numpydoc: {w.message}" for w in caught]
    if not params:
        return problems
    documented: dict[str, str] = {}
    for entry in parsed["Parameters"]:
        desc = "\n".join(entry.desc).strip()
        for name in entry.name.split(","):
            documented[name.strip()] = desc
    if not documented:
        return problems + ["no Parameters section (or it is empty)"]
    allowed = set()
    for shown, names in params:
        allowed.update(names)
        hit = [n for n in names if n in documented]
        if not hit:
            problems.append(f"parameter {shown!r} not documented")
        elif not documented[hit[0]]:
            problems.append(f"parameter {shown!r} has an empty description")
    for name in documented:
        if name not in allowed:
            problems.append(f"documents {name!r}, which is not in the signature")
    return problems


def _public_functions():
    cases = []
    for modname in MODULES:
        mod = importlib.import_module(modname)
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if inspect.isfunction(obj):
                cases.append(pytest.param(obj, id=f"{modname}.{name}"))
    return cases


@pytest.mark.parametrize("modname", MODULES)
def test_module_lists_public_functions(modname):
    """Every checked module declares ``__all__`` with at least one function (else the check
    below would pass vacuously)."""
    mod = importlib.import_module(modname)
    assert hasattr(mod, "__all__"), f"{modname}: no __all__"
    assert any(inspect.isfunction(getattr(mod, n)) for n in mod.__all__), \
        f"{modname}: __all__ lists no function"


@pytest.mark.parametrize("func", _public_functions())
def test_public_function_documents_every_parameter(func):
    problems = docstring_problems(func)
    assert not problems, f"{func.__module__}.{func.__qualname__}: " + "; ".join(problems)


# -- the check itself must be able to fail ----------------------------------------------------
def _good(speed_mps, road=None, *args, **kw):
    """A well documented dummy.

    Parameters
    ----------
    speed_mps : float
        Vehicle speed [m/s].
    road : RoadProfile, optional
        Road height over distance [m].
    *args
        Extra positional arguments (any).
    **kwargs
        Extra keyword arguments (any).

    Returns
    -------
    float
        Nothing meaningful [-].
    """
    return 0.0


def _undocumented(speed_mps):
    return speed_mps


def _no_parameters_section(speed_mps):
    """Speed [m/s], returned as is."""
    return speed_mps


def _bad(speed_mps, t_end, dt, *args, **kw):
    """A badly documented dummy.

    Parameters
    ----------
    speed_mps : float
    dt : float
        Output step [s].
    args
        Positional arguments documented without their star.
    t_stop : float
        A parameter the signature does not have [s].
    """
    return None


def test_check_passes_a_well_documented_function():
    assert docstring_problems(_good) == []


def test_check_reports_missing_docstring_and_section():
    assert docstring_problems(_undocumented) == ["no docstring"]
    assert docstring_problems(_no_parameters_section) == [
        "no Parameters section (or it is empty)"]


def test_check_reports_each_fault_of_a_badly_documented_function():
    problems = docstring_problems(_bad)
    assert "parameter 'speed_mps' has an empty description" in problems
    assert "parameter 't_end' not documented" in problems
    assert "parameter '*args' not documented" in problems
    assert "parameter '**kw' not documented" in problems
    assert "documents 't_stop', which is not in the signature" in problems
    assert "documents 'args', which is not in the signature" in problems
    assert not any("'dt'" in p for p in problems)
    assert len(problems) == 6, problems
