"""rotviz: figures of 3D rotations, and the rotation math behind them, for NumPy.

The compiled module ``rotviz._rotviz`` is the C++ library the ``rotviz`` command line is built
from; this file only adapts arguments (array shapes, scipy ``Rotation`` objects) to it.

Conventions (the same as the command line's): quaternions are [w, x, y, z] with w >= 0
(``scalar_first=False`` reads and writes scipy's [x, y, z, w]); a rotation matrix maps body to
world coordinates; Euler sequences are three letters, UPPERCASE intrinsic, lowercase extrinsic;
angles are radians.
"""
import numpy as _np

import atexit as _atexit

from ._rotviz import _close_renderer, _convert, _Figure, _row_width, _track
from ._rotviz import (Error, InputError, OutputError, RenderError, SceneError, Track, UsageError,
                      describe, diff,
                      exp, hat, load_png, log, presets, vee)

__all__ = ["Error", "Figure", "InputError", "OutputError", "RenderError", "SceneError", "Track",
           "UsageError", "convert",
           "describe", "diff", "exp", "hat", "interact", "load_png", "log", "presets", "show",
           "track", "vee"]

# The trailing shape of one rotation in each kind.
_SHAPES = {"matrix": (3, 3), "quat": (4,), "rotvec": (3,), "euler": (3,)}


def _kind_shape(kind):
    return _SHAPES["euler" if kind.startswith("euler:") else kind]


def _rows(values, from_):
    """values as an (N, width) float64 array, and whether it was a single rotation."""
    if from_ == "axis-angle":
        if not (isinstance(values, tuple) and len(values) == 2):
            raise InputError('from_="axis-angle" takes a pair (axes, angles): axes of shape '
                             "(N, 3) or (3,), angles of shape (N,) or ()")
        axes = _np.asarray(values[0], dtype=float)
        angles = _np.asarray(values[1], dtype=float)
        if axes.shape[-1:] != (3,) or axes.shape[:-1] != angles.shape:
            raise InputError(f'from_="axis-angle": axes of shape {axes.shape} and angles of shape '
                             f"{angles.shape} do not match; give (N, 3) and (N,)")
        single = angles.ndim == 0
        return _np.column_stack((axes.reshape(-1, 3), angles.reshape(-1))), single
    if hasattr(values, "as_quat") and hasattr(values, "as_matrix"):
        raise InputError("a scipy Rotation is read with from_=None (the default)")
    _row_width(from_)  # an unknown kind raises InputError naming the valid ones
    shape = _kind_shape(from_)
    a = _np.asarray(values, dtype=float)
    if a.shape[a.ndim - len(shape):] != shape or a.ndim not in (len(shape), len(shape) + 1):
        want = "(N, " + ", ".join(map(str, shape)) + ") or " + str(shape)
        raise InputError(f'from_="{from_}" needs an array of shape {want}, got {a.shape}')
    return a.reshape(-1, int(_np.prod(shape))), a.ndim == len(shape)


