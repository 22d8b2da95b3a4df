"""The package: every public name of the extension documented and declared in the type stub."""
import ast
import pathlib

import veer

STUB = pathlib.Path(__file__).resolve().parents[2] / "python" / "veer" / "__init__.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return names


def public_names():
    return {n for n in dir(veer) if not n.startswith("_") and n not in {"annotations"}
            and getattr(getattr(veer, n), "__module__", "veer").startswith("veer")}


def test_stub_declares_every_public_name():
    missing = public_names() - stub_names()
    assert not missing, f"not in {STUB.name}: {sorted(missing)}"


def test_every_public_name_is_documented():
    undocumented = [n for n in public_names() if callable(getattr(veer, n)) and not getattr(veer, n).__doc__]
    assert not undocumented


def test_the_module_is_the_one_built_here():
    assert veer.__version__.count(".") == 2
    assert pathlib.Path(veer._veer.__file__).parent == pathlib.Path(veer.__file__).parent
