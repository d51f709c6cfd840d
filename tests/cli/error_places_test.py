#!/usr/bin/python3
"""Every error points at its place (issue 29, item 1): a table of broken scene files and test
manifests, one per field and kind of break, each message checked whole.

Usage: error_places_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)

Each case is a file's text, the command run on it (from the file's folder, so the message names
it as written) and the one line expected, with
- ({at:X}) the line and column where the text X begins in the file, ({after:X}) where the
  text after X begins (spaces skipped: the JSON value of a key written as X), computed here
  from the file's text (X may hold braces: it ends at the first "})");
- {keys:DEF} the keys of a field table in table order (KEYS), checked to be those of the
  $defs entry DEF of `rotviz schema` (the scene's own with DEF "scene");
- {dym:NAME|CANDIDATES} the suggestions that docs/scene-format.md ("Suggestions") promises:
  Levenshtein distance at most 3, or NAME a prefix, closest first (ties in alphabetical order),
  at most 3, computed here.
"""
import json
import os
import re
import sys
import tempfile

import cli_test
from cli_test import check, run

CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


def schema():
    rc, out, err = run("schema")
    check(rc == 0, err)
    return json.loads(out)


def levenshtein(a, b):
    row = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        diagonal, row[0] = row[0], i
        for j in range(1, len(b) + 1):
            up = row[j]
            row[j] = min(row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1]))
            diagonal = up
    return row[len(b)]


def dym(name, candidates):
    scored = []
    for c in candidates:
        prefix = bool(name) and c.startswith(name)
        d = levenshtein(name, c)
        if d <= 3 or prefix:
            scored.append((0 if prefix else d, c))
    scored.sort()  # by distance, then by name
    close = [c for _, c in scored[:3]]
    return f" (did you mean {', '.join(close)}?)" if close else ""


def line_column(text, offset):
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return f"line {line}, column {column}"


def expand(expected, text, defs):
    def at(m):
        kind, arg = m.group(1), m.group(2)
        if kind in ("at", "after"):
            i = text.find(arg)
            check(i >= 0 and text.find(arg, i + 1) < 0, f"{arg!r} is not once in the file:\n{text}")
            if kind == "after":
                i += len(arg)
                while text[i] in " \n":
                    i += 1
            return line_column(text, i)
        if kind == "keys":
            check(set(KEYS[arg].split(", ")) == set(defs[arg]["properties"]),
                  f"the keys of {arg} are not the schema's: {sorted(defs[arg]['properties'])}")
            return KEYS[arg]
        if kind == "dym":
            name, candidates = arg.split("|", 1)
            return dym(name, candidates.split(",") if candidates else [])
        raise AssertionError(kind)
    expected = re.sub(r"\{(at|after):(.*?)\}(?=\))", at, expected)
    return re.sub(r"\{(keys|dym):([^{}]*)\}", at, expected)


def S(**top):
    """A scene file's text: the name first, one key a line, nested values on one line."""
    scene = {"name": "b", **top}
    return "{\n" + ",\n".join(f" {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)}"
                               for k, v in scene.items()) + "\n}\n"


def E(**fields):
    return S(elements=[fields])


P = {"name": "alpha", "type": "angle", "default": 0}
ROT = {"axis_angle": {"axis": [0, 0, 1], "angle": "t"}}
ELEMENTS = ["frame", "arrow", "axis", "sphere", "tube", "trail", "ring", "gimbal", "sphere_grid",
            "orbit", "patch", "quaternion_path", "label"]
FUNCTIONS = ["sin", "cos", "tan", "asin", "acos", "atan", "sqrt", "abs", "floor", "atan2", "min",
             "max", "clamp", "lerp", "smoothstep", "norm", "dot", "cross", "normalize", "vec", "x",
             "y", "z"]
STANDARD = ["camera.projection", "camera.azimuth", "camera.elevation", "camera.distance",
            "camera.fov", "camera.target", "labels", "title"]


def in_scope(*parameters):
    """The names an expression of a scene may read at a frame (no definitions here)."""
    return ",".join(["t", "frame", "frames", "time", "pi", "tau", "deg", *parameters, *STANDARD])


