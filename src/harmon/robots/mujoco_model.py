"""A robot as a MuJoCo model, built from the same prepared URDF and meshes as the Pinocchio model.

The model has a free joint on the root link (the spec's ``root_frame``): its ``qpos[0:7]`` is the root link's
pose in the world (position, quaternion wxyz), exactly ``RobotMotion.root_pos`` / ``root_quat``.
Every movable URDF joint, mimic joints included, is a hinge of the same name; MuJoCo turns the URDF
``<mimic>`` tags into joint equality constraints, which only matter for simulation (rendering sets
every joint from ``RobotMotion.joint_pos``, which already follows the mimic rules).

Geom groups: 0 the floor, 2 the visual meshes, 3 the collision primitives of the URDF (hidden by
MuJoCo's default visualisation options, still colliding).
"""

from __future__ import annotations

import logging
import os
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import numpy as np

# offscreen EGL unless the user chose a backend (blank counts as unset); before the first ``import mujoco``
os.environ["MUJOCO_GL"] = os.environ.get("MUJOCO_GL", "").strip() or "egl"
import mujoco

from harmon.errors import InputError, UnknownNameError
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

FREE_JOINT = "root"
VISUAL_GROUP = 2
COLLISION_GROUP = 3
LEFT_RGBA = (0.86, 0.13, 0.11, 1.0)  # the robot's left arm and hand: red
RIGHT_RGBA = (0.10, 0.68, 0.20, 1.0)  # the robot's right arm and hand: green
BODY_RGBA = (0.72, 0.73, 0.75, 1.0)  # everything else: neutral grey
RENDER_TRIANGLES = 60_000  # default triangle budget of the visual meshes (the URDF has ~680k)
MIN_TRIANGLES = 400  # no mesh is reduced below this
SIMPLIFY_AGGRESSION = 3.0  # fast-simplification "agg": lower keeps thin parts (the head shell) better


def ensure_offscreen_gl() -> str:
    """Make ``mujoco.Renderer`` use the offscreen backend named by ``MUJOCO_GL`` (``egl`` by default).

    MuJoCo picks its OpenGL backend when it is first imported; when that happened before Harmon
    could set the default (``import mujoco`` with ``MUJOCO_GL`` unset), the windowed GLFW backend
    was chosen and is swapped here for EGL or OSMesa. Returns the backend name.
    """
    wanted = os.environ["MUJOCO_GL"] = os.environ.get("MUJOCO_GL", "").strip() or "egl"
    wanted = wanted.lower()
    if wanted not in ("egl", "osmesa"):
        return wanted  # the user's choice (e.g. glfw with a display), left alone
    try:
        from mujoco.rendering.classic import gl_context  # MuJoCo >= 3.4
    except ImportError:  # pragma: no cover - older MuJoCo layout
        from mujoco import gl_context
    chosen = getattr(gl_context, "_MUJOCO_GL", wanted)
    if chosen != wanted:
        if wanted == "egl":
            from mujoco.egl import GLContext
        else:
            from mujoco.osmesa import GLContext
        gl_context.GLContext = GLContext
        gl_context._MUJOCO_GL = wanted
        log.debug("MuJoCo was imported with MUJOCO_GL=%r; rendering offscreen with %s", chosen, wanted)
    return wanted


def urdf_for_mujoco(urdf_text: str) -> str:
    """The prepared URDF (absolute mesh paths) with MuJoCo compiler settings that keep visual meshes
    (any ``<mujoco>`` element of the vendor's file is replaced)."""
    root = ET.fromstring(urdf_text)
    for old in root.findall("mujoco"):
        root.remove(old)
    ext = ET.Element("mujoco")
    ET.SubElement(ext, "compiler", discardvisual="false", fusestatic="false", strippath="false")
    root.insert(0, ext)
    return ET.tostring(root, encoding="unicode")


