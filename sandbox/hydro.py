"""The SUR's horizontal-plane hydrodynamics (Eq. 8), integrated exactly over a physics sub-step.

Eq. 8 with isotropic added mass (a sphere: X_u' = Y_v') is, in the world frame,

    M dv/dt = F(psi) - (D + D_q |v - c|) (v - c)          (translation; c = water current)
    I dr/dt = N - (D_r + D_rq |r|) r                       (yaw)

The Coriolis terms of Eq. 5 are the body-frame image of this world-frame law, and the Munk
moment (X_u' - Y_v') u v vanishes, so pymunk's world-frame integration needs no extra terms.

Over one sub-step of length dt the thrust and the damping coefficient (its quadratic part taken
at the start of the step) are held, and the linear ODE is solved in closed form:
v(dt) = v_inf + (v - v_inf) exp(-dt D / M). That is exact for the paper's linear damping and
unconditionally stable for any dt, including dt much longer than the 0.058 s yaw time constant,
where explicit Euler would blow up. The update is handed to pymunk as the constant force that
produces it, so contacts, which pymunk solves after the velocity update, still act on top.
"""

from __future__ import annotations

import math

from sandbox.params import RobotParams


class Hydrodynamics:
    """Turns a robot's state and jet command into the pymunk force and torque for one sub-step."""

    def __init__(self, robot: RobotParams, dt_s: float, current_m_s: tuple[float, float]):
        self.dt = dt_s
        self.mass = robot.surge_mass_kg
        self.inertia = robot.yaw_inertia_kgm2
        self.lin = robot.linear_damping_ns_per_m
        self.quad = robot.quadratic_damping_ns2_per_m2
        self.yaw_lin = robot.yaw_damping_nms
        self.yaw_quad = robot.quadratic_yaw_damping_nms2
        self.cx, self.cy = current_m_s
        self._decay = math.exp(-dt_s * self.lin / self.mass)
        self._yaw_decay = math.exp(-dt_s * self.yaw_lin / self.inertia)

    def forcing(
        self, vx: float, vy: float, angle: float, r: float, surge_n: float, yaw_nm: float
    ) -> tuple[float, float, float, float]:
        """Force (world frame, N) and torque (N m) that advance the state exactly over dt, and
        the jets' power |X u_water| + |N r| (W) at the start of the step."""
        rx, ry = vx - self.cx, vy - self.cy
        c, s = math.cos(angle), math.sin(angle)
        damp, decay = self.lin, self._decay
        if self.quad:
            damp += self.quad * math.hypot(rx, ry)
            decay = math.exp(-self.dt * damp / self.mass)
        # Steady velocity relative to the water under the held thrust.
        sx = surge_n * c / damp
        sy = surge_n * s / damp
        nvx = self.cx + sx + (rx - sx) * decay
        nvy = self.cy + sy + (ry - sy) * decay

        ydamp, ydecay = self.yaw_lin, self._yaw_decay
        if self.yaw_quad:
            ydamp += self.yaw_quad * abs(r)
            ydecay = math.exp(-self.dt * ydamp / self.inertia)
        steady_r = yaw_nm / ydamp
        nr = steady_r + (r - steady_r) * ydecay

        k = self.mass / self.dt
        power = abs(surge_n * (rx * c + ry * s)) + abs(yaw_nm * r)
        return k * (nvx - vx), k * (nvy - vy), self.inertia / self.dt * (nr - r), power
