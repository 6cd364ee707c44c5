"""Figures, tables and glued words of the uncertainty page, ``notebooks/uncertainty.md``.

They keep the page readable as text: the page calls one short function per figure or table.

Not part of the trackmodel library: the glue between the library and the page's text (the
numbers come from the library, the wording from :mod:`trackmodel.reporting`). Units: SI inside.
"""
from __future__ import annotations


import matplotlib.pyplot as plt
import numpy as np

import booktools as bt

__all__ = ["uq_intervals_table", "uq_figure_rows", "uq_intervals_figure", "sobol_figure",
           "uq_sobol_summary", "uq_contact_table", "convergence_figure", "uq_quantiles_json",
           "uq_contact_json", "uq_paired_convergence", "uq_paired", "uq_shift", "uq_paired_frame",
           "READINGS", "uq_alternatives", "uq_alternatives_table", "uq_alternatives_frame",
           "uq_alternatives_json", "LIMITS_SHOWN", "uq_limits_compare", "uq_limits_table",
           "uq_limits_rows", "uq_limits_json"]


def _speed_or_accel(keys) -> list[str]:
    return ["km/h" if "kmh" in k else "m/s²" for k in keys]


def uq_intervals_table(q, cq: dict, ref_c: dict):
    """The headline numbers' table: the single sourced value, the 5 %, 50 % and 95 % quantiles
    and the censored draws of each quantity (:func:`trackmodel.reporting.uq_quantile_cell`,
    :func:`trackmodel.reporting.censored_interval_text`).

    Parameters
    ----------
    q : pandas.DataFrame
        :func:`trackmodel.uncertainty.quantile_table`, indexed by quantity.
    cq : dict
        Per quantity, its censored quantiles (:func:`trackmodel.uncertainty.censored_quantiles`).
    ref_c : dict
        Per quantity, the single sourced set's value (:class:`trackmodel.censored.Censored`).

    Returns
    -------
    pandas.DataFrame
        One row a quantity, speeds in km/h and accelerations in m/s² (with g).
    """
    import pandas as pd
    from trackmodel import reporting as rp

    cell = {k: [rp.uq_quantile_cell(k, c, bt.G) for c in [ref_c[k], *cq[k]["quantiles"].values()]]
            for k in q.index}
    disp = pd.DataFrame(cell.values(), columns=["single sourced value", "5 %", "median", "95 %"])
    disp.insert(0, "unit", _speed_or_accel(q.index))
    disp.insert(0, "quantity", [bt.quantity_words(k) for k in q.index])
    disp["censored draws"] = [rp.censored_interval_text(cq[k]).partition("(5-95 %")[2]
                              .strip("; )") if "kmh" in k else "" for k in q.index]
    return disp


def uq_figure_rows(q):
    """The intervals figure's data: the 5, 50 and 95 % quantiles and the single sourced value of
    each extremum in g and each speed in km/h (the quantities of ``q``, a
    :func:`trackmodel.uncertainty.quantile_table`; ``inf`` beyond the top of a search)."""
    import pandas as pd

    speeds = [k for k in q.index if k.startswith("critical") or k.endswith("_kmh")]
    peaks = [k for k in q.index if k.startswith("hull_accel")]
    rows = []
    for keys, scale, unit in ((peaks, 1 / bt.G, "g"), (speeds, 1.0, "km/h")):
        for k in keys:
            rows.append({"quantity": k, "unit": unit,
                         **{c: q.loc[k, c] * scale for c in ("q5", "q50", "q95", "reference")}})
    return pd.DataFrame(rows)


