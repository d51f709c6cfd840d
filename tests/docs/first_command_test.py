#!/usr/bin/python3
"""The README's first command leaves a fresh clone clean (issue 28, item 2): in a clone of the
committed sources, `tools/setup.sh && build/rotviz gallery` as the README writes it builds the
binary and renders every figure into renders/, and then `git status --porcelain` prints
nothing — the committed renders/ is what the binary makes, the videos are ignored (.gitignore),
and nothing else is written into the tree.

Usage: first_command_test.py SOURCE_DIR   (exit 77, a skip, when SOURCE_DIR is not a git clone)
"""
import os
import re
import subprocess
import sys
import tempfile


def readme_first_command(source):
    """The first command of the README's set-up block (the one without --tests)."""
    with open(os.path.join(source, "README.md"), encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"^(tools/setup\.sh && build/rotviz gallery)$", text, re.M)
    if not m:
        raise SystemExit("README.md has no line `tools/setup.sh && build/rotviz gallery`")
    return m.group(1)


def main():
    source = sys.argv[1]
    if subprocess.run(["git", "-C", source, "rev-parse", "--git-dir"],
                      capture_output=True).returncode != 0:
        print(f"{source} is not a git checkout: nothing to clone")
        return 77
    command = readme_first_command(source)
    with tempfile.TemporaryDirectory() as d:
        clone = os.path.join(d, "rotviz")
        subprocess.run(["git", "clone", "-q", "--no-hardlinks", source, clone], check=True)
        p = subprocess.run(["bash", "-c", command], cwd=clone, capture_output=True, text=True,
                           timeout=1500)
        if p.returncode != 0:
            print(f"`{command}` exited {p.returncode}:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
            return 1
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"],
                                cwd=clone, capture_output=True, text=True, check=True).stdout
        if status:
            print(f"after `{command}` in a fresh clone, git status is not clean:\n{status}"
                  "(renders/ is regenerated on purpose: build/rotviz gallery, look at every "
                  "figure, commit it)")
            return 1
        written = sorted(os.listdir(os.path.join(clone, "renders")))
        print(f"`{command}`: a clean tree, renders/ holds {len(written)} files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
