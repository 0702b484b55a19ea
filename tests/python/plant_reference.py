"""An independent SciPy model of QuadrotorAttitudePlant, written from docs/equations.md ("Plant"),
not from the Rust code: ZYX Euler kinematics, J w' = -w x (J w) + tau + d, and the FOPTD
actuator T_a tau' = -tau + u(t - t_d), all nine states integrated by `solve_ivp`.

What a co-simulation master feeds the plant is reproduced exactly: the command u_k and the
disturbance d_k are sampled at each communication point t_k and held over [t_k, t_k+1). The
delayed command u(t - t_d) is the sample in force at t - t_d (right-continuous), and before the
start it is the rest torque tau_0. It therefore jumps at every t_j + t_d, so the integration
restarts at every t_k and at every t_j + t_d. Times are integer nanoseconds, as the FMU keeps
them, so that t_j + t_d and t_k are compared exactly.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

NS = 1_000_000_000  # ticks per second


@dataclass
class PlantParameters:
    J: tuple[float, float, float] = (0.1025, 0.0859, 0.115)
    T_a: float = 0.1
    t_d: float = 0.04
    attitude_0: tuple[float, float, float] = (0.0, 0.0, 0.0)
    omega_0: tuple[float, float, float] = (0.0, 0.0, 0.0)
    tau_0: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def initial_state(self) -> np.ndarray:
        return np.array([*self.attitude_0, *self.omega_0, *self.tau_0], dtype=float)

    def fmu_start_values(self) -> dict[str, float]:
        v = {"J_x": self.J[0], "J_y": self.J[1], "J_z": self.J[2], "T_a": self.T_a, "t_d": self.t_d}
        for name, val in zip(("phi_0", "theta_0", "psi_0"), self.attitude_0):
            v[name] = val
        for ax, w, tau in zip("xyz", self.omega_0, self.tau_0):
            v[f"omega_{ax}_0"] = w
            v[f"tau_{ax}_0"] = tau
        return v


def euler_rates(phi: float, theta: float, w) -> tuple[float, float, float]:
    """ZYX (psi-theta-phi) kinematics, docs/equations.md, with cos(phi) in the theta row."""
    wx, wy, wz = w
    sphi, cphi = math.sin(phi), math.cos(phi)
    ttheta, ctheta = math.tan(theta), math.cos(theta)
    return (
        wx + wy * sphi * ttheta + wz * cphi * ttheta,
        wy * cphi - wz * sphi,
        wy * sphi / ctheta + wz * cphi / ctheta,
    )


def vector_field(x, J, T_a, u_delayed, d):
    """dx/dt for x = [phi, theta, psi, wx, wy, wz, tau_x, tau_y, tau_z]."""
    w = x[3:6]
    tau = x[6:9]
    Jw = J * w
    gyro = -np.cross(w, Jw)
    w_dot = (gyro + tau + d) / J
    tau_dot = (u_delayed - tau) / T_a
    return np.concatenate((euler_rates(x[0], x[1], w), w_dot, tau_dot))


def lumped_truth(x, J, u_delayed, u_now, d):
    """f1 = Theta_dot - w, f2 = -w x (J w) + d, f3 = u(t - t_d) - u(t) (docs/equations.md)."""
    w = np.asarray(x[3:6])
    f1 = np.array(euler_rates(x[0], x[1], w)) - w
    f2 = -np.cross(w, J * w) + d
    f3 = np.asarray(u_delayed) - np.asarray(u_now)
    return f1, f2, f3


def seconds_to_ticks(t: float) -> int:
    return int(round(t * NS))


def simulate(
    params: PlantParameters,
    ticks: list[int],
    u: np.ndarray,
    d: np.ndarray,
    *,
    method: str = "DOP853",
    rtol: float = 1e-11,
    atol: float = 1e-13,
) -> np.ndarray:
    """States at every communication point `ticks[0..N]` (N + 1 rows) for the samples
    `u[k]`, `d[k]` (k < N) held over [ticks[k], ticks[k+1])."""
    J = np.asarray(params.J, dtype=float)
    T_a = float(params.T_a)
    td = seconds_to_ticks(params.t_d)
    tau_0 = np.asarray(params.tau_0, dtype=float)
    n = len(ticks) - 1
    assert u.shape == (n, 3) and d.shape == (n, 3)
    # Instants where the delayed command changes: each sample takes over t_d after it was set.
    delay_breaks = [t + td for t in ticks[:-1]]

    def delayed(s: int) -> np.ndarray:
        # The sample in force at s - t_d; the rest torque before the first sample.
        j = bisect.bisect_right(ticks, s - td, 0, n) - 1
        return tau_0 if j < 0 else u[j]

    x = params.initial_state()
    out = np.empty((n + 1, 9))
    out[0] = x
    for k in range(n):
        a, b = ticks[k], ticks[k + 1]
        lo = bisect.bisect_right(delay_breaks, a)
        hi = bisect.bisect_left(delay_breaks, b)
        edges = [a, *delay_breaks[lo:hi], b]
        for p0, p1 in zip(edges[:-1], edges[1:]):
            ud = delayed(p0)
            dk = d[k]
            sol = solve_ivp(
                lambda _t, y: vector_field(y, J, T_a, ud, dk),
                (p0 / NS, p1 / NS),
                x,
                method=method,
                rtol=rtol,
                atol=atol,
            )
            if not sol.success:
                raise RuntimeError(f"solve_ivp failed on [{p0}, {p1}] ns: {sol.message}")
            x = sol.y[:, -1]
        out[k + 1] = x
    return out


def delayed_samples(params: PlantParameters, ticks: list[int], u: np.ndarray) -> np.ndarray:
    """u(t_k - t_d) at every communication point t_k (k < N), right-continuous."""
    td = seconds_to_ticks(params.t_d)
    tau_0 = np.asarray(params.tau_0, dtype=float)
    n = len(ticks) - 1
    res = np.empty((n, 3))
    for k in range(n):
        j = bisect.bisect_right(ticks, ticks[k] - td, 0, n) - 1
        res[k] = tau_0 if j < 0 else u[j]
    return res


# --- derivatives of the lumped disturbances along the vector field ----------------------------
#
# The FMU outputs f1_d1, f1_d2, f2_d1 analytically. Here they are computed without any hand
# derivation: the directional derivative of a function g along the plant's vector field F,
# (D_F g)(x) = grad g(x) . F(x), by the complex step (exact to rounding) for the first
# derivative, and by a Richardson-extrapolated central difference of that for the second.


def _f1_f2(x, J, d):
    """f1, f2 of docs/equations.md for a real or complex state (numpy functions only)."""
    phi, theta = x[0], x[1]
    w = x[3:6]
    wx, wy, wz = w
    sphi, cphi, ctheta, ttheta = np.sin(phi), np.cos(phi), np.cos(theta), np.tan(theta)
    theta_dot = np.array(
        [
            wx + wy * sphi * ttheta + wz * cphi * ttheta,
            wy * cphi - wz * sphi,
            wy * sphi / ctheta + wz * cphi / ctheta,
        ]
    )
    return theta_dot - w, -np.cross(w, J * w) + d


def _complex_field(x, J, T_a, u_delayed, d):
    w = x[3:6]
    tau = x[6:9]
    phi, theta = x[0], x[1]
    wx, wy, wz = w
    sphi, cphi, ctheta, ttheta = np.sin(phi), np.cos(phi), np.cos(theta), np.tan(theta)
    kin = np.array(
        [
            wx + wy * sphi * ttheta + wz * cphi * ttheta,
            wy * cphi - wz * sphi,
            wy * sphi / ctheta + wz * cphi / ctheta,
        ]
    )
    w_dot = (-np.cross(w, J * w) + tau + d) / J
    tau_dot = (u_delayed - tau) / T_a
    return np.concatenate((kin, w_dot, tau_dot))


def truth_derivatives(x, J, T_a, u_delayed, d):
    """(f1_d1, f1_d2, f2_d1) at state x: d/dt along the field with the delayed command in
    force just after the instant (the right derivative of tau) and d held."""
    x = np.asarray(x, dtype=float)
    J = np.asarray(J, dtype=float)

    def field(y):
        return _complex_field(y, J, T_a, u_delayed, d)

    def d1(y):
        # complex step: Im(g(y + i e F(y))) / e = grad g . F, with no cancellation
        e = 1e-30
        f1c, f2c = _f1_f2(y + 1j * e * field(y).real, J, d)
        return f1c.imag / e, f2c.imag / e

    f1_d1, f2_d1 = d1(x)
    F = field(x).real

    def along(s):
        return d1(x + s * F)[0]

    # Step scaled to the state so that x + s F moves it by ~1e-3 relative.
    s = 1e-3 * max(1.0, float(np.max(np.abs(x)))) / max(float(np.max(np.abs(F))), 1e-12)
    D = lambda s: (along(s) - along(-s)) / (2 * s)  # noqa: E731
    f1_d2 = (4 * D(s / 2) - D(s)) / 3
    return f1_d1, f1_d2, f2_d1
