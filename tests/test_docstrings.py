"""Docs that agree with the code: every public callable documents exactly its parameters.

Walks every public module of sdofkit and every name in its ``__all__``; parses the
numpydoc sections with numpydoc's own parser (not by hand) and compares the documented
parameter names with the signature. Public functions must also show an example.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest
from numpydoc.docscrape import ClassDoc, FunctionDoc

import sdofkit


def public_modules():
    yield sdofkit
    for info in pkgutil.walk_packages(sdofkit.__path__, prefix="sdofkit."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            yield importlib.import_module(info.name)


def public_objects():
    seen = set()
    for module in public_modules():
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.ismodule(obj) or not callable(obj) or id(obj) in seen:
                continue
            if not getattr(obj, "__module__", "").startswith("sdofkit"):
                continue
            seen.add(id(obj))
            yield f"{obj.__module__}.{obj.__qualname__}", obj


def signature_names(obj) -> list[str]:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):  # pragma: no cover - builtins
        return []
    names = []
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        prefix = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "")
        names.append(prefix + p.name)
    return names


def documented_names(doc) -> list[str]:
    names = []
    # A frozen dataclass may document its fields as Attributes rather than Parameters.
    for param in doc["Parameters"] or doc["Attributes"]:
        # numpydoc allows "x, y : float" for two parameters of the same type.
        names += [n.strip() for n in param.name.split(",")]
    return names


OBJECTS = sorted(public_objects(), key=lambda item: item[0])


def test_the_walk_finds_the_api():
    names = {name for name, _ in OBJECTS}
    assert "sdofkit.free.free_response" in names
    assert "sdofkit.system.SDOF" in names


@pytest.mark.parametrize(("name", "obj"), OBJECTS, ids=[n for n, _ in OBJECTS])
def test_parameters_documented(name, obj):
    assert inspect.getdoc(obj), f"{name} has no docstring"
    if inspect.isclass(obj):
        doc = ClassDoc(obj, config={"show_class_members": False})
        init = obj.__init__ if "__init__" in vars(obj) else obj
        expected = signature_names(init)
    else:
        doc = FunctionDoc(obj)
        expected = signature_names(obj)
    documented = documented_names(doc)
    assert documented == expected, (
        f"{name}: docstring documents {documented}, signature has {expected}"
    )


FUNCTIONS = [(n, o) for n, o in OBJECTS if not inspect.isclass(o)]


@pytest.mark.parametrize(("name", "obj"), FUNCTIONS, ids=[n for n, _ in FUNCTIONS])
def test_functions_have_summary_returns_and_examples(name, obj):
    doc = FunctionDoc(obj)
    assert doc["Summary"], f"{name} has no one-line summary"
    if inspect.signature(obj).return_annotation not in (None, "None"):
        assert doc["Returns"], f"{name} documents no Returns section"
    # Explorers build widgets; everything else shows a doctest example.
    if not name.startswith("sdofkit.widgets.") or not name.endswith("_explorer"):
        assert doc["Examples"], f"{name} has no Examples section"
