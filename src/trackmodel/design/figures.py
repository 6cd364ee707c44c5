"""Drawing and reading a design map: axes, panels, the words and frames the design-maps page
shows.

Part of :mod:`trackmodel.design`.
"""
from __future__ import annotations


import numpy as np

from ..params import VehicleParams, load_params

from .maps import DesignMap, map_model, map_slices

__all__ = ["axis_labels", "map_words", "contact_comparison", "contact_frame", "draw_contact_panels",
           "map_summary", "log_ticks", "draw_map"]
def axis_labels(base: "VehicleParams | str | None" = None) -> tuple[str, str]:
    """The map's axis labels for a set: which stations each axis scales, with units.

    Parameters
    ----------
    base : VehicleParams, name or path, optional
        The set (default the reference set).

    Returns
    -------
    (str, str)
        e.g. ``('stiffness $k$ (all five stations) [kN/m]', 'damping $D$ (stations 1 and 5)
        [kN s/m]')``; where the stations' values differ, ``'largest station damping $D$ (all
        five stations in proportion) [kN s/m]'``.
    """
    from ..reporting import stations_text

    b = load_params(base)
    out = []
    for name, sym, unit, vals in (("stiffness", "k", "kN/m", b.k), ("damping", "D", "kN s/m", b.D)):
        on = stations_text([i for i, v in enumerate(vals) if v != 0], len(vals))
        uneven = len({v for v in vals if v != 0}) > 1
        out.append(f"{'largest station ' if uneven else ''}{name} ${sym}$ "
                   f"({on}{' in proportion' if uneven else ''}) [{unit}]")
    return out[0], out[1]


def log_ticks(ax) -> None:
    """Readable ticks on a map's log axes: 1, 2, 3, 5 times powers of ten, plain numbers, no
    minor labels (needs matplotlib, the ``book`` extra).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes with logarithmic x and y.
    """
    from matplotlib.ticker import LogLocator, NullFormatter, StrMethodFormatter

    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 5.0)))
        axis.set_major_formatter(StrMethodFormatter("{x:g}"))
        axis.set_minor_formatter(NullFormatter())
    ax.tick_params(labelsize=8)


