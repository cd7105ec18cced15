"""Every body's state in one call and every robot's force back in one call, via ``pymunk.batch``.

Reading ``body.velocity`` and friends one body at a time costs about a microsecond per
property; ``pymunk.batch`` copies the fields of every body of the space into one buffer, and
back, in the space's own body order: the dynamic and kinematic bodies in the order they were
added, then the static body (which takes the zero force it is given). ``pymunk.batch`` is
marked experimental, so pymunk's minor version is pinned in ``pyproject.toml``, and
``BodyStates`` checks at construction that the order and the layout are what it relies on,
failing loudly if a pymunk upgrade changed them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pymunk
import pymunk.batch as batch

from sandbox.hydro import COL_PSI, COL_R, COL_VX, COL_VY, COL_X, COL_Y

Fields = batch.BodyFields
STATE = Fields.POSITION | Fields.ANGLE | Fields.VELOCITY | Fields.ANGULAR_VELOCITY
FORCES = Fields.FORCE | Fields.TORQUE
SPARE_SLOTS = 8  # floats past the last record (see BodyStates.__init__)


class BodyStates:
    """Batched reads of position, angle, velocity and yaw rate; batched writes of force, torque."""

    def __init__(self, space: pymunk.Space, bodies: Sequence[pymunk.Body]):
        self.space = space
        layout = batch.get_body_layout(STATE)
        self.stride = layout.float_stride
        (pos, _), (angle, _) = layout[Fields.POSITION], layout[Fields.ANGLE]
        (vel, _), (rate, _) = layout[Fields.VELOCITY], layout[Fields.ANGULAR_VELOCITY]
        columns = [0] * 6
        columns[COL_X], columns[COL_Y], columns[COL_PSI] = pos, pos + 1, angle
        columns[COL_VX], columns[COL_VY], columns[COL_R] = vel, vel + 1, rate
        self.columns = np.array(columns, dtype=np.int64)
        ids = batch.Buffer()
        batch.get_space_bodies(space, Fields.BODY_ID, ids)
        order = list(memoryview(ids.int_buf()).cast("P"))
        self.forces = np.zeros((len(order), 3))  # fx, fy (N), torque (N m) per record
        # pymunk writes the records straight into this array. Its push grows (reallocates) the
        # array once fewer than three slots are left, so the spare slots keep it from ever
        # doing so on memory numpy owns; _check makes sure the records land here (not NaN).
        self._storage = np.full(len(order) * self.stride + SPARE_SLOTS, np.nan)
        self.records = self._storage[: len(order) * self.stride].reshape(-1, self.stride)
        self._in, self._out = batch.Buffer(), batch.Buffer()
        self._in.set_float_buf(self._storage)
        self._out.set_float_buf(self.forces)  # pymunk reads this array itself, no copy
        self._check(order, bodies)

    def _check(self, order: list[int], bodies: Sequence[pymunk.Body]) -> None:
        force = batch.get_body_layout(FORCES)
        n = len(bodies)
        if (
            order[:n] != [b.id for b in bodies]
            or not set(order[n:]) <= {self.space.static_body.id}
            or force.float_stride != 3
            or force[Fields.FORCE] != (0, 2)
            or force[Fields.TORQUE] != (2, 1)
            or self.stride != 6
            or (bodies and list(self.read()[0, self.columns]) != _state(bodies[0]))
        ):
            raise RuntimeError(
                f"pymunk {pymunk.version}: pymunk.batch changed its body order, its record layout "
                "or where it writes; "
                "pin the pymunk version in pyproject.toml or update sandbox/bodies.py"
            )

    def read(self) -> np.ndarray:
        """(n_bodies, stride) records, ``columns`` says where each value is: ``records``, which
        the next ``read`` overwrites."""
        self._in.clear()
        batch.get_space_bodies(self.space, STATE, self._in)
        return self.records

    def write_forces(self) -> None:
        """Hand ``forces`` to pymunk, one row per body in the same order as ``read``."""
        batch.set_space_bodies(self.space, FORCES, self._out)


def _state(body: pymunk.Body) -> list[float]:
    """(x, y, psi, vx, vy, r) of ``body``, read property by property."""
    return [*body.position, body.angle, *body.velocity, body.angular_velocity]
