#!/usr/bin/python3
"""docs/architecture.md names only what exists (issue 24 item 8).

Usage: architecture_test.py SOURCE_DIR [PAGE]

Fails, naming each, when the page (docs/architecture.md by default)
- names a repository path that does not exist: a word starting with one of the checkout's
  top-level folders (src/, tests/, docs/, ...) or naming a top-level file (CMakeLists.txt), in
  code spans, code blocks and prose alike; `{a,b}` alternatives are each checked, `*` is a glob
  that must match; a path component of capitals alone (NAME) is a placeholder and not checked,
  nor are build/ (the build tree) and paths outside the checkout (../);
- names an environment variable (a capitalised word with an underscore, in a code span, e.g.
  `LP_NUM_THREADS`, or NAME=value) that no file of the repository outside docs/ and README.md
  mentions (nothing sets or reads it).
"""
import glob
import itertools
import os
import re
import sys

CODE_SPAN = re.compile(r"`([^`\n]+)`")
UPPER_WORD = re.compile(r"\b([A-Z][A-Z0-9]*_[A-Z0-9_]*[A-Z0-9])\b")
PLACEHOLDER = re.compile(r"^[A-Z][A-Z0-9_]*$")
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".py", ".sh", ".txt", ".cmake", ".json", ".in", "run")


def top_level(src):
    return sorted(n for n in os.listdir(src) if n not in (".git", "build") and
                  not n.startswith("build-"))


def path_words(text, tops):
    """Every word of `text` that starts like a repository path."""
    folders = "|".join(re.escape(t) for t in tops if os.path.isdir(os.path.join(SRC, t)))
    files = "|".join(re.escape(t) for t in tops if os.path.isfile(os.path.join(SRC, t)))
    pattern = re.compile(r"(?<![\w./-])((?:" + folders + r")/[\w./{},*+-]*|(?:" + files +
                         r")(?![\w.-]))")
    for m in pattern.finditer(text):
        yield m.group(1).rstrip(".,;:")


def expand(word):
    """`a/{b,c}.hpp` -> a/b.hpp, a/c.hpp."""
    parts = re.split(r"\{([^{}]*)\}", word)
    choices = [[p] if i % 2 == 0 else p.split(",") for i, p in enumerate(parts)]
    return ["".join(c) for c in itertools.product(*choices)]


def missing_paths(text, src):
    problems = []
    for word in sorted(set(path_words(text, top_level(src)))):
        for path in expand(word):
            if any(PLACEHOLDER.match(c) and len(c) > 1 for c in re.split(r"[/._-]", path) if c
                   ) and not os.path.exists(os.path.join(src, path)):
                continue  # NAME, FORMAT: a placeholder
            if "*" in path:
                if not glob.glob(os.path.join(src, path)):
                    problems.append(f"{path}: matches no file")
            elif not os.path.exists(os.path.join(src, path)):
                problems.append(f"{path}: no such file or folder")
    return problems


def repository_text(src):
    """The text of every file outside docs/ and README.md that could set or read a variable."""
    chunks = []
    for folder, dirs, names in os.walk(src):
        rel = os.path.relpath(folder, src)
        dirs[:] = [d for d in dirs if not (rel == "." and (d in (".git", "docs", "renders") or
                                                          d.startswith("build")))]
        for name in names:
            if rel == "." and name == "README.md":
                continue
            if not (name.endswith(SOURCE_SUFFIXES) or name == "CMakeLists.txt"):
                continue
            try:
                with open(os.path.join(folder, name), encoding="utf-8", errors="replace") as f:
                    chunks.append(f.read())
            except OSError:
                pass
    return "\n".join(chunks)


def missing_variables(text, src):
    names = set()
    for span in CODE_SPAN.findall(text):
        names.update(UPPER_WORD.findall(span))
    corpus = repository_text(src)
    return [f"${n}: named here, but nothing in the repository sets or reads it"
            for n in sorted(names) if not re.search(r"\b" + re.escape(n) + r"\b", corpus)]


def main(argv):
    global SRC
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    SRC = argv[1]
    page = argv[2] if len(argv) == 3 else os.path.join(SRC, "docs", "architecture.md")
    with open(page, encoding="utf-8") as f:
        text = f.read()
    problems = missing_paths(text, SRC) + missing_variables(text, SRC)
    for p in problems:
        print(f"{os.path.relpath(page, SRC)}: {p}", file=sys.stderr)
    print(f"{os.path.relpath(page, SRC)}: {len(problems)} names that do not exist")
    return 1 if problems else 0


SRC = "."
if __name__ == "__main__":
    sys.exit(main(sys.argv))