def convert(values, from_=None, to="quat", *, scalar_first=True, project=False):
    """Converts rotations between the kinds of ``rotviz convert``, vectorised.

    values: one rotation or N of them, as NumPy arrays (any float or int dtype, any memory order):
      ``"quat"`` (N, 4), ``"matrix"`` (N, 3, 3), ``"rotvec"`` (N, 3), ``"euler:ZYZ"`` (N, 3)
      (any of the 24 sequences), ``"axis-angle"`` a pair (axes (N, 3), angles (N,)); or a scipy
      ``Rotation`` (read through its public ``as_quat``; leave ``from_`` out).
    to: one kind, or a list of kinds (then a dict by kind). A single rotation (shape (4,),
      (3, 3), ...) gives single results.
    scalar_first: quaternions as [w, x, y, z] (rotviz) or, when False, [x, y, z, w] (scipy).
    project: a matrix that is no rotation becomes the nearest one instead of an error.

    The numbers are those of ``rotviz convert --to``: canonical quaternions (w >= 0), rotation
    vectors of norm <= pi, axis-angle with the angle in [0, pi] (axis [0, 0, 0] at angle 0),
    canonical Euler angles. Raises InputError "rotation I: ..." for the first row that is no
    rotation. The GIL is released while the rows are converted.
    """
    read_scalar_first = scalar_first
    if from_ is None:
        if not (hasattr(values, "as_quat") and hasattr(values, "single")):
            raise InputError("from_ is needed unless values is a scipy Rotation; give one of "
                             "quat, matrix, rotvec, axis-angle, euler:SEQ")
        single = bool(values.single)
        values, from_, read_scalar_first = values.as_quat(), "quat", False
        rows, _ = _rows(values, from_)
    else:
        rows, single = _rows(values, from_)
    kinds = [to] if isinstance(to, str) else list(to)
    arrays = _convert(rows, from_, kinds, read_scalar_first, scalar_first, project)
    results = {kind: _shape_out(out, kind, single) for kind, out in zip(kinds, arrays)}
    return results[to] if isinstance(to, str) else results


def _shape_out(out, kind, single):
    if kind == "axis-angle":
        axes, angles = out[:, :3], out[:, 3]
        return (axes[0], float(angles[0])) if single else (axes, angles)
    shaped = out.reshape((-1,) + _kind_shape(kind))
    return shaped[0] if single else shaped


def track(times, rotations, kind=None, *, scalar_first=True, strict=False, name="track"):
    """Timed rotations from NumPy arrays, for a scene's data track (``Figure(..., data=...)`` or
    ``tracks=``): read as a recorded log is read (docs/recorded-orientations.md).

    times: N times in seconds, increasing (any origin: the first sample is the track's time 0; a
      repeated time is dropped with a warning, an error when ``strict``).
    rotations: ``(N, 3, 3)`` rotation matrices (body to world), ``(N, 3)`` rotation vectors
      (radians), ``(N, 4)`` quaternions with ``kind="quat"`` (the order is named: [w, x, y, z], or
      [x, y, z, w] with ``scalar_first=False``), ``(N, 3)`` Euler angles with
      ``kind="euler:ZYX"`` (any of the 24 sequences, radians), or a scipy ``Rotation`` of N.
    kind: "quat", "matrix", "rotvec" or "euler:SEQ"; for matrices and rotation vectors it may be
      left out (told by the shape), for quaternions and Euler angles it must be given.
    name: the name its messages give it ("imu, index 7: time goes backwards ...").

    Each row is checked as a log's row is: values finite, quaternions of norm within 1e-2 of 1
    (then normalized), matrices within 1e-4 of a rotation with det > 0 (then the nearest one);
    signs are made continuous so that q and -q in neighbouring rows are no jump. Raises
    SceneError naming the first bad sample. Returns a ``Track``.
    """
    t = _np.asarray(times, dtype=float)
    if hasattr(rotations, "as_quat") and hasattr(rotations, "as_matrix"):
        if kind is not None:
            raise InputError("track: a scipy Rotation tells its own kind; leave kind= out")
        xyzw = _np.asarray(rotations.as_quat(), dtype=float).reshape(-1, 4)
        rows, kind = xyzw[:, [3, 0, 1, 2]], "quat"
    else:
        r = _np.asarray(rotations, dtype=float)
        if kind is None:
            if r.ndim == 3 and r.shape[1:] == (3, 3):
                kind = "matrix"
            elif r.ndim == 2 and r.shape[1] == 3:
                kind = "rotvec"
            elif r.ndim == 2 and r.shape[1] == 4:
                raise InputError("track: an (N, 4) array is quaternions in an order to name: "
                                 'kind="quat" reads [w, x, y, z]; add scalar_first=False for '
                                 "[x, y, z, w] (scipy's)")
            else:
                raise InputError(f"track: rotations of shape {r.shape} are none of (N, 3, 3) "
                                 "matrices, (N, 3) rotation vectors, (N, 4) quaternions "
                                 '(kind="quat"), (N, 3) Euler angles (kind="euler:SEQ")')
        want = {"matrix": (3, 3), "quat": (4,), "rotvec": (3,)}.get(
            "euler" if kind.startswith("euler:") else kind, None)
        if want is None and not kind.startswith("euler:"):
            raise InputError(f'track: kind "{kind}" is none of quat, matrix, rotvec, euler:SEQ')
        want = want or (3,)
        if r.ndim != 1 + len(want) or r.shape[1:] != want:
            raise InputError(f'track: kind="{kind}" needs an array of shape (N, '
                             + ", ".join(map(str, want)) + f"), got {r.shape}")
        if kind == "quat" and not scalar_first:
            r = r[:, [3, 0, 1, 2]]
        if kind.startswith("euler:"):
            r, kind = convert(r, from_=kind, to="quat"), "quat"
        rows = r.reshape(len(r), {"quat": 4, "matrix": 9, "rotvec": 3}[kind])
    if t.ndim != 1 or len(t) != len(rows):
        raise InputError(f"track: {len(rows)} rotations need {len(rows)} times, an array of shape "
                         f"({len(rows)},); got times of shape {t.shape}")
    return _track(str(name), t, rows, kind, bool(strict))


