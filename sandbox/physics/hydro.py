"""The SUR's horizontal-plane hydrodynamics (Eq. 8), integrated exactly over a physics sub-step.

Eq. 8 with isotropic added mass (a sphere: X_u' = Y_v') is, in the world frame, for a robot in
water moving at u (at its centre) with material acceleration a_f = du/dt + (u . grad) u and
half-vorticity w_f (the water's own rotation rate):

    M dv/dt = F(psi) - (D + D_q |v - u|) (v - u) + M a_f       (translation; M = m + m_a)
    I dr/dt = N - (D_r + D_rq |r - w_f|) (r - w_f)              (yaw)

The M a_f term is the water's pressure gradient acting on the displaced volume (m a_f, for a
neutrally buoyant robot, whose mass is that of the water it displaces) plus the added mass
accelerated with the water (m_a a_f): without it a passive robot would lag a tide and be flung
out of an eddy. The Coriolis terms of Eq. 5 are the body-frame image of this world-frame law,
and the Munk moment (X_u' - Y_v') u v vanishes, so pymunk's world-frame integration needs no
extra terms. docs/environment.md gives the sources and the assumptions.

The water at each robot's centre is sampled once per control period, at its start, and within
the period its velocity advances along its material acceleration (u + a_f t): the water a robot
carried by it meets. Over one sub-step of length dt the thrust, the water's acceleration and the
damping coefficient (its quadratic part taken at the start of the step) are held, and the linear
ODE of the velocity through the water, w = v - u, is solved in closed form: w(dt) = w_inf +
(w - w_inf) exp(-dt D / M), and v(dt) = u + a_f dt + w(dt). That is exact for the paper's
linear damping in a steady uniform current, and for a robot carried with the water, and
unconditionally stable for any dt, including dt much longer than the 0.058 s yaw time constant,
where explicit Euler would blow up. The update is handed to pymunk as the constant force that
produces it, so contacts, which pymunk solves after the velocity update, still act on top.

Two implementations give the same bits: ``Hydrodynamics.forcing``, plain Python for one robot
at a time (the reference), and ``forcing_all``, one compiled kernel for every robot of a world
from the batched body records of ``pymunk.batch``. ``forcing_all`` repeats the reference's
arithmetic operation for operation, so both round alike; the tests compare them bit for bit.
The water at each robot (``WATER`` columns) comes from ``sandbox.physics.currents``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numba import njit

from sandbox.params import RobotParams

# Indices of Hydrodynamics.constants, the packed parameters the kernel reads.
DT, MASS, INERTIA, LIN, QUAD, YAW_LIN, YAW_QUAD, DECAY, YAW_DECAY, MAX_X, MAX_N = range(11)
# Columns of the water at each robot's centre: velocity (m/s), material acceleration (m/s^2),
# half-vorticity (rad/s), world frame.
UX, UY, AX, AY, SPIN = range(5)
WATER = 5
# Indices of the column map handed to the kernel: where each state value sits in a body record.
COL_X, COL_Y, COL_PSI, COL_VX, COL_VY, COL_R = range(6)


class Hydrodynamics:
    """Turns a robot's state and jet command into the pymunk force and torque for one sub-step."""

    def __init__(self, robot: RobotParams, dt_s: float):
        self.dt = dt_s
        self.mass = robot.surge_mass_kg
        self.inertia = robot.yaw_inertia_kgm2
        self.lin = robot.linear_damping_ns_per_m
        self.quad = robot.quadratic_damping_ns2_per_m2
        self.yaw_lin = robot.yaw_damping_nms
        self.yaw_quad = robot.quadratic_yaw_damping_nms2
        self._decay = math.exp(-dt_s * self.lin / self.mass)
        self._yaw_decay = math.exp(-dt_s * self.yaw_lin / self.inertia)
        constants = [0.0] * 11
        constants[DT], constants[MASS], constants[INERTIA] = dt_s, self.mass, self.inertia
        constants[LIN], constants[QUAD] = self.lin, self.quad
        constants[YAW_LIN], constants[YAW_QUAD] = self.yaw_lin, self.yaw_quad
        constants[DECAY], constants[YAW_DECAY] = self._decay, self._yaw_decay
        constants[MAX_X], constants[MAX_N] = robot.max_surge_n, robot.max_yaw_nm
        self.constants = np.array(constants)

    def forcing(
        self,
        vx: float,
        vy: float,
        angle: float,
        r: float,
        surge_n: float,
        yaw_nm: float,
        water: Sequence[float],
        elapsed_s: float = 0.0,
    ) -> tuple[float, float, float, float]:
        """Force (world frame, N) and torque (N m) that advance the state exactly over dt in
        ``water`` (``WATER`` columns) as it was ``elapsed_s`` ago, at the start of the control
        period, and the jets' power |X u_water| + |N r| (W) at the start of the step."""
        ux, uy, ax, ay, spin = water
        ux, uy = ux + ax * elapsed_s, uy + ay * elapsed_s
        rx, ry = vx - ux, vy - uy
        c, s = math.cos(angle), math.sin(angle)
        damp, decay = self.lin, self._decay
        if self.quad:
            damp += self.quad * math.hypot(rx, ry)
            decay = math.exp(-self.dt * damp / self.mass)
        # Steady velocity relative to the water under the held thrust.
        sx = surge_n * c / damp
        sy = surge_n * s / damp
        nvx = (ux + ax * self.dt) + sx + (rx - sx) * decay
        nvy = (uy + ay * self.dt) + sy + (ry - sy) * decay

        ydamp, ydecay = self.yaw_lin, self._yaw_decay
        if self.yaw_quad:
            ydamp += self.yaw_quad * abs(r - spin)
            ydecay = math.exp(-self.dt * ydamp / self.inertia)
        steady_r = spin + yaw_nm / ydamp
        nr = steady_r + (r - steady_r) * ydecay

        k = self.mass / self.dt
        power = abs(surge_n * (rx * c + ry * s)) + abs(yaw_nm * r)
        return k * (nvx - vx), k * (nvy - vy), self.inertia / self.dt * (nr - r), power


