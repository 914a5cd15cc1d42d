"""The type stubs (`tyre/_tyre.pyi`) name every public function, class and method of the
extension module, so that they cannot fall behind the bindings."""

import ast
from pathlib import Path

import tyre
from tyre import _tyre

STUB = Path(tyre.__file__).with_name("_tyre.pyi")


def stub_names():
    tree = ast.parse(STUB.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            names[node.name] = None
        elif isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
            names[node.name] = members
    return names


def test_stubs_cover_the_extension():
    stubs = stub_names()
    for name in dir(_tyre):
        if name.startswith("_"):
            continue
        obj = getattr(_tyre, name)
        if callable(obj):
            assert name in stubs, f"{name} missing from {STUB.name}"
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            public = {m for m in vars(obj) if not m.startswith("_")}
            missing = public - stubs[name]
            assert not missing, f"{name}: {sorted(missing)} missing from {STUB.name}"
