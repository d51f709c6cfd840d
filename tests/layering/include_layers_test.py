#!/usr/bin/python3
"""The source tree's layering, read from its #include lines (issue 17, item 5; issue 24, item 2).

Usage: include_layers_test.py SOURCE_DIR

Fails, naming file, line and rule, when
- a file of a lower layer includes a header of a higher one (LAYERS below, lowest first; a file
  may include its own layer and any lower one);
- a file outside src/render/ reaches an OpenGL header (GL_HEADER: GL/..., an OSMesa header,
  render/gl.hpp, or a third-party header that includes GL), directly or through any chain of
  project headers: every quoted include that names a file of src/ ("layer/...", or a path
  relative to the including file) is followed, and the chain is printed;
- a file other than src/render/context.cpp includes GL/osmesa.h;
- a file of app/ includes one of python/ or the other way round (SIBLINGS);
- a folder of src/ is not in LAYERS (a new layer must be placed in the order first).

System and third-party headers (<...>, or quoted ones that name no file of src/) are not read:
the ones known to include GL are named in GL_HEADER. include_layers_selftest.py plants includes
in a copy of the tree and checks that each is caught.
"""
import collections
import os
import re
import sys

# The layers, lowest first. A project include is "layer/...", resolved against src/.
# figure/ (one Figure and what it becomes) sits between output and app; suite/ (a suite of
# figures against goldens and its HTML report, shared by `rotviz test` and the pytest plugin) on
# it; app/ (the command line) and python/ (the module) stand side by side on top.
LAYERS = ["so3", "scene", "image", "render", "vector", "output", "figure", "suite", "app",
          "python"]
# Layers side by side at the top: neither includes the other.
SIBLINGS = {("python", "app"), ("app", "python")}

GL_ONLY_IN = "render"
# GL itself, OSMesa, render's one way to GL, and the third-party headers that include GL
# (SDL's GL headers, GLFW, the GL loaders, Dear ImGui's OpenGL backends).
GL_HEADER = re.compile(
    r"^(GL/|GLES\d*/|EGL/|KHR/|osmesa\.h$|render/gl\.hpp$|SDL2?/SDL_opengl|SDL_opengl|GLFW/"
    r"|glad/|epoxy/|imgui_impl_opengl)")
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


def spelled(kind, header):
    return f"{kind}{header}{'>' if kind == '<' else kind}"


class Tree:
    """The files of src/ and their includes, each file read once."""

    def __init__(self, src):
        self.src = os.path.realpath(src)
        self._includes = {}

    def rel(self, path):
        return os.path.relpath(path, self.src).replace(os.sep, "/")

    def includes_of(self, rel):
        if rel not in self._includes:
            self._includes[rel] = list(includes(os.path.join(self.src, rel)))
        return self._includes[rel]

    def resolve(self, rel, kind, header):
        """The file of src/ that a quoted include of `rel` names (beside it first, as the
        compiler looks, then against src/), or None."""
        if kind != '"':
            return None
        for base in (os.path.dirname(os.path.join(self.src, rel)), self.src):
            path = os.path.realpath(os.path.join(base, header))
            if path.startswith(self.src + os.sep) and os.path.isfile(path):
                return self.rel(path)
        return None

    def gl_chain(self, rel):
        """The shortest chain of includes from `rel` to a GL header, as a list of (file, line,
        spelled include), or None when `rel` reaches none (breadth first over src/'s files)."""
        came_from = {rel: None}  # file -> (the file that includes it, line, spelled include)
        queue = collections.deque([rel])
        while queue:
            current = queue.popleft()
            for number, kind, header in self.includes_of(current):
                if GL_HEADER.search(header):
                    chain = [(current, number, spelled(kind, header))]
                    while came_from[current] is not None:
                        current, line, inc = came_from[current]
                        chain.insert(0, (current, line, inc))
                    return chain
            for number, kind, header in self.includes_of(current):
                target = self.resolve(current, kind, header)
                if target is not None and target not in came_from:
                    came_from[target] = (current, number, spelled(kind, header))
                    queue.append(target)
        return None


def check_tree(src):
    problems, files = [], 0
    tree = Tree(src)
    for folder, _, names in sorted(os.walk(tree.src)):
        for name in sorted(names):
            if not name.endswith(SOURCE):
                continue
            rel = tree.rel(os.path.join(folder, name))
            layer = rel.split("/")[0]
            files += 1
            if layer not in LAYERS:
                problems.append(f"src/{rel}: folder '{layer}' is not a layer (LAYERS: {LAYERS})")
                continue
            for number, kind, header in tree.includes_of(rel):
                where = f"src/{rel}:{number}: #include {spelled(kind, header)}"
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
            if layer != GL_ONLY_IN:
                chain = tree.gl_chain(rel)
                if chain is not None:
                    path = " -> ".join(f"src/{f}:{n}: {inc}" for f, n, inc in chain)
                    problems.append(f"src/{rel}: reaches a GL header outside src/{GL_ONLY_IN}/: "
                                    f"{path}")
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