# Figure.changed without frame=: the copy keeps the figure's frame.
_KEEP = object()

# The one GL context of the process goes before the interpreter does.
_atexit.register(_close_renderer)


class Figure:
    """A figure: a scene, its parameter values, a frame and a size; what `rotviz render` makes.

    scene: a preset's name (``rotviz.presets()``), a scene file's path, or a dict in the scene
      format (docs/scene-format.md).
    frame: the frame to show (default: the scene's still figure); or ``time=`` (seconds, the
      nearest frame: round(time * fps)) or ``t=`` (0..1 over the timeline, the nearest frame), one
      of the three.
    size: (width, height) in pixels (default (1280, 720)).
    transparent: a transparent background (PNG and video).
    supersample: render K times larger with MSAA and filter down (1..4).
    latex_width: for ``save(..., latex=True)``, the figure's width in the document ("12cm",
      "0.5\\linewidth"; default \\linewidth).
    data: a ``Track`` (``rotviz.track(times, rotations)``) or a log file's path that every data
      track of the scene reads instead of its own, as ``rotviz render SCENE --data FILE`` does:
      ``Figure("trajectory", data=rotviz.track(t, R))`` draws your rotations.
    tracks: {name: Track} for a scene whose data tracks name arrays, ``"data": {"array": name}``
      (docs/python.md).
    **parameters: the scene's parameters (``rotviz.describe(scene)``), checked as ``--set``
      checks them: numbers (angles in radians), True/False, 3-sequences, choices as strings; a
      string is read as ``--set`` reads it ("90*deg").

    Every figure of the process is drawn with one GL context, made on first use; figures from
    several threads take turns; a forked child makes its own.
    """

    def __init__(self, scene, *, frame=None, time=None, t=None, size=(1280, 720),
                 transparent=False, supersample=1, latex_width="", data=None, tracks=None,
                 **parameters):
        width, height = size
        self._figure = _Figure(scene, frame, time, t, (int(width), int(height)),
                               bool(transparent), int(supersample), latex_width, data,
                               dict(tracks or {}), parameters)

    @property
    def name(self):
        """The scene's name."""
        return self._figure.name

    @property
    def frames(self):
        """How many frames the scene's timeline has at these parameter values."""
        return self._figure.frames

    @property
    def frame(self):
        """The frame this figure shows."""
        return self._figure.frame

    @property
    def size(self):
        """(width, height) in pixels."""
        return self._figure.size

    def parameters(self):
        """The parameter values, as ``rotviz describe`` prints them."""
        return self._figure.parameters()

    def render(self):
        """The figure as an H×W×4 uint8 array (straight alpha, row 0 at the top)."""
        return self._figure.render()

    def save(self, path, *, latex=False):
        """Writes the figure to ``path``: .png (recorded, so ``rotviz render --from-png`` makes it
        again), .svg or .pdf; with ``latex=True`` a .pdf without text and its LaTeX overlay
        ``path + "_tex"``. Files are written atomically."""
        self._figure.save(path, latex)

    def animate(self, path, *, frames=None, fps=None, progress=None):
        """Renders the frames (default: all; or ``frames=(begin, end)``, end excluded) into a video
        (``path`` ending in .mp4, .gif or .webm; ffmpeg) or into a folder of PNGs ``path`` (each
        frame recorded). ``fps``: the video's frame rate (default: the scene's). ``progress``: a
        callable called after each frame. Ctrl-C stops it (KeyboardInterrupt): the PNG frames
        written stay complete, a video is not written. Returns the number of frames rendered."""
        return self._figure.animate(path, frames, fps, progress)

    def changed(self, *, frame=_KEEP, **parameters):
        """A copy of this figure with some parameters set anew (checked as the constructor
        checks them) and, when given, another frame (None: the still)."""
        copy = Figure.__new__(Figure)
        keep = frame is _KEEP
        copy._figure = self._figure.changed(None if keep else frame, keep, parameters)
        return copy

    def describe(self):
        """The scene's name, title, description and parameters as ``rotviz.describe`` gives them,
        each parameter also with the ``"value"`` this figure gives it."""
        return self._figure.describe()

    def svg(self):
        """The figure as SVG, an object that Jupyter shows as vector graphics (``_repr_svg_``);
        its ``data`` are the bytes ``save("x.svg")`` writes. A figure itself shows as PNG."""
        from . import notebook
        return notebook.svg(self)

    def video(self, *, frames=None, fps=None, format="mp4"):
        """The animation (all frames, or ``frames=(begin, end)``, end excluded) as an object that
        Jupyter shows inline as an HTML5 ``<video>``: the MP4 (H.264; ``format="webm"``: VP9)
        embedded as base64, with this figure's still as its poster and fallback image. Its
        ``data`` are the video's bytes, ``save(path)`` writes them. Refused beyond 20 MiB."""
        from . import notebook
        return notebook.video(self, frames, fps, format)

    def _repr_png_(self):
        from . import notebook
        return notebook.png_bytes(self)

    def __repr__(self):
        w, h = self.size
        return f"<rotviz.Figure {self.name!r} frame {self.frame} of {self.frames}, {w}x{h}>"