def uq_intervals_figure(key: str, rows, top_kmh: float):
    """Each interval of ``rows`` (:func:`uq_figure_rows`) as a bar from its 5 to its 95 %
    quantile, the median a dot and the single sourced value a cross: extrema [g] left with the
    article's limits, speeds [km/h] right; a 95 % quantile beyond the grid ends in an arrow at
    ``top_kmh`` [km/h]."""
    fig, axs = plt.subplots(1, 2, figsize=(9.5, 3.8), gridspec_kw={"width_ratios": [1.4, 1]})
    for ax, unit in zip(axs, ("g", "km/h")):
        d = rows[rows.unit == unit].reset_index(drop=True)
        y, open_top = np.arange(len(d)), ~np.isfinite(d.q95.to_numpy())
        hi = np.where(open_top, top_kmh, d.q95)
        ax.hlines(y, d.q5, hi, color="C0", lw=4, alpha=0.5, capstyle="butt", label="5-95 %")
        ax.plot(hi[open_top], y[open_top], ">", color="C0", ms=7)
        ax.plot(d.q50, y, "o", color="C0", label="median")
        ax.plot(d.reference, y, "kx", ms=8, label="single sourced value")
        ax.set_yticks(y, [k.replace("hull_accel_", "").replace("_kmh", "") for k in d.quantity],
                      fontsize=8)
        ax.set_xlabel(f"[{unit}]")
        ax.invert_yaxis()
    for lim in bt.LIMITS_G:
        for sgn in (1, -1):
            axs[0].axvline(sgn * lim, color="crimson", ls="--" if lim == 3.2 else ":", lw=0.9)
    axs[0].set_title("hull acceleration extrema on the hill")
    axs[1].set_title("speeds")
    axs[0].legend(fontsize=7, loc="lower left")
    bt.show(key, fig)


def sobol_figure(key: str, si, show: list[str], names: list[str]):
    """First-order and total Sobol indices [-] (``si``: quantity, factor, S1, S1_conf, ST,
    ST_conf; :func:`trackmodel.uncertainty.sobol_indices`) of the quantities ``show`` (six, on
    a 2 x 3 grid), one pair of bars per factor of ``names``, bootstrap half-widths as error
    bars."""
    fig, axs = plt.subplots(2, 3, figsize=(9.5, 5.2), sharey=True)
    x = np.arange(len(names))
    for ax, k in zip(axs.ravel(), show):
        d = si[si.quantity == k].set_index("factor").loc[names]
        ax.bar(x - 0.2, d.S1, 0.4, yerr=d.S1_conf, label="$S_1$", color="C0", capsize=2)
        ax.bar(x + 0.2, d.ST, 0.4, yerr=d.ST_conf, label="$S_T$", color="C1", capsize=2)
        ax.set_xticks(x, names, fontsize=8)
        ax.set_title(k.replace("_kmh", " [km/h]"), fontsize=9)
        ax.set_ylim(-0.2, 1.5)
    for ax in axs[:, 0]:
        ax.set_ylabel("Sobol index [-]")
    axs[0, 0].legend(fontsize=8)
    bt.show(key, fig)


def uq_sobol_summary(si, show: list[str], results: dict, counts: dict, settings,
                     names: list[str]) -> str:
    """The Sobol summary's bullets (:func:`trackmodel.reporting.sobol_rank_line`): per quantity
    of ``show`` the ranks of its total indices that their bootstrap intervals separate (at most
    two; factors not separated named in the order ``names`` of the priors) and, for a searched
    speed, how many of its Sobol evaluations are censored (``counts``: per searched quantity its
    :func:`trackmodel.uncertainty.censored_quantiles` over the evaluations ``results``), with no
    ranking where most are."""
    from trackmodel import reporting as rp
    from trackmodel import uncertainty as uq

    lines = []
    for k in show:
        c = uq.censor(k, results[k], settings)
        const = rp.censored_text(c[0]) if len({x.number for x in c}) == 1 else None
        rows = si[si.quantity == k].set_index("factor").loc[names].reset_index()
        lines.append(rp.sobol_rank_line(k, rows.to_dict("records"), qs=counts.get(k),
                                        constant=const))
    return "\n".join(lines)


def uq_contact_table(qc, paired, sep: dict, linear: dict, contact: dict, settings,
                     n_linear: int):
    """The two models side by side: per quantity of ``qc`` (the contact draws'
    :func:`trackmodel.uncertainty.quantile_table`) the linear model's 5-95 % interval over all
    ``n_linear`` draws and over the contact draws, the contact model's, its draws not reached,
    whether the intervals share a value (``sep``) and the paired changes [%] with the censored
    pairs counted (``paired``: :func:`uq_paired`). ``linear``, ``contact``: the draws
    ([km/h] or [m/s²])."""
    import pandas as pd
    from trackmodel import reporting as rp
    from trackmodel import uncertainty as uq

    def cell(k, v):                                    # a censored end quoted as its bound
        return rp.uq_interval_cell(k, uq.censored_quantiles(k, v, settings))

    n_of = {k: len(contact[k]) for k in qc.index}
    return pd.DataFrame({
        "quantity": [bt.quantity_words(k) for k in qc.index], "unit": _speed_or_accel(qc.index),
        f"linear, all {n_linear} draws (5-95 %)": [cell(k, linear[k]) for k in qc.index],
        "contact draws": [n_of[k] for k in qc.index],
        "linear, same draws": [cell(k, linear[k][:n_of[k]]) for k in qc.index],
        "contact, same draws": [cell(k, contact[k]) for k in qc.index],
        "contact not reached": qc["n_not_reached"].astype(int).to_numpy(),
        "contact vs linear interval": [sep[k] for k in qc.index],
        "contact vs linear, per draw [%]": [rp.paired_change_cell(paired[k]) for k in qc.index]})


