"""AMCP page words: which vehicle the comparison with the article's AMCP model uses, what the
station layout and the offset do to the peaks, which set Table 3 uses, and the page's conclusion.
"""
from __future__ import annotations

__all__ = ["PEAK_RESOLUTION_PCT", "amcp_vehicle_text", "amcp_layout_text", "amcp_offset_text",
           "table3_which_text", "article_set_note", "amcp_conclusion_text"]


def amcp_vehicle_text(build_name: str, article: bool) -> str:
    """Which vehicle the AMCP page runs, and why.

    Parameters
    ----------
    build_name : str
        The build's parameter set.
    article : bool
        The build's set is the article's vehicle (the reference set).

    Returns
    -------
    str
        For the article's vehicle: the identified set on its fitted hill, with Table 3; for
        another: that set against its AMCP-style model on the book's hill, without the
        article's verdicts.
    """
    if article:
        return (f"this build's set, `{build_name}`, is the article's vehicle, so the page runs the "
                "**identified** set (fitted to the article's Table 1, see the {ref}"
                "`identification page <identification-page>`) on the hill geometry it was fitted "
                "with ($\\beta = 45^\\circ$), and the reference set beside it for Table 3.")
    return (f"this build's set, `{build_name}`, is not the article's vehicle, so the page runs "
            "the AMCP-style model **of that set** against ours (TOSAN) on the book's hill: the "
            "check a user of this vehicle can make. The article's Table 3 belongs to its own "
            "vehicle: its printed values and verdicts are not shown for this set; the sections "
            "on the article's printed table and numerics stay with the article's vehicle and "
            "say so.")

PEAK_RESOLUTION_PCT = 2e-3
"""Gap of two peaks [%] below which the AMCP page calls it the peak search's resolution (the
peaks are interpolated between 1 ms grid points; about 1e-3 %)."""


def amcp_layout_text(symmetric: bool, peak_gap_pct: float, history_gap: float,
                     pitch_gap_pct: float, theta_max_rad: float) -> str:
    """How closely the AMCP-style model follows TOSAN, and the two candidate reasons.

    Parameters
    ----------
    symmetric : bool
        Stations symmetric about the centroid with equal springs.
    peak_gap_pct : float
        Largest gap of the hull acceleration extrema [%].
    history_gap : float
        Largest gap of the hull acceleration histories over TOSAN's peak [-].
    pitch_gap_pct : float
        Largest gap of the pitch outputs' extrema [%].
    theta_max_rad : float
        Largest pitch angle [rad].

    Returns
    -------
    str
    """
    hist = (f"the time histories agree to {history_gap:.1e} of the peak, the integration "
            "tolerance" if history_gap < 1e-7 else
            f"the time histories differ by up to {history_gap:.1e} of the peak")
    agree = (f"agree to within {peak_gap_pct:.1e} % (the resolution of the peak search "
             f"between grid points; {hist})" if peak_gap_pct <= PEAK_RESOLUTION_PCT else
             f"differ by up to {peak_gap_pct:.1e} % ({hist})")
    head = (f"With the gravity handled correctly the hull acceleration peaks of the two models "
            f"{agree}, and the pitch outputs by {pitch_gap_pct:.2g} % at most. ")
    size = (f"the largest pitch angle here is {theta_max_rad:.3f} rad, and the exact geometry "
            "differs from the linear one by terms of relative order theta^2/2 = "
            f"{100 * theta_max_rad ** 2 / 2:.2g} %")
    if symmetric:
        return head + ("Two explanations are possible. The layout: the stations of this set are "
                       "symmetric about the centroid with equal springs, so the bounce equations "
                       "close on symmetric station pairs (the exact geometry enters the five "
                       "springs through the sine of the pitch angle with lever arms that sum to "
                       f"zero). The size of the motion: {size}. The test between them: the same "
                       "comparison with the centroid moved 0.25 m back, which breaks the "
                       "symmetry:")
    return head + ("The layout of this set is not symmetric (stations symmetric about the "
                   "centroid, with equal springs), so the exact geometry can act on the bounce; "
                   f"how much depends on the size of the motion: {size}. The same comparison "
                   "with the centroid moved 0.25 m further back shows how the gap changes with "
                   "the layout:")


