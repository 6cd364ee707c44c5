"""The modal core (``trackmodel.modal``) against independent references.

* phi_0, phi_1, phi_2 against their closed forms evaluated in 50-digit arithmetic (mpmath), at
  small and large |z|, at z = 0 and on both sides of the series/direct radius (continuity);
* the exact step against the closed form of a scalar system (50 digits), and the modal
  formula ``q(tau) = e^{lambda tau} q0 + tau phi1 g0 + tau^2 phi2 g1`` (with the Jordan pairs'
  terms) against ``scipy.linalg.expm`` of the augmented matrix (Van Loan 1978), for the linear
  model's state matrix, a free two-mass system (a defective zero eigenvalue) and the double
  integrator;
* the one accuracy test: a defective matrix is refused without ``jordan=True`` and gets its
  Jordan basis with it; a Jordan block of index 3 and a defective nonzero eigenvalue are refused
  either way; a family of nearly defective matrices is accurate wherever the test accepts it.
"""
import mpmath
import numpy as np
import pytest
from scipy.linalg import expm

import trackmodel as tm
from trackmodel import modal
from trackmodel.model import state_space

mpmath.mp.dps = 50


def _closed(z: complex):
    """(e^z, (e^z - 1)/z, (e^z - 1 - z)/z^2) in 50 digits (the limits 1, 1, 1/2 at z = 0)."""
    if z == 0:
        return 1.0, 1.0, 0.5
    w = mpmath.mpc(z.real, z.imag)
    e = mpmath.exp(w)
    return tuple(complex(v) for v in (e, (e - 1) / w, (e - 1 - w) / w ** 2))


R = modal.PHI_SERIES_RADIUS
POINTS = ([0j, 1e-12 + 0j, -1e-8j, 3e-4 - 2e-4j, -0.02 + 0.03j, 0.049j]
          + [R * f * np.exp(1j * a) for f in (0.999, 1.001) for a in np.linspace(0, np.pi, 7)]
          + [0.3 - 0.4j, -1.0 + 0j, 2.5j, -7.0 + 30.0j, -50.0 + 0j, -300.0 + 5.0j, 12.0 - 3.0j])


@pytest.mark.parametrize("z", POINTS)
def test_phis_match_closed_forms(z):
    got = modal.phi012(complex(z))
    want = _closed(complex(z))
    # phi_0 and phi_1 to a few eps; phi_2 direct loses about 2 eps/|z| (module docstring)
    for k, (g, w) in enumerate(zip(got, want)):
        tol = 4e-16 * (1 + 1 / max(abs(z), R)) if k == 2 else 1e-15
        assert abs(g - w) <= tol * abs(w), (k, z, g, w)


def test_phis_are_continuous_across_the_series_radius():
    for a in np.linspace(-np.pi, np.pi, 41):
        inside = modal.phi012(complex(R * (1 - 1e-12) * np.exp(1j * a)))
        outside = modal.phi012(complex(R * (1 + 1e-12) * np.exp(1j * a)))
        for k in range(3):
            # the exact functions move by about |phi_k'| 2e-12 R: 1e-13 relative at most
            assert abs(inside[k] - outside[k]) <= 2e-14 * abs(outside[k]) + 1e-13, (a, k)


def test_phis_of_an_array_are_the_scalar_function():
    z = np.array([[0, -1e-3, 0.2j], [-40 + 1j, -1e-3, 0.0499]], complex)
    got = modal.phis(z)
    for k in range(3):
        assert got[k].shape == z.shape
        want = np.array([modal.phi012(complex(v))[k] for v in z.ravel()]).reshape(z.shape)
        np.testing.assert_array_equal(got[k], want)


