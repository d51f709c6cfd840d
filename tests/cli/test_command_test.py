#!/usr/bin/python3
"""CLI tests of `rotviz test` (issue 15): a manifest of figures checked against goldens, the
report (index.html, junit.xml, summary.json), --update, --init, -j, bad manifests, the report
in a real browser, the checked-in JSON Schema, and the project's own goldens (tests/figures.json).

Usage: test_command_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner, with these cases)
Figures are 160x90 or smaller to keep the suite fast.
"""
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import cli_test
from cli_test import case, check, describe, expect_one_line_error, run

CASES = cli_test.CASES
CASES.clear()  # only this file's cases

SIZE = "160x90"

# Five figures: a still with text, frames of two presets, a transparent one, a strip.
FIVE = {
    "defaults": {"size": SIZE},
    "figures": [
        {"name": "frame-still", "scene": "rotating-frame"},
        {"name": "frame-36", "scene": "rotating-frame", "frame": 36,
         "set": {"labels": False, "title": False}},
        {"name": "gimbal-singular", "scene": "euler-gimbal", "frame": 120,
         "set": {"sequence": "XYZ", "labels": False}},
        {"name": "sphere-transparent", "scene": "exp-map-sphere", "frame": 40, "transparent": True,
         "tolerance": {"max_channel": 4}},
        {"name": "gimbal-strip", "scene": "euler-gimbal", "frames": [0, 60, 120],
         "size": "64x36"},
    ],
}


def write_manifest(directory, manifest, name="figures.json"):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        json.dump(manifest, f, indent=2)
    return path


def test(*args, cwd=None, timeout=300):
    return run("test", *args, cwd=cwd, timeout=timeout)


def expect_exit(expected, *args, cwd=None):
    code, out, err = test(*args, cwd=cwd)
    check(code == expected, f"expected exit {expected}: " + describe(("test",) + args, code, out, err))
    return out, err


def hashes(directory):
    """{relative path: sha256} of every file under `directory`."""
    result = {}
    for root, _, files in os.walk(directory):
        for name in files:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                result[os.path.relpath(path, directory)] = hashlib.sha256(f.read()).hexdigest()
    return result


def figure_lines(out):
    """{name: (STATUS, text)} of the per-figure lines."""
    lines = {}
    for line in out.splitlines():
        m = re.match(r"^(PASS|FAIL|ERROR|UPDATED) +([^:]+): (.*)$", line)
        if m:
            lines[m.group(2)] = (m.group(1), m.group(3))
    return lines


def junit(report):
    """(testsuite element, {name: testcase element}) parsed with a real XML parser."""
    root = ET.parse(os.path.join(report, "junit.xml")).getroot()
    check(root.tag == "testsuites", f"junit root is {root.tag}")
    suites = root.findall("testsuite")
    check(len(suites) == 1, f"{len(suites)} testsuites")
    return suites[0], {tc.get("name"): tc for tc in suites[0].findall("testcase")}


def make_suite(directory, manifest=FIVE):
    """The manifest with its goldens made by --update (all missing at first)."""
    path = write_manifest(directory, manifest)
    out, _ = expect_exit(1, path, "-j", "2")  # no goldens yet: every figure fails, saying how to fix it
    lines = figure_lines(out)
    for name, (status, text) in lines.items():
        check(status == "FAIL" and f"--update --only {name}" in text, f"missing golden line: {text}")
    out, _ = expect_exit(0, path, "--update", "-j", "2")
    check(all(s == "UPDATED" for s, _ in figure_lines(out).values()), "not every golden written:\n" + out)
    return path


# --- The mutation test ----------------------------------------------------------------------

