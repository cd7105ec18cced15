"""Compiled geometry kernels: sonar rays and hull clearance against circles and segments.

The world hands these kernels flat arrays, circles as rows (x, y, r, owner) and segments as
rows (ax, ay, bx, by), so one call serves every robot of a step. ``owner`` is the index of the
robot a circle belongs to (-1 for obstacles); a robot's rays and clearance skip its own hull.
One call casts every ray of every robot, instead of one ``segment_query_first`` from Python
per ray. The tests check them against pymunk's own queries.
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
    if cos_min <= -1.0:  # no incidence limit; -(n . d) is never below -1 here
        return t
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
    if cos_min <= -1.0:  # no incidence limit, and an |cos| is never below -1
        return t
    length = math.sqrt(ex * ex + ey * ey)
    if abs(dx * ey - dy * ex) / length < cos_min:  # |cos| of the angle to the normal
        return math.inf
    return t


@njit(cache=True)
def _in_box(xlo, ylo, xhi, yhi, owner, circles, segments, from_c, nfc, from_s, nfs, to_c, to_s):
    """Copy into ``to_c``/``to_s`` the listed circles and segments (indices ``from_c[:nfc]``,
    ``from_s[:nfs]``) whose bounding box meets the box (xlo, ylo)-(xhi, yhi), skipping
    ``owner``'s hull; return the two counts. A shape left out has no point inside the box."""
    nc = 0
    for m in range(nfc):
        k = from_c[m]
        x, y, r = circles[k, 0], circles[k, 1], circles[k, 2]
        if (
            circles[k, 3] != owner
            and x + r >= xlo
            and x - r <= xhi
            and y + r >= ylo
            and y - r <= yhi
        ):
            to_c[nc] = k
            nc += 1
    ns = 0
    for m in range(nfs):
        k = from_s[m]
        ax, ay, bx, by = segments[k, 0], segments[k, 1], segments[k, 2], segments[k, 3]
        if max(ax, bx) >= xlo and min(ax, bx) <= xhi and max(ay, by) >= ylo and min(ay, by) <= yhi:
            to_s[ns] = k
            ns += 1
    return nc, ns


@njit(cache=True)
def _index_lists(circles, segments):
    """Index arrays for the culling: every circle, every segment, and four scratch lists."""
    nc, ns = circles.shape[0], segments.shape[0]
    lists = np.empty((3, nc + ns), dtype=np.int64)
    for k in range(nc + ns):
        lists[0, k] = k if k < nc else k - nc
    return lists[0, :nc], lists[0, nc:], lists[1, :nc], lists[1, nc:], lists[2, :nc], lists[2, nc:]


@njit(cache=True)
def _first_hit(ox, oy, dx, dy, circles, near_c, nc, segments, near_s, ns, max_range, cos_min):
    """Distance along a unit ray to the first of the listed shapes it hits, capped at max_range."""
    best = max_range
    for m in range(nc):
        c = circles[near_c[m]]
        best = min(best, _ray_circle(ox, oy, dx, dy, c[0], c[1], c[2], cos_min))
    for m in range(ns):
        s = segments[near_s[m]]
        best = min(best, _ray_segment(ox, oy, dx, dy, s[0], s[1], s[2], s[3], cos_min))
    return best


# Slack on culling boxes (m): far above the rounding of a coordinate, far below any gap.
CULL_SLACK_M = 1e-6
AXES = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))  # at 0, 90, 180, 270 deg


@njit(cache=True)
def _fan_box(ox, oy, cl, sl, ch, sh, length):
    """The bounding box (xlo, ylo, xhi, yhi), grown by the slack, of the circular sector from
    (ox, oy) of radius ``length`` that turns counter-clockwise from the unit direction
    (``cl``, ``sl``) to (``ch``, ``sh``), at most half a turn. It holds every ray of the fan up
    to ``length``. The directions may carry rounding errors: the slack is far above them."""
    xlo, xhi = min(ox, ox + length * cl), max(ox, ox + length * cl)
    ylo, yhi = min(oy, oy + length * sl), max(oy, oy + length * sl)
    xlo, xhi = min(xlo, ox + length * ch), max(xhi, ox + length * ch)
    ylo, yhi = min(ylo, oy + length * sh), max(yhi, oy + length * sh)
    # The axis directions inside the sector: left of the first direction, right of the last.
    for k in range(4):
        ax, ay = AXES[k]
        if cl * ay - sl * ax >= -1e-9 and ax * sh - ay * ch >= -1e-9:
            ex, ey = ox + length * ax, oy + length * ay
            xlo, xhi, ylo, yhi = min(xlo, ex), max(xhi, ex), min(ylo, ey), max(yhi, ey)
    s = CULL_SLACK_M
    return xlo - s, ylo - s, xhi + s, yhi + s