def read_stl(path: Path | str) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 3) [m] float32 and faces (F, 3) int32 of a binary STL, duplicates welded."""
    raw = Path(path).read_bytes()
    count = int(np.frombuffer(raw, np.uint32, 1, 80)[0]) if len(raw) >= 84 else -1
    if count < 0 or len(raw) != 84 + 50 * count:
        raise InputError(str(path), "not a binary STL file")
    record = np.dtype([("normal", "<f4", 3), ("tri", "<f4", (3, 3)), ("attr", "<u2")])
    corners = np.ascontiguousarray(np.frombuffer(raw, record, count, 84)["tri"].reshape(-1, 3))
    keys = corners.view(np.dtype((np.void, 12))).ravel()
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    return corners[first], inverse.reshape(-1, 3).astype(np.int32)


def _area(vert: np.ndarray, face: np.ndarray) -> float:
    """[m^2] surface area of a triangle mesh."""
    tri = vert[face].astype(np.float64)
    return float(0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum())


@lru_cache(maxsize=512)
def _mesh(path: str) -> tuple[np.ndarray, np.ndarray, float]:
    vert, face = read_stl(path)
    return vert, face, _area(vert, face)


def triangle_targets(counts: np.ndarray, areas: np.ndarray, budget: int, floor: int = MIN_TRIANGLES) -> np.ndarray:
    """(M,) triangles kept per mesh: proportional to surface area, at least ``floor``, at most the
    original ``counts``, summing to about ``budget`` (the density is found by bisection)."""
    counts = np.asarray(counts, dtype=np.int64)
    if counts.sum() <= budget:
        return counts

    def kept(density: float) -> np.ndarray:
        return np.minimum(counts, np.maximum(floor, density * np.asarray(areas))).astype(np.int64)

    low, high = 0.0, float(counts.max() / max(float(np.min(areas)), 1e-12))
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if kept(mid).sum() < budget else (low, mid)
    return kept(low)


@lru_cache(maxsize=512)
def simplified_mesh(path: str, triangles: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(vertices (V, 3), faces (F, 3)) of the STL at ``path`` reduced to about ``triangles`` faces.

    None when the simplifier (``fast-simplification``) is not installed: use the full mesh.
    """
    try:
        import fast_simplification
    except ImportError:
        log.warning("fast-simplification is not installed; rendering full-resolution meshes (slower)")
        return None
    vert, face, _ = _mesh(path)
    if triangles >= len(face):
        return vert, face
    vert, face = fast_simplification.simplify(vert, face, target_count=int(triangles), agg=SIMPLIFY_AGGRESSION)
    return np.asarray(vert, np.float32), np.asarray(face, np.int32)


def _simplify_meshes(spec: mujoco.MjSpec, budget: int) -> None:
    """Replace the spec's mesh files by in-memory meshes with about ``budget`` triangles in all
    (reduced once, then read from the disk cache: ``harmon.robots.mesh_cache``)."""
    from harmon.robots import mesh_cache

    meshes = [m for m in spec.meshes if m.file.lower().endswith(".stl")]
    key = mesh_cache.mesh_key([m.file for m in meshes], (budget, MIN_TRIANGLES, SIMPLIFY_AGGRESSION))
    reduced = mesh_cache.load_meshes(key, len(meshes))
    if reduced is None:
        stats = [_mesh(m.file) for m in meshes]
        targets = triangle_targets(np.array([len(f) for _, f, _ in stats]), np.array([a for *_, a in stats]), budget)
        simple = [simplified_mesh(m.file, int(t)) for m, t in zip(meshes, targets, strict=True)]
        if any(s is None for s in simple):
            return
        reduced = [s for s in simple if s is not None]
        mesh_cache.save_meshes(key, reduced)
    for mesh, (vert, face) in zip(meshes, reduced, strict=True):
        mesh.file = ""
        mesh.uservert = np.asarray(vert, np.float32).ravel()
        mesh.userface = np.asarray(face, np.int32).ravel()


def arm_bodies(spec: mujoco.MjSpec, robot: RobotModel) -> dict[str, str]:
    """Body name -> "left" / "right" for every link from the shoulder outwards (hands included)."""
    side_of: dict[str, str] = {}
    for side in ("left", "right"):
        first_joint = robot.spec.groups[f"{side}_arm"][0]
        stack = [spec.joint(first_joint).parent]
        while stack:
            body = stack.pop()
            side_of[body.name] = side
            stack.extend(body.bodies)
    return side_of


def _add_scene(spec: mujoco.MjSpec) -> None:
    """Floor with a grid, lights, a plain light background and offscreen quality settings."""
    _add_floor(spec)
    _add_lights(spec)
    spec.visual.quality.shadowsize = 1024
    spec.visual.quality.offsamples = 0  # MSAA costs more than it shows at 480 px on a CPU
    spec.visual.map.znear = 0.01
    spec.visual.map.zfar = 60.0
    spec.visual.map.shadowscale = 0.8


def _add_floor(spec: mujoco.MjSpec) -> None:
    """A checkered floor plane at z = 0 and a plain light background."""
    spec.add_texture(
        name="floor_grid",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.70, 0.71, 0.73],
        rgb2=[0.62, 0.63, 0.66],
        mark=mujoco.mjtMark.mjMARK_EDGE,
        markrgb=[0.48, 0.49, 0.53],
        width=512,
        height=512,
    )
    floor = spec.add_material(name="floor", texuniform=True, texrepeat=[1, 1], reflectance=0.0)
    floor.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "floor_grid"
    # MuJoCo clears to black; a uniform-colour sky texture (no image, no gradient) gives a plain
    # light background behind the robot.
    spec.add_texture(
        name="background",
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_FLAT,
        rgb1=[0.93, 0.94, 0.96],
        rgb2=[0.93, 0.94, 0.96],
        width=32,
        height=32,
    )
    spec.worldbody.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[0, 0, 1.0],  # infinite plane; rendering subdivision every 1 m
        material="floor",
        group=0,
    )


