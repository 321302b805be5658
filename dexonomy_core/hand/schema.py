"""The hand description: the schema of ``hands/<name>/hand.yaml``.

One YAML file per hand says where its model comes from, how the model is modified when it is
loaded, and the hand's grasp-relevant geometry. Every model is strict (``extra="forbid"``): an
unknown or misspelled key is an error, never silently ignored. Names of links (MuJoCo bodies),
joints and actuators are only strings here; :func:`dexonomy_core.hand.loader.load_hand`
cross-checks them against the compiled model.

Conventions: metres; every point, normal and segment is in the frame of the link that carries it
(``p_link``), except ``palm_normal`` and ``grasp_centre``, which are in the root body's frame.

Example (abridged)::

    schema_version: 1
    name: allegro
    model: {menagerie: wonik_allegro, entry: right_hand}
    root_body: palm
    palm_normal: [1, 0, 0]
    grasp_centre: [0.05, 0, -0.04]
    fingers:
      - {name: index, links: [ff_tip, ff_distal, ff_medial, ff_proximal], tip_link: ff_tip}
    palm_links: [palm]
    keypoints:
      - {name: ff_tip_pad, link: ff_tip, point: [0.01, 0, 0.005], normal: [1, 0, 0]}
    skeleton:
      ff_distal: [[[0, 0, 0.005], [0, 0, 0.03]]]
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

SCHEMA_VERSION = 1

Vec3 = tuple[float, float, float]
Segment = tuple[Vec3, Vec3]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _unit(v: Vec3, what: str) -> Vec3:
    n = math.sqrt(sum(c * c for c in v))
    if not n > 1e-9:
        raise ValueError(f"{what} must be a non-zero vector")
    return (v[0] / n, v[1] / n, v[2] / n)


# ------------------------------------------------------------------------------- model sources


class MenagerieSource(_Strict):
    """A model of MuJoCo Menagerie, resolved by the ``mujoco-menagerie`` package.

    Attributes:
        menagerie: the Menagerie robot name (``shadow_hand``, ``wonik_allegro``, ``leap_hand``).
        entry: the robot's entry point (``right_hand``).
        fusestatic: override MuJoCo's ``<compiler fusestatic>`` (None keeps the file's value).
    """

    menagerie: str
    entry: str = "right_hand"
    fusestatic: bool | None = None


class PinnedAsset(_Strict):
    """A folder of model files pinned to one upstream commit, verified by checksums.

    Resolved in this order: ``$DEXONOMY_ASSETS/<folder>``; the user cache
    (``dexonomy_core.paths.cache_dir()/assets/<folder>-<commit>``); else downloaded from
    ``url`` (the folder at ``commit``) into that cache, every file checked against ``files``.

    Attributes:
        folder: folder name below the asset root (``dex-urdf/inspire_hand``).
        file: the model file (MJCF or URDF) relative to the folder.
        url: base URL of the folder at the pinned commit; ``<url>/<relative path>`` is fetched.
        commit: the pinned upstream commit (part of the cache key).
        license: SPDX id of the asset's licence.
        files: relative path -> sha256 (hex) of every file the model needs.
    """

    folder: str
    file: str
    url: str
    commit: str
    license: str
    files: dict[str, str] = Field(min_length=1)

    @field_validator("files")
    @classmethod
    def _hex(cls, files: dict[str, str]) -> dict[str, str]:
        for rel, digest in files.items():
            if len(digest) != 64 or any(c not in "0123456789abcdef" for c in digest.lower()):
                raise ValueError(f"files[{rel!r}] must be a 64-digit hex sha256")
        return files

    @model_validator(mode="after")
    def _file_listed(self) -> PinnedAsset:
        if self.file not in self.files:
            raise ValueError(f"the model file {self.file!r} must be listed in files (with its sha256)")
        return self


class AssetSource(_Strict):
    """``model: {asset: {...}, fusestatic: false}``: a pinned upstream folder (see PinnedAsset)."""

    asset: PinnedAsset
    fusestatic: bool | None = None


class FileSource(_Strict):
    """``model: {file: path}``: an MJCF or URDF file, relative to the hand.yaml's folder."""

    file: str
    fusestatic: bool | None = None


ModelSource = MenagerieSource | AssetSource | FileSource


# ------------------------------------------------------------------------------- modifications


class ActuatorGains(_Strict):
    """Gains of one position actuator (overrides of the hand-wide values)."""

    kp: float | None = Field(default=None, gt=0)
    forcerange: tuple[float, float] | None = None