def convergence_figure(key: str, conv, sizes: list[int], dashed=None):
    """The 5, 50 and 95 % quantiles of each quantity of ``conv``
    (:func:`trackmodel.uncertainty.convergence`) against the number of draws (a quantile beyond
    the grid is not drawn), one axis a quantity; ``sizes``: the draw counts (a list, or per
    quantity a dict); ``dashed``: the same quantiles of another model over the same draws,
    drawn dashed."""
    fig, axs = plt.subplots(1, 3, figsize=(9.5, 3.2))
    for ax, (k, d) in zip(axs, conv.groupby("quantity", sort=False)):
        m = sizes[k] if isinstance(sizes, dict) else sizes
        for j, (c, lab) in enumerate((("q5", "5 %"), ("q50", "median"), ("q95", "95 %"))):
            fmt = {"color": f"C{j}"} if dashed is not None else {}
            ax.semilogx(d.n_samples, np.where(np.isfinite(d[c]), d[c], np.nan), "o-", ms=3,
                        label=f"contact, {lab}" if dashed is not None else lab, **fmt)
            if dashed is not None:
                dl = dashed[dashed.quantity == k]
                ax.semilogx(dl.n_samples, np.where(np.isfinite(dl[c]), dl[c], np.nan), "--",
                            lw=0.9, label=f"linear, {lab}", **fmt)
        ax.set_xticks(m, [str(x) for x in m], fontsize=7)
        ax.minorticks_off()
        ax.set_xlabel("number of draws")
        ax.set_title(k, fontsize=9)
    axs[0].set_ylabel("quantile [km/h or m/s²]")
    axs[0].legend(fontsize=7 if dashed is None else 6)
    bt.show(key, fig)


def uq_quantiles_json(q, cq: dict, ref_c: dict) -> dict:
    """The ``quantiles`` entry of the uncertainty page's ``metrics.json``: per quantity of ``q``
    (:func:`trackmodel.uncertainty.quantile_table`) its 5, 50 and 95 % quantiles, the single
    sourced value and the draws not reached ([km/h] or [m/s²]; ``inf`` becomes ``null`` in
    :func:`booktools.save_json`), the censoring flag of each quantile and of the single value
    (``cq``, ``ref_c``: as for :func:`uq_intervals_table`) and the censored draws per side."""
    return {k: {**{c: q.loc[k, c] for c in ("q5", "q50", "q95", "reference", "n_not_reached")},
                "censored": {f"q{100 * x:g}": c.to_json()["censored"]
                             for x, c in cq[k]["quantiles"].items()},
                "reference_censored": ref_c[k].to_json()["censored"],
                "n_above": cq[k]["n_above"], "n_below": cq[k]["n_below"]} for k in q.index}


def uq_contact_json(qc, pc) -> dict:
    """The contact model's ``quantiles`` (5, 50, 95 %, draws not reached; ``qc``) and paired
    ``change_pct`` (lowest and highest change of a draw [%]; ``pc``,
    :func:`trackmodel.uncertainty.paired_changes`) for the page's ``metrics.json``."""
    return {"quantiles": {k: {c: qc.loc[k, c] for c in ("q5", "q50", "q95", "n_not_reached")}
                          for k in qc.index},
            "change_pct": {k: {c: pc.loc[k, c] for c in ("change_lo_pct", "change_hi_pct")}
                           for k in pc.index}}


