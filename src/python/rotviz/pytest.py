"""rotviz.pytest: image-regression tests of rotviz figures in a project's own pytest suite.

Enable it with ``pytest -p rotviz.pytest``, or ``pytest_plugins = ["rotviz.pytest"]`` in the
project's top conftest.py; where rotviz is installed from its Debian package, pytest loads it by
itself (a ``pytest11`` entry point). Then a test asks for the fixture ``rotviz_golden``::

    def test_gimbal_lock(rotviz_golden):
        fig = rotviz.Figure("euler-gimbal", size=(640, 360), frame=120, sequence="XYZ")
        rotviz_golden.check(fig, "gimbal-lock")

``check`` compares the figure (or an H×W×4 uint8 array) with ``GOLDENS/gimbal-lock.png`` by the
rule of ``rotviz test``, computed by the same C++ (tier 1: equal pixels; tier 2: at most
``max_fraction`` of the pixels beyond ``max_channel`` levels after compositing over grey), and
writes result, golden and difference ×10 into the results folder, where an ``index.html`` made
by ``rotviz test``'s report writer sums the run up. Options: ``--rotviz-goldens DIR`` (default:
``goldens/`` beside each test file), ``--rotviz-update`` (writes the goldens of missing and
failing figures, atomically, never a passing one), ``--rotviz-results DIR`` (default:
``rotviz-results/`` in pytest's base temporary directory). docs/pytest.md has the details.

The renderer is pinned as the project's own tests pin it (LP_NUM_THREADS=2,
LP_NATIVE_VECTOR_WIDTH=128 unless the environment sets them) before the first figure, and the
GL_RENDERER and GL_VERSION of the run are recorded in the report and in each failure.
"""
import os
import time

import pytest

# llvmpipe's code path and thread count, fixed before the process's GL context exists: the same
# figure then has the same pixels on every machine of the same Mesa (design.md, image policy).
RENDERER_PIN = {"LP_NUM_THREADS": "2", "LP_NATIVE_VECTOR_WIDTH": "128"}

_SESSION = pytest.StashKey()


def pytest_addoption(parser):
    group = parser.getgroup("rotviz", "rotviz figure tests (the rotviz_golden fixture)")
    group.addoption("--rotviz-goldens", metavar="DIR", default=None,
                    help="the folder of the golden PNGs (default: goldens/ beside each test file)")
    group.addoption("--rotviz-update", action="store_true", default=False,
                    help="write the golden of every missing or failing figure from its result "
                         "(never a passing one); look at each before committing it")
    group.addoption("--rotviz-results", metavar="DIR", default=None,
                    help="where the results, goldens and differences of the figures and the "
                         "run's index.html go (default: rotviz-results/ in pytest's base "
                         "temporary directory)")


def pytest_configure(config):
    for name, value in RENDERER_PIN.items():
        os.environ.setdefault(name, value)
    config.stash[_SESSION] = _Session(config)


class _Session:
    """The checks of one pytest run, in the order they ran, and where their files go."""

    def __init__(self, config):
        self.config = config
        self.update = config.getoption("rotviz_update")
        invoked = str(config.invocation_params.dir)
        given = config.getoption("rotviz_goldens")
        self.goldens = os.path.join(invoked, given) if given else None
        given = config.getoption("rotviz_results")
        self.results = os.path.join(invoked, given) if given else None
        self.checks = []  # the _GoldenCheck of each check, in order
        self.names = {}  # name -> node id of the check that used it
        self.renderer = None  # (GL_RENDERER, GL_VERSION), at the first check
        self.report = None  # RESULTS/index.html, once written
        self.started = time.monotonic()

    def results_dir(self, tmp_path_factory):
        if self.results is None:
            self.results = str(tmp_path_factory.getbasetemp() / "rotviz-results")
        return self.results

    def label(self, path):
        """A path as messages show it: relative to pytest's rootdir when inside it."""
        root = str(self.config.rootpath)
        rel = os.path.relpath(path, root)
        return path if rel.startswith(os.pardir) else rel