@njit(cache=True)
def _fan(ox, oy, dx, dy, circles, near_c, nc, segments, near_s, ns, max_range, cos_min, best):
    """Nearest echo of a fan of unit rays (``dx``, ``dy``) from (ox, oy) at the listed shapes,
    capped at max_range. Shape by shape, each against every ray (``best`` holds each ray's
    nearest so far): the inner loop over rays is short and branch-light, which the compiler
    turns into much faster code than ray by ray over the shapes."""
    best[:] = max_range
    for q in range(nc):
        k = near_c[q]
        cx, cy, r = circles[k, 0], circles[k, 1], circles[k, 2]
        for m in range(dx.shape[0]):
            best[m] = min(best[m], _ray_circle(ox, oy, dx[m], dy[m], cx, cy, r, cos_min))
    for q in range(ns):
        k = near_s[q]
        ax, ay, bx, by = segments[k, 0], segments[k, 1], segments[k, 2], segments[k, 3]
        for m in range(dx.shape[0]):
            best[m] = min(best[m], _ray_segment(ox, oy, dx[m], dy[m], ax, ay, bx, by, cos_min))
    nearest = max_range
    for m in range(dx.shape[0]):
        nearest = min(nearest, best[m])
    return nearest


@njit(cache=True)
def sense(poses, mounts, offsets, hull_radius, circles, segments, max_range, cos_min):
    """Nearest echo per beam: an (n_robots, n_beams) array of ranges from the hull ring.

    Beam j of robot i sits on the ring at ``mounts[j]`` from the bow and casts one ray per
    entry of ``offsets`` (radians around the beam axis); the beam reads its shortest ray.
    Rays are cast only against the shapes that can echo within the range: first those within
    ``hull_radius + max_range`` of the robot's centre, then, per beam, those that meet the
    bounding box of its fan of rays; a beam with none reads max_range without casting. The
    readings are those of casting every ray against every shape (``cast``), bit for bit, at a
    cost that grows with the shapes nearby, not with all of them.
    """
    out = np.empty((poses.shape[0], mounts.shape[0]))
    all_c, all_s, near_c, near_s, beam_c, beam_s = _index_lists(circles, segments)
    nac, nas = all_c.shape[0], all_s.shape[0]
    widest_cw, widest_ccw = offsets[0], offsets[0]
    for o in offsets:
        widest_cw, widest_ccw = min(widest_cw, o), max(widest_ccw, o)
    reach = hull_radius + max_range + CULL_SLACK_M
    # The fan's edges turned from the beam's axis, to rotate each axis into them without trig.
    cw_c, cw_s = math.cos(widest_cw), math.sin(widest_cw)
    ccw_c, ccw_s = math.cos(widest_ccw), math.sin(widest_ccw)
    dx, dy, best = (
        np.empty(offsets.shape[0]),
        np.empty(offsets.shape[0]),
        np.empty(offsets.shape[0]),
    )
    for i in range(poses.shape[0]):
        x, y, psi = poses[i, 0], poses[i, 1], poses[i, 2]
        xlo, ylo, xhi, yhi = x - reach, y - reach, x + reach, y + reach
        nc, ns = _in_box(
            xlo, ylo, xhi, yhi, i, circles, segments, all_c, nac, all_s, nas, near_c, near_s
        )
        for j in range(mounts.shape[0]):
            a = psi + mounts[j]
            ca, sa = math.cos(a), math.sin(a)
            ox, oy = x + hull_radius * ca, y + hull_radius * sa
            cl, sl = ca * cw_c - sa * cw_s, sa * cw_c + ca * cw_s
            ch, sh = ca * ccw_c - sa * ccw_s, sa * ccw_c + ca * ccw_s
            xlo, ylo, xhi, yhi = _fan_box(ox, oy, cl, sl, ch, sh, max_range)
            bc, bs = _in_box(
                xlo, ylo, xhi, yhi, i, circles, segments, near_c, nc, near_s, ns, beam_c, beam_s
            )
            if bc + bs == 0:  # no shape in the fan: no echo
                out[i, j] = max_range
                continue
            for m in range(offsets.shape[0]):
                t = a + offsets[m]
                if t == a:  # along the axis: the same cosine and sine, bit for bit
                    dx[m], dy[m] = ca, sa
                else:
                    dx[m], dy[m] = math.cos(t), math.sin(t)
            out[i, j] = _fan(
                ox, oy, dx, dy, circles, beam_c, bc, segments, beam_s, bs, max_range, cos_min, best
            )
    return out


