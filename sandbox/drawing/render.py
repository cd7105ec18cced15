"""Headless pygame drawing of a ``World``: one RGB frame per call, for videos and ``rgb_array``.

pygame is imported only when a ``Renderer`` is made, as Gymnasium's classic-control envs do, so
the physics never needs it; the SDL dummy video driver lets it draw with no display. The parts
that never move (water, tank walls, static obstacles) are drawn once per world onto a base
surface, and each robot's trail is added to that base one segment per frame, so a frame costs
one blit plus the moving parts. World y points up; the screen's points down, so y is flipped.
"""

from __future__ import annotations

import colorsys
import math
import os
from collections.abc import Collection
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np

from sandbox.physics import currents, hydro
from sandbox.physics.shapes import Circle, Rect

if TYPE_CHECKING:
    from sandbox.physics.world import World
    from sandbox.sensing.rig import Rig

Colour = tuple[int, int, int]

PAGE: Colour = (248, 248, 246)  # letterbox and header band around the tank
WATER: Colour = (222, 237, 244)
WALL: Colour = (40, 52, 64)
OBSTACLE: Colour = (156, 142, 120)
OBSTACLE_EDGE: Colour = (100, 88, 72)
MOVER: Colour = (88, 90, 100)  # moving obstacles: dark SUR hulls
MOVER_EDGE: Colour = (30, 32, 38)
ARROW: Colour = (20, 20, 24)
HULL_EDGE: Colour = (25, 25, 30)
HEADING: Colour = (255, 255, 255)
BEAM_IDLE: Colour = (150, 182, 198)  # a beam reading max range: no echo
BEAM_ECHO: Colour = (230, 25, 25)  # a beam with an echo: outline and echo point
BEAM_ECHO_FILL: Colour = (250, 196, 188)
TEXT: Colour = (30, 30, 30)
CURRENT: Colour = (120, 160, 190)  # the water's arrows
PALETTE: tuple[Colour, ...] = (
    (31, 119, 180),  # blue
    (255, 127, 14),  # orange
    (44, 160, 44),  # green
    (148, 103, 189),  # purple
    (227, 119, 194),  # pink
    (188, 189, 34),  # olive
    (23, 190, 207),  # cyan
    (0, 53, 128),  # navy
    (255, 200, 0),  # gold
    (0, 128, 112),  # teal
    (83, 55, 122),  # violet
    (120, 200, 60),  # lime
    (250, 128, 114),  # salmon
    (128, 0, 64),  # maroon
    (0, 90, 40),  # dark green
    (200, 0, 200),  # magenta
)
GOLDEN_ANGLE_DEG = 137.508  # hue step for robots beyond the palette: hues never repeat
FADED_SHARE = 0.3  # a finished robot keeps this share of its colour; the rest is water

MARGIN_PX = 12  # free border around the tank
HEADER_PX = 20  # band above the tank for the time and caption line
FONT_PX = 20
WALL_PX = 3
EDGE_PX = 1  # outline of hulls and obstacles
HEADING_PX = 2
TRAIL_PX = 1
ECHO_PX = 2  # beam axis width when it has an echo
ECHO_DOT_PX = 3
TARGET_PX = 7  # radius of the target ring
TARGET_RING_PX = 2
MIN_RADIUS_PX = 2  # smallest radius drawn (hulls, pillars), for tiny frames
CURRENT_CELLS = 12  # arrows of the current across the tank's longer side
CURRENT_HEAD_PX = 3
ARROW_S = 1.0  # a mover's arrow shows how far it goes in this many seconds
ARROW_PX = 2
ARROW_HEAD_PX = 6
ARC_POINTS = 4  # points along a beam cone's far edge


