"""The ``trackmodel`` command line: a thin layer over :mod:`trackmodel.pipeline`.

::

    trackmodel params [--params FILE|NAME] [--json]
    trackmodel run {step,initial,hill,terrain} [--speed KMH] [--params FILE|NAME]
                   [--model tosan|amcp] [--terrain CSV] [--height H] [--x3 M | --beta-deg DEG]
                   [--out DIR] [--json]
    trackmodel critical-speed {hill,terrain} [--limit-g 3.2] [--params FILE|NAME] [--json]
    trackmodel uncertainty hill [--samples N] [--seed S] [--workers W] [--json]
                   [--params FILE|NAME] [--priors NAME|FILE.toml]
                   [--samples-out FILE.csv] [--contact linear|unilateral]
                   [--envelope R | --bridging SPAN | --limits] [--scheduler ADDR]
                   [--connect-timeout S]
    trackmodel sweep {hill,terrain} --speed-min KMH --speed-max KMH --n N --out CSV
                     [--params FILE|NAME] [--terrain CSV] [--workers N] [--scheduler ADDR]
                     [--connect-timeout S]

    run, critical-speed and sweep over hill/terrain (and uncertainty) also take
        [--contact linear|unilateral] [--envelope R | --bridging SPAN]
    (the contact model of trackmodel.contact; what the wheels roll on, trackmodel.inputs).

Bad input prints one line on stderr naming what is wrong and exits with status 2; nothing is
written.  So do faults of the machine: an output that cannot be written (checked before any
work; files are written to a temporary name and renamed), a scheduler that cannot be reached
(within --connect-timeout, default 5 s) and a cluster left without workers.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Sequence

import numpy as np

from . import __version__
from ._tools import atomic_write_text, check_int, check_number, check_writable, field_error
from .constants import MAX_SPEED_KMH, SAFE_ACCEL_G
from .inputs import InputError, hill, wheel_path
from .params import G, ParameterError, load_params
from .timeresp import SolverError

__all__ = ["main", "EXIT_USAGE"]

# Imports kept in the commands that use them, for a measured start-up cost that `trackmodel
# params`, `--help`, `--version` and every usage error would otherwise pay (python -X
# importtime and `python -c "import trackmodel.cli"`, 3 runs each, on the shared 2-core
# machine under load): the pipeline, metrics, contact, sweep and uncertainty modules pull in
# scipy.optimize and scipy.linalg, which took `import trackmodel.cli` from 1.8-2.8 s to
# 8.8-9.4 s when imported here; the article's AMCP model adds scipy.integrate (about 0.2 s
# unloaded) and pandas about 0.6 s.  dask is imported inside trackmodel.parallel.run_chunks,
# only when a cluster is used.

EXIT_USAGE = 2
PARAMS_HELP = ("parameter set: a shipped name (reference, identified, m113) or a .toml/.json file with "
               "any subset of the fields (trackmodel params --json shows them); default reference")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        sys.stderr.write(f"trackmodel: error: {message}\n")
        raise SystemExit(EXIT_USAGE)


def _speed(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise field_error("speed", text, f"a number in (0, {MAX_SPEED_KMH:g}] km/h",
                          error=argparse.ArgumentTypeError) from None


def _hill_options(parser: argparse.ArgumentParser) -> None:
    g = parser.add_argument_group("hill geometry (article section 6; defaults: the published lengths)")
    g.add_argument("--height", type=float, default=None, help="bump height h [m] (0.15)")
    g.add_argument("--x3", type=float, default=None,
                   help="length of the fall [m] (0.375, as published)")
    g.add_argument("--beta-deg", type=float, default=None,
                   help="fall angle [deg] instead of --x3; 45 is the text's symmetric version, "
                        "the geometry the 'identified' parameter set was fitted with")


def _hill_kw(a) -> dict:
    kw = {}
    if a.height is not None:
        kw["h"] = a.height
    if a.x3 is not None:
        kw["x3"] = a.x3
    if a.beta_deg is not None:
        kw["beta_deg"] = a.beta_deg
    return kw


def _contact_options(parser: argparse.ArgumentParser) -> None:
    g = parser.add_argument_group("contact model and wheel path (hill and terrain)")
    g.add_argument("--contact", choices=["linear", "unilateral"], default="linear",
                   help="linear: the article's model, wheels held on the ground (default); "
                        "unilateral: wheels may leave the ground, and the set's stops and "
                        "damper limits act (trackmodel.contact)")
    w = g.add_mutually_exclusive_group()
    w.add_argument("--envelope", type=float, default=None, metavar="R",
                   help="roll on the envelope of a wheel of radius R [m] (0.305: Project "
                        "Chrono's M113 road wheel)")
    w.add_argument("--bridging", type=float, default=None, metavar="SPAN",
                   help="roll on the moving average of the road over SPAN [m] (track bridging; "
                        "at most the first-to-last station length)")


def _connect_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--connect-timeout", type=float, default=None, metavar="S",
                        help="seconds to wait for the scheduler before reporting it unreachable "
                             "(default 5); a cluster left without workers fails after 20 s; "
                             "either way one line, exit 2, nothing written")


def _cluster(a) -> float:
    """The --connect-timeout [s] the command's cluster (if any) waits for its scheduler.
    Checks the value and reaches the scheduler first, before any work and before the slow
    imports (a scheduler that is down is reported within the timeout)."""
    from .parallel import DEFAULT_CONNECT_TIMEOUT_S, check_scheduler, scheduler_address

    timeout = DEFAULT_CONNECT_TIMEOUT_S
    if a.connect_timeout is not None:
        timeout = check_number(a.connect_timeout, "--connect-timeout", lo=0.0, hi=3600.0,
                               unit="s", error=InputError)
    address = scheduler_address(a.scheduler)
    if address is not None:
        check_scheduler(address, timeout)
    return timeout


def _build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="trackmodel", description="7-DOF tracked-vehicle ride model (trackride).")
    p.add_argument("--version", action="version", version=f"trackmodel {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    pp = sub.add_parser("params", help="print the parameter set")
    pp.add_argument("--params", default=None, help=PARAMS_HELP)
    pp.add_argument("--json", action="store_true", help="print the full set as JSON")

    pr = sub.add_parser("run", help="simulate one case")
    pr.add_argument("kind", choices=["step", "initial", "hill", "terrain"])
    pr.add_argument("--speed", type=_speed, default=None, help="vehicle speed [km/h]")
    pr.add_argument("--params", default=None, help=PARAMS_HELP)
    pr.add_argument("--model", choices=["tosan", "amcp"], default="tosan",
                    help="tosan: the linear model (default); amcp: the AMCP-style reference model")
    pr.add_argument("--terrain", default=None, help="terrain CSV with columns x_m,z_m")
    _hill_options(pr)
    _contact_options(pr)
    pr.add_argument("--out", default=None, help="write timeseries.csv and metrics.json here")
    pr.add_argument("--json", action="store_true", help="print the metrics as JSON")

    pc = sub.add_parser("critical-speed", help="lowest speed at which |hull accel| reaches a limit")
    pc.add_argument("kind", choices=["hill", "terrain"])
    pc.add_argument("--limit-g", type=float, default=SAFE_ACCEL_G,
                    help=f"limit [g] (default {SAFE_ACCEL_G:g}, the article's safety limit)")
    pc.add_argument("--params", default=None, help=PARAMS_HELP)
    pc.add_argument("--terrain", default=None, help="terrain CSV with columns x_m,z_m")
    _hill_options(pc)
    _contact_options(pc)
    pc.add_argument("--json", action="store_true", help="print the result as JSON")

    pu = sub.add_parser("uncertainty", help="Monte Carlo over the priors of the unpublished "
                                            "parameters: quantiles of every headline number")
    pu.add_argument("kind", choices=["hill"])
    pu.add_argument("--samples", type=int, default=200, help="number of samples (default 200)")
    pu.add_argument("--seed", type=int, default=0, help="seed of the Generator (default 0)")
    pu.add_argument("--params", default=None, help=PARAMS_HELP + " (the base of the priors: "
                    "its own values, and the fixed k and D)")
    pu.add_argument("--priors", default=None,
                    help="priors: a shipped name (reference: the article's vehicle; relative: "
                         "ranges around the set's own values) or a .toml priors file; default "
                         "reference for the reference set, relative for any other")
    pu.add_argument("--workers", type=int, default=1,
                    help="local worker processes (a dask LocalCluster when > 1; default 1)")
    pu.add_argument("--scheduler", default=None,
                    help="address of an existing dask scheduler, tcp://HOST:PORT (default "
                         "$DASK_SCHEDULER_ADDRESS; overrides --workers)")
    _connect_option(pu)
    pu.add_argument("--samples-out", default=None,
                    help="write every sample's parameters and results to this CSV (a "
                         "censored speed: an empty cell, <name>_censored above|below and "
                         "<name>_bound)")
    pu.add_argument("--json", action="store_true", help="print the quantiles as JSON")
    _contact_options(pu)
    pu.add_argument("--limits", action="store_true",
                    help="with --contact unilateral: also draw the assumed damper knees, "
                         "blow-off ratios, rebound stops and wheel radius (the priors "
                         "'limits', relative to the set; none is published), the wheels "
                         "rolling on each draw's envelope, as the book's uncertainty page does")

    ps = sub.add_parser("sweep", help="exact hull-acceleration extrema and contact margins over "
                                      "many speeds, one CSV row per speed")
    ps.add_argument("kind", choices=["hill", "terrain"])
    ps.add_argument("--speed-min", type=_speed, default=2.0, help="lowest speed [km/h] (2)")
    ps.add_argument("--speed-max", type=_speed, default=80.0, help="highest speed [km/h] (80)")
    ps.add_argument("--n", type=int, default=100, help="number of speeds, evenly spaced (100)")
    ps.add_argument("--out", required=True, help="CSV file to write (atomically)")
    ps.add_argument("--params", default=None, help=PARAMS_HELP)
    ps.add_argument("--terrain", default=None, help="terrain CSV with columns x_m,z_m")
    _hill_options(ps)
    ps.add_argument("--workers", type=int, default=1,
                    help="local worker processes (a dask LocalCluster when > 1; default 1: "
                         "this process)")
    ps.add_argument("--scheduler", default=None,
                    help="address of an existing dask scheduler, tcp://HOST:PORT (default "
                         "$DASK_SCHEDULER_ADDRESS; overrides --workers)")
    _connect_option(ps)
    ps.add_argument("--chunk", type=int, default=None,
                    help="speeds per chunk, the unit of work (default 256; results do not "
                         "depend on the engine)")
    ps.add_argument("--quiet", action="store_true", help="no progress bar")
    _contact_options(ps)
    return p


def _cmd_params(a) -> int:
    from .params import describe

    p = load_params(a.params)
    d = describe(a.params)           # every key: value, unit, source note, origin
    if a.json:                       # strict JSON, loadable again as a parameter file
        print(json.dumps(d, indent=2, allow_nan=False, ensure_ascii=False))
    else:
        print(f"parameter set: {p.name} (origin: 'file' = in the set's file, 'reference' = "
              "the reference set's value)")
        for k in d["origin"]:
            print(f"  {k:14s} = {d[k]} {d['units'][k]}  [{d['origin'][k]}]")
    return 0


def _cmd_run(a) -> int:
    from .pipeline import run_case, wheel_checks, write_outputs   # lazy: see the note at the imports
    from .reporting import wheels_text

    if a.kind in ("hill", "terrain") and a.speed is None:
        raise InputError(f"--speed: required for {a.kind}; allowed: 0 < speed <= "
                         f"{MAX_SPEED_KMH:g} km/h")
    if a.out:                                        # the destination first, before any work
        check_writable(a.out, "--out", folder=True, error=InputError)
        for name in ("timeseries.csv", "metrics.json"):
            check_writable(Path(a.out) / name, "--out", error=InputError)
    uses_contact = a.contact != "linear" or a.envelope is not None or a.bridging is not None
    if uses_contact and a.kind not in ("hill", "terrain"):
        raise InputError(f"--contact, --envelope, --bridging: apply to hill and terrain; got "
                         f"{a.kind}")
    if a.model == "amcp":
        if uses_contact:
            raise InputError("--contact, --envelope, --bridging: allowed with --model tosan only")
        from .article.amcp import run_case as run_amcp      # lazy: see the note at the imports
        res = run_amcp(a.kind, speed_kmh=a.speed, params=a.params, terrain=a.terrain,
                       hill_kw=_hill_kw(a))
    else:
        kw = {}
        if uses_contact:
            kw = {"contact": a.contact, "envelope": a.envelope, "bridging": a.bridging}
        res = run_case(a.kind, speed_kmh=a.speed, params=a.params, terrain=a.terrain,
                       hill_kw=_hill_kw(a), **kw)
    # hill and terrain: does a wheel lift off, is a bump stop hit (trackmodel.validity)
    wheels = wheel_checks(res) if getattr(res, "road", None) is not None else None
    if wheels is not None:
        res.metrics["wheels"] = wheels               # printed and written with the metrics
    if a.out:
        paths = write_outputs(res, a.out)
        if not a.json:
            print(f"wrote {paths['timeseries']} and {paths['metrics']}")
    if a.json:
        print(json.dumps(res.metrics, indent=2, sort_keys=True, allow_nan=False))
    elif not a.out:
        m = res.metrics
        print(f"{a.kind} at {m['speed_kmh']} km/h: hull acceleration min {m['hull_accel_min']:.4g}"
              f" m/s^2, max {m['hull_accel_max']:.4g} m/s^2, settling time "
              f"{m['settling_time']:.3g} s")
        if "airborne_s" in m:
            air = ", ".join(f"{v:.3f}" for v in m["airborne_s"])
            print(f"contact {m['contact']}: lift-off {'yes' if m['lift_off'] else 'no'}, "
                  f"airborne per station [{air}] s, bump-stop hits {m['bump_stop_hits']}, "
                  f"{m['n_switches']} switches")
    if wheels is not None and not a.json:
        print(wheels_text(wheels))
    return 0


def _cmd_critical(a) -> int:
    from .metrics import critical_speed
    from .pipeline import make_road
    from .reporting import critical_speed_text

    check_number(a.limit_g, "--limit-g", lo=0.0, error=InputError)
    road = make_road(a.kind, terrain=a.terrain, **(_hill_kw(a) if a.kind == "hill" else {}))
    p = load_params(a.params)
    uses_path = a.envelope is not None or a.bridging is not None
    road = wheel_path(road, a.envelope, a.bridging, max_span_m=p.L[0] - p.L[-1])
    cs = critical_speed(p, road, a.limit_g * G, model=a.contact)
    d = {"kind": a.kind, "limit_g": a.limit_g, **cs.to_dict()}
    if a.contact != "linear" or uses_path:
        d["contact"] = a.contact
        d["wheel_path"] = road.meta.get("wheel_path", {}).get("kind", "point")
    if a.json:
        print(json.dumps(d, indent=2, sort_keys=True, allow_nan=False))
    else:
        print(f"critical speed over the {a.kind} at {a.limit_g:g} g: "
              + critical_speed_text(cs.outcome_kmh, d["bracket_kmh"]))
    return 0


def _cmd_uncertainty(a) -> int:
    if a.samples_out is not None and Path(a.samples_out).suffix.lower() == ".csv":
        check_writable(a.samples_out, "--samples-out", error=InputError)
    timeout = _cluster(a)                           # the scheduler first, before the imports
    from . import priors as tp, propagation as pg, uncertainty as uq  # lazy: see the note at the imports

    check_int(a.samples, "--samples", lo=1, hi=1_000_000, error=InputError)
    check_int(a.seed, "--seed", lo=0, error=InputError)
    check_int(a.workers, "--workers", lo=1, hi=64, error=InputError)
    out = None
    if a.samples_out is not None:
        out = Path(a.samples_out)
        if out.suffix.lower() != ".csv":
            raise field_error("--samples-out", a.samples_out, "a path ending in .csv",
                              error=InputError)
        if not out.parent.is_dir() and not out.parent.is_file():
            raise InputError(f"--samples-out: folder {str(out.parent)!r} does not exist")
        check_writable(out, "--samples-out", error=InputError)
    if a.limits and a.contact != "unilateral":
        raise InputError("--limits: the damper limits and stops act in the contact model "
                         "only; allowed with --contact unilateral")
    if a.limits and (a.envelope is not None or a.bridging is not None):
        raise InputError("--limits: draws the wheel radius of the envelope itself; allowed "
                         "without --envelope and --bridging")
    base = load_params(a.params)
    try:
        priors = tp.load_priors(a.priors or tp.default_priors(base), base=base)
        if a.limits:
            priors = priors.joined(pg.limit_priors(base, hill()))
    except tp.PriorError as exc:
        raise InputError(str(exc)) from None
    # chunks of a fixed size: the engine (in-process, LocalCluster, a scheduler) changes the
    # time, never a bit of the result
    map_fn = uq.chunk_map(a.workers, a.scheduler, connect_timeout_s=timeout)

    # the contact model (--contact unilateral) computes the peaks and the critical speeds only
    # (trackmodel.propagation.ContactModel says why); one sample per chunk, as it is slow
    road = wheel_path(hill(), a.envelope, a.bridging,
                      max_span_m=priors.base.L[0] - priors.base.L[-1])
    settings = pg.UQSettings(road=road, model=a.contact, envelope=a.limits)
    chunk = 1 if a.contact == "unilateral" else 100
    mc = uq.monte_carlo(a.samples, a.seed, priors, settings, map_fn=map_fn, chunk_size=chunk)
    cq = {k: uq.censored_quantiles(k, v, settings) for k, v in mc.results.items()}
    if out is not None:
        frame = mc.frame()
        for k, v in mc.results.items():       # a censored draw: an empty cell, flag, bound
            if uq.search_range(k, settings) is not None:
                cs = uq.censor(k, v, settings)
                frame[k] = [c.value for c in cs]
                frame[f"{k}_censored"] = [c.flag if c.censored else "" for c in cs]
                frame[f"{k}_bound"] = [c.bound for c in cs]
        atomic_write_text(out, frame.to_csv(index=False, float_format="%.17g",
                                            lineterminator="\n"))
    from .reporting import censored_text              # lazy: see the note at the imports

    d = {"kind": a.kind, "samples": a.samples, "seed": a.seed, "priors": priors.name,
         "params": priors.base.name, "model": mc.settings.model, "contact": a.contact,
         "wheel_path": ("each draw's envelope" if a.limits else
                        road.meta.get("wheel_path", {}).get("kind", "point")),
         "elapsed_s": round(mc.elapsed_s, 3),
         "units": "hull_accel_*: m/s^2; *_kmh: km/h; a censored quantile has value null, its "
                  "bound and censored 'above' (not reached up to bound) or 'below' (at or below "
                  "bound, the lowest speed searched)",
         "quantiles": {k: {**{f"q{100 * x:g}": c.to_json() for x, c in r["quantiles"].items()},
                           "n": r["n"], "n_above": r["n_above"], "n_below": r["n_below"]}
                       for k, r in cq.items()}}
    if a.json:
        print(json.dumps(d, indent=2, sort_keys=True, allow_nan=False))
    else:
        print(f"{a.samples} samples (seed {a.seed}, priors '{priors.name}', set "
              f"'{priors.base.name}') in {mc.elapsed_s:.1f} s; quantiles 5 / 50 / 95 %:")
        for k, r in cq.items():
            unit = "km/h" if k.endswith("_kmh") else "m/s^2"
            cells = [censored_text(c, unit, 4 if unit == "m/s^2" else 2)
                     for c in r["quantiles"].values()]
            notes = ([f"{r['n_above']} of {r['n']} not reached"] if r["n_above"] else []) + (
                [f"{r['n_below']} of {r['n']} at the lowest speed"] if r["n_below"] else [])
            print(f"  {k:26s} " + " / ".join(cells)
                  + (f"  ({'; '.join(notes)})" if notes else ""))
    if out is not None and not a.json:
        print(f"wrote {out}")
    return 0


def _dispatch(args) -> int:
    if args.command == "params":
        return _cmd_params(args)
    if args.command == "run":
        if args.speed is not None:
            from .pipeline import check_speed_kmh    # lazy: see the note at the imports
            check_speed_kmh(args.speed)
        return _cmd_run(args)
    if args.command == "uncertainty":
        return _cmd_uncertainty(args)
    if args.command == "sweep":
        return _cmd_sweep(args)
    return _cmd_critical(args)


def _cmd_sweep(a) -> int:
    check_writable(a.out, "--out", error=InputError)  # the destination first, before any work
    timeout = _cluster(a)                           # the scheduler, before the imports
    from .parallel import scheduler_address
    from .pipeline import check_speed_kmh, format_frame, make_road
    from .sweep import DEFAULT_CHUNK, sweep
    from .validity import SWEEP_REDUCTION, sweep_table

    speeds = {}
    for opt, v in (("--speed-min", a.speed_min), ("--speed-max", a.speed_max)):
        try:
            speeds[opt] = check_speed_kmh(v)
        except InputError as exc:
            raise InputError(f"{opt}: {exc}") from None
    lo, hi = speeds["--speed-min"], speeds["--speed-max"]
    check_int(a.n, "--n", lo=1, hi=10_000_000, error=InputError)
    if a.n == 1 and lo != hi:
        raise InputError("--n: got 1 with --speed-min != --speed-max; allowed: --n >= 2, or "
                         "equal speeds")
    if lo > hi:
        raise InputError(f"--speed-min: got {lo:g} km/h > --speed-max {hi:g} km/h; allowed: "
                         "speed-min <= speed-max")
    check_int(a.workers, "--workers", lo=1, error=InputError)
    chunk = check_int(DEFAULT_CHUNK if a.chunk is None else a.chunk, "--chunk", lo=1,
                      error=InputError)
    p = load_params(a.params)
    road = make_road(a.kind, terrain=a.terrain, **(_hill_kw(a) if a.kind == "hill" else {}))
    road = wheel_path(road, a.envelope, a.bridging, max_span_m=p.L[0] - p.L[-1])
    kmh = np.linspace(lo, hi, a.n)
    if a.contact == "unilateral":
        import pandas as pd                          # lazy: see the note at the imports
        r = sweep(p, road, kmh / 3.6, model="unilateral", settle=1.5)
        acc = r["extrema"]["y_o_ddot"]
        df = pd.DataFrame({"speed_kmh": kmh, "hull_accel_min": acc["min"],
                           "hull_accel_max": acc["max"], "n_switches": r["n_switches"],
                           "lift_off": r["lift_off"].astype(int),
                           "airborne_s_total": r["airborne_s"].sum(axis=1),
                           "t_end_s": r["t_end"]})
    else:
        r = sweep(p, road, kmh / 3.6, reduce=SWEEP_REDUCTION, chunk=chunk, workers=a.workers,
                  scheduler=scheduler_address(a.scheduler), progress=not a.quiet,
                  connect_timeout_s=timeout)
        df = sweep_table(r, p)
    df["speed_kmh"] = kmh            # the speeds as asked (not round-tripped through m/s)
    atomic_write_text(Path(a.out), format_frame(df, "%.17g"))
    if not a.quiet:
        sys.stderr.write(f"trackmodel sweep: wrote {a.n} speeds to {a.out}\n")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``trackmodel`` console script.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default ``sys.argv[1:]``); speeds in km/h, limits in g, lengths in m.

    Returns
    -------
    int
        Exit status: 0, or :data:`EXIT_USAGE` (2) after one line on stderr for bad input.
    """
    args = _build_parser().parse_args(argv)
    try:
        status = _dispatch(args)
        sys.stdout.flush()
        return status
    except (ParameterError, InputError, SolverError) as exc:
        sys.stderr.write(f"trackmodel: error: {str(exc).splitlines()[0]}\n")
        return EXIT_USAGE
    except BrokenPipeError:
        # the reader closed the pipe (``trackmodel ... --json | head -1``): stop quietly; point
        # stdout at /dev/null so the interpreter's final flush cannot raise again
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except OSError as exc:
        # a fault of the machine (disk full, a folder removed meanwhile): one line;
        # atomic_write_text has left no half-written file
        where = f"{exc.filename}: " if exc.filename else ""
        sys.stderr.write(f"trackmodel: error: {where}"
                         f"{exc.strerror or str(exc).splitlines()[0]}\n")
        return EXIT_USAGE
    except Exception as exc:
        from .parallel import ClusterError         # a fault of the cluster: one line, no file
        if not isinstance(exc, ClusterError):
            raise
        sys.stderr.write(f"trackmodel: error: {str(exc).splitlines()[0]}; nothing written\n")
        return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
