#!/usr/bin/python3
"""CLI tests of rotviz's animation output (issue 7): every video format checked with ffprobe
and decoded by ffmpeg, contact sheets, shards equal to the full run, --resume, progress,
SIGINT/SIGTERM, missing ffmpeg, unwritable and full disks.

Usage: animation_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)
ffmpeg and ffprobe must be installed (tools/setup.sh installs them): without them these tests
fail. full_disk mounts a tmpfs and needs root; it exits 77 (ctest: skipped) otherwise.
"""
import json
import os
import pty
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test  # noqa: E402  (the shared helpers: run, check, one-line errors, PNG headers)
from cli_test import Failure, check, expect_ok, expect_one_line_error, png_header, read  # noqa: E402

CASES = {}
SKIP = 77


def case(fn):
    CASES[fn.__name__] = fn
    return fn


def tool(name):
    path = shutil.which(name)
    check(path is not None, f"{name} is not installed: tools/setup.sh installs Debian's ffmpeg")
    return path


def probe(path):
    """The first video stream as ffprobe sees it, frames counted by decoding."""
    p = subprocess.run([tool("ffprobe"), "-v", "error", "-count_frames", "-show_entries",
                        "stream=codec_name,width,height,pix_fmt,nb_read_frames,r_frame_rate:"
                        "stream_tags=alpha_mode", "-of", "json", path],
                       capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, f"ffprobe {path} failed: {p.stderr}")
    streams = json.loads(p.stdout)["streams"]
    check(len(streams) == 1, f"{path}: expected one stream, got {streams}")
    return streams[0]


def decode(path, width, height, decoder=None):
    """Every frame of an image or video as raw straight RGBA bytes, decoded by ffmpeg."""
    args = [tool("ffmpeg"), "-v", "error"] + (["-c:v", decoder] if decoder else [])
    p = subprocess.run(args + ["-i", path, "-f", "rawvideo", "-pix_fmt", "rgba", "-"],
                       capture_output=True, timeout=120)
    check(p.returncode == 0, f"ffmpeg cannot decode {path}: {p.stderr.decode()}")
    size = width * height * 4
    check(len(p.stdout) % size == 0, f"{path}: {len(p.stdout)} bytes is not whole frames")
    return [p.stdout[i:i + size] for i in range(0, len(p.stdout), size)]


def mean_difference(a, b):
    """Mean absolute difference of the RGB channels, 0..255."""
    total = sum(abs(x - y) for i, (x, y) in enumerate(zip(a, b)) if i % 4 != 3)
    return total / (len(a) * 3 / 4)


def render_png(d, frame, size, *extra):
    path = os.path.join(d, f"ref{frame}.png")
    expect_ok("render", "rotating-frame", "--set", "frames=12", "--frame", str(frame), "--size",
              size, "-q", "-o", path, *extra)
    return path


def render_alone(d, name, size, *extra):
    """Renders 12-frame rotating-frame into d/name, checks that nothing else is left in d, and
    returns (path, its ffprobe stream)."""
    out = os.path.join(d, name)
    expect_ok("render", "rotating-frame", "--set", "frames=12", "--size", size, "-q", "-o", out,
              *extra)
    check(os.listdir(d) == [name], f"stray files: {os.listdir(d)}")
    return out, probe(out)


def hidden(directory):
    return [n for n in os.listdir(directory) if n.startswith(".")]


# --- Formats ------------------------------------------------------------------------------

