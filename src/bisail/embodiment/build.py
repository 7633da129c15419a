"""Assemble a dual-arm MuJoCo model from a ``RobotSpec`` (MJCF or URDF, one file or one per arm).

Every model file (the URDF or MJCF and each MJCF it includes) is read through ``bisail.core.files``'s
bounds before MuJoCo sees it, and every mesh it names is bounded in size, so a hostile robot
description is a one-line error, not a crash of MuJoCo's recursive parser or an unbounded read.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np

from bisail.core import files
from bisail.core.errors import EmbodimentError
from bisail.embodiment.spec import RobotSpec, Side

SIDES: tuple[Side, Side] = ("left", "right")
# MuJoCo's URDF importer fuses fixed-joint links unless told otherwise; we need the named links
# (e.g. panda_grasptarget). Visuals are added separately (see ``_load_urdf``).
_URDF_COMPILER = {"discardvisual": "true", "fusestatic": "false", "strippath": "false", "balanceinertia": "true"}


def ee_site_name(side: str) -> str:
    return f"bisail/{side}_ee"


def prefix(spec: RobotSpec, side: str) -> str:
    """Name prefix of an arm's elements in the assembled model ("left/" when each arm is its own file)."""
    return f"{side}/" if spec.model is None else ""


def _resolve_package_uri(uri: str, urdf_dir: Path) -> str:
    """``package://pkg/rest`` -> an existing absolute path near the URDF (ROS layout or flat)."""
    rest = uri[len("package://") :]
    first, _, tail = rest.partition("/")
    candidates = [urdf_dir / rest, urdf_dir.parent / rest, urdf_dir / tail, urdf_dir.parent / first / tail]
    for candidate in candidates:
        if candidate.is_file():
            return str(candidate.resolve())
    raise EmbodimentError(f"{urdf_dir}: mesh '{uri}' not found next to the URDF (tried {len(candidates)} places)")


def _read_model(path: Path) -> ET.Element:
    return files.read_xml(path, "model file", files.MAX_MODEL_BYTES, files.MAX_XML_DEPTH, EmbodimentError)


def _check_mesh(path: Path) -> None:
    files.check_size(path, "mesh", files.MAX_MESH_BYTES, EmbodimentError)


# MJCF elements that name a file, and the compiler attribute (besides assetdir) of the folder it is in.
_MJCF_FILES = {"mesh": "meshdir", "skin": "meshdir", "hfield": "meshdir", "texture": "texturedir", "model": None}


def _check_mjcf(path: Path) -> None:
    """Read the MJCF ``path`` and every file it includes through the bounds, and bound the size of
    every asset file they name, before MuJoCo reads them (a worklist: includes of includes, no recursion)."""
    todo, seen = [path], set()
    assets: list[tuple[str, str | None]] = []
    folders: dict[str, str] = {}
    while todo:
        current = todo.pop()
        if current in seen:
            continue
        seen.add(current)
        root = _read_model(current)
        for element in root.iter():
            if element.tag == "include" and element.get("file"):
                name = element.get("file", "")
                # MuJoCo resolves an include against the main file's folder (older) or the including one's
                nearby = [d / name for d in (path.parent, current.parent)]
                todo.append(next((c for c in nearby if c.is_file()), nearby[0]))
            elif element.tag == "compiler":
                folders.update({k: v for k, v in element.attrib.items() if k in ("meshdir", "texturedir", "assetdir")})
            elif element.tag in _MJCF_FILES and element.get("file"):
                assets.append((element.get("file", ""), _MJCF_FILES[element.tag]))
    for name, folder in assets:
        where = folders.get(folder or "", folders.get("assetdir", "")) if folder else ""
        candidate = Path(name) if Path(name).is_absolute() else path.parent / where / name
        if candidate.exists():  # one MuJoCo cannot find is its own one-line error
            _check_mesh(candidate)


