#!/usr/bin/python3
"""Authoring scene files (issue 16): `rotviz schema`, named definitions, `rotviz new`.

Usage: authoring_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)
The schema is checked with an independent validator, Debian's python3-jsonschema
(Draft202012Validator): every preset, example and file `rotviz new` writes is valid; every
scene of BROKEN is refused both by the parser (`rotviz describe FILE`: exit 2, one line) and by
the schema.
"""
import glob
import json
import os
import sys
import tempfile

import jsonschema

import cli_test
from cli_test import case, check, expect_ok, expect_one_line_error, run

CASES = {}
case = lambda fn: CASES.setdefault(fn.__name__, fn)  # noqa: E731  this file's own cases


def schema():
    out, _ = expect_ok("schema")
    s = json.loads(out)
    jsonschema.Draft202012Validator.check_schema(s)
    return s, out


def validator():
    return jsonschema.Draft202012Validator(schema()[0])


def element(**fields):
    return {"name": "b", "elements": [fields]}


def with_(**top):
    return {"name": "b", **top}


P = {"name": "a", "type": "angle", "default": 0}
ROT = {"axis_angle": {"axis": [0, 0, 1], "angle": "t"}}

# Scenes the parser refuses (each a different mistake) that the schema can refuse too.
BROKEN = {
    "unknown_top_level_key": with_(colour=1),
    "missing_name": {"elements": []},
    "name_not_a_string": {"name": 5},
    "name_with_a_slash": {"name": "a/b"},
    "title_not_a_string": with_(title=3),
    "labels_not_a_boolean": with_(labels="yes"),
    "schema_not_a_string": with_(**{"$schema": 5}),
    "parameters_not_a_list": with_(parameters={}),
    "parameter_without_default": with_(parameters=[{"name": "a", "type": "angle"}]),
    "parameter_of_unknown_type": with_(parameters=[{**P, "type": "float"}]),
    "parameter_with_unknown_key": with_(parameters=[{**P, "unit": "deg"}]),
    "choice_without_choices": with_(parameters=[{"name": "c", "type": "choice", "default": "a"}]),
    "boolean_default_not_boolean": with_(parameters=[{"name": "f", "type": "boolean", "default": 1}]),
    "camera_unknown_key": with_(camera={"zoom": 2}),
    "camera_projection_unknown": with_(camera={"projection": "fisheye"}),
    "camera_elevation_out_of_range": with_(camera={"elevation": 2.0}),
    "camera_distance_out_of_range": with_(camera={"distance": 0}),
    "timeline_fps_zero": with_(timeline={"fps": 0}),
    "timeline_fps_too_high": with_(timeline={"fps": 500}),
    "timeline_frames_and_duration": with_(timeline={"frames": 10, "duration": 2}),
    "timeline_zero_frames": with_(timeline={"frames": 0}),
    "track_without_keys": with_(timeline={"tracks": [{"camera": "azimuth"}]}),
    "track_unknown_interpolation": with_(
        timeline={"tracks": [{"camera": "azimuth", "interpolation": "cubic", "keys": [[0, 1]]}]}),
    "rotation_track_bad_euler_path": with_(
        timeline={"tracks": [{"rotation": "r", "interpolation": "euler:XXY", "keys": [[0, "identity"]]}]}),
    "rotation_track_negative_turns": with_(
        timeline={"tracks": [{"rotation": "r", "interpolation": "angular_velocity", "turns": -1,
                              "keys": [[0, "identity"]]}]}),
    "five_lights": with_(lights=[{"direction": [0, 0, 1]}] * 5),
    "light_without_direction": with_(lights=[{"intensity": 1}]),
    "elements_not_a_list": with_(elements={}),
    "element_of_unknown_type": element(type="cube"),
    "element_without_type": element(to=[1, 0, 0]),
    "frame_style_unknown": element(type="frame", style="bold"),
    "frame_two_labels": element(type="frame", labels=["x", "y"]),
    "arrow_without_to": element(type="arrow"),
    "arrow_unknown_key": element(type="arrow", to=[1, 0, 0], head=2),
    "colour_short_hex": element(type="arrow", to=[1, 0, 0], color="#12"),
    "colour_unknown_name": element(type="arrow", to=[1, 0, 0], color="purple"),
    "visible_an_object": element(type="arrow", to=[1, 0, 0], visible={}),
    "vector_of_two": element(type="arrow", to=[1, 0]),
    "sphere_occluder_not_boolean": element(type="sphere", occluder="yes"),
    "tube_of_one_point": element(type="tube", points=[[0, 0, 0]]),
    "trail_without_point": element(type="trail", rotation=ROT),
    "gimbal_bad_sequence": element(type="gimbal", sequence="ZZY", angles=[0, 0, 0]),
    "gimbal_angles_and_rotation": element(type="gimbal", sequence="ZYZ", angles=[0, 0, 0],
                                          rotation="identity"),
    "gimbal_branch_without_rotation": element(type="gimbal", sequence="ZYZ", angles=[0, 0, 0],
                                              branch="alternate"),
    "orbit_without_point": element(type="orbit", axis=[0, 0, 1]),
    "patch_theta_of_three": element(type="patch", theta=[0, 1, 2]),
    "quaternion_path_without_rotation": element(type="quaternion_path"),
    "label_without_text": element(type="label", at=[0, 0, 0]),
    "rotation_of_unknown_kind": element(type="frame", rotation={"spin": 1}),
    "axis_angle_without_angle": element(type="frame", rotation={"axis_angle": {"axis": [0, 0, 1]}}),
    "quaternion_of_three": element(type="frame", rotation={"quat": [1, 0, 0]}),
    "euler_bad_sequence": element(type="frame", rotation={"euler": {"seq": "XYQ", "angles": [0, 0, 0]}}),
    "rotation_of_two_keys": element(type="frame", rotation={"rotvec": [0, 0, 1], "quat": [1, 0, 0, 0]}),
    "readout_without_rotation": with_(readout={"sequence": "ZYZ"}),
    "table_row_of_numbers": with_(table={"columns": ["a"], "rows": [[1]]}),
    "define_not_an_object": with_(define=[1]),
    "define_bad_name": with_(define={"2x": 1}),
    "define_dotted_name": with_(define={"a.b": 1}),
}