@case
def mp4_format():
    with tempfile.TemporaryDirectory() as d:
        out, s = render_alone(d, "spin.mp4", "160x90")
        check((s["codec_name"], s["width"], s["height"], s["pix_fmt"], s["nb_read_frames"],
               s["r_frame_rate"]) == ("h264", 160, 90, "yuv420p", "12", "30/1"),
              f"stream {s}")
        # The frames are the rendered ones, in order and upright: frame 5 of the video is
        # close to --frame 5 and farther from frame 8 (H.264 is lossy, so not equal).
        frames = decode(out, 160, 90)
        ref5 = decode(render_png(d, 5, "160x90"), 160, 90)[0]
        ref8 = decode(render_png(d, 8, "160x90"), 160, 90)[0]
        near, far = mean_difference(frames[5], ref5), mean_difference(frames[5], ref8)
        check(near < 2.0 and far > 2 * near, f"frame 5: {near:.2f} from --frame 5, {far:.2f} from 8")
        # --fps sets the rate; --format works without the extension.
        clip = os.path.join(d, "clip")
        expect_ok("render", "rotating-frame", "--set", "frames=12", "--size", "64x36", "-q",
                  "--format", "mp4", "--fps", "12", "-o", clip)
        s = probe(clip)
        check((s["codec_name"], s["r_frame_rate"], s["nb_read_frames"]) == ("h264", "12/1", "12"),
              f"--fps 12: {s}")


@case
def gif_format():
    with tempfile.TemporaryDirectory() as d:
        out, s = render_alone(d, "spin.gif", "96x54", "--frames", "2:10")
        check((s["codec_name"], s["width"], s["height"], s["nb_read_frames"]) ==
              ("gif", 96, 54, "8"), f"stream {s}")
        frames = decode(out, 96, 54)
        ref = decode(render_png(d, 2, "96x54"), 96, 54)[0]
        check(mean_difference(frames[0], ref) < 3.0, "the first GIF frame is not frame 2")
        # --transparent: a GIF has one transparent palette entry (alpha 0 or 255).
        t = os.path.join(d, "t.gif")
        expect_ok("render", "rotating-frame", "--set", "frames=4", "--size", "96x54",
                  "--transparent", "-q", "-o", t)
        first = decode(t, 96, 54)[0]
        check(first[3] == 0, f"corner alpha {first[3]}, expected transparent")
        check(255 in first[3::4], "nothing opaque in the transparent GIF")


def one_pass_gif(d, name, frames, size):
    """The GIF that rotviz's earlier one-pass ffmpeg command made of raw RGBA `frames` (one
    palette from all frames, then the frames mapped to it, inside one ffmpeg: it held every
    frame until the palette was known)."""
    out = os.path.join(d, name)
    p = subprocess.run([tool("ffmpeg"), "-hide_banner", "-nostdin", "-nostats", "-loglevel",
                        "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size", size,
                        "-framerate", "30", "-i", "pipe:0", "-vf",
                        "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse", "-f",
                        "gif", "-y", "file:" + out], input=b"".join(frames), capture_output=True,
                       timeout=120)
    check(p.returncode == 0, f"one-pass ffmpeg failed: {p.stderr.decode()}")
    return read(out)


@case
def gif_equals_one_pass_gif():
    # rotviz feeds a GIF's frames twice (palette, then mapping) so that ffmpeg never holds them
    # all; the file must be the one-pass command's, byte for byte, opaque and transparent.
    with tempfile.TemporaryDirectory() as d:
        for extra in ([], ["--transparent"]):
            gif = os.path.join(d, "spin.gif")
            seq = os.path.join(d, "seq")
            base = ["render", "rotating-frame", "--set", "frames=12", "--size", "96x54", "-q",
                    *extra]
            expect_ok(*base, "-o", gif)
            expect_ok(*base, "--frames", ":", "-o", seq)
            frames = decode(os.path.join(seq, "frame_%05d.png"), 96, 54)
            check(len(frames) == 12, f"{len(frames)} frames decoded from {seq}")
            expected = one_pass_gif(d, "one-pass.gif", frames, "96x54")
            got = read(gif)
            check(got == expected, f"{extra}: the GIF ({len(got)} bytes) differs from the "
                  f"one-pass command's ({len(expected)} bytes)")
            shutil.rmtree(seq)
            check(sorted(os.listdir(d)) == ["one-pass.gif", "spin.gif"],
                  f"files left: {os.listdir(d)}")
            os.remove(gif)


FFMPEG_PEAK_WRAPPER = r"""#!/usr/bin/python3
import os, subprocess, sys
child = subprocess.Popen([{ffmpeg!r}] + sys.argv[1:])
_, status, usage = os.wait4(child.pid, 0)
with open({log!r}, "a") as f:
    f.write(f"{{usage.ru_maxrss}}\n")
sys.exit(os.waitstatus_to_exitcode(status))
"""


