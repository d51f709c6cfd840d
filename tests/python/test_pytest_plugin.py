"""rotviz.pytest, the pytest plugin, run through pytest's own `pytester` (issue 27, item 3): a
passing suite, a failing figure with its numbers and images, a missing golden, and an update that
writes the missing and failing goldens and leaves the passing ones' bytes and times alone.

The goldens here are made by rotviz.Figure.save (the pixels `rotviz render` writes), never by the
plugin under test; the expected numbers come from rotviz.diff, never from the plugin's output."""
import os
import re

import numpy as np
import pytest

import rotviz
from rotviz import _rotviz

SIZE = (160, 90)
PLUGIN = ("-p", "rotviz.pytest", "-p", "no:cacheprovider")

# The suite under test: a figure and an array, each checked against its golden.
SUITE = '''
import rotviz

SIZE = {size}

def test_still(rotviz_golden):
    rotviz_golden.check(rotviz.Figure("rotating-frame", size=SIZE), "still")

def test_moved(rotviz_golden):
    rotviz_golden.check(rotviz.Figure("rotating-frame", size=SIZE, frame=30), "moved")

def test_array(rotviz_golden):
    rotviz_golden.check(rotviz.Figure("euler-gimbal", size=SIZE, first=0.3).render(), "array")
'''.format(size=SIZE)


def figure(name="rotating-frame", **kw):
    return rotviz.Figure(name, size=SIZE, **kw)


def make_goldens(folder, **figures):
    """goldens named by keyword, each written by Figure.save."""
    os.makedirs(folder, exist_ok=True)
    for name, fig in figures.items():
        fig.save(os.path.join(folder, f"{name}.png"))


def stamp(path):
    st = os.stat(path)
    with open(path, "rb") as f:
        return f.read(), st.st_mtime_ns, st.st_ino


def test_a_passing_suite_writes_the_report_and_records_the_renderer(pytester):
    pytester.makepyfile(test_figures=SUITE)
    # test_moved's golden is its own frame here; the array's is the same figure saved.
    make_goldens(pytester.path / "refs", still=figure(), moved=figure(frame=30),
                 array=figure("euler-gimbal", first=0.3))
    results = pytester.path / "out"
    run = pytester.runpytest(*PLUGIN, "--rotviz-goldens", "refs", "--rotviz-results", str(results))
    run.assert_outcomes(passed=3)
    renderer, version = _rotviz._renderer_identity()
    run.stdout.fnmatch_lines([f"rotviz: 3 figures, 3 passed, 0 failed; renderer {renderer}, "
                              f"{version}; report: {results / 'index.html'}"])
    html = (results / "index.html").read_text()
    # rotviz test's report: its heading, filter and rows, with this run's renderer.
    assert f"Renderer: {renderer}, {version}." in html and "Failures only" in html
    assert html.count('class="row pass"') == 3 and "test_figures.py::test_still" in html
    assert "scene rotating-frame, frame 30, 160x90" in html and "scene (array), 160x90" in html
    for name in ("still", "moved", "array"):
        result = rotviz.load_png(str(results / "figures" / f"{name}.result.png"))
        golden = pytester.path / "refs" / f"{name}.png"
        np.testing.assert_array_equal(result, rotviz.load_png(str(golden)))
        assert (results / "figures" / f"{name}.golden.png").read_bytes() == golden.read_bytes()
        assert not (results / "figures" / f"{name}.diff.png").exists()  # identical: no diff


def nudged(image, pixels, levels):
    """image with the red channel of the first `pixels` pixels of row 10 moved by `levels`."""
    out = image.copy()
    red = out[10, :pixels, 0].astype(int)
    out[10, :pixels, 0] = np.where(red < 128, red + levels, red - levels)
    return out


