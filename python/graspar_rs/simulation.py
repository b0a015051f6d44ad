"""The paper's simulation (§VI, Fig. 5–7): the cone-like mineral fixed in an arbitrary
orientation, the camera at two starting positions, 9° steps, until the grasp sits at the
bottom of a 3D attractive region; run with the paper's fixed schedule and with the adaptive
rule from the same starts.

>>> from graspar_rs.simulation import paper_simulation
>>> sim = paper_simulation(region_map=False)
>>> [run.reason for run in sim.runs["fixed"]]
['delta_rose', 'delta_rose']
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import numpy as np

from .meshes import as_mesh
from . import shapes
from ._core import Gripper, InvalidInputError, Mesh, silhouette
from .viewpoint import (
    AttractiveRegionMap,
    CallbackViewSource,
    LoopResult,
    MeshViewSource,
    ViewpointLoop,
    check_rotation,
    attractive_region_map,
    rotation_about,
    rotation_from_view,
    view_sphere_point,
)

__all__ = [
    "FakeCamera",
    "PaperSimulation",
    "START_CAMERAS",
    "Squeeze",
    "camera_start",
    "paper_gripper",
    "paper_mineral",
    "paper_simulation",
    "random_rotations",
    "real_like_meshes",
    "squeeze",
]

#: The mineral's orientation in the world (object → world), "an arbitrary orientation".
OBJECT_ORIENTATION = rotation_about([0.3, -0.5, 0.8], 0.9)

#: The two starting camera positions (polar, azimuth) in degrees, in the *object's* frame:
#: polar 0 looks down on the tip, 180 up at the base. The paper's runs took 6 and 7 steps.
START_CAMERAS = ((36.0, 20.0), (152.0, 200.0))


def paper_mineral(segments: int = 96) -> Mesh:
    """The cone-like mineral of the simulation, in millimetres.

    Base radius 20, height 40, tip rounded by a sphere of radius 4 (a lump about 40 mm
    across, as on a sorting conveyor); :func:`graspar_rs.shapes.mineral_cone`.

    Parameters
    ----------
    segments : int, default 96
        Segments around the cone's axis.

    Returns
    -------
    Mesh
        A closed mesh standing on z = 0 along +z, millimetres.

    Examples
    --------
    >>> from graspar_rs.simulation import paper_mineral
    >>> mesh = paper_mineral(48)
    >>> mesh.is_closed, round(float(mesh.vertices[:, 2].max()), 1) <= 40.0
    (True, True)
    """
    return shapes.mineral_cone(20.0, 40.0, 4.0, segments)


def paper_gripper() -> Gripper:
    """The three-finger gripper of the simulation, in millimetres.

    Returns
    -------
    Gripper
        Opens to δ = 60 mm, closes to 2 mm, fingers of radius 1.5 mm.

    Examples
    --------
    >>> from graspar_rs.simulation import paper_gripper
    >>> paper_gripper()
    Gripper(open_radius=60, closed_radius=2, finger_radius=1.5)
    """
    return Gripper(60.0, 2.0, 1.5)


def camera_start(polar_deg: float, azimuth_deg: float) -> np.ndarray:
    """Object → gripper rotation for a camera at (polar, azimuth) degrees in the object's frame.

    The object is held at :data:`OBJECT_ORIENTATION` in the world; the camera sits at
    :func:`~graspar_rs.viewpoint.view_sphere_point` of the two angles in object coordinates
    and looks at the object's origin.

    Parameters
    ----------
    polar_deg : float
        Camera's angle from the object's +z axis (its tip), degrees.
    azimuth_deg : float
        Camera's angle about the object's z axis, degrees.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        Rotation that takes object to gripper coordinates.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.simulation import camera_start
    >>> from graspar_rs.viewpoint import camera_position
    >>> np.round(camera_position(camera_start(90.0, 0.0)), 6).tolist()
    [1.0, 0.0, 0.0]
    """
    cam_obj = view_sphere_point(math.radians(polar_deg), math.radians(azimuth_deg))
    cam_world = OBJECT_ORIENTATION @ cam_obj
    world_to_gripper = rotation_from_view(-cam_world)
    return world_to_gripper @ OBJECT_ORIENTATION


@dataclass
class PaperSimulation:
    """The runs of :func:`paper_simulation`.

    Parameters
    ----------
    mesh : Mesh
        The mineral (:func:`paper_mineral`).
    gripper : Gripper
        The gripper (:func:`paper_gripper`).
    runs : dict of str to list of LoopResult
        For ``'fixed'`` and ``'adaptive'``, one result per starting camera.
    starts : list of numpy.ndarray
        The starting rotations (object → gripper), one per :data:`START_CAMERAS`.
    region : AttractiveRegionMap, optional
        δ over a grid of view directions (Fig. 5), when it was computed.

    Examples
    --------
    >>> from graspar_rs.simulation import paper_simulation
    >>> sim = paper_simulation(region_map=False, segments=48)
    >>> sorted(sim.runs), len(sim.starts)
    (['adaptive', 'fixed'], 2)
    """
    mesh: Mesh
    gripper: Gripper
    #: strategy -> one LoopResult per start
    runs: Dict[str, List[LoopResult]]
    starts: List[np.ndarray]
    region: Optional[AttractiveRegionMap] = None

    def summary(self) -> Dict[str, Any]:
        """The simulation as plain JSON-ready values.

        Returns
        -------
        dict
            The object, the gripper's radii (mm), the starting cameras (degrees), every run
            (:meth:`LoopResult.to_dict`) and, when computed, the region map.

        Examples
        --------
        >>> from graspar_rs.simulation import paper_simulation
        >>> summary = paper_simulation(region_map=False, segments=48).summary()
        >>> summary["gripper"], "region_map" in summary
        ({'open_radius': 60.0, 'closed_radius': 2.0, 'finger_radius': 1.5}, False)
        """
        out: Dict[str, Any] = {
            "object": "cone-like mineral: base radius 20 mm, height 40 mm, tip radius 4 mm",
            "gripper": {
                "open_radius": self.gripper.open_radius,
                "closed_radius": self.gripper.closed_radius,
                "finger_radius": self.gripper.finger_radius,
            },
            "start_cameras_deg": [list(s) for s in START_CAMERAS],
            "runs": {k: [r.to_dict() for r in v] for k, v in self.runs.items()},
        }
        if self.region is not None:
            out["region_map"] = self.region.to_dict()
        return out


def paper_simulation(
    *,
    step_deg: float = 9.0,
    max_views: int = 30,
    region_map: bool = True,
    progress: Any = False,
    segments: int = 96,
) -> PaperSimulation:
    """Run the paper's simulation: both strategies from both starting cameras.

    Each of ``'fixed'`` and ``'adaptive'`` runs a :class:`~graspar_rs.viewpoint.ViewpointLoop`
    on :func:`paper_mineral` with :func:`paper_gripper` from each of :data:`START_CAMERAS`;
    unless ``region_map=False``, δ over a grid of view directions is added for Fig. 5.

    Parameters
    ----------
    step_deg : float, default 9.0
        The loop's step, degrees.
    max_views : int, default 30
        The loop's view limit per run.
    region_map : bool, default True
        Also compute :func:`~graspar_rs.viewpoint.attractive_region_map` (19 × 36 views).
    progress : bool or callable, default False
        Passed to :func:`~graspar_rs.viewpoint.attractive_region_map`.
    segments : int, default 96
        Passed to :func:`paper_mineral`.

    Returns
    -------
    PaperSimulation
        The mesh, gripper, runs, starts and region map.

    Examples
    --------
    >>> from graspar_rs.simulation import paper_simulation
    >>> sim = paper_simulation(region_map=False)
    >>> [run.certified for run in sim.runs["adaptive"]]
    [True, True]
    """
    mesh = paper_mineral(segments)
    gripper = paper_gripper()
    starts = [camera_start(*c) for c in START_CAMERAS]
    runs: Dict[str, List[LoopResult]] = {}
    for strategy in ("fixed", "adaptive"):
        runs[strategy] = [
            ViewpointLoop(MeshViewSource(mesh), gripper, step_deg=step_deg, strategy=strategy, max_views=max_views).run(r0)
            for r0 in starts
        ]
    region = attractive_region_map(mesh, gripper, progress=progress) if region_map else None
    return PaperSimulation(mesh=mesh, gripper=gripper, runs=runs, starts=starts, region=region)


class FakeCamera:
    """A simulated overhead camera for :class:`~graspar_rs.viewpoint.CallbackViewSource`.

    It renders the mesh's orthographic silhouette into an anti-aliased grey image (bright
    object, level 200, on a dark background, level 30, optional Gaussian noise) and gives the
    rim depth at plane points, as a depth sensor would. Pixel (row, col) sits at the plane
    point ``origin + (col, row) · pixel_size``; the image is centred on the optical axis.

    Parameters
    ----------
    mesh : Mesh
        The object, in its own frame.
    rotation : array_like, shape (3, 3), optional
        The object's orientation, object → gripper; default the identity.
    size : int, default 256
        Image side, pixels.
    pixel_size : float, optional
        Side of a pixel in the mesh's units; default such that the image holds the mesh's
        bounding sphere about the origin (2.2 radii) in every view.
    noise : float, default 0.0
        Standard deviation of the Gaussian grey-level noise.
    supersample : int, default 4
        Samples per pixel side for the anti-aliasing.
    seed : int, default 0
        Seed of the noise.

    Attributes
    ----------
    pixel_size : float
        Side of a pixel, mesh units.
    origin : (float, float)
        Plane position of pixel (0, 0)'s centre.
    moves : list of (numpy.ndarray, float)
        Every ``rotate(axis, angle)`` call so far.

    Examples
    --------
    >>> from graspar_rs.simulation import FakeCamera, paper_mineral
    >>> cam = FakeCamera(paper_mineral(), size=128)
    >>> image, depth = cam.observe()
    >>> image.shape, image.dtype
    ((128, 128), dtype('uint8'))
    """

    def __init__(
        self,
        mesh: Mesh,
        rotation: Optional[Any] = None,
        *,
        size: int = 256,
        pixel_size: Optional[float] = None,
        noise: float = 0.0,
        supersample: int = 4,
        seed: int = 0,
    ) -> None:
        self.mesh = mesh
        self.rotation = np.eye(3) if rotation is None else check_rotation(rotation)
        self.size = int(size)
        # by default the image holds the mesh's bounding sphere about the origin in every view
        reach = float(np.linalg.norm(np.asarray(mesh.vertices), axis=1).max())
        self.pixel_size = float(pixel_size) if pixel_size is not None else 2.2 * reach / self.size
        self.origin = (-0.5 * self.size * self.pixel_size, -0.5 * self.size * self.pixel_size)
        self.noise = float(noise)
        self.supersample = int(supersample)
        self.rng = np.random.default_rng(seed)
        self.moves: List[Any] = []

    def render(self) -> np.ndarray:
        """The current view as an image.

        Returns
        -------
        numpy.ndarray, shape (size, size), uint8
            The grey image.

        Examples
        --------
        >>> from graspar_rs.simulation import FakeCamera, paper_mineral
        >>> image = FakeCamera(paper_mineral(48), size=64).render()
        >>> int(image.min()), int(image.max())
        (30, 200)
        """
        return self.observe()[0]

    def _rasterise(self, outline: np.ndarray) -> np.ndarray:
        n, ss, px = self.size, self.supersample, self.pixel_size
        ox, oy = self.origin
        # sample points: ss × ss per pixel, at plane coordinates
        offs = (np.arange(ss) + 0.5) / ss - 0.5
        samples = (np.arange(n)[:, None] + offs[None, :]).reshape(-1) * px  # square image
        xs, ys = ox + samples, oy + samples
        p0 = outline
        p1 = np.roll(outline, -1, axis=0)
        cover = np.zeros((n * ss, n * ss), dtype=bool)
        lo_y, hi_y = np.minimum(p0[:, 1], p1[:, 1]), np.maximum(p0[:, 1], p1[:, 1])
        for r, y in enumerate(ys):
            sel = (lo_y <= y) & (y < hi_y)
            if not sel.any():
                continue
            a, b = p0[sel], p1[sel]
            x = np.sort(a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1]))
            cover[r] = (np.searchsorted(x, xs) % 2) == 1
        frac = cover.reshape(n, ss, n, ss).mean(axis=(1, 3))
        img = 30.0 + 170.0 * frac
        if self.noise > 0:
            img = img + self.rng.normal(0.0, self.noise, img.shape)
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)

    def observe(self) -> Any:
        """``(image, depth)`` for :class:`~graspar_rs.viewpoint.CallbackViewSource`.

        Returns
        -------
        image : numpy.ndarray, shape (size, size), uint8
            The grey image of the current view.
        depth : callable
            Rim depth along ``Z_g`` (mesh units) at (k, 2) plane points, shape (k,).

        Raises
        ------
        MeshError
            The mesh covers no area in this view.

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.simulation import FakeCamera, paper_mineral
        >>> image, depth = FakeCamera(paper_mineral(48), size=64).observe()
        >>> depth(np.zeros((3, 2))).shape
        (3,)
        """
        sil = silhouette(self.mesh, self.rotation)
        image = self._rasterise(sil.outline)
        return image, (lambda p: np.atleast_1d(sil.depth_at(p)))

    def rotate(self, axis: Any, angle: float) -> None:
        """Turn the object by ``angle`` about the gripper-frame ``axis`` (the camera orbits).

        Parameters
        ----------
        axis : array_like, shape (3,)
            Rotation axis, gripper frame.
        angle : float
            Turn, radians.

        Examples
        --------
        >>> from graspar_rs.simulation import FakeCamera, paper_mineral
        >>> cam = FakeCamera(paper_mineral(48), size=64)
        >>> cam.rotate([1.0, 0.0, 0.0], 0.1)
        >>> len(cam.moves)
        1
        """
        self.rotation = rotation_about(axis, angle) @ self.rotation
        self.moves.append((np.asarray(axis, dtype=float), float(angle)))

    def source(self, **kwargs: Any) -> Any:
        """A :class:`~graspar_rs.viewpoint.CallbackViewSource` around this camera.

        Parameters
        ----------
        **kwargs
            Further keywords of :class:`~graspar_rs.viewpoint.CallbackViewSource` (threshold,
            bright_object, smoothing, control_points); ``pixel_size`` and ``origin`` are the
            camera's.

        Returns
        -------
        CallbackViewSource
            A source that observes and moves through this camera.

        Examples
        --------
        >>> from graspar_rs.simulation import FakeCamera, paper_mineral
        >>> source = FakeCamera(paper_mineral(48), size=64).source()
        >>> source.observe().image.shape
        (64, 64)
        """
        return CallbackViewSource(self.observe, self.rotate, pixel_size=self.pixel_size, origin=self.origin, **kwargs)


# --------------------------------------------------------------------------- real-like meshes


def _scaled(mesh: Mesh, axes: Any = (1.0, 1.0, 1.0), radius: float = 20.0) -> Mesh:
    v = np.asarray(mesh.vertices) * np.asarray(axes, dtype=float)
    v = v - v.mean(axis=0)
    return Mesh(v * (radius / float(np.linalg.norm(v, axis=1).max())), np.asarray(mesh.faces))


def real_like_meshes(radius: float = 20.0) -> List[Any]:
    """The loop's benchmark objects: 21 ``(name, mesh)`` pairs, deterministic.

    Each is scaled to a bounding radius of ``radius`` about its vertex centroid:

    - 7 *pebbles*: smooth, gently lumpy (``lumpy_sphere``, amplitude 0.12) and stretched to
      random aspect ratios;
    - 7 *faceted* rocks: convex hulls of 24 to 96 random points (``rock``);
    - 7 *lumps*: strongly lumpy, non-convex (amplitude 0.35) and stretched.

    Parameters
    ----------
    radius : float, default 20.0
        Bounding radius of every mesh (mm for the benchmarks).

    Returns
    -------
    list of (str, Mesh)
        Names ``'pebble 0'`` … ``'lump 6'`` and their meshes.

    Examples
    --------
    >>> from graspar_rs.simulation import real_like_meshes
    >>> meshes = real_like_meshes()
    >>> len(meshes), [name for name, _ in meshes[::7]]
    (21, ['pebble 0', 'faceted 0', 'lump 0'])
    """
    rng = np.random.default_rng(2024)
    out: List[Any] = []
    for s in range(7):
        ax = (1.0, rng.uniform(0.65, 0.95), rng.uniform(0.45, 0.8))
        out.append((f"pebble {s}", _scaled(shapes.lumpy_sphere(1.0, 16, 6, 0.12, s), ax, radius)))
    for s in range(7):
        out.append((f"faceted {s}", _scaled(shapes.rock(1.0, (24, 40, 64, 96)[s % 4], s), radius=radius)))
    for s in range(7):
        ax = (1.0, rng.uniform(0.7, 1.0), rng.uniform(0.6, 0.9))
        out.append((f"lump {s}", _scaled(shapes.lumpy_sphere(1.0, 16, 10, 0.35, 100 + s), ax, radius)))
    return out


def random_rotations(count: int, seed: int = 0) -> List[np.ndarray]:
    """``count`` rotations drawn uniformly from SO(3) (random unit quaternions), deterministic.

    Parameters
    ----------
    count : int
        Number of rotations.
    seed : int, default 0
        Seed; equal seeds give equal rotations.

    Returns
    -------
    list of numpy.ndarray, each shape (3, 3)
        Proper rotation matrices.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.simulation import random_rotations
    >>> rotations = random_rotations(3, seed=1)
    >>> len(rotations), all(np.allclose(r.T @ r, np.eye(3)) for r in rotations)
    (3, True)
    """
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        q = rng.normal(size=4)
        w, x, y, z = q / np.linalg.norm(q)
        out.append(
            np.array(
                [
                    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
                ]
            )
        )
    return out


# --------------------------------------------------------------------------- physics


@dataclass(frozen=True)
class Squeeze:
    """How a squeeze in the physics engine ended (:func:`squeeze`).

    Each field is described where it is declared; lengths are in the mesh's units.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.simulation import Squeeze
    >>> Squeeze(True, 10.0, 1.5, np.eye(3), np.zeros(3), 0.0, 0.0, 3, 3.0).held
    True
    """

    #: the object rests between the three fingers, each touching it (in the last 10 ms),
    #: the fingers open
    held: bool
    #: the fingers' common axis radius at rest (the mesh's units)
    delta: float
    #: how far the object turned from where it started, degrees
    turned_deg: float
    #: the object's orientation at rest (object → gripper), and its rest translation
    rotation: np.ndarray
    translation: np.ndarray
    #: the largest angular speed (rad/s) and the fingers' speed (mesh units/s) at the end
    spin: float
    closing_speed: float
    #: fingers touching the object in the last 10 ms
    touching: int
    #: simulated seconds
    seconds: float


def squeeze(
    mesh: Mesh,
    rotation: Any,
    center: Any,
    theta: float,
    gripper: Gripper,
    *,
    open_delta: Optional[float] = None,
    force: float = 2.0,
    seconds: float = 3.0,
    timestep: float = 2e-4,
) -> Squeeze:
    """Close the three-finger gripper on the object in MuJoCo and let it settle.

    MuJoCo is an engine independent of this library, so the squeeze checks a planned grasp
    from outside. The object (density 2700 kg/m³, no gravity) starts at ``rotation``
    (object → gripper), free to turn in every direction and to slide in the gripper plane;
    its translation along the fingers is held, since a frictionless vertical finger exerts no
    vertical force (the engine's contact normals on a mesh's facets tilt by up to a degree or
    so, which would otherwise push the object along the fingers). Three frictionless vertical
    cylinders of the gripper's finger radius, long enough to span the object, stand at
    ``center + open_delta · (cos(θ + a_i), sin(θ + a_i))`` with ``a = (π, π/3, -π/3)``
    (design note §2) and close together (their three slides are tied by equality
    constraints) with a constant total force of ``3 · force`` newtons; joint damping makes
    the motion quasi-static. Lengths are scaled so that the object's bounding radius is 20 mm
    inside the engine and scaled back in the result.

    Parameters
    ----------
    mesh : Mesh or mesh-like
        The object, in its own frame: a :class:`graspar_rs.Mesh` or anything with
        ``vertices`` and ``faces`` (see :func:`graspar_rs.as_mesh`).
    rotation : array_like, shape (3, 3)
        Its starting orientation, object → gripper.
    center : array_like, shape (2,)
        Grasp centre in the gripper plane, mesh units.
    theta : float
        Grasp orientation θ, radians.
    gripper : Gripper
        The gripper (its finger and closing radii are used), mesh units.
    open_delta : float
        The finger-axis radius the fingers start from (say 1.25 × the planned δ), mesh units;
        required.
    force : float, default 2.0
        Force on each finger, newtons.
    seconds : float, default 3.0
        Simulated time, seconds.
    timestep : float, default 2e-4
        The engine's time step, seconds.

    Returns
    -------
    Squeeze
        Whether the object is held, the resting δ (the fingers' axis radius at the end), how
        far it turned, its resting pose and the final speeds.

    Raises
    ------
    ImportError
        The ``mujoco`` package (the ``test`` extra) is not installed.
    InvalidInputError
        ``open_delta`` missing or not positive, or ``rotation`` not a rotation.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> from graspar_rs.simulation import START_CAMERAS, camera_start, paper_gripper, paper_mineral, squeeze
    >>> mesh, gripper = paper_mineral(48), paper_gripper()
    >>> rotation = camera_start(*START_CAMERAS[0])
    >>> grasp = gr.plan_2d(gr.silhouette(mesh, rotation).contour(), gripper).best
    >>> result = squeeze(mesh, rotation, grasp.center, grasp.theta, gripper, open_delta=1.25 * grasp.delta, seconds=1.0)
    >>> result.held, result.touching
    (True, 3)
    """
    mesh = as_mesh(mesh)
    try:
        import mujoco
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("squeeze needs MuJoCo: pip install mujoco (or graspar_rs[test])") from e
    r0 = check_rotation(rotation)
    c = np.asarray(center, dtype=float).reshape(2)
    if open_delta is None or not math.isfinite(open_delta) or open_delta <= 0:
        raise InvalidInputError(f"open_delta must be a positive number, got {open_delta!r}")
    verts = np.asarray(mesh.vertices, dtype=float) @ r0.T  # in the gripper frame
    reach = float(np.linalg.norm(verts, axis=1).max())
    s = 0.02 / reach  # engine metres per mesh unit
    v = verts * s
    faces = np.asarray(mesh.faces)
    rf = max(gripper.finger_radius * s, 2e-4)
    half = 1.6 * 0.02
    d0 = open_delta * s
    travel = max(d0 - max(gripper.closed_radius * s, rf), 1e-4)
    fingers = []
    angles = (math.pi, math.pi / 3, -math.pi / 3)
    for i, a in enumerate(angles):
        u = np.array([math.cos(theta + a), math.sin(theta + a)])
        p = c * s + d0 * u
        fingers.append(
            f'<body name="f{i}" pos="{p[0]:.9g} {p[1]:.9g} 0">'
            f'<joint name="j{i}" type="slide" axis="{-u[0]:.9g} {-u[1]:.9g} 0" range="0 {travel:.9g}" limited="true" damping="20"/>'
            f'<geom type="cylinder" size="{rf:.9g} {half:.9g}" mass="0.01" contype="2" conaffinity="1" condim="1" '
            f'solref="0.0008 1" solimp="0.99 0.999 0.0001"/></body>'
        )
    xml = f"""
<mujoco>
  <option timestep="{timestep}" gravity="0 0 0" integrator="implicitfast" cone="pyramidal"/>
  <asset><mesh name="obj" vertex="{' '.join(f'{x:.9g}' for x in v.reshape(-1))}" face="{' '.join(str(int(k)) for k in faces.reshape(-1))}"/></asset>
  <worldbody>
    <body name="obj">
      <joint name="x" type="slide" axis="1 0 0" damping="2"/><joint name="y" type="slide" axis="0 1 0" damping="2"/>
      <joint name="turn" type="ball" damping="0.002"/>
      <geom type="mesh" mesh="obj" density="2700" contype="1" conaffinity="2" condim="1" solref="0.0008 1" solimp="0.99 0.999 0.0001"/>
    </body>
    {''.join(fingers)}
  </worldbody>
  <equality>
    <joint joint1="j1" joint2="j0" polycoef="0 1 0 0 0" solref="0.0008 1"/>
    <joint joint1="j2" joint2="j0" polycoef="0 1 0 0 0" solref="0.0008 1"/>
  </equality>
</mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    jid = [model.joint(f"j{i}").id for i in range(3)]
    dof = [model.jnt_dofadr[j] for j in jid]
    qadr = [model.jnt_qposadr[j] for j in jid]
    n = int(round(seconds / timestep))
    obj = model.body("obj").id
    # a finger touches when it is in contact at any step of the last 10 ms: soft contacts
    # chatter, and at the last step a finger resting on the object can be a hair off it
    # (seen with MuJoCo 3.1: resting δ 0.06 % from the loop's, turned 0.3°, two contacts)
    tail = n - max(1, int(round(0.01 / timestep)))
    touching = set()
    for step in range(n):
        data.qfrc_applied[:] = 0.0
        for k in dof:
            data.qfrc_applied[k] = force
        mujoco.mj_step(model, data)
        if step >= tail:
            for k in range(data.ncon):
                con = data.contact[k]
                b1, b2 = model.geom_bodyid[con.geom1], model.geom_bodyid[con.geom2]
                if obj in (b1, b2) and con.dist < 1e-4:
                    touching.add(b2 if b1 == obj else b1)
    q = np.array([data.qpos[k] for k in qadr])
    delta = float(np.mean(d0 - q)) / s
    quat = np.array(data.qpos[2:6])
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, quat)
    turn = mat.reshape(3, 3)
    turned = math.degrees(2.0 * math.acos(min(1.0, abs(float(quat[0])) / float(np.linalg.norm(quat)))))
    spin = float(np.linalg.norm(data.qvel[2:5]))
    closing = float(np.max(np.abs([data.qvel[k] for k in dof]))) / s
    at_stop = bool(np.any(q >= travel - 1e-6))
    held = len(touching) == 3 and not at_stop
    return Squeeze(
        held=held,
        delta=delta,
        turned_deg=turned,
        rotation=turn @ r0,
        translation=np.r_[np.array(data.qpos[0:2]) / s, 0.0],
        spin=spin,
        closing_speed=closing,
        touching=len(touching),
        seconds=n * timestep,
    )
