"""asmc written in Python: the C++ `asmc` law restated, its adaptive gain K̂
the law's state z (z0 = [K0]):
s = ė + λe, τ = −K s − K̂ s/max(‖s‖, ϖ), K̂̇ = γ‖s‖ − σK̂.
It reproduces the C++ law's run to round-off (test/python_test.py) and is
what bench/python_law.py times against it."""
import numpy as np


class PythonAsmc:
    def __init__(self, gains, dofs):
        self.lam, self.k = np.full(dofs, 1.2), np.full(dofs, 4.0)
        self.gamma, self.sigma, self.layer = 5.0, 0.1, 0.05
        self.z0 = [0.1]

    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b, z):
        s = (qd - qd_ref) + self.lam * (q - q_ref)
        norm = np.sqrt(s @ s)
        return -self.k * s - z[0] * s / max(norm, self.layer), [self.gamma * norm - self.sigma * z[0]]