def test_the_rule_is_rotviz_diffs_within_and_beyond_tolerance(pytester):
    """One pixel 4 levels off (1/14400 of the pixels, within 1e-4) passes by tier 2; three fail;
    the plugin agrees with rotviz.diff on both."""
    make_goldens(pytester.path / "goldens", near=figure(), far=figure())
    pytester.makepyfile(test_rule=f"""
import rotviz
from test_pytest_plugin import nudged

def golden():
    return rotviz.load_png("goldens/near.png")

def test_near(rotviz_golden):
    assert rotviz_golden.check(nudged(golden(), 1, 4), "near").verdict == "within tolerance"

def test_far(rotviz_golden):
    rotviz_golden.check(nudged(golden(), 3, 4), "far")
""")
    base = figure().render()
    assert rotviz.diff(nudged(base, 1, 4), base)["passed"]
    assert not rotviz.diff(nudged(base, 3, 4), base)["passed"]
    run = pytester.runpytest(*PLUGIN)
    run.assert_outcomes(passed=1, failed=1)
    run.stdout.fnmatch_lines(["*rotviz_golden 'far': largest difference 4, 3 pixels (0.021%) "
                              "beyond 3 levels (at most 0.010% allowed), RMS *"])


def test_a_failing_figure_gives_its_numbers_and_images(pytester):
    pytester.makepyfile(test_figures=SUITE)
    make_goldens(pytester.path / "goldens", still=figure(), moved=figure(frame=0),
                 array=figure("euler-gimbal", first=0.3))
    results = pytester.path / "results"
    run = pytester.runpytest(*PLUGIN, "--rotviz-results", str(results))
    run.assert_outcomes(passed=2, failed=1)
    actual = figure(frame=30).render()
    expected = rotviz.load_png(str(pytester.path / "goldens" / "moved.png"))
    d = rotviz.diff(actual, expected)
    assert not d["passed"]
    figures = results / "figures"
    run.stdout.fnmatch_lines([
        f"*AssertionError: rotviz_golden 'moved': largest difference {d['largest']}, "
        f"{d['beyond']} pixels ({100 * d['fraction']:.3f}%) beyond 3 levels (at most 0.010% "
        f"allowed), RMS {d['rms']:.2f}",
        f"*  result: {figures / 'moved.result.png'}",
        f"*  golden: {figures / 'moved.golden.png'}",
        f"*  difference x10: {figures / 'moved.diff.png'}",
        "*  renderer: llvmpipe*",
        f"*  report (at the end of the run): {results / 'index.html'}",
        "rotviz: 3 figures, 2 passed, 1 failed; renderer *",
    ])
    np.testing.assert_array_equal(rotviz.load_png(str(figures / "moved.result.png")), actual)
    np.testing.assert_array_equal(rotviz.load_png(str(figures / "moved.golden.png")), expected)
    diff = rotviz.load_png(str(figures / "moved.diff.png")).astype(int)
    assert diff.shape == actual.shape and (diff[..., 3] == 255).all()
    # Difference x10 of the pixels composited over grey: zero exactly where they agree.
    changed = (actual != expected).any(axis=2)
    assert ((diff[..., :3].max(axis=2) > 0) <= changed).all() and diff[..., :3].max() == 255
    html = (results / "index.html").read_text()
    assert html.index('id="figure-moved"') < html.index('id="figure-still"')  # failures first
    assert 'class="row fail" id="figure-moved"' in html and "figures/moved.diff.png" in html


def test_a_missing_golden_fails_and_says_how_to_make_it(pytester):
    pytester.makepyfile(test_figures=SUITE)
    make_goldens(pytester.path / "goldens", still=figure(), moved=figure(frame=30))
    run = pytester.runpytest(*PLUGIN, "-k", "array")
    run.assert_outcomes(failed=1, deselected=2)
    run.stdout.fnmatch_lines([
        "*AssertionError: rotviz_golden 'array': no golden goldens/array.png; create it with "
        "`pytest --rotviz-update` and look at it before committing it",
        "*  result: *rotviz-results/figures/array.result.png"])
    assert sorted(os.listdir(pytester.path / "goldens")) == ["moved.png", "still.png"]


