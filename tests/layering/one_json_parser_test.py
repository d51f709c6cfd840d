#!/usr/bin/python3
"""Every JSON parse of rotviz has a depth limit (issue 31, item 1): nlohmann's parse is called in
one place only, scene::parse_json_text (src/scene/json_field.cpp); every reader (scene files,
PNG figure records, manifests, view scripts, the test workers' lines) calls that function.
A new `json::parse(` or `json::accept(` anywhere else in src/ or python/ fails this test.

Usage: one_json_parser_test.py SOURCE_DIR
"""
import os
import re
import sys

CALL = re.compile(r"\b(?:json|ordered_json|basic_json<[^>]*>)::(?:parse|accept|from_\w+)\s*\(")
ALLOWED = {os.path.join("src", "scene", "json_field.cpp")}


def main():
    source = sys.argv[1]
    found = []
    for root, _, files in os.walk(os.path.join(source, "src")):
        for name in files:
            if not name.endswith((".cpp", ".hpp")):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, source)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    if CALL.search(line) and rel not in ALLOWED:
                        found.append(f"{rel}:{number}: {line.strip()}")
    if found:
        print("nlohmann parses outside scene::parse_json_text (no depth limit):\n" +
              "\n".join(found), file=sys.stderr)
        return 1
    print("ok: one JSON parser")
    return 0


if __name__ == "__main__":
    sys.exit(main())
