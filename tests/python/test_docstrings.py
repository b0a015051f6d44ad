"""Every public object of the package has a numpydoc docstring, and the stubs' docstrings
(python/graspar_rs/_core.pyi, what editors show) are the compiled module's (what help() and
the API reference show), so the two cannot drift.

tools/sync_docstrings.py writes the stub's text into the bindings' doc comments.
"""

import dataclasses
import importlib
import inspect
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import sync_docstrings  # noqa: E402

from graspar_rs import _core  # noqa: E402

STUB = sync_docstrings.stub_docstrings(ROOT / "python" / "graspar_rs" / "_core.pyi")
MODULES = [
    "graspar_rs",
    "graspar_rs.shapes",
    "graspar_rs.examples",
    "graspar_rs.meshes",
    "graspar_rs.plot",
    "graspar_rs.simulation",
    "graspar_rs.viewpoint",
    "graspar_rs.viewpoint.model",
    "graspar_rs.viewpoint.search",
    "graspar_rs.viewpoint.session",
    "graspar_rs.viewpoint.strategy",
    "graspar_rs.viewpoint.tracking",
]


def sections(doc):
    """The numpydoc section titles of a docstring."""
    lines = doc.splitlines()
    return {a.strip() for a, b in zip(lines, lines[1:]) if b.strip() and set(b.strip()) == {"-"} and len(b.strip()) == len(a.strip())}


# -- the stub and the compiled module ------------------------------------------------------


def runtime_object(qualname):
    obj = _core
    for part in qualname.split("."):
        obj = getattr(obj, part)
    return obj


@pytest.mark.parametrize("qualname", sorted(STUB.objects))
def test_stub_docstring_is_the_runtime_docstring(qualname):
    want = STUB.objects[qualname].doc
    got = inspect.cleandoc(runtime_object(qualname).__doc__ or "")
    assert got == want, f"{qualname}: the runtime docstring differs from the stub's; run python tools/sync_docstrings.py"


def test_bindings_doc_comments_are_the_stub():
    # without a build: the `///` comments in src/python/ hold the stub's text
    assert sync_docstrings.sync(check=True) == 0, "run python tools/sync_docstrings.py"


def test_stub_lists_every_runtime_object():
    for name in _core.__all__:
        if name == "__version__" or isinstance(getattr(_core, name), float):
            continue  # plain values (the planner's defaults) carry no docstring
        assert name in STUB.objects, f"_core.{name} has no docstring in the stub"
        obj = getattr(_core, name)
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            for attr, value in vars(obj).items():
                if attr.startswith("_"):
                    continue
                assert f"{name}.{attr}" in STUB.objects, f"_core.{name}.{attr} has no docstring in the stub"


@pytest.mark.parametrize("qualname", sorted(q for q, o in STUB.objects.items() if o.kind != "property"))
def test_stub_docstring_has_the_numpydoc_sections(qualname):
    o = STUB.objects[qualname]
    have = sections(o.doc)
    if o.kind == "exception":
        return
    assert "Examples" in have, f"{qualname}: no Examples"
    if o.params:
        assert "Parameters" in have, f"{qualname}: no Parameters"
        documented = set(re.findall(r"^(\w+)(?:, \w+)* :", o.doc, re.M)) | {
            n for line in re.findall(r"^(\w+(?:, \w+)+) :", o.doc, re.M) for n in line.split(", ")
        }
        missing = [p for p in o.params if p not in documented]
        assert not missing, f"{qualname}: parameters {missing} not documented"
    if o.returns:
        assert "Returns" in have, f"{qualname}: no Returns"


# -- the Python modules ----------------------------------------------------------------------


def public_objects():
    seen = set()
    for modname in MODULES:
        module = importlib.import_module(modname)
        for name in module.__all__:
            obj = getattr(module, name)
            if not (inspect.isclass(obj) or inspect.isfunction(obj)) or id(obj) in seen:
                continue
            if not inspect.isfunction(obj) and obj.__module__ == "graspar_rs":
                continue  # compiled: checked through the stub above
            seen.add(id(obj))
            yield f"{obj.__module__}.{obj.__qualname__}", obj
            if inspect.isclass(obj):
                for attr, value in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(value, (staticmethod, classmethod)):
                        value = value.__func__
                    if inspect.isfunction(value) or isinstance(value, property):
                        yield f"{obj.__module__}.{obj.__qualname__}.{attr}", value


PUBLIC = dict(public_objects())


def is_protocol(cls):
    return getattr(cls, "_is_protocol", False)


@pytest.mark.parametrize("qualname", sorted(PUBLIC))
def test_python_docstring_has_the_numpydoc_sections(qualname):
    obj = PUBLIC[qualname]
    if isinstance(obj, property):
        assert obj.fget.__doc__, f"{qualname}: property without a docstring"
        return
    doc = inspect.getdoc(obj) or ""
    assert doc, f"{qualname}: no docstring"
    have = sections(doc)
    owner = PUBLIC.get(qualname.rsplit(".", 1)[0])
    if inspect.isclass(owner) and is_protocol(owner):
        return  # a protocol's members state the contract; the class has the example
    assert "Examples" in have, f"{qualname}: no Examples"
    if inspect.isclass(obj):
        init = obj.__dict__.get("__init__")
        if init is not None and not dataclasses.is_dataclass(obj) and not is_protocol(obj):
            params = [p for p in inspect.signature(init).parameters if p != "self"]
            if params:
                assert "Parameters" in have, f"{qualname}: no Parameters"
        return
    sig = inspect.signature(obj)
    params = [p.name for p in sig.parameters.values() if p.name not in ("self", "cls") and p.kind is not p.VAR_KEYWORD]
    if params:
        assert "Parameters" in have, f"{qualname}: no Parameters"
        missing = [p for p in params if not re.search(rf"^(\w+, )*{p}(, \w+)* :", doc, re.M)]
        assert not missing, f"{qualname}: parameters {missing} not documented"
    if sig.return_annotation not in ("None", None, inspect.Signature.empty):
        assert "Returns" in have, f"{qualname}: no Returns"
    source = inspect.getsource(obj)
    if re.search(r"^\s+raise [A-Z]\w*\(", source, re.M):
        assert "Raises" in have, f"{qualname}: raises, but has no Raises section"


def test_every_min_depth_and_flat_tolerance_default_is_the_planners():
    # the compiled signatures spell the defaults out; the Python ones take the constants
    import graspar_rs as gr
    from graspar_rs.viewpoint import ViewpointLoop, attractive_region_map

    seen = 0
    for fn in (gr.plan_2d, gr.plan_2d_batch, gr.plan_image, gr.plan_image_batch, gr.Frame.plan, gr.plan_frame,
               ViewpointLoop.__init__, attractive_region_map):
        params = inspect.signature(fn).parameters
        for name, want in (("min_depth", _core.DEFAULT_MIN_DEPTH), ("flat_tolerance", _core.DEFAULT_FLAT_TOLERANCE)):
            if name in params:
                assert params[name].default == want, f"{fn.__qualname__}({name}=...)"
                seen += 1
    assert seen >= 10
    assert (_core.DEFAULT_MIN_DEPTH, _core.DEFAULT_FLAT_TOLERANCE) == (1e-6, 1e-5)
