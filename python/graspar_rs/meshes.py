"""Meshes from other libraries: anything with vertex and face arrays becomes a
:class:`graspar_rs.Mesh` (:func:`as_mesh`, the reading every function that takes a mesh
makes).

Examples
--------
>>> import numpy as np, graspar_rs as gr
>>> class Tetra:  # any object with vertices and faces, e.g. a trimesh.Trimesh
...     vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
...     faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
>>> gr.meshes.as_mesh(Tetra()).is_closed
True
"""

from __future__ import annotations

from ._core import as_mesh

__all__ = ["as_mesh"]
