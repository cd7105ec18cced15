"""Every body's state in one call, every robot's force back in one call, and the space's step.

Reading ``body.velocity`` and friends one body at a time pays Python's overhead per property;
``pymunk.batch`` copies the fields of every body of the space into one buffer, and back, in the
space's own body order: the dynamic and kinematic bodies in the order they were added, then the
static body (which takes the zero force it is given).

A sub-step makes three such calls, and the Python around them is most of their cost: each
``pymunk.batch`` call builds a C struct and looks up a function pointer, and ``Space.step``
runs its queues of deferred changes and post-step callbacks, which a ``World`` never fills.
``BodyStates`` therefore builds the structs once and calls the same Chipmunk functions
through pymunk's own cffi module: the same C calls on the same data, so the same bits.
``step`` locks the space as ``Space.step`` does, and leaves to ``Space.step`` whatever pymunk
has queued, before or after. The arrays are sized for the bodies at
construction: adding or removing one afterwards is refused.

``pymunk.batch`` is marked experimental and the cffi module is pymunk's own, so ``BodyStates``
checks at construction that the body order, the record layouts and the writes are what it
relies on, failing loudly if a pymunk upgrade changed them. It needs ``get_body_layout``,
which ``pymunk.batch`` has from pymunk 7.4 on: ``AVAILABLE`` says whether this pymunk has it
(``sandbox.physics.world`` runs the Python path where it does not).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pymunk
import pymunk.batch as batch
from pymunk._chipmunk_cffi import ffi, lib

from sandbox.physics.hydro import COL_PSI, COL_R, COL_VX, COL_VY, COL_X, COL_Y

Fields = batch.BodyFields
STATE = Fields.POSITION | Fields.ANGLE | Fields.VELOCITY | Fields.ANGULAR_VELOCITY
FORCES = Fields.FORCE | Fields.TORQUE
SPARE_SLOTS = 8  # floats past the last record (see BodyStates.__init__)
AVAILABLE = hasattr(batch, "get_body_layout")  # pymunk >= 7.4


class BodyStates:
    """Batched reads of position, angle, velocity and yaw rate; batched writes of force, torque;
    the space's step."""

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
        # What pymunk.batch.get_space_bodies and set_space_bodies build on every call, once.
        self._c_space, self._threaded = space._space, space.threaded  # fixed at construction
        self._bodies, self._count = space._bodies, len(space._bodies)
        self._get = (
            _batched(STATE, self._in),
            ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched"),
        )
        self._set = (
            _batched(FORCES, self._out),
            ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched"),
        )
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
            or self.space.sleep_time_threshold != math.inf  # sleeping bodies iterate last
            or (bodies and list(self.read()[0, self.columns]) != _state(bodies[0]))
            or (bodies and not self._writes(bodies[0]))
        ):
            raise RuntimeError(
                f"pymunk {pymunk.version}: pymunk.batch changed its body order, its record layout "
                "or where it writes, or the space lets bodies sleep; "
                "run forcing='python' or update sandbox/physics/bodies.py"
            )

    def _writes(self, body: pymunk.Body) -> bool:
        """Whether ``write_forces`` sets ``body``'s force and torque from row 0 of ``forces``
        (left zero again afterwards, as a step would leave it)."""
        self.forces[0] = 1.0, 2.0, 3.0
        self.write_forces()
        landed = tuple(body.force) == (1.0, 2.0) and body.torque == 3.0
        self.forces[0] = 0.0
        self.write_forces()
        return landed

    def read(self) -> np.ndarray:
        """(n_bodies, stride) records, ``columns`` says where each value is: ``records``, which
        the next ``read`` overwrites (``pymunk.batch.get_space_bodies``)."""
        if len(self._bodies) != self._count:
            raise self._changed()
        data, visit = self._get
        data.floatArray.num = 0
        lib.cpSpaceEachBody(self._c_space, visit, data)
        return self.records

    def write_forces(self) -> None:
        """Hand ``forces`` to pymunk, one row per body in the same order as ``read``
        (``pymunk.batch.set_space_bodies``), after a ``read`` of the same bodies."""
        data, visit = self._set
        data.floatArray.num = 0
        lib.cpSpaceEachBody(self._c_space, visit, data)

    def _changed(self) -> RuntimeError:
        """The error of a ``read`` once bodies were added or removed: the arrays are sized for
        the bodies there were, and Chipmunk would write past them."""
        return RuntimeError(
            f"the space holds {len(self._bodies)} bodies, BodyStates was built for "
            f"{self._count}: build a new BodyStates after adding or removing bodies"
        )

    def step(self, dt: float) -> None:
        """``space.step(dt)``: straight into Chipmunk when pymunk has nothing queued for it.

        The space is locked during the step, as ``Space.step`` locks it, so that a collision
        callback that adds or removes something has it deferred; whatever a callback queued
        is then done by ``Space.step(0)``, which runs pymunk's own bookkeeping and no physics
        (Chipmunk does not step a zero time step)."""
        space = self.space
        if self._threaded or _queued(space):
            space.step(dt)
            return
        space._locked = True
        try:
            lib.cpSpaceStep(self._c_space, dt)
        finally:
            space._locked = False
        if space._add_later or space._remove_later or space._post_step_callbacks:
            space.step(0.0)


def _queued(space: pymunk.Space) -> bool:
    """Whether ``Space.step`` has work of its own to do besides Chipmunk's step: new bodies to
    check, changes deferred during a step, removed shapes to release, post-step callbacks."""
    return bool(
        space._bodies_to_check
        or space._add_later
        or space._remove_later
        or space._removed_shapes
        or space._post_step_callbacks
    )


def _batched(fields: batch.BodyFields, buffer: batch.Buffer):
    """The C struct ``pymunk.batch`` passes to Chipmunk's body iterator for ``fields``."""
    data = ffi.new("pmBatchedData *")
    data.fields = fields.value
    data.floatArray, data.intArray = buffer._float_arr, buffer._int_arr
    return data


def _state(body: pymunk.Body) -> list[float]:
    """(x, y, psi, vx, vy, r) of ``body``, read property by property."""
    return [*body.position, body.angle, *body.velocity, body.angular_velocity]
