"""The examples in the Python package's docstrings run and print what they say; so do those
of the compiled module, whose docstrings are the stub's (tests/python/test_docstrings.py)."""

import doctest
import importlib

import pytest

from graspar_rs import _core

MODULES = [
    "graspar_rs",
    "graspar_rs.examples",
    "graspar_rs.meshes",
    "graspar_rs.plot",
    "graspar_rs.shapes",
    "graspar_rs.simulation",
    "graspar_rs.viewpoint",
    "graspar_rs.viewpoint.adaptive",
    "graspar_rs.viewpoint.fixed",
    "graspar_rs.viewpoint.loop",
    "graspar_rs.viewpoint.model",
    "graspar_rs.viewpoint.records",
    "graspar_rs.viewpoint.region_map",
    "graspar_rs.viewpoint.rotations",
    "graspar_rs.viewpoint.search",
    "graspar_rs.viewpoint.session",
    "graspar_rs.viewpoint.sources",
    "graspar_rs.viewpoint.strategy",
    "graspar_rs.viewpoint.tracking",
]
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    failed, attempted = doctest.testmod(module, optionflags=FLAGS)
    assert attempted > 0, f"{name} has no examples"
    assert failed == 0


@pytest.mark.parametrize("name", sorted(n for n in _core.__all__ if n != "__version__" and not isinstance(getattr(_core, n), float)))
def test_compiled_docstring_examples(name):
    # the compiled objects' __module__ is not _core, so doctest.testmod(_core) would skip
    # them: run each object's examples (and its methods') directly
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    obj = getattr(_core, name)
    if isinstance(obj, type) and issubclass(obj, BaseException):
        return  # the exceptions' docstrings are one line
    # properties (getset descriptors) are not searched; they have no examples
    tests = [t for t in finder.find(obj, f"graspar_rs.{name}", module=False, globs={}) if t.examples]
    assert tests, f"{name} has no examples"
    for t in tests:
        runner.run(t)
    assert runner.failures == 0
