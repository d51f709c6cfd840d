#!/usr/bin/python3
"""Install rules and the Debian package (issue 17, item 4).

Usage: package_test.py BUILD_DIR CASE   (one ctest test per CASE; `--list` prints them)

install_tree: `cmake --install BUILD_DIR --prefix P` gives P/bin/rotviz, the man page and the
  bash completion; the completion, sourced into bash, completes every subcommand that
  `rotviz --help` lists and a subcommand's options; the pytest plugin loads by its entry point.
deb_package: `cpack -G DEB` builds the .deb; its Depends names the shared libraries'
  packages, those it links (dpkg-shlibdeps) and those it opens at run time; `dpkg -x` unpacks it into a scratch root, whose rotviz prints its
  version, lists the presets and renders rotating-frame from a directory outside the source
  tree, whose man page renders with `man -l`, whose Python module imports and whose pytest plugin
  loads by its entry point (a figure test's --rotviz-update, then its pass).
"""
import os
import re
import struct
import subprocess
import sys
import tempfile

BUILD = None
CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def run(args, cwd=None, timeout=120, env=None):
    p = subprocess.run(args, capture_output=True, text=True, cwd=cwd, timeout=timeout, env=env)
    check(p.returncode == 0, f"{' '.join(args)} -> exit {p.returncode}\nstdout:\n{p.stdout}\n"
                             f"stderr:\n{p.stderr}")
    return p.stdout


def subcommands(rotviz):
    """The subcommands that `rotviz --help` lists (CLI11's "Subcommands:" section)."""
    names, inside = [], False
    for line in run([rotviz, "--help"]).splitlines():
        if line.endswith(":") and not line.startswith(" "):
            inside = line == "Subcommands:"
        elif inside and re.match(r"^  \S", line):  # deeper lines continue a description
            names.append(line.split()[0])
    check(len(names) >= 5, f"too few subcommands in rotviz --help: {names}")
    return names


def complete(completion, words):
    """COMPREPLY of the completion script for the command line `words` (last word: the cursor)."""
    script = (f"source {completion}\n"
              f"COMP_WORDS=({' '.join(repr(w) for w in words)}); COMP_CWORD={len(words) - 1}\n"
              "_rotviz; printf '%s\\n' \"${COMPREPLY[@]}\"\n")
    return run(["bash", "--norc", "--noprofile", "-c", script]).split()


def check_installed_tree(root, rotviz):
    """rotviz, its man page and its completion under the prefix `root`."""
    man = os.path.join(root, "share/man/man1/rotviz.1")
    completion = os.path.join(root, "share/bash-completion/completions/rotviz")
    for path in (rotviz, man, completion):
        check(os.path.isfile(path), f"not installed: {path}")
    check(os.access(rotviz, os.X_OK), f"{rotviz} is not executable")
    page = run(["man", "-l", "-P", "cat", man], env={**os.environ, "MANWIDTH": "100"})
    for text in ("rotviz", "SYNOPSIS", "SUBCOMMANDS", "render", "--frames", "convert"):
        check(text in page, f"`man -l {man}` has no {text!r}:\n{page[:3000]}")
    names = subcommands(rotviz)
    offered = complete(completion, [rotviz, ""])
    for name in names + ["--version"]:
        check(name in offered, f"completion of 'rotviz ' lacks {name!r}: {offered}")
    offered = complete(completion, [rotviz, "render", "--fr"])
    check(set(offered) == {"--frame", "--frames", "--from-png"},
          f"completion of 'rotviz render --fr' gave {offered}")
    offered = complete(completion, [rotviz, "describe", "euler-g"])
    check({"euler-gimbal", "euler-gimbal-family"} <= set(offered),
          f"completion of 'rotviz describe euler-g' gave {offered}")
    return names


