"""What the app draws of a scene (``bisail.app.geometry``), without a browser: detailed meshes are
decimated for drawing and stay close to the full surface (measured against samples of the full mesh
with scipy's KD-tree), small ones are drawn as they are, and the simulator keeps its full meshes."""

import mujoco
import numpy as np
import trimesh
from scipy.spatial import cKDTree

from bisail.app.geometry import DRAWN_FACES, decimated, geom_meshes
from bisail.tasks import get_task


def _gap(a: trimesh.Trimesh, b: trimesh.Trimesh) -> float:
    """Largest distance from samples of ``a``'s surface to samples of ``b``'s (a Hausdorff estimate)."""
    pa, pb = a.sample(20_000, seed=0), b.sample(60_000, seed=1)
    return float(cKDTree(pb).query(pa)[0].max())


def test_the_frankas_links_are_drawn_decimated_within_a_centimetre():
    task = get_task("bowl_shelve", "dual_panda")
    robot = task.robot_for(task.scene(0))
    m = robot.model
    faces_before = m.mesh_face.copy()
    drawn = geom_meshes(robot)
    full_faces = int(sum(m.mesh_facenum[m.geom_dataid[i]] for i in range(m.ngeom) if m.geom_type[i] == 7))
    assert full_faces > 150_000 and sum(len(g.faces) for g in drawn if g is not None) < 60_000
    checked = 0
    for i, g in enumerate(drawn):
        if m.geom_type[i] != mujoco.mjtGeom.mjGEOM_MESH:
            continue
        d = m.geom_dataid[i]
        verts = m.mesh_vert[m.mesh_vertadr[d] : m.mesh_vertadr[d] + m.mesh_vertnum[d]]
        faces = m.mesh_face[m.mesh_faceadr[d] : m.mesh_faceadr[d] + m.mesh_facenum[d]]
        assert g is not None and len(g.faces) <= DRAWN_FACES
        if len(faces) <= DRAWN_FACES:
            assert np.array_equal(g.faces, faces) and np.allclose(g.vertices, verts)
            continue
        full, light = trimesh.Trimesh(verts, faces, process=False), trimesh.Trimesh(g.vertices, g.faces, process=False)
        size = float(np.linalg.norm(full.extents))  # a link's diagonal, 10-30 cm
        assert max(_gap(full, light), _gap(light, full)) < min(0.01, 0.05 * size), g.name
        checked += 1
    assert checked >= 5
    assert np.array_equal(m.mesh_face, faces_before)  # the simulator's model is untouched


def test_a_mesh_under_the_limit_is_drawn_as_it_is():
    box = trimesh.creation.box(extents=[0.1, 0.2, 0.3])
    v, f = decimated(box.vertices, box.faces, limit=12)
    assert v is box.vertices and f is box.faces
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.1)  # 5120 faces
    v, f = decimated(sphere.vertices, sphere.faces, limit=500)
    assert len(f) <= 500
    r = np.linalg.norm(v, axis=1)
    assert np.all(np.abs(r - 0.1) < 0.003)  # the vertices stay on the sphere
