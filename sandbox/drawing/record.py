"""Episode recording: run a PettingZoo parallel env and save its frames as a GIF or an MP4.

``record(env, policy, path)`` calls ``policy(agent, obs)`` once per live agent and step, with
the agent's name (``"sur_0"``) and its own observation, and sends what it returns as that
agent's action: ``lambda agent, obs: controller.act(obs)`` records one of ``agents``'
controllers, ``lambda agent, obs: env.action_space(agent).sample()`` random actions.

GIFs need only imageio with pillow, both core dependencies. MP4s need ffmpeg through the
optional ``imageio-ffmpeg`` (``pip install 'sur-sandbox[video]'``); the format is checked
before an episode is run, so a long episode is never simulated for a file that cannot be
written.
"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import imageio.v3 as iio
import numpy as np

FORMATS = (".gif", ".mp4")
VIDEO_EXTRA = "pip install 'sur-sandbox[video]'"


def check_path(path: str | os.PathLike) -> Path:
    """``path`` as a ``Path`` if its extension is one we can write here; else a one-line error."""
    path = Path(path)
    ext = path.suffix.lower()
    if ext not in FORMATS:
        raise ValueError(
            f"cannot save an animation as {path.name!r}: extension {ext or '(none)'!r} is not "
            f"one of {list(FORMATS)}"
        )
    if ext == ".mp4" and importlib.util.find_spec("imageio_ffmpeg") is None:
        raise ImportError(f"writing {path.name!r} needs imageio-ffmpeg: {VIDEO_EXTRA}")
    return path


class Frames:
    """Collects an episode's frames with bounded memory: past ``max_frames`` it drops every
    other frame kept and keeps one in two from then on, so a long episode becomes an
    animation of at most ``max_frames`` frames still played in real time (see ``fps``)."""

    def __init__(self, fps: float = 10, max_frames: int = 300):
        self.frames: list[np.ndarray] = []
        self.stride, self._seen, self._fps, self._max = 1, 0, fps, max_frames

    def append(self, frame: np.ndarray) -> None:
        if self._seen % self.stride == 0:
            self.frames.append(frame)
            if len(self.frames) > self._max:
                self.frames, self.stride = self.frames[::2], 2 * self.stride
        self._seen += 1

    @property
    def fps(self) -> float:
        """Frames per second that keep the kept frames in real time."""
        return self._fps / self.stride


def save_animation(frames: Sequence[np.ndarray], path: str | os.PathLike, fps: float = 10) -> Path:
    """Write ``frames`` (each height x width x 3 uint8) to ``path``, GIF or MP4 by extension.

    GIFs loop forever and show each frame for 1000 / fps ms (pillow rounds to 10 ms).
    """
    path = check_path(path)
    if len(frames) == 0:
        raise ValueError(f"no frames to save to {path.name!r}")
    if fps <= 0:
        raise ValueError(f"fps={fps} must be > 0")
    if path.suffix.lower() == ".gif":
        iio.imwrite(path, np.stack(frames), duration=1000 / fps, loop=0)
    else:
        iio.imwrite(path, np.stack(frames), plugin="FFMPEG", fps=fps)
    return path


def record(
    env: Any,
    policy: Callable[[str, Any], Any],
    path: str | os.PathLike,
    seed: int | None = None,
    max_steps: int | None = None,
    fps: float = 10,
) -> Path:
    """Run one episode of ``env`` with ``policy(agent, observation) -> action``; save it.

    ``env`` is a PettingZoo ParallelEnv made with ``render_mode="rgb_array"``. The episode
    ends when no agent is left or after ``max_steps`` steps; the animation holds the frame
    after the reset and one after every step (thinned past 300 frames, see ``Frames``).
    Returns the path written.
    """
    path = check_path(path)
    obs, _ = env.reset(seed=seed)
    frames = Frames(fps)
    frames.append(_render(env))
    steps = 0
    while env.agents and (max_steps is None or steps < max_steps):
        actions = {agent: policy(agent, obs[agent]) for agent in env.agents}
        obs, *_ = env.step(actions)
        frames.append(_render(env))
        steps += 1
    return save_animation(frames.frames, path, frames.fps)


def _render(env: Any) -> np.ndarray:
    frame = env.render()
    if frame is None:
        raise ValueError("env.render() returned None: make the env with render_mode='rgb_array'")
    return frame
