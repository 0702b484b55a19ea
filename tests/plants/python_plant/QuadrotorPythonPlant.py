"""A quadrotor attitude plant written from the contract alone, in Python with PythonFMU.

It exists to prove that docs/plant-contract.md is enough to write a plant that swaps in: it
shares no code with the Rust plant, integrates differently (one RK4 over the whole state, the
actuator included, on sub-steps split at the delay's breakpoints) and has its own defaults
(inertia 5 % above the paper's). It has the required variables only: no truth outputs.
"""
import math
from collections import deque

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.enums import Fmi2Status

PAPER_J = (0.1025, 0.0859, 0.115)
#: Longest RK4 sub-step (s).
MAX_SUB_STEP = 1e-3
#: Time resolution of the command history (s): breakpoints are kept in integer nanoseconds.
NS = 1e-9


class QuadrotorPythonPlant(Fmi2Slave):
    author = "the project's test suite"
    description = "Quadrotor attitude plant (ZYX Euler, FOPTD actuator), written from the plant contract"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for x in "xyz":
            setattr(self, f"u_{x}", 0.0)
            setattr(self, f"d_tau_{x}", 0.0)
        self.J_x, self.J_y, self.J_z = (1.05 * j for j in PAPER_J)
        self.T_a, self.t_d = 0.1, 0.04
        self.phi_0 = self.theta_0 = self.psi_0 = 0.0
        self.omega_x_0 = self.omega_y_0 = self.omega_z_0 = 0.0
        self.state = [0.0] * 9  # phi theta psi, omega xyz, tau xyz
        self.history = deque()  # (start time in ns, (u_x, u_y, u_z)), oldest first
        for x in "xyz":
            self.register_variable(Real(f"u_{x}", causality=Fmi2Causality.input))
        for x in "xyz":
            self.register_variable(Real(f"d_tau_{x}", causality=Fmi2Causality.input))
        for i, name in enumerate(["phi", "theta", "psi", "omega_x", "omega_y", "omega_z", "tau_x", "tau_y", "tau_z"]):
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=lambda i=i: self.state[i]))
        for name in ["J_x", "J_y", "J_z", "T_a", "t_d", "phi_0", "theta_0", "psi_0",
                     "omega_x_0", "omega_y_0", "omega_z_0"]:
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.fixed))

    def exit_initialization_mode(self):
        self.state = [self.phi_0, self.theta_0, self.psi_0, self.omega_x_0, self.omega_y_0, self.omega_z_0,
                      0.0, 0.0, 0.0]
        self.history.clear()
        # Before the start the actuator was commanded nothing.
        self.history.append((-(1 << 62), (0.0, 0.0, 0.0)))

    def delayed_command(self, t_ns):
        """u(t - t_d): the command held at that instant."""
        when = t_ns - round(self.t_d / NS)
        u = self.history[0][1]
        for start, cmd in self.history:
            if start > when:
                break
            u = cmd
        return u

    def derivative(self, s, u_delayed):
        phi, theta, _psi, wx, wy, wz, tx, ty, tz = s
        jx, jy, jz = self.J_x, self.J_y, self.J_z
        c, sn, t = math.cos(phi), math.sin(phi), math.tan(theta)
        return [
            wx + sn * t * wy + c * t * wz,
            c * wy - sn * wz,
            (sn * wy + c * wz) / math.cos(theta),
            ((jy - jz) * wy * wz + tx + self.d_tau_x) / jx,
            ((jz - jx) * wz * wx + ty + self.d_tau_y) / jy,
            ((jx - jy) * wx * wy + tz + self.d_tau_z) / jz,
            (u_delayed[0] - tx) / self.T_a,
            (u_delayed[1] - ty) / self.T_a,
            (u_delayed[2] - tz) / self.T_a,
        ]

    def rk4(self, s, h, u_delayed):
        k1 = self.derivative(s, u_delayed)
        k2 = self.derivative([a + 0.5 * h * b for a, b in zip(s, k1)], u_delayed)
        k3 = self.derivative([a + 0.5 * h * b for a, b in zip(s, k2)], u_delayed)
        k4 = self.derivative([a + h * b for a, b in zip(s, k3)], u_delayed)
        return [a + h / 6.0 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4)]

    def do_step(self, current_time, step_size):
        t0 = round(current_time / NS)
        t1 = t0 + round(step_size / NS)
        delay = round(self.t_d / NS)
        self.history.append((t0, (self.u_x, self.u_y, self.u_z)))
        while len(self.history) > 1 and self.history[1][0] <= t0 - delay:
            self.history.popleft()
        # The delayed command changes only at t_j + t_d: integrate between those instants.
        cuts = sorted({t0, t1} | {start + delay for start, _ in self.history if t0 < start + delay < t1})
        s = list(self.state)
        for a, b in zip(cuts, cuts[1:]):
            u = self.delayed_command(a)
            n = max(1, math.ceil((b - a) * NS / MAX_SUB_STEP - 1e-9))
            h = (b - a) * NS / n
            for _ in range(n):
                s = self.rk4(s, h, u)
                if abs(math.cos(s[1])) < 1e-2 or not all(math.isfinite(v) for v in s):
                    self.log(f"gimbal lock: theta = {s[1]:.6f} rad near +-90 deg at t = {current_time:g} s; "
                             "ZYX Euler angles are singular there, the step is refused", Fmi2Status.discard)
                    return False
        self.state = s
        return True
