"""The comparison video of ``bisail adapt``: the original and the adapted motion side by side, with
labels burned in, a camera that shows the change and the objective's obstacles highlighted.

The camera rule (``choose_views``): the camera looks at the mean of the motions' end-effector paths
(both arms, every state), from far enough back that every path point and highlighted obstacle is in
the picture. Each of ``VIEWS`` gets two numbers. Its *visibility*: what the motion moves — each held
object and each hand (the end-effector body and the bodies below it, held objects excluded) — is
measured at ``MEASURE_STATES`` evenly spaced states of every motion; a part's visible fraction is the
number of its pixels in a segmentation render of the whole scene over the number when only the moving
parts are drawn (hidden by a lamp, a shelf or the other arm counts as hidden, off screen as
invisible); a state counts its worst-shown part, the view its worst state. Its *change share*: the
share of the end effectors' displacement between the original and the adapted motion that lies in
the image plane (a top view cannot show a bowl carried lower; 1 when the motions do not differ).
The view with the largest visibility x change share is used; when its visibility is below 1 -
``MAX_OCCLUSION`` (at some state it hides more than that of a part), the next one is rendered below it.
"""

from __future__ import annotations

import textwrap
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass

import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from bisail.core.errors import MissingDependencyError
from bisail.embodiment import DualArm
from bisail.tasks.render import VIEWS, fit_offscreen, free_camera, gl_error, render_states
from bisail.tasks.scene import Scene

ISOLATE_GROUP = 5  # a geom group no scene model uses: the geoms of one measuring pass are moved there
HIGHLIGHT_RGBA = (1.0, 0.1, 0.85, 1.0)  # magenta: no task object has this colour
MAX_OCCLUSION = 0.4  # stack a second view when the best one hides more than this share of the moving parts
MEASURE_STATES = 16  # states of each motion the views are scored at
MEASURE_SIZE = (160, 120)  # width, height of the scoring renders
HOLD_FRAMES = 30  # the last state is held this long with the outcome lines (1.5 s at 20 fps)
MIN_DISTANCE = 0.6  # m: the camera never comes closer than this to what it looks at
TAG_COLOURS = {"original": (90, 90, 90), "adapted": (30, 130, 60)}  # the label box of a panel, by label


@dataclass(frozen=True)
class Panel:
    """One motion of the video: its ``label`` ("original", "adapted"), joints ``q (T, nq)``, grippers
    ``grip (T, 2)`` and the ``outcome`` line its end frames show."""

    label: str
    q: np.ndarray
    grip: np.ndarray
    outcome: str = ""


@dataclass(frozen=True)
class CameraChoice:
    """The views rendered (one, or two stacked, best first), where the camera looks ``lookat (3,)``,
    its ``distance`` (m), and each scored view's ``visibility`` and ``change`` share (both in [0, 1],
    see the module's docstring)."""

    views: tuple[str, ...]
    lookat: np.ndarray
    distance: float
    visibility: dict[str, float]
    change: dict[str, float]

    def line(self) -> str:
        scores = ", ".join(f"{v} {self.visibility[v]:.2f}/{self.change[v]:.2f}" for v in self.visibility)
        return f"camera: {' + '.join(self.views)} (visibility / change share: {scores})"


def _bodies_below(model: mujoco.MjModel, root: int) -> set[int]:
    below = {root}
    for b in range(root + 1, model.nbody):  # a body's parent always has a smaller id
        if model.body_parentid[b] in below:
            below.add(b)
    return below


def _geoms_of(model: mujoco.MjModel, bodies: set[int]) -> np.ndarray:
    return np.flatnonzero(np.isin(model.geom_bodyid, sorted(bodies)))


def moving_parts(robot: DualArm, scene: Scene) -> dict[str, np.ndarray]:
    """The geom ids of each held object and each hand (``left hand``, ``right hand``): what the camera
    must show."""
    m = robot.model
    objects = {m.body(name).id for name in scene.objects}
    parts = {name: _geoms_of(m, {m.body(name).id}) for name, o in scene.objects.items() if o.role == "held"}
    for arm in robot.arms:
        hand = _bodies_below(m, int(m.site_bodyid[arm.site_id])) - objects
        parts[f"{arm.side} hand"] = _geoms_of(m, hand)
    return parts