@case
def mutation_fails_exactly_one_figure_and_update_fixes_it():
    with tempfile.TemporaryDirectory() as d:
        path = make_suite(d)
        report = os.path.join(d, "rotviz-report")
        out, _ = expect_exit(0, path, "-j", "2")
        lines = figure_lines(out)
        check(len(lines) == 5 and all(s == "PASS" for s, _ in lines.values()), "not all pass:\n" + out)
        check("5 figures, 5 passed, 0 failed, 0 errors" in out, "summary line:\n" + out)
        goldens_before = hashes(os.path.join(d, "goldens"))
        check(len(goldens_before) == 5, f"goldens: {sorted(goldens_before)}")

        # One scene parameter of one figure changes: that figure alone fails.
        mutated = json.loads(json.dumps(FIVE))
        mutated["figures"][2]["set"]["camera.azimuth"] = "50*deg"
        write_manifest(d, mutated)
        out, _ = expect_exit(1, path, "-j", "2")
        lines = figure_lines(out)
        failed = [n for n, (s, _) in lines.items() if s != "PASS"]
        check(failed == ["gimbal-singular"], f"failed figures {failed}:\n" + out)
        check(re.search(r"largest difference \d+, \d+ pixels \([0-9.]+%\) beyond 3 levels .*RMS",
                        lines["gimbal-singular"][1]), "no statistics: " + lines["gimbal-singular"][1])
        figures = os.listdir(os.path.join(report, "figures"))
        check("gimbal-singular.diff.png" in figures, f"no difference image: {figures}")
        diffs = [f for f in figures if f.endswith(".diff.png")]
        check(diffs == ["gimbal-singular.diff.png"], f"difference images {diffs}")
        check(cli_test.png_header(os.path.join(report, "figures", "gimbal-singular.diff.png"))[:2]
              == (160, 90), "difference image size")
        suite, cases = junit(report)
        check(suite.get("tests") == "5" and suite.get("failures") == "1" and suite.get("errors") == "0",
              f"testsuite counts {suite.attrib}")
        check(sorted(cases) == sorted(f["name"] for f in FIVE["figures"]), f"testcases {sorted(cases)}")
        for name, tc in cases.items():
            failure = tc.find("failure")
            check((failure is not None) == (name == "gimbal-singular"), f"{name}: failure {failure}")
        failure = cases["gimbal-singular"].find("failure")
        check("RMS" in failure.get("message") and "rms:" in failure.text
              and "figures/gimbal-singular.diff.png" in failure.text, f"failure: {failure.attrib} {failure.text}")
        with open(os.path.join(report, "summary.json")) as f:
            summary = json.load(f)
        check((summary["passed"], summary["failed"]) == (4, 1), f"summary counts {summary}")
        html = open(os.path.join(report, "index.html")).read()
        rows = re.findall(r'<section class="row (\w+)" id="figure-([^"]+)"', html)
        check(rows[0] == ("fail", "gimbal-singular") and len(rows) == 5, f"rows {rows}")

        # --update writes that golden alone, says why, and the suite passes again.
        out, _ = expect_exit(0, path, "--update", "-j", "2")
        lines = figure_lines(out)
        check([n for n, (s, _) in lines.items() if s == "UPDATED"] == ["gimbal-singular"],
              "updated:\n" + out)
        check("wrote goldens/gimbal-singular.png (beyond tolerance: largest difference" in out,
              "update reason:\n" + out)
        goldens_after = hashes(os.path.join(d, "goldens"))
        changed = sorted(k for k in goldens_after if goldens_after[k] != goldens_before.get(k))
        check(changed == ["gimbal-singular.png"] and len(goldens_after) == 5, f"changed goldens {changed}")
        out, _ = expect_exit(0, path, "-j", "2")
        check(all(s == "PASS" for s, _ in figure_lines(out).values()), "after update:\n" + out)


# --- JUnit XML against the Jenkins xUnit plugin's and Ant's schemas ---------------------------

def xmllint(xml_path, schema):
    """(valid, xmllint's messages) of `xml_path` against tests/cli/junit/SCHEMA.xsd."""
    p = subprocess.run(["xmllint", "--noout", "--schema",
                        os.path.join(SOURCE(), "tests", "cli", "junit", schema + ".xsd"), xml_path],
                       capture_output=True, text=True, timeout=60)
    return p.returncode == 0, p.stderr


SCHEMAS = ("jenkins-xunit-junit-10", "ant-junit")


