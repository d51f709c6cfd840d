"""rotviz in Jupyter: figures inline, vector figures, animations as HTML5 video, sliders.

Imported on first use by ``Figure.svg``, ``Figure.video``, ``rotviz.show`` and
``rotviz.interact`` (``import rotviz`` does not import IPython or ipywidgets). Everything is
rendered off-screen in the kernel's process, with the process's one GL context, as ``Figure``
renders; the browser only shows the PNG, SVG or MP4 bytes it is sent (docs/notebooks.md).
"""
import base64
import html
import math
import os
import tempfile

# A video embedded in a notebook lives in the notebook file, base64-encoded (4/3 of its bytes).
# Beyond this size a notebook gets slow to open and save; matplotlib's animation.embed_limit is
# the same 20 MB.
EMBED_LIMIT = 20 * 1024 * 1024

# The parameters every scene has besides its own: the camera's and the text switches. Sliders are
# made for the scene's own parameters unless these are asked for by name.
_TEXT_SWITCHES = ("labels", "title", "readout")


def _file_bytes(write, suffix):
    """The bytes that write(path) writes to a temporary file ending in suffix."""
    with tempfile.TemporaryDirectory(prefix="rotviz-") as folder:
        path = os.path.join(folder, "figure" + suffix)
        write(path)
        with open(path, "rb") as f:
            return f.read()


def png_bytes(figure):
    """The figure as PNG bytes, recorded as ``Figure.save`` records it."""
    return _file_bytes(figure.save, ".png")


def _data_url(mime, data):
    return f"data:{mime};base64," + base64.b64encode(data).decode("ascii")


class SVG:
    """A figure as SVG (``Figure.svg()``): shown as vector graphics in Jupyter.

    Its outputs are the SVG itself (``_repr_svg_``, image/svg+xml) and an ``<img>`` holding it as
    a data URL (``_repr_html_``, text/html), which frontends show first. The ``<img>`` is what
    survives nbconvert 6.5's HTML export (Debian 12's), which passes every image/svg+xml output
    through an HTML cleaner that strips the SVG's elements and leaves a blank area
    (jupyter/nbconvert#1849).

    ``data`` holds the bytes ``Figure.save("x.svg")`` writes; ``save(path)`` writes them.
    """

    def __init__(self, data, size):
        self.data, self.size = data, size

    def _repr_svg_(self):
        # From the <svg> element on, as IPython.display.SVG gives it: an XML declaration inside
        # HTML is refused by nbconvert's HTML export (lxml: "Unicode strings with encoding
        # declaration are not supported").
        text = self.data.decode("utf-8")
        return text[text.index("<svg"):]

    def _repr_html_(self):
        width, height = self.size
        return (f'<img width="{width}" height="{height}" alt="a rotviz figure (SVG)" '
                f'src="{_data_url("image/svg+xml", self.data)}">')

    def save(self, path):
        """Writes the SVG to path (atomically: a temporary file renamed into place)."""
        _write_atomically(path, self.data)

    def __repr__(self):
        return f"<rotviz.notebook.SVG, {len(self.data)} bytes>"


class Video:
    """An animation (``Figure.video()``): shown in Jupyter as an HTML5 ``<video>`` with the MP4
    (H.264, yuv420p) embedded as base64, looping, with the figure's still as its poster and as
    the fallback image (``_repr_png_``: what a renderer without HTML or video shows, such as
    nbconvert's PDF export).

    ``data`` holds the MP4's bytes, ``still`` the still's PNG; ``save(path)`` writes the MP4.
    """

    def __init__(self, data, still, size, mime="video/mp4"):
        self.data, self.still, self.size, self.mime = data, still, size, mime

    def _repr_html_(self):
        width, height = self.size
        poster = _data_url("image/png", self.still)
        return (f'<video width="{width}" height="{height}" controls autoplay loop muted '
                f'playsinline poster="{poster}">'
                f'<source type="{self.mime}" src="{_data_url(self.mime, self.data)}">'
                f'<img width="{width}" height="{height}" alt="the still of the animation" '
                f'src="{poster}"></video>')

    def _repr_png_(self):
        return self.still

    def save(self, path):
        """Writes the video to path (atomically)."""
        _write_atomically(path, self.data)

    def __repr__(self):
        width, height = self.size
        return f"<rotviz.notebook.Video {self.mime}, {width}x{height}, {len(self.data)} bytes>"