def object_geoms(robot: DualArm, scene: Scene, names: Sequence[str]) -> dict[str, np.ndarray]:
    """The geom ids of the scene objects ``names`` refer to: an object, or a keypoint of one
    (``shelf.top.center`` -> ``shelf.top``); names of neither (``person``) are left out."""
    out: dict[str, np.ndarray] = {}
    for name in names:
        owners = [o for o in scene.objects if name == o or name.startswith(o + ".")]
        if owners:
            owner = max(owners, key=len)
            out[owner] = _geoms_of(robot.model, {robot.model.body(owner).id})
    return out


@contextmanager
def _isolated(model: mujoco.MjModel, geoms: np.ndarray) -> Iterator[None]:
    """Move ``geoms`` to ``ISOLATE_GROUP`` for a pass (the shared model is restored after)."""
    saved = model.geom_group[geoms].copy()
    model.geom_group[geoms] = ISOLATE_GROUP
    try:
        yield
    finally:
        model.geom_group[geoms] = saved


@contextmanager
def highlighted(model: mujoco.MjModel, geoms: np.ndarray, rgba: Sequence[float] = HIGHLIGHT_RGBA) -> Iterator[None]:
    """Draw ``geoms`` in ``rgba`` (materials off) while inside; the shared model is restored after."""
    saved_rgba, saved_mat = model.geom_rgba[geoms].copy(), model.geom_matid[geoms].copy()
    model.geom_rgba[geoms] = rgba
    model.geom_matid[geoms] = -1
    try:
        yield
    finally:
        model.geom_rgba[geoms], model.geom_matid[geoms] = saved_rgba, saved_mat


def _options() -> tuple[mujoco.MjvOption, mujoco.MjvOption]:
    """Scene options drawing everything, and drawing only ``ISOLATE_GROUP``."""
    everything, alone = mujoco.MjvOption(), mujoco.MjvOption()
    everything.geomgroup[ISOLATE_GROUP] = 1
    alone.geomgroup[:] = 0
    alone.geomgroup[ISOLATE_GROUP] = 1
    return everything, alone


def _segment(renderer: mujoco.Renderer, data: mujoco.MjData, camera, option: mujoco.MjvOption) -> np.ndarray:
    renderer.update_scene(data, camera=camera, scene_option=option)
    seg = renderer.render()
    return np.where(seg[..., 1] == mujoco.mjtObj.mjOBJ_GEOM, seg[..., 0], -1)


def segmentation(
    robot: DualArm, camera: mujoco.MjvCamera, width: int, height: int, only: np.ndarray | None = None
) -> np.ndarray:
    """The geom id at each pixel ``(height, width)`` (-1: background) of the robot's current state; with
    ``only``, of a render that draws just those geoms."""
    fit_offscreen(robot.model, width, height)
    try:
        with mujoco.Renderer(robot.model, height, width) as renderer:
            renderer.enable_segmentation_rendering()
            if only is None:
                return _segment(renderer, robot.data, camera, mujoco.MjvOption())
            with _isolated(robot.model, only):
                return _segment(renderer, robot.data, camera, _options()[1])
    except mujoco.FatalError as exc:
        raise gl_error(exc) from None


def visible_fraction(
    renderer: mujoco.Renderer, robot: DualArm, camera: mujoco.MjvCamera, parts: Mapping[str, np.ndarray]
) -> dict[str, float]:
    """Each part's visible fraction at the robot's current state: its pixels in a segmentation render
    of the scene over its pixels when only ``parts`` are drawn (0 when it is off screen). ``renderer``
    must have segmentation rendering enabled."""
    ids = np.concatenate(list(parts.values()))
    everything, alone = _options()
    with _isolated(robot.model, ids):
        full = _segment(renderer, robot.data, camera, everything)
        solo = _segment(renderer, robot.data, camera, alone)
    out = {}
    for name, geoms in parts.items():
        own = np.isin(solo, geoms).sum()
        out[name] = float(np.isin(full, geoms).sum() / own) if own else 0.0
    return out