@case
def junit_validates_against_jenkins_and_ant():
    """junit.xml validates against the current Jenkins xUnit junit-10.xsd and Ant's schema
    (tests/cli/junit/, written out from their public text) for every status a figure can
    have; each schema rejects what it must (so the check can fail); every path of a failure
    body leads, from the manifest's folder, to its file."""
    with tempfile.TemporaryDirectory() as d:
        manifest = {"defaults": {"size": "64x36"}, "figures": [
            {"name": "passes", "scene": "rotating-frame", "frame": 3},
            {"name": "differs", "scene": "rotating-frame", "frame": 30},
            {"name": "resized", "scene": "rotating-frame", "frame": 40},
            {"name": "missing", "scene": "rotating-frame", "frame": 50},
            {"name": "corrupt", "scene": "rotating-frame", "frame": 60},
            {"name": "broken", "scene": "broken.json"}]}
        with open(os.path.join(d, "broken.json"), "w") as f:
            json.dump({"name": "broken", "elements": [{"type": "arrow", "to": "[1, 0, 0] / (t - t)"}]}, f)
        path = write_manifest(d, manifest)
        test(path, "--update")  # the goldens, then each one spoilt its own way
        goldens = os.path.join(d, "goldens")
        shutil.copy(os.path.join(goldens, "passes.png"), os.path.join(goldens, "differs.png"))
        cli_test.expect_ok("render", "rotating-frame", "--size", "32x18", "-q", "-o",
                           os.path.join(goldens, "resized.png"))
        os.remove(os.path.join(goldens, "missing.png"))
        with open(os.path.join(goldens, "corrupt.png"), "r+b") as f:
            f.truncate(100)
        reports = []
        for extra in ((), ("--report", os.path.join(d, "elsewhere", "report"))):
            code, out, err = test(path, *extra)
            reports.append(os.path.join(d, *(("elsewhere", "report") if extra else ("rotviz-report",))))
        code, out, err = test(path, "--only", "differs", "--update", "--report", os.path.join(d, "updated"))
        check(code == 0 and "UPDATED differs" in out, describe(("test", "--update"), code, out, err))
        reports.append(os.path.join(d, "updated"))
        for report in reports:
            xml = os.path.join(report, "junit.xml")
            for schema in SCHEMAS:
                valid, why = xmllint(xml, schema)
                check(valid, f"{xml} is not valid against {schema}.xsd:\n{why}")
        suite, cases = junit(reports[0])
        statuses = {n: [c.tag for c in tc] for n, tc in cases.items()}
        check(statuses == {"passes": [], "differs": ["failure"], "resized": ["failure"], "missing": ["failure"],
                           "corrupt": ["failure"], "broken": ["error"]}, f"testcases: {statuses}")
        check(re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d", suite.get("timestamp") or "")
              and suite.get("hostname"), f"testsuite {suite.attrib}")
        # An expression that fails at render time names its place in the scene file, as `rotviz
        # render` says it.
        with open(os.path.join(d, "broken.json")) as f:
            column = f.read().index('"[1, 0, 0]') + 1
        check(f"broken.json.elements[0].to (line 1, column {column}): expression" in
              cases["broken"].find("error").get("message"), f"error {cases['broken'].find('error').attrib}")
        props = {p.get("name"): p.get("value") for p in suite.find("properties")}
        check(props.get("paths") == f"relative to the folder of the manifest {path}", f"properties {props}")
        # The one base: every path a failure names is a file, reached from the manifest's folder.
        for report in reports[:2]:
            suite, cases = junit(report)
            named = 0
            for name, tc in cases.items():
                for child in tc:
                    for line in child.text.splitlines():
                        m = re.match(r"^(golden|golden copy|result|difference x10): (.*)$", line)
                        if m and not (name in ("missing", "broken") and m.group(1) == "golden"):
                            named += 1
                            check(os.path.isfile(os.path.join(d, m.group(2))), f"{report}: {name}: {line}")
            check(named >= 10, f"{report}: only {named} paths in the failures")
        suite, cases = junit(reports[2])
        out_text = suite.find("system-out").text
        check("differs: golden goldens/differs.png written" in out_text, f"system-out: {out_text!r}")
        with open(os.path.join(reports[1], "summary.json")) as f:
            summary = json.load(f)
        check(summary["report"] == "elsewhere/report" and all(
            os.path.isfile(os.path.join(d, summary["report"], image))
            for figure in summary["figures"] for image in figure["images"].values()), f"summary {summary}")
        html = open(os.path.join(reports[1], "index.html"), encoding="utf-8").read()
        check(f"Paths are relative to the folder of the manifest {path} (this report: "
              f"elsewhere/report/index.html)" in html, "the HTML's base")

        # Each schema can fail: junit-10 has no testcase@file, Ant wants timestamp and hostname.
        text = open(os.path.join(reports[0], "junit.xml"), encoding="utf-8").read()
        spoilt = {"jenkins-xunit-junit-10": text.replace('<testcase name="passes"', '<testcase file="m.json" name="passes"'),
                  "ant-junit": re.sub(r' timestamp="[^"]*"', "", text)}
        for schema, bad in spoilt.items():
            check(bad != text, f"nothing spoilt for {schema}")
            bad_path = os.path.join(d, schema + ".xml")
            with open(bad_path, "w", encoding="utf-8") as f:
                f.write(bad)
            valid, _ = xmllint(bad_path, schema)
            check(not valid, f"{schema}.xsd accepts what it must reject")


# --- Parallel runs --------------------------------------------------------------------------

def without_timings(text):
    text = re.sub(r'time="[0-9.]+"', 'time="T"', text)
    text = re.sub(r'timestamp="[0-9T:-]+"', 'timestamp="T"', text)
    text = re.sub(r'"seconds": [0-9.e+-]+', '"seconds": T', text)
    return re.sub(r"\([0-9.]+ s\)", "(T s)", text)