def robot_colour(index: int) -> Colour:
    """Robot ``index``'s colour: a 16-colour palette, then golden-angle hues for any more."""
    if index < len(PALETTE):
        return PALETTE[index]
    hue = (index * GOLDEN_ANGLE_DEG % 360) / 360
    r, g, b = colorsys.hsv_to_rgb(hue, 0.8, 0.75 if index % 2 else 0.9)
    return round(255 * r), round(255 * g), round(255 * b)


def faded(colour: Colour) -> Colour:
    """``colour`` washed towards the water, for robots whose agent has finished."""
    return tuple(
        round(FADED_SHARE * c + (1 - FADED_SHARE) * w) for c, w in zip(colour, WATER, strict=True)
    )


def _pygame() -> ModuleType:
    """Import pygame for off-screen drawing (no window, no greeting) and start its fonts."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame

    pygame.font.init()
    return pygame


class Renderer:
    """Draws a ``World`` onto an off-screen ``width_px`` x ``height_px`` surface.

    The tank keeps its aspect ratio, centred below a one-line header (time and caption) with a
    margin round it. Call ``frame`` every step: the renderer keeps each robot's trail since the
    start, and clears it on ``reset`` or when it is handed a new world or an earlier time.
    """

    def __init__(self, width_px: int = 640, height_px: int = 512):
        if width_px <= 2 * MARGIN_PX or height_px <= 2 * MARGIN_PX + HEADER_PX:
            raise ValueError(
                f"frame {width_px}x{height_px} px is too small: need more than "
                f"{2 * MARGIN_PX}x{2 * MARGIN_PX + HEADER_PX} px"
            )
        self.width_px, self.height_px = width_px, height_px
        self._pg = _pygame()
        self._font = self._pg.font.Font(None, FONT_PX)
        self._surface = self._pg.Surface((width_px, height_px))
        self._world: World | None = None

    def reset(self) -> None:
        """Forget the trails; the next frame starts them afresh."""
        self._world = None

    # -- the frame ---------------------------------------------------------------------------
    def frame(
        self, world: World, rig: Rig, done: Collection[int] = (), caption: str = ""
    ) -> np.ndarray:
        """Draw ``world`` now, with the beams of ``rig``'s sonar as long as their readings, and
        return it as an (height, width, 3) uint8 RGB array.

        ``done`` holds the indices of robots whose agent finished: they are drawn faded and
        without beams. ``caption`` follows the time on the header line.
        """
        if world is not self._world or world.time_s < self._time_s:
            self._start(world)
        self._time_s = world.time_s
        centres = self._px(world.poses[:, :2])
        self._extend_trails(centres)
        surface = self._surface
        surface.blit(self._base, (0, 0))
        self._draw_current(world)
        colours = [
            faded(robot_colour(i)) if i in done else robot_colour(i) for i in range(len(centres))
        ]
        self._draw_targets(world, colours)
        self._draw_beams(world, rig, done)
        self._draw_movers(world)
        self._draw_robots(world, centres, colours)
        text = f"t = {world.time_s:.1f} s" + (f"   {caption}" if caption else "")
        surface.blit(self._font.render(text, True, TEXT), (MARGIN_PX, (HEADER_PX - FONT_PX) // 2))
        # One copy of the RGB bytes, where surfarray.array3d would need a second for its transpose.
        rgb = bytearray(self._pg.image.tobytes(surface, "RGB"))
        return np.frombuffer(rgb, np.uint8).reshape(self.height_px, self.width_px, 3)

    # -- per-world set-up --------------------------------------------------------------------
    def _start(self, world: World) -> None:
        """Fit the tank to the frame and draw what never moves onto a fresh base surface."""
        xmin, ymin, xmax, ymax = world.spec.bounds
        room_w = self.width_px - 2 * MARGIN_PX
        room_h = self.height_px - 2 * MARGIN_PX - HEADER_PX
        self._scale = min(room_w / (xmax - xmin), room_h / (ymax - ymin))  # px per m
        self._x0 = (self.width_px - (xmax - xmin) * self._scale) / 2
        self._y0 = HEADER_PX + MARGIN_PX + (room_h - (ymax - ymin) * self._scale) / 2
        self._xmin, self._ymax = xmin, ymax
        self._world, self._time_s, self._trail_end = world, world.time_s, None
        pg = self._pg
        self._base = base = pg.Surface((self.width_px, self.height_px))
        base.fill(PAGE)
        corners = self._px(np.array([(xmin, ymax), (xmax, ymin)]))
        tank = pg.Rect(*corners[0], *(corners[1] - corners[0]))
        pg.draw.rect(base, WATER, tank)
        for ob in world.spec.obstacles:
            if isinstance(ob, Circle):
                centre, r = self._px(np.array([(ob.x, ob.y)]))[0], self._len(ob.r)
                pg.draw.circle(base, OBSTACLE, centre, r)
                pg.draw.circle(base, OBSTACLE_EDGE, centre, r, EDGE_PX)
            elif isinstance(ob, Rect):
                corners = self._px(np.array(ob.corners()))
                pg.draw.polygon(base, OBSTACLE, corners)
                pg.draw.polygon(base, OBSTACLE_EDGE, corners, EDGE_PX)
        pg.draw.rect(base, WALL, tank.inflate(2 * WALL_PX, 2 * WALL_PX), WALL_PX)

    def _extend_trails(self, centres: np.ndarray) -> None:
        """Add each robot's step since the last frame to the trails on the base surface."""
        if self._trail_end is not None:
            for i, (a, b) in enumerate(zip(self._trail_end, centres, strict=True)):
                self._pg.draw.line(self._base, robot_colour(i), a, b, TRAIL_PX)
        self._trail_end = centres

    # -- moving parts ------------------------------------------------------------------------
    def _draw_current(self, world: World) -> None:
        """The water's velocity as arrows on a grid, sampled now (they follow a tide), the
        fastest as long as a cell; nothing in still water."""
        xmin, ymin, xmax, ymax = world.spec.bounds
        cell = max(xmax - xmin, ymax - ymin) / CURRENT_CELLS
        xs = np.arange(xmin + cell / 2, xmax, cell)
        ys = np.arange(ymin + cell / 2, ymax, cell)
        points = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
        water = np.zeros((len(points), hydro.WATER))
        currents.flow_all(world.current.rows, *world.current.grid, points, world.time_s, water)
        speed = np.hypot(water[:, 0], water[:, 1])
        fastest = speed.max(initial=0.0)
        if fastest < 1e-9:
            return
        tips = points + water[:, :2] * (0.8 * cell / fastest)
        pg, s = self._pg, self._surface
        for (ax, ay), (bx, by), v in zip(self._px(points), self._px(tips), speed, strict=True):
            if v < 1e-3 * fastest:
                continue
            pg.draw.line(s, CURRENT, (ax, ay), (bx, by))
            angle = math.atan2(by - ay, bx - ax)
            for side in (2.6, -2.6):  # the head: two short strokes back from the tip
                hx = bx + CURRENT_HEAD_PX * math.cos(angle + side)
                hy = by + CURRENT_HEAD_PX * math.sin(angle + side)
                pg.draw.line(s, CURRENT, (bx, by), (hx, hy))

    def _draw_targets(self, world: World, colours: list[Colour]) -> None:
        targets = self._px(np.array([r.target for r in world.spec.robots]).reshape(-1, 2))
        pg, s, d = self._pg, self._surface, TARGET_PX
        for (x, y), colour in zip(targets, colours, strict=True):
            pg.draw.circle(s, colour, (x, y), d, TARGET_RING_PX)
            pg.draw.line(s, colour, (x - d, y), (x + d, y))
            pg.draw.line(s, colour, (x, y - d), (x, y + d))

    def _draw_beams(self, world: World, rig: Rig, done: Collection[int]) -> None:
        """Each beam as a cone from the hull ring as long as its reading; echoes in red."""
        poses, ranges, sonar = world.poses, rig.readings, rig.sonar
        axis = poses[:, 2:3] + sonar.mounts  # (n, beams) world angle of each beam
        ring = poses[:, None, :2] + world.robot.radius_m * _unit(axis)  # (n, beams, 2)
        half = math.radians(sonar.params.aperture_deg) / 2
        fan = axis[..., None] + np.linspace(-half, half, ARC_POINTS)  # (n, beams, k)
        arc = self._px(ring[:, :, None] + ranges[..., None, None] * _unit(fan))
        tip = self._px(ring + ranges[..., None] * _unit(axis))
        ring = self._px(ring)
        echo = ranges < sonar.params.max_range_m
        pg, s = self._pg, self._surface
        for i, j in np.ndindex(ranges.shape):
            if i in done:
                continue
            cone = [ring[i, j], *arc[i, j]]
            if echo[i, j]:
                pg.draw.polygon(s, BEAM_ECHO_FILL, cone)
                pg.draw.polygon(s, BEAM_ECHO, cone, EDGE_PX)
                pg.draw.line(s, BEAM_ECHO, ring[i, j], tip[i, j], ECHO_PX)
                pg.draw.circle(s, BEAM_ECHO, tip[i, j], ECHO_DOT_PX)
            else:
                pg.draw.polygon(s, BEAM_IDLE, cone, EDGE_PX)

    def _draw_movers(self, world: World) -> None:
        """Moving obstacles as grey hulls, each with an arrow from its hull ring along its
        velocity, as long as the path it covers in ARROW_S."""
        states = world.mover_states()
        centres = self._px(states[:, :2])
        pg, s = self._pg, self._surface
        for body, centre, (vx, vy) in zip(world.movers, centres, states[:, 2:], strict=True):
            r = self._len(next(iter(body.shapes)).radius)
            pg.draw.circle(s, MOVER, centre, r)
            pg.draw.circle(s, MOVER_EDGE, centre, r, EDGE_PX)
            length = math.hypot(vx, vy) * ARROW_S * self._scale
            if length > ARROW_HEAD_PX:
                way = np.array((vx, -vy)) / math.hypot(vx, vy)  # screen y is flipped
                tail, tip = centre + r * way, centre + (r + length) * way
                back = tip - ARROW_HEAD_PX * way
                side = ARROW_HEAD_PX / 2 * np.array((-way[1], way[0]))
                pg.draw.line(s, ARROW, tail, back, ARROW_PX)
                pg.draw.polygon(s, ARROW, [tip, back + side, back - side])

    def _draw_robots(self, world: World, centres: np.ndarray, colours: list[Colour]) -> None:
        """Robots as filled hulls in their colour with a white line from centre to bow."""
        r = self._len(world.robot.radius_m)
        bows = centres + r * _unit(-world.poses[:, 2])  # screen y is flipped
        pg, s = self._pg, self._surface
        for centre, bow, colour in zip(centres, bows, colours, strict=True):
            pg.draw.circle(s, colour, centre, r)
            pg.draw.circle(s, HULL_EDGE, centre, r, EDGE_PX)
            pg.draw.line(s, HEADING, centre, bow, HEADING_PX)

    # -- world to screen ---------------------------------------------------------------------
    def _px(self, xy: np.ndarray) -> np.ndarray:
        """Screen pixels of world points, any shape (..., 2)."""
        out = np.empty_like(xy, dtype=float)
        out[..., 0] = self._x0 + (xy[..., 0] - self._xmin) * self._scale
        out[..., 1] = self._y0 + (self._ymax - xy[..., 1]) * self._scale
        return out

    def _len(self, metres: float) -> float:
        return max(MIN_RADIUS_PX, metres * self._scale)


def _unit(angle: np.ndarray) -> np.ndarray:
    """Unit vectors (..., 2) at ``angle`` radians."""
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)
