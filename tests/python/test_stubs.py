"""The type stubs (deltaseek/__init__.pyi) match the module: every public name of the
module is in the stubs and every name in the stubs is in the module, for the module
and for each class."""

import ast
import inspect
import pathlib

import deltaseek

STUBS = pathlib.Path(deltaseek.__file__).with_name("__init__.pyi")


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_tree():
    return ast.parse(STUBS.read_text())


def names_in(body):
    names = set()
    for node in body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
    return names


def test_stubs_are_next_to_the_module():
    assert STUBS.is_file()
    assert STUBS.with_name("py.typed").is_file()


def test_module_names_match():
    tree = stub_tree()
    stubbed = public(names_in(tree.body))
    module = public(n for n in dir(deltaseek) if not inspect.ismodule(getattr(deltaseek, n)))
    assert module - stubbed == set(), "in the module, not in the stubs"
    assert stubbed - module == set(), "in the stubs, not in the module"


def test_class_members_match():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(deltaseek, node.name)
        stubbed = public(names_in(node.body))
        if issubclass(cls, BaseException):
            # Instance attributes (argument, index, ...) are set on each error.
            error = cls("x")
            assert stubbed - public(dir(error)) - {"argument", "index", "file", "line",
                                                   "message"} == set()
            continue
        own = public(vars(cls))
        assert own - stubbed == set(), f"{node.name}: in the module, not in the stubs"
        assert stubbed - public(dir(cls)) == set(), f"{node.name}: in the stubs only"


def described(doc):
    """A docstring that says more than pybind11's signature line."""
    lines = [line for line in (doc or "").strip().splitlines() if line.strip()]
    return len(lines) > 1 or (len(lines) == 1 and "(" not in lines[0])


def test_every_class_and_method_has_a_docstring():
    for name in public(dir(deltaseek)):
        item = getattr(deltaseek, name)
        if inspect.isclass(item):
            assert item.__doc__, name
            if issubclass(item, BaseException):
                continue
            for member, value in vars(item).items():
                # pybind11 enums' own `value` property is not ours to describe.
                if member.startswith("_") or member == "value" and hasattr(item, "__members__"):
                    continue
                if isinstance(value, property):
                    assert value.__doc__, f"{name}.{member}"
                elif callable(value):
                    assert described(value.__doc__), f"{name}.{member}"
        elif callable(item):
            assert described(item.__doc__), name