def test_update_writes_missing_and_failing_goldens_and_never_touches_passing_ones(pytester):
    pytester.makepyfile(test_figures=SUITE)
    goldens = pytester.path / "goldens"
    make_goldens(goldens, still=figure(), moved=figure(frame=0))
    # An old time: a golden rewritten, even with the same bytes, would get a new one.
    os.utime(goldens / "still.png", ns=(1_000_000_000_000_000_000, 1_000_000_000_000_000_000))
    before = stamp(goldens / "still.png")
    old_moved = (goldens / "moved.png").read_bytes()
    run = pytester.runpytest(*PLUGIN, "--rotviz-update")
    run.assert_outcomes(passed=3)
    run.stdout.fnmatch_lines([
        "UPDATED moved: wrote goldens/moved.png (beyond tolerance: largest difference *)",
        "UPDATED array: wrote goldens/array.png (it was missing)",
        "rotviz: 3 figures, 1 passed, 0 failed, 2 goldens written; renderer *",
        "look at every golden written (the report shows them) before committing it"])
    assert "UPDATED still" not in run.stdout.str()
    assert stamp(goldens / "still.png") == before
    assert (goldens / "moved.png").read_bytes() != old_moved
    np.testing.assert_array_equal(rotviz.load_png(str(goldens / "moved.png")),
                                  figure(frame=30).render())
    np.testing.assert_array_equal(rotviz.load_png(str(goldens / "array.png")),
                                  figure("euler-gimbal", first=0.3).render())
    assert sorted(os.listdir(goldens)) == ["array.png", "moved.png", "still.png"]  # no temp files
    # The goldens written pass from now on, and nothing is written again.
    after = {n: stamp(goldens / n) for n in os.listdir(goldens)}
    pytester.runpytest(*PLUGIN, "--rotviz-update").assert_outcomes(passed=3)
    assert {n: stamp(goldens / n) for n in os.listdir(goldens)} == after


def test_bad_arguments_are_refused_before_anything_is_written(pytester):
    pytester.makepyfile(test_arguments='''
import numpy as np
import pytest
import rotviz

def test_bad(rotviz_golden):
    image = np.zeros((4, 4, 4), np.uint8)
    with pytest.raises(ValueError, match=r"the name: '../escape' is not allowed \\(1 to 64 of"):
        rotviz_golden.check(image, "../escape")
    with pytest.raises(TypeError, match=r"H×W×4 uint8 array \\(RGBA\\), got float64"):
        rotviz_golden.check(np.zeros((4, 4, 4)), "floats")
    with pytest.raises(TypeError, match="give a rotviz.Figure or an H×W×4 uint8 array, not str"):
        rotviz_golden.check("rotating-frame", "string")
    with pytest.raises(ValueError, match="max_channel must be 0 to 255"):
        rotviz_golden.check(image, "tolerance", max_channel=256)

def test_twice(rotviz_golden):
    image = np.zeros((4, 4, 4), np.uint8)
    with pytest.raises(AssertionError):
        rotviz_golden.check(image, "once")
    with pytest.raises(ValueError, match="'once' is already checked by test_arguments.py::test_twice"):
        rotviz_golden.check(image, "once")
''')
    # Even with --rotviz-update, a refused check writes no golden.
    pytester.runpytest(*PLUGIN, "--rotviz-update", "-k", "test_bad").assert_outcomes(
        passed=1, deselected=1)
    assert not (pytester.path / "goldens").exists() and not (pytester.path / "escape.png").exists()
    pytester.runpytest(*PLUGIN, "-k", "test_twice").assert_outcomes(passed=1, deselected=1)
    assert not (pytester.path / "goldens").exists()


def test_paths_with_control_characters_are_printed_escaped(pytester):
    """A goldens folder named with an escape sequence: every message shows it as \\x1b, and the
    terminal never receives the byte (scene::printable_text, as the command line prints)."""
    pytester.makepyfile(test_figures=SUITE)
    run = pytester.runpytest(*PLUGIN, "-k", "still", "--rotviz-goldens", "gold\x1b[31mens")
    run.assert_outcomes(failed=1, deselected=2)
    assert "\x1b" not in run.stdout.str()
    run.stdout.fnmatch_lines(["*AssertionError: rotviz_golden 'still': no golden "
                              "gold\\x1b[[]31mens/still.png; create it with*"])
    run = pytester.runpytest(*PLUGIN, "-k", "still", "--rotviz-goldens", "gold\x1b[31mens",
                             "--rotviz-update")
    run.assert_outcomes(passed=1, deselected=2)
    assert "\x1b" not in run.stdout.str()
    run.stdout.fnmatch_lines(["UPDATED still: wrote gold\\x1b[[]31mens/still.png (it was missing)"])
    assert (pytester.path / "gold\x1b[31mens" / "still.png").is_file()