@case
def jobs_1_and_4_give_identical_reports():
    with tempfile.TemporaryDirectory() as d:
        path = make_suite(d)
        mutated = json.loads(json.dumps(FIVE))
        mutated["figures"][0]["set"] = {"camera.elevation": "40*deg"}  # one failure in the reports
        write_manifest(d, mutated)
        reports, outputs = [], []
        for jobs in ("1", "4"):
            report = os.path.join(d, "report-j" + jobs)
            out, _ = expect_exit(1, path, "-j", jobs, "--report", report)
            reports.append(report)
            outputs.append(without_timings(out).replace(report, "REPORT"))
        check(outputs[0] == outputs[1], f"stdout differs:\n{outputs[0]}\n---\n{outputs[1]}")
        a, b = hashes(reports[0]), hashes(reports[1])
        check(sorted(a) == sorted(b), f"files differ: {sorted(a)} vs {sorted(b)}")
        for name in a:
            if name in ("junit.xml", "summary.json", "index.html"):
                # The reports name their own directory (paths are relative to the manifest's folder).
                ta, tb = (without_timings(open(os.path.join(r, name)).read()).replace(os.path.basename(r), "REPORT")
                          for r in reports)
                check(ta == tb, f"{name} differs beyond timings")
            else:
                check(a[name] == b[name], f"{name} differs between -j 1 and -j 4")
        # The order does not matter either: two figures alone, asked in the other order.
        report = os.path.join(d, "report-only")
        expect_exit(0, path, "--only", "gimbal-strip", "frame-36", "--report", report)
        for name in ("gimbal-strip.result.png", "frame-36.result.png"):
            check(hashes(report)["figures/" + name] == a["figures/" + name], f"{name} differs with --only")


# --- Bad input ------------------------------------------------------------------------------

@case
def bad_manifests_are_one_line_and_write_nothing():
    with tempfile.TemporaryDirectory() as d:
        def bad(manifest, *contains, text=None, extra=()):
            path = os.path.join(d, "bad.json")
            with open(path, "w") as f:
                f.write(text if text is not None else json.dumps(manifest, indent=1))
            before = sorted(os.listdir(d))
            expect_one_line_error("test", path, *extra, code=2, contains=contains)
            check(sorted(os.listdir(d)) == before, f"files written: {sorted(os.listdir(d))}")

        def figure(**fields):
            return {"figures": [dict({"name": "a", "scene": "rotating-frame", "size": "32x18"}, **fields)]}

        bad(None, "malformed JSON at line 3, column 4", text='{\n "figures":\n  [x]\n}')
        bad({"figures": [], "extra": 1}, "unknown key 'extra'")
        bad(figure(colour="red"), "figures[0] (line ", "): unknown key 'colour'")
        bad(figure(scene="no-such.json"), "no-such.json", "does not exist")
        bad(figure(scene="rotating-fram"), "unknown preset 'rotating-fram'", "did you mean rotating-frame")
        bad(figure(golden="../outside.png"), "leads outside the manifest's folder", "--allow-outside DIR")
        bad(figure(golden="/tmp/abs.png"), "leads outside the manifest's folder")
        bad(dict(figure(), allow_golden_outside=True), "allow_golden_outside", "--allow-outside DIR")
        bad(figure(size="20000x10"), "figures[0].size")
        bad(figure(size="big"), "expected WIDTHxHEIGHT")
        bad({"figures": [figure()["figures"][0], figure()["figures"][0]]}, "'a' is also the name of figures[0]")
        bad({"figures": [figure()["figures"][0], dict(figure()["figures"][0], name="b", golden="goldens/a.png")]},
            "is also the golden of figures[0]")
        bad(figure(frame=100000), "figures[0].frame")
        bad(figure(frame=5000), "frame 5000: the scene has frames 0..")
        bad(figure(frames=[0, 9999]), "frames")
        bad(figure(set={"axis": [1, 0]}), "figures[0].set.axis")
        bad(figure(set={"no_such": 1}), "unknown parameter")
        bad(figure(tolerance={"max_fraction": 2}), "max_fraction")
        bad(figure(), "--only b", "has no figure of that name", extra=("--only", "b"))
        # The manifest after --only NAME... is taken as a name: the line says so.
        path = write_manifest(d, figure(), "only.json")
        expect_one_line_error("test", "--only", "a", path, code=2,
                              contains=("--only takes every name after it", "give MANIFEST.json first"))
        bad({"figures": []}, '"figures" must be a list')
        # Allowed on the command line, a golden outside the tree is fine (missing: exit 1).
        path = write_manifest(d, figure(golden="../outside-allowed.png"), "allowed.json")
        out, _ = expect_exit(1, path, "--report", os.path.join(d, "r"),
                             "--allow-outside", os.path.dirname(d))
        check("no golden ../outside-allowed.png" in out, out)


