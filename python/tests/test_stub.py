"""slender.pyi names every class and function of the module, and each class's public members."""
import ast
import pathlib

import slender

STUB = pathlib.Path(__file__).resolve().parent.parent / "slender.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef):
            names = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    names.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    names.add(item.target.id)
            members[node.name] = names
    return top, members


def test_stub_names_every_binding():
    top, members = stub_names()
    public = {n for n in dir(slender) if not n.startswith("_")}
    assert public == top, f"in the module only: {public - top}; in the stub only: {top - public}"
    for name, names in members.items():
        cls = getattr(slender, name)
        if issubclass(cls, Exception):
            continue
        bound = {n for n in dir(cls) if not n.startswith("_")}
        stub = {n for n in names if not n.startswith("_")}
        assert bound == stub, f"{name}: bound only {bound - stub}; stub only {stub - bound}"