def _write_atomically(path, data):
    folder = os.path.dirname(os.path.abspath(path))
    fd, temp = tempfile.mkstemp(dir=folder, prefix=".rotviz-", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(temp, path)
    except BaseException:
        os.unlink(temp)
        raise


def svg(figure):
    """Figure.svg(): the figure as an SVG object."""
    return SVG(_file_bytes(figure.save, ".svg"), figure.size)


def video(figure, frames=None, fps=None, format="mp4"):
    """Figure.video(): the frames as a Video object (see Figure.video)."""
    mimes = {"mp4": "video/mp4", "webm": "video/webm"}
    if format not in mimes:
        raise ValueError(f"video: format={format!r} is not one of mp4, webm (a GIF is an image: "
                         "Figure.animate writes one)")
    data = _file_bytes(lambda path: figure.animate(path, frames=frames, fps=fps), "." + format)
    if len(data) > EMBED_LIMIT:
        from . import UsageError
        raise UsageError(f"video: the {format.upper()} is {len(data) / 2 ** 20:.1f} MiB, beyond "
                         f"the {EMBED_LIMIT // 2 ** 20} MiB a notebook embeds; give a smaller "
                         "size= or fewer frames=, or write it with Figure.animate(path)")
    return Video(data, png_bytes(figure), figure.size, mimes[format])


def _ipython_display():
    """IPython's display function when an IPython shell runs this process, else None."""
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:
        return None
    return display if get_ipython() is not None else None


def show(scene, *, video=False, vector=False, frames=None, size=(640, 360), **arguments):
    """A quick look: makes ``Figure(scene, size=size, **arguments)`` and shows it in the notebook.

    video: show the animation (``frames``, default all) as an inline video instead of the still.
    vector: show the still as SVG instead of PNG.
    scene may be a Figure (its size; arguments then change its parameters, as Figure.changed).
    Outside IPython (a plain script) the file is written to a new temporary folder and its path
    printed. Returns nothing (so a notebook cell shows the figure once).
    """
    from . import Figure
    if isinstance(scene, Figure):
        figure = scene.changed(**arguments) if arguments else scene
    else:
        figure = Figure(scene, size=size, **arguments)
    if video:
        shown = figure.video(frames=frames)
    elif vector:
        shown = figure.svg()
    else:
        shown = figure
    display = _ipython_display()
    if display is not None:
        display(shown)
        return
    folder = tempfile.mkdtemp(prefix="rotviz-show-")
    path = os.path.join(folder, "figure" + (".mp4" if video else ".svg" if vector else ".png"))
    if video or vector:
        shown.save(path)
    else:
        figure.save(path)
    print(f"rotviz.show: not in IPython, so the figure was written to {path}")


# --- Sliders ---------------------------------------------------------------------------------


def _default_controls(table):
    return [p["name"] for p in table if "." not in p["name"] and p["name"] not in _TEXT_SWITCHES]


def _control(widgets, p, value, continuous):
    """The widget of one parameter (a row of rotviz.describe), at value."""
    kind, name = p["type"], p["name"]
    common = dict(description=name, continuous_update=continuous)
    if kind == "boolean":
        return widgets.Checkbox(value=bool(value), description=name)
    if kind == "choice":
        return widgets.Dropdown(options=list(p["choices"]), value=value, description=name)
    if kind == "vec3":
        parts = [widgets.FloatText(value=float(x), description=f"{name}[{i}]")
                 for i, x in enumerate(value)]
        return widgets.HBox(parts)
    if kind == "angle":
        low = math.degrees(p["min"]) if p["min"] is not None else -180.0
        high = math.degrees(p["max"]) if p["max"] is not None else 180.0
        return widgets.FloatSlider(value=round(math.degrees(value), 6), min=low, max=high,
                                   step=0.5, readout_format=".1f", **dict(common,
                                   description=name + " °"))
    if kind == "integer":
        low = int(p["min"]) if p["min"] is not None else 0
        high = int(p["max"]) if p["max"] is not None else max(int(value) * 4, 10)
        if high - low > 1000:  # a slider of more steps than pixels: a bounded field instead
            return widgets.BoundedIntText(value=int(value), min=low, max=high, description=name)
        return widgets.IntSlider(value=int(value), min=low, max=high, **common)
    if p["min"] is not None and p["max"] is not None:
        step = (p["max"] - p["min"]) / 200
        return widgets.FloatSlider(value=float(value), min=p["min"], max=p["max"], step=step,
                                   readout_format=".3g", **common)
    return widgets.FloatText(value=float(value), description=name)


def _control_value(p, control):
    """The parameter's value as Figure takes it, read from its widget."""
    if p["type"] == "vec3":
        return tuple(float(c.value) for c in control.children)
    if p["type"] == "angle":
        return f"{control.value!r}*deg"  # read as --set reads it, as Figure(first="30*deg")
    return control.value


def _observe(control, callback):
    for c in getattr(control, "children", None) or (control,):
        c.observe(callback, names="value")


class _Plain:
    """A stand-in for an ipywidgets control where there are none: a value that calls its
    observers when it changes, and the other traits as plain attributes."""

    def __init__(self, value=None, **traits):
        self.__dict__.update(traits)
        self._value, self._observers = value, []

    @property
    def value(self):
        return self._value

    @value.setter
    def value(self, new):
        old, self._value = self._value, self._checked(new)
        if self._value != old:
            for callback in list(self._observers):
                callback({"name": "value", "old": old, "new": self._value, "owner": self})

    def _checked(self, new):
        options = self.__dict__.get("options")
        if options is not None and new not in options:
            raise ValueError(f"{new!r} is not one of {', '.join(map(str, options))}")
        return new

    def observe(self, callback, names="value"):
        self._observers.append(callback)


class _PlainSlider(_Plain):
    """A stand-in slider: its value kept within [min, max], as ipywidgets keeps it."""

    def __init__(self, value=None, max=None, **traits):
        self._max = max
        super().__init__(value, **traits)

    def _checked(self, new):
        return min(max(new, self.min), self._max)

    @property
    def max(self):
        return self._max

    @max.setter
    def max(self, new):
        self._max = new
        self.value = self._value  # clamped, observers called, as ipywidgets does


class _PlainBox:
    def __init__(self, children):
        self.children = tuple(children)


class _PlainWidgets:
    """The ipywidgets names Interactive uses, as stand-ins without a frontend."""
    Checkbox = Dropdown = FloatText = BoundedIntText = HTML = Image = _Plain
    FloatSlider = IntSlider = _PlainSlider
    HBox = VBox = _PlainBox
    Play = None


class Interactive:
    """Sliders for a figure's parameters and frame over its image (``rotviz.interact``).

    Each change of a control makes the figure anew at the controls' values (``figure``), renders
    it off-screen in this process and replaces the image's PNG bytes (``image.value``). A value
    the scene refuses (an axis of length 0) leaves the image as it was and shows the error's one
    line under it (``message``).

    controls: the widgets by parameter name, and ``"frame"`` for the frame slider (when the scene
      has more than one frame); set a widget's ``value`` from Python to drive it.
    image: the ipywidgets.Image shown; widget: the whole panel (an ipywidgets.VBox).
    without: why there are no widgets (ipywidgets missing, ROTVIZ_WIDGETS=0), or None. Then the
      controls are plain stand-ins that take values from code all the same, and the panel shows
      as the figure's still image.
    """

    def __init__(self, widgets, figure, names, continuous, without=None):
        self.figure, self.without = figure, without
        self._updating = False
        self._table = {p["name"]: p for p in figure.describe()["parameters"]}
        unknown = [n for n in names if n not in self._table]
        if unknown:
            raise TypeError(f"interact: no parameter {unknown[0]!r} in {figure.name}; its "
                            "parameters: " + " ".join(self._table))
        self.controls = {n: _control(widgets, self._table[n], self._table[n]["value"], continuous)
                         for n in names}
        for control in self.controls.values():
            _observe(control, self._changed)
        rows = list(self.controls.values())
        if figure.frames > 1:
            frame = widgets.IntSlider(value=figure.frame, min=0, max=figure.frames - 1,
                                      description="frame", continuous_update=continuous)
            self.controls["frame"] = frame
            frame.observe(self._changed, names="value")
            play = getattr(widgets, "Play", None)
            if play is not None:  # ipywidgets >= 6: a play button driving the frame slider
                self._play = play(value=frame.value, min=0, max=frame.max,
                                  interval=int(1000 / 30))
                widgets.jslink((self._play, "value"), (frame, "value"))
                rows.append(widgets.HBox([self._play, frame]))
            else:
                rows.append(frame)
        width, height = figure.size
        self.image = widgets.Image(value=png_bytes(figure), format="png", width=str(width),
                                   height=str(height))
        self.message = widgets.HTML(value="")
        self.widget = widgets.VBox(rows + [self.image, self.message])

    def values(self):
        """The controls' parameter values, as Figure takes them."""
        return {n: _control_value(self._table[n], c) for n, c in self.controls.items()
                if n != "frame"}

    def _changed(self, change=None):
        if self._updating:  # the frame slider's range, set below, clamps its value: one render
            return
        from . import Error
        frame = self.controls.get("frame")
        try:
            figure = self.figure.changed(frame=None, **self.values())
            if frame is not None:
                self._updating = True
                try:
                    frame.max = figure.frames - 1  # a parameter may change the frame count
                finally:
                    self._updating = False
                figure = figure.changed(frame=frame.value)
            self.image.value = png_bytes(figure)
        except (Error, TypeError, ValueError) as e:
            self.message.value = '<span style="color:#b00">' + html.escape(str(e)) + "</span>"
            return
        self.figure = figure
        self.message.value = ""

    def _ipython_display_(self, **kwargs):
        from IPython.display import display
        display(self.figure if self.without else self.widget)

    def __repr__(self):
        return (f"<rotviz.Interactive {self.figure.name!r}: "
                + ", ".join(self.controls) + ">")


def interact(scene, *, controls=None, size=(480, 270), continuous=True, **arguments):
    """Sliders for a figure (see rotviz.interact)."""
    from . import Figure
    figure = scene if isinstance(scene, Figure) else Figure(scene, size=size, **arguments)
    if isinstance(scene, Figure) and arguments:
        figure = figure.changed(**arguments)
    widgets, without = _PlainWidgets, None
    if os.environ.get("ROTVIZ_WIDGETS") == "0":
        without = "ROTVIZ_WIDGETS=0"
    else:
        try:
            import ipywidgets as widgets
        except ImportError:
            without = "ipywidgets is not installed (Debian: python3-ipywidgets)"
    if without:
        print(f"rotviz.interact: {without}, so this is the still figure without sliders (its "
              "controls take values from code)")
    table = figure.describe()["parameters"]
    names = list(controls) if controls is not None else _default_controls(table)
    return Interactive(widgets, figure, names, continuous, without)
