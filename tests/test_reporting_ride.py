"""The ride-quality page's wording functions (reporting, section 'vehicle ride words'): every
branch, with expected sentences worked by hand from the inputs."""
import pytest

from trackmodel import reporting as rp
from trackmodel.censored import above, below, exact


def test_origin_text_every_branch():
    assert rp.origin_text({"M_o": "file", "k": "file"}, "m113.toml") == (
        "Every value comes from m113.toml.")
    assert rp.origin_text({"M_o": "reference"}, "x.toml") == (
        "No value comes from x.toml: every value is the reference set's.")
    o = {"M_o": "file", "J_o": "reference", "k": "file", "L": "reference"}
    assert rp.origin_text(o, "mine.toml") == (
        "2 of the 4 values come from mine.toml (M_o and k); the other 2 are the reference "
        "set's (origin \"reference\").")
    assert rp.origin_text({"M_o": "file", "k": "reference"}, "a.toml") == (
        "1 of the 2 values comes from a.toml (M_o); the other one is the reference set's "
        "(origin \"reference\").")


def test_key_origin_text():
    assert rp.key_origin_text("file", "m113.toml") == "given in m113.toml"
    assert rp.key_origin_text("reference", "mine.toml") == (
        "the reference set's value, as mine.toml does not give it")
    with pytest.raises(ValueError, match="origin: got 'x'"):
        rp.key_origin_text("x", "a.toml")


def test_ride_modes_text_groups_the_wheel_hop_modes():
    # the reference set: pitch 1.18, bounce 1.99, three hop modes at 29.67 Hz
    assert rp.ride_modes_text(["pitch", "bounce", "wheel hop", "wheel hop", "wheel hop"],
                              [1.1819, 1.9923, 29.673, 29.6736, 29.6753]) == (
        "pitch 1.2 Hz, bounce 2.0 Hz, wheel hop 29.7 Hz")
    # the m113: hop modes from 29.22 to 29.34 Hz print as a range
    assert rp.ride_modes_text(["pitch", "bounce", "wheel hop", "wheel hop"],
                              [1.207, 2.3999, 29.222, 29.344]) == (
        "pitch 1.2 Hz, bounce 2.4 Hz, wheel hop 29.2-29.3 Hz")
    assert rp.ride_modes_text([], []) == "no oscillating mode"


def test_band_text_every_branch():
    band = "the 4-8 Hz band both criteria weight most"
    assert rp.band_text({"pitch": 1.2, "bounce": 2.0}) == f"the hull modes fall below {band}"
    assert rp.band_text({"pitch": 5.0, "bounce": 6.0}) == f"the hull modes fall inside {band}"
    assert rp.band_text({"bounce": 9.0}) == f"the bounce mode falls above {band}"
    assert rp.band_text({"pitch": 3.0, "bounce": 4.5}) == (
        f"pitch falls below and bounce inside {band}")
    assert rp.band_text({}) == "no hull mode oscillates"
    assert rp.band_text({"pitch": 1.0}, lo=0.5, hi=2) == (
        "the pitch mode falls inside the 0.5-2 Hz band both criteria weight most")


@pytest.mark.parametrize("wk, ap, words", [
    (0.408, 0.0282, ("attenuated", "41", "strongly attenuated", "2.8")),
    (0.95, 0.6, ("not attenuated", "95", "slightly attenuated", "60")),
])
def test_hop_weighting_text(wk, ap, words):
    w1, p1, w2, p2 = words
    assert rp.hop_weighting_text(29.67, wk, ap) == (
        f"wheel hop (29.7 Hz) is {w1} by W_k (to {p1} % of its peak gain) and {w2} by the "
        f"absorbed power (to {p2} % of its peak)")


def test_seat_text():
    assert rp.seat_text(1.5) == "1.5 m ahead of the centroid"
    assert rp.seat_text(2.006) == "2.006 m ahead of the centroid"
    assert rp.seat_text(-0.3) == "0.3 m behind the centroid"
    assert rp.seat_text(0.0001) == "at the centroid"


