"""Compiled geometry kernels: sonar rays and hull clearance against circles and segments.

The world hands these kernels flat arrays, circles as rows (x, y, r, owner) and segments as
rows (ax, ay, bx, by), so one call serves every robot of a step. ``owner`` is the index of the
robot a circle belongs to (-1 for obstacles); a robot's rays and clearance skip its own hull.
Casting from Python one ``segment_query_first`` at a time costs about 100 us per robot per step;
these kernels take a few microseconds. The tests check them against pymunk's own queries.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _ray_circle(ox, oy, dx, dy, cx, cy, r, cos_min):
    """Distance along a unit ray to a circle, or inf (miss, behind, or too oblique)."""
    fx, fy = ox - cx, oy - cy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    if c <= 0.0:  # the origin is inside the circle (two bodies overlap)
        return 0.0
    disc = b * b - c
    if b > 0.0 or disc < 0.0:
        return math.inf
    t = -b - math.sqrt(disc)
    nx, ny = (fx + t * dx) / r, (fy + t * dy) / r
    if -(nx * dx + ny * dy) < cos_min:
        return math.inf
    return t


@njit(cache=True)
def _ray_segment(ox, oy, dx, dy, ax, ay, bx, by, cos_min):
    """Distance along a unit ray to a segment, or inf."""
    ex, ey = bx - ax, by - ay
    denom = dx * ey - dy * ex
    if denom == 0.0:
        return math.inf
    wx, wy = ax - ox, ay - oy
    t = (wx * ey - wy * ex) / denom
    s = (wx * dy - wy * dx) / denom
    if t < 0.0 or s < 0.0 or s > 1.0:
        return math.inf
    length = math.sqrt(ex * ex + ey * ey)
    if abs(dx * ey - dy * ex) / length < cos_min:  # |cos| of the angle to the normal
        return math.inf
    return t


@njit(cache=True)
def _first_hit(ox, oy, dx, dy, owner, circles, segments, max_range, cos_min):
    best = max_range
    for i in range(circles.shape[0]):
        if circles[i, 3] != owner:
            t = _ray_circle(ox, oy, dx, dy, circles[i, 0], circles[i, 1], circles[i, 2], cos_min)
            best = min(best, t)
    for i in range(segments.shape[0]):
        s = segments[i]
        best = min(best, _ray_segment(ox, oy, dx, dy, s[0], s[1], s[2], s[3], cos_min))
    return best


@njit(cache=True)
def cast(origins, directions, owners, circles, segments, max_range, cos_min):
    """First-hit distance of each ray (rows of ``origins``/``directions``), capped at max_range."""
    out = np.empty(origins.shape[0])
    for k in range(origins.shape[0]):
        out[k] = _first_hit(
            origins[k, 0],
            origins[k, 1],
            directions[k, 0],
            directions[k, 1],
            owners[k],
            circles,
            segments,
            max_range,
            cos_min,
        )
    return out


@njit(cache=True)
def sense(poses, mounts, offsets, hull_radius, circles, segments, max_range, cos_min):
    """Nearest echo per beam: an (n_robots, n_beams) array of ranges from the hull ring.

    Beam j of robot i sits on the ring at ``mounts[j]`` from the bow and casts one ray per
    entry of ``offsets`` (radians around the beam axis); the beam reads its shortest ray.
    """
    out = np.empty((poses.shape[0], mounts.shape[0]))
    for i in range(poses.shape[0]):
        x, y, psi = poses[i, 0], poses[i, 1], poses[i, 2]
        for j in range(mounts.shape[0]):
            a = psi + mounts[j]
            ox, oy = x + hull_radius * math.cos(a), y + hull_radius * math.sin(a)
            best = max_range
            for o in offsets:
                d = _first_hit(
                    ox,
                    oy,
                    math.cos(a + o),
                    math.sin(a + o),
                    i,
                    circles,
                    segments,
                    max_range,
                    cos_min,
                )
                best = min(best, d)
            out[i, j] = best
    return out


@njit(cache=True)
def clearance(positions, hull_radius, circles, segments):
    """Distance from each robot's hull to the nearest other surface (negative = overlap)."""
    n = positions.shape[0]
    out = np.empty(n)
    for i in range(n):
        px, py = positions[i, 0], positions[i, 1]
        best = math.inf
        for k in range(circles.shape[0]):
            if circles[k, 3] == i:
                continue
            d = math.hypot(px - circles[k, 0], py - circles[k, 1]) - circles[k, 2]
            best = min(best, d)
        for k in range(segments.shape[0]):
            ax, ay, bx, by = segments[k, 0], segments[k, 1], segments[k, 2], segments[k, 3]
            ex, ey = bx - ax, by - ay
            u = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey)
            u = min(max(u, 0.0), 1.0)
            best = min(best, math.hypot(px - ax - u * ex, py - ay - u * ey))
        out[i] = best - hull_radius
    return out
