#!/usr/bin/python3
"""Every relative link and #anchor in README.md and docs/*.md resolves (issue 17).

Usage: links_test.py SOURCE_DIR

Links are Markdown's [text](target) and ![alt](target), and HTML's href="..." and src="...",
outside code (fenced blocks and `inline code` are skipped). A relative target must be a file or
folder of the source tree, relative to the page; "#anchor" (alone or after a .md target) must
be a heading of that page, as GitHub makes anchors: lower case, punctuation other than '-' and
'_' removed, spaces to '-', a repeated heading suffixed -1, -2, ...; or an explicit
<a id="..."> / <a name="...">. Absolute URLs (http:, https:, mailto:) are counted, not fetched:
this machine has no network.
"""
import glob
import os
import re
import sys

MD_LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML_LINK = re.compile(r"""\b(?:href|src)\s*=\s*["']([^"']+)["']""")
HTML_ANCHOR = re.compile(r"""<a\s+[^>]*\b(?:id|name)\s*=\s*["']([^"']+)["']""")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")
INLINE_CODE = re.compile(r"`+[^`]*`+")


def prose_lines(path):
    """(line number, text) of the lines outside fenced code blocks."""
    fenced = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if FENCE.match(line):
                fenced = not fenced
                continue
            if not fenced:
                yield number, line.rstrip("\n")


def slug(heading):
    """GitHub's anchor of a heading's text."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link keeps its text
    text = re.sub(r"<[^>]+>", "", text).replace("`", "")
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    found, seen = set(), {}
    for _, line in prose_lines(path):
        m = HEADING.match(line)
        if m:
            base = slug(m.group(2))
            n = seen.get(base, 0)
            found.add(base if n == 0 else f"{base}-{n}")
            seen[base] = n + 1
        found.update(HTML_ANCHOR.findall(line))
    return found


def links(path):
    for number, line in prose_lines(path):
        line = INLINE_CODE.sub("", line)
        for target in MD_LINK.findall(line) + HTML_LINK.findall(line):
            yield number, target


def check(source):
    pages = [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs/*.md")))
    problems, checked, external = [], 0, 0
    anchor_cache = {}
    for page in pages:
        rel_page = os.path.relpath(page, source)
        for number, target in links(page):
            where = f"{rel_page}:{number}: link '{target}'"
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                external += 1
                continue
            checked += 1
            file_part, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(page), file_part)) \
                if file_part else page
            if not os.path.realpath(resolved).startswith(os.path.realpath(source) + os.sep):
                problems.append(f"{where}: points outside the source tree")
                continue
            if not os.path.exists(resolved):
                problems.append(f"{where}: no file {os.path.relpath(resolved, source)}")
                continue
            if anchor:
                if not resolved.endswith(".md"):
                    problems.append(f"{where}: an anchor into a file that is not Markdown")
                    continue
                if resolved not in anchor_cache:
                    anchor_cache[resolved] = anchors(resolved)
                if anchor not in anchor_cache[resolved]:
                    problems.append(f"{where}: no heading or anchor '#{anchor}' in "
                                    f"{os.path.relpath(resolved, source)}")
    return pages, problems, checked, external


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    pages, problems, checked, external = check(os.path.abspath(argv[1]))
    for p in problems:
        print(p, file=sys.stderr)
    print(f"{len(pages)} pages, {checked} relative links checked, {external} absolute URLs not "
          f"fetched, {len(problems)} broken")
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
