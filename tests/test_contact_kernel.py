"""The contact model's compiled pieces against independent computations.

* the closed-form propagator of the modes with one wheel or none on the ground (Jordan chains
  of the rigid-body modes), as the kernel evaluates it, against ``scipy.linalg.expm`` of the
  augmented matrix;
* the kernel's table of modes (open addressing, grown on demand) against a Python dict;
* a mode without a modal basis: one line, no traceback of the kernel.

The time loop itself is verified against solve_ivp with event location in
tests/test_contact.py (there is one time loop, the compiled one).
"""
import numpy as np
import pytest
from scipy.linalg import expm

import trackmodel as tm
from trackmodel import _contact_kernel as kc
from trackmodel import contact as ct, contact_modes as cm, modal


@pytest.mark.parametrize("mode", [0, 1, 4, 16, 0b1000000000 | 2, 0b0010000000, 0b1111100100])
def test_rigid_body_modes_propagate_like_expm(ref, mode):
    # with one wheel or none on the ground the mode's A has no accurate eigen-decomposition
    with pytest.raises(tm.SolverError, match="no accurate modal basis"):
        modal.decompose(ct.mode_matrices(ref, mode)[0])
    md = cm.mode_basis(ref, mode)
    assert md[4].shape[0] == (2 if mode & 0b11111 == 0 else 1)
    lam, V, Vinv, VG, pairs = md
    JP = np.zeros((2, 2), np.int64)
    JP[:pairs.shape[0]] = pairs
    rng = np.random.default_rng(mode)
    x = rng.normal(scale=0.01, size=ct.NX)
    a, s = rng.normal(scale=0.05, size=5), rng.normal(scale=0.5, size=5)
    w = np.concatenate([a, s, [1.0]])
    qx, g0, g1, q = (np.empty(ct.NX, complex) for _ in range(4))
    kc.prep(Vinv, VG, x, a, s, qx, g0, g1)
    Z = cm._aug(ref, mode)
    for tau in (1e-6, 3e-4, 1e-3, 0.02):
        E = expm(Z * tau)
        want = E[:ct.NX, :ct.NX] @ x + E[:ct.NX, ct.NX:] @ w
        got = np.empty(ct.NX)
        kc.prop(lam, V, JP, pairs.shape[0], x, qx, g0, g1, tau, q, got)
        scale = np.abs(want).max()
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-11 * scale)


def test_mode_table_finds_every_mode_after_growing(ref):
    p = ref.replace(rebound_travel=0.1, rebound_stiffness=1e6, damper_knee_velocity=1.0,
                    damper_blowoff_ratio=0.5)
    tab = cm._Tables(p, 1e-3, capacity=1)
    rng = np.random.default_rng(3)
    modes = sorted({int(m) for m in rng.integers(1, 1 << 25, size=40)} | {tm.timeresp.ALL_ON})
    want = {}
    for m in modes:
        m |= 0b11                      # two wheels down: a basis exists
        if m in want:
            continue
        tab.fill(m)
        want[m] = tab.n - 1
    assert tab.PHI.shape[0] >= len(want) and tab.n == len(want)
    for m, slot in want.items():
        assert kc.find(tab.keys, tab.slots, m) == slot
        np.testing.assert_array_equal(tab.PHI[slot], cm._step_mats(p, m, 1e-3)[0])
    assert kc.find(tab.keys, tab.slots, 0b11 | (1 << 24) | (1 << 23) | 4) in (
        -1, want.get(0b11 | (1 << 24) | (1 << 23) | 4))


def test_a_mode_without_modal_basis_is_one_line(ref, monkeypatch):
    monkeypatch.setattr(modal, "CONDITION_MAX", 0.0)   # no basis passes the test
    p = ref.replace(D_w=[2001.0] * 5)          # a set whose tables are not cached yet
    with pytest.raises(tm.TrackmodelError) as exc:
        tm.simulate(p, tm.hill(), 10 / 3.6, t_end=0.1, model="unilateral")
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith("contact:") and "modal basis" in msg