KEYS = {  # the field tables' keys in table order (what "allowed:" lists)
    "parameter": "name, type, default, description, min, max, choices",
    "camera": "projection, azimuth, elevation, distance, fov, target",
    "timeline": "frames, duration, fps, loop, still, tracks",
    "element.frame": "type, visible, rotation, origin, scale, style, labels",
}
KEYS["scene"] = ("name, title, caption, description, parameters, readout, table, labels, show_title, "
                 "timeline, camera, lights, ambient, elements, define, $schema")
TOP = KEYS["scene"].replace(", ", ",")
NAME_RULE = "1 to 64 of the characters A-Z a-z 0-9 - _ ., not starting with '.'"
COLOURS = ("use #rrggbb, #rrggbbaa or one of x, y, z, x-muted, y-muted, z-muted, trail-x, "
           "trail-y, trail-z, axis, warning, neutral, point")

# name: (file text, command, the message after "rotviz: ")
SCENES = {
    # --- the scene object -----------------------------------------------------------------
    "key_typo": (S(titel="x"), "describe",
                 "b.json ({after:\"titel\":}): unknown key 'titel'{dym:titel|" + TOP + "} (allowed: {keys:scene})"),
    "missing_name": ('{"elements": []}\n', "describe",
                     "b.json: missing key 'name' (the scene's name, also the default output file renders/NAME.png)"),
    "name_not_a_string": ('{"name": 5}\n', "describe", "b.json.name ({after:\"name\":}): expected a string"),
    "name_with_a_slash": ('{"name": "a/b"}\n', "describe",
                          "b.json.name ({after:\"name\":}): 'a/b' is not allowed (" + NAME_RULE + ")"),
    "name_hidden": ('{"name": ".b"}\n', "describe",
                    "b.json.name ({after:\"name\":}): '.b' is not allowed (" + NAME_RULE + ")"),
    "name_empty": ('{"name": ""}\n', "describe",
                   "b.json.name ({after:\"name\":}): '' is not allowed (" + NAME_RULE + ")"),
    "title_too_long": (S(title="t" * 65537), "describe",
                       "b.json.title ({after:\"title\":}): 65537 bytes; the limit is 65536"),
    "name_too_long": ('{"name": "' + "n" * 65 + '"}\n', "describe",
                      "b.json.name ({after:\"name\":}): '" + "n" * 64 + "…' is not allowed (" + NAME_RULE + ")"),
    "title_not_a_string": (S(title=3), "describe", "b.json.title ({after:\"title\":}): expected a string"),
    "caption_not_a_string": (S(caption=[1]), "describe",
                             "b.json.caption ({after:\"caption\":}): expected a string"),
    "caption_unclosed_field": (S(caption="a {t"), "describe",
                               "b.json.caption ({after:\"caption\":}): '{' at column 3 is never closed"),
    "labels_not_a_boolean": (S(labels="yes"), "describe",
                             "b.json.labels ({after:\"labels\":}): expected true or false"),
    "schema_not_a_string": (S(**{"$schema": 5}), "describe",
                            "b.json.$schema ({after:\"$schema\":}): expected a string"),
    "ambient_bad_expression": (S(ambient="1 +"), "describe",
                               "b.json.ambient ({after:\"ambient\": \"1 +}): expression '1 +', column 4: expected a number, a name or '('"),
    "ambient_unknown_name": (S(ambient="0.5 * glow"), "describe",
                             "b.json.ambient ({at:glow}): expression '0.5 * glow', column 7: unknown name 'glow'"),
    "parameters_not_a_list": (S(parameters={}), "describe",
                              "b.json.parameters ({after:\"parameters\":}): expected a list of at most 1000 objects"),
    "elements_not_a_list": (S(elements={}), "describe",
                            "b.json.elements ({after:\"elements\":}): expected a list of at most 10000 objects"),
    "five_lights": (S(lights=[{"direction": [0, 0, 1]}] * 5), "describe",
                    "b.json.lights ({after:\"lights\":}): 5 entries; the limit is 4"),
    "light_without_direction": (S(lights=[{"intensity": 1}]), "describe",
                                "b.json.lights[0] ({at:{\"intensity\"}): missing key 'direction' (towards the light, in world coordinates)"),
    "light_direction_zero_length": (S(lights=[{"direction": [0, 0]}]), "describe",
                                    "b.json.lights[0].direction ({after:\"direction\":}): expected [x, y, z] or an expression string"),
    # --- parameters -------------------------------------------------------------------------
    "parameter_without_default": (S(parameters=[{"name": "a", "type": "angle"}]), "describe",
                                  "b.json.parameters[0] ({at:{\"name\": \"a\"}): missing key 'default' (the value: a number or constant expression, true/false, [x, y, z] or a choice)"),
    "parameter_of_unknown_type": (S(parameters=[{**P, "type": "angel"}]), "describe",
                                  "b.json.parameters[0].type ({after:\"type\":}): unknown value 'angel'{dym:angel|number,angle,integer,boolean,vec3,choice} (allowed: number, angle, integer, boolean, vec3, choice)"),
    "parameter_key_typo": (S(parameters=[{**P, "descripton": "x"}]), "describe",
                           "b.json.parameters[0] ({after:\"descripton\":}): unknown key 'descripton'{dym:descripton|name,type,default,description,min,max,choices} (allowed: {keys:parameter})"),
    "choice_without_choices": (S(parameters=[{"name": "c", "type": "choice", "default": "a"}]), "describe",
                               "b.json.parameters[0] ({at:{\"name\": \"c\"}): a choice parameter needs \"choices\""),
    "choices_empty": (S(parameters=[{"name": "c", "type": "choice", "default": "a", "choices": []}]), "describe",
                      "b.json.parameters[0].choices ({after:\"choices\":}): expected 1 to 100 strings (a choice parameter's values), got 0"),
    "boolean_default_not_boolean": (S(parameters=[{"name": "f", "type": "boolean", "default": 1}]), "describe",
                                    "b.json.parameters[0].default ({after:\"default\":}): expected true or false"),
    "default_outside_range_in_degrees": (
        S(parameters=[{"name": "alpha", "type": "angle", "default": "400 * deg", "min": "-360 * deg", "max": "360 * deg"}]),
        "describe",
        "b.json.parameters[0].default ({after:\"default\":}): '400 * deg': parameter 'alpha' = 6.98132 (400°) is outside its range [-6.28319 (-360°), 6.28319 (360°)]"),
    "min_bad_expression": (S(parameters=[{**P, "min": "1 +"}]), "describe",
                           "b.json.parameters[0].min ({after:\"min\": \"1 +}): expression '1 +', column 4: expected a number, a name or '('"),
    "parameter_declared_twice": (S(parameters=[P, P]), "describe",
                                 "b.json.parameters[1].name ({at:\"alpha\", \"type\": \"angle\", \"default\": 0}]}): parameter 'alpha' is declared twice"),
    "parameter_reserved": (S(parameters=[{"name": "labels", "type": "boolean", "default": True}]), "describe",
                           "b.json.parameters ({after:\"parameters\":}): parameter 'labels' is reserved (every scene has it)"),
    # --- camera -------------------------------------------------------------------------------
    "camera_key_typo": (S(camera={"azimut": 1}), "describe",
                        "b.json.camera ({after:\"azimut\":}): unknown key 'azimut'{dym:azimut|projection,azimuth,elevation,distance,fov,target} (allowed: {keys:camera})"),
    "camera_not_an_object": (S(camera=3), "describe", "b.json.camera ({after:\"camera\":}): expected an object"),
    "camera_projection_unknown": (S(camera={"projection": "orthographc"}), "describe",
                                  "b.json.camera.projection ({after:\"projection\":}): unknown value 'orthographc'{dym:orthographc|perspective,orthographic} (allowed: perspective, orthographic)"),
    "camera_elevation_number_out_of_range": (S(camera={"elevation": 2.0}), "describe",
                                             "b.json.camera.elevation ({after:\"elevation\":}): 2 is outside [-1.55, 1.55]"),
    "camera_elevation_degrees_out_of_range": (S(camera={"elevation": "100 * deg"}), "describe",
                                              "b.json.camera.elevation ({after:\"elevation\":}): '100 * deg': parameter 'camera.elevation' = 1.74533 (100°) is outside its range [-1.55 (-88.8085°), 1.55 (88.8085°)]"),
    "camera_distance_bad_expression": (S(camera={"distance": "6.5 +"}), "describe",
                                       "b.json.camera.distance ({after:\"distance\": \"6.5 +}): expression '6.5 +', column 6: expected a number, a name or '('"),
    "camera_distance_expression_out_of_range": (S(camera={"distance": "0.01 * 2"}), "describe",
                                                "b.json.camera.distance ({after:\"distance\":}): '0.01 * 2': parameter 'camera.distance' = 0.02 is outside its range [0.1, 1000]"),
    "camera_target_of_two": (S(camera={"target": [1, 0]}), "describe",
                             "b.json.camera.target ({after:\"target\":}): expected [x, y, z] or an expression string"),
    # --- timeline -----------------------------------------------------------------------------
    "timeline_fps_zero": (S(timeline={"fps": 0}), "describe", "b.json.timeline.fps ({after:\"fps\":}): 0 is outside (0, 240]"),
    "timeline_fps_too_high": (S(timeline={"fps": 500}), "describe", "b.json.timeline.fps ({after:\"fps\":}): 500 is outside (0, 240]"),
    "timeline_frames_and_duration": (S(timeline={"frames": 10, "duration": 2}), "describe",
                                     "b.json.timeline ({after:\"timeline\":}): give \"frames\" or \"duration\", not both"),
    "timeline_zero_frames": (S(timeline={"frames": 0}), "describe", "b.json.timeline.frames ({after:\"frames\":}): 0 is outside [1, 100000]"),
    "timeline_frames_reads_frame": (S(timeline={"frames": "frame"}), "describe",
                                    "b.json.timeline.frames ({at:frame\"}): expression 'frame', column 1: unknown name 'frame': 'frame' is a variable of each frame, and \"frames\" decides how many frames there are, so it is read before any frame: use parameters and numbers here"),
    "timeline_frames_name_typo": (S(parameters=[{"name": "count", "type": "integer", "default": 10}], timeline={"frames": "2 * cuont"}), "describe",
                                  "b.json.timeline.frames ({at:cuont}): expression '2 * cuont', column 5: unknown name 'cuont'{dym:cuont|" + in_scope("count") + "}"),
    "timeline_loop_not_boolean": (S(timeline={"loop": "yes"}), "describe",
                                  "b.json.timeline.loop ({after:\"loop\":}): expected true or false"),
    "timeline_key_typo": (S(timeline={"frame": 10}), "describe",
                          "b.json.timeline ({after:\"frame\":}): unknown key 'frame'{dym:frame|frames,duration,fps,loop,still,tracks} (allowed: {keys:timeline})"),
    "timeline_tracks_not_a_list": (S(timeline={"tracks": {}}), "describe",
                                   "b.json.timeline.tracks ({after:\"tracks\":}): expected a list of objects"),
    # --- elements -----------------------------------------------------------------------------
    "element_not_an_object": (S(elements=[3]), "describe", "b.json.elements[0] ({at:3]}): expected an object"),
    "element_without_type": (E(to=[1, 0, 0]), "describe",
                             "b.json.elements[0] ({at:{\"to\"}): missing key 'type' (one of " + ", ".join(ELEMENTS) + ")"),
    "element_type_typo": (E(type="arow"), "describe",
                          "b.json.elements[0].type ({after:\"type\":}): unknown element type 'arow'{dym:arow|" + ",".join(ELEMENTS) + "} (allowed: " + ", ".join(ELEMENTS) + ")"),
    "element_type_not_a_string": (E(type=5), "describe",
                                  "b.json.elements[0].type ({after:\"type\":}): unknown element type '5'{dym:5|" + ",".join(ELEMENTS) + "} (allowed: " + ", ".join(ELEMENTS) + ")"),
    "frame_key_typo": (E(type="frame", orgin=[0, 0, 0]), "describe",
                       "b.json.elements[0] ({after:\"orgin\":}): unknown key 'orgin'{dym:orgin|type,visible,rotation,origin,scale,style,labels} (allowed: {keys:element.frame})"),
    "frame_style_unknown": (E(type="frame", style="wrld"), "describe",
                            "b.json.elements[0].style ({after:\"style\":}): unknown value 'wrld'{dym:wrld|body,world} (allowed: body, world)"),
    "frame_two_labels": (E(type="frame", labels=["x", "y"]), "describe",
                         "b.json.elements[0].labels ({after:\"labels\":}): expected exactly 3 strings (the texts at the x, y and z tips, e.g. x′ y′ z′), got 2"),
    "frame_label_not_a_string": (E(type="frame", labels=["x", "y", 3]), "describe",
                                 "b.json.elements[0].labels[2] ({at:3]}): expected a string"),
    "arrow_without_to": (E(type="arrow"), "describe",
                         "b.json.elements[0] ({at:{\"type\"}): missing key 'to' (the tip)"),
    "colour_short_hex": (E(type="arrow", to=[1, 0, 0], color="#12"), "describe",
                         "b.json.elements[0].color ({after:\"color\":}): unknown colour '#12': " + COLOURS),
    "colour_not_a_string": (E(type="arrow", to=[1, 0, 0], color=7), "describe",
                            "b.json.elements[0].color ({after:\"color\":}): expected a colour name or \"#rrggbb\""),
    "visible_an_object": (E(type="arrow", to=[1, 0, 0], visible={}), "describe",
                          "b.json.elements[0].visible ({after:\"visible\":}): expected a number or an expression string"),
    "vector_of_two": (E(type="arrow", to=[1, 0]), "describe",
                      "b.json.elements[0].to ({after:\"to\":}): expected [x, y, z] or an expression string"),
    "vector_component_boolean": (E(type="arrow", to=[1, True, 0]), "describe",
                                 "b.json.elements[0].to[1] ({at:true}): expected a number or an expression string"),
    "vector_bad_expression": (E(type="arrow", to="[1, 0 0]"), "describe",
                              "b.json.elements[0].to ({at:0]}): expression '[1, 0 0]', column 7: expected ','"),
    "sphere_occluder_not_boolean": (E(type="sphere", occluder="yes"), "describe",
                                    "b.json.elements[0].occluder ({after:\"occluder\":}): expected true or false"),
    "tube_of_one_point": (E(type="tube", points=[[0, 0, 0]]), "describe",
                          "b.json.elements[0].points ({after:\"points\":}): expected 2 to 20000 points (the points, in order), got 1"),
    "trail_without_point": (E(type="trail", rotation=ROT), "describe",
                            "b.json.elements[0] ({at:{\"type\"}): missing key 'point' (the body point traced)"),
    "trail_samples_out_of_range": (E(type="trail", rotation=ROT, point=[1, 0, 0], samples=1), "describe",
                                   "b.json.elements[0].samples ({after:\"samples\":}): 1 is outside [2, 20000]"),
    "gimbal_angles_and_rotation": (E(type="gimbal", sequence="ZYZ", angles=[0, 0, 0], rotation="identity"), "describe",
                                   "b.json.elements[0] ({at:{\"type\"}): give \"angles\" or \"rotation\", not both"),
    "gimbal_neither": (E(type="gimbal", sequence="ZYZ"), "describe",
                       "b.json.elements[0] ({at:{\"type\"}): needs one of \"angles\", \"rotation\""),
    "gimbal_branch_without_rotation": (E(type="gimbal", sequence="ZYZ", angles=[0, 0, 0], branch="alternate"), "describe",
                                       "b.json.elements[0] ({at:{\"type\"}): \"branch\" needs \"rotation\""),
    "gimbal_branch_unknown": (E(type="gimbal", sequence="ZYZ", rotation="identity", branch="alternat"), "describe",
                              "b.json.elements[0].branch ({after:\"branch\":}): unknown value 'alternat'{dym:alternat|canonical,alternate} (allowed: canonical, alternate)"),
    "gimbal_sequence_not_a_string": (E(type="gimbal", sequence=1, angles=[0, 0, 0]), "describe",
                                     "b.json.elements[0].sequence ({after:\"sequence\":}): expected a string"),
    "patch_theta_of_three": (E(type="patch", theta=[0, 1, 2]), "describe",
                             "b.json.elements[0].theta ({after:\"theta\":}): expected exactly 2 numbers or expressions ([θ0, θ1], 0 ≤ θ0 < θ1 ≤ π), got 3"),
    "label_without_text": (E(type="label", at=[0, 0, 0]), "describe",
                           "b.json.elements[0] ({at:{\"type\"}): missing key 'text' (the text, with {expression} fields)"),
    "table_row_of_numbers": (S(table={"columns": ["a"], "rows": [[1]]}), "describe",
                             "b.json.table.rows[0][0] ({at:1]]}): expected a string"),
    "table_row_too_short": (S(table={"columns": ["a", "b"], "rows": [["x"]]}), "describe",
                            "b.json.table.rows[0] ({at:[\"x\"]}): 1 cells for 2 columns"),
    # --- expressions evaluated at render time ----------------------------------------------------
    "element_unknown_name": (S(parameters=[P], elements=[{"type": "arrow", "to": "[cos(alpah), 0, 0]"}]), "render",
                             "b.json.elements[0].to ({at:alpah}): expression '[cos(alpah), 0, 0]', column 6: unknown name 'alpah'{dym:alpah|" + in_scope("alpha") + "}"),
    "element_unknown_function": (E(type="arrow", to="[sinn(t), 0, 0]"), "render",
                                 "b.json.elements[0].to ({at:sinn}): expression '[sinn(t), 0, 0]', column 2: unknown function 'sinn'{dym:sinn|" + ",".join(FUNCTIONS) + "}"),
    "element_number_for_vector": (E(type="arrow", to="2 * t"), "render",
                                  "b.json.elements[0].to ({after:\"to\":}): expression '2 * t': expected a vector [x, y, z], got a number"),
    "caption_unknown_name": (S(parameters=[P], caption="angle {alpah}"), "render",
                             "b.json.caption ({at:alpah}): expression 'alpah', column 1: unknown name 'alpah'{dym:alpah|" + in_scope("alpha") + "}"),
}

