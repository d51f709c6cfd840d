"""examples/lecture.ipynb executed end to end, as CI runs it (issue 27, item 2): a fresh python3
kernel (Debian's ipykernel) through nbclient, no network, in a scratch copy of the examples
folder (the notebook reads its TUM log beside it and writes notes/ there). Every code cell must
run without an error, the outputs must hold images (image/png, image/svg+xml) and a video
(text/html with a <video> and the MP4 as base64), the PDFs for the notes must be written, and
the executed notebook must export to HTML with its images and video (nbconvert)."""
import base64
import os
import re
import shutil

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

EXAMPLES = os.path.join(os.environ["ROTVIZ_SOURCE"], "examples")
# A cell may take this long on a loaded 2-core machine (the longest renders two videos' frames).
CELL_TIMEOUT = 240


def execute(folder):
    nb = nbformat.read(os.path.join(folder, "lecture.ipynb"), as_version=4)
    client = nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3",
                                     resources={"metadata": {"path": folder}})
    # Debian 12's ipywidgets 6 opens its comms with the state as the message's data (widget
    # protocol 1); nbclient 0.7's handler of "jupyter.widget" expects data["state"] (protocol 2)
    # and stops with KeyError: 'state'. Without a frontend nothing renders the widgets anyway.
    try:
        import ipywidgets
    except ImportError:  # the notebook shows the still and one line instead of the sliders
        ipywidgets = None
    if ipywidgets and int(ipywidgets.__version__.split(".")[0]) < 7:
        client.comm_open_handlers = {"jupyter.widget": lambda msg: None}
    client.execute()
    return nb


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("examples"))
    for name in ("lecture.ipynb", "tum-fr1-xyz-first200.txt"):
        shutil.copy(os.path.join(EXAMPLES, name), folder)
    return folder, execute(folder)


def outputs(nb, mime):
    return [o["data"][mime] for c in nb.cells if c.cell_type == "code" for o in c.outputs
            if o.get("output_type") in ("display_data", "execute_result") and mime in o["data"]]


def test_every_cell_ran_without_an_error(executed):
    _, nb = executed
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code and all(c.execution_count is not None for c in code)
    errors = [o for c in code for o in c.outputs if o.output_type == "error"]
    assert not errors, errors


def test_the_outputs_hold_images_and_videos(executed, tmp_path):
    _, nb = executed
    pngs = outputs(nb, "image/png")
    assert len(pngs) >= 3  # the rotating frame, the gimbal at its singularity, the videos' stills
    assert all(base64.b64decode(p)[:8] == b"\x89PNG\r\n\x1a\n" for p in pngs)
    assert any("<svg" in s for s in outputs(nb, "image/svg+xml"))
    videos = [h for h in outputs(nb, "text/html") if "<video" in h]
    assert len(videos) >= 3  # the rotating frame, the gimbal, the homework
    for page in videos:
        data = re.search(r'src="data:video/mp4;base64,([^"]+)"', page)
        assert data, page[:200]
        assert base64.b64decode(data.group(1))[4:8] == b"ftyp"  # an MP4


def test_the_notes_are_written(executed):
    folder, _ = executed
    notes = os.path.join(folder, "notes")
    for name in ("gimbal-lock.pdf", "gimbal-lock-latex.pdf"):
        with open(os.path.join(notes, name), "rb") as f:
            assert f.read(5) == b"%PDF-"
    with open(os.path.join(notes, "gimbal-lock-latex.pdf_tex")) as f:
        assert "\\includegraphics" in f.read()


def test_the_executed_notebook_exports_to_html(executed):
    nbconvert = pytest.importorskip("nbconvert")
    _, nb = executed
    page, _ = nbconvert.HTMLExporter().from_notebook_node(nb)
    assert page.count("<video ") >= 3 and "data:video/mp4;base64," in page
    assert page.count('src="data:image/png;base64,') >= 3
    assert 'src="data:image/svg+xml;base64,' in page  # not the blank that nbconvert 6.5 makes
    # of image/svg+xml outputs


def test_nbconvert_executes_it_without_widgets(tmp_path):
    """The command docs/notebooks.md gives for a static copy: nbconvert --execute (nbclient 0.7,
    which stops at an ipywidgets 6 widget) with ROTVIZ_WIDGETS=0, the sliders' stand-ins."""
    import subprocess
    import sys
    pytest.importorskip("nbconvert")
    for name in ("lecture.ipynb", "tum-fr1-xyz-first200.txt"):
        shutil.copy(os.path.join(EXAMPLES, name), tmp_path)
    subprocess.run([sys.executable, "-m", "nbconvert", "--to", "html", "--execute",
                    f"--ExecutePreprocessor.timeout={CELL_TIMEOUT}", "lecture.ipynb"],
                   cwd=tmp_path, env=dict(os.environ, ROTVIZ_WIDGETS="0"), check=True,
                   capture_output=True, timeout=4 * CELL_TIMEOUT)
    page = (tmp_path / "lecture.html").read_text()
    assert "rotviz.interact: ROTVIZ_WIDGETS=0, so this is the still figure" in page
    assert page.count("<video ") >= 3 and page.count('src="data:image/png;base64,') >= 4