class Actuators(_Strict):
    """How the position actuators are set when the model is loaded.

    Every position actuator (gain fixed, bias affine with ``biasprm[1] = -kp``, the MJCF
    ``<position>`` shorthand) gets ``kp`` and a force limit ``forcerange`` (N or N m) — the
    values of the reference code and of DexGraspBench. Other actuators are left untouched.

    Attributes:
        kp: position gain, N m / rad (or N / m).
        forcerange: (min, max) actuator force; ``null`` keeps each actuator's own limit (none
            for most models).
        remove: actuators of the model deleted first, by name (e.g. a tendon actuator that
            drives two joints, to be replaced by one actuator per joint with ``add``).
        add: joints that get a new position actuator (models that ship none, e.g. a URDF);
            its ctrlrange is the joint range; named ``<joint>_pos``.
        overrides: per-actuator gains, by actuator name (after ``add``).
    """

    kp: float = Field(default=5.0, gt=0)
    forcerange: tuple[float, float] | None = (-3.0, 3.0)
    remove: list[str] = Field(default_factory=list)
    add: list[str] = Field(default_factory=list)
    overrides: dict[str, ActuatorGains] = Field(default_factory=dict)

    @field_validator("forcerange")
    @classmethod
    def _ordered(cls, fr: tuple[float, float] | None) -> tuple[float, float] | None:
        if fr is not None and not fr[0] < fr[1]:
            raise ValueError("forcerange must be (min, max) with min < max")
        return fr


class JointDynamics(_Strict):
    """Rotor inertia and damping given to every hand joint on load (None keeps the model's).

    Models converted from a URDF often carry neither, and their links weigh grams: a position
    actuator of kp = 5 on a 1e-7 kg m² link oscillates with a period below MuJoCo's 4 ms
    validation step and the simulation blows up. A reflected motor inertia fixes that.

    Attributes:
        armature: kg m² (rotational joints) added to each joint's inertia.
        damping: N m s / rad on each joint.
    """

    armature: float | None = Field(default=None, ge=0)
    damping: float | None = Field(default=None, ge=0)


