#!/usr/bin/python3
"""Every shell example of README.md and docs/*.md runs as shown (issue 17, item 2).

Usage: examples_test.py ROTVIZ SOURCE_DIR PAGE     (PAGE: README.md or docs/NAME.md)
       examples_test.py --pages SOURCE_DIR          (the pages with an example to run)

What is an example, in a fenced code block outside JSON:
- a transcript: a line "$ COMMAND" and the lines under it, up to the next "$ " line or the end
  of the block, are what the command prints (stdout and stderr as a terminal interleaves them);
- in a block without "$ " lines, every line that runs rotviz: starting with "build/rotviz " or
  piping into it ("... | build/rotviz ..."), and every "cp" line (how a page makes the file
  that its later commands edit and render); such a block shows no output.
Other lines (tools/..., ffmpeg, synopses, JSON) are not commands.

How each runs: with `sh -c` in a scratch directory of its own per page, in page order (a
later example may read what an earlier one wrote), where build/rotviz is the binary under
test and `rotviz` is on PATH, and tests/ and examples/ are the source tree's, stdin empty, CI
and BUILD_NUMBER unset (a page shows what a user's terminal shows).
- A command passes when it exits 0 or, for a bad input, exits 2 with one line of output (the
  project's rule: one line on stderr); any other exit fails. Its output (stdout and stderr in
  one pipe, in the order a terminal shows them) must match the transcript's:
  line by line, trailing spaces ignored; a line "..." stands for any number of lines and "…"
  inside a line for any text (a timing, the rest of a long list).
- "$ cat FILE" of a file that is not there makes FILE from the lines shown: that is how a page
  shows its input (the scene, the script, the JSON Lines) and this test reads the same bytes.

An example that cannot run here is marked just before its block with
    <!-- not run: `COMMAND PREFIX` REASON -->
(one marker a command; the prefix must match a command of that block, or the test fails).
"""
import os
import re
import signal
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^\s*```(\S*)\s*$")
NOT_RUN = re.compile(r"<!--\s*not run:\s*`([^`]+)`\s*(.*?)\s*-->")
RUNS_ROTVIZ = re.compile(r"^(build/rotviz\s|cp\s|\S.*\|\s*build/rotviz\s)")
TIMEOUT = 300


class Failure(Exception):
    pass


class Example:
    def __init__(self, page, line, command, expected, shown):
        self.page, self.line, self.command = page, line, command
        self.expected = expected  # lines shown under a "$ " command; None in an sh block
        self.shown = shown  # a transcript shows its output (possibly none)
        self.skip_reason = None

    def where(self):
        return f"{self.page}:{self.line}: {self.command}"


def blocks(path):
    """(first line number, info string, lines, not-run markers) of each fenced block."""
    markers, block, info, start = [], None, "", 0
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            m = FENCE.match(line)
            if block is None:
                if m:
                    block, info, start = [], m.group(1), number + 1
                else:
                    markers += NOT_RUN.findall(line)
                    if line.strip() and not NOT_RUN.search(line):
                        markers = []  # a marker applies to the block right after it
            elif m and not m.group(1):
                yield start, info, block, markers
                block, markers = None, []
            else:
                block.append(line)


def join_continuations(lines, start):
    """(line number, logical line): a trailing backslash continues on the next line."""
    out, pending, first = [], "", start
    for i, line in enumerate(lines):
        if not pending:
            first = start + i
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        out.append((first, pending + line))
        pending = ""
    return out


def examples(source, page):
    path = os.path.join(source, page)
    found = []
    for start, info, lines, markers in blocks(path):
        if info in ("json", "jsonl"):
            continue
        block_examples = []
        if any(line.startswith("$ ") for line in lines):
            current = None
            for number, line in join_continuations(lines, start):
                if line.startswith("$ "):
                    current = Example(page, number, line[2:].strip(), [], True)
                    block_examples.append(current)
                elif current is not None:
                    current.expected.append(line)
        else:
            for number, line in join_continuations(lines, start):
                if RUNS_ROTVIZ.match(line):
                    block_examples.append(Example(page, number, line.strip(), None, False))
        for prefix, reason in markers:
            matching = [e for e in block_examples if e.command.startswith(prefix)]
            if not matching:
                raise Failure(f"{page}:{start}: marker 'not run: `{prefix}`' matches no command "
                              f"of the block below it")
            for e in matching:
                e.skip_reason = reason or "(no reason given)"
        found += block_examples
    return found


def line_matches(pattern, text):
    parts = [re.escape(p) for p in pattern.rstrip().split("…")]
    return re.fullmatch(".*".join(parts), text.rstrip()) is not None


def output_matches(expected, actual):
    """expected: lines with "..." (any lines) and "…" (any text) wildcards."""
    def match(i, j):
        if i == len(expected):
            return j == len(actual)
        if expected[i].strip() == "...":
            return any(match(i + 1, k) for k in range(j, len(actual) + 1))
        return j < len(actual) and line_matches(expected[i], actual[j]) and match(i + 1, j + 1)
    while expected and not expected[-1].strip():
        expected = expected[:-1]
    return match(0, 0)


def make_fixture(example, cwd):
    """"$ cat FILE" of a missing file: the page shows FILE's content; write it."""
    m = re.fullmatch(r"cat ([\w./-]+)", example.command)
    if not m:
        return
    path = os.path.join(cwd, m.group(1))
    if not os.path.exists(path):
        os.makedirs(os.path.dirname(path) or cwd, exist_ok=True)
        with open(path, "w") as f:
            f.write("\n".join(example.expected) + "\n")


def run_example(example, cwd, env):
    make_fixture(example, cwd)
    # One pipe for stdout and stderr: the order a terminal shows them in (rotviz flushes each).
    # Its own process group: a command that outlives its time is ended with all its children.
    p = subprocess.Popen(["sh", "-c", example.command], cwd=cwd, env=env,
                         stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        output, _ = p.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        raise Failure(f"{example.where()}: still running after {TIMEOUT} s")
    info = f"{example.where()}\n-> exit {p.returncode}, output:\n{output}"
    one_line_error = p.returncode == 2 and output.count("\n") == 1 and output.endswith("\n")
    if p.returncode != 0 and not one_line_error:
        raise Failure("the example failed: " + info)
    if example.shown:
        if not output_matches(example.expected, output.splitlines()):
            raise Failure("the output differs from the page's:\nshown:\n" +
                          "\n".join(example.expected) + "\n" + info)
    elif one_line_error:
        raise Failure("an example shown without output failed: " + info)


def scratch(rotviz, source, root):
    os.makedirs(os.path.join(root, "build"))
    os.makedirs(os.path.join(root, "bin"))
    for link in (os.path.join(root, "build/rotviz"), os.path.join(root, "bin/rotviz")):
        os.symlink(os.path.abspath(rotviz), link)
    for folder in ("tests", "examples"):
        os.symlink(os.path.join(source, folder), os.path.join(root, folder))
    env = dict(os.environ)
    env["PATH"] = os.path.join(root, "bin") + os.pathsep + env.get("PATH", "")
    env.pop("DISPLAY", None)  # no example may open a window and wait for a person
    # A page shows what a user's terminal shows; on CI (CI or BUILD_NUMBER set, as .ci/run sets
    # CI=true) pytest prints its short summary's messages whole instead of cut to the width.
    env.pop("CI", None)
    env.pop("BUILD_NUMBER", None)
    return env


def pages(source):
    docs = sorted(f"docs/{n}" for n in os.listdir(os.path.join(source, "docs")) if n.endswith(".md"))
    return [p for p in ["README.md"] + docs
            if any(not e.skip_reason for e in examples(source, p))]


def main(argv):
    if len(argv) == 3 and argv[1] == "--pages":
        print("\n".join(pages(os.path.abspath(argv[2]))))
        return 0
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    rotviz, source, page = argv[1], os.path.abspath(argv[2]), argv[3]
    try:
        found = examples(source, page)
        if not found:
            if page == "README.md":
                raise Failure("README.md has no examples: its tour is a shell block")
            print(f"{page}: no shell examples")
            return 0
        with tempfile.TemporaryDirectory() as root:
            env = scratch(rotviz, source, root)
            ran = 0
            for example in found:
                if example.skip_reason:
                    print(f"not run: {example.where()}  ({example.skip_reason})")
                    continue
                run_example(example, root, env)
                ran += 1
                print(f"ok: {example.where()}")
    except Failure as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 1
    print(f"{page}: {ran} examples ran as shown, {len(found) - ran} marked not run")
    return 0 if ran else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