class Golden:
    """The fixture ``rotviz_golden``: ``check(figure, name)`` compares with GOLDENS/name.png."""

    def __init__(self, session, node, results):
        self._session = session
        self._node = node
        self._results = results
        self._goldens = session.goldens or os.path.join(os.path.dirname(str(node.path)),
                                                        "goldens")

    def __repr__(self):
        from rotviz import _rotviz
        label = _rotviz._printable(self._session.label(self._goldens))
        return f"<rotviz_golden: goldens in {label}>"

    def check(self, figure, name, *, max_channel=3, max_fraction=1e-4):
        """Compares ``figure`` (a ``rotviz.Figure``, rendered now, or an H×W×4 uint8 RGBA array)
        with ``GOLDENS/name.png`` by the rule of ``rotviz test``; raises AssertionError with the
        numbers and the paths of result, golden and difference ×10 when it fails (a missing
        golden fails too). With ``--rotviz-update`` a missing or failing golden is written from
        the result instead (atomically) and the check passes; a passing golden is never
        touched. ``name``: 1 to 64 of A-Z a-z 0-9 - _ ., unique in the run (it names the files).
        Returns the check (its ``status``, ``verdict``, ``statistics``, ``images``)."""
        __tracebackhide__ = True
        import numpy as np

        import rotviz
        from rotviz import _rotviz

        s = self._session
        if isinstance(figure, rotviz.Figure):
            image, described = figure.render(), figure._figure
        elif isinstance(figure, np.ndarray):
            if figure.dtype != np.uint8 or figure.ndim != 3 or figure.shape[2] != 4:
                raise TypeError("rotviz_golden.check: the image must be an H×W×4 uint8 array "
                                f"(RGBA), got {figure.dtype} of shape {figure.shape}")
            image, described = figure, None
        else:
            raise TypeError("rotviz_golden.check: give a rotviz.Figure or an H×W×4 uint8 array, "
                            f"not {type(figure).__name__}")
        if not isinstance(name, str):
            raise TypeError(f"rotviz_golden.check: the name must be a str, not "
                            f"{type(name).__name__}")
        if name in s.names:
            raise ValueError(f"rotviz_golden.check: the name {name!r} is already checked by "
                             f"{s.names[name]}; each figure of a run needs a name of its own")
        if s.renderer is None:
            s.renderer = _rotviz._renderer_identity()
        golden = os.path.join(self._goldens, f"{name}.png")
        check = _rotviz._check_golden(
            image, name, golden, s.label(golden), os.path.join(self._results, "figures"),
            s.update, max_channel, max_fraction, described, self._node.nodeid,
            str(s.config.rootpath))
        s.names[name] = self._node.nodeid
        s.checks.append(check)
        if not check.passed and not check.updated:
            images = check.images
            lines = [f"rotviz_golden {name!r}: {check.explanation}"]
            for kind, title in (("result", "result"), ("golden", "golden"),
                                ("diff", "difference x10")):
                if kind in images:
                    path = os.path.join(self._results, images[kind])
                    lines.append(f"  {title}: {_rotviz._printable(path)}")
            renderer, version = s.renderer
            lines.append(f"  renderer: {renderer}, {version}")
            report = os.path.join(self._results, "index.html")
            lines.append(f"  report (at the end of the run): {_rotviz._printable(report)}")
            raise AssertionError("\n".join(lines))
        return check


@pytest.fixture
def rotviz_golden(request, tmp_path_factory):
    """Checks rotviz figures against golden PNGs: ``rotviz_golden.check(fig_or_array, "name")``
    compares with GOLDENS/name.png by the rule of ``rotviz test`` (see rotviz.pytest)."""
    session = request.config.stash[_SESSION]
    return Golden(session, request.node, session.results_dir(tmp_path_factory))


def pytest_sessionfinish(session):
    s = session.config.stash.get(_SESSION, None)
    if s is None or not s.checks:
        return
    from rotviz import _rotviz
    renderer, version = s.renderer
    s.report = _rotviz._printable(_rotviz._golden_report(
        s.results, f"pytest: {session.config.rootpath}", s.checks, renderer,
        version, time.monotonic() - s.started))


def pytest_terminal_summary(terminalreporter, config):
    s = config.stash.get(_SESSION, None)
    if s is None or not s.checks:
        return
    from rotviz import _rotviz
    write = terminalreporter.write_line
    counts = {}
    for check in s.checks:
        counts[check.status] = counts.get(check.status, 0) + 1
        if check.updated:
            why = ("it was missing" if check.verdict == "missing golden"
                   else f"{check.verdict}: {check.explanation}")
            write(f"UPDATED {check.name}: wrote {_rotviz._printable(check.golden)} ({why})")
    n = len(s.checks)
    line = (f"rotviz: {n} figure{'s' if n != 1 else ''}, {counts.get('pass', 0)} passed, "
            f"{counts.get('fail', 0)} failed")
    if counts.get("updated"):
        n = counts["updated"]
        line += f", {n} golden{'s' if n != 1 else ''} written"
    renderer, version = s.renderer
    write(f"{line}; renderer {renderer}, {version}; report: {s.report}")
    if counts.get("updated"):
        write("look at every golden written (the report shows them) before committing it")
