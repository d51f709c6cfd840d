"""The type stubs (rotviz/__init__.pyi, rotviz/notebook.pyi) and the docstrings agree with the
module (issue 26): every public name has a stub and a docstring; every function's and method's
parameters have the names, kinds and defaults the module gives them (inspect.signature for the
Python parts, pybind11's signature line for the compiled ones)."""
import ast
import inspect
import os

import pytest

import rotviz
import rotviz.notebook

PACKAGE = os.path.dirname(rotviz.__file__)


def stub(module_name):
    with open(os.path.join(PACKAGE, module_name + ".pyi")) as f:
        return ast.parse(f.read())


def stub_definitions(tree):
    """{name: FunctionDef or ClassDef} at the top level, and {class: {name: FunctionDef}}."""
    top, members = {}, {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top[node.name] = node
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
    return top, members


def stub_parameters(fn):
    """[(name, kind, default)] of a stub function; the default as written (source text)."""
    a = fn.args
    out = []
    positional = a.posonlyargs + a.args
    defaults = [None] * (len(positional) - len(a.defaults)) + list(a.defaults)
    for arg, d in zip(positional, defaults):
        out.append((arg.arg, "positional", None if d is None else ast.unparse(d)))
    if a.vararg:
        out.append((a.vararg.arg, "*", None))
    for arg, d in zip(a.kwonlyargs, a.kw_defaults):
        out.append((arg.arg, "keyword", None if d is None else ast.unparse(d)))
    if a.kwarg:
        out.append((a.kwarg.arg, "**", None))
    return out


KINDS = {inspect.Parameter.POSITIONAL_ONLY: "positional",
         inspect.Parameter.POSITIONAL_OR_KEYWORD: "positional",
         inspect.Parameter.VAR_POSITIONAL: "*", inspect.Parameter.KEYWORD_ONLY: "keyword",
         inspect.Parameter.VAR_KEYWORD: "**"}


def runtime_parameters(obj):
    """[(name, kind, default)] of a Python function, or of a compiled one from pybind11's
    signature line "name(a: T, b: U = 3) -> R"."""
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        line = obj.__doc__.splitlines()[0]
        sig = inspect.signature(eval("lambda " + compiled_arguments(line) + ": 0"))
    out = []
    for p in sig.parameters.values():
        default = None if p.default is inspect.Parameter.empty else repr(p.default)
        out.append((p.name, KINDS[p.kind], default))
    return out


def compiled_arguments(line):
    """'a, b=3' from 'f(a: numpy.ndarray[numpy.float64[3, 1]], b: int = 3) -> R'."""
    inner = line[line.index("(") + 1:line.rindex(") ->")]
    parts, depth, current = [], 0, ""
    for c in inner:
        depth += c in "[("
        depth -= c in "])"
        if c == "," and depth == 0:
            parts.append(current)
            current = ""
        else:
            current += c
    if current.strip():
        parts.append(current)
    names = []
    for p in parts:
        name, _, rest = p.partition(":")
        default = rest.partition("=")[2].strip()
        names.append(name.strip() + ("=" + default if default else ""))
    return ", ".join(names)


def same_defaults(stub_default, runtime_default):
    if stub_default in (None, "..."):
        return stub_default is None or runtime_default is not None
    return runtime_default is not None and ast.literal_eval(stub_default) == ast.literal_eval(
        runtime_default)


def check_function(name, stub_fn, runtime):
    got, want = stub_parameters(stub_fn), runtime_parameters(runtime)
    assert [(n, k) for n, k, _ in got] == [(n, k) for n, k, _ in want], name
    for (n, _, sd), (_, _, rd) in zip(got, want):
        assert (sd is None) == (rd is None) or sd == "...", f"{name}({n}): default"
        if sd is not None and sd != "..." and rd is not None:
            assert same_defaults(sd, rd), f"{name}({n}): stub {sd}, module {rd}"


@pytest.mark.parametrize("module, tree", [(rotviz, "__init__"), (rotviz.notebook, "notebook")])
def test_every_function_and_method_matches_its_stub(module, tree):
    top, members = stub_definitions(stub(tree))
    names = rotviz.__all__ if module is rotviz else [n for n in top if not n.startswith("_")]
    for name in names:
        assert name in top, f"{name} has no stub"
        obj = getattr(module, name)
        if isinstance(top[name], ast.FunctionDef):
            check_function(name, top[name], obj)
            continue
        for member, fn in members[name].items():
            runtime = getattr(obj, member)
            if isinstance(runtime, property) or fn.decorator_list:
                assert isinstance(inspect.getattr_static(obj, member), property), member
                continue
            if member == "__init__" and obj.__init__ is object.__init__:
                continue
            if member.startswith("__") and member != "__init__":
                continue
            got = stub_parameters(fn)[1:]  # without self
            want = runtime_parameters(runtime)
            if want and want[0][0] == "self":
                want = want[1:]
            assert [(n, k) for n, k, _ in got] == [(n, k) for n, k, _ in want], f"{name}.{member}"


def test_every_public_name_has_a_docstring():
    for name in rotviz.__all__:
        obj = getattr(rotviz, name)
        assert (obj.__doc__ or "").strip(), f"rotviz.{name} has no docstring"
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            for member, value in vars(obj).items():
                if member.startswith("_"):  # the class's docstring covers its constructor
                    continue
                doc = (value.fget if isinstance(value, property) else value).__doc__
                assert (doc or "").strip(), f"rotviz.{name}.{member} has no docstring"


def test_a_wrong_stub_is_caught():
    tree = ast.parse("def track(times, rotations, kind=None, *, scalar_first=False, strict=False,"
                     " name='track'): ...")
    with pytest.raises(AssertionError, match="scalar_first"):
        check_function("track", tree.body[0], rotviz.track)
    tree = ast.parse("def diff(actual, expected, max_channel=4, max_fraction=0.0001): ...")
    with pytest.raises(AssertionError, match="max_channel"):
        check_function("diff", tree.body[0], rotviz.diff)


def test_the_reference_names_every_public_name():
    with open(os.path.join(os.environ["ROTVIZ_SOURCE"], "docs", "python.md")) as f:
        page = f.read()
    reference = page[page.index("## Reference"):]
    reference = reference[:reference.index("\n## ", 1)]
    for name in rotviz.__all__:
        assert f"`rotviz.{name}" in reference or f"`rotviz.{name}(" in reference, name