MANIFEST_KEYS = ("name, description, scene, set, degrees, frame, frames, size, transparent, "
                 "supersample, tolerance, golden")


def M(**fields):
    return json.dumps({"figures": [{"name": "a", "scene": "rotating-frame", "size": "32x18", **fields}]}, indent=1) + "\n"


TOLERANCE_KEYS = "max_channel, max_fraction"
COMMON_KEYS = "set, degrees, size, transparent, supersample, tolerance"
WHOLE_FRAME = "expected a whole number in [0, 99999]"  # scene_limits.hpp's kMaxFrames - 1

MANIFESTS = {
    # --- keys, with suggestions, at every level ---------------------------------------------------
    "manifest_key_typo": (M(frmae=3), "test",
                          "m.json: figures[0] ({after:\"frmae\":}): unknown key 'frmae'{dym:frmae|" + MANIFEST_KEYS.replace(", ", ",") + "} (allowed: " + MANIFEST_KEYS + ")"),
    "manifest_top_key_typo": ('{"figure": []}\n', "test",
                              "m.json ({after:\"figure\":}): unknown key 'figure'{dym:figure|$schema,defaults,figures} (allowed: $schema, defaults, figures)"),
    "manifest_defaults_key_typo": ('{"defaults": {"sise": "64x36"},\n "figures": [{"name": "a", "scene": "rotating-frame"}]}\n', "test",
                                   "m.json: defaults ({after:\"sise\":}): unknown key 'sise'{dym:sise|" + COMMON_KEYS.replace(", ", ",") + "} (allowed: " + COMMON_KEYS + ")"),
    "manifest_tolerance_key_typo": (M(tolerance={"max_chanel": 4}), "test",
                                    "m.json: figures[0].tolerance ({after:\"max_chanel\":}): unknown key 'max_chanel'{dym:max_chanel|" + TOLERANCE_KEYS.replace(", ", ",") + "} (allowed: " + TOLERANCE_KEYS + ")"),
    # --- types and ranges, at the value ---------------------------------------------------------
    "manifest_size_a_number": (M(size=640), "test",
                               "m.json: figures[0].size ({after:\"size\":}): expected a string \"WIDTHxHEIGHT\", e.g. \"640x360\", got 640"),
    "manifest_defaults_size_a_number": ('{"defaults": {"size": 640},\n "figures": [{"name": "a", "scene": "rotating-frame"}]}\n', "test",
                                        "m.json: defaults.size ({after:\"size\":}): expected a string \"WIDTHxHEIGHT\", e.g. \"640x360\", got 640"),
    "manifest_description_a_number": (M(description=5), "test",
                                      "m.json: figures[0].description ({after:\"description\":}): expected a string, got number"),
    "manifest_transparent_a_string": (M(transparent="yes"), "test",
                                      "m.json: figures[0].transparent ({after:\"transparent\":}): expected true or false"),
    "manifest_frame_a_string": (M(frame="3"), "test",
                                "m.json: figures[0].frame ({after:\"frame\":}): " + WHOLE_FRAME),
    "manifest_frames_item_a_string": (M(frames=[0, "x"]), "test",
                                      "m.json: figures[0].frames[1] ({at:\"x\"}): " + WHOLE_FRAME),
    "manifest_supersample_too_large": (M(supersample=9), "test",
                                       "m.json: figures[0].supersample ({after:\"supersample\":}): expected a whole number in [1, 4]"),
    "manifest_max_fraction_too_large": (M(tolerance={"max_fraction": 2}), "test",
                                        "m.json: figures[0].tolerance.max_fraction ({after:\"max_fraction\":}): expected a number in [0, 1]"),
    "manifest_set_value_an_object": (M(set={"angle": {"deg": 3}}), "test",
                                     "m.json: figures[0].set.angle ({after:\"angle\":}): expected a number, true or false, a string or [x, y, z]"),
    "manifest_golden_not_png": (M(golden="goldens/a.jpg"), "test",
                                "m.json: figures[0].golden ({after:\"golden\":}): 'goldens/a.jpg' is not a .png file"),
    "manifest_duplicate_name": ('{"figures": [{"name": "a", "scene": "rotating-frame"},\n {"name":  "a", "scene": "euler-gimbal"}]}\n', "test",
                                "m.json: figures[1].name ({after:\"name\":  }): 'a' is also the name of figures[0]; names must be unique"),
}


def run_table(table, name_of_file):
    defs = schema()["$defs"]
    defs["scene"] = schema()
    failures = []
    with tempfile.TemporaryDirectory() as d:
        for name, (text, command, expected) in table.items():
            path = os.path.join(d, name_of_file)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            args = [command, name_of_file]
            if command == "render":
                args += ["-o", "out.png", "--size", "64x36"]
            rc, out, err = run(*args, cwd=d)
            want = "rotviz: " + expand(expected, text, defs) + "\n"
            if rc != 2 or err != want:
                failures.append(f"{name}: exit {rc}\n  got:  {err!r}\n  want: {want!r}")
            check(not os.path.exists(os.path.join(d, "out.png")), f"{name}: a failed render wrote its output")
    check(not failures, f"{len(failures)} of {len(table)} messages differ:\n" + "\n".join(failures))


@case
def broken_scenes_name_their_place():
    check(len(SCENES) >= 60, f"only {len(SCENES)} broken scenes")
    run_table(SCENES, "b.json")


@case
def broken_manifests_name_their_place():
    run_table(MANIFESTS, "m.json")


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