@njit(cache=True)
def forcing_all(records, columns, surge_n, yaw_nm, k, water, elapsed_s, out, energy_j):
    """Every robot's ``Hydrodynamics.forcing`` in one call, the same arithmetic in the same order.

    ``records`` (one row per body, robots first) hold the bodies' state at the columns named by
    ``columns`` (``COL_*``); ``k`` is ``Hydrodynamics.constants``; ``water`` (n, ``WATER``) the
    water at each robot's centre at the start of the control period, ``elapsed_s`` ago. Row i of
    ``out`` receives robot i's force x, y (N) and torque (N m); rows past the robots are left
    alone. The jets' work over the sub-step is added to ``energy_j``. The commands are first
    saturated at the jets' limits, as ``World.step`` saturates them robot by robot for
    ``forcing``.
    """
    dt, mass, inertia = k[DT], k[MASS], k[INERTIA]
    for i in range(surge_n.shape[0]):
        vx, vy = records[i, columns[COL_VX]], records[i, columns[COL_VY]]
        angle, r = records[i, columns[COL_PSI]], records[i, columns[COL_R]]
        surge = min(max(surge_n[i], -k[MAX_X]), k[MAX_X])
        yaw = min(max(yaw_nm[i], -k[MAX_N]), k[MAX_N])
        ax, ay, spin = water[i, AX], water[i, AY], water[i, SPIN]
        ux, uy = water[i, UX] + ax * elapsed_s, water[i, UY] + ay * elapsed_s
        rx, ry = vx - ux, vy - uy
        c, s = math.cos(angle), math.sin(angle)
        damp, decay = k[LIN], k[DECAY]
        if k[QUAD]:
            damp += k[QUAD] * math.hypot(rx, ry)
            decay = math.exp(-dt * damp / mass)
        sx = surge * c / damp
        sy = surge * s / damp
        nvx = (ux + ax * dt) + sx + (rx - sx) * decay
        nvy = (uy + ay * dt) + sy + (ry - sy) * decay

        ydamp, ydecay = k[YAW_LIN], k[YAW_DECAY]
        if k[YAW_QUAD]:
            ydamp += k[YAW_QUAD] * abs(r - spin)
            ydecay = math.exp(-dt * ydamp / inertia)
        steady_r = spin + yaw / ydamp
        nr = steady_r + (r - steady_r) * ydecay

        gain = mass / dt
        out[i, 0] = gain * (nvx - vx)
        out[i, 1] = gain * (nvy - vy)
        out[i, 2] = inertia / dt * (nr - r)
        power = abs(surge * (rx * c + ry * s)) + abs(yaw * r)
        energy_j[i] += power * dt