# --- Figures are what `rotviz render` makes -------------------------------------------------

@case
def figures_equal_render_and_strip():
    with tempfile.TemporaryDirectory() as d:
        path = write_manifest(d, {"figures": [
            {"name": "one", "scene": "euler-gimbal", "frame": 100, "size": "96x54",
             "set": {"sequence": "XYZ"}, "transparent": True},
            {"name": "strip", "scene": "euler-gimbal", "frames": "0:121:60", "size": "48x27",
             "supersample": 2}]})
        report = os.path.join(d, "r")
        expect_exit(1, path, "--report", report)
        one, strip = os.path.join(d, "one.png"), os.path.join(d, "strip.png")
        cli_test.expect_ok("render", "euler-gimbal", "--frame", "100", "--size", "96x54", "--set",
                           "sequence=XYZ", "--transparent", "-q", "-o", one)
        cli_test.expect_ok("render", "euler-gimbal", "--strip", "0,60,120", "--size", "48x27",
                           "--supersample", "2", "-q", "-o", strip)
        for name, rendered in (("one", one), ("strip", strip)):
            out, _ = cli_test.expect_ok("diff", os.path.join(report, "figures", name + ".result.png"), rendered)
            check("identical pixels: yes" in out, f"{name} differs from rotviz render:\n{out}")


# --- --init ---------------------------------------------------------------------------------

@case
def init_starts_a_working_suite():
    with tempfile.TemporaryDirectory() as d:
        scenes = os.path.join(d, "scenes")
        os.makedirs(scenes)
        for name in ("axis-angle", "composition"):
            shutil.copy(os.path.join(SOURCE(), "assets", "scenes", name + ".json"), scenes)
        suite = os.path.join(d, "suite")
        code, out, err = run("test", "--init", suite, os.path.join(scenes, "axis-angle.json"),
                             os.path.join(scenes, "composition.json"), timeout=300)
        check(code == 0, describe(("test", "--init"), code, out, err))
        manifest = os.path.join(suite, "rotviz-test.json")
        with open(manifest) as f:
            m = json.load(f)
        check([f["scene"] for f in m["figures"]] == ["../scenes/axis-angle.json", "../scenes/composition.json"],
              f"scenes {m['figures']}")
        for f in m["figures"]:
            check(cli_test.png_header(os.path.join(suite, f["golden"]))[:2] == (640, 360), f["golden"])
        # The scenes lie outside the suite's folder: the manifest reaches them only when the
        # command line allows their folder, as --init says.
        check(f"run it as `rotviz test {manifest} --allow-outside {scenes}`" in out, out)
        expect_one_line_error("test", manifest, code=2, contains=("leads outside",))
        out, _ = expect_exit(0, manifest, "--allow-outside", scenes)
        check("2 figures, 2 passed" in out, out)
        expect_one_line_error("test", "--init", suite, code=2, contains=("already exists",))
        expect_one_line_error("test", "--init", os.path.join(d, "other"), os.path.join(scenes, "axis-angle.json"),
                              os.path.join(scenes, "axis-angle.json"), code=2, contains=("second scene named",))
        check(not os.path.exists(os.path.join(d, "other", "rotviz-test.json")), "wrote a manifest")


@case
def reports_stay_valid_whatever_the_text():
    with tempfile.TemporaryDirectory() as d:
        odd = os.path.join(d, 'a&b<c>"d\'')
        os.makedirs(odd)
        path = write_manifest(odd, {"figures": [
            {"name": "x", "scene": "rotating-frame", "size": "32x18",
             "description": "ctrl \u0001 <script>alert(1)</script> & \u00e9"}]})
        expect_exit(1, path)  # missing golden
        report = os.path.join(odd, "rotviz-report")
        suite, cases = junit(report)  # parses: the path is escaped
        check(suite.find("properties/property[@name='manifest']").get("value") == path, "manifest property")
        check(cases["x"].find("failure").get("type") == "missing golden", "failure type")
        html = open(os.path.join(report, "index.html"), encoding="utf-8").read()
        check("<script>" not in html and "&lt;script&gt;alert(1)&lt;/script&gt; &amp; \u00e9" in html
              and "\u0001" not in html, "description not escaped")
        with open(os.path.join(report, "summary.json")) as f:
            check(json.load(f)["figures"][0]["status"] == "fail", "summary status")


def children(pid):
    """The processes whose parent is `pid` (from /proc/*/stat)."""
    found = []
    for entry in os.listdir("/proc"):
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if entry.isdigit() and fields[1] == str(pid):
            found.append(entry)
    return found


