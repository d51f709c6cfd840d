#!/usr/bin/python3
"""The layering test can fail: includes planted in a copy of src/ are each caught.

Usage: include_layers_selftest.py SOURCE_DIR

Copies SOURCE_DIR/src into a temporary tree, checks that the copy passes as the tree does, then
plants one include at a time (each in a fresh copy) and checks that include_layers_test.py's
check_tree reports it, naming the file and, for a GL header reached through other headers, the
whole chain. The plants: a GL header included directly outside src/render/; a render header
that reaches GL through two more (render/text_overlay.hpp -> render/imgui_draw.hpp ->
render/gl_object.hpp -> render/gl.hpp), included from src/vector/; the same reached from a
header of src/output/ that includes render/shader.hpp, through another header of src/output/,
from a file of src/app/ (all three report it); OSMesa's header in a second file of render/; a path relative to the including file ("../render/gl_object.hpp"); a third-party
header that includes GL (<SDL2/SDL_opengl.h>); and an include upwards.
"""
import importlib.util
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("include_layers_test",
                                              os.path.join(HERE, "include_layers_test.py"))
layers = importlib.util.module_from_spec(spec)
spec.loader.exec_module(layers)


def plant(src, rel, line):
    """Inserts `line` as the first include of src/rel (after #pragma once when there is one),
    creating the file when it does not exist."""
    path = os.path.join(src, rel)
    if os.path.exists(path):
        text = open(path, encoding="utf-8").read()
    else:
        text = "#pragma once\n" if rel.endswith(".hpp") else ""
    lines = text.splitlines(keepends=True)
    at = 1 if lines and lines[0].startswith("#pragma once") else 0
    lines.insert(at, line + "\n")
    with open(path, "w", encoding="utf-8") as f:
        f.writelines(lines)


# (what is planted: [(file, include line)], the strings the report must contain)
CASES = [
    ("a GL header included directly",
     [("output/png.hpp", "#include <GL/glcorearb.h>")],
     ["src/output/png.hpp: reaches a GL header", 'src/output/png.hpp:2: <GL/glcorearb.h>']),
    ("a render header that reaches GL through two more",
     [("vector/display_list.hpp", '#include "render/text_overlay.hpp"')],
     ["src/vector/display_list.hpp: reaches a GL header",
      '"render/text_overlay.hpp" -> src/render/text_overlay.hpp:',
      '"render/gl_object.hpp" -> src/render/gl_object.hpp:4: "render/gl.hpp"']),
    ("GL reached through a GL-free header of another layer",
     [("output/planted_a.hpp", '#include "render/shader.hpp"'),
      ("output/planted_b.hpp", '#include "output/planted_a.hpp"'),
      ("app/planted_c.cpp", '#include "output/planted_b.hpp"')],
     ["src/output/planted_a.hpp: reaches a GL header",
      "src/output/planted_b.hpp: reaches a GL header",
      'src/app/planted_c.cpp: reaches a GL header outside src/render/: '
      'src/app/planted_c.cpp:1: "output/planted_b.hpp" -> '
      'src/output/planted_b.hpp:2: "output/planted_a.hpp" -> '
      'src/output/planted_a.hpp:2: "render/shader.hpp" -> src/render/shader.hpp:']),
    ("a path relative to the including file",
     [("output/image_diff.hpp", '#include "../render/gl_object.hpp"')],
     ['src/output/image_diff.hpp: reaches a GL header',
      '"../render/gl_object.hpp" -> src/render/gl_object.hpp:4: "render/gl.hpp"']),
    ("a third-party header that includes GL",
     [("app/planted_window.cpp", "#include <SDL2/SDL_opengl.h>")],
     ["src/app/planted_window.cpp: reaches a GL header",
      "src/app/planted_window.cpp:1: <SDL2/SDL_opengl.h>"]),
    ("OSMesa's header outside render/context.cpp",
     [("render/renderer.cpp", "#include <GL/osmesa.h>")],
     ["src/render/renderer.cpp:1: #include <GL/osmesa.h>: only src/render/context.cpp includes"]),
    ("an include upwards",
     [("scene/camera.hpp", '#include "render/renderer.hpp"')],
     ["src/scene/camera.hpp:2: #include \"render/renderer.hpp\": layer 'scene' includes higher "
      "layer 'render'"]),
]


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    real = os.path.join(argv[1], "src")
    failures = 0
    with tempfile.TemporaryDirectory(prefix="rotviz-layering-") as tmp:
        def fresh():
            copy = os.path.join(tmp, "src")
            shutil.rmtree(copy, ignore_errors=True)
            shutil.copytree(real, copy)
            return copy

        before, _ = layers.check_tree(real)
        copied, _ = layers.check_tree(fresh())
        if copied != before:
            print("the copy is not checked as the tree is:", copied, before, file=sys.stderr)
            failures += 1
        for name, plants, expected in CASES:
            src = fresh()
            for rel, line in plants:
                plant(src, rel, line)
            problems, _ = layers.check_tree(src)
            new = [p for p in problems if p not in before]
            report = "\n".join(new)
            missing = [e for e in expected if e not in report]
            if missing:
                failures += 1
                print(f"NOT CAUGHT: {name}: expected {missing} in:\n{report or '(no report)'}",
                      file=sys.stderr)
            else:
                print(f"caught: {name} ({len(new)} reports)")
    print(f"{len(CASES)} plants, {failures} not caught")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