def test_times_text():
    assert rp.times_text([1.95, 1.93, 1.56]) == "about 1.9 times"     # 1.95 <= 1.25 * 1.56
    assert rp.times_text([2.0, 2.02, 1.98]) == "about twice"
    assert rp.times_text([47.4, 3.7]) == "3.7-47 times"
    assert rp.times_text([float("nan"), 3.0]) == "about 3.0 times"
    with pytest.raises(ValueError, match="ratios"):
        rp.times_text([float("nan")])


def test_driver_peak_text_every_branch():
    assert rp.driver_peak_text([2.0, 2.0], 1.5) == (
        "about twice the centroid's on the hill, as pitch adds to bounce ahead of the centroid")
    assert rp.driver_peak_text([1.3, 1.2], -0.5, "terrain") == (
        "about 1.2 times the centroid's on the terrain, as pitch adds to bounce behind the "
        "centroid")
    assert rp.driver_peak_text([0.8, 0.7], 1.0) == (
        "about 0.75 times the centroid's on the hill, as pitch partly cancels bounce at the seat")
    assert rp.driver_peak_text([0.6, 1.5], 1.0) == (
        "0.60-1.5 times the centroid's on the hill, as pitch adds to or cancels bounce "
        "depending on the speed")
    assert rp.driver_peak_text([1.0], 0.0) == (
        "the centroid's on the hill, the seat being at the centroid")


def test_vdv_ratio_text_every_branch():
    # the reference book's hill/terrain VDV ratios run from 47 (3 km/h) down to 3.7 (60 km/h)
    assert rp.vdv_ratio_text([47.4, 13.3, 3.7]) == "3.7-47 times the terrain's at the same speed"
    assert rp.vdv_ratio_text([12, 14]) == (
        "an order of magnitude or more above the terrain's at every speed (about 13 times)")
    assert rp.vdv_ratio_text([0.2, 0.5]) == "below the terrain's at every speed (0.20-0.50 times)"
    assert rp.vdv_ratio_text([0.5, 3]) == (
        "0.50-3.0 times the terrain's, above it at some speeds and below at others")
    with pytest.raises(ValueError):
        rp.vdv_ratio_text([])


def test_lift_off_runs_text_every_branch():
    tail = " (validity page): above those speeds the ride numbers are those of a model that " \
           "holds the wheels down."
    assert rp.lift_off_runs_text({"hill": exact(1.0555), "terrain": exact(19.31)}) == (
        "A wheel lifts off from 1.1 km/h on the hill and from 19.3 km/h on the terrain" + tail)
    assert rp.lift_off_runs_text({"hill": below(0.5), "terrain": above(60)}) == (
        "A wheel lifts off at or below 0.5 km/h (the lowest speed searched) on the hill; on the "
        "terrain no wheel lifts off (not reached up to 60 km/h) (validity page): above that "
        "speed the ride numbers are those of a model that holds the wheels down.")
    # the hill's geometry alone unloads a wheel at rest (the m113): exactly 0, not "from 0"
    assert rp.lift_off_runs_text({"hill": exact(0.0), "terrain": exact(19.31)}) == (
        "A wheel lifts off already at rest (0 km/h) on the hill and from 19.3 km/h on the "
        "terrain" + tail)
    assert rp.lift_off_runs_text({"hill": above(60), "terrain": above(60)}) == (
        "No wheel lifts off on the hill or the terrain (not reached up to 60 km/h): the linear "
        "model holds at every speed shown.")


def test_shaded_text_every_branch():
    assert rp.shaded_text({"hill": exact(1.06), "terrain": exact(19.31)}, 3.0) == (
        "on the hill that is every speed shown; on the terrain, the speeds above 19.3 km/h")
    assert rp.shaded_text({"hill": below(0.5), "terrain": above(60)}, 3.0) == (
        "on the hill that is every speed shown; on the terrain nothing is shaded: no wheel "
        "lifts off (not reached up to 60 km/h)")