def _framing(paths: np.ndarray, anchors: Sequence[np.ndarray], fovy: float) -> tuple[np.ndarray, float]:
    """Where the camera looks (the mean of the end-effector ``paths (P, T, 2, 3)``) and from how far
    (every path point and anchor within the vertical field of view ``fovy`` (deg), 15 cm to spare)."""
    lookat = paths.reshape(-1, 3).mean(axis=0)
    points = np.concatenate([paths.reshape(-1, 3), *(np.reshape(a, (-1, 3)) for a in anchors)])
    radius = float(np.linalg.norm(points - lookat, axis=1).max())
    return lookat, max(MIN_DISTANCE, (radius + 0.15) / np.tan(np.deg2rad(fovy) / 2))


def change_share(paths: np.ndarray, view: str) -> float:
    """The share of the end effectors' displacement from the first motion to the others, ``paths (P, T,
    2, 3)``, that lies in ``view``'s image plane (1 when they do not differ)."""
    azimuth, elevation = np.deg2rad(VIEWS[view])
    forward = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    delta = (paths[1:] - paths[:1]).reshape(-1, 3)
    total = np.linalg.norm(delta, axis=1).sum()
    if total < 1e-6:
        return 1.0
    in_plane = delta - np.outer(delta @ forward, forward)
    return float(np.linalg.norm(in_plane, axis=1).sum() / total)


def choose_views(
    robot: DualArm,
    scene: Scene,
    panels: Sequence[Panel],
    views: Sequence[str] = tuple(VIEWS),
    max_occlusion: float = MAX_OCCLUSION,
    anchors: Sequence[np.ndarray] = (),
) -> CameraChoice:
    """The camera of the video by the rule in the module's docstring; ``anchors`` are world points
    (the highlighted obstacles) the picture must also hold."""
    paths = np.stack([robot.fk(p.q)[0] for p in panels])
    lookat, distance = _framing(paths, anchors, robot.model.vis.global_.fovy)
    parts = moving_parts(robot, scene)
    width, height = MEASURE_SIZE
    fit_offscreen(robot.model, width, height)
    seen = {}
    try:
        with mujoco.Renderer(robot.model, height, width) as renderer:
            renderer.enable_segmentation_rendering()
            for view in views:
                camera = free_camera(lookat, view, distance)
                worst = 1.0
                for p in panels:
                    for t in np.unique(np.linspace(0, len(p.q) - 1, MEASURE_STATES).round().astype(int)):
                        robot.set_state(p.q[t], p.grip[t])
                        mujoco.mj_forward(robot.model, robot.data)
                        worst = min(worst, *visible_fraction(renderer, robot, camera, parts).values())
                seen[view] = worst
    except mujoco.FatalError as exc:
        raise gl_error(exc) from None
    change = {view: change_share(paths, view) for view in views}
    ranked = sorted(views, key=lambda v: -seen[v] * change[v])  # stable: ties keep the order of ``views``
    stack = seen[ranked[0]] < 1.0 - max_occlusion and len(ranked) > 1
    return CameraChoice(tuple(ranked[: 2 if stack else 1]), lookat, distance, seen, change)


def _font(size: int) -> ImageFont.FreeTypeFont:
    """Pillow's bundled scalable font at ``size`` px (a FreeType font since Pillow 10.1)."""
    font = ImageFont.load_default(size=size)
    if not isinstance(font, ImageFont.FreeTypeFont):  # an old Pillow without FreeType: its bitmap font has no size
        raise MissingDependencyError("the video's labels need Pillow >= 10.1 built with FreeType")
    return font