def write(d, name, scene):
    path = os.path.join(d, name + ".json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(scene, f, ensure_ascii=False)
    return path


@case
def schema_is_valid_and_committed():
    s, out = schema()
    check(s["$schema"] == "https://json-schema.org/draft/2020-12/schema", "draft 2020-12")
    committed = os.path.join(cli_test.SOURCE, "docs", "rotviz-scene.schema.json")
    with open(committed, encoding="utf-8") as f:
        check(f.read() == out, f"{committed} differs from `rotviz schema`: regenerate it with "
                               "rotviz schema > docs/rotviz-scene.schema.json")
    # Every element type of the parser is in the schema, with its fields' descriptions.
    types = s["$defs"]["element"]["properties"]["type"]["enum"]
    check(len(types) == 13 and "gimbal" in types and "quaternion_path" in types, str(types))
    for t in types:
        props = s["$defs"]["element." + t]["properties"]
        check(all("description" in p for p in props.values()), t + ": a field without description")
    code, _, err = run("describe", "no-such-scene")
    check(code == 2, err)
    code, _, err = run("schema", "extra")
    check(code == 2 and err.count("\n") == 1, "schema takes no arguments: " + err)


@case
def presets_examples_and_new_files_validate():
    v = validator()
    files = sorted(glob.glob(os.path.join(cli_test.SOURCE, "assets", "scenes", "*.json")) +
                   glob.glob(os.path.join(cli_test.SOURCE, "examples", "*.json")))
    check(len(files) >= 15, f"only {len(files)} scene files found")
    with tempfile.TemporaryDirectory() as d:
        expect_ok("new", "starter.json", cwd=d)
        files.append(os.path.join(d, "starter.json"))
        for preset in ("axis-angle", "composition", "euler-gimbal"):
            expect_ok("new", preset + "-copy.json", "--from", preset, cwd=d)
            files.append(os.path.join(d, preset + "-copy.json"))
        for path in files:
            with open(path, encoding="utf-8") as f:
                scene = json.load(f)
            errors = [f"{list(e.absolute_path)}: {e.message[:200]}" for e in v.iter_errors(scene)]
            check(not errors, f"{path} is not valid against `rotviz schema`: {errors[:3]}")
            expect_ok("describe", path)


@case
def broken_scenes_are_refused_by_parser_and_schema():
    v = validator()
    check(len(BROKEN) >= 30, f"only {len(BROKEN)} broken scenes")
    with tempfile.TemporaryDirectory() as d:
        for name, scene in BROKEN.items():
            path = write(d, name, scene)
            expect_one_line_error("describe", path, code=2)
            check(not v.is_valid(scene), f"{name}: the schema accepts a scene the parser refuses: "
                                         + json.dumps(scene))


@case
def definitions_errors_name_their_place():
    bad = {
        "cycle": (with_(define={"a": "b + 1", "b": "2 * a"}), "b.json.define.a", "a → b → a"),
        "rotation_cycle": (with_(define={"R": {"compose": ["S"]}, "S": {"compose": ["R"]}}),
                           "define.R", "R → S → R"),
        "unknown_name": (with_(define={"a": "q + 1"}), "define.a", "unknown name 'q'"),
        "unknown_rotation": (with_(define={"R": {"compose": ["S"]}}), "define.R.compose[0]",
                             "unknown rotation 'S'"),
        "unknown_rotation_in_element": (
            {"name": "b", "define": {"Rx": ROT}, "elements": [{"type": "frame", "rotation": "Ry"}]},
            "elements[0].rotation", "unknown rotation 'Ry' (did you mean Rx?)"),
        "expression_as_rotation": (
            {"name": "b", "define": {"u": [1, 0, 0]}, "elements": [{"type": "frame", "rotation": "u"}]},
            "elements[0].rotation", "it is an expression"),
        "rotation_in_expression": (with_(define={"R": ROT, "a": "R + 1"}), "define.a",
                                   "is a defined rotation"),
        "reserved_name": (with_(define={"t": 1}), "define.t", "already has"),
        "parameter_name": (with_(parameters=[P], define={"a": 1}), "define.a",
                           "already a parameter's name"),
        "bad_name": (with_(define={"2x": 1}), "define.2x", "letters, digits"),
        "bad_expression": (with_(define={"a": "1 +"}), "define.a", "expected a number"),
        "not_an_object": (with_(define=[1]), "define", "expected an object"),
        "too_deep": (with_(define={f"d{i}": f"d{i + 1} + 1" for i in range(20)} | {"d20": 1}),
                     "define.d0", "nested more than 16 deep"),
    }
    with tempfile.TemporaryDirectory() as d:
        for name, (scene, where, text) in bad.items():
            path = write(d, "b", scene)
            expect_one_line_error("describe", path, code=2, contains=(where, text))
        # A defined rotation that fails only when evaluated (a zero axis at every t): the element
        # that uses it, with its line and column, and the definition's name.
        path = write(d, "b", {"name": "b", "define": {
            "R": {"axis_angle": {"axis": [0, 0, "t - t"], "angle": 1}}},
            "elements": [{"type": "frame", "rotation": "R"}]})
        expect_one_line_error("render", path, "-o", os.path.join(d, "b.png"), code=2,
                              contains=("b.json.elements[0] (line ", "rotation 'R' of \"define\"",
                                        "zero axis"))
        check(not os.path.exists(os.path.join(d, "b.png")), "a failed render wrote its output")


@case
def definitions_render_as_written_out():
    """A scene with definitions draws the same pixels as the same scene written out."""
    defined = {"name": "d", "parameters": [P],
               "define": {"phi": "a + t", "u": "normalize([1, 2, 3])",
                          "R": {"axis_angle": {"axis": "u", "angle": "phi"}},
                          "S": {"compose": ["R", {"rotvec": [0, 0.3, 0]}]}},
               "caption": "φ = {phi / deg:.1f}°",
               "elements": [{"type": "frame", "rotation": "S"},
                            {"type": "trail", "rotation": "R", "point": "u + [1, 0, 0]"},
                            {"type": "arrow", "to": "2 * u * cos(phi)"}]}
    inline = json.loads(json.dumps(defined)
                        .replace('"rotation": "S"', '"rotation": {"compose": [{"axis_angle": {"axis": '
                                 '"normalize([1, 2, 3])", "angle": "a + t"}}, {"rotvec": [0, 0.3, 0]}]}')
                        .replace('"rotation": "R"', '"rotation": {"axis_angle": {"axis": '
                                 '"normalize([1, 2, 3])", "angle": "a + t"}}')
                        .replace('"u + [1, 0, 0]"', '"(normalize([1, 2, 3])) + [1, 0, 0]"')
                        .replace('"2 * u * cos(phi)"', '"2 * (normalize([1, 2, 3])) * cos((a + t))"')
                        .replace("{phi / deg", "{(a + t) / deg"))
    del inline["define"]
    with tempfile.TemporaryDirectory() as d:
        images = []
        for name, scene in (("defined", defined), ("inline", inline)):
            path = write(d, name, scene)
            out = os.path.join(d, name + ".png")
            expect_ok("render", path, "--size", "160x90", "--set", "a=0.7", "-q", "-o", out)
            images.append(cli_test.png_pixels(out))
        check(images[0] == images[1], "definitions change the pixels")
        blank = images[0][0]
        check(any(row != blank for row in images[0]), "the figure is blank")


@case
def new_writes_starter_and_copies():
    with tempfile.TemporaryDirectory() as d:
        expect_ok("new", "first figure.json", cwd=d)
        path = os.path.join(d, "first figure.json")
        with open(path, encoding="utf-8") as f:
            scene = json.load(f)
        check(scene["$schema"] == "rotviz-scene.schema.json" and scene["name"] == "first-figure",
              str(scene)[:200])
        kinds = [(e["type"], e.get("style", "body")) for e in scene["elements"]]
        check(("frame", "world") in kinds and ("frame", "body") in kinds, str(kinds))
        check([p["type"] for p in scene["parameters"]] == ["angle"], "one angle parameter")
        check(scene["title"] and scene["caption"], "title and caption")
        out, _ = expect_ok("describe", path)
        check("angle" in out, out)
        expect_ok("render", path, "--size", "160x90", "-q", "-o", os.path.join(d, "f.png"))
        # A copy keeps the preset's figure under the new name.
        expect_ok("new", "mine.json", "--from", "composition", cwd=d)
        with open(os.path.join(d, "mine.json"), encoding="utf-8") as f:
            copy = json.load(f)
        check(copy["name"] == "mine" and copy["define"]["R_AD"], str(copy)[:200])
        for name in ("mine", "composition"):
            scene_arg = os.path.join(d, "mine.json") if name == "mine" else "composition"
            expect_ok("render", scene_arg, "--size", "160x90", "-q", "-o", os.path.join(d, name + ".png"))
        check(cli_test.png_pixels(os.path.join(d, "mine.png")) ==
              cli_test.png_pixels(os.path.join(d, "composition.png")), "the copy draws the preset")


@case
def schema_of_manifests_and_where_new_points():
    """`rotviz schema --manifest` prints the test manifest's schema, the committed
    docs/test-manifest.schema.json itself (issue 29); `rotviz new` says how to write the schema
    its "$schema" names when it is not beside the file yet."""
    code, out, err = run("schema", "--manifest")
    committed = os.path.join(cli_test.SOURCE, "docs", "test-manifest.schema.json")
    with open(committed, encoding="utf-8") as f:
        check(code == 0 and out == f.read(), f"`rotviz schema --manifest` is not {committed}: exit {code} {err}")
    manifest_schema = json.loads(out)
    jsonschema.Draft7Validator.check_schema(manifest_schema)
    with open(os.path.join(cli_test.SOURCE, "tests", "figures.json"), encoding="utf-8") as f:
        check(not list(jsonschema.Draft7Validator(manifest_schema).iter_errors(json.load(f))),
              "tests/figures.json does not validate against it")
    code, scene_out, _ = run("schema")
    check(code == 0 and json.loads(scene_out) != manifest_schema, "schema without --manifest is the scene's")
    with tempfile.TemporaryDirectory() as d:
        code, out, err = run("new", os.path.join(d, "a.json"))
        schema_path = os.path.join(d, "rotviz-scene.schema.json")
        check(code == 0 and err == f"wrote {d}/a.json; for an editor's completion write the schema its "
              f"\"$schema\" names: rotviz schema > {schema_path}\n", f"new said {err!r}")
        # Doing what it says puts the schema where the file's "$schema" points.
        with open(schema_path, "w", encoding="utf-8") as f:
            f.write(scene_out)
        with open(os.path.join(d, "a.json"), encoding="utf-8") as f:
            scene = json.load(f)
        check(os.path.join(d, scene["$schema"]) == schema_path, scene["$schema"])
        jsonschema.Draft202012Validator(json.loads(scene_out)).validate(scene)
        code, out, err = run("new", os.path.join(d, "b.json"))
        check(code == 0 and err == f"wrote {d}/b.json (its \"$schema\", {schema_path}, is beside it)\n",
              f"new said {err!r}")


@case
def new_refuses_bad_input():
    with tempfile.TemporaryDirectory() as d:
        existing = os.path.join(d, "taken.json")
        with open(existing, "w") as f:
            f.write("precious")
        expect_one_line_error("new", existing, code=2, contains=("already exists",))
        with open(existing) as f:
            check(f.read() == "precious", "an existing file was changed")
        expect_one_line_error("new", existing, "--from", "composition", code=2,
                              contains=("already exists",))
        expect_one_line_error("new", os.path.join(d, "x.txt"), code=2, contains=(".json",))
        expect_one_line_error("new", os.path.join(d, "y.json"), "--from", "compositon", code=2,
                              contains=("unknown preset", "composition"))
        expect_one_line_error("new", os.path.join(d, "no", "dir", "z.json"), code=2,
                              contains=("z.json",))
        expect_one_line_error("new", code=2)
        expect_one_line_error("new", os.path.join(d, "w.json"), "--from", code=2)
        left = sorted(os.listdir(d))
        check(left == ["taken.json"], f"files left behind: {left}")


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
