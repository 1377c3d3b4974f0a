# hicsim.Chain (Scenario.chain()): forward kinematics, Jacobian, mass matrix and gravity of a
# serial_chain scenario's arm at a joint position (issue 21, item 6). References independent
# of the code under test: the revolute-prismatic arm's closed forms (docs/arm-model.md,
# models/rp_arm.urdf: I1 = 2 kg m^2, m2 = 5 kg, gravity along -y), central differences of
# the forward kinematics and of the potential energy, and the identity qd'(Dd - 2C)qd = 0.
import numpy as np
import pytest

import hicsim
from conftest import SCENARIOS

I1, M2, G = 2.0, 5.0, 9.81
RNG = np.random.default_rng(21)


@pytest.fixture(scope="module")
def rp():
    return hicsim.Scenario.load(SCENARIOS / "peg_in_hole_urdf.json").chain()


@pytest.fixture(scope="module")
def puma():
    return hicsim.Chain(hicsim.Scenario.load(SCENARIOS / "puma_table_line.json"))


def rp_postures():
    return [np.array([q1, q2]) for q1, q2 in [(0.0, 1.0), (0.5, 0.6), (-2.1, 1.7), (3.0, 0.05)]]


def test_describes_the_arm(rp, puma):
    assert rp.joints == 2 and puma.joints == 6
    assert [j["name"] for j in rp.joint_info] == ["q1", "q2"]
    assert [j["type"] for j in rp.joint_info] == ["revolute", "prismatic"]
    assert rp.joint_info[1]["lower"] == 0.05 and rp.joint_info[1]["upper"] == 2.0
    assert rp.joint_info[0]["lower"] is None  # continuous
    np.testing.assert_array_equal(rp.gravity_vector, [0.0, -G, 0.0])
    assert (rp.robot, rp.base, rp.tip) == ("rp_arm", "base", "link2")
    assert len(puma.initial_q) == 6


@pytest.mark.parametrize("q", rp_postures())
def test_rp_arm_matches_its_closed_forms(rp, q):
    q1, q2 = q
    c, s = np.cos(q1), np.sin(q1)
    np.testing.assert_allclose(rp.forward_kinematics(q), [q2 * c, q2 * s, 0.0], atol=1e-15)
    np.testing.assert_allclose(rp.jacobian(q), [[-q2 * s, c], [q2 * c, s], [0.0, 0.0]],
                               atol=1e-14)
    # eq. (27) corrected (docs/arm-model.md): M = diag(I1 + m2 q2^2, m2)
    np.testing.assert_allclose(rp.mass_matrix(q), np.diag([I1 + M2 * q2**2, M2]), rtol=1e-14,
                               atol=1e-13)
    # dV/dq with V = m2 g q2 sin q1
    np.testing.assert_allclose(rp.gravity(q), [M2 * G * q2 * c, M2 * G * s], rtol=1e-13,
                               atol=1e-12)
    assert rp.potential_energy(q) == pytest.approx(M2 * G * q2 * s, rel=1e-13, abs=1e-12)


def random_q(chain):
    q = []
    for j in chain.joint_info:
        lo, hi = (j["lower"], j["upper"]) if j["limited"] else (-np.pi, np.pi)
        q.append(RNG.uniform(lo, hi))
    return np.array(q)


@pytest.mark.parametrize("trial", range(5))
def test_jacobian_is_the_derivative_of_the_forward_kinematics(puma, trial):
    q = random_q(puma)
    h = 1e-6
    numeric = np.column_stack([
        (puma.forward_kinematics(q + h * e) - puma.forward_kinematics(q - h * e)) / (2 * h)
        for e in np.eye(puma.joints)])
    # central differences: error O(h^2 |x'''|) + O(eps |x| / h), ~1e-9 m/rad here
    np.testing.assert_allclose(puma.jacobian(q), numeric, atol=1e-8)


@pytest.mark.parametrize("trial", range(5))
def test_gravity_is_the_gradient_of_the_potential_energy(puma, trial):
    q = random_q(puma)
    h = 1e-6
    numeric = np.array([(puma.potential_energy(q + h * e) - puma.potential_energy(q - h * e))
                        / (2 * h) for e in np.eye(puma.joints)])
    np.testing.assert_allclose(puma.gravity(q), numeric, atol=1e-6 * max(1, abs(numeric).max()))


@pytest.mark.parametrize("trial", range(5))
def test_mass_matrix_is_spd_and_coriolis_satisfies_the_skew_identity(puma, trial):
    q, qd = random_q(puma), RNG.normal(size=puma.joints)
    D = puma.mass_matrix(q)
    np.testing.assert_allclose(D, D.T, atol=1e-14)
    assert np.linalg.eigvalsh(D).min() > 0
    assert puma.kinetic_energy(q, qd) == pytest.approx(0.5 * qd @ D @ qd, rel=1e-12)
    # qd'(Dd - 2C)qd = 0 with Dd = dD/dt along qd (central differences)
    h = 1e-6
    D_dot = (puma.mass_matrix(q + h * qd) - puma.mass_matrix(q - h * qd)) / (2 * h)
    assert qd @ D_dot @ qd == pytest.approx(2 * qd @ puma.coriolis(q, qd), rel=1e-6, abs=1e-8)


def test_refusals_are_clear(rp):
    with pytest.raises(ValueError, match="expected 2 joint values"):
        rp.jacobian([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="not finite"):
        rp.mass_matrix([0.1, float("nan")])
    with pytest.raises(hicsim.InputError, match="not a serial_chain") as e:
        hicsim.Scenario.load(SCENARIOS / "fig5_resistive_position.json").chain()
    assert e.value.pointer == "/plant/type"


def test_accepts_lists_and_numpy_and_returns_arrays(rp):
    a = rp.forward_kinematics([0.5, 0.6])
    b = rp.forward_kinematics(np.array([0.5, 0.6]))
    assert isinstance(a, np.ndarray) and a.shape == (3,)
    np.testing.assert_array_equal(a, b)
    assert rp.jacobian((0.5, 0.6)).shape == (3, 2)
    assert rp.mass_matrix(np.array([0.5, 0.6], dtype=np.float32)).shape == (2, 2)  # converted
