#!/usr/bin/python3
"""The plant's model from Python (elbench.plant, Scenario.plant) against
independent facts: M symmetric positive definite; G the gradient of V by
central differences; the forward dynamics undoing the inverse; the two-link
arm's M equal to the paper's closed form worked here; a held finger moving
M; bad arguments raising ValueError naming the key."""
import math
import os

import numpy as np

from pycheck import check, finish, source  # noqa: E402  (also puts the module on sys.path)

import elbench  # noqa: E402


arm = elbench.plant("urdf", file=os.path.join(source, "test/data/urdf/gripper_arm.urdf"), tip="tool",
                    locked_joints={"left_finger_joint": 0.03})
check(arm.dofs == 3 and arm.joint_names == ["yaw", "pitch", "oblique"], "the gripper arm's three joints, by name")
rng = np.random.default_rng(42)
for k in range(5):
    q, qd, qdd = rng.uniform(-2, 2, 3), rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 3)
    m = arm.mass_matrix(q, payload=0.5)
    check(np.allclose(m, m.T, rtol=0, atol=1e-15) and np.linalg.eigvalsh(m).min() > 0, f"M symmetric positive definite ({k})")
    # Central differences of V with h = 1e-6: error ~ h² V''' ≈ 1e-12, rounding ~ 1e-16 V / h ≈ 1e-10.
    h = 1e-6
    grad = [(arm.potential_energy(q + h * e, 0.5) - arm.potential_energy(q - h * e, 0.5)) / (2 * h) for e in np.eye(3)]
    check(np.allclose(arm.gravity(q, payload=0.5), grad, rtol=0, atol=1e-7), f"G = dV/dq by central differences ({k})")
    tau = arm.inverse_dynamics(q, qd, qdd, payload=0.5)
    check(np.allclose(arm.forward_dynamics(q, qd, tau, payload=0.5), qdd, rtol=0, atol=1e-9), f"forward undoes inverse ({k})")
    c = arm.coriolis_matrix(q, qd, payload=0.5)
    bias = arm.inverse_dynamics(q, qd, np.zeros(3), payload=0.5) - arm.gravity(q, 0.5) - arm.friction(qd)
    check(np.allclose(c @ qd, bias, rtol=0, atol=1e-12), f"C q̇ is the bias without G and F ({k})")

closed = elbench.plant("urdf", file=os.path.join(source, "test/data/urdf/gripper_arm.urdf"), tip="tool")
q = np.array([0.3, -0.7, 1.1])
moved = np.abs(arm.mass_matrix(q) - closed.mass_matrix(q)).max()
check(1e-5 < moved < 1e-3, f"fingers held 3 cm open move M by {moved:.2g} kg·m² (two 50 g fingers)")

# The paper's two-link arm (variant consistent; configs/pick_place.yaml: m = 1 kg, l = 1 m,
# centres at 0.5 m, solid cylinders of radius 0.05 m): M = [[a + 2b cos q2, c + b cos q2],
# [c + b cos q2, c]] with a = I1 + I2 + m1 r1² + m2 (l1² + r2²), b = m2 l1 r2, c = I2 + m2 r2²,
# I_i = m_i (3 r² + l_i²) / 12 about the centre.
s = elbench.load(os.path.join(source, "configs/pick_place.yaml"))
two = s.plant()
check(two.joint_names == ["shoulder", "elbow"], "the scenario's plant, joints named")
m1 = m2 = l1 = 1.0
r1 = r2 = 0.5
i1 = i2 = 1.0 * (3 * 0.05 ** 2 + 1.0) / 12
a, b, c = i1 + i2 + m1 * r1 ** 2 + m2 * (l1 ** 2 + r2 ** 2), m2 * l1 * r2, i2 + m2 * r2 ** 2
q2 = 0.8
expected = np.array([[a + 2 * b * math.cos(q2), c + b * math.cos(q2)], [c + b * math.cos(q2), c]])
got = two.mass_matrix([0.4, q2])
check(np.allclose(got, expected, rtol=1e-12, atol=0), f"two-link M is the closed form worked here: {got.tolist()}")

