"""Planning a whole frame in one call."""

from __future__ import annotations

from typing import Any

from ._core import DEFAULT_MIN_DEPTH, FramePlan, Gripper, objects_from_image


def plan_frame(image: Any, gripper: Gripper, *, min_depth: float = DEFAULT_MIN_DEPTH, **options: Any) -> FramePlan:
    """Every object of a grey, colour or bool image, each planned for ``gripper``.

    One bad object never stops the others: it carries the error of its fit or its plan.

    Parameters
    ----------
    image : array_like
        Grey (H, W), colour (H, W, 3) or (H, W, 4), or a bool mask.
    gripper : Gripper
        The gripper.
    min_depth : float, default 1e-6
        Passed to :func:`plan_2d`.
    **options
        Those of :func:`objects_from_image` (``threshold``, ``bright_object``,
        ``adaptive_window``, ``pixel_size``, ``split_touching``, ...).

    Returns
    -------
    FramePlan
        Every object with its plan or error, and every rejected region with its reason.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> image = np.full((60, 90), 30, np.uint8)
    >>> image[15:45, 10:40] = 200
    >>> image[20:40, 55:80] = 200
    >>> result = gr.plan_frame(image, gr.Gripper(40.0, 2.0, 1.0))
    >>> len(result), result.errors
    (2, [None, None])
    """
    return objects_from_image(image, **options).plan(gripper, min_depth=min_depth)
