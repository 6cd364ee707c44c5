"""The contact model's fast paths against independent or reference computations.

* the closed-form propagator of the modes with one wheel or none on the ground (Jordan chains
  of the rigid-body modes) against ``scipy.linalg.expm`` of the augmented matrix;
* the compiled time loop (numba) against the numpy reference path, case by case, switch by
  switch (each is verified against solve_ivp in tests/test_contact.py).
"""
import numpy as np
import pytest
from scipy.linalg import expm

import trackmodel as tm
from trackmodel import contact as ct


@pytest.mark.parametrize("mode", [0, 1, 4, 16, 0b1000000000 | 2, 0b0010000000, 0b1111100100])
def test_rigid_body_modes_propagate_like_expm(ref, mode):
    # with one wheel or none on the ground the mode's A has no eigen-decomposition
    assert ct._modal(ref, mode) is None
    md = ct._modal_jordan(ref, mode)
    assert md is not None and md[4].shape[0] == (2 if mode & 0b11111 == 0 else 1)
    rng = np.random.default_rng(mode)
    x = rng.normal(scale=0.01, size=ct.NX)
    w = np.concatenate([rng.normal(scale=0.05, size=5), rng.normal(scale=0.5, size=5), [1.0]])
    prop = ct._propagator(ref, mode, x, w)
    Z = ct._aug(ref, mode)
    for tau in (1e-6, 3e-4, 1e-3, 0.02):
        E = expm(Z * tau)
        want = E[:ct.NX, :ct.NX] @ x + E[:ct.NX, ct.NX:] @ w
        got = prop(tau)
        scale = np.abs(want).max()
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-11 * scale)


def _kernel_available():
    return ct._kernel_for(10 ** 9) is not None


@pytest.mark.slow
@pytest.mark.skipif(not _kernel_available(), reason="numba not importable")
@pytest.mark.parametrize("change, speeds_kmh, road", [
    ({}, (4.0, 10.0, 25.0, 60.0), "hill"),
    ({"bump_travel": 0.06}, (25.0, 50.0), "hill"),
    ({}, (15.0, 35.0), "envelope"),
])
def test_compiled_loop_equals_the_numpy_path(ref, monkeypatch, change, speeds_kmh, road):
    p = ref.replace(**change)
    rd = tm.hill() if road == "hill" else tm.hill().envelope(0.305)
    V = np.array(speeds_kmh) / 3.6
    fast = ct.simulate_contact(p, rd, V, t_end=2.0)
    monkeypatch.setenv("TRACKMODEL_KERNEL", "numpy")
    assert ct._kernel_for(10 ** 9) is None
    slow = ct.simulate_contact(p, rd, V, t_end=2.0)
    np.testing.assert_array_equal(fast.mode, slow.mode)
    for a, b in zip(fast.switches, slow.switches):
        assert a.shape == b.shape
        np.testing.assert_array_equal(a[:, 1:], b[:, 1:])
        np.testing.assert_allclose(a[:, 0], b[:, 0], rtol=0, atol=1e-12)
    scale = np.abs(slow.y).max(axis=(0, 1))
    assert np.all(np.abs(fast.y - slow.y) <= 1e-9 * scale + 1e-15)
    ef, es = fast.extrema("y_o_ddot"), slow.extrema("y_o_ddot")
    for key in ("min", "max"):
        np.testing.assert_allclose(ef[key], es[key], rtol=1e-10)
