"""The 3D scene of one browser tab: the static scene (fixtures, obstacles, regions, keypoints), one or
two robots (the motion a round adapts, faint, and the adapted one) posed at a tracked state, the
candidate population as faint end-effector paths coloured by reward, and the chosen and original
paths, labelled. Every node the tab adds is kept by name, so the tab knows its scene's node count."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import viser
from matplotlib import colormaps

from bisail.app.geometry import GeomMesh
from bisail.core.scene import Scene

KEYPOINT_RGB = (230, 40, 140)
REGION_RGB = (80, 170, 255)
CHOSEN_RGB = (255, 120, 0)
BEFORE_RGB = (110, 110, 110)
GHOST_OPACITY = 0.3
LABEL_LIFT = np.array([0.0, 0.0, 0.05])  # m: labels float above what they name


@dataclass(frozen=True)
class SceneModel:
    """What is drawn of one scene model: its geom meshes (None: not drawn) and which geoms move with
    the arms (``moving (G,)`` bool: links, grippers and held objects) and which stand still."""

    meshes: list[GeomMesh | None]
    moving: np.ndarray


def _wxyz(yaw: float) -> tuple[float, float, float, float]:
    return (float(np.cos(yaw / 2)), 0.0, 0.0, float(np.sin(yaw / 2)))


class SceneDrawing:
    """The scene nodes of one client (see the module docstring)."""

    def __init__(self, scene_api: viser.SceneApi) -> None:
        self.api = scene_api
        self.nodes: dict[str, viser.SceneNodeHandle] = {}

    @property
    def count(self) -> int:
        """How many nodes this tab has added and not removed."""
        return len(self.nodes)

    def _keep(self, handle: viser.SceneNodeHandle) -> viser.SceneNodeHandle:
        self.nodes[handle.name] = handle
        return handle

    def remove(self, prefix: str) -> None:
        """Remove every node at or under ``prefix`` (``/population``)."""
        names = [n for n in self.nodes if n == prefix or n.startswith(prefix + "/")]
        for name in names:
            node = self.nodes.pop(name)
            if not any(name.startswith(other + "/") for other in names):  # viser removes children with a node
                node.remove()

    def clear(self) -> None:
        for name in list(self.nodes):
            if name in self.nodes and name.count("/") == 1:
                self.remove(name)

    # -- the scene ------------------------------------------------------------------------------------

    def draw_static(self, model: SceneModel, pos: np.ndarray, quat: np.ndarray) -> None:
        """The geoms that stand still, at their poses ``pos (G, 3)``, ``quat (G, 4)``."""
        self._keep(self.api.add_frame("/scene", show_axes=False))
        for g, mesh in enumerate(model.meshes):
            if mesh is None or model.moving[g]:
                continue
            self._keep(self.api.add_mesh_simple(f"/scene/{g}_{mesh.name}", mesh.vertices, mesh.faces, color=mesh.rgb,
                                                opacity=None if mesh.opacity >= 1 else mesh.opacity,
                                                position=pos[g], wxyz=quat[g], cast_shadow=False,
                                                receive_shadow=False))  # fmt: skip

    def draw_marks(self, scene: Scene, visible: bool) -> None:
        """Regions as translucent boxes and keypoints as labelled dots, under ``/marks`` (one toggle)."""
        marks = self._keep(self.api.add_frame("/marks", show_axes=False, visible=visible))
        for name, box in scene.regions.items():
            lo, hi = np.asarray(box[0]), np.asarray(box[1])
            self._keep(self.api.add_box(f"/marks/region/{name}", color=REGION_RGB, dimensions=np.maximum(hi - lo, 1e-3),
                                        opacity=0.15, position=(lo + hi) / 2, cast_shadow=False))  # fmt: skip
        for name, p in scene.keypoints.items():
            self._keep(self.api.add_icosphere(f"/marks/keypoint/{name}", radius=0.012, color=KEYPOINT_RGB,
                                              position=np.asarray(p), cast_shadow=False))  # fmt: skip
            self._keep(self.api.add_label(f"/marks/label/{name}", name, position=np.asarray(p) + LABEL_LIFT / 2,
                                          font_screen_scale=0.5))  # fmt: skip
        marks.visible = visible

    def set_marks_visible(self, visible: bool) -> None:
        if "/marks" in self.nodes:
            self.nodes["/marks"].visible = visible

    # -- robots ---------------------------------------------------------------------------------------

    def draw_robot(self, tag: str, model: SceneModel, ghost: bool) -> None:
        """The moving geoms as robot ``tag`` (``/before``, ``/after``); ``ghost``: faint and grey."""
        self._keep(self.api.add_frame(tag, show_axes=False))
        for g, mesh in enumerate(model.meshes):
            if mesh is None or not model.moving[g]:
                continue
            rgb = BEFORE_RGB if ghost else mesh.rgb
            opacity = GHOST_OPACITY if ghost else (None if mesh.opacity >= 1 else mesh.opacity)
            self._keep(self.api.add_mesh_simple(f"{tag}/{g}", mesh.vertices, mesh.faces, color=rgb, opacity=opacity,
                                                cast_shadow=False, receive_shadow=False))  # fmt: skip

    def pose_robot(self, tag: str, pos: np.ndarray, quat: np.ndarray) -> None:
        """Pose robot ``tag``'s geoms at ``pos (G, 3)``, ``quat (G, 4)``."""
        for name, node in self.nodes.items():
            if name.startswith(tag + "/"):
                g = int(name.rsplit("/", 1)[1])
                node.position, node.wxyz = pos[g], quat[g]

    # -- paths ----------------------------------------------------------------------------------------

    def draw_population(self, paths: np.ndarray, rewards: np.ndarray, visible: bool) -> None:
        """The candidates' end-effector paths ``paths (M, N, 2, 3)`` as faint segments coloured by
        ``rewards (M,)`` (viridis: yellow is best)."""
        span = float(rewards.max() - rewards.min()) or 1.0
        rgb = colormaps["viridis"]((rewards - rewards.min()) / span)[:, :3]
        faint = 0.55 * rgb + 0.45  # towards white: faint beside the chosen path
        segs = np.stack([paths[:, :-1], paths[:, 1:]], axis=3)  # (M, N-1, 2 arms, 2 ends, 3)
        colors = np.broadcast_to(faint[:, None, None, None, :], segs.shape)
        self._keep(self.api.add_line_segments("/population", segs.reshape(-1, 2, 3),
                                              (255 * colors.reshape(-1, 2, 3)).astype(np.uint8), thickness=0.002,
                                              visible=visible))  # fmt: skip

    def draw_path(self, tag: str, path: np.ndarray, rgb: tuple[int, int, int], label: str) -> None:
        """One motion's end-effector paths ``path (T, 2, 3)`` (both arms) as splines, labelled at mid-motion."""
        self._keep(self.api.add_frame(tag, show_axes=False))
        for arm, side in enumerate(("left", "right")):
            self._keep(self.api.add_spline_catmull_rom(f"{tag}/{side}", path[:, arm], thickness=0.006, color=rgb))
        middle = path[len(path) // 2].mean(axis=0)  # where before and after part most
        self._keep(self.api.add_label(f"{tag}/label", label, position=middle + LABEL_LIFT))
