"""Figures, tables and glued words of the results page, ``notebooks/results.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations


import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["say_each", "build_runs", "lifted_speeds", "results_table1_words", "table2_words",
           "terrain_accel_frame", "terrain_accel_figure", "article_table3", "table3_ours",
           "model_gaps", "gap_values", "critical_speeds", "critical_speed_table",
           "peak_vs_speed_figure", "critical_words", "both_models_table", "contact_critical",
           "contact_critical_table", "contact_words", "survival_checks", "survival_words",
           "identified_table", "scorecard_evidence", "beside_reference", "uq_moves_cell"]


def say_each(**texts):
    """Glue each sentence part as Markdown for the page's ``{glue:md}`key` `` roles.

    Parameters
    ----------
    **texts : str
        ``key=text`` pairs, each glued under its key (:func:`booktools.say`).
    """
    for key, text in texts.items():
        bt.say(key, text)


def build_runs(generated, build: dict):
    """The saved hill, terrain and uncertainty runs, each checked to belong to the build's set.

    Parameters
    ----------
    generated : str or Path
        The folder holding the runs (``<generated>/<notebook>/<tag>/metrics.json``).
    build : dict
        :func:`booktools.build_params` of this build; each run's ``build_params`` digest must
        equal its ``digest``.

    Returns
    -------
    tuple
        ``(hill_runs, terrain_runs, uq)``: two lists of run metrics sorted by speed, and the
        uncertainty page's metrics.
    """
    hill_runs, terrain_runs = (bt.load_runs(generated, kind) for kind in ("hill", "terrain"))
    uq = bt.load_runs(generated, "uncertainty")[0]          # Monte Carlo over the priors
    for r in hill_runs + terrain_runs + [uq]:
        assert r["build_params"]["digest"] == build["digest"], (r["_tag"], r["build_params"])
    return hill_runs, terrain_runs, uq


def lifted_speeds(hill_runs) -> list:
    """Speeds of the hill runs whose contact check finds a wheel lifting off.

    Parameters
    ----------
    hill_runs : list of dict
        The hill runs' metrics.

    Returns
    -------
    list of float
        Their speeds [km/h].
    """
    return [r["speed_kmh"] for r in hill_runs if r["contact"]["lift_off"]]


def results_table1_words(t1, uq: dict, hill_runs, this: str) -> dict:
    """The glued parts of the paragraph under Table 1.

    Parameters
    ----------
    t1 : pandas.DataFrame
        :func:`trackmodel.reporting.compare_printed` of the hill runs against Table 1.
    uq : dict
        The uncertainty page's metrics (``quantiles``, ``n_samples``).
    hill_runs : list of dict
        The hill runs' metrics.
    this : str
        The build's set in prose (:func:`trackmodel.reporting.build_set_words`).

    Returns
    -------
    dict
        Text by glue key (``t1_lift``, ``t1_max``, ``t1_umax``, ...).
    """
    from trackmodel import reporting as rp

    lifted, qq = lifted_speeds(hill_runs), uq["quantiles"]
    return dict(t1_lift=rp.runs_lift_text(lifted, [r["speed_kmh"] for r in hill_runs]),
                t1_lift_so=rp.lift_validity_clause(bool(lifted)), t1_this=this,
                t1_max=rp.size_word(rp.diffs_of(t1, "max")),
                t1_min=rp.size_word(rp.diffs_of(t1, "min")),
                t1_set=rp.size_word(rp.diffs_of(t1, "settling"), words=("shorter", "longer")),
                uq_n=str(uq["n_samples"]), t1_umax=rp.interval_pct_range(t1, qq, "max"),
                t1_umin=rp.interval_pct_range(t1, qq, "min"))


def table2_words(t2, printed: dict, terrain_runs) -> dict:
    """The glued parts of the sentence under Table 2: the size of the gaps and the printed
    columns without a run.

    Parameters
    ----------
    t2 : pandas.DataFrame
        :func:`trackmodel.reporting.compare_printed` of the terrain runs against Table 2.
    printed : dict
        The article's Table 2 by speed [km/h].
    terrain_runs : list of dict
        The terrain runs' metrics.

    Returns
    -------
    dict
        Text by glue key (``t2_size``, ``t2_gaps``).
    """
    import pandas as pd
    from trackmodel import reporting as rp

    ran = [r["speed_kmh"] for r in terrain_runs]
    acc = pd.concat([rp.diffs_of(t2, "min"), rp.diffs_of(t2, "max")])
    return dict(t2_size=rp.size_word(acc), t2_gaps=rp.unmatched_columns_text(
        [v for v in printed if v not in set(ran)], [v for v in ran if v not in printed]))


def terrain_accel_frame(terrain_runs):
    """The hull acceleration of every terrain run against time, read from its saved figure data.

    Parameters
    ----------
    terrain_runs : list of dict
        The terrain runs' metrics (``_dir``: the run folder holding ``fig_outputs.csv``).

    Returns
    -------
    pandas.DataFrame
        Column ``t`` [s] and one column ``y_o_ddot_<v>kmh`` [m/s^2] per speed.
    """
    import pandas as pd

    curves = {r["speed_kmh"]: pd.read_csv(r["_dir"] / "fig_outputs.csv").set_index("t")["y_o_ddot"]
              for r in terrain_runs}
    return pd.DataFrame({f"y_o_ddot_{v:g}kmh": c for v, c in curves.items()}).reset_index()


def terrain_accel_figure(key: str, acc):
    """One panel per terrain speed, the fastest at the top (the article's Fig. 15 order).

    Parameters
    ----------
    key : str
        The glue key of the figure.
    acc : pandas.DataFrame
        :func:`terrain_accel_frame`.
    """
    cols = sorted(acc.columns[1:], key=lambda c: float(c[len("y_o_ddot_"):-len("kmh")]))
    fig, axs = plt.subplots(len(cols), 1, sharex=True, figsize=(7, 1.5 + 1.3 * len(cols)))
    axs = np.atleast_1d(axs)
    for ax, col in zip(axs[::-1], cols):
        ax.plot(acc["t"], acc[col], lw=1)
        ax.set_ylabel(f"{col[len('y_o_ddot_'):-len('kmh')]} km/h\n[m/s²]")
    axs[-1].set_xlabel("time [s]")
    axs[0].set_title("hull vertical acceleration on the irregular terrain")
    bt.show(key, fig)


def article_table3() -> dict:
    """The article's Table 3 by model and speed.

    Returns
    -------
    dict
        ``{model: {speed [mph]: (min, max) [m/s^2]}}`` for ``'TOSAN'`` and ``'AMCP'``.
    """
    from trackmodel.article import TABLE3 as T3

    return {"TOSAN": {v: (lo, hi) for v, lo, hi in zip(T3.speeds_mph, T3.tosan_min, T3.tosan_max)},
            "AMCP": {v: (lo, hi) for v, lo, hi in zip(T3.speeds_mph, T3.amcp_min, T3.amcp_max)}}


def table3_ours(params):
    """Table 3 rebuilt with our linear model and our AMCP-style model over the hill at 5 and
    15 mph.

    Parameters
    ----------
    params : VehicleParams or str
        The build's set.

    Returns
    -------
    pandas.DataFrame
        Indexed by model, speed and quantity: ``article`` and ``ours`` [m/s^2] and their
        ``difference [%]``.
    """
    import pandas as pd
    from trackmodel import reporting as rp
    from trackmodel.article import TABLE3 as T3, amcp
    from trackmodel.pipeline import run_case

    printed, rows = article_table3(), []
    for mph, kmh in zip(T3.speeds_mph, T3.speeds_kmh):
        models = {"TOSAN": run_case("hill", kmh, params).metrics,
                  "AMCP": amcp.run_case("hill", speed_kmh=kmh, params=params).metrics}
        for model, m in models.items():
            for q, key, a in zip(("min", "max"), ("hull_accel_min", "hull_accel_max"),
                                 printed[model][mph]):
                rows.append({"model": model, "speed": f"{mph:g} mph",
                             "quantity": f"{q} accel. [m/s²]", "article": a, "ours": m[key],
                             "difference [%]": rp.pct_diff(m[key], a)})
    return pd.DataFrame(rows).set_index(["model", "speed", "quantity"])


def model_gaps(t3) -> dict:
    """|AMCP - TOSAN| / |TOSAN| from the article's printed extrema and from our two models.

    Parameters
    ----------
    t3 : pandas.DataFrame
        :func:`table3_ours`.

    Returns
    -------
    dict
        :func:`trackmodel.reporting.model_gap` [%] as text (3 significant digits) by source.
    """
    from trackmodel import reporting as rp
    from trackmodel.article import TABLE3 as T3

    def ours(model, mph):
        return tuple(t3.loc[(model, f"{mph:g} mph", f"{q} accel. [m/s²]"), "ours"]
                     for q in ("min", "max"))

    mine = {model: {mph: ours(model, mph) for mph in T3.speeds_mph} for model in ("TOSAN", "AMCP")}
    return {src: rp.model_gap(d, T3.speeds_mph).map("{:.3g}".format)
            for src, d in (("article (its printed numbers)", article_table3()),
                           ("this book (our two models)", mine))}


def gap_values(gap_text: dict):
    """The gaps of :func:`model_gaps` as numbers.

    Parameters
    ----------
    gap_text : dict
        :func:`model_gaps`.

    Returns
    -------
    tuple of numpy.ndarray
        ``(article's, ours)`` [%].
    """
    return tuple(gap_text[k].astype(float).values
                 for k in ("article (its printed numbers)", "this book (our two models)"))


def critical_speeds(p):
    """The linear model's critical speeds of a set on the hill and the terrain at each limit,
    over the search of :data:`trackmodel.design.RESULTS_SEARCH` (the design map's too).

    Parameters
    ----------
    p : VehicleParams
        The build's set.

    Returns
    -------
    tuple
        ``(crit, found, sweep)``: strict-JSON records by ``'<road>_<limit>g'``; the
        :class:`trackmodel.censored.Censored` speeds [km/h] by ``(road, limit [g])``; the
        sweep's peak [g] against speed [km/h] (columns ``speed_kmh``, ``hill_peak_g``,
        ``terrain_peak_g``).
    """
    import pandas as pd
    from trackmodel.design import RESULTS_SEARCH
    from trackmodel.metrics import critical_speed
    from trackmodel.pipeline import make_road

    crit, found, sweeps = {}, {}, {}
    for kind in ("hill", "terrain"):
        road = make_road(kind)
        for lim in bt.LIMITS_G:
            cs = critical_speed(p, road, lim * bt.G, **RESULTS_SEARCH)
            crit[f"{kind}_{lim:g}g"] = cs.to_dict()          # strict JSON: value, bound, censored
            found[(kind, lim)] = cs.outcome_kmh
            sweeps[kind] = (cs.sweep_speed_mps * 3.6, cs.sweep_peak / bt.G)
    sweep = pd.DataFrame({"speed_kmh": sweeps["hill"][0], "hill_peak_g": sweeps["hill"][1],
                          "terrain_peak_g": sweeps["terrain"][1]})
    return crit, found, sweep


def _uq_key(lim: float) -> str:
    return f"critical_speed_{lim:g}g_kmh".replace(".", "p")


def critical_speed_table(found: dict, qq: dict):
    """Each critical speed beside its interval over the priors and the article's suggestion.

    Parameters
    ----------
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h] by ``(road, limit [g])``.
    qq : dict
        The uncertainty page's quantiles (hill only).

    Returns
    -------
    pandas.DataFrame
        Indexed by input and limit: ours, its 5-95 % interval [km/h], the article's range.
    """
    import pandas as pd
    from trackmodel import article
    from trackmodel import reporting as rp

    claims = {kind: "{:g}-{:g} km/h".format(*article.CRITICAL_SPEED_CLAIMS[f"{kind}_range_kmh"])
              for kind in ("hill", "terrain")}
    rows = [{"input": kind, "limit": f"{lim:g} g", "ours": rp.censored_text(c),
             "ours, 5-95 % over the priors [km/h]": rp.uq_brackets(
                 qq.get(_uq_key(lim)) if kind == "hill" else None),
             "article's suggestion": claims[kind]} for (kind, lim), c in found.items()]
    return pd.DataFrame(rows).set_index(["input", "limit"])


def peak_vs_speed_figure(key: str, sw, hill_runs, lift: dict):
    """Peak hull acceleration against speed, with the runs, Table 1, the limits, the article's
    bands and the lift-off onsets found within the speeds searched.

    Parameters
    ----------
    key : str
        The glue key of the figure.
    sw : pandas.DataFrame
        :func:`critical_speeds`' sweep (speed [km/h], peaks [g]).
    hill_runs : list of dict
        The hill runs' metrics.
    lift : dict
        Censored lift-off speeds [km/h] by road (``'hill'``, ``'terrain'``).
    """
    from trackmodel import article
    from trackmodel import reporting as rp

    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(sw.speed_kmh, sw.hill_peak_g, "o-", ms=3, label="hill (sweep)")
    ax.plot(sw.speed_kmh, sw.terrain_peak_g, "s-", ms=3, label="terrain (sweep)")
    ax.plot([r["speed_kmh"] for r in hill_runs], [r["hull_accel_peak_g"] for r in hill_runs],
            "k^", label="hill runs of this book")
    ax.plot(list(article.TABLE1.by_speed()), article.TABLE1.peak_abs / bt.G, "rx", ms=8,
            label="article, Table 1")
    for lim, ls in zip(bt.LIMITS_G, ("--", ":")):
        ax.axhline(lim, color="crimson", ls=ls, lw=0.9)
        ax.text(sw.speed_kmh.iloc[-1], lim, f"{lim:g} g", va="bottom", ha="right", color="crimson")
    for (kind, c), colour, y in zip(lift.items(), ("C0", "C1"), (0.97, 0.90)):
        ax.axvspan(*article.CRITICAL_SPEED_CLAIMS[f"{kind}_range_kmh"], color=colour, alpha=0.12,
                   label=f"article's claim, {kind}")
        if c.flag != "above":                        # a wheel lifts within the speeds searched
            ax.axvline(c.bound_or_value, color=colour, lw=0.8)
            ax.annotate(f"wheel lifts {rp.lift_off_on_text(kind, c)}", (c.bound_or_value, y),
                        xycoords=("data", "axes fraction"), fontsize=7, color=colour,
                        ha="left", va="top", xytext=(3, 0), textcoords="offset points")
    ax.set_xlabel("vehicle speed [km/h]")
    ax.set_ylabel("peak |hull acceleration| [g]")
    ax.legend(fontsize=7.5, loc="center right")
    bt.show(key, fig)


def critical_words(this: str, found: dict, lift: dict, uq: dict) -> dict:
    """The glued parts of the critical-speed paragraph.

    Parameters
    ----------
    this : str
        The build's set in prose.
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h] by ``(road, limit [g])``.
    lift : dict
        Censored lift-off speeds [km/h] by road.
    uq : dict
        The uncertainty page's metrics.

    Returns
    -------
    dict
        Text by glue key (``crit_hill_3p2``, ``lift_where``, ``uq_crit_4``, ...).
    """
    from trackmodel import reporting as rp

    qq = uq["quantiles"]
    return dict(crit_this=this, **{f"crit_{k}_{lim:g}".replace(".", "p"): rp.reached_text(c)
                                   for (k, lim), c in found.items()},
                lift_where="; ".join(rp.lift_off_on_text(k, c) for k, c in lift.items()),
                lift_so=rp.lift_numbers_clause(any(c.flag != "above" for c in lift.values())),
                uq_crit_3p2=rp.uq_interval_text(qq.get("critical_speed_3p2g_kmh")),
                uq_crit_4=rp.uq_interval_text(qq.get("critical_speed_4g_kmh")),
                uq_lift=rp.uq_interval_text(qq.get("lift_off_kmh"),
                                            floor=uq["lift_off_grid_min_kmh"]))


def both_models_table(hill_runs, terrain_runs):
    """Every hill and terrain run's model variants side by side.

    Parameters
    ----------
    hill_runs, terrain_runs : list of dict
        The runs' metrics (``models``: each variant's metrics).

    Returns
    -------
    pandas.DataFrame
        One row per input, speed [km/h] and model: extrema [m/s^2], settling time [s] and the
        maximum against the article's Table 1 or 2 [%].
    """
    import pandas as pd
    from trackmodel import article
    from trackmodel import reporting as rp

    rows = []
    for kind, runs, printed in (("hill", hill_runs, article.TABLE1.by_speed()),
                                ("terrain", terrain_runs, article.TABLE2.by_speed())):
        for r in runs:
            art = printed.get(r["speed_kmh"], {})
            for name, v in r["models"].items():
                rows.append({"input": kind, "speed [km/h]": r["speed_kmh"], "model": name,
                             "min accel [m/s²]": v["hull_accel_min"],
                             "max accel [m/s²]": v["hull_accel_max"],
                             "settling time [s]": v["settling_time"],
                             "max vs article [%]": rp.pct_diff(v["hull_accel_max"],
                                                               art.get("hull_accel_max"))})
    return pd.DataFrame(rows)


def contact_critical(generated) -> dict:
    """The contact page's saved critical speeds, read back as censored values.

    Parameters
    ----------
    generated : str or Path
        The folder holding the runs.

    Returns
    -------
    dict
        :class:`trackmodel.censored.Censored` speeds [km/h] by ``(model, road, limit [g])``.
    """
    import pandas as pd
    from trackmodel.censored import Censored

    run = bt.load_runs(generated, "contact")[0]
    saved, cs = run["critical_speed_kmh"], pd.DataFrame(run["critical_speeds"])
    return {(m, rd, lg): Censored.from_json(saved[f"{rd}_{m}_{lg:g}g_kmh"])
            for m, rd, lg in zip(cs["model"], cs["road"], cs["limit_g"])}


def contact_critical_table(ccrit: dict, uq: dict):
    """The contact page's critical speeds by model and road, each beside its interval over the
    priors where the uncertainty page computed one.

    Parameters
    ----------
    ccrit : dict
        :func:`contact_critical`.
    uq : dict
        The uncertainty page's metrics (``quantiles``; ``contact``: the contact model's).

    Returns
    -------
    pandas.DataFrame
        Indexed by model and road, two columns per limit.
    """
    import pandas as pd
    from trackmodel import reporting as rp

    own = {("linear", "point"): uq["quantiles"], ("contact", "point"): uq["contact"]["quantiles"]}
    rows = []
    for (m, rd) in dict.fromkeys((m, rd) for m, rd, _ in ccrit):
        row = {"model": m, "road": rd}
        for lg in bt.LIMITS_G:
            row[f"{lg:g} g"] = rp.censored_text(ccrit[(m, rd, lg)])
            row[f"{lg:g} g, 5-95 % over the priors"] = rp.uq_brackets(
                own.get((m, rd), {}).get(_uq_key(lg)))
        rows.append(row)
    return pd.DataFrame(rows).set_index(["model", "road"])


def contact_words(both, ccrit: dict, uq: dict, this: str) -> dict:
    """The glued parts of the paragraph on the contact model.

    Parameters
    ----------
    both : pandas.DataFrame
        :func:`both_models_table`.
    ccrit : dict
        :func:`contact_critical`.
    uq : dict
        The uncertainty page's metrics.
    this : str
        The build's set in prose.

    Returns
    -------
    dict
        Text by glue key (``ch_max``, ``c32_contact_point``, ``claim_point``, ...).
    """
    from trackmodel import article
    from trackmodel import reporting as rp

    hill_both = both[both["input"] == "hill"].set_index(["speed [km/h]", "model"])
    c32 = {k: ccrit[k + (3.2,)] for k in (("linear", "point"), ("contact", "point"),
                                          ("contact", "envelope"))}
    claim_v = article.CRITICAL_SPEED_CLAIMS["hill_safe_at_3p2g_kmh"]     # 25 km/h at 3.2 g
    uqc = uq["contact"]       # the contact model over the first draws of the priors
    return dict(
        ch_max=rp.change_range(hill_both, "max accel [m/s²]", "contact"),
        ch_min=rp.change_range(hill_both, "min accel [m/s²]", "contact"),
        ch_set=rp.change_range(hill_both, "settling time [s]", "contact"),
        ch_env=rp.change_range(hill_both, "max accel [m/s²]", "linear, wheel envelope"),
        **{f"c32_{m}_{rd}": rp.reached_text(c) for (m, rd), c in c32.items()},
        claim_v=f"{claim_v:g}", n_contact=str(uqc.get("n_critical", uqc["n_samples"])),
        claim_point=rp.safe_claim_text(
            c32[("contact", "point")], claim_v, this, uqc["quantiles"].get("critical_speed_3p2g_kmh"),
            over="over the priors (the contact model's own interval)"),
        uq_moves=uq_moves_cell(uqc, "critical_speed_3p2g_kmh"),
        claim_env=rp.safe_claim_text(c32[("contact", "envelope")], claim_v, this),
        road_matters=rp.road_matters_text(c32[("contact", "envelope")], c32[("contact", "point")],
                                          c32[("linear", "point")]))


def survival_checks(hill_runs, terrain_runs) -> dict:
    """The article's qualitative findings checked on the runs.

    Parameters
    ----------
    hill_runs, terrain_runs : list of dict
        The runs' metrics.

    Returns
    -------
    dict
        ``{finding: holds}``: trends with speed over the hill (linear and contact model) and
        the 4 g bound.
    """
    from trackmodel import reporting as rp

    con_peaks = [r["models"]["contact"]["hull_accel_peak_g"] for r in hill_runs]
    con_settle = [r["models"]["contact"]["settling_time"] for r in hill_runs]
    steps = {k: rp.steps_along(hill_runs, k) for k in ("hull_accel_peak_g", "settling_time")}
    return {
        "hill: peak acceleration grows with speed": bool(np.all(steps["hull_accel_peak_g"] > 0)),
        "hill: settling time falls with speed": bool(np.all(steps["settling_time"] < 0)),
        "hill: below 4 g at every run": all(r["hull_accel_peak_g"] < 4 for r in hill_runs),
        "terrain: below 4 g at every run": all(r["hull_accel_peak_g"] < 4 for r in terrain_runs),
        "hill, contact model: peak grows with speed": bool(np.all(np.diff(con_peaks) > 0)),
        "hill, contact model: settling time falls with speed": bool(np.all(np.diff(con_settle) < 0)),
        "hill, contact model: below 4 g at every run": bool(max(con_peaks) < 4),
    }


def survival_words(checks: dict, hill_runs, terrain_runs, uq: dict) -> dict:
    """The glued parts of the paragraph on what survives.

    Parameters
    ----------
    checks : dict
        :func:`survival_checks`.
    hill_runs, terrain_runs : list of dict
        The runs' metrics.
    uq : dict
        The uncertainty page's metrics (``frac_above_4g_at_40kmh``).

    Returns
    -------
    dict
        Text by glue key (``sv_grows``, ``sv_4g``, ``sv_over``, ...).
    """
    from trackmodel import reporting as rp

    peaks = {k: {r["speed_kmh"]: r["hull_accel_peak_g"] for r in runs}
             for k, runs in (("hill", hill_runs), ("terrain", terrain_runs))}
    f4 = uq["frac_above_4g_at_40kmh"]
    return dict(
        sv_grows=rp.holds_word(checks["hill: peak acceleration grows with speed"]),
        sv_falls=rp.holds_word(checks["hill: settling time falls with speed"]),
        sv_contact=rp.contact_trends_text(checks["hill, contact model: peak grows with speed"],
                                          checks["hill, contact model: settling time falls with speed"]),
        sv_4g=rp.holds_word(checks["hill: below 4 g at every run"]
                            and checks["terrain: below 4 g at every run"]),
        sv_hill=rp.limit_word(peaks["hill"], 4.0), sv_terrain=rp.limit_word(peaks["terrain"], 4.0),
        sv_pct=f"{100 * f4:.0f} %", sv_over=rp.priors_4g_clause(f4))


def identified_table():
    """The ``identified`` set over the hill it was fitted on: Table 1 (the fit) and Table 3's
    TOSAN row (held out).

    Returns
    -------
    pandas.DataFrame
        Indexed by comparison, speed and quantity: the article's and the set's extrema
        [m/s^2] and their difference [%].
    """
    import pandas as pd
    from trackmodel import article
    from trackmodel import reporting as rp
    from trackmodel.article.identify import fitted_hill_kw
    from trackmodel.pipeline import run_case

    hill_kw, t1, tosan = fitted_hill_kw("identified"), article.TABLE1.by_speed(), article_table3()["TOSAN"]
    cases = ([("Table 1 (fitted)", v, f"{v:g} km/h", (t1[v]["hull_accel_min"], t1[v]["hull_accel_max"]))
              for v in t1]
             + [("Table 3 TOSAN (held out)", kmh, f"{mph:g} mph", tosan[mph])
                for mph, kmh in zip(article.TABLE3.speeds_mph, article.TABLE3.speeds_kmh)])
    rows = []
    for label, v, where, art in cases:
        m = run_case("hill", v, "identified", hill_kw=hill_kw).metrics
        for q, key, a in zip(("min", "max"), ("hull_accel_min", "hull_accel_max"), art):
            rows.append({"comparison": label, "speed": where, "quantity": f"{q} accel. [m/s²]",
                         "article": a, "identified set": m[key],
                         "difference [%]": rp.pct_diff(m[key], a)})
    return pd.DataFrame(rows).set_index(["comparison", "speed", "quantity"])


def scorecard_evidence(this, t1, ti, uq, gaps, found, lift) -> dict:
    """What the reference build's scorecard verdicts are computed from.

    Parameters
    ----------
    this : str
        The build's set in prose.
    t1 : pandas.DataFrame
        Table 1 (:func:`trackmodel.reporting.compare_printed`).
    ti : pandas.DataFrame
        :func:`identified_table`.
    uq : dict
        The uncertainty page's metrics.
    gaps : tuple of numpy.ndarray
        :func:`gap_values` [%].
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h].
    lift : dict
        Censored lift-off speeds [km/h] by road.

    Returns
    -------
    dict
        The evidence :func:`trackmodel.reporting.scorecard_rows` reads.
    """
    from trackmodel import article
    from trackmodel import reporting as rp

    qq = uq["quantiles"]
    over = {k: rp.interval_pcts(t1, qq, k) for k in ("max", "min")}
    return dict(who=this, d_max=rp.diffs_of(t1, "max"), d_min=rp.diffs_of(t1, "min"),
                d_set=rp.diffs_of(t1, "settling"), fit=ti.xs("Table 1 (fitted)")["difference [%]"],
                held=ti.xs("Table 3 TOSAN (held out)")["difference [%]"], over=over,
                over_verdict={k: rp.interval_reproduced(t1, qq, k) for k in over},
                gap_art=gaps[0], gap_ours=gaps[1],
                claim_kmh=article.CRITICAL_SPEED_CLAIMS["hill_safe_at_3p2g_kmh"],
                table_crit=article.table_critical_speed(3.2 * bt.G), crit=found[("hill", 3.2)],
                q_crit=qq["critical_speed_3p2g_kmh"], n_samples=uq["n_samples"],
                terrain_crit=found[("terrain", 3.2)], lift=lift["hill"],
                q_lift=qq["lift_off_kmh"], lift_floor=uq["lift_off_grid_min_kmh"],
                slowest_kmh=min(article.TABLE1.by_speed()))


def beside_reference(p, name: str, hill_runs, found: dict) -> str:
    """The scorecard of another vehicle: its parameter differences from the reference set and
    the headline numbers of both.

    Parameters
    ----------
    p : VehicleParams
        The build's set.
    name : str
        Its name.
    hill_runs : list of dict
        The build's hill runs (the reference set is run at their speeds).
    found : dict
        :func:`critical_speeds`' Censored speeds [km/h] of the build's set.

    Returns
    -------
    str
        Markdown (:func:`trackmodel.reporting.scorecard_markdown`).
    """
    from trackmodel import reporting as rp
    from trackmodel.design import RESULTS_SEARCH
    from trackmodel.metrics import critical_speed
    from trackmodel.params import UNITS, reference_params
    from trackmodel.pipeline import make_road, run_case

    ref = reference_params()
    diffs = rp.parameter_differences(p.to_dict(include_optional=True),
                                     ref.to_dict(include_optional=True), UNITS)
    ours = {r["speed_kmh"]: r for r in hill_runs}
    theirs = {v: run_case("hill", v, ref).metrics for v in ours}
    head = [(f"Table 1, {q} hull acceleration at {v:g} km/h [m/s²]", f"{ours[v][k]:.2f}",
             f"{theirs[v][k]:.2f}") for v in ours
            for q, k in (("min", "hull_accel_min"), ("max", "hull_accel_max"))]
    for lim in bt.LIMITS_G:
        c = critical_speed(ref, make_road("hill"), lim * bt.G, **RESULTS_SEARCH)
        head.append((f"critical speed over the hill at {lim:g} g",
                     rp.censored_text(found[("hill", lim)]), rp.censored_text(c.outcome_kmh)))
    return rp.scorecard_markdown(name=name, differences=diffs, headline=head)


def uq_moves_cell(uqc: dict, key: str) -> str:
    """How the contact model moves ``key`` over the uncertainty page's paired draws, in words
    (:func:`trackmodel.reporting.paired_change_clause`): the range over the draws both models
    reach [%], then the censored pairs counted (``uqc``: the ``contact`` part of that page's
    metrics, its ``change_pct`` range and its ``paired`` counts)."""
    from trackmodel import reporting as rp

    ch, pc = uqc["change_pct"][key], uqc["paired"][key]
    what = "3.2 g" if "3p2g" in key else "4 g" if "4g" in key else "the limit"
    return rp.paired_change_clause({"pct": np.array([ch["change_lo_pct"], ch["change_hi_pct"]]),
                                  "n_exact": pc["n_both"], "other_only": pc["n_contact_only"],
                                  "linear_only": pc["n_linear_only"], "neither": pc["n_neither"]},
                                 what)


__all__ += ["remaining_assumptions"]


def remaining_assumptions(generated, p, claim_kmh: float) -> str:
    """The assumptions the contact model's numbers still rest on for the set ``p``, how far
    the contact page's study of assumed damper limits and rebound stops moves its peak and its
    critical speed (read back from the contact page's ``metrics.json``, key ``limits_study``),
    and whether the claim that ``claim_kmh`` is safe survives its variants.

    Parameters
    ----------
    generated : str or Path
        The folder holding the runs.
    p : VehicleParams
        The build's set.
    claim_kmh : float
        The article's claimed safe speed [km/h] (:func:`trackmodel.reporting.limits_claim_text`).

    Returns
    -------
    str
        :func:`trackmodel.reporting.remaining_assumptions_text` with
        :func:`trackmodel.reporting.limits_range_text` of the study and
        :func:`trackmodel.reporting.limits_claim_text` (or without both, when the contact page
        saved no study).
    """
    from trackmodel import reporting as rp
    from trackmodel.censored import Censored

    runs = bt.load_runs(generated, "contact")
    run = runs[0] if runs else {}
    clauses = rp.limit_assumptions(p.has_damper_limit, p.has_rebound_stop, p.damper_knee_velocity,
                                   p.damper_blowoff_ratio, p.rebound_travel, p.rebound_stiffness)
    st, study, claim = run.get("limits_study"), None, ""
    if st:
        v, key = st["focus_speed_kmh"], f"peak_v{st['focus_speed_kmh']:g}"
        base = next(r for r in st["variants"] if r["variant"] == "set")
        rest = [r for r in st["variants"] if r["variant"] != "set"]
        c0, cs = (Censored.from_json(base["critical"]),
                  [Censored.from_json(r["critical"]) for r in rest])
        study = rp.limits_range_text(v, base[key], [r[key] for r in rest], st["limit_g"], c0, cs)
        claim = " " + rp.limits_claim_text(claim_kmh, st["limit_g"], c0, cs)
    return rp.remaining_assumptions_text(clauses, run.get("road_wheel_radius_m", p.wheel_radius),
                                         study) + claim