def _tag(
    draw: ImageDraw.ImageDraw, xy: tuple[float, float], text: str, font, fill: tuple[int, int, int], anchor: str = "la"
) -> None:
    """``text`` in white on a ``fill`` box, placed like PIL's ``anchor`` at ``xy``."""
    box = draw.textbbox(xy, text, font=font, anchor=anchor)
    pad = max(2, font.size // 5)
    draw.rectangle((box[0] - pad, box[1] - pad, box[2] + pad, box[3] + pad), fill=fill)
    draw.text(xy, text, font=font, anchor=anchor, fill=(255, 255, 255))


def _line_height(font: ImageFont.FreeTypeFont) -> int:
    return int(font.size * 1.35)


def header_height(height: int) -> int:
    """Pixels of the band above the panels (a title line and two lines of feedback) for panels
    ``height`` pixels high."""
    font = _font(_font_size(height))
    band = 3 * _line_height(font) + 2 * max(2, int(font.size) // 3)
    return band + band % 2  # even, as H.264's 4:2:0 frames must be


def _font_size(height: int) -> int:
    return max(10, height // 22)


def _wrap(text: str, font: ImageFont.FreeTypeFont, width: int, lines: int) -> list[str]:
    """``text`` in at most ``lines`` lines of ``width`` pixels, the last cut with an ellipsis."""
    per_line = max(8, int(width / max(1.0, font.getlength("abcdefghij klmnopq") / 18)))
    wrapped = textwrap.wrap(text, per_line) or [""]
    if len(wrapped) > lines:
        wrapped = [*wrapped[: lines - 1], textwrap.shorten(" ".join(wrapped[lines - 1 :]), per_line, placeholder=" …")]
    return wrapped


def _header(width: int, height: int, title: str, feedback: str | None, step: str, legend: str) -> Image.Image:
    font = _font(_font_size(height))
    band = Image.new("RGB", (width, header_height(height)), (24, 24, 28))
    draw = ImageDraw.Draw(band)
    pad, line = max(2, int(font.size) // 3), _line_height(font)
    x = pad * 2
    draw.text((x, pad), title, font=font, fill=(255, 255, 255))
    draw.text((width - x, pad), step, font=font, fill=(200, 200, 200), anchor="ra")
    if legend:
        left = x + draw.textlength(title, font=font) + 3 * pad
        draw.rectangle((left, pad + line * 0.15, left + font.size * 0.8, pad + line * 0.75), fill=_rgb(HIGHLIGHT_RGBA))
        draw.text((left + font.size, pad), legend, font=font, fill=_rgb(HIGHLIGHT_RGBA))
    text = f"feedback: “{feedback}”" if feedback else ""
    for k, part in enumerate(_wrap(text, font, width - 2 * x, 2)):
        draw.text((x, pad + line * (k + 1)), part, font=font, fill=(230, 230, 160))
    return band


def _rgb(rgba: Sequence[float]) -> tuple[int, int, int]:
    return (int(255 * rgba[0]), int(255 * rgba[1]), int(255 * rgba[2]))


def _obstacle_anchors(
    robot: DualArm, choice: CameraChoice, geoms: Mapping[str, np.ndarray], state: Panel, width: int, height: int
) -> dict[tuple[str, str], tuple[int, int]]:
    """(view, obstacle) -> the pixel above the middle of the obstacle's silhouette at the first state
    (obstacles stand still), for the ones on screen."""
    robot.set_state(state.q[0], state.grip[0])
    mujoco.mj_forward(robot.model, robot.data)
    out = {}
    for view in choice.views:
        camera = free_camera(choice.lookat, view, choice.distance)
        for name, ids in geoms.items():
            rows, cols = np.nonzero(np.isin(segmentation(robot, camera, width, height, only=ids), ids))
            if len(rows):
                out[(view, name)] = (int(cols.mean()), int(rows.min()))
    return out


def comparison_video(
    robot: DualArm,
    scene: Scene,
    panels: Sequence[Panel],
    title: str,
    feedback: str | None = None,
    obstacles: Mapping[str, str] | None = None,
    width: int = 480,
    height: int = 360,
    hold: int = HOLD_FRAMES,
    views: Sequence[str] = tuple(VIEWS),
    max_occlusion: float = MAX_OCCLUSION,
) -> tuple[np.ndarray, CameraChoice]:
    """Frames ``(T + hold, header_height(height) + V * height, len(panels) * width, 3)`` uint8 of the
    panels' motions side by side (each ``T`` states), in ``V`` = 1 or 2 stacked views chosen by
    ``choose_views``, with the chosen camera. Burned in: each panel's label and view, the ``title``,
    the ``feedback`` (wrapped, at most two lines), the time step, the ``obstacles`` (name -> what the
    objective asks of it, e.g. "keep away") in ``HIGHLIGHT_RGBA`` with a tag, and each panel's outcome
    line on the last state, which is held ``hold`` frames."""
    steps = {len(p.q) for p in panels}
    if len(steps) != 1:
        raise ValueError(f"the panels' motions differ in length: {sorted(steps)}")
    (n_steps,) = steps
    obstacles = dict(obstacles or {})
    geoms = object_geoms(robot, scene, list(obstacles))
    anchors = [scene.objects[name].pos for name in geoms]
    choice = choose_views(robot, scene, panels, views, max_occlusion, anchors)
    ids = np.concatenate([np.zeros(0, int), *geoms.values()])
    with highlighted(robot.model, ids):
        cells = {
            (view, k): render_cells(robot, scene, p, choice, view, width, height)
            for view in choice.views
            for k, p in enumerate(panels)
        }
    tags = _obstacle_anchors(robot, choice, geoms, panels[0], width, height)
    what = {name: next(v for k, v in obstacles.items() if k == name or k.startswith(name + ".")) for name in geoms}
    legend = ", ".join(f"{name}: {w}" for name, w in what.items())
    font = _font(_font_size(height))
    margin = max(3, font.size // 2)
    frames = []
    for t in range(n_steps + hold):
        s = min(t, n_steps - 1)
        grid = np.concatenate(
            [np.concatenate([cells[(view, k)][s] for k in range(len(panels))], axis=1) for view in choice.views]
        )
        image = Image.fromarray(grid)
        draw = ImageDraw.Draw(image)
        for row, view in enumerate(choice.views):
            for k, p in enumerate(panels):
                x0, y0 = k * width, row * height
                colour = TAG_COLOURS.get(p.label, (150, 80, 30))
                _tag(draw, (x0 + margin * 2, y0 + margin * 2), p.label, font, colour)
                _tag(draw, (x0 + width - margin * 2, y0 + margin * 2), f"{view} view", font, (40, 40, 48), "ra")
                for name in geoms:
                    if (view, name) in tags:
                        cx, top = tags[(view, name)]
                        _tag(draw, (x0 + cx, y0 + max(top - margin, font.size + 2 * margin)), f"{name}: {what[name]}",
                             font, _rgb(HIGHLIGHT_RGBA), anchor="md")  # fmt: skip
                if s == n_steps - 1 and p.outcome and row == len(choice.views) - 1:
                    _tag(draw, (x0 + width // 2, y0 + height - margin * 2), p.outcome, font, (20, 20, 20), anchor="md")
        step = f"step {s + 1}/{n_steps}" + (" (end)" if t >= n_steps - 1 else "")
        band = _header(image.width, height, title, feedback, step, legend)
        frame = Image.new("RGB", (image.width, band.height + image.height))
        frame.paste(band, (0, 0))
        frame.paste(image, (0, band.height))
        frames.append(np.asarray(frame))
    return np.stack(frames), choice


def render_cells(
    robot: DualArm, scene: Scene, panel: Panel, choice: CameraChoice, view: str, width: int, height: int
) -> np.ndarray:
    """RGB frames ``(T, height, width, 3)`` of one panel's motion from one of the chosen views."""
    return render_states(robot, scene, panel.q, panel.grip, width, height, view, choice.distance, choice.lookat)
