"""Comparison words computed from numbers: what the book's prose says about a vehicle or a result.

Every comparison word of the book ("within 6 %", "smaller in magnitude", "below 4 g",
"contradicted") is produced here from the numbers it describes, so that a page built for another
vehicle, another speed or another build cannot state what its own numbers do not show.

The words are written in topic modules and imported here, so that ``trackmodel.reporting.<name>``
is the one address of each (the conventions of a relative difference are in
:mod:`trackmodel.reporting.compare`):

- :mod:`trackmodel.reporting.numbers` - numbers, counts, station lists, ranges, speeds and Markdown
  tables as a page writes them
- :mod:`trackmodel.reporting.compare` - relative differences against the article's printed numbers,
  "within N %", reproduced or not
- :mod:`trackmodel.reporting.intervals` - quantile intervals over the priors, the claims judged on
  them, the sample's convergence
- :mod:`trackmodel.reporting.censoring` - censored values in words, critical speeds and the claim "V
  is safe" judged on them
- :mod:`trackmodel.reporting.ride` - the ride-quality page: modes, the driver's seat, the driver's
  peak, the speed limits
- :mod:`trackmodel.reporting.contact_validity` - the validity and contact pages: the lift-off onset,
  unloading, bump stops, the models' critical speeds, the crossing figures
- :mod:`trackmodel.reporting.amcp` - the AMCP page: the vehicle, the station layout and offset,
  Table 3 and the conclusion
- :mod:`trackmodel.reporting.design_maps` - the design-maps page: the design point, the grid,
  trends, the dominant parameter, censored cells
- :mod:`trackmodel.reporting.results` - the results page: wheel checks, the vehicle beside the
  reference set, the scorecard, the glued clauses
- :mod:`trackmodel.reporting.uncertainty` - the uncertainty page: the set and its priors, quantile
  cells, the Sobol censoring, settling
- :mod:`trackmodel.reporting.vehicle` - the model pages' vehicle words: damping, modes, overdamped
  stations, spacing, nodes, notches
- :mod:`trackmodel.reporting.response` - the model pages' response words: the hill's knots,
  overshoots, settling, lift-off, g limits
- :mod:`trackmodel.reporting.terrain` - the random-terrain page: road classes, seeds, the spectral
  route, lift-off against 6 W
- :mod:`trackmodel.reporting.lift_off` - the validity page's lift-off claims: onset positions, the
  fine search, windows, dampers switched off
- :mod:`trackmodel.reporting.paired` - paired contact-against-linear changes over the draws,
  censored draws counted, the lift-off floor
- :mod:`trackmodel.reporting.uq_limits` - the uncertainty page's contact study with assumed damper
  limits and rebound stops
- :mod:`trackmodel.reporting.unknowns` - what the pages leave open: the Sobol ranks, the discrete
  alternatives, the envelope over radii
- :mod:`trackmodel.reporting.assumed_limits` - damper force limits and rebound stops: which a set
  defines, the assumed variants and what each changes, the assumptions that remain

Private helpers shared by several topic modules are in ``trackmodel.reporting._common``.
``QUANTITIES`` (not in ``__all__``) and the private ``_lift_order`` are imported too, for
the pages and tests that use them at this address.
"""
from .numbers import (
    speed_text, markdown_table, count_word, stations_text, damper_stations, range_text, same_word)
from .compare import (
    REPRODUCED_PCT, pct_diff, pct_range, worst_pct, within_text, reproduced, size_word, limit_word,
    compare_printed, diffs_of, model_gap, crit_text, change_range, steps_along, holds_word,
    reproduced_verdict, safe_word, QUANTITIES as QUANTITIES)
from .intervals import (
    interval_text, claim_verdict, position_word, kmh_text, quantity_text, interval_brackets,
    last_doubling_change, claim_text, uq_key, table_intervals, overlap_word, end_gap_fraction,
    interval_pct_range, interval_pcts, interval_reproduced)
from .censoring import (
    censored_text, censored_interval_text, censored_of, reached_text, critical_speed_text, safe_verdict,
    safe_claim_text, uq_interval_text, uq_brackets)
from .ride import (
    origin_text, key_origin_text, ride_modes_text, band_text, hop_weighting_text, seat_text, times_text,
    driver_peak_text, vdv_ratio_text, lift_off_runs_text, shaded_text, road_limits_text)
