#!/usr/bin/env python3
"""Writes corpus/schema_*.json: for every bounded number, enum and pattern of the scenario
schema's object properties, a minimal scenario that breaks that one constraint. Their
.expected files are made by the corpus test (SOLOBENCH_UPDATE_CORPUS=1) and reviewed by hand,
so the corpus covers each constraint of the schema and fails when one stops being enforced.
Run from the repository root: tests/harness/scenario/make_schema_corpus.py"""
import json
import os

ROOT = os.path.dirname(os.path.abspath(__file__))
SCHEMA = os.path.join(ROOT, "../../../scenarios/schema/scenario.schema.json")
CORPUS = os.path.join(ROOT, "corpus")
BASE = {"name": "c", "robots": [{"robot": "solo9"}]}
# a value a parent object needs so that only the tested constraint fails
PARENTS = {
    "terrain": {"kind": "uneven"},
    "commands": {"kind": "constant"},
}
SKIP = {"name", "robots", "gaits", "extends", "$schema", "sweep"}  # covered by hand-written cases


def violations(node):
    """(label, value) pairs outside the node's constraints."""
    out = []
    t = node.get("type")
    integer = t == "integer"
    if "minimum" in node:
        out.append(("below_minimum", node["minimum"] - (1 if integer else abs(node["minimum"]) * 0.5 + 0.5)))
    if "exclusiveMinimum" in node:
        out.append(("at_exclusive_minimum", node["exclusiveMinimum"]))
    if "maximum" in node:
        out.append(("above_maximum", node["maximum"] + (1 if integer else abs(node["maximum"]) * 0.5 + 0.5)))
    if "exclusiveMaximum" in node:
        out.append(("at_exclusive_maximum", node["exclusiveMaximum"]))
    if "enum" in node:
        out.append(("not_in_enum", "no_such_value"))
    if "pattern" in node:
        out.append(("pattern", "bad value/with slash"))
    if "x-range" in node:
        lo, hi = node["x-range"]
        out.append(("draw_below_range", {"uniform": [lo - abs(lo) - 1, hi]}))
        out.append(("draw_above_range", {"constant": hi + abs(hi) + 1}))
    if integer and not out:
        out.append(("not_integer", 1.5))
    return out


def walk(props, path, found):
    for key, node in props.items():
        if not path and key in SKIP:
            continue
        here = path + [key]
        for label, value in violations(node):
            found.append((here, label, value))
        if isinstance(node.get("properties"), dict):
            walk(node["properties"], here, found)


def scenario(path, value):
    doc = json.loads(json.dumps(BASE))
    cur = doc
    for i, key in enumerate(path[:-1]):
        cur = cur.setdefault(key, json.loads(json.dumps(PARENTS.get(key, {}))) if i == 0 else {})
    cur[path[-1]] = value
    return doc


def main():
    schema = json.load(open(SCHEMA))
    found = []
    walk(schema["properties"], [], found)
    for name in os.listdir(CORPUS):
        if name.startswith("schema_"):
            os.remove(os.path.join(CORPUS, name))
    for path, label, value in found:
        name = "schema_" + "_".join(path).replace("-", "_") + "_" + label + ".json"
        with open(os.path.join(CORPUS, name), "w") as f:
            json.dump(scenario(path, value), f)
            f.write("\n")
    print(len(found), "cases")


if __name__ == "__main__":
    main()