def _parse_urdf(path: Path) -> ET.Element:
    """The URDF's root element with every mesh path made absolute (and each mesh's size bounded)."""
    root = _read_model(path)
    if root.tag != "robot":
        raise EmbodimentError(f"{path}: expected a URDF with a <robot> root element, got <{root.tag}>")
    for mesh in root.iter("mesh"):
        filename = mesh.get("filename", "")
        if filename.startswith("package://"):
            mesh.set("filename", _resolve_package_uri(filename, path.parent))
        elif filename and not Path(filename).is_absolute():
            mesh.set("filename", str((path.parent / filename).resolve()))
        if mesh.get("filename"):
            _check_mesh(Path(mesh.get("filename", "")))
    return root


def _load_urdf(path: Path) -> mujoco.MjSpec:
    """Collision geometry through MuJoCo's URDF importer; visuals added here as visual-only geoms.

    MuJoCo names URDF mesh assets by file stem, so a visual ``visual/link1.obj`` and a collision
    ``collision/link1.obj`` clash and one is drawn in the other's frame. We import without visuals
    and add them under unique names in group 1 (collision geoms move to group 3, hidden by default).
    """
    root = _parse_urdf(path)
    extension = root.find("mujoco")
    if extension is None:
        extension = ET.SubElement(root, "mujoco")
    compiler = extension.find("compiler")
    if compiler is None:
        compiler = ET.SubElement(extension, "compiler")
    for key, value in _URDF_COMPILER.items():
        compiler.set(key, value)
    child = mujoco.MjSpec.from_string(ET.tostring(root, encoding="unicode"))
    for geom in child.geoms:
        geom.group = 3
    for link in root.iter("link"):
        body = child.body(link.get("name", ""))
        if body is None:
            continue
        for k, visual in enumerate(link.findall("visual")):
            _add_visual(child, body, visual, f"{link.get('name')}__visual{k}", root)
    return child


def _add_visual(child: mujoco.MjSpec, body: mujoco.MjsBody, visual: ET.Element, name: str, root: ET.Element) -> None:
    origin = visual.find("origin")
    xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
    rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
    quat = np.empty(4)
    mujoco.mju_euler2Quat(quat, np.array(rpy), "XYZ")  # URDF rpy: rotations about fixed x, y, z
    geometry = visual.find("geometry")
    shape = next(iter(geometry), None) if geometry is not None else None
    if shape is None:
        return
    common = {
        "name": name,
        "pos": xyz,
        "quat": quat.tolist(),
        "contype": 0,
        "conaffinity": 0,
        "group": 1,
        "rgba": _urdf_rgba(visual, root),
    }
    if shape.tag == "mesh":
        filename = shape.get("filename", "")
        scale = [float(v) for v in shape.get("scale", "1 1 1").split()]
        if filename.lower().endswith(".obj"):
            vertices, faces = read_obj(Path(filename))
            child.add_mesh(name=name, uservert=vertices.ravel().tolist(), userface=faces.ravel().tolist(), scale=scale)
        else:
            child.add_mesh(name=name, file=filename, scale=scale)
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, **common)
    elif shape.tag == "box":
        body.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX, size=[float(v) / 2 for v in shape.get("size", "0 0 0").split()], **common
        )
    elif shape.tag == "cylinder":
        size = [float(shape.get("radius", 0)), float(shape.get("length", 0)) / 2, 0]
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=size, **common)
    elif shape.tag == "sphere":
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[float(shape.get("radius", 0)), 0, 0], **common)


# Parsed OBJ meshes by (file, size, mtime): a Franka scene model is built for every task scene, and
# parsing its link meshes in Python took 80 ms a file, every time. The bound is checked on every call.
_OBJ_CACHE: dict[tuple[str, int, int], tuple[np.ndarray, np.ndarray]] = {}