from .contact_validity import (
    set_stops_text, more_terms_text, contact_terms_text, contact_model_terms_text, model_text,
    switches_text,
    contact_effects_text, onset_text,
    article_speeds_text, onset_span_text,
    unloading_text, rest_text, bump_stop_text, offaxis_text, tensile_text, critical_pair_text,
    count_text, crossing_switches_text, crossing_look_text, landing_look_text, accel_look_text,
    compare_phrase, peak_pair_text)
from .amcp import (
    PEAK_RESOLUTION_PCT, amcp_vehicle_text, amcp_layout_text, amcp_offset_text, table3_which_text,
    article_set_note, amcp_conclusion_text)
from .design_maps import (
    TREND_TOL, DOMINANT_RATIO, station_values_text, design_point_text, design_speeds_text,
    article_point_text, grid_text, trend_text, dominant_text, censored_cells_text, design_lift_off_text,
    contact_search_text, model_difference_text)
from .results import (
    wheels_text, lift_off_on_text, parameter_differences, beside_reference_text, SCORECARD_HEADER,
    scorecard_rows, runs_lift_text, road_matters_text, SCORECARD_LEAD, scorecard_markdown,
    is_sourced_build, build_set_words, lift_validity_clause, track_pull_clause, unmatched_columns_text,
    lift_numbers_clause, contact_trends_text, priors_4g_clause, numerics_text, envelope_radii_clause)
from .uncertainty import (
    uq_priors_choice, uq_fixed_text, uq_factors_inside, uq_reference_position, uq_lift_off_text,
    uq_quantile_cell, uq_interval_cell, SOBOL_MOSTLY_CENSORED, sobol_censored_text,
    uq_article_speed_text, uq_contact_counts_text, uq_settled_text, uq_contact_settled_text)
from .vehicle import (
    DAMPING_LIGHT, DAMPING_HEAVY, damping_word, damping_thresholds_text, modes_text, overdamped_text,
    stiffness_ratio_text, spacing_text, node_text, wheel_hop_text, set_features_text,
    printed_effects_text, dampers_clause, mode_shapes_text, notch_frequencies, notches_text)
from .response import (
    knot_event_text, overshoots, settling_text, lift_off_text, step_kick_text, HILL_KNOTS,
    wheel_follow_text, after_text, limits_text, contact_text)
from .terrain import (
    road_classes_text, seed_range_text, seed_scatter_text, interpolation_text, lift_first_text,
    band_trend_text, _lift_order as _lift_order)
from .lift_off import (
    block_position_word, onset_where_text, onset_positions_text, fine_sweep_text, lift_windows,
    lift_windows_text, censored_order, damper_off_text, unloading_shares_text, dampers_windows_text,
    is_at_rest, onset_source_text, searched_onsets_text, bracket_text, onset_cell_text, rest_sets_text,
    lift_off_rest_words)
from .paired import (
    ONE_PCT, paired_counts, paired_change_cell, paired_change_clause, paired_change_text,
    uq_model_vs_unknowns_text,
    uq_lift_floor_text, uq_contact_paired_text, floor_note_text, uq_lift_rest_text)
from .unknowns import (
    SOBOL_RANKS, sobol_rank_line, uq_quantity_label, alternative_move, uq_alternative_text,
    envelope_radius_verdict, envelope_radius_text)
from .assumed_limits import (
    limit_variant_label, limit_assumptions, limits_assumed_text, limits_basis_text, limit_change_text,
    limits_unchanged_clause, limits_range_text, remaining_assumptions_text, limits_claim_text)
from .uq_limits import (
    uq_limits_assumed_text, uq_limits_bases_text, uq_end_change_cell, uq_limits_change_text,
    uq_limits_sobol_text)

