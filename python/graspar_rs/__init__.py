"""graspar_rs: stable grasps of unknown objects for a three-finger parallel gripper.

The 2D planner finds every bowl of the opening radius delta over the orientation theta of
equilateral triangles inscribed in an object's contour (attractive regions); the bottoms of
bowls without translational escape are stable grasps.

>>> import numpy as np, graspar_rs as gr
>>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
>>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
>>> plan = gr.plan_2d(contour, gr.Gripper(open_radius=3.0, closed_radius=0.5))
>>> plan.best.kind
'feasible'
"""

import logging as _logging

from ._core import (
    __version__,
    CameraModel,
    ComputationError,
    ContactError,
    Contacts3D,
    Contour,
    ContourError,
    FileReadError,
    Frame,
    FramePlan,
    GraspError,
    Grasp2D,
    Gripper,
    ImageError,
    ImageObject,
    InvalidInputError,
    MeshError,
    Plan2D,
    Rejected,
    algorithm1,
    grey_levels,
    min_triangle_on_lines,
    objects_from_image,
    objects_from_labels,
    objects_from_mask,
    plan_2d,
    plan_2d_batch,
    plan_image,
    plan_image_batch,
    render_rgbd,
    translational_escape,
)
from ._core import (
    RotationSettings,
    RotationStep,
    contact_matrix,
    contact_rows,
    delta_gradient,
    direction_rows,
    equality_rows,
    grasp_matrix,
    normal_matrix,
    rotation_step,
)
from ._core import Mesh, Silhouette, check_rotation, contacts_3d, contacts_at_depths, silhouette
from . import shapes
from ._frame import plan_frame
from .meshes import as_mesh
from .viewpoint import (
    CallbackViewSource,
    LoopResult,
    MeshViewSource,
    RgbdViewSource,
    ViewpointLoop,
    attractive_region_map,
)

__all__ = [
    "as_mesh",
    "__version__",
    "CameraModel",
    "ComputationError",
    "ContactError",
    "Contacts3D",
    "Contour",
    "ContourError",
    "FileReadError",
    "GraspError",
    "Grasp2D",
    "Gripper",
    "Frame",
    "FramePlan",
    "ImageError",
    "ImageObject",
    "InvalidInputError",
    "MeshError",
    "Plan2D",
    "Rejected",
    "algorithm1",
    "grey_levels",
    "min_triangle_on_lines",
    "objects_from_image",
    "objects_from_labels",
    "objects_from_mask",
    "plan_2d",
    "plan_frame",
    "plan_2d_batch",
    "plan_image",
    "plan_image_batch",
    "render_rgbd",
    "translational_escape",
    "RotationSettings",
    "RotationStep",
    "contact_matrix",
    "contact_rows",
    "delta_gradient",
    "direction_rows",
    "equality_rows",
    "grasp_matrix",
    "normal_matrix",
    "rotation_step",
    "Mesh",
    "Silhouette",
    "check_rotation",
    "contacts_3d",
    "contacts_at_depths",
    "shapes",
    "silhouette",
    "CallbackViewSource",
    "LoopResult",
    "MeshViewSource",
    "RgbdViewSource",
    "ViewpointLoop",
    "attractive_region_map",
]

# a library's logger: silent unless the application configures logging
_logging.getLogger("graspar_rs").addHandler(_logging.NullHandler())