def test_step_matrices_match_the_scalar_closed_form():
    # x' = a x + g w1, w = [w1, w2] with w1' = w2: x(dt) = e^{a dt} x0 + dt phi1 g w1 + dt^2 phi2 g w2
    a, g, dt = -37.0, 2.5, 1e-3
    Phi, Gam = modal.step_matrices(np.array([[a]]), np.array([[g, 0.0]]),
                                   np.array([[0.0, 1.0], [0.0, 0.0]]), dt)
    e, p1, p2 = _closed(complex(a * dt))
    assert abs(Phi[0, 0] - e.real) <= 1e-15 * abs(e)
    np.testing.assert_allclose(Gam[0], [dt * p1.real * g, dt * dt * p2.real * g], rtol=1e-14)
    assert not Phi.flags.writeable and not Gam.flags.writeable


def _road_generator(m: int) -> np.ndarray:
    """w = [heights (m), rates (m), 1]: height' = rate."""
    N = np.zeros((2 * m + 1, 2 * m + 1))
    N[np.arange(m), m + np.arange(m)] = 1.0
    return N


def _modal_step(d: modal.Decomposition, G, N, x, w, tau):
    """The documented modal formula, with the Jordan pairs' terms, in numpy (the reference is
    expm of the augmented matrix, not this)."""
    qx = d.Vinv @ x
    g0, g1 = d.Vinv @ (G @ w), d.Vinv @ (G @ (N @ w))
    e, p1, p2 = modal.phis(d.lam * tau)
    q = e * qx + tau * p1 * g0 + tau * tau * p2 * g1
    for a, b in d.pairs:
        q[a] += tau * qx[b] + tau ** 2 / 2 * g0[b] + tau ** 3 / 6 * g1[b]
    return (d.V @ q).real


def _check_against_van_loan(A, G, N, d, seed=0, taus=(1e-7, 2e-4, 1e-3, 0.03), rtol=1e-11):
    rng = np.random.default_rng(seed)
    x, w = rng.normal(size=A.shape[0]), rng.normal(size=N.shape[0])
    Z = modal.augmented(A, G, N)
    n = A.shape[0]
    for tau in taus:
        E = expm(Z * tau)
        want = E[:n, :n] @ x + E[:n, n:] @ w
        got = _modal_step(d, G, N, x, w, tau)
        np.testing.assert_allclose(got, want, rtol=0, atol=rtol * np.abs(want).max())


@pytest.mark.parametrize("name", ["reference", "m113"])
def test_linear_model_basis_propagates_like_van_loan(name):
    ss = state_space(tm.load_params(name))
    d = modal.decompose(ss.A)
    assert d.pairs.shape == (0, 2) and d.error < 1e-12 and d.cond < 1e4
    # inputs: the 10 road channels as w = [heights, rates, 1] (the constant unused)
    G = np.concatenate([ss.B[:, 0::2], ss.B[:, 1::2], np.zeros((ss.A.shape[0], 1))], axis=1)
    _check_against_van_loan(ss.A, G, _road_generator(5), d)


def _free_two_masses(c: float = 300.0) -> np.ndarray:
    """Two masses on a spring and damper, nothing to the ground; states [x1, v1, x2, v2]."""
    m1, m2, k = 2.0, 3.0, 4e4
    A = np.zeros((4, 4))
    A[0, 1] = A[2, 3] = 1.0
    A[1, [0, 1, 2, 3]] = np.array([-k, -c, k, c]) / m1
    A[3, [0, 1, 2, 3]] = np.array([k, c, -k, -c]) / m2
    return A


def test_defective_zero_eigenvalue_gets_its_jordan_basis():
    A = _free_two_masses()
    with pytest.raises(tm.SolverError) as exc:
        modal.decompose(A, field="two masses")
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith("two masses:") and "allowed:" in msg
    d = modal.decompose(A, jordan=True)
    assert d.pairs.shape == (1, 2)
    assert d.error < modal.RECONSTRUCTION_TOL and d.cond < modal.CONDITION_MAX
    np.testing.assert_array_equal(d.lam[d.pairs[0]], 0.0)
    G = np.array([[0.0, 0.0, 0.0], [1.0, 0.5, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, -2.0]])
    _check_against_van_loan(A, G, _road_generator(1), d, seed=1)


