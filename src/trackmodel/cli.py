"""The ``trackmodel`` command line: a thin layer over :mod:`trackmodel.pipeline`.

::

    trackmodel params [--params FILE|NAME] [--json]
    trackmodel run {step,initial,hill,terrain} [--speed KMH] [--params FILE|NAME]
                   [--model tosan|amcp] [--terrain CSV] [--height H] [--x3 M | --beta-deg DEG]
                   [--out DIR] [--json]
    trackmodel critical-speed {hill,terrain} [--limit-g 3.2] [--params FILE|NAME] [--json]

    run and critical-speed over hill/terrain also take
        [--contact linear|unilateral] [--envelope R | --bridging SPAN]
    (the contact model of trackmodel.contact; what the wheels roll on, trackmodel.inputs).

Bad input prints one line on stderr naming what is wrong and exits with status 2; nothing is
written.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Sequence

from .inputs import InputError
from .params import G, ParameterError, load_params
from .solver import SolverError

EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        sys.stderr.write(f"trackmodel: error: {message}\n")
        raise SystemExit(EXIT_USAGE)


def _speed(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"speed: got {text!r}; allowed: a number in (0, 150] km/h")
    return v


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
                        "unilateral: wheels may leave the ground, bump stops (trackmodel.contact)")
    w = g.add_mutually_exclusive_group()
    w.add_argument("--envelope", type=float, default=None, metavar="R",
                   help="roll on the envelope of a wheel of radius R [m] (0.305: Project "
                        "Chrono's M113 road wheel)")
    w.add_argument("--bridging", type=float, default=None, metavar="SPAN",
                   help="roll on the moving average of the road over SPAN [m] (track bridging; "
                        "at most the first-to-last station length)")


def _build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="trackmodel", description="7-DOF tracked-vehicle ride model (trackride).")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    pp = sub.add_parser("params", help="print the parameter set")
    pp.add_argument("--params", default=None, help="parameter file (.json/.toml) or shipped set name")
    pp.add_argument("--json", action="store_true", help="print the full set as JSON")

    pr = sub.add_parser("run", help="simulate one case")
    pr.add_argument("kind", choices=["step", "initial", "hill", "terrain"])
    pr.add_argument("--speed", type=_speed, default=None, help="vehicle speed [km/h]")
    pr.add_argument("--params", default=None)
    pr.add_argument("--model", choices=["tosan", "amcp"], default="tosan",
                    help="tosan: the linear model (default); amcp: the AMCP-style reference model")
    pr.add_argument("--terrain", default=None, help="terrain CSV with columns x_m,z_m")
    _hill_options(pr)
    _contact_options(pr)
    pr.add_argument("--out", default=None, help="write timeseries.csv and metrics.json here")
    pr.add_argument("--json", action="store_true", help="print the metrics as JSON")

    pc = sub.add_parser("critical-speed", help="lowest speed at which |hull accel| reaches a limit")
    pc.add_argument("kind", choices=["hill", "terrain"])
    pc.add_argument("--limit-g", type=float, default=3.2, help="limit [g] (default 3.2)")
    pc.add_argument("--params", default=None)
    pc.add_argument("--terrain", default=None)
    _hill_options(pc)
    _contact_options(pc)
    pc.add_argument("--json", action="store_true")
    return p


def _cmd_params(a) -> int:
    p = load_params(a.params)
    if a.json:
        print(p.to_json())
    else:
        print(f"parameter set: {p.name}")
        for k, v in p.to_dict(include_optional=True).items():
            print(f"  {k:4s} = {v}")
    return 0


def _cmd_run(a) -> int:
    from .pipeline import run_case, write_outputs

    if a.kind in ("hill", "terrain") and a.speed is None:
        raise InputError(f"--speed: required for {a.kind}; allowed: 0 < speed <= 150 km/h")
    uses_contact = a.contact != "linear" or a.envelope is not None or a.bridging is not None
    if uses_contact and a.kind not in ("hill", "terrain"):
        raise InputError(f"--contact, --envelope, --bridging: apply to hill and terrain; got "
                         f"{a.kind}")
    if a.model == "amcp":
        if uses_contact:
            raise InputError("--contact, --envelope, --bridging: allowed with --model tosan only")
        from .amcp import run_case as run_amcp
        res = run_amcp(a.kind, speed_kmh=a.speed, params=a.params, terrain=a.terrain,
                       hill_kw=_hill_kw(a))
    else:
        kw = {}
        if uses_contact:
            kw = {"contact": a.contact, "envelope": a.envelope, "bridging": a.bridging}
        res = run_case(a.kind, speed_kmh=a.speed, params=a.params, terrain=a.terrain,
                       hill_kw=_hill_kw(a), **kw)
    if a.out:
        paths = write_outputs(res, a.out)
        if not a.json:
            print(f"wrote {paths['timeseries']} and {paths['metrics']}")
    if a.json:
        print(json.dumps(res.metrics, indent=2, sort_keys=True))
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
    return 0


def _cmd_critical(a) -> int:
    from .metrics import critical_speed
    from .pipeline import make_road

    if not (math.isfinite(a.limit_g) and a.limit_g > 0):
        raise InputError(f"--limit-g: got {a.limit_g!r}; allowed: finite and > 0")
    from .inputs import wheel_path

    road = make_road(a.kind, terrain=a.terrain, **(_hill_kw(a) if a.kind == "hill" else {}))
    p = load_params(a.params)
    uses_path = a.envelope is not None or a.bridging is not None
    road = wheel_path(road, a.envelope, a.bridging, max_span_m=p.L[0] - p.L[-1])
    if a.contact == "unilateral":
        from .contact import critical_speed as critical_contact
        cs = critical_contact(p, road, a.limit_g * G)
    else:
        cs = critical_speed(p, road, a.limit_g * G)
    d = {"kind": a.kind, "limit_g": a.limit_g, **cs.to_dict()}
    if a.contact != "linear" or uses_path:
        d["contact"] = a.contact
        d["wheel_path"] = road.meta.get("wheel_path", {}).get("kind", "point")
    if a.json:
        print(json.dumps(d, indent=2, sort_keys=True))
    elif cs.found:
        print(f"critical speed over the {a.kind} at {a.limit_g:g} g: {cs.speed_kmh:.3f} km/h "
              f"(bracket {d['bracket_kmh'][0]:.2f}-{d['bracket_kmh'][1]:.2f} km/h)")
    else:
        print(f"the {a.kind} never reaches {a.limit_g:g} g up to {d['bracket_kmh'][0]:.1f} km/h")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``trackmodel`` console script; returns the exit status."""
    args = _build_parser().parse_args(argv)
    try:
        if args.command == "params":
            return _cmd_params(args)
        if args.command == "run":
            if args.speed is not None:
                from .pipeline import check_speed_kmh
                check_speed_kmh(args.speed)
            return _cmd_run(args)
        return _cmd_critical(args)
    except (ParameterError, InputError, SolverError) as exc:
        sys.stderr.write(f"trackmodel: error: {str(exc).splitlines()[0]}\n")
        return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