def test_road_limits_text_the_reference_hill():
    # the reference book's hill: 2.5 g at 9.3 km/h, 3.2 g at 23.9, 6 W at 4.7, lift-off 1.1
    t = rp.road_limits_text("hill", exact(9.327), exact(23.88), exact(4.735), exact(1.0555))
    assert t == (
        "On the hill the driver reaches the NRMM 2.5 g obstacle limit at 9.3 km/h, below the "
        "speed at which the centroid reaches the article's 3.2 g (23.9 km/h): the article's "
        "criterion, taken at the centroid, passes speeds at which the driver exceeds the NRMM "
        "limit. The absorbed power over the crossing reaches 6 W at 4.7 km/h. All three speeds "
        "lie above the hill's lift-off speed, 1.1 km/h, so the linear model cannot confirm them.")


def test_road_limits_text_the_reference_terrain():
    # neither peak limit reached by 60 km/h; 6 W at 47.9 km/h, above the lift-off at 19.3
    t = rp.road_limits_text("terrain", above(60), above(60), exact(47.88), exact(19.31))
    assert t == (
        "On the terrain the driver stays below the NRMM 2.5 g obstacle limit (not reached up to "
        "60 km/h), and so does the centroid below the article's 3.2 g. The absorbed power over "
        "the crossing reaches 6 W at 47.9 km/h. That speed lies above the terrain's lift-off "
        "speed, 19.3 km/h, so the linear model cannot confirm it.")


def test_road_limits_text_other_branches():
    # the driver first, the centroid never; 6 W never; lift-off between the two reached speeds
    t = rp.road_limits_text("hill", exact(12.0), above(60), above(60), exact(20.0))
    assert t.startswith("On the hill the driver reaches the NRMM 2.5 g obstacle limit at 12.0 "
                        "km/h, while the centroid stays below the article's 3.2 g (not reached "
                        "up to 60 km/h): the article's criterion")
    assert "The absorbed power over the crossing stays below 6 W (not reached up to 60 km/h)." in t
    assert t.endswith("That speed lies at or below the hill's lift-off speed, 20.0 km/h, where "
                      "the linear model holds.")
    # the centroid first: the article's criterion is the stricter one; mixed lift-off relation
    t = rp.road_limits_text("hill", exact(30.0), exact(25.0), below(3.0), exact(10.0))
    assert ("reaches the NRMM 2.5 g obstacle limit at 30.0 km/h, at or above the speed at which "
            "the centroid reaches the article's 3.2 g (25.0 km/h): there the article's criterion "
            "is the stricter one.") in t
    assert "reaches 6 W at or below 3 km/h (the lowest speed searched)." in t
    assert t.endswith("2 of these 3 speeds lie above the hill's lift-off speed, 10.0 km/h, where "
                      "the linear model cannot confirm them.")
    # the driver never, the centroid does; no wheel lifts off
    t = rp.road_limits_text("terrain", above(60), exact(40.0), exact(50.0), above(60))
    assert ("stays below the NRMM 2.5 g obstacle limit (not reached up to 60 km/h), while the "
            "centroid reaches the article's 3.2 g at 40.0 km/h.") in t
    assert t.endswith("No wheel lifts off on the terrain (not reached up to 60 km/h): the linear "
                      "model holds at these speeds.")
    # nothing reached; a wheel lifts off at or below the lowest speed searched
    t = rp.road_limits_text("hill", above(60), above(60), above(60), below(0.5))
    assert t.endswith(" A wheel lifts off at or below 0.5 km/h (the lowest speed searched) "
                      "(validity page).")
    # both reached above the lift-off speed
    t = rp.road_limits_text("hill", exact(5.0), exact(8.0), above(60), exact(1.0))
    assert t.endswith("Both speeds lie above the hill's lift-off speed, 1.0 km/h, so the linear "
                      "model cannot confirm them.")
    t = rp.road_limits_text("hill", exact(5.0), exact(8.0), above(60), exact(9.0))
    assert t.endswith("Both speeds lie at or below the hill's lift-off speed, 9.0 km/h, where "
                      "the linear model holds.")