class RootFrame(_Strict):
    """The pose of ``root_body`` in a frame another tool puts the hand's free joint on.

    Attributes:
        pos: (3,) metres, the root body's origin in that frame.
        quat: (4,) w,x,y,z, the root body's orientation in that frame (normalised on load).
    """

    pos: Vec3 = (0.0, 0.0, 0.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)

    @field_validator("quat")
    @classmethod
    def _normalise(cls, q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        n = math.sqrt(sum(c * c for c in q))
        if not n > 1e-9:
            raise ValueError("quat must be a non-zero quaternion (w, x, y, z)")
        return (q[0] / n, q[1] / n, q[2] / n, q[3] / n)


MODEL_FRAME = "model"
"""The ``root_frames`` key of the model file's own world frame."""


class HandVariant(_Strict):
    """The hand as another tool models it: fields that replace the description's own.

    A field left out keeps the description's value; ``{}`` for ``joint_dynamics`` keeps the
    model file's joints as they are. Loaded with ``load_hand(name, variant=...)``.

    Attributes:
        actuators: replaces ``actuators`` (e.g. the model file's own tendon actuators kept).
        joint_dynamics: replaces ``joint_dynamics``.
    """

    actuators: Actuators | None = None
    joint_dynamics: JointDynamics | None = None


class Collision(_Strict):
    """Self-collision settings.

    Attributes:
        exclude_pairs: link pairs never checked against each other (besides parent-child pairs);
            also added to the MuJoCo model as ``<contact><exclude>``.
    """

    exclude_pairs: list[tuple[str, str]] = Field(default_factory=list)


# ------------------------------------------------------------------------------- geometry


class Finger(_Strict):
    """One finger, in the order the description lists them (thumb usually last or first).

    Attributes:
        name: finger name (``thumb``, ``index``, ...).
        links: the finger's links, distal -> proximal.
        tip_link: the link whose contact is the fingertip contact (usually ``links[0]``).
    """

    name: str
    links: list[str] = Field(min_length=1)
    tip_link: str

    @model_validator(mode="after")
    def _tip_in_links(self) -> Finger:
        if self.tip_link not in self.links:
            import difflib

            close = difflib.get_close_matches(self.tip_link, self.links, n=1, cutoff=0.6)
            hint = f" (the links have {close[0]!r}: fix whichever of the two is misspelled)" if close else ""
            raise ValueError(
                f"tip_link {self.tip_link!r} must be one of the finger's links {self.links}{hint}"
            )
        return self


class Keypoint(_Strict):
    """A named contact keypoint on a link.

    Attributes:
        name: unique keypoint name.
        link: the link (MuJoCo body) that carries it.
        point: (3,) metres, link frame; on the link's collision surface.
        normal: (3,) unit, link frame; points out of the hand (normalised on load).
    """

    name: str
    link: str
    point: Vec3
    normal: Vec3

    @field_validator("normal")
    @classmethod
    def _normalise(cls, v: Vec3) -> Vec3:
        return _unit(v, "normal")


SkeletonMap = dict[str, Annotated[list[Segment], Field(min_length=1)]]


class HandDescription(_Strict):
    """A validated ``hand.yaml`` (see the module docstring for an example).

    Attributes:
        schema_version: must be 1.
        name: the hand's registry name.
        model: where the model comes from (Menagerie, a pinned asset folder, or a local file).
        root_body: the body that becomes the hand's root (gets the free joint); bodies above it
            are dropped when the model is loaded.
        palm_normal: (3,) unit, root frame: out of the palm toward a held object.
        grasp_centre: (3,) metres, root frame: a point in front of the palm.
        locked_joints: joints removed on load (their bodies become rigid at the joint's zero).
        actuators: position actuator gains and additions.
        joint_dynamics: armature and damping set on every hand joint (models that lack them).
        fingers: ordered fingers.
        palm_links: the links that form the palm.
        keypoints: contact keypoints.
        skeleton: link -> segments ``[[p0, p1], ...]`` (metres, link frame), zero thickness,
            inside the link's collision geometry; shorter at the fingertips.
        collision: self-collision exclusions.
        root_frames: frame name -> the root body's pose in that frame: the frame another tool
            puts the hand's free joint on when it loads its own copy of the model (a grasp
            file's 7 root numbers are that frame's pose). ``model`` is the model file's world
            frame, read from the file when not given; a tool (a file-format plugin) looks up
            its own name first and falls back to ``model``.
        variants: name -> the hand as another tool models it (:class:`HandVariant`), e.g. the
            ``dexgraspbench`` protocol of the validator; a tool whose name is not here uses the
            description as it is.
        description: free text (provenance lives in the hand's README.md).
    """

    schema_version: Literal[1]
    name: str = Field(min_length=1)
    model: ModelSource
    root_body: str
    palm_normal: Vec3
    grasp_centre: Vec3
    locked_joints: list[str] = Field(default_factory=list)
    actuators: Actuators = Field(default_factory=Actuators)
    joint_dynamics: JointDynamics = Field(default_factory=JointDynamics)
    fingers: list[Finger] = Field(min_length=1)
    palm_links: list[str] = Field(min_length=1)
    keypoints: list[Keypoint] = Field(default_factory=list)
    skeleton: SkeletonMap = Field(default_factory=dict)
    collision: Collision = Field(default_factory=Collision)
    root_frames: dict[str, RootFrame] = Field(default_factory=dict)
    variants: dict[str, HandVariant] = Field(default_factory=dict)
    description: str = ""

    def with_variant(self, name: str | None) -> HandDescription:
        """This description with variant ``name``'s fields in place (itself if it has none)."""
        variant = self.variants.get(name) if name else None
        if variant is None:
            return self
        update = {k: getattr(variant, k) for k in variant.model_fields_set if getattr(variant, k) is not None}
        return self.model_copy(update=update)

    @field_validator("palm_normal")
    @classmethod
    def _normalise(cls, v: Vec3) -> Vec3:
        return _unit(v, "palm_normal")

    @model_validator(mode="after")
    def _unique_names(self) -> HandDescription:
        for what, names in (
            ("finger", [f.name for f in self.fingers]),
            ("keypoint", [k.name for k in self.keypoints]),
        ):
            dupes = sorted({n for n in names if names.count(n) > 1})
            if dupes:
                raise ValueError(f"{what} names must be unique; repeated: {', '.join(dupes)}")
        return self

    # ---------------------------------------------------------------- convenience (no MuJoCo)

    def finger_links(self) -> list[str]:
        """Every finger link, finger by finger, distal -> proximal."""
        return [link for f in self.fingers for link in f.links]

    def link_names(self) -> list[str]:
        """Every link the description refers to (fingers, palm, keypoints, skeleton, exclusions)."""
        seen: dict[str, None] = {self.root_body: None}
        for link in self.finger_links() + self.palm_links:
            seen[link] = None
        for kp in self.keypoints:
            seen[kp.link] = None
        for link in self.skeleton:
            seen[link] = None
        for a, b in self.collision.exclude_pairs:
            seen[a] = None
            seen[b] = None
        return list(seen)

    def keypoints_of(self, link: str) -> list[Keypoint]:
        """The keypoints carried by ``link``."""
        return [k for k in self.keypoints if k.link == link]


def schema_json() -> dict[str, Any]:
    """The JSON schema of ``hand.yaml`` (for editors and documentation)."""
    return HandDescription.model_json_schema()