def show(scene, *, video=False, vector=False, frames=None, size=(640, 360), **arguments):
    """A quick look in Jupyter: ``rotviz.show("euler-gimbal", distance=0)`` shows the figure
    ``Figure(scene, size=size, **arguments)`` (or a Figure given as ``scene``) as PNG; with
    ``vector=True`` as SVG; with ``video=True`` its animation (``frames``) as an inline video.
    Outside IPython it writes the file to a temporary folder and prints its path."""
    from . import notebook
    notebook.show(scene, video=video, vector=vector, frames=frames, size=size, **arguments)


def interact(scene, *, controls=None, size=(480, 270), continuous=True, **arguments):
    """Sliders in Jupyter: a panel of widgets (ipywidgets) for the scene's parameters (or those
    named in ``controls``; ``rotviz.describe`` gives their ranges) and its frame, over the
    figure's image. Each change renders the figure off-screen in this process and replaces the
    image. ``scene``: a preset's name, a path, a dict (then ``size`` and ``arguments`` as
    Figure's) or a Figure. ``continuous``: render while a slider is dragged (else on release).
    Returns a ``rotviz.notebook.Interactive`` (``controls``, ``image``, ``figure``); without
    ipywidgets, prints one line saying so and returns the still Figure."""
    from . import notebook
    return notebook.interact(scene, controls=controls, size=size, continuous=continuous,
                             **arguments)
