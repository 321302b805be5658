"""Render a hand (and optionally an object) with contacts and normals drawn, offscreen.

The scene is built with :class:`mujoco.MjSpec` from a copy of the loaded hand's spec: the hand's
visual geoms are recoloured grey, the object (its query surface at ``scale`` metres per unit) is
added as a static translucent mesh, lights and a light gradient background are added. Contacts
are drawn as red spheres with arrows along their normals (out of the hand) as extra scene geoms.

Everything is drawn in a *view frame* tied to the hand: the root frame rotated so that the
fingers point up (world +z) and the palm faces +x. The camera looks from a fixed azimuth and
elevation in that frame, so every image of one hand shows it the same way, whatever the grasp's
world pose; the distance and the look-at point are fitted to the hand + object.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from dexonomy_core.errors import ConfigError
from dexonomy_core.so3 import matrix_to_quat, quat_to_matrix

if TYPE_CHECKING:
    import mujoco

    from dexonomy_core.hand import LoadedHand

HAND_GROUP = 2
OBJECT_GROUP = 1
HIDDEN_GROUP = 5


@dataclass(frozen=True)
class ContactMarker:
    """A contact to draw, on a hand link.

    Attributes:
        link: hand body name.
        point_link: (3,) float64, metres, link frame.
        normal_link: (3,) float64, unit, link frame, out of the hand.
    """

    link: str
    point_link: np.ndarray
    normal_link: np.ndarray


@dataclass(frozen=True)
class SceneObject:
    """An object mesh placed in the world.

    Attributes:
        vertices: (N, 3) float64, normalised object frame.
        faces: (M, 3) int64.
        scale: metres per normalised unit.
        T_world_obj: (7,) float64, object pose in the world (m, quat w,x,y,z).
    """

    vertices: np.ndarray
    faces: np.ndarray
    scale: float
    T_world_obj: np.ndarray


@dataclass(frozen=True)
class RenderStyle:
    """How images look.

    Attributes:
        width, height: image size, pixels.
        azimuth_deg: camera azimuth in the view frame (0: looking along +x at the back of the
            hand; 180: facing the palm).
        elevation_deg: camera elevation (negative: looking down on the hand).
        margin: fraction of the image left free around the fitted scene.
        hand_rgba, object_rgba, contact_rgba, normal_rgba: colours (0-1).
        contact_radius: sphere radius as a fraction of the scene radius (clipped to 1.5-6 mm).
        normal_length: arrow length as a fraction of the scene radius (clipped to 12-40 mm).
        shadows: cast shadows (slower on OSMesa).
        xray_contacts: contacts hidden behind the hand or inside the object show through,
            blended at ``xray_alpha`` (a second render of the markers alone).
    """

    width: int = 640
    height: int = 480
    azimuth_deg: float = 215.0
    elevation_deg: float = -22.0
    margin: float = 0.06
    hand_rgba: tuple[float, float, float, float] = (0.62, 0.63, 0.66, 1.0)
    object_rgba: tuple[float, float, float, float] = (0.16, 0.50, 0.88, 0.45)
    contact_rgba: tuple[float, float, float, float] = (0.90, 0.08, 0.08, 1.0)
    normal_rgba: tuple[float, float, float, float] = (1.0, 0.55, 0.0, 1.0)
    contact_radius: float = 0.045
    normal_length: float = 0.28
    shadows: bool = True
    xray_contacts: bool = True
    xray_alpha: float = 0.5


@dataclass
class _Built:
    model: mujoco.MjModel
    data: mujoco.MjData
    root_qpos: np.ndarray
    joint_adr: dict[str, int] = field(default_factory=dict)


# ----------------------------------------------------------------------------- frames


def view_rotation(hand: LoadedHand) -> np.ndarray:
    """(3, 3) rotation view frame <- hand root frame: palm normal -> +x, fingers -> +z.

    The finger direction is the mean fingertip position at the model's zero pose (thumb left
    out), made orthogonal to the palm normal.
    """
    n = np.asarray(hand.description.palm_normal, float)
    n = n / np.linalg.norm(n)
    from dexonomy_core.templates.geometry import link_frames_root

    cached = hand._cache.get("render_view_rotation")
    if cached is not None:
        return np.asarray(cached)
    zero = {j: 0.0 for j in hand.joint_names}
    model = hand.model
    for j in hand.joint_names:
        jid = model.joint(j).id
        if model.jnt_limited[jid]:
            zero[j] = float(np.clip(0.0, *model.jnt_range[jid]))
    frames = link_frames_root(hand, zero)
    tips = [frames[f.tip_link][1] for f in hand.description.fingers if f.name != "thumb"]
    if not tips:
        tips = [frames[f.tip_link][1] for f in hand.description.fingers]
    u = np.mean(tips, axis=0) if tips else np.array([0.0, 0.0, 1.0])
    u = u - np.dot(u, n) * n
    if np.linalg.norm(u) < 1e-6:
        u = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    u = u / np.linalg.norm(u)
    R = np.stack([n, np.cross(u, n), u])  # rows: the root axes that become view x, y, z
    hand._cache["render_view_rotation"] = R
    return R


# ----------------------------------------------------------------------------- scene


def visual_geom_ids(model: mujoco.MjModel) -> set[int]:
    """The hand geoms to draw: the visual group (2, Menagerie's convention) if any, else all."""
    groups = model.geom_group
    if (groups == 2).any():
        return {int(i) for i in np.flatnonzero(groups == 2)}
    return set(range(model.ngeom))  # no visual group (a URDF hand): its collision geoms


def _build(
    hand: LoadedHand, obj: SceneObject | None, T_view_obj: np.ndarray | None, style: RenderStyle
) -> _Built:
    import mujoco

    spec = hand.spec.copy()
    spec.compiler.discardvisual = False  # URDF-born hands set it; it would drop the object and sky
    visual = visual_geom_ids(hand.model)
    for i, g in enumerate(spec.geoms):
        if i in visual:
            g.group = HAND_GROUP
            g.material = ""
            g.rgba = list(style.hand_rgba)
        else:
            g.group = HIDDEN_GROUP
    for s in spec.sites:
        s.group = HIDDEN_GROUP
    for t in spec.tendons:
        t.group = HIDDEN_GROUP

    vis = spec.visual
    vis.global_.offwidth = max(style.width, 64)
    vis.global_.offheight = max(style.height, 64)
    vis.headlight.ambient = [0.22, 0.22, 0.22]
    vis.headlight.diffuse = [0.38, 0.38, 0.38]
    vis.headlight.specular = [0.05, 0.05, 0.05]
    vis.quality.shadowsize = 2048
    vis.quality.offsamples = 4

    sky = spec.add_texture()
    sky.name = "render_sky"
    sky.type = mujoco.mjtTexture.mjTEXTURE_SKYBOX
    sky.builtin = mujoco.mjtBuiltin.mjBUILTIN_GRADIENT
    sky.rgb1 = [1.0, 1.0, 1.0]
    sky.rgb2 = [0.80, 0.83, 0.87]
    sky.width = 64
    sky.height = 384

    key = spec.worldbody.add_light()
    key.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    key.pos = [1.0, -0.6, 1.5]
    key.dir = [-0.55, 0.35, -0.75]
    key.diffuse = [0.62, 0.62, 0.6]
    key.specular = [0.2, 0.2, 0.2]
    key.castshadow = style.shadows
    fill = spec.worldbody.add_light()
    fill.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    fill.pos = [-1.0, 1.0, 0.5]
    fill.dir = [0.6, -0.6, -0.3]
    fill.diffuse = [0.25, 0.25, 0.27]
    fill.specular = [0.0, 0.0, 0.0]
    fill.castshadow = False

    if obj is not None and T_view_obj is not None:
        mesh = spec.add_mesh()
        mesh.name = "render_object"
        mesh.uservert = (np.asarray(obj.vertices, float) * obj.scale).reshape(-1).tolist()
        mesh.userface = np.asarray(obj.faces, int).reshape(-1).tolist()
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
        geom = spec.worldbody.add_geom()
        geom.name = "render_object"
        geom.type = mujoco.mjtGeom.mjGEOM_MESH
        geom.meshname = "render_object"
        geom.pos = T_view_obj[:3].tolist()
        geom.quat = T_view_obj[3:].tolist()
        geom.contype = 0
        geom.conaffinity = 0
        geom.group = OBJECT_GROUP
        geom.rgba = list(style.object_rgba)
        geom.mass = 0.1

    model = spec.compile()
    data = mujoco.MjData(model)
    adr = {model.joint(j).name: int(model.jnt_qposadr[j]) for j in range(model.njnt)}
    return _Built(model=model, data=data, root_qpos=np.zeros(7), joint_adr=adr)


def _compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pose product a * b of (7,) poses (m, quat w,x,y,z)."""
    Ra = quat_to_matrix(a[3:])
    Rb = quat_to_matrix(b[3:])
    return np.concatenate([Ra @ b[:3] + a[:3], matrix_to_quat(Ra @ Rb)])


def _inverse(a: np.ndarray) -> np.ndarray:
    R = quat_to_matrix(a[3:])
    return np.concatenate([-R.T @ a[:3], matrix_to_quat(R.T)])


# ----------------------------------------------------------------------------- camera


def _camera_basis(azimuth_deg: float, elevation_deg: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """MuJoCo free-camera forward, right and up vectors (world) for an azimuth / elevation."""
    az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
    forward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    return forward, right, up


def fit_camera(points: np.ndarray, style: RenderStyle, fovy_deg: float) -> tuple[np.ndarray, float]:
    """Look-at point and distance so that every point lies inside the image, centred.

    The points are projected through the perspective camera; the look-at point is moved until
    their projected extent is centred and the distance until it fills the image less the margin.

    Args:
        points: (P, 3) float64, world (view) frame, metres.
        style: image size, view angles and margin.
        fovy_deg: the model's vertical field of view.

    Returns:
        (lookat (3,), distance metres).
    """
    forward, right, up = _camera_basis(style.azimuth_deg, style.elevation_deg)
    tan_y = np.tan(np.radians(fovy_deg) / 2) * (1 - 2 * style.margin)
    tan_x = tan_y * style.width / style.height
    x, y, z = points @ right, points @ up, points @ forward
    cx, cy, cz = (x.min() + x.max()) / 2, (y.min() + y.max()) / 2, (z.min() + z.max()) / 2
    distance = 1.0
    for _ in range(6):
        dx, dy, dz = x - cx, y - cy, z - cz
        distance = float(np.max(np.maximum(np.abs(dx) / tan_x, np.abs(dy) / tan_y) - dz))
        distance = max(distance, 1e-3)
        depth = distance + dz
        u, v = dx / depth, dy / depth  # image-plane slopes
        du, dv = (u.min() + u.max()) / 2, (v.min() + v.max()) / 2
        if abs(du) < 1e-4 * tan_x and abs(dv) < 1e-4 * tan_y:
            break
        cx += du * distance
        cy += dv * distance
    lookat = cx * right + cy * up + cz * forward
    return lookat, distance


def _scene_points(built: _Built, geom_ids: list[int], per_geom: int = 1500) -> np.ndarray:
    """Points that bound what is drawn, world frame: mesh vertices (at most ``per_geom`` per
    geom) and the bounding-box corners of primitives. (P, 3) float64."""
    import mujoco

    m, d = built.model, built.data
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    out = []
    for g in geom_ids:
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and m.geom_dataid[g] >= 0:
            mesh = m.geom_dataid[g]
            start, count = m.mesh_vertadr[mesh], m.mesh_vertnum[mesh]
            local = m.mesh_vert[start : start + count][:: max(1, count // per_geom)].astype(float)
        else:
            centre, half = m.geom_aabb[g, :3], m.geom_aabb[g, 3:]
            local = centre + signs * half
        out.append(local @ d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g])
    return np.concatenate(out) if out else np.zeros((1, 3))


# ----------------------------------------------------------------------------- drawing


def _add_markers(
    scene: mujoco.MjvScene, built: _Built, contacts: list[ContactMarker], radius: float, length: float, style
) -> None:
    import mujoco

    m, d = built.model, built.data
    eye = np.eye(3).reshape(9)
    for c in contacts:
        b = m.body(c.link).id
        R = d.xmat[b].reshape(3, 3)
        p = R @ np.asarray(c.point_link, float) + d.xpos[b]
        n = R @ np.asarray(c.normal_link, float)
        n = n / max(np.linalg.norm(n), 1e-12)
        if scene.ngeom + 2 > scene.maxgeom:
            return
        g = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(
            g,
            mujoco.mjtGeom.mjGEOM_SPHERE,
            np.array([radius, 0, 0]),
            p,
            eye,
            np.asarray(style.contact_rgba, np.float32),
        )
        g.category = mujoco.mjtCatBit.mjCAT_DECOR
        scene.ngeom += 1
        g = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(
            g,
            mujoco.mjtGeom.mjGEOM_ARROW,
            np.zeros(3),
            np.zeros(3),
            eye,
            np.asarray(style.normal_rgba, np.float32),
        )
        mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_ARROW, radius * 0.45, p, p + length * n)
        g.category = mujoco.mjtCatBit.mjCAT_DECOR
        scene.ngeom += 1


def render_hand(
    hand: LoadedHand,
    joints: dict[str, float],
    *,
    root_pose: np.ndarray | None = None,
    contacts: list[ContactMarker] | None = None,
    obj: SceneObject | None = None,
    style: RenderStyle | None = None,
    show_hand: bool = True,
) -> np.ndarray:
    """Render the hand at a joint configuration, with an object and contacts.

    Args:
        hand: the loaded hand.
        joints: joint name -> angle (radians; metres for prismatic joints); missing joints stay
            at the model's zero (clipped into their limits).
        root_pose: (7,) float64 world pose of the hand root (m, quat w,x,y,z); default identity.
            Only the pose of the object relative to the hand matters (see the module docstring).
        contacts: contacts to draw (link frame).
        obj: an object to draw at its world pose.
        style: image size, camera and colours.
        show_hand: False draws everything but the hand (a background reference for tests).

    Returns:
        (height, width, 3) uint8 RGB image.

    Raises:
        RenderUnavailableError: no offscreen OpenGL backend can be loaded.
        ConfigError: an unknown joint or contact link.
    """
    import mujoco

    from dexonomy_core.render.gl import MAX_SIZE, gl_context

    style = style or RenderStyle()
    if not (16 <= style.width <= MAX_SIZE[0] and 16 <= style.height <= MAX_SIZE[1]):
        raise ConfigError(
            f"image size {style.width}x{style.height} is out of range",
            f"use 16..{MAX_SIZE[0]} x 16..{MAX_SIZE[1]} pixels",
        )
    root = np.array([0, 0, 0, 1, 0, 0, 0], float) if root_pose is None else np.asarray(root_pose, float)
    R_view = view_rotation(hand)
    T_view_root = np.concatenate([np.zeros(3), matrix_to_quat(R_view)])
    T_view_obj = None
    if obj is not None:
        T_view_obj = _compose(T_view_root, _compose(_inverse(root), np.asarray(obj.T_world_obj, float)))

    unknown = [j for j in joints if j not in hand.joint_names]
    if unknown:
        raise ConfigError(f"unknown joint(s) {', '.join(unknown)}", f"valid: {', '.join(hand.joint_names)}")
    bad_links = [c.link for c in contacts or [] if c.link not in hand.body_names]
    if bad_links:
        raise ConfigError(f"unknown contact link(s) {', '.join(bad_links)}", "use the hand's body names")

    ctx = gl_context()
    built = _build(hand, obj, T_view_obj, style)
    m, d = built.model, built.data
    d.qpos[:] = m.qpos0
    for j in hand.joint_names:
        jid = m.joint(j).id
        value = joints.get(j, 0.0)
        if j not in joints and m.jnt_limited[jid]:
            value = float(np.clip(0.0, *m.jnt_range[jid]))
        d.qpos[built.joint_adr[j]] = value
    d.qpos[:7] = T_view_root
    mujoco.mj_kinematics(m, d)
    mujoco.mj_camlight(m, d)

    visible = [i for i in range(m.ngeom) if m.geom_group[i] in (HAND_GROUP, OBJECT_GROUP)]
    points = _scene_points(built, visible)
    lookat, distance = fit_camera(points, style, float(m.vis.global_.fovy))
    scene_radius = float(np.linalg.norm(points.max(0) - points.min(0))) / 2
    radius = float(np.clip(style.contact_radius * scene_radius, 0.0015, 0.006))
    length = float(np.clip(style.normal_length * scene_radius, 0.012, 0.04))

    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = lookat
    camera.distance = distance
    camera.azimuth = style.azimuth_deg
    camera.elevation = style.elevation_deg

    option = mujoco.MjvOption()
    option.geomgroup[:] = 0
    option.geomgroup[OBJECT_GROUP] = 1
    if show_hand:
        option.geomgroup[HAND_GROUP] = 1
    option.sitegroup[:] = 0
    option.tendongroup[:] = 0

    scene = mujoco.MjvScene(m, maxgeom=m.ngeom + 2 * len(contacts or []) + 16)
    scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(style.shadows)
    scene.flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 1
    mujoco.mjv_updateScene(m, d, option, None, camera, mujoco.mjtCatBit.mjCAT_ALL, scene)
    if show_hand and contacts:
        _add_markers(scene, built, contacts, radius, length, style)

    ctx.make_current()
    mjr = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_100)
    try:
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, mjr)
        rect = mujoco.MjrRect(0, 0, style.width, style.height)
        mujoco.mjr_render(rect, scene, mjr)
        rgb = np.empty((style.height, style.width, 3), np.uint8)
        mujoco.mjr_readPixels(rgb, None, rect, mjr)
        if show_hand and contacts and style.xray_contacts:
            # the markers alone on black: where they are, blend them over whatever hides them
            option.geomgroup[:] = 0
            mujoco.mjv_updateScene(m, d, option, None, camera, mujoco.mjtCatBit.mjCAT_ALL, scene)
            _add_markers(scene, built, contacts, radius, length, style)
            scene.flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 0
            scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            mujoco.mjr_render(rect, scene, mjr)
            markers = np.empty_like(rgb)
            mujoco.mjr_readPixels(markers, None, rect, mjr)
            mask = markers.max(axis=-1) > 8
            a = float(style.xray_alpha)
            rgb[mask] = np.round((1 - a) * rgb[mask] + a * markers[mask]).astype(np.uint8)
    finally:
        mjr.free()
    return np.flipud(rgb).copy()