@case
def a_dead_worker_is_one_error_and_is_replaced():
    with tempfile.TemporaryDirectory() as d:
        figures = [{"name": f"f{i}", "scene": "rotating-frame", "frame": 10 * i} for i in range(5)]
        # f1 is large enough that the worker is still drawing it when it is killed.
        figures[1].update(size="1920x1080", supersample=2)
        path = write_manifest(d, {"defaults": {"size": SIZE}, "figures": figures})
        p = subprocess.Popen([cli_test.ROTVIZ, "test", path, "-j", "1"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        first = p.stdout.readline()  # the worker has answered f0 and has been handed f1
        check(first.startswith("FAIL    f0:"), f"first line {first!r}")
        workers = children(p.pid)
        check(len(workers) == 1, f"workers of -j 1: {workers}")
        os.kill(int(workers[0]), 9)
        out, err = p.communicate(timeout=300)
        lines = figure_lines(first + out)
        errors = [n for n, (s, _) in lines.items() if s == "ERROR"]
        check(p.returncode == 1 and len(errors) == 1 and len(lines) == 5, f"exit {p.returncode}:\n{first}{out}{err}")
        check("the test worker rendering it stopped (exit status 137" in lines[errors[0]][1], lines[errors[0]][1])
        check(all(lines[n][0] == "FAIL" for n in lines if n != errors[0]), "the next worker did not go on")
        suite, cases = junit(os.path.join(d, "rotviz-report"))
        check(suite.get("errors") == "1" and cases[errors[0]].find("error") is not None, f"junit {suite.attrib}")


# --- The report in a browser ----------------------------------------------------------------

def find_image(screen, image):
    """Top-left (x, y) of `image` (an RGB numpy array) shown 1:1 in `screen`, or None."""
    import numpy as np
    h, w, _ = image.shape
    # The row with the most distinct colours, searched as bytes in each screen row.
    row = max(range(h), key=lambda y: len({tuple(p) for p in image[y]}))
    needle = image[row].tobytes()
    for y in range(row, screen.shape[0] - (h - row) + 1):
        at = screen[y].tobytes().find(needle)
        while at >= 0:
            if at % 3 == 0:
                x = at // 3
                if np.array_equal(screen[y - row:y - row + h, x:x + w], image):
                    return x, y - row
            at = screen[y].tobytes().find(needle, at + 1)
    return None


@case
def report_opens_in_chromium():
    import numpy as np
    from PIL import Image
    with tempfile.TemporaryDirectory() as d:
        manifest = {"defaults": {"size": SIZE}, "figures": FIVE["figures"][:3]}
        path = make_suite(d, manifest)
        manifest["figures"][2] = dict(manifest["figures"][2], set={"sequence": "ZYZ", "labels": False})
        write_manifest(d, manifest)
        report = os.path.join(d, "rotviz-report")
        expect_exit(1, path)
        def screenshot(fragment, name):
            shot = os.path.join(d, name)
            p = subprocess.run(
                ["/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--force-device-scale-factor=1", "--hide-scrollbars",
                 "--user-data-dir=" + os.path.join(d, "profile-" + name), "--screenshot=" + shot,
                 "--window-size=1400,1000", "file://" + os.path.join(report, "index.html") + fragment],
                capture_output=True, text=True, timeout=120)
            check(p.returncode == 0 and os.path.exists(shot), f"chromium: {p.returncode} {p.stderr[-2000:]}")
            return np.asarray(Image.open(shot).convert("RGB"))

        def figure(name):
            return np.asarray(Image.open(os.path.join(report, "figures", name + ".png")).convert("RGB"))

        # "Failures only" (CSS :target, no JavaScript): the failure stays, the passes go.
        filtered = screenshot("#failures", "failures.png")
        check(find_image(filtered, figure("gimbal-singular.diff")) is not None, "#failures hides the failure")
        check(find_image(filtered, figure("frame-still.result")) is None, "#failures shows a passing figure")
        screen = screenshot("", "shot.png")
        found = {}
        for name in ("gimbal-singular.golden", "gimbal-singular.result", "gimbal-singular.diff",
                     "frame-still.result"):
            image = np.asarray(Image.open(os.path.join(report, "figures", name + ".png")).convert("RGB"))
            found[name] = find_image(screen, image)
            check(found[name] is not None, f"{name}.png is not shown in the screenshot (broken image?)")
        ys = {n: xy[1] for n, xy in found.items()}
        check(ys["gimbal-singular.golden"] == ys["gimbal-singular.result"] == ys["gimbal-singular.diff"],
              f"the failure's images are not in one row: {found}")
        check(ys["gimbal-singular.golden"] < ys["frame-still.result"], f"the failure is not first: {found}")
        xs = [found["gimbal-singular." + k][0] for k in ("golden", "result", "diff")]
        check(xs == sorted(xs), f"not golden | result | difference: {found}")


# The page's layout as Chromium lays it out: a copy of the report with a script that writes,
# into the title, the page's scroll width, each image's box and the flip's effect.
LAYOUT_PROBE = """<script>
const box = e => { const r = e.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; };
const row = document.querySelector('section.row.fail');
const shown = sel => getComputedStyle(row.querySelector(sel)).visibility;
const before = [shown('.stack > a.result'), shown('.stack > a.golden')];
const images = Array.from(row.querySelectorAll('.images > figure')).map(box);
const stats = box(row.querySelector('.stats'));
row.querySelector('input[type=checkbox]').click();
const after = [shown('.stack > a.result'), shown('.stack > a.golden')];
const layout = JSON.stringify({scroll: document.documentElement.scrollWidth, images, stats,
  before, after, viewport: !!document.querySelector('meta[name=viewport]'), width: innerWidth,
  links: Array.from(row.querySelectorAll('.images a')).map(a => a.getAttribute('href'))});
if (parent !== window) parent.postMessage(layout, '*'); else document.title = layout;
</script>"""

# Headless Chromium lays out no window narrower than 500 px: a phone's width is an iframe of
# that width (its own viewport, so the page's media queries see 390 px).
FRAME = """<!DOCTYPE html><html><head><title>-</title></head><body style="margin: 0">
<iframe src="{src}" style="border: 0; width: {width}px; height: 3000px"></iframe>
<script>addEventListener('message', e => {{ document.title = e.data; }});</script></body></html>"""


def chromium(d, url, width, extra):
    p = subprocess.run(
        ["/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--force-device-scale-factor=1", "--hide-scrollbars",
         "--user-data-dir=" + os.path.join(d, f"profile-{width}-{len(extra)}"),
         f"--window-size={width},1000", *extra, url],
        capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, f"chromium: {p.returncode} {p.stderr[-2000:]}")
    return p.stdout


@case
def report_fits_1400_and_390_pixels():
    """The report at a desktop's 1400 px and a phone's 390 px (issue 29): no horizontal
    scrolling, the failing row's images side by side at 1400 and stacked full width at 390,
    every image a link to itself, the flip showing the golden in the result's place. The two
    screenshots are kept in the working directory (report-1400.png, report-390.png) to look at."""
    with tempfile.TemporaryDirectory() as d:
        manifest = {"defaults": {"size": "640x360"}, "figures": FIVE["figures"][:3]}
        for figure in manifest["figures"]:
            figure.pop("size", None)
        path = make_suite(d, manifest)
        manifest["figures"][2] = dict(manifest["figures"][2], set={"sequence": "ZYZ", "labels": False})
        write_manifest(d, manifest)
        report = os.path.join(d, "rotviz-report")
        expect_exit(1, path)
        index = os.path.join(report, "index.html")
        html = open(index, encoding="utf-8").read()
        probe = os.path.join(report, "probe.html")
        with open(probe, "w", encoding="utf-8") as f:
            f.write(html.replace("</body>", LAYOUT_PROBE + "</body>"))
        for width in (1400, 390):
            page, probed = index, probe
            if width < 500:
                page, probed = (os.path.join(report, f"frame-{name}.html") for name in ("index", "probe"))
                for framed, src in ((page, "index.html"), (probed, "probe.html")):
                    with open(framed, "w", encoding="utf-8") as f:
                        f.write(FRAME.format(src=src, width=width))
            shot = os.path.abspath(f"report-{width}.png")
            chromium(d, "file://" + page, max(width, 500), ["--screenshot=" + shot])
            check(os.path.exists(shot), f"no screenshot {shot}")
            if width < 500:
                from PIL import Image
                Image.open(shot).crop((0, 0, width, 1000)).save(shot)
            print(f"screenshot at {width} px: {shot}")
            dom = chromium(d, "file://" + probed, max(width, 500),
                           ["--dump-dom", "--virtual-time-budget=10000"])
            title = re.search(r"<title>(.*?)</title>", dom, re.S)
            check(title is not None, "no title in the dumped DOM")
            layout = json.loads(title.group(1).replace("&amp;", "&").replace("&quot;", '"'))
            check(layout["viewport"], "no viewport meta tag")
            check(layout["width"] == width, f"laid out {layout['width']} px wide, not {width}")
            check(layout["scroll"] <= width, f"at {width} px the page is {layout['scroll']} px wide")
            images, stats = layout["images"], layout["stats"]
            check(len(images) == 3, f"{len(images)} images in the failing row")
            check(stats[0] + stats[2] <= width, f"at {width} px the statistics end at "
                                                f"{stats[0] + stats[2]}")
            if width == 1400:
                check(len({round(y) for _, y, _, _ in images}) == 1, f"not in one row: {images}")
                check(all(w >= 200 for _, _, w, _ in images), f"images too small: {images}")
            else:
                ys = [y for _, y, _, _ in images]
                check(ys == sorted(ys) and len(set(ys)) == 3, f"not stacked: {images}")
                check(all(w >= 0.8 * (width - 20) for _, _, w, _ in images), f"not full width: {images}")
            check(layout["before"] == ["visible", "hidden"] and layout["after"] == ["hidden", "visible"],
                  f"the flip: before {layout['before']}, after {layout['after']}")
            name = manifest["figures"][2]["name"]
            for kind in ("golden", "result", "diff"):
                check(f"figures/{name}.{kind}.png" in layout["links"],
                      f"no link to figures/{name}.{kind}.png: {layout['links']}")


@case
def corrupt_golden_is_reported_as_corrupt():
    with tempfile.TemporaryDirectory() as d:
        manifest = {"defaults": {"size": SIZE}, "figures": FIVE["figures"][:1]}
        path = make_suite(d, manifest)
        golden = os.path.join(d, manifest["figures"][0].get("golden", "goldens/" +
                                                            manifest["figures"][0]["name"] + ".png"))
        with open(golden, "rb") as f:
            data = f.read()
        with open(golden, "wb") as f:
            f.write(data[:len(data) // 2])  # truncated
        out, _ = expect_exit(1, path)
        name = manifest["figures"][0]["name"]
        check("is corrupt" in out and f"--update --only {name}" in out, "the line:\n" + out)
        html = open(os.path.join(d, "rotviz-report", "index.html"), encoding="utf-8").read()
        check("corrupt golden" in html and "no golden" not in html, "the report's golden cell")
        check(f"--update --only {name}" in html, "the report's hint")


# --- The JSON Schema ------------------------------------------------------------------------

@case
def schema_accepts_the_manifests_and_rejects_bad_ones():
    import jsonschema
    with open(os.path.join(SOURCE(), "docs", "test-manifest.schema.json")) as f:
        schema = json.load(f)
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    with open(os.path.join(SOURCE(), "tests", "figures.json")) as f:
        good = [json.load(f), FIVE, {"figures": [{"name": "x", "scene": "a.json", "frames": "0:10:2"}]}]
    for m in good:
        errors = list(validator.iter_errors(m))
        check(not errors, f"valid manifest rejected: {[e.message for e in errors]}")
    bad = [{"figures": []}, {"figures": [{"name": "x"}]}, {"figures": [{"name": "x", "scene": "s", "colour": 1}]},
           {"figures": [{"name": ".x", "scene": "s"}]}, {"figures": [{"name": "x", "scene": "s", "size": "big"}]},
           {"figures": [{"name": "x", "scene": "s", "golden": "a.jpg"}]}, {"defaults": {"golden": "a.png"}, "figures": []}]
    for m in bad:
        check(list(validator.iter_errors(m)), f"bad manifest accepted: {m}")


# --- Dogfooding: the project's goldens ------------------------------------------------------

@case
def project_goldens():
    manifest = os.path.join(SOURCE(), "tests", "figures.json")
    with open(manifest) as f:
        m = json.load(f)
    names = {f["name"] for f in m["figures"]}
    out, _ = cli_test.expect_ok("list")
    for preset in (line.split()[0] for line in out.splitlines() if line.strip()):
        check("still_" + preset in names, f"no still figure of preset {preset} in tests/figures.json")
    goldens = {os.path.normpath(f.get("golden", "goldens/" + f["name"] + ".png")) for f in m["figures"]}
    on_disk = {os.path.join("goldens", n) for n in os.listdir(os.path.join(SOURCE(), "tests", "goldens"))
               if n.endswith(".png")}
    check(on_disk == goldens, f"goldens without figures: {sorted(on_disk - goldens)}; "
          f"figures without goldens: {sorted(goldens - on_disk)}")
    report = os.path.join(os.getcwd(), "test-output", "figures-report")
    code, out, err = test(manifest, "-j", "2", "--report", report, timeout=600)
    check(code == 0, describe(("test", manifest), code, out, err) +
          f"\nlook at {report}/index.html; regenerate on purpose with "
          f"`build/rotviz test tests/figures.json --update` and look at every golden")


def SOURCE():
    return cli_test.SOURCE


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