def own_peak_kib(pid):
    """The process's own resident high-water mark (VmHWM), or None once it has exited. (Its
    wait4 ru_maxrss would be the largest of it and its children, ffmpeg's included.)"""
    try:
        with open(f"/proc/{pid}/status") as f:
            return next(int(line.split()[1]) for line in f if line.startswith("VmHWM:"))
    except (OSError, StopIteration):
        return None


def gif_peaks(d, turns):
    """(rotviz's own peak resident KiB, [each ffmpeg run's]) for a 320x180 GIF of `turns` turns
    of the same 10 views (rotating-frame without trails, its angle's limit raised): the frames,
    and so the colours that ffmpeg's palette statistics and mapping cache hold, repeat. ffmpeg runs through a wrapper first on PATH that logs its peak; rotviz's VmHWM is
    read until it exits. The passes run one after another, so rotviz's peak plus the largest
    ffmpeg peak bounds the pair's peak."""
    bin_dir, log = os.path.join(d, "bin"), os.path.join(d, "ffmpeg-peaks")
    if not os.path.isdir(bin_dir):
        os.mkdir(bin_dir)
        wrapper = os.path.join(bin_dir, "ffmpeg")
        with open(wrapper, "w") as f:
            f.write(FFMPEG_PEAK_WRAPPER.format(ffmpeg=tool("ffmpeg"), log=log))
        os.chmod(wrapper, 0o755)
    if os.path.exists(log):
        os.remove(log)
    scene = os.path.join(d, "turns.json")
    with open(os.path.join(cli_test.SOURCE, "assets", "scenes", "rotating-frame.json")) as f:
        doc = json.load(f)
    next(p for p in doc["parameters"] if p["name"] == "angle")["max"] = "100 * pi"
    with open(scene, "w") as f:
        json.dump(doc, f)
    out = os.path.join(d, "long.gif")
    frames = 10 * turns
    p = subprocess.Popen([cli_test.ROTVIZ, "render", scene, "--set", f"frames={frames}", "--set",
                          f"angle={2 * turns}*pi", "--set", "trails=false", "--size", "320x180",
                          "-q", "-o", out], stderr=subprocess.DEVNULL,
                         env=dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"]))
    rotviz = 0
    while p.poll() is None:
        rotviz = max(rotviz, own_peak_kib(p.pid) or 0)
        time.sleep(0.01)
    check(p.returncode == 0, f"{frames} frames: exit {p.returncode}")
    check(probe(out)["nb_read_frames"] == str(frames), f"{frames} frames: not all in the GIF")
    return rotviz, [int(line) for line in read(log).decode().split()]


@case
def gif_memory_does_not_grow_with_frames():
    # One pass held every frame in ffmpeg: 120 more 320x180 frames were 53 MiB more. Two passes
    # hold a few frames each; the peaks of 40 and 160 frames (4 and 16 turns of the same views)
    # are within 6 MiB. (From 1 turn to 4, paletteuse's peak grows 8 MiB, then stays: measured
    # at 640x360 flat within 4 MiB from 4 to 64 turns.)
    with tempfile.TemporaryDirectory() as d:
        rotviz_40, ffmpeg_40 = gif_peaks(d, 4)
        rotviz_160, ffmpeg_160 = gif_peaks(d, 16)
        growth = (rotviz_160 + max(ffmpeg_160)) - (rotviz_40 + max(ffmpeg_40))
        print(f"rotviz {rotviz_40} -> {rotviz_160} KiB, ffmpeg {ffmpeg_40} -> {ffmpeg_160} KiB")
        check(growth < 6 * 1024,
              f"peak resident memory of rotviz + ffmpeg grew by {growth} KiB from 40 to 160 "
              f"frames (rotviz {rotviz_40} -> {rotviz_160}, ffmpeg {ffmpeg_40} -> {ffmpeg_160})")
        check(len(ffmpeg_160) == 2, f"ffmpeg ran {len(ffmpeg_160)} times, expected 2 (palette, "
              "then mapping)")


def sampled_sequence(d, frames, turns, size):
    """Renders rotating-frame without trails turning `turns` times over `frames` frames into a
    PNG sequence, sampling every 20 ms [(frames written, rotviz's VmRSS KiB)]."""
    seq = os.path.join(d, "seq")
    os.mkdir(seq)
    p = subprocess.Popen([cli_test.ROTVIZ, "render", "rotating-frame", "--set", f"frames={frames}",
                          "--set", f"angle={2 * turns}*pi", "--set", "trails=false", "--frames",
                          ":", "--size", size, "-q", "-o", seq], stderr=subprocess.DEVNULL)
    samples = []
    try:
        while p.poll() is None:
            try:
                with open(f"/proc/{p.pid}/status") as f:
                    rss = next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))
                samples.append((len(os.listdir(seq)), rss))
            except (OSError, StopIteration):  # the process has just exited
                pass
            time.sleep(0.02)
    finally:
        if p.poll() is None:
            p.kill()
    check(p.wait() == 0, f"rotviz failed: exit {p.returncode}")
    check(len(os.listdir(seq)) == frames, "not every frame was written")
    shutil.rmtree(seq)
    return samples


