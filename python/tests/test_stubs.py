"""The type stubs agree with the package: the same public names, the same parameters, and
every field path (LINESAIL_UPDATE_STUBS=1 rewrites the paths)."""

from __future__ import annotations

import ast
import inspect
import os
import re
from pathlib import Path

import linesail

STUB = Path(__file__).resolve().parents[1] / "linesail" / "__init__.pyi"
BEGIN, END = "# field paths: begin\n", "# field paths: end\n"


def _block(paths):
    return BEGIN + "FieldPath = Literal[\n" + "".join(f'    "{p}",\n' for p in paths) + "]\n" + END


def test_the_stub_lists_every_field_path():
    text = STUB.read_text()
    start, stop = text.index(BEGIN), text.index(END) + len(END)
    want = _block(linesail.field_paths())
    if os.environ.get("LINESAIL_UPDATE_STUBS"):
        STUB.write_text(text[:start] + want + text[stop:])
        text = STUB.read_text()
    listed = re.findall(r'"([^"]+)",', text[start : text.index(END)])
    assert listed == linesail.field_paths(), "re-record with LINESAIL_UPDATE_STUBS=1"


def _stub_defs():
    tree = ast.parse(STUB.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            out[node.name] = node
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for t in targets:
                if isinstance(t, ast.Name):
                    out[t.id] = node
    return out


def _params(fn: ast.FunctionDef):
    a = fn.args
    return [p.arg for p in a.posonlyargs + a.args + a.kwonlyargs] + (
        [a.kwarg.arg] if a.kwarg else []
    )


def test_the_stub_has_every_public_name_with_its_parameters():
    defs = _stub_defs()
    for name in linesail.__all__ + ["__version__", "DEFAULT_METRIC"]:
        assert name in defs, name
    for name in linesail.__all__:
        obj = getattr(linesail, name)
        node = defs[name]
        if inspect.isfunction(obj):
            assert isinstance(node, ast.FunctionDef), name
            assert _params(node) == list(inspect.signature(obj).parameters), name
        elif inspect.isclass(obj) and not issubclass(obj, BaseException):
            assert isinstance(node, ast.ClassDef), name
            methods = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
            for m, member in vars(obj).items():
                if m.startswith("_") and m not in ("_repr_png_",):
                    continue
                if callable(member) and not isinstance(member, property):
                    assert m in methods, f"{name}.{m}"
                    assert _params(methods[m]) == list(inspect.signature(member).parameters), f"{name}.{m}"
                elif isinstance(member, property):
                    assert m in methods, f"{name}.{m}"