def amcp_offset_text(symmetric: bool, history_gap: float, offset_history_gap: float,
                     offset_peak_gap_pct: float, article: bool) -> str:
    """What moving the centroid 0.25 m back does to the AMCP/TOSAN gap.

    Parameters
    ----------
    symmetric : bool
        The set's own layout is symmetric.
    history_gap, offset_history_gap : float
        Largest gap of the hull acceleration histories over the peak, own layout and centroid
        moved [-].
    offset_peak_gap_pct : float
        Largest gap of the extrema with the centroid moved [%].
    article : bool
        The article's vehicle (then the gap is set beside Table 3's 0.3-2 %).

    Returns
    -------
    str
    """
    ratio = offset_history_gap / max(history_gap, 1e-300)
    own = "the symmetric stations" if symmetric else "the set's own stations"
    txt = ("The peaks are a coarse measure here (their search resolves about 1e-3 %); the time "
           "histories are finer. The largest gap between the two hull accelerations, over the "
           f"peak: {history_gap:.1e} with {own}, {offset_history_gap:.1e} with the centroid "
           f"0.25 m back, {ratio:.1e} times more; on the peaks, {offset_peak_gap_pct:.2g} %. ")
    if symmetric and ratio > 100:
        txt += ("So the symmetric layout is what makes the two models agree to the integration "
                "tolerance: with "
                "it the exact geometry cannot act on the bounce at all. Without it the geometry "
                "does act, but only through the small pitch angle.")
    elif symmetric:
        txt += ("Breaking the symmetry does not open the gap, so the agreement is not due to the "
                "layout but to the small pitch angle.")
    else:
        txt += ("Moving the centroid " + ("opens the gap by more than a factor of 100."
                                          if ratio > 100 else
                                          "changes the gap by less than a factor of 100."))
    if article:
        g = offset_peak_gap_pct
        word = ("far less than" if g < 0.1 else "less than" if g < 0.3 else
                "as much as" if g <= 2.0 else "more than")
        txt += f" In both layouts the peaks differ by {word} the 0.3 % to 2 % of Table 3."
    return txt


def table3_which_text(set_name: str, article: bool) -> str:
    """Which sets the rebuilt Table 3 shows.

    Parameters
    ----------
    set_name : str
        The set the page runs.
    article : bool
        The article's vehicle.

    Returns
    -------
    str
    """
    if article:
        return ("the identified set, and below it the reference set on its own hill geometry "
                "($x_3 = 0.375$ m), each beside the article's printed values.")
    return (f"the set `{set_name}`, AMCP-style against TOSAN at the article's two speeds; the "
            "article's printed values belong to its own vehicle and are not set beside it.")


def article_set_note(article_set: str, build_name: str, article: bool) -> str:
    """A section that stays with the article's vehicle, naming the build's set.

    Parameters
    ----------
    article_set : str
        The set the section runs (e.g. ``'identified'``).
    build_name : str
        The build's set.
    article : bool
        The build's set is the article's vehicle.

    Returns
    -------
    str
    """
    if article:
        return f"(The `{article_set}` set on its hill.)"
    return (f"This section is about the article's own numbers, so it runs the `{article_set}` "
            f"set (the article's vehicle) whatever the build (this build: `{build_name}`).")


def amcp_conclusion_text(set_name: str, article: bool, symmetric: bool, own_gap_pct: float,
                         offset_gap_pct: float, double_g_pct: float,
                         numerics_pct: tuple[float, float, float]) -> str:
    """The AMCP page's conclusions, as Markdown bullets.

    Parameters
    ----------
    set_name : str
        The set the page runs.
    article : bool
        The article's vehicle (then Table 3 and the article's numerics are judged).
    symmetric : bool
        The set's layout is symmetric.
    own_gap_pct, offset_gap_pct : float
        Largest gap of the hull acceleration extrema, own layout and centroid moved [%].
    double_g_pct : float
        Largest gap of the extrema with the weight counted twice [%].
    numerics_pct : (float, float, float)
        The article vehicle's peak changes [%] with output sampling every 5 and 10 ms and with
        1 ms rectangular pulses (magnitudes).

    Returns
    -------
    str
    """
    layout = "symmetric layout" if symmetric else "its own layout"
    first = (f"* The physical differences an AMCP-style model adds -- absolute coordinates, "
             f"gravity with its preload, exact pitch geometry -- change the hull acceleration "
             f"peaks of `{set_name}` by at most {own_gap_pct:.1e} % ({layout}) or "
             f"{offset_gap_pct:.2g} % (a centroid 0.25 m further back).")
    grav = (f"* The gravity error, if it were left in, would be visible at once: up to "
            f"{double_g_pct:.1f} % on the acceleration peaks (blue curves) and a whole static "
            "sag on the displacement.")
    if not article:
        return (first + " This compares the linear model with an independent nonlinear model "
                "of this vehicle; the article's Table 3 (0.3 % to 2 %) belongs to the article's "
                "vehicle and is not a measure for it.\n" + grav)
    s5, s10, z1 = numerics_pct
    first += (f" They {'cannot' if offset_gap_pct < 0.3 else 'can'} produce the 0.3 % to 2 % of "
              f"Table 3. Output sampling every 5-10 ms, or rectangular pulses of a millisecond, "
              f"give differences of {s5:.1f} % to {s10:.1f} % and {z1:.1f} % respectively: the "
              "article's numerics, not a second model, are the simplest explanation (its "
              "unspecified \"innovation in the way of calculation of spring and damper forces\" "
              "or another set of parameters in its AMCP model remain possible).")
    return (first + "\n" + grav + "\n* Our TOSAN numbers for Table 3 differ from the article's "
            "because the parameters are not published: the identified set is fitted to Table 1 "
            "only, and Table 3 is a held-out prediction of it (see the {ref}`identification page "
            "<identification-page>`).")