@case
def long_sequence_stays_flat():
    # Issue 19's long-run property at a small scale (bench/long_run.py measures 20,000 frames at
    # 640x360): 2,000 frames in 4 turns of the same views, as a whole process writing PNGs.
    # Resident memory after frame 100 stays within 10% of its value there. That the work of a
    # frame does not grow is counted, not timed: long_run_tests (tests/render/long_run_test.cpp)
    # compares the triangles drawn, the primitives copied and the text of every frame of turn 4
    # with turn 2's, and the heap; frames per second are bench/'s (no test here reads a clock).
    frames, turns = 2000, 4
    with tempfile.TemporaryDirectory() as d:
        samples = sampled_sequence(d, frames, turns, "96x54")
    later = [rss for written, rss in samples if written >= frames // 20]
    check(len(later) >= 2, f"only {len(later)} samples after frame {frames // 20}")
    base, peak = later[0], max(later)
    check(peak <= 1.1 * base, f"VmRSS {base} KiB at frame {frames // 20}, {peak} KiB later")
    print(f"VmRSS {base} KiB at frame {frames // 20}, at most {peak} KiB later")


@case
def webm_format_has_alpha():
    with tempfile.TemporaryDirectory() as d:
        out, s = render_alone(d, "overlay.webm", "160x90")
        check((s["codec_name"], s["width"], s["height"], s["nb_read_frames"]) ==
              ("vp9", 160, 90, "12"), f"stream {s}")
        check(s.get("tags", {}).get("alpha_mode") == "1", f"no alpha_mode=1 tag: {s}")
        # libvpx-vp9 decodes the alpha stream (yuva420p): a transparent background, an opaque
        # drawing.
        frames = decode(out, 160, 90, decoder="libvpx-vp9")
        check(len(frames) == 12, f"{len(frames)} frames decoded")
        alpha = frames[5][3::4]
        check(alpha[0] == 0, f"corner alpha {alpha[0]}, expected transparent")
        drawn = sum(1 for a in alpha if a > 128)
        check(drawn > 100, f"only {drawn} pixels more opaque than not")


@case
def contact_sheet():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "sheet.png")
        # Frames 0, 3, 6, 9 of 12 in 3 columns of 64x36 tiles: 2 rows, 16-pixel caption bands,
        # 1-pixel grid lines: (1 + 3 * 65) x (1 + 2 * (36 + 16 + 1)).
        expect_ok("render", "rotating-frame", "--set", "frames=12", "--sheet", "0:12:3",
                  "--columns", "3", "--size", "64x36", "-q", "-o", out)
        w, h = 1 + 3 * 65, 1 + 2 * 53
        check(png_header(out)[:2] == (w, h), f"sheet {png_header(out)[:2]}, expected {w}x{h}")
        sheet = decode(out, w, h)[0]
        for cell, frame in enumerate([0, 3, 6, 9]):
            # A tile is the figure without its title and caption (the band names the frame).
            tile = decode(render_png(d, frame, "64x36", "--set", "title=false"), 64, 36)[0]
            x0, y0 = 1 + (cell % 3) * 65, 1 + (cell // 3) * 53
            for y in range(36):
                row = sheet[((y0 + y) * w + x0) * 4:((y0 + y) * w + x0 + 64) * 4]
                check(row == tile[y * 256:(y + 1) * 256], f"cell {cell} row {y} is not frame {frame}")
            band = sheet[((y0 + 36) * w + x0) * 4:((y0 + 36) * w + x0 + 64) * 4]
            check(set(band) == {255}, f"caption band of cell {cell} does not start white")
            text = b"".join(sheet[((y0 + 36 + y) * w + x0) * 4:((y0 + 36 + y) * w + x0 + 64) * 4]
                            for y in range(16))
            check(min(text) < 160, f"caption band of cell {cell} has no text")
        expect_one_line_error("render", "rotating-frame", "--sheet", "0:999:10", "-o", out,
                              contains=("--sheet",))
        expect_one_line_error("render", "rotating-frame", "--sheet", "0,1", "-o",
                              os.path.join(d, "s.mp4"), contains=("--sheet",))


# --- Frame-addressable: shards equal the full run -------------------------------------------

@case
def shards_equal_full_run():
    with tempfile.TemporaryDirectory() as d:
        full, shards = os.path.join(d, "full"), os.path.join(d, "shards")
        base = ["render", "rotating-frame", "--size", "96x54", "-q"]
        expect_ok(*base, "--frames", ":", "-o", full)
        expect_ok(*base, "--frames", "40:120", "-o", shards)  # out of order on purpose
        expect_ok(*base, "--frames", "0:40", "-o", shards)
        names = sorted(os.listdir(full))
        check(len(names) == 120 and sorted(os.listdir(shards)) == names,
              f"{len(names)} full frames, shards {len(os.listdir(shards))}")
        for n in names:  # the encoder is deterministic: equal bytes are equal pixels
            check(read(os.path.join(full, n)) == read(os.path.join(shards, n)), f"{n} differs")
        # docs/animations.md's joins: MP4 shards concatenated without re-encoding, and one encode of
        # the PNG shards; both hold all 120 frames.
        parts = []
        for i, frames in enumerate(["0:40", "40:120"]):
            parts.append(os.path.join(d, f"part{i}.mp4"))
            expect_ok(*base, "--frames", frames, "-o", parts[-1])
        listing = os.path.join(d, "parts.txt")
        with open(listing, "w") as f:
            f.writelines(f"file '{p}'\n" for p in parts)
        joined = os.path.join(d, "joined.mp4")
        subprocess.run([tool("ffmpeg"), "-v", "error", "-f", "concat", "-safe", "0", "-i", listing,
                        "-c", "copy", joined], check=True, timeout=120)
        check(probe(joined)["nb_read_frames"] == "120", f"concat: {probe(joined)}")
        encoded = os.path.join(d, "encoded.mp4")
        subprocess.run([tool("ffmpeg"), "-v", "error", "-framerate", "30", "-i",
                        os.path.join(shards, "frame_%05d.png"), "-c:v", "libx264", "-pix_fmt",
                        "yuv420p", encoded], check=True, timeout=120)
        check(probe(encoded)["nb_read_frames"] == "120", f"encode: {probe(encoded)}")


@case
def resume_renders_only_missing_frames():
    with tempfile.TemporaryDirectory() as d:
        seq, fresh = os.path.join(d, "seq"), os.path.join(d, "fresh")
        base = ["render", "rotating-frame", "--set", "frames=30", "--size", "64x36"]
        expect_ok(*base, "-q", "--frames", ":", "-o", fresh)
        expect_ok(*base, "-q", "--frames", "0:20", "-o", seq)
        os.remove(os.path.join(seq, "frame_00004.png"))
        cut = os.path.join(seq, "frame_00007.png")  # a damaged file is not complete
        data = read(cut)
        with open(cut, "wb") as f:
            f.write(data[:len(data) // 2])
        before = os.stat(os.path.join(seq, "frame_00000.png")).st_mtime_ns
        _, err = expect_ok(*base, "--frames", ":", "--resume", "-o", seq)
        check("18 of 30 frames are complete" in err and "rendering the other 12" in err,
              "resume did not report 18 complete frames:\n" + err)
        check("wrote 12 frames" in err, "resume did not write 12 frames:\n" + err)
        check(os.stat(os.path.join(seq, "frame_00000.png")).st_mtime_ns == before,
              "a complete frame was rewritten")
        for n in sorted(os.listdir(fresh)):
            check(read(os.path.join(seq, n)) == read(os.path.join(fresh, n)), f"{n} differs")
        _, err = expect_ok(*base, "--frames", ":", "--resume", "-o", seq)
        check("nothing to do" in err, "a complete sequence was rendered again:\n" + err)
        expect_one_line_error(*base, "--resume", "-o", os.path.join(d, "v.mp4"), code=2,
                              contains=("--resume", "video"))


# --- Progress -----------------------------------------------------------------------------

PROGRESS = re.compile(r"frame (\d+)/(\d+) · [\d.]+ frames/s · ETA \d+ s")


@case
def progress_plain_lines():
    with tempfile.TemporaryDirectory() as d:
        _, err = expect_ok("render", "rotating-frame", "--set", "frames=40", "--frames", ":",
                           "--size", "64x36", "-o", os.path.join(d, "seq"))
        lines = err.splitlines()
        check("\r" not in err, "carriage returns on a non-terminal")
        counts = [int(m.group(1)) for m in map(PROGRESS.search, lines[:-1]) if m]
        check(len(counts) == len(lines) - 1, f"unexpected lines:\n{err}")
        # A line every 10% (4 frames) at most, increasing, and the summary last.
        check(3 <= len(counts) <= 10 and counts == sorted(counts) and counts[-1] < 40,
              f"progress lines {counts}:\n{err}")
        check(lines[-1].startswith("rotviz: wrote 40 frames"), "no summary:\n" + err)
        _, err = expect_ok("render", "rotating-frame", "--set", "frames=40", "--frames", ":",
                           "--size", "64x36", "-q", "-o", os.path.join(d, "seq"))
        check(err == "", "-q printed:\n" + err)


@case
def progress_on_a_terminal():
    with tempfile.TemporaryDirectory() as d:
        master, slave = pty.openpty()
        p = subprocess.Popen([cli_test.ROTVIZ, "render", "rotating-frame", "--set", "frames=40",
                              "--frames", ":", "--size", "64x36", "-o", os.path.join(d, "seq")],
                             stdout=subprocess.DEVNULL, stderr=slave)
        os.close(slave)
        out = b""
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # EIO: the child closed the terminal
                break
            if not chunk:
                break
            out += chunk
        os.close(master)
        check(p.wait(timeout=120) == 0, "render failed")
        text = out.decode()
        check(re.search(r"\rframe 40/40 · [\d.]+ frames/s · ETA 0 s", text),
              f"no final in-place line: {text!r}")
        # The line is cleared before the summary, which is the only line ending.
        check("\r\x1b[Krotviz: wrote 40 frames" in text and text.count("\n") == 1,
              f"summary not on a clean line: {text!r}")


# --- Faults -------------------------------------------------------------------------------

def wait_for(predicate, what, timeout=60):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.02)
    raise Failure("timed out waiting for " + what)


def complete_png(path):
    """Fully decodes the PNG (cli_test's pure-Python decoder): truncation fails here."""
    try:
        cli_test.png_pixels(path)
        return True
    except Exception:  # zlib.error, struct.error, Failure
        return False


def stop_with(sig, args, started):
    """Starts rotviz, waits until `started()`, sends `sig`; returns (exit code, stderr)."""
    p = subprocess.Popen([cli_test.ROTVIZ, *args], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    try:
        wait_for(lambda: started() or p.poll() is not None, "the render to start")
        if p.poll() is not None:  # (not check(): its message would wait for stderr's end)
            raise Failure("rotviz ended before the signal: " + p.stderr.read())
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    return p.returncode, err


@case
def sigint_leaves_complete_frames():
    with tempfile.TemporaryDirectory() as d:
        seq = os.path.join(d, "seq")
        code, err = stop_with(signal.SIGINT, ["render", "rotating-frame", "--set", "frames=5000",
                                              "--frames", ":", "--size", "64x36", "-q", "-o", seq],
                              lambda: os.path.isdir(seq) and len(os.listdir(seq)) >= 5)
        check(code == 130, f"exit {code}, expected 130 (SIGINT):\n{err}")
        check(err.count("\n") == 1 and "SIGINT" in err and "--resume" in err, "message:\n" + err)
        names = os.listdir(seq)
        check(not hidden(seq), f"temporary files left: {hidden(seq)}")
        check(all(re.fullmatch(r"frame_\d{5}\.png", n) for n in names), f"names {names[:5]}")
        check(len(names) < 5000, "every frame was written: the signal came too late")
        for n in names:
            check(complete_png(os.path.join(seq, n)), f"{n} is not a complete PNG")
        m = re.search(r"after (\d+) of 5000 frames", err)
        check(m and int(m.group(1)) == len(names), f"{len(names)} files, message:\n{err}")
        # While the scenes of 100000 frames are evaluated (seconds), before any frame.
        early = os.path.join(d, "early")
        start = time.monotonic()
        code, err = stop_with(signal.SIGINT, ["render", "rotating-frame", "--set", "frames=100000",
                                              "--frames", ":", "--size", "64x36", "-q", "-o", early],
                              lambda: os.path.isdir(early))
        check(code == 130 and "before the first frame" in err, f"exit {code}:\n{err}")
        check(time.monotonic() - start < 10, "the stop waited for the evaluation")
        check(os.listdir(early) == [], f"files in {early}: {os.listdir(early)}")


def ffmpeg_writing(temp_prefix):
    """Pids of ffmpeg processes whose command line names a file starting with temp_prefix."""
    pids = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
        except OSError:
            continue
        named = any(temp_prefix.encode() in a for a in argv)  # ffmpeg's output is file:PATH
        if argv and argv[0].endswith(b"ffmpeg") and named:
            pids.append(pid)
    return pids


@case
def sigterm_leaves_no_partial_video():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "spin.mp4")
        with open(out, "wb") as f:
            f.write(b"the previous video")
        temp_prefix = os.path.join(d, ".spin.mp4.")

        def encoding():  # ffmpeg runs and has written into its temporary file
            temps = hidden(d)
            return bool(temps and ffmpeg_writing(temp_prefix) and
                        os.path.getsize(os.path.join(d, temps[0])) > 0)

        code, err = stop_with(signal.SIGTERM, ["render", "rotating-frame", "--set", "frames=5000",
                                               "--size", "64x36", "-q", "-o", out], encoding)
        check(code == 143, f"exit {code}, expected 143 (SIGTERM):\n{err}")
        check(err.count("\n") == 1 and "SIGTERM" in err and "not written" in err, "message:\n" + err)
        check(os.listdir(d) == ["spin.mp4"], f"files left: {os.listdir(d)}")
        check(read(out) == b"the previous video", "the previous video was changed")
        check(not ffmpeg_writing(temp_prefix), "ffmpeg is still running")
        # A GIF stopped in its second pass (ffmpeg mapping the frames to the palette made by the
        # first): neither the GIF nor the palette is left.
        os.remove(out)
        gif = os.path.join(d, "spin.gif")
        with open(gif, "wb") as f:
            f.write(b"the previous GIF")
        gif_prefix = os.path.join(d, ".spin.gif.")

        def mapping():
            for pid in ffmpeg_writing(gif_prefix):
                try:
                    with open(f"/proc/{pid}/cmdline", "rb") as f:
                        if b"[0:v][1:v]paletteuse" in f.read():
                            return True
                except OSError:  # it has just exited
                    pass
            return False

        code, err = stop_with(signal.SIGTERM, ["render", "rotating-frame", "--set", "frames=300",
                                               "--size", "64x36", "-q", "-o", gif], mapping)
        check(code == 143, f"exit {code}, expected 143 (SIGTERM):\n{err}")
        check(err.count("\n") == 1 and "of pass 2 of 2" in err and "not written" in err,
              "message:\n" + err)
        check(os.listdir(d) == ["spin.gif"], f"files left: {os.listdir(d)}")
        check(read(gif) == b"the previous GIF", "the previous GIF was changed")
        check(not ffmpeg_writing(gif_prefix), "ffmpeg is still running")


@case
def missing_ffmpeg_names_the_package():
    with tempfile.TemporaryDirectory() as d:
        empty = os.path.join(d, "bin")
        os.mkdir(empty)
        for out in ("v.mp4", "v.gif", "v.webm"):
            p = subprocess.run([cli_test.ROTVIZ, "render", "rotating-frame", "--size", "64x36",
                                "-o", os.path.join(d, out)], capture_output=True, text=True,
                               env=dict(os.environ, PATH=empty), timeout=60)
            check(p.returncode == 2 and p.stderr.count("\n") == 1, f"{out}: {p.returncode} {p.stderr}")
            check("ffmpeg" in p.stderr and "apt-get install ffmpeg" in p.stderr, p.stderr)
        check(os.listdir(d) == ["bin"], f"files left: {os.listdir(d)}")


@case
def video_option_errors():
    with tempfile.TemporaryDirectory() as d:
        v = os.path.join(d, "v.mp4")
        base = ["render", "rotating-frame", "--set", "frames=4"]
        expect_one_line_error(*base, "--size", "65x36", "-o", v, code=2, contains=("even",))
        expect_one_line_error(*base, "--size", "64x36", "--transparent", "-o", v, code=2,
                              contains=("alpha", ".webm"))
        expect_one_line_error(*base, "--frame", "1", "-o", v, code=2, contains=("--frames",))
        expect_one_line_error(*base, "--fps", "0", "-o", v, code=2, contains=("--fps",))
        expect_one_line_error(*base, "--fps", "10", "--frames", ":", "-o", os.path.join(d, "s"),
                              code=2, contains=("--fps",))
        expect_one_line_error(*base, "--format", "webm", "-o", v, code=2, contains=("--format",))
        expect_one_line_error(*base, "--format", "avi", "-o", v, code=2, contains=("avi",))
        # Unwritable places: under a regular file, /proc, a directory named like the video.
        plain = os.path.join(d, "plain")
        with open(plain, "w") as f:
            f.write("a file")
        for out in (os.path.join(plain, "v.mp4"), "/proc/rotviz-test.mp4"):
            expect_one_line_error(*base, "--size", "64x36", "-o", out, code=2)
        os.mkdir(os.path.join(d, "dir.gif"))
        expect_one_line_error(*base, "--size", "64x36", "-o", os.path.join(d, "dir.gif"), code=2,
                              contains=("directory",))
        check(sorted(os.listdir(d)) == ["dir.gif", "plain"], f"files left: {os.listdir(d)}")
        check(read(plain) == b"a file", "the regular file was changed")


@case
def full_disk():
    if os.geteuid() != 0:
        print("SKIP full_disk: mounting a tmpfs needs root")
        sys.exit(SKIP)
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "rotviz-full", d], check=True)
        try:
            seq = os.path.join(d, "seq")
            err = expect_one_line_error("render", "rotating-frame", "--frames", ":", "--size",
                                        "320x180", "-q", "-o", seq, code=2,
                                        contains=("No space left on device", "frame_"))
            names = os.listdir(seq)
            check(names and not hidden(seq), f"{len(names)} frames, temporaries {hidden(seq)}")
            for n in names:
                check(complete_png(os.path.join(seq, n)), f"{n} is damaged: {err}")
            shutil.rmtree(seq)
            for ext in ("mp4", "webm"):
                out = os.path.join(d, "spin." + ext)
                with open(out, "wb") as f:
                    f.write(b"the previous video")
                expect_one_line_error("render", "rotating-frame", "--set", "frames=600", "--size",
                                      "640x360", "-q", "-o", out, code=2,
                                      contains=("No space left on device", "spin." + ext))
                check(os.listdir(d) == ["spin." + ext], f"files left: {os.listdir(d)}")
                check(read(out) == b"the previous video", "the previous video was changed")
                os.remove(out)
        finally:
            subprocess.run(["umount", d], check=True)


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
