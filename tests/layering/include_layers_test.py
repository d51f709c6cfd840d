#!/usr/bin/python3
"""The source tree's layering, read from its #include lines (issue 17, item 5).

Usage: include_layers_test.py SOURCE_DIR

Fails, naming file, line and rule, when
- a file of a lower layer includes a header of a higher one (LAYERS below, lowest first; a file
  may include its own layer and any lower one);
- a file outside src/render/ includes an OpenGL header (GL/..., an OSMesa header, or
  render/gl.hpp, the one way render/ sees GL);
- a file other than src/render/context.cpp includes GL/osmesa.h;
- a file of app/ includes one of python/ or the other way round (SIBLINGS);
- a folder of src/ is not in LAYERS (a new layer must be placed in the order first).
"""
import os
import re
import sys

# The layers, lowest first. A project include is "layer/...", resolved against src/.
# figure/ (one Figure and what it becomes) sits between output and app; app/ (the command line)
# and python/ (the module) stand side by side on it.
LAYERS = ["so3", "scene", "image", "render", "vector", "output", "figure", "app", "python"]
# Layers side by side at the top: neither includes the other.
SIBLINGS = {("python", "app"), ("app", "python")}

GL_ONLY_IN = "render"
GL_HEADER = re.compile(r"^(GL/|GLES\d*/|EGL/|osmesa\.h$|render/gl\.hpp$)")
OSMESA_HEADER = "GL/osmesa.h"
OSMESA_ONLY_IN = "render/context.cpp"

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE = (".cpp", ".hpp", ".h", ".cc", ".inl")


def includes(path):
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1), m.group(2)


def check_tree(src):
    problems, files = [], 0
    for folder, _, names in sorted(os.walk(src)):
        for name in sorted(names):
            if not name.endswith(SOURCE):
                continue
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, src).replace(os.sep, "/")
            layer = rel.split("/")[0]
            files += 1
            if layer not in LAYERS:
                problems.append(f"src/{rel}: folder '{layer}' is not a layer (LAYERS: {LAYERS})")
                continue
            for number, kind, header in includes(path):
                where = f"src/{rel}:{number}: #include {kind}{header}{'>' if kind == '<' else kind}"
                if GL_HEADER.search(header) and layer != GL_ONLY_IN:
                    problems.append(f"{where}: GL header outside src/{GL_ONLY_IN}/")
                if header == OSMESA_HEADER and rel != OSMESA_ONLY_IN:
                    problems.append(f"{where}: only src/{OSMESA_ONLY_IN} includes {OSMESA_HEADER}")
                target = header.split("/")[0]
                if kind != '"' or target not in LAYERS:
                    continue  # a system or third-party header, or a file beside this one
                if (layer, target) in SIBLINGS:
                    problems.append(f"{where}: layer '{layer}' includes its sibling '{target}'")
                elif LAYERS.index(target) > LAYERS.index(layer):
                    problems.append(f"{where}: layer '{layer}' includes higher layer '{target}' "
                                    f"(order: {' < '.join(LAYERS)})")
    return problems, files


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    src = os.path.join(argv[1], "src")
    problems, files = check_tree(src)
    if files == 0:
        print(f"no source files under {src}", file=sys.stderr)
        return 1
    for p in problems:
        print(p, file=sys.stderr)
    print(f"{files} files read, {len(problems)} layering violations")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