def _add_lights(spec: mujoco.MjSpec) -> None:
    """A key and a fill light and a soft headlight.

    No light casts shadows: on a CPU the shadow pass costs twice the rest of a frame, and an arm's
    shadow on the floor reads like another arm. Set ``model.light_castshadow[0] = 1`` to get them.
    """
    spec.worldbody.add_light(
        name="key",
        pos=[2.5, -1.5, 4.0],
        dir=[-0.5, 0.3, -0.8],
        diffuse=[0.45, 0.45, 0.45],
        specular=[0.15, 0.15, 0.15],
        castshadow=False,
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
    )
    spec.worldbody.add_light(
        name="fill",
        pos=[-2.0, 2.0, 3.0],
        dir=[0.4, -0.4, -0.8],
        diffuse=[0.15, 0.15, 0.15],
        specular=[0.0, 0.0, 0.0],
        castshadow=False,
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
    )
    spec.visual.headlight.ambient = [0.3, 0.3, 0.3]
    spec.visual.headlight.diffuse = [0.25, 0.25, 0.25]
    spec.visual.headlight.specular = [0.1, 0.1, 0.1]


def build_mjspec(
    robot: RobotModel,
    *,
    colored: bool = True,
    scene: bool = True,
    triangles: int | None = RENDER_TRIANGLES,
) -> mujoco.MjSpec:
    """MuJoCo spec of ``robot`` with a free root joint named ``root``.

    ``colored``: left arm and hand red, right arm and hand green, the rest grey (else the URDF's
    colours). ``scene``: floor plane at z = 0 with a grid, lights, plain background.
    ``triangles``: budget of visual-mesh triangles, shared among the meshes by surface area (None =
    the URDF meshes unchanged); collision geoms are the URDF's primitives and never change.
    """
    if triangles is not None and triangles < 1:
        raise InputError("triangles", f"triangle budget must be positive, got {triangles}")
    spec = mujoco.MjSpec.from_string(urdf_for_mujoco(robot.urdf_text))
    spec.modelname = robot.spec.name
    root = spec.body(robot.spec.root_frame)
    if root is None:
        raise UnknownNameError("root body", robot.spec.root_frame, [b.name for b in spec.bodies])
    root.add_freejoint(name=FREE_JOINT)
    if triangles is not None:
        _simplify_meshes(spec, triangles)
    side_of = arm_bodies(spec, robot)
    rgba = {"left": LEFT_RGBA, "right": RIGHT_RGBA, None: BODY_RGBA}
    for geom in spec.geoms:
        visual = geom.contype == 0 and geom.conaffinity == 0
        geom.group = VISUAL_GROUP if visual else COLLISION_GROUP
        if colored:
            color = rgba[side_of.get(geom.parent.name)]
            geom.rgba = color if visual else (*color[:3], 0.4)
    if scene:
        _add_scene(spec)
    return spec


def build_model(
    robot: RobotModel,
    *,
    colored: bool = True,
    scene: bool = True,
    triangles: int | None = RENDER_TRIANGLES,
) -> mujoco.MjModel:
    """Compiled :func:`build_mjspec`."""
    return build_mjspec(robot, colored=colored, scene=scene, triangles=triangles).compile()


def joint_qpos_addresses(mjmodel: mujoco.MjModel, joint_names: tuple[str, ...]) -> np.ndarray:
    """(J,) qpos address of each named hinge joint."""
    out = np.empty(len(joint_names), dtype=int)
    for k, name in enumerate(joint_names):
        jid = mujoco.mj_name2id(mjmodel, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            valid = [mjmodel.joint(i).name for i in range(mjmodel.njnt)]
            raise UnknownNameError("joint of the MuJoCo model", name, valid)
        out[k] = mjmodel.jnt_qposadr[jid]
    return out


def root_qpos_address(mjmodel: mujoco.MjModel) -> int:
    jid = mujoco.mj_name2id(mjmodel, mujoco.mjtObj.mjOBJ_JOINT, FREE_JOINT)
    if jid < 0 or mjmodel.jnt_type[jid] != mujoco.mjtJoint.mjJNT_FREE:
        raise UnknownNameError("free joint", FREE_JOINT, [mjmodel.joint(i).name for i in range(mjmodel.njnt)])
    return int(mjmodel.jnt_qposadr[jid])


def qpos_from_motion(
    mjmodel: mujoco.MjModel,
    motion: RobotMotion,
    frame: int | np.ndarray,
    *,
    addresses: np.ndarray | None = None,
) -> np.ndarray:
    """MuJoCo configuration(s) of ``motion`` at ``frame``: (nq,) for an int, (n, nq) for indices.

    ``addresses``: :func:`joint_qpos_addresses` of ``motion.joint_names``, to skip the name look-ups
    when called often. Joints of the model that the motion does not name keep their ``qpos0``.
    """
    frames = np.asarray(frame, dtype=int)
    if np.any((frames < 0) | (frames >= motion.num_frames)):
        raise InputError("frame", f"indices must lie in [0, {motion.num_frames - 1}], got {frame}")
    if addresses is None:
        addresses = joint_qpos_addresses(mjmodel, motion.joint_names)
    flat = np.atleast_1d(frames)
    qpos = np.tile(mjmodel.qpos0, (len(flat), 1))
    root = root_qpos_address(mjmodel)
    qpos[:, root : root + 3] = motion.root_pos[flat]
    qpos[:, root + 3 : root + 7] = motion.root_quat[flat]
    qpos[:, addresses] = motion.joint_pos[flat]
    return qpos[0] if frames.ndim == 0 else qpos
