"""The road grid (:mod:`trackmodel.roadgrid`) against hand-worked two-knot roads.

Stations at L = (2, 1, 0, -1, -2) m trail station 1 by d = (0, 1, 2, 3, 4) m.  At V = 8 m/s with
station 1 at x = 0 at t0 = 0.25 s, station i meets x [m] at 0.25 + (x + d_i)/8 s: a knot at
x = 0 at 0.25, 0.375, 0.5, 0.625, 0.75 s and one at x = 1 at 0.375, ..., 0.875 s.  On the grid
t_j = 0.04 j s these fall in the steps (t_j, t_j+1] j = 6, 9, 12, 15, 18 and 21 (0.25 in
(0.24, 0.28], 0.375 in (0.36, 0.40], ...).
"""
from __future__ import annotations

import numpy as np
import pytest

from trackmodel.roadgrid import GridKnots, RoadGrid, knot_corners, knot_times, \
    segment_slopes, station_offsets

L = (2.0, 1.0, 0.0, -1.0, -2.0)
V = np.array([8.0])
T = 0.04 * np.arange(40)
STEP = {0.25: 6, 0.375: 9, 0.5: 12, 0.625: 15, 0.75: 18, 0.875: 21}


def _corners(x, z):
    TK = knot_times(np.array(x), station_offsets(L), V, t0=0.25)
    ZK = np.broadcast_to(np.array(z), (5, len(x)))
    return TK, ZK, knot_corners(TK, ZK[None], T, 1)


def test_offsets_and_knot_times():
    assert station_offsets(L).tolist() == [0.0, 1.0, 2.0, 3.0, 4.0]
    TK = knot_times(np.array([0.0, 1.0]), station_offsets(L), V, t0=0.25)
    assert TK.shape == (1, 5, 2)
    assert TK[0, :, 0] == pytest.approx([0.25, 0.375, 0.5, 0.625, 0.75], abs=1e-15)
    assert TK[0, :, 1] == pytest.approx([0.375, 0.5, 0.625, 0.75, 0.875], abs=1e-15)


def test_segment_slopes_zero_on_a_jump():
    assert segment_slopes(np.array([0.0, 2.0, 2.0, 3.0]),
                          np.array([0.0, 1.0, 4.0, 4.0])).tolist() == [0.5, 0.0, 0.0]


def test_ramp_corners():
    # a 0.1 m rise over 1 m: 0.1 m in 0.125 s, 0.8 m/s in time, up at the first knot and
    # back to 0 at the second; no jump
    _, _, cr = _corners([0.0, 1.0], [0.0, 0.1])
    order = np.lexsort((cr.t, cr.station))
    assert cr.station[order].tolist() == [0, 0, 1, 1, 2, 2, 3, 3, 4, 4]
    assert cr.ds[order] == pytest.approx([0.8, -0.8] * 5, rel=1e-12)
    assert cr.jump.tolist() == [0.0] * 10
    assert cr.step[order].tolist() == [STEP[t] for t in (0.25, 0.375, 0.375, 0.5, 0.5, 0.625,
                                                          0.625, 0.75, 0.75, 0.875)]


def test_step_corners():
    # a 0.05 m step at x = 1 m (two knots at one place): one corner per station, the jump,
    # no slope change; the second knot carries nothing
    _, _, cr = _corners([1.0, 1.0], [0.0, 0.05])
    assert cr.station.tolist() == [0, 1, 2, 3, 4]
    assert cr.jump == pytest.approx([0.05] * 5, rel=1e-12)
    assert cr.ds.tolist() == [0.0] * 5
    assert cr.step.tolist() == [STEP[t] for t in (0.375, 0.5, 0.625, 0.75, 0.875)]


def test_grid_values_on_the_ramp():
    TK, ZK, _ = _corners([0.0, 1.0], [0.0, 0.1])
    kn = GridKnots(T, 1, TK, ZK)
    # t_7 = 0.28 s: station 1 is 0.03 s up the ramp (0.024 m, 0.8 m/s), station 2 before it;
    # t_30 = 1.2 s: every station past the top (0.1 m, 0 m/s)
    h, s = kn.at(np.array([0, 0]), np.array([7, 30]))
    assert h[0] == pytest.approx([0.024, 0, 0, 0, 0], abs=1e-15)
    assert s[0] == pytest.approx([0.8, 0, 0, 0, 0], abs=1e-12)
    assert h[1] == pytest.approx([0.1] * 5, abs=1e-15) and s[1].tolist() == [0.0] * 5
    H, S, nonzero = kn.fill(0, T.size)
    assert nonzero and H[7, 0] == pytest.approx(h[0], abs=0) and S[30, 0].tolist() == [0.0] * 5


def test_road_in_space():
    # the contact model's view (t0 = 0): at 0.05 s station 1 is at x = 0.4 m on the ramp
    rg = RoadGrid(np.array([0.0, 1.0]), np.array([0.0, 0.1]), station_offsets(L), V)
    a, s = rg.values(0.05)
    assert a[0] == pytest.approx([0.04, 0, 0, 0, 0], abs=1e-15)
    assert s[0] == pytest.approx([0.8, 0, 0, 0, 0], abs=1e-12)
    assert rg.case_knots[0] == pytest.approx([0, 0.125, 0.25, 0.375, 0.5, 0.625], abs=1e-15)
    # knots at 0 s (on the grid's first point: counts as inside step 0), 0.125 s in (0.12,
    # 0.16], 0.25 in (0.24, 0.28], ...
    assert np.flatnonzero(rg.corner_steps(T)[0]).tolist() == [0, 3, 6, 9, 12, 15]
    assert rg.kernel_road()[2].tolist() == pytest.approx([0.1, 0.0])


def test_corners_in_steps():
    # step 9 (0.36, 0.40] holds station 1's top and station 2's foot of the ramp (0.375 s),
    # step 10 none, step 6 station 1's foot (0.25 s)
    _, _, cr = _corners([0.0, 1.0], [0.0, 0.1])
    v, c = cr.in_steps(np.array([0, 0, 0]), np.array([9, 10, 6]), T.size)
    assert v.tolist() == [0, 0, 2]
    assert sorted(cr.station[c[:2]].tolist()) == [0, 1] and cr.station[c[2]] == 0
    assert cr.t[c] == pytest.approx([0.375, 0.375, 0.25], abs=1e-15)
