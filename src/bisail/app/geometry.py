"""What the browser draws of a task scene, read from the task's compiled MuJoCo scene model: one
triangle mesh per geom (robot links, fixtures, obstacles and held objects alike) in the geom's own
frame, and the geoms' world poses along a joint trajectory. Numpy only; the simulator's shared model
is touched here and nowhere else in the app (callers hold the app's simulator lock)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import trimesh

from bisail.embodiment import DualArm

PLANE_HALF = 1.0  # m: a plane geom of size 0 (infinite) is drawn as a square this wide each way
# A mesh with more faces is drawn decimated to this many (quadric error metric, fast-simplification): the
# Panda's link meshes have 212k faces in all (ALOHA's 61k), which a browser without a GPU redraws every frame;
# capped, they are 52k (44k) and stay within a centimetre of the full surface, 9 mm at worst on the Panda's
# hand and under 7 mm elsewhere (tested). The simulator keeps the full meshes.
DRAWN_FACES = 3000


@dataclass(frozen=True)
class GeomMesh:
    """One geom as a mesh in its own frame: ``vertices (V, 3)`` float32, ``faces (F, 3)`` uint32, its
    colour ``rgb`` (0-255) and ``opacity`` in [0, 1]."""

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    rgb: tuple[int, int, int]
    opacity: float


def _primitive(kind: int, size: np.ndarray) -> trimesh.Trimesh | None:
    g = mujoco.mjtGeom
    if kind == g.mjGEOM_BOX:
        return trimesh.creation.box(extents=2 * size[:3])
    if kind == g.mjGEOM_CYLINDER:
        return trimesh.creation.cylinder(radius=size[0], height=2 * size[1], sections=32)
    if kind == g.mjGEOM_CAPSULE:
        return trimesh.creation.capsule(radius=size[0], height=2 * size[1], count=[16, 16])
    if kind == g.mjGEOM_SPHERE:
        return trimesh.creation.icosphere(subdivisions=2, radius=size[0])
    if kind == g.mjGEOM_ELLIPSOID:
        sphere = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        sphere.apply_scale(size[:3])
        return sphere
    if kind == g.mjGEOM_PLANE:
        half = [s if s > 0 else PLANE_HALF for s in size[:2]]
        return trimesh.creation.box(extents=[2 * half[0], 2 * half[1], 1e-3])
    return None  # height fields and SDFs are not drawn


def decimated(vertices: np.ndarray, faces: np.ndarray, limit: int = DRAWN_FACES) -> tuple[np.ndarray, np.ndarray]:
    """A triangle mesh with at most ``limit`` faces for drawing (itself when it has no more)."""
    if len(faces) <= limit:
        return vertices, faces
    from fast_simplification import simplify

    points, triangles = simplify(points=np.asarray(vertices, np.float64), triangles=np.asarray(faces, np.int64),
                                 target_count=limit)  # fmt: skip
    return np.asarray(points), np.asarray(triangles)


def geom_meshes(robot: DualArm) -> list[GeomMesh | None]:
    """Every geom of the scene model as a ``GeomMesh`` (None for a geom that is not drawn), in geom
    order."""
    m = robot.model
    out: list[GeomMesh | None] = []
    for i in range(m.ngeom):
        rgba = np.clip(m.geom_rgba[i], 0.0, 1.0)
        if m.geom_matid[i] >= 0:
            rgba = np.clip(m.mat_rgba[m.geom_matid[i]], 0.0, 1.0)
        if m.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH:
            d = m.geom_dataid[i]
            verts = m.mesh_vert[m.mesh_vertadr[d] : m.mesh_vertadr[d] + m.mesh_vertnum[d]]
            faces = m.mesh_face[m.mesh_faceadr[d] : m.mesh_faceadr[d] + m.mesh_facenum[d]]
            verts, faces = decimated(verts, faces)
        else:
            prim = _primitive(int(m.geom_type[i]), m.geom_size[i])
            if prim is None or rgba[3] == 0:
                out.append(None)
                continue
            verts, faces = prim.vertices, prim.faces
        name = m.geom(i).name or f"geom{i}"
        rgb = (int(255 * rgba[0]), int(255 * rgba[1]), int(255 * rgba[2]))
        out.append(GeomMesh(name, np.asarray(verts, np.float32), np.asarray(faces, np.uint32), rgb, float(rgba[3])))
    return out


def geom_poses(robot: DualArm, q: np.ndarray, grip: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World poses of every geom at each state: joints ``q (T, nq)`` and grippers ``grip (T, 2)`` ->
    positions ``(T, G, 3)`` and quaternions ``(T, G, 4)`` (w, x, y, z)."""
    m, d = robot.model, robot.data
    q, grip = np.atleast_2d(q), np.atleast_2d(grip)
    pos = np.empty((len(q), m.ngeom, 3))
    quat = np.empty((len(q), m.ngeom, 4))
    for t, (qt, gt) in enumerate(zip(q, grip, strict=True)):
        robot.set_state(qt, gt)
        mujoco.mj_forward(m, d)
        pos[t] = d.geom_xpos
        for g in range(m.ngeom):
            mujoco.mju_mat2Quat(quat[t, g], d.geom_xmat[g])
    return pos, quat