def read_obj(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices ``(V, 3)`` and triangles ``(F, 3)`` of *every* object in a Wavefront OBJ file
    (read-only arrays, parsed once per version of the file).

    MuJoCo's own OBJ reader keeps only the first object, and visual meshes exported from CAD often
    hold several (pybullet_data's Panda ``link5.obj`` has three); polygons are fanned into triangles.
    """
    files.check_size(path, "mesh", files.MAX_MESH_BYTES, EmbodimentError)
    stat = Path(path).stat()
    key = (str(Path(path).resolve()), stat.st_size, stat.st_mtime_ns)
    if key not in _OBJ_CACHE:
        _OBJ_CACHE[key] = _parse_obj(path, files.read_bytes(path, "mesh", files.MAX_MESH_BYTES, EmbodimentError))
    return _OBJ_CACHE[key]


def _parse_obj(path: Path, data: bytes) -> tuple[np.ndarray, np.ndarray]:
    vertices: list[list[float]] = []
    faces: list[list[int]] = []
    for line in data.decode(errors="replace").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            vertices.append([float(x) for x in parts[1:4]])
        elif parts[0] == "f":
            idx = [int(p.split("/")[0]) for p in parts[1:]]
            idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
            faces.extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
    if not vertices or not faces:
        raise EmbodimentError(f"{path}: expected an OBJ mesh with vertices and faces")
    out = np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int64)
    for array in out:
        array.flags.writeable = False
    return out


def _urdf_rgba(visual: ET.Element, root: ET.Element) -> list[float]:
    material = visual.find("material")
    color = material.find("color") if material is not None else None
    if color is None and material is not None:  # a reference to a material defined at the top level
        name = material.get("name")
        named = [m for m in root.iter("material") if m.get("name") == name and m.find("color") is not None]
        color = named[0].find("color") if named else None
    if color is None:
        return [0.85, 0.85, 0.85, 1.0]
    return [float(v) for v in color.get("rgba", "0.85 0.85 0.85 1").split()]


def _load_child(path: Path) -> mujoco.MjSpec:
    try:
        if path.suffix.lower() == ".urdf":
            return _load_urdf(path)
        _check_mjcf(path)
        return mujoco.MjSpec.from_file(str(path))
    except ValueError as exc:
        raise EmbodimentError(f"{path}: MuJoCo could not load this model ({_first_line(exc)})") from None


def _first_line(exc: Exception) -> str:
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    return "; ".join(lines[:2]) if lines else type(exc).__name__


def _prepare(child: mujoco.MjSpec, remove_bodies: list[str], source: Path) -> None:
    while child.keys:  # keyframes would not match the assembled model's qpos (delete before bodies)
        child.delete(child.keys[0])
    for name in remove_bodies:
        body = child.body(name)
        if body is None:
            raise EmbodimentError(f"{source}: remove_bodies names '{name}', which is not a body of the model")
        child.delete(body)


def _compile(spec: mujoco.MjSpec, what: str) -> mujoco.MjModel:
    try:
        return spec.compile()
    except ValueError as exc:
        raise EmbodimentError(f"{what}: MuJoCo could not compile the assembled model ({_first_line(exc)})") from None


def assemble(spec: RobotSpec) -> mujoco.MjSpec:
    """An ``MjSpec`` with both arms in bisail's world frame, the table and the end-effector sites."""
    world = mujoco.MjSpec()
    world.modelname = spec.name
    if spec.model is not None:
        path = spec.resolve(spec.model)
        child = _load_child(path)
        _prepare(child, spec.remove_bodies, path)
        frame = world.worldbody.add_frame(pos=list(spec.transform.pos), quat=list(spec.transform.quat))
        world.attach(child, frame=frame, prefix="")
    else:
        for side in SIDES:
            arm = spec.arms[side]
            assert arm.model is not None  # guaranteed by RobotSpec's validator
            path = spec.resolve(arm.model)
            child = _load_child(path)
            _prepare(child, spec.remove_bodies, path)
            base = arm.base or spec.transform
            frame = world.worldbody.add_frame(pos=list(base.pos), quat=list(base.quat))
            world.attach(child, frame=frame, prefix=prefix(spec, side))
    if spec.table is not None:
        t = spec.table
        world.worldbody.add_geom(
            name="table",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[t.size[0] / 2, t.size[1] / 2, t.thickness / 2],
            pos=[t.center[0], t.center[1], -t.thickness / 2],
            rgba=[0.45, 0.33, 0.25, 1.0],
        )
    for side in SIDES:
        ee = spec.arms[side].ee
        body = world.body(prefix(spec, side) + ee.body)
        if body is None:
            raise EmbodimentError(f"robot '{spec.name}': end-effector body '{ee.body}' ({side}) not in the model")
        body.add_site(
            name=ee_site_name(side), pos=list(ee.pos), quat=list(ee.quat), size=[0.01, 0, 0], rgba=[1, 0.2, 0.2, 0.0]
        )
    world.worldbody.add_light(
        pos=[0.3, 0, 2.0], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, diffuse=[0.5, 0.5, 0.5]
    )
    return world


def arm_roots(model: mujoco.MjModel, joint_ids: dict[Side, list[int]]) -> dict[Side, int]:
    """The child-of-world body that carries each arm (every body of an arm shares it as root)."""
    roots = {side: int(model.body_rootid[model.jnt_bodyid[ids[0]]]) for side, ids in joint_ids.items()}
    if roots["left"] == roots["right"]:
        raise EmbodimentError("the left and right arms hang from the same body: expected two separate chains")
    return roots


def contacting_body_pairs(model: mujoco.MjModel, data: mujoco.MjData) -> set[tuple[int, int]]:
    """Body pairs in penetrating contact in the current ``data.qpos``."""
    mujoco.mj_kinematics(model, data)
    mujoco.mj_collision(model, data)
    pairs = set()
    for contact in data.contact[: data.ncon]:
        if contact.dist < 0:
            b1, b2 = int(model.geom_bodyid[contact.geom1]), int(model.geom_bodyid[contact.geom2])
            pairs.add((min(b1, b2), max(b1, b2)))
    return pairs


def build_model(
    spec: RobotSpec,
    calibration: Callable[[mujoco.MjModel], list[np.ndarray]],
    extend: Callable[[mujoco.MjSpec], None] | None = None,
) -> tuple[mujoco.MjModel, list[tuple[str, str]]]:
    """Compile the robot, excluding body pairs of one arm that touch in its default poses.

    ``calibration(model)`` gives the default ``qpos`` vectors (home, gripper open and closed). Pairs
    of one arm touching there (a gripper's two fingers, a link and its massless flange) touch by
    construction, as in an SRDF's "collision by default" list; each arm's base is also excluded
    against the world it is bolted to. ``extend(world)`` may add a scene before compiling (fixtures,
    mocap bodies, objects attached to a gripper: those touching their arm by default are excluded
    like its links). Returns the model and the excluded pairs (body names).
    """
    world = assemble(spec)
    if extend is not None:
        extend(world)
    model = _compile(world, spec.name)
    joint_ids = {side: [joint_id(model, spec, side, j) for j in spec.arms[side].joints] for side in SIDES}
    roots = arm_roots(model, joint_ids)
    data = mujoco.MjData(model)
    by_default: set[tuple[int, int]] = set()
    for qpos in calibration(model):
        data.qpos[:] = qpos
        pairs = contacting_body_pairs(model, data)
        by_default |= {p for p in pairs if model.body_rootid[p[0]] == model.body_rootid[p[1]]}
    excluded = sorted(by_default)
    names = [(model.body(a).name, model.body(b).name) for a, b in excluded]
    names += [("world", model.body(root).name) for root in roots.values()]
    for a, b in names:
        world.add_exclude(bodyname1=a, bodyname2=b)
    return _compile(world, spec.name), names


def joint_id(model: mujoco.MjModel, spec: RobotSpec, side: str, name: str) -> int:
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, prefix(spec, side) + name)
    if jid < 0:
        raise EmbodimentError(f"robot '{spec.name}': {side} arm joint '{name}' is not in the model")
    if model.jnt_type[jid] not in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
        raise EmbodimentError(f"robot '{spec.name}': joint '{name}' must be a hinge or slide joint")
    return jid