# A switch as Python writes it (issue 36: only the string 'true' worked).
bad_inertia = os.path.join(source, "test/data/urdf/bad_inertia.urdf")
check(elbench.plant("urdf", file=bad_inertia, tip="tool", allow_inconsistent_inertia=True).dofs == 3,
      "allow_inconsistent_inertia=True accepts the file that breaks the triangle inequality")
balanced = elbench.plant("urdf", file=bad_inertia, tip="tool", balance_inertia=True)
as_given = elbench.plant("urdf", file=bad_inertia, tip="tool", allow_inconsistent_inertia=True)
qb = np.array([0.3, -0.4, 0.5])
check(np.abs(balanced.mass_matrix(qb) - as_given.mass_matrix(qb)).max() > 1e-3
      and np.linalg.eigvalsh(balanced.mass_matrix(qb)).min() > 0,
      "balance_inertia=True mends the file's link instead (another M, positive definite)")

# The other remedies as keywords: a placeholder inertia replaced (a dict of lists), and a
# sub-milligram mass kept as a body. link2's inertia enters every entry of M once (the joints
# turn about y), so M moves by exactly the change of its iyy.
placeholder = os.path.join(source, "test/data/urdf/placeholder_inertia.urdf")
rod = elbench.plant("urdf", file=placeholder, tip="tool", link_inertia={"link2": [1e-5, 0.1 / 12, 0.1 / 12, 0, 0, 0]})
given = elbench.plant("urdf", file=placeholder, tip="tool")
check(np.allclose(given.mass_matrix(qb[:2]) - rod.mass_matrix(qb[:2]), 1 - 0.1 / 12, rtol=0, atol=1e-12),
      "link_inertia={...} replaces link2's inertia by exactly its change in M")
near_zero = os.path.join(source, "test/data/urdf/near_zero_mass.urdf")
kept = elbench.plant("urdf", file=near_zero, tip="tool", bound_mass=0.5)
dropped = elbench.plant("urdf", file=near_zero, tip="tool")
check(abs(kept.gravity([0.0, 0.0])[1] - dropped.gravity([0.0, 0.0])[1]) > 1.0,
      "bound_mass=0.5 keeps the tool frame as a 0.5 kg body: gravity moves by half a kilogram at 2 m")

# An MJCF arm from Python: the same two-link arm as its URDF, by the other reader.
mjcf = elbench.plant("mjcf", file=os.path.join(source, "test/data/mjcf/two_link.xml"), tip="tool")
urdf = elbench.plant("urdf", file=os.path.join(source, "models/two_link.urdf"), tip="tool")
check(mjcf.joint_names == ["shoulder", "elbow"], "the MJCF arm's joints, by name")
check(np.allclose(mjcf.mass_matrix(q[:2], 1.0), urdf.mass_matrix(q[:2], 1.0), rtol=1e-12, atol=0),
      "the MJCF two-link arm's M is its URDF's")

for call, says in [(lambda: elbench.plant("mjcf", file=os.path.join(source, "models/two_link.urdf"), tip="tool"),
                    "a URDF, not an MJCF"),
                   (lambda: arm.gravity([1.0, 2.0]), "q: needs 3 values"),
                   (lambda: elbench.plant("urdf", file=bad_inertia, tip="tool", allow_inconsistent_inertia=False),
                    "triangle inequality"),
                   (lambda: elbench.plant("two_link", gravity=True), "gravity: must be a finite number"),
                   (lambda: arm.mass_matrix([1.0, float("nan"), 0.0]), "q: must be finite"),
                   (lambda: elbench.plant("urdf", file="no.urdf", tip="tool"), "file: no URDF file"),
                   (lambda: elbench.plant("urdf", file=os.path.join(source, "test/data/urdf/gripper_arm.urdf"), tip="tool",
                                          locked_joints={"pitch": 0.1}), "locked_joints.pitch"),
                   (lambda: elbench.plant("no_such_model"), "unknown plant model")]:
    try:
        call()
        check(False, f"refused: {says}")
    except ValueError as e:
        check(says in str(e), f"ValueError names it: {e}")

finish()