def draw_map(ax, m: DesignMap, design: tuple[float, float], article: tuple | None = None,
             title: str = "", z=None, vmin: float = 0.0, vmax: float | None = None,
             cmap: str = "viridis", levels=(10, 20, 30, 50, 80), fmt: str = "%g",
             labels: tuple[str, str] | None = None):
    """Draw a design map on log axes (needs matplotlib, the ``book`` extra).

    Cells coloured by their value; censored cells distinct: grey where not reached up to
    ``v_max``, dark red where at or below ``v_min`` (legend entries for those present).
    The design point is a red star, the article's point (if given) a white circle.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    m : DesignMap
        The map.
    design : (k, D)
        The build's design point [N/m, N s/m].
    article : (k, D), optional
        The article's design point where it belongs on this map (:func:`article_point_on_map`).
    title : str
        Panel title.
    z : ndarray (n_D, n_k), optional
        Values to colour instead of the speed [km/h] (e.g. a peak [g]); then no cell is drawn
        as censored.
    vmin, vmax : float or None
        Colour range (default 0 to the map's ``v_max`` in km/h; with ``z``, None: the values'
        range).
    cmap : str
        Colour map.
    levels : sequence of float
        Contour levels (those inside the values' range are drawn).
    fmt : str
        Contour label format.
    labels : (str, str), optional
        Axis labels (default :func:`axis_labels` of the map's base set is the caller's to pass;
        without it, generic labels).

    Returns
    -------
    matplotlib.collections.QuadMesh
        The coloured cells (for a colour bar).
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    K, DD = np.meshgrid(m.k / 1e3, m.D / 1e3)
    _, flag = m.bound_and_flag()
    if z is None:
        z = np.where(flag == "", m.speed_kmh, np.nan)
        vmax = m.settings["v_max"] * 3.6 if vmax is None else vmax
    else:
        flag = np.full(flag.shape, "")
    pc = ax.pcolormesh(K, DD, np.ma.masked_invalid(z), shading="nearest", cmap=cmap, vmin=vmin,
                       vmax=vmax)
    handles = []
    for fl, colour, text in (
            ("above", "0.72", f"not reached up to {m.settings['v_max'] * 3.6:g} km/h"),
            ("below", "#7a0019", f"at or below {m.settings['v_min'] * 3.6:g} km/h")):
        cells = flag == fl
        if cells.any():
            ax.pcolormesh(K, DD, np.ma.masked_where(~cells, np.ones(z.shape)), shading="nearest",
                          cmap=ListedColormap([colour]))
            handles.append(Patch(facecolor=colour, label=text))
    zf = np.ma.masked_invalid(z)
    lv = [v for v in levels if zf.count() and zf.min() < v < zf.max()]
    if lv:
        cs = ax.contour(K, DD, zf, levels=lv, colors="w", linewidths=0.7)
        ax.clabel(cs, fmt=fmt, fontsize=7)
    same = article is not None and tuple(article) == tuple(design)
    handles.append(ax.plot(design[0] / 1e3, design[1] / 1e3, "r*", ms=12, mec="k",
                           label="design point (this set" + (", the article's)" if same else ")")
                           )[0])
    if article is not None and not same:
        handles.append(ax.plot(article[0] / 1e3, article[1] / 1e3, "o", mfc="w", mec="k", ms=7,
                               label="the article's design point")[0])
    ax.set_xscale("log")
    ax.set_yscale("log")
    log_ticks(ax)
    xl, yl = labels or ("stiffness $k$ [kN/m]", "damping $D$ [kN s/m]")
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    ax.set_title(title, fontsize=9)
    ax.legend(handles=handles, loc="lower left", fontsize=7, framealpha=0.85)
    return pc


def map_words(m: DesignMap, point: tuple[float, float], what: str = "the limit") -> dict:
    """The sentences of a speed map about a point, from :mod:`trackmodel.reporting`'s
    design-map words.

    Parameters
    ----------
    m : DesignMap
        A map.
    point : (k, D)
        The design point [N/m, N s/m].
    what : str
        What the map's search reaches (for the censored count).

    Returns
    -------
    dict
        ``{"k": trend over k, "D": trend over D, "dominant": which matters more, "censored":
        the censored cells}`` (str each).
    """
    from .. import reporting as rp

    s = map_slices(m, point)
    _, flag = m.bound_and_flag()
    return {"k": rp.trend_text(m.k / 1e3, s["along_k"], "k", "kN/m"),
            "D": rp.trend_text(m.D / 1e3, s["along_D"], "D", "kN s/m", axis_digits=1),
            "dominant": rp.dominant_text(s["along_k"], s["along_D"], m.k[-1] / m.k[0],
                                         m.D[-1] / m.D[0]),
            "censored": rp.censored_cells_text(m.found.size, int((flag == "above").sum()),
                                               int((flag == "below").sum()),
                                               m.settings["v_max"] * 3.6,
                                               m.settings["v_min"] * 3.6, what)}


def contact_comparison(contact: DesignMap, linear: DesignMap) -> dict:
    """The contact map against the linear map at the same grid points.

    Parameters
    ----------
    contact, linear : DesignMap
        Maps over the same grid.

    Returns
    -------
    dict
        ``diff_kmh`` (n_D, n_k): contact minus linear where both found the speed inside their
        searches, NaN elsewhere [km/h]; ``only_contact``: the contact model's speeds
        (:class:`~trackmodel.censored.Censored`, km/h) where only it reaches the limit;
        ``n_only_linear``; ``n_low``: points both reach, at least one already at its lowest
        speed searched; ``n``: points.
    """
    ce, le = contact.found & contact.below_at_v_min, linear.found & linear.below_at_v_min
    diff = np.where(ce & le, contact.speed_kmh - linear.speed_kmh, np.nan)
    only = [contact.cell(i, j).scaled(3.6) for i, j in zip(*np.nonzero(contact.found &
                                                                      ~linear.found))]
    return {"diff_kmh": diff, "only_contact": only,
            "n_only_linear": int((linear.found & ~contact.found).sum()),
            "n_low": int((contact.found & linear.found & ~(ce & le)).sum()),
            "n": int(diff.size)}


def contact_frame(contact: DesignMap, linear: DesignMap):
    """The contact and linear maps at the same grid points, side by side (the page's data
    file): ``contact_kmh``, ``contact_found``, ``contact_below_at_v_min``, ``contact_bound_kmh``,
    ``contact_censored``, ``linear_kmh``, ``linear_found``, ``difference_kmh`` (contact minus
    linear where both found the speed inside their searches, else empty), ``linear_bound_kmh``,
    ``linear_censored`` [km/h].

    Parameters
    ----------
    contact, linear : DesignMap
        Maps over the same grid.

    Returns
    -------
    pandas.DataFrame
    """
    cdf = contact.to_frame().rename(columns=lambda c: c if c[0] in "kD" else f"contact_{c}")
    cdf = cdf.rename(columns={"contact_speed_kmh": "contact_kmh"})
    ldf = linear.to_frame()
    cdf["linear_kmh"], cdf["linear_found"] = ldf.speed_kmh, ldf.found
    cdf["difference_kmh"] = contact_comparison(contact, linear)["diff_kmh"].ravel()
    cdf["linear_bound_kmh"], cdf["linear_censored"] = ldf.bound_kmh, ldf.censored
    return cdf


def draw_contact_panels(axs, linear: DesignMap, contact: DesignMap, design: tuple,
                        article: tuple | None = None, labels: tuple | None = None) -> list:
    """The page's three contact-map panels: the linear map, the contact map and their difference,
    each cell's value written in it (needs matplotlib).

    Parameters
    ----------
    axs : sequence of 3 matplotlib.axes.Axes
        Where to draw.
    linear, contact : DesignMap
        Maps over the same grid.
    design, article : (k, D)
        Points as :func:`draw_map` [N/m, N s/m].
    labels : (str, str), optional
        Axis labels.

    Returns
    -------
    list
        The three coloured meshes (for colour bars).
    """
    diff = contact_comparison(contact, linear)["diff_kmh"]
    lim = max(float(np.nanmax(np.abs(diff))), 0.1) if np.isfinite(diff).any() else 1.0
    out = []
    for ax, m, z, title in zip(axs, (linear, contact, contact), (None, None, diff),
                               ("linear model", "contact model", "contact minus linear [km/h]")):
        extra = {} if z is None else dict(vmin=-lim, vmax=lim, cmap="RdBu_r")
        out.append(draw_map(ax, m, design, article, title, z=z, labels=labels, **extra))
        for (i, j), v in np.ndenumerate(m.speed_kmh if z is None else z):
            txt = "–" if not np.isfinite(v) else (f"{v:+.1f}" if z is not None else f"{v:.0f}")
            ax.text(m.k[j] / 1e3, m.D[i] / 1e3, txt, ha="center", va="center", fontsize=6)
    return out


def map_summary(maps: dict, contact: DesignMap) -> dict:
    """The page's ``metrics.json``: design-point speeds (strict-JSON censored values, km/h),
    grid and counts, the models, the best hill cell.

    Parameters
    ----------
    maps : dict
        ``{"hill": .., "terrain": .., "ride": ..}`` maps of :func:`design_map` with a design point.
    contact : DesignMap
        The contact-model map.

    Returns
    -------
    dict
    """
    h = maps["hill"]
    out = {f"{n}_design_point_kmh": m.design["speed"].scaled(3.6).to_json()
           for n, m in maps.items()}
    out.update({f"{n}_found_points": int(m.found.sum()) for n, m in maps.items()})
    out.update(contact_map_grid=[int(contact.D.size), int(contact.k.size)],
               contact_found_points=int(contact.found.sum()),
               models={**{n: map_model(m) for n, m in maps.items()},
                       "hill_contact": map_model(contact)},
               grid=[int(h.D.size), int(h.k.size)], k_range_N_per_m=[h.k[0], h.k[-1]],
               D_range_Ns_per_m=[h.D[0], h.D[-1]],
               design_point={"k": h.design["k"], "D": h.design["D"]}, workers=1)
    best = None
    if h.found.any():
        i, j = np.unravel_index(np.nanargmax(np.where(h.found, h.speed_mps, -1)), h.found.shape)
        best = {"k": h.k[j], "D": h.D[i], "speed_kmh": h.speed_kmh[i, j]}
    out["hill_best_on_grid"] = best
    return out