__all__ = ["REPRODUCED_PCT", "pct_diff", "pct_range", "worst_pct", "within_text", "reproduced", "size_word",
           "limit_word", "compare_printed", "speed_text", "diffs_of", "model_gap", "crit_text",
           "change_range", "steps_along", "holds_word", "reproduced_verdict", "safe_word", "interval_text",
           "claim_verdict", "position_word", "kmh_text", "quantity_text", "interval_brackets",
           "last_doubling_change", "claim_text", "uq_key", "table_intervals", "overlap_word",
           "end_gap_fraction", "interval_pct_range", "interval_pcts", "interval_reproduced", "censored_text",
           "censored_interval_text", "origin_text", "key_origin_text", "ride_modes_text", "band_text",
           "hop_weighting_text", "seat_text", "times_text", "driver_peak_text", "vdv_ratio_text",
           "lift_off_runs_text", "shaded_text", "road_limits_text", "PEAK_RESOLUTION_PCT",
           "amcp_vehicle_text", "amcp_layout_text", "amcp_offset_text", "table3_which_text",
           "article_set_note", "amcp_conclusion_text", "set_stops_text", "contact_effects_text",
           "onset_text", "article_speeds_text", "onset_span_text", "unloading_text", "rest_text",
           "bump_stop_text", "offaxis_text", "tensile_text", "critical_pair_text", "count_text", "TREND_TOL",
           "DOMINANT_RATIO", "station_values_text", "design_point_text", "design_speeds_text",
           "article_point_text", "grid_text", "trend_text", "dominant_text", "censored_cells_text",
           "design_lift_off_text", "contact_search_text", "model_difference_text", "censored_of",
           "reached_text", "critical_speed_text", "safe_verdict", "safe_claim_text", "uq_interval_text",
           "wheels_text", "lift_off_on_text", "markdown_table", "parameter_differences",
           "beside_reference_text", "SCORECARD_HEADER", "scorecard_rows", "runs_lift_text",
           "road_matters_text", "SCORECARD_LEAD", "scorecard_markdown", "uq_brackets", "uq_priors_choice",
           "uq_fixed_text", "uq_factors_inside", "uq_reference_position", "uq_lift_off_text",
           "uq_quantile_cell", "uq_interval_cell", "DAMPING_LIGHT", "DAMPING_HEAVY", "count_word",
           "damping_word", "damping_thresholds_text", "stations_text", "damper_stations", "range_text",
           "modes_text", "overdamped_text", "stiffness_ratio_text", "knot_event_text", "overshoots",
           "settling_text", "spacing_text", "node_text", "wheel_hop_text", "same_word", "set_features_text",
           "printed_effects_text", "lift_off_text", "dampers_clause", "step_kick_text", "HILL_KNOTS",
           "wheel_follow_text", "mode_shapes_text", "notch_frequencies", "notches_text", "after_text",
           "limits_text", "contact_text", "road_classes_text", "seed_range_text", "seed_scatter_text",
           "interpolation_text", "lift_first_text", "band_trend_text", "crossing_switches_text",
           "compare_phrase", "peak_pair_text",
           "crossing_look_text", "landing_look_text", "accel_look_text", "is_sourced_build",
           "build_set_words", "lift_validity_clause", "track_pull_clause", "unmatched_columns_text",
           "lift_numbers_clause", "contact_trends_text", "priors_4g_clause", "numerics_text",
           "SOBOL_MOSTLY_CENSORED", "sobol_censored_text", "uq_article_speed_text", "uq_contact_counts_text",
           "uq_settled_text", "uq_contact_settled_text", "block_position_word", "onset_where_text",
           "onset_positions_text", "ONE_PCT", "fine_sweep_text", "lift_windows", "lift_windows_text",
           "censored_order", "damper_off_text", "unloading_shares_text", "paired_counts",
           "paired_change_cell", "paired_change_clause", "paired_change_text",
           "uq_model_vs_unknowns_text", "uq_lift_floor_text",
           "uq_contact_paired_text", "floor_note_text", "uq_lift_rest_text", "dampers_windows_text",
           "is_at_rest", "onset_source_text", "searched_onsets_text", "bracket_text", "onset_cell_text",
           "rest_sets_text", "lift_off_rest_words",
           "SOBOL_RANKS",
           "sobol_rank_line", "uq_quantity_label", "alternative_move", "uq_alternative_text",
           "envelope_radius_verdict", "envelope_radius_text", "envelope_radii_clause",
           "limit_variant_label", "limit_assumptions", "limits_assumed_text", "limits_basis_text",
           "limit_change_text", "limits_unchanged_clause", "limits_range_text",
           "remaining_assumptions_text", "limits_claim_text", "contact_terms_text", "switches_text",
           "more_terms_text", "contact_model_terms_text", "model_text",
           "uq_limits_assumed_text", "uq_limits_bases_text", "uq_end_change_cell",
           "uq_limits_change_text", "uq_limits_sobol_text"]
