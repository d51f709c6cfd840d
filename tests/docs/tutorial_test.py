#!/usr/bin/python3
"""docs/tutorial.md and its step files agree (issue 29): each "## Step N" section shows what
its file examples/tutorial/stepN-*.json changes, and nothing its file does not hold.

Usage: tutorial_test.py SOURCE_DIR

A section's ```json snippets are read as JSON: a whole scene, a fragment of top-level keys
(`"key": value,` lines, read inside braces) or a list of items (elements, parameters: read inside
brackets) or one item alone (an object whose keys are not a scene's). A file is a set of facts: each top-level key with its value, except that a list of
objects (elements, parameters) is one fact per item. Then, for each step:
- every fact a snippet shows is in the step's file (a listed item in some list of it);
- every fact of the step's file that the previous step's file lacks is shown by a snippet of
  the section (step 1: the whole file), and a top-level key the step removes is named in it.
So the text cannot show a value the file does not have, and the file cannot change a value the
text does not show (the camera distance, a scale, a label's text).
"""
import difflib
import json
import os
import re
import sys


def canon(value):
    return json.dumps(value, sort_keys=True, ensure_ascii=False)


def facts(doc):
    """{(key, canonical value)} of a scene or a fragment of top-level keys."""
    out = set()
    for key, value in doc.items():
        if isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            out |= {(key, canon(v)) for v in value}
        else:
            out.add((key, canon(value)))
    return out


def read_snippet(text, scene_keys):
    """The facts a snippet shows; one object whose keys are not all a scene's (those of
    docs/rotviz-scene.schema.json) is an item of a list (a parameter, an element)."""
    text = text.strip().rstrip(",")
    for wrapped in (text, "{" + text + "}", "[" + text + "]"):
        try:
            value = json.loads(wrapped)
        except json.JSONDecodeError:
            continue
        if isinstance(value, dict) and not set(value) <= scene_keys:
            return {("*", canon(value))}
        if isinstance(value, dict):
            return facts(value)
        if isinstance(value, list):
            return {("*", canon(v)) for v in value}
    raise AssertionError(f"a snippet that is not JSON:\n{text}")


def shown(fact, snippets):
    return fact in snippets or (("*", fact[1]) in snippets)


def in_file(fact, file_facts):
    if fact[0] != "*":
        return fact in file_facts
    return any(v == fact[1] for _, v in file_facts)


def main(source):
    with open(os.path.join(source, "docs", "tutorial.md"), encoding="utf-8") as f:
        page = f.read()
    with open(os.path.join(source, "docs", "rotviz-scene.schema.json"), encoding="utf-8") as f:
        scene_keys = set(json.load(f)["properties"])
    sections = re.split(r"^## ", page, flags=re.M)
    steps = [s for s in sections if re.match(r"Step \d+", s)]
    problems = []
    previous, previous_text = {}, ""
    check_count = 0
    for section in steps:
        title = section.splitlines()[0]
        names = re.findall(r"examples/tutorial/(step\d+-[\w-]+\.json)", section)
        if not names:
            problems.append(f"{title}: names no step file")
            continue
        path = os.path.join(source, "examples", "tutorial", names[0])
        with open(path, encoding="utf-8") as f:
            file_text = f.read()
        doc = json.loads(file_text)
        file_facts = facts(doc)
        snippets = set()
        for block in re.findall(r"```json\n(.*?)```", section, flags=re.S):
            snippets |= read_snippet(block, scene_keys)
        for fact in sorted(snippets):
            check_count += 1
            if not in_file(fact, file_facts):
                problems.append(f"{title}: the text shows {fact[0]}: {fact[1]}, which {names[0]} does not hold")
        for fact in sorted(file_facts - facts(previous)):
            check_count += 1
            if not shown(fact, snippets):
                problems.append(f"{title}: {names[0]} has {fact[0]}: {fact[1]}, which the text does not show")
        for key in sorted(set(previous) - set(doc)):
            if f'"{key}"' not in section:
                problems.append(f"{title}: {names[0]} removes \"{key}\", which the text does not say")
        if problems and previous_text:
            diff = "".join(difflib.unified_diff(previous_text.splitlines(True), file_text.splitlines(True),
                                                "previous step", names[0]))
            problems.append(f"(what {names[0]} changes:\n{diff})")
        previous, previous_text = doc, file_text
    if len(steps) < 4:
        problems.append(f"only {len(steps)} step sections")
    if problems:
        print("FAIL docs/tutorial.md and examples/tutorial/ disagree:\n" + "\n".join(problems))
        return 1
    print(f"ok: {len(steps)} steps, {check_count} facts checked")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