def png_size(path):
    with open(path, "rb") as f:
        data = f.read(24)
    check(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG")
    return struct.unpack(">II", data[16:24])


# A project's figure test, run by the installed pytest plugin (docs/pytest.md).
FIGURE_TEST = """
import rotviz

def test_frame(rotviz_golden):
    rotviz_golden.check(rotviz.Figure("rotating-frame", size=(160, 90)), "frame")
"""


def check_pytest_plugin(site, scratch):
    """The plugin loads by its entry point from `site` (no -p): --rotviz-update writes the missing
    golden, the next run passes; naming it with -p as well loads it once."""
    project = os.path.join(scratch, "project")
    os.makedirs(project)
    with open(os.path.join(project, "test_figures.py"), "w") as f:
        f.write(FIGURE_TEST)
    env = {**os.environ, "PYTHONPATH": site}
    pytest = ["/usr/bin/python3", "-m", "pytest", "-p", "no:cacheprovider", "test_figures.py"]
    out = run(pytest + ["--rotviz-update"], cwd=project, env=env)
    check("UPDATED frame: wrote goldens/frame.png (it was missing)" in out and
          os.path.isfile(os.path.join(project, "goldens/frame.png")),
          f"the installed plugin's --rotviz-update printed:\n{out}")
    for extra in ([], ["-p", "rotviz.pytest"]):
        out = run(pytest + extra, cwd=project, env=env)
        check("rotviz: 1 figure, 1 passed, 0 failed" in out and "1 passed" in out,
              f"pytest {' '.join(extra)} with the installed plugin printed:\n{out}")


@case
def install_tree():
    with tempfile.TemporaryDirectory() as prefix:
        run(["cmake", "--install", BUILD, "--prefix", prefix])
        check_installed_tree(prefix, os.path.join(prefix, "bin/rotviz"))
        if os.path.isdir(os.path.join(BUILD, "python/rotviz")):
            check_pytest_plugin(os.path.join(prefix, "lib/python3/dist-packages"), prefix)


@case
def deb_package():
    with tempfile.TemporaryDirectory() as scratch:
        run(["cpack", "-G", "DEB", "--config", os.path.join(BUILD, "CPackConfig.cmake"),
             "-B", scratch], timeout=300)
        debs = [f for f in os.listdir(scratch) if f.endswith(".deb")]
        check(len(debs) == 1, f"cpack made {debs} in {scratch}")
        deb = os.path.join(scratch, debs[0])
        depends = run(["dpkg-deb", "--field", deb, "Depends"])
        # Computed by dpkg-shlibdeps from the binary (the libraries it links, with versions), and
        # declared by hand in CMakeLists.txt: the fonts and the libraries opened at run time
        # (libOSMesa, libcairo, libSDL2 where the viewer has a window).
        packages = ["libpng16-16", "libdeflate0", "libc6", "fonts-dejavu-core", "libosmesa6",
                    "libcairo2"]
        with open(os.path.join(BUILD, "CMakeCache.txt")) as cache:
            if "SDL2_FOUND:INTERNAL=1" in cache.read():
                packages.append("libsdl2-2.0-0")
        for package in packages:
            check(re.search(rf"\b{re.escape(package)}\b", depends),
                  f"Depends of {debs[0]} lacks {package}: {depends}")
        root = os.path.join(scratch, "root")
        run(["dpkg", "-x", deb, root])
        rotviz = os.path.join(root, "usr/bin/rotviz")
        check_installed_tree(os.path.join(root, "usr"), rotviz)
        version = run([rotviz, "--version"])
        check(re.match(r"rotviz \d+\.\d+\.\d+\ngit revision: \S+\nrenderer: llvmpipe .*, OpenGL "
                       r"4\.5 ", version), f"rotviz --version printed:\n{version}")
        presets = run([rotviz, "list"]).split("\n")
        check(any(line.startswith("rotating-frame ") for line in presets),
              f"rotviz list from the package lacks rotating-frame:\n{presets}")
        # Outside the source tree: presets, shaders and scene code come from the binary alone.
        work = os.path.join(scratch, "work")
        os.mkdir(work)
        run([rotviz, "render", "rotating-frame", "--size", "320x180", "-q"], cwd=work)
        figure = os.path.join(work, "renders/rotating-frame.png")
        check(os.path.isfile(figure), f"no {figure}: {os.listdir(work)}")
        check(png_size(figure) == (320, 180), f"{figure} is {png_size(figure)}")
        # The Python module, as Debian's python3 finds it once the package is installed.
        site = os.path.join(root, "usr/lib/python3/dist-packages")
        if os.path.isdir(os.path.join(BUILD, "python/rotviz")):
            listed = run(["/usr/bin/python3", "-c", "import rotviz; print(' '.join(rotviz.presets()))"],
                         cwd=work, env={**os.environ, "PYTHONPATH": site})
            check("rotating-frame" in listed.split() and
                  os.path.isdir(os.path.join(site, "rotviz")),
                  f"import rotviz from {site} listed: {listed}")
            check_pytest_plugin(site, scratch)
        print(f"{debs[0]}: Depends: {depends.strip()}\n{version}")


def main(argv):
    global BUILD
    if len(argv) == 2 and argv[1] == "--list":
        print("\n".join(CASES))
        return 0
    if len(argv) != 3 or argv[2] not in CASES:
        print(__doc__, file=sys.stderr)
        return 2
    BUILD = os.path.abspath(argv[1])
    try:
        CASES[argv[2]]()
    except Failure as e:
        print(f"FAIL {argv[2]}: {e}", file=sys.stderr)
        return 1
    print(f"PASS {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
