#!/usr/bin/env python3
"""Checks `capkit analyse` results against the published schema (docs/analysis.schema.json).

  validate_analysis.py SCHEMA DIR
      Every *.json under DIR must be a valid capkit-analysis/1 result. Prints one line per
      violation, "FILE: at PATH: MESSAGE", and fails when there is any, or when DIR holds no
      result of a human model or none of a robot (then nothing was checked).

  validate_analysis.py --rejects SCHEMA DIR
      The validator's own test: broken copies of a human and a robot result from DIR (posture
      missing, a metric with neither its set nor an error, ...) must each be rejected, naming the
      violation; fails naming every broken result the schema lets through.
"""
import copy
import json
import pathlib
import sys

import jsonschema


def pointer(error):
    """Where the violation is, as "/a/0/b" ("/" for the root)."""
    return "/" + "/".join(str(p) for p in error.absolute_path)


def describe(error):
    """The validator's message, shortened to 200 characters."""
    return error.message if len(error.message) <= 200 else error.message[:200] + "..."


def violations(validator, document):
    """The violations, ordered by where they are."""
    return sorted(validator.iter_errors(document), key=lambda e: list(map(str, e.absolute_path)))


def load(schema_path, directory):
    schema = json.loads(pathlib.Path(schema_path).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    files = sorted(pathlib.Path(directory).rglob("*.json"))
    return jsonschema.Draft202012Validator(schema), [(f, json.loads(f.read_text())) for f in files]


def kinds(results):
    """The first result of each model kind that holds a polytope and an ellipsoid (a model without
    muscles has neither: its sets are errors)."""
    first = {}
    for path, document in results:
        kind = document.get("model", {}).get("kind") if isinstance(document, dict) else None
        metrics = document.get("metrics", {}).values() if isinstance(document, dict) else []
        if not (any("vertices" in m for m in metrics) and any("radii" in m for m in metrics)):
            continue
        first.setdefault(kind, (path, document))
    return first


def validate(schema_path, directory):
    validator, results = load(schema_path, directory)
    failed = False
    for path, document in results:
        for error in violations(validator, document):
            print(f"{path}: at {pointer(error)}: {describe(error)}")
            failed = True
    found = kinds(results)
    for kind in ("musculoskeletal", "robot"):
        if kind not in found:
            print(f"{directory}: holds no result of a {kind} model (the apps tests write them there)")
            failed = True
    if not failed:
        print(f"{len(results)} results in {directory} follow {schema_path}")
    return 1 if failed else 0


def first_polytope_metric(document):
    return next(name for name, m in document["metrics"].items() if "vertices" in m)


def first_ellipsoid_metric(document):
    return next(name for name, m in document["metrics"].items() if "radii" in m)


# Each mutation: (what it breaks, the kind it applies to or None for both, the edit, a phrase the
# validator's message must contain).
def drop(*keys):
    def edit(d):
        target = d
        for k in keys[:-1]:
            target = target[k]
        del target[keys[-1]]
    return edit


def set_value(value, *keys):
    def edit(d):
        target = d
        for k in keys[:-1]:
            target = target[k]
        target[keys[-1]] = value
    return edit


def strip_polytope(d):
    name = first_polytope_metric(d)
    d["metrics"][name] = {"set": d["metrics"][name]["set"]}


def polytope_and_error(d):
    d["metrics"][first_polytope_metric(d)]["error"] = "both a set and an error"


def ellipsoid_as_polytope(d):
    d["metrics"]["force_ellipsoid"] = copy.deepcopy(d["metrics"][first_polytope_metric(d)])


def negative_radius(d):
    d["metrics"][first_ellipsoid_metric(d)]["radii"][0] = -1.0


def old_robot_layout(d):
    """The robot layout before capkit-analysis/1: coordinates and q at the top, no posture."""
    posture = d.pop("posture")
    d["coordinates"], d["q"] = posture["coordinates"], posture["q"]


MUTATIONS = [
    ("posture missing", None, drop("posture"), "'posture' is a required property"),
    ("the robot layout before the schema", "robot", old_robot_layout, "'posture' is a required property"),
    ("format missing", None, drop("format"), "'format' is a required property"),
    ("another format", None, set_value("capkit-analysis/2", "format"), "'capkit-analysis/1' was expected"),
    ("model.kind missing", None, drop("model", "kind"), "'kind' is a required property"),
    ("posture.q not numbers", None, set_value(["a"], "posture", "q"), "'a' is not of type 'number'"),
    ("J6 with 3 rows", None, lambda d: d.__setitem__("J6", d["J6"][:3]), "is too short"),
    ("a metric without its set or an error", None, strip_polytope, "'vertices' is a required property"),
    ("a metric with a set and an error", None, polytope_and_error, "should not be valid under"),
    ("an ellipsoid entry holding a polytope", None, ellipsoid_as_polytope, "'radii' is a required property"),
    ("a negative radius", None, negative_radius, "-1.0 is less than the minimum of 0"),
    ("a metric of an unknown name", None, set_value({"set": "s", "error": "e"}, "metrics", "human.force_polytope"),
     "Additional properties are not allowed"),
    ("a skeleton bone without its end", None, drop("skeleton", "bones", 0, "to"), "'to' is a required property"),
    ("a skeleton with two hand axes", None, lambda d: d["skeleton"]["end_effector_axes"].pop(), "is too short"),
    ("a human model without muscles", "musculoskeletal", drop("muscles"), "'muscles' is a required property"),
    ("a human model without its task space", "musculoskeletal", drop("task_space"), "'task_space' is a required property"),
    ("a human model without its warnings", "musculoskeletal", drop("warnings"), "'warnings' is a required property"),
    ("a warning of an unknown check", "musculoskeletal",
     set_value([{"check": "c", "subject": "m", "value": 1, "limit": 0, "unit": "m", "message": "w"}], "warnings"),
     "'c' is not one of"),
    ("a task space without its basis", "musculoskeletal", drop("task_space", "basis"), "'basis' is a required property"),
    ("a robot without torque limits", "robot", drop("t_max"), "'t_max' is a required property"),
    ("a robot without its reachable space", "robot", drop("metrics", "reachable_space"),
     "'reachable_space' is a required property"),
]


def rejects(schema_path, directory):
    validator, results = load(schema_path, directory)
    found = kinds(results)
    failed = False
    for kind in ("musculoskeletal", "robot"):
        if kind not in found:
            print(f"{directory}: holds no result of a {kind} model to break")
            return 1
        path, document = found[kind]
        if violations(validator, document):
            print(f"{path}: the unbroken result is already rejected")
            return 1
        for what, only, edit, phrase in MUTATIONS:
            if only not in (None, kind):
                continue
            broken = copy.deepcopy(document)
            edit(broken)
            rejected = [e for e in violations(validator, broken) if phrase in e.message]
            if rejected:
                print(f"rejected ({kind}) {what}: at {pointer(rejected[0])}: {describe(rejected[0])}")
            else:
                found = [f"at {pointer(e)}: {describe(e)}" for e in violations(validator, broken)]
                print(f"{path} ({kind}), {what}: not rejected with \"{phrase}\"; violations: {found}")
                failed = True
    return 1 if failed else 0


def main(argv):
    if len(argv) == 3:
        return validate(argv[1], argv[2])
    if len(argv) == 4 and argv[1] == "--rejects":
        return rejects(argv[2], argv[3])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