def test_double_integrator_is_its_own_jordan_block():
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    d = modal.decompose(A, jordan=True)
    assert d.pairs.tolist() == [[0, 1]]
    for tau in (1e-3, 0.7, 20.0):
        J = np.diag(d.lam) * tau
        J[0, 1] = tau
        np.testing.assert_allclose((d.V @ expm(J) @ d.Vinv).real, expm(A * tau), atol=1e-14)


@pytest.mark.parametrize("A", [np.diag([1.0, 1.0], 1),                        # index 3 at zero
                               np.array([[-1.0, 1.0], [0.0, -1.0]])],         # at -1
                         ids=["jordan-block-of-index-3", "defective-nonzero-eigenvalue"])
def test_defective_matrices_without_a_jordan_pair_basis_are_refused(A):
    with pytest.raises(tm.SolverError, match="no accurate modal basis"):
        modal.decompose(A, jordan=True)


def test_nearly_defective_bases_are_accurate_where_accepted():
    # a damped oscillator about critical damping: c = 2 sqrt(k m) (1 + delta); the eigenvalues
    # -zeta w +- w sqrt(zeta^2 - 1) merge as delta -> 0 (cond(V) ~ 1/sqrt(delta))
    k, m = 1e4, 1.0
    outcomes = set()
    for delta in np.geomspace(1e-2, 1e-18, 17):
        c = 2 * np.sqrt(k * m) * (1 + delta)
        A = np.array([[0.0, 1.0], [-k / m, -c / m]])
        try:
            d = modal.decompose(A)
        except tm.SolverError:
            outcomes.add("refused")
            continue
        outcomes.add("accepted")
        for tau in (1e-3, 0.01, 0.05):
            got = (d.V @ np.diag(np.exp(d.lam * tau)) @ d.Vinv).real
            want = expm(A * tau)
            # the test's promise: error about max(RECONSTRUCTION_TOL, cond eps) relative
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * np.abs(want).max())
    assert outcomes == {"accepted", "refused"}


def test_real_modes_keep_one_mode_of_each_pair():
    ss = state_space(tm.load_params("reference"))
    f = modal.real_modes(ss.A, ss.B, ss.C, ss.D, ss.y_offset)
    lam = np.linalg.eigvals(ss.A)
    assert f.lam.size == np.count_nonzero(lam.imag >= 0)
    x0 = np.random.default_rng(2).normal(size=ss.A.shape[0])
    for tau in (0.0, 0.01, 0.3):
        got = (f.CV @ (np.exp(f.lam * tau) * (f.Vinv @ x0))).real
        np.testing.assert_allclose(got, ss.C @ expm(ss.A * tau) @ x0, rtol=0,
                                   atol=1e-10 * np.abs(ss.C @ x0).max())
    b = modal.stack([f, f])
    assert b.lam.shape == (2, f.lam.size) and b.Ba.shape[2] == b.Bv.shape[2] == 5


def test_the_compiled_kernel_knows_the_phi_functions_it_compiled():
    # numba's on-disk cache of trackmodel._contact_kernel does not see a change of modal.py; the
    # digest in the kernel file must be updated with phi012 (which invalidates the cache)
    import hashlib
    import inspect

    from trackmodel import _contact_kernel as kc

    src = inspect.getsource(modal.phi012) + repr((modal.PHI_SERIES_RADIUS, modal._PHI1_SERIES,
                                                  modal._PHI2_SERIES))
    assert hashlib.sha256(src.encode()).hexdigest()[:16] == kc.PHI012_DIGEST, (
        "trackmodel.modal.phi012 changed: set _contact_kernel.PHI012_DIGEST to the new digest")
    # and the compiled function is the Python one, to round-off
    for z in (0j, 0.01 - 0.02j, 0.3 + 2j, -40.0 + 0j):
        for got, want in zip(kc.phi012(z), modal.phi012(z)):
            assert abs(got - want) <= 4e-16 * abs(want) + 1e-300