@njit(cache=True)
def cast(origins, directions, owners, circles, segments, max_range, cos_min):
    """First-hit distance of each ray (rows of ``origins``/``directions``) against every shape
    but its owner's hull, capped at max_range: the brute-force reference for ``sense``."""
    out = np.empty(origins.shape[0])
    all_c, all_s, every_c, every_s, _, _ = _index_lists(circles, segments)
    inf = math.inf
    for k in range(origins.shape[0]):
        nc, ns = _in_box(
            -inf, -inf, inf, inf, owners[k], circles, segments,
            all_c, all_c.shape[0], all_s, all_s.shape[0], every_c, every_s,
        )  # fmt: skip
        ox, oy, dx, dy = origins[k, 0], origins[k, 1], directions[k, 0], directions[k, 1]
        out[k] = _first_hit(
            ox, oy, dx, dy, circles, every_c, nc, segments, every_s, ns, max_range, cos_min
        )
    return out


@njit(cache=True)
def _gap(px, py, circles, near_c, nc, segments, near_s, ns):
    """Distance from (px, py) to the nearest surface of the listed shapes (inf if none)."""
    best = math.inf
    for m in range(nc):
        k = near_c[m]
        best = min(best, math.hypot(px - circles[k, 0], py - circles[k, 1]) - circles[k, 2])
    for m in range(ns):
        k = near_s[m]
        ax, ay, bx, by = segments[k, 0], segments[k, 1], segments[k, 2], segments[k, 3]
        ex, ey = bx - ax, by - ay
        u = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey)
        u = min(max(u, 0.0), 1.0)
        best = min(best, math.hypot(px - ax - u * ex, py - ay - u * ey))
    return best


# Clearance looks this far (m) around a robot first, and at everything only when nothing is.
CLEARANCE_REACH_M = 1.0


@njit(cache=True)
def clearance(positions, hull_radius, circles, segments):
    """Distance from each robot's hull to the nearest other surface (negative = overlap).

    Shapes outside the box of half-side ``CLEARANCE_REACH_M`` around a robot are farther than
    that; when one inside is nearer, the nearest is among them, and only they are measured."""
    out = np.empty(positions.shape[0])
    all_c, all_s, near_c, near_s, _, _ = _index_lists(circles, segments)
    nac, nas = all_c.shape[0], all_s.shape[0]
    r, inf = CLEARANCE_REACH_M, math.inf
    for i in range(positions.shape[0]):
        px, py = positions[i, 0], positions[i, 1]
        nc, ns = _in_box(
            px - r, py - r, px + r, py + r, i, circles, segments,
            all_c, nac, all_s, nas, near_c, near_s,
        )  # fmt: skip
        best = _gap(px, py, circles, near_c, nc, segments, near_s, ns)
        if best > r - CULL_SLACK_M:  # nothing near: measure everything
            nc, ns = _in_box(
                -inf, -inf, inf, inf, i, circles, segments,
                all_c, nac, all_s, nas, near_c, near_s,
            )  # fmt: skip
            best = _gap(px, py, circles, near_c, nc, segments, near_s, ns)
        out[i] = best - hull_radius
    return out
