# The package as installed: its stubs match the extension's signatures, its typing files ship
# beside it, each function has one return type, and (MSSEG_EXPECT_INSTALLED set, as .ci/run
# does) the tests run against an installed copy, not the source tree or build/.
import ast
import os
import pathlib

import numpy as np
import pytest

import msseg
from conftest import cube

PACKAGE = pathlib.Path(msseg.__file__).parent
FUNCTIONS = [name for name in msseg.__all__ if callable(getattr(msseg, name))]


def split_top_level(text):
    """the comma-separated items of `text`, commas inside brackets left alone."""
    items, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        if c == "," and depth == 0:
            items.append(text[start:i].strip())
            start = i + 1
    return items + [text[start:].strip()] if text.strip() else items


def module_parameters(function):
    """[(name, default or None, keyword-only)] from pybind11's signature line in __doc__."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    result, keyword_only = [], False
    for item in split_top_level(inside):
        if item == "*":
            keyword_only = True
            continue
        name = item.split(":")[0].strip()
        default = ast.literal_eval(item.split(" = ")[1]) if " = " in item else None
        result.append((name, default, keyword_only))
    return result


def stub_parameters():
    tree = ast.parse((PACKAGE / "__init__.pyi").read_text())
    stubs = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            a = node.args
            positional = [(p.arg, None, False) for p in a.args]
            for k, d in enumerate(a.defaults):
                i = len(positional) - len(a.defaults) + k
                positional[i] = (positional[i][0], ast.literal_eval(d), False)
            keyword = [(p.arg, None if d is None else ast.literal_eval(d), True)
                       for p, d in zip(a.kwonlyargs, a.kw_defaults)]
            stubs[node.name] = positional + keyword
    return stubs


def test_the_stubs_give_every_function_its_parameters_and_defaults():
    stubs = stub_parameters()
    assert sorted(stubs) == sorted(FUNCTIONS)
    for name in FUNCTIONS:
        assert stubs[name] == module_parameters(getattr(msseg, name)), name


def test_the_typing_files_ship_beside_the_module():
    assert (PACKAGE / "py.typed").is_file() and (PACKAGE / "__init__.pyi").is_file()
    assert msseg.__version__.count(".") == 2


def test_one_return_type_whatever_the_statistics():
    V, F = cube()
    stats = {}
    plain = msseg.segment_mesh(V, F, 6)
    with_stats = msseg.segment_mesh(V, F, 6, statistics=stats)
    assert isinstance(plain, np.ndarray) and isinstance(with_stats, np.ndarray)
    np.testing.assert_array_equal(plain, with_stats)
    assert stats["charts"] == 6 and stats["faces"] == 12
    normals = msseg.mean_shift_face_normals(V, F, statistics=stats)
    assert len(normals) == 2 and "charts" not in stats and stats["modes"] >= 1
    assert msseg.smooth_mesh(V, F, statistics=stats).shape == V.shape
    with pytest.raises(TypeError):
        msseg.segment_mesh(V, F, 6, statistics=[])
    with pytest.raises(TypeError):  # the keyword of the earlier, two-typed return
        msseg.segment_mesh(V, F, 6, return_stats=True)


@pytest.mark.skipif(not os.environ.get("MSSEG_EXPECT_INSTALLED"),
                    reason="MSSEG_EXPECT_INSTALLED is not set (the installed-package run sets it)")
def test_the_package_is_the_installed_one():
    # not python/msseg (no extension there) nor build/python/msseg
    assert PACKAGE.parent.name in ("site-packages", "dist-packages"), PACKAGE