def uq_paired_convergence(contact: dict, linear: dict, keys) -> tuple[dict, object, object]:
    """The convergence check of the contact draws beside the linear model's over the same
    draws: per quantity of ``keys``, the sizes halving from its number of contact draws (four
    at most, none below 1), and :func:`trackmodel.uncertainty.convergence` of each model over
    the first draws of ``contact`` and ``linear`` (draws per quantity, [km/h] or [m/s²]).

    Returns
    -------
    tuple
        ``(sizes, contact_frame, linear_frame)``: sizes per quantity, then the two long tables
        (quantity, n_samples, q5, q50, q95), quantities in the order of ``keys``.
    """
    import pandas as pd
    from trackmodel import uncertainty as uq

    n_of = {k: len(contact[k]) for k in keys}
    sizes = {k: sorted({max(1, n_of[k] // 2 ** j) for j in range(3, -1, -1)}) for k in keys}
    frames = [pd.concat([uq.convergence({k: res[k][:n_of[k]]}, sizes[k]) for k in keys],
                        ignore_index=True) for res in (contact, linear)]
    return sizes, frames[0], frames[1]


def uq_paired(linear: dict, contact: dict, settings, csettings) -> dict:
    """Per quantity of ``contact``, :func:`trackmodel.reporting.paired_counts` of the same draws
    censored (:func:`trackmodel.uncertainty.censor`; ``settings`` of the linear, ``csettings``
    of the contact study; draws [km/h] or [m/s²])."""
    from trackmodel import reporting as rp, uncertainty as uq

    return {k: rp.paired_counts(uq.censor(k, linear[k][:len(v)], settings),
                                uq.censor(k, v, csettings)) for k, v in contact.items()}


def uq_shift(linear: dict, contact: dict, width: dict, settings, csettings) -> dict:
    """Per quantity whose ``width`` (the linear 5-95 % interval over all draws) is finite, the
    ``|contact - linear|`` of every pair of draws exact in both models over that width [-]."""
    from trackmodel import uncertainty as uq

    out = {}
    for k, v in contact.items():
        if np.isfinite(width[k]):
            a, b = uq.censor(k, linear[k][:len(v)], settings), uq.censor(k, v, csettings)
            out[k] = np.array([abs(y.value - x.value) / width[k] for x, y in zip(a, b)
                               if x.flag == y.flag == "exact"], float)
    return out


def uq_paired_frame(paired: dict):
    """The censored pairs of each quantity as columns for ``intervals_contact.csv``:
    ``n_both`` (exact in both models), ``n_contact_only``, ``n_linear_only``, ``n_neither``
    and ``n_changed_1pct`` (pairs exact in both changing by more than 1 %)."""
    import pandas as pd

    return pd.DataFrame({k: {"n_both": pc["n_exact"], "n_contact_only": pc["other_only"],
                             "n_linear_only": pc["linear_only"], "n_neither": pc["neither"],
                             "n_changed_1pct": pc["n_changed"]} for k, pc in paired.items()}).T


READINGS = {"hill45": "on the 45-degree hill",
            "down": "down-positive",
            "hill45_down": "on the 45-degree hill and down-positive"}
"""The discrete alternatives the priors leave out, and how a sentence names each: the hill's
fall at 45 degrees (``x3 = h``, :data:`trackmodel.article.identify.GEOMETRIES`) instead of the
printed ``x3 = 0.375 m``, the article's accelerations read down-positive
(:data:`trackmodel.article.identify.SIGNS`) instead of up-positive, and both."""


def uq_alternatives(p, pr, settings, ref: dict) -> dict:
    """The build's set's headline numbers under each reading of :data:`READINGS`.

    The 45-degree hill: :func:`trackmodel.uncertainty.reference_values` with the settings'
    road replaced by :func:`trackmodel.article.identify.candidate_road` ``('beta45')`` (the
    same searches as the single value). Down-positive: the Table 1 extrema of
    :func:`trackmodel.article.identify.model_peaks` ``(sign='down')`` (the article's minimum is
    our maximum negated) on that reading's hill; the critical speeds are those of the peak
    magnitude, which the sign does not change, so they are the up-positive reading's.

    Returns
    -------
    dict
        Per key of :data:`READINGS`, per quantity of ``ref`` a value as
        :func:`trackmodel.propagation.evaluate` gives it ([m/s^2]; [km/h], NaN not reached).
    """
    from dataclasses import replace
    from trackmodel import propagation as pg, uncertainty as uq
    from trackmodel.article.identify import candidate_road, model_peaks

    road45 = candidate_road("beta45")
    up = {"": ref, "hill45": uq.reference_values(pr, replace(settings, road=road45))}
    out = {"hill45": up["hill45"]}
    keys = pg.quantity_names(settings.speeds_kmh, ())[:2 * len(settings.speeds_kmh)]
    for name, road, base in (("down", settings.road, up[""]), ("hill45_down", road45, up["hill45"])):
        pk = model_peaks([p], road, settings.speeds_kmh, sign="down")[0]   # (2, n): min, max
        d = dict(base)
        d.update({k: float(pk[j % 2, j // 2]) for j, k in enumerate(keys)})  # min, max per speed
        out[name] = d
    return out


def _headline(keys) -> list[str]:
    return [k for k in keys if k.startswith(("hull_accel", "critical_speed"))]


def uq_alternatives_frame(alts: dict, ref_c: dict, settings):
    """The alternatives' data file: one row per headline quantity and reading (``'single'``
    for the single value, the keys of :data:`READINGS`), its value and, for a censored
    speed, an empty value beside its bound and flag (:class:`trackmodel.censored.Censored`)."""
    import pandas as pd
    from trackmodel import uncertainty as uq

    rows = []
    for k in _headline(ref_c):
        for reading, c in [("single", ref_c[k])] + [(r, uq.censor(k, [alts[r][k]], settings)[0])
                                                     for r in READINGS]:
            rows.append({"quantity": k, "reading": reading, "value": c.value,
                         "bound": c.bound, "censored": c.flag if c.censored else ""})
    return pd.DataFrame(rows)


def uq_alternatives_table(alts: dict, ref_c: dict, cq: dict, settings):
    """The alternatives' table: per headline quantity its single value, its 5-95 % interval
    over the priors (:func:`trackmodel.reporting.uq_interval_cell`) and its value under each
    reading of :data:`READINGS` (:func:`trackmodel.reporting.uq_quantile_cell`; columns ``45°
    hill``, ``down-positive`` and ``both``, the 45-degree hill read down-positive); also the rows
    :func:`trackmodel.reporting.uq_alternative_text` reads, per reading.

    Returns
    -------
    tuple
        The table (pandas.DataFrame) and ``{reading: [row, ...]}``.
    """
    import pandas as pd
    from trackmodel import reporting as rp
    from trackmodel import uncertainty as uq

    keys = _headline(ref_c)
    alt_c = {r: {k: uq.censor(k, [alts[r][k]], settings)[0] for k in keys} for r in READINGS}
    disp = pd.DataFrame({"quantity": [bt.quantity_words(k) for k in keys], "unit": _speed_or_accel(keys),
                         "single value": [rp.uq_quantile_cell(k, ref_c[k], bt.G) for k in keys],
                         "5-95 % over the priors": [rp.uq_interval_cell(k, cq[k], bt.G)
                                                    for k in keys]})
    for r, label in {"hill45": "45° hill", "down": "down-positive", "hill45_down": "both"}.items():
        disp[label] = [rp.uq_quantile_cell(k, alt_c[r][k], bt.G) for k in keys]
    rows = {r: [{"key": k, "ref": ref_c[k], "alt": alt_c[r][k],
                 "lo": cq[k]["quantiles"][0.05], "hi": cq[k]["quantiles"][0.95]} for k in keys]
            for r in READINGS}
    return disp, rows


def uq_alternatives_json(alts: dict, settings) -> dict:
    """The alternatives for ``metrics.json``: per reading of :data:`READINGS`, per headline
    quantity ``{"value", "bound", "censored"}`` (:meth:`trackmodel.censored.Censored.to_json`,
    [m/s^2] or [km/h])."""
    from trackmodel import uncertainty as uq

    return {r: {k: uq.censor(k, [v], settings)[0].to_json() for k, v in alts[r].items()
                if k in _headline(alts[r])} for r in READINGS}


LIMITS_SHOWN = ("hull_accel_max_v25", "hull_accel_min_v25", "hull_accel_min_v40",
                "critical_speed_3p2g_kmh", "critical_speed_4g_kmh")
"""The headline quantities whose change with the assumed limits the page states in words."""


def uq_limits_compare(nolim: dict, lim: dict, csettings, lsettings) -> dict:
    """Per quantity of ``lim`` (the study with assumed limits), the censored quantiles of both
    studies over the same draws (:func:`trackmodel.uncertainty.censored_quantiles`: ``from``
    without the limits, the first draws of ``nolim``; ``to`` with them) and the paired
    counts of the draws (:func:`trackmodel.reporting.paired_counts`, ``pc``); draws [km/h] or
    [m/s²]."""
    from trackmodel import reporting as rp, uncertainty as uq

    out = {}
    for k, v in lim.items():
        a = nolim[k][:len(v)]
        out[k] = {"from": uq.censored_quantiles(k, a, csettings),
                  "to": uq.censored_quantiles(k, v, lsettings),
                  "pc": rp.paired_counts(uq.censor(k, a, csettings), uq.censor(k, v, lsettings))}
    return out


def uq_limits_table(cmp: dict):
    """The two contact studies side by side (``cmp``: :func:`uq_limits_compare`): per quantity
    its draws, both 5-95 % intervals, the change of each end
    (:func:`trackmodel.reporting.uq_end_change_cell`), the draws not reached in each and the
    per-draw change with the censored pairs counted."""
    import pandas as pd
    from trackmodel import reporting as rp

    keys = list(cmp)
    q = {k: (cmp[k]["from"]["quantiles"], cmp[k]["to"]["quantiles"]) for k in keys}
    return pd.DataFrame({
        "quantity": [bt.quantity_words(k) for k in keys], "unit": _speed_or_accel(keys),
        "draws": [cmp[k]["pc"]["n"] for k in keys],
        "contact, no limits (5-95 %)": [rp.uq_interval_cell(k, cmp[k]["from"]) for k in keys],
        "with assumed limits (5-95 %)": [rp.uq_interval_cell(k, cmp[k]["to"]) for k in keys],
        "5 % end": [rp.uq_end_change_cell(q[k][0][0.05], q[k][1][0.05]) for k in keys],
        "95 % end": [rp.uq_end_change_cell(q[k][0][0.95], q[k][1][0.95]) for k in keys],
        "not reached (no limits / limits)": [
            f"{cmp[k]['from']['n_above']} / {cmp[k]['to']['n_above']}" if "kmh" in k else ""
            for k in keys],
        "per draw [%]": [rp.paired_change_cell(cmp[k]["pc"],
                                               labels=("reached with limits only",
                                                       "reached without limits only"))
                         for k in keys]})


def uq_limits_rows(cmp: dict, keys=LIMITS_SHOWN) -> list[dict]:
    """The rows :func:`trackmodel.reporting.uq_limits_change_text` reads, for the quantities
    ``keys`` that the study computed."""
    rows = []
    for k in (k for k in keys if k in cmp):
        a, b = cmp[k]["from"], cmp[k]["to"]
        rows.append({"label": bt.quantity_words(k), "unit": "km/h" if "kmh" in k else "m/s²",
                     "lo_from": a["quantiles"][0.05], "hi_from": a["quantiles"][0.95],
                     "lo_to": b["quantiles"][0.05], "hi_to": b["quantiles"][0.95],
                     "n_above_from": a["n_above"] if "kmh" in k else 0,
                     "n_above_to": b["n_above"] if "kmh" in k else 0, "n": cmp[k]["pc"]["n"]})
    return rows


def uq_limits_json(cmp: dict) -> dict:
    """The study with assumed limits for ``metrics.json``: per quantity both studies' 5, 50 and
    95 % quantiles (:meth:`trackmodel.censored.Censored.to_json`), their draws censored on each
    side, and the paired pairs counted (``n_both``, ``n_limits_only``, ``n_nolimits_only``,
    ``n_neither``, the change range [%] over the exact pairs)."""
    def qj(qs):
        return {**{f"q{100 * x:g}": c.to_json() for x, c in qs["quantiles"].items()},
                "n_above": qs["n_above"], "n_below": qs["n_below"]}

    out = {}
    for k, c in cmp.items():
        pc = c["pc"]
        out[k] = {"no_limits": qj(c["from"]), "limits": qj(c["to"]),
                  "paired": {"n": pc["n"], "n_both": pc["n_exact"],
                             "n_limits_only": pc["other_only"],
                             "n_nolimits_only": pc["linear_only"], "n_neither": pc["neither"],
                             "change_lo_pct": float(pc["pct"].min()) if pc["n_exact"] else None,
                             "change_hi_pct": float(pc["pct"].max()) if pc["n_exact"] else None}}
    return out
