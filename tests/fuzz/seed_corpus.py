#!/usr/bin/python3
"""Writes the seed part of tests/fuzz/corpus/ from the shipped inputs (run from the source
root: /usr/bin/python3 tests/fuzz/seed_corpus.py). The corpus also holds the inputs of issue
14's findings (named class*-*, written here too) and any crasher a campaign found, minimized
(named crash-*, added by hand after the fix). Re-running overwrites only the seed-* and class*
files."""
import glob
import hashlib
import json
import os

ROOT = "tests/fuzz/corpus"


def put(harness, name, data):
    os.makedirs(os.path.join(ROOT, harness), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(ROOT, harness, name), "wb") as out:
        out.write(data)


def strings_of(value, key=None):
    """(key, string) for every string in a JSON value."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from strings_of(v, k)
    elif isinstance(value, list):
        for v in value:
            yield from strings_of(v, key)
    elif isinstance(value, str):
        yield key, value


def short_hash(text):
    return hashlib.sha1(text.encode()).hexdigest()[:10]


scenario_files = sorted(glob.glob("scenarios/*.json")) + sorted(
    glob.glob("tests/scenario/broken/*.json"))
impedances, expressions = set(), set()
for path in scenario_files:
    with open(path, "rb") as f:
        text = f.read()
    put("scenario", "seed-" + os.path.basename(path), text)
    try:
        document = json.loads(text)
    except ValueError:
        continue
    for key, value in strings_of(document):
        if key in ("Z", "impedance", "environment", "manipulator", "Zm", "Ze"):
            impedances.add(value)
        elif key in ("name", "description", "type", "mode", "to", "method", "$schema"):
            continue
        else:
            expressions.add(value)
            impedances.add(value)  # number fields are impedance-language expressions too

for text in sorted(impedances):
    put("impedance", "seed-" + short_hash(text), text)
for text in sorted(expressions):
    put("expression", "seed-" + short_hash(text), text)

for path in sorted(glob.glob("tests/golden/*.csv")):
    with open(path, "rb") as f:
        head = b"".join(f.readlines()[:40])
    put("trace", "seed-" + os.path.basename(path), head)

# Issue 14's findings, small versions (the tests build the big ones).
put("impedance", "class1-deep-parentheses", "(" * 150 + "s" + ")" * 150)
put("impedance", "class1-many-signs", "-" * 20000 + "s")
put("impedance", "class4-degree-1024", "(s^32 + 1)^32")
put("impedance", "class4-degree-chain", "s^32*s^32*s")
put("expression", "class2-long-name", "a" * 150 + " + 1")
put("expression", "class9-long-expression", "1+" * 10001 + "1")
put("expression", "class1-deep-parentheses", "(" * 5000 + "t" + ")" * 5000)
with open("scenarios/fig2_capacitive.json") as f:
    base = json.load(f)
put("scenario", "class1-deep-array",
    '{"name": "fuzz", "parameters": {"a": ' + "[" * 100 + "]" * 100 + "}}")
put("scenario", "class1-long-name", json.dumps(dict(base, name="n" * 5000)))
put("scenario", "class1-deep-number-field",
    json.dumps(dict(base, duration="(" * 150 + "1" + ")" * 150)))
put("scenario", "class2-1e309", json.dumps(base).replace('"duration": ' + json.dumps(base["duration"]), '"duration": 1e309'))
put("scenario", "class2-long-parameter",
    json.dumps(dict(base, parameters=dict(base["parameters"], **{"p" * 150: 1.0}))))
put("scenario", "class3-every", json.dumps(dict(base, output={"every": 4294967296})))
put("scenario", "class4-chain", json.dumps(dict(
    base, parameters=dict(base["parameters"], **{f"p{i}": f"p{i + 1} + 1" for i in range(200)},
                    p200=1.0))))
put("trace", "class9-not-utf8", b"t,stage,x1\n0,a\xff,1\n0.1,b\xfe,2\n")

# Sweep files: base scenario paths rewritten relative to scenarios/sweeps/, the folder the
# sweep harness resolves them against (tests/fuzz/CMakeLists.txt).
def rebased(document, source_dir):
    def fix(path):
        return os.path.relpath(os.path.normpath(os.path.join(source_dir, path)), "scenarios/sweeps")
    if isinstance(document.get("scenario"), str):
        document["scenario"] = fix(document["scenario"])
    if isinstance(document.get("scenarios"), dict):
        for key, value in document["scenarios"].items():
            if isinstance(value, str):
                document["scenarios"][key] = fix(value)
    return document


for path in sorted(glob.glob("scenarios/sweeps/*.json")) + sorted(
        glob.glob("tests/sweep/*.json")) + sorted(glob.glob("tests/sweep/bad/*.json")):
    with open(path) as f:
        document = json.load(f)
    put("sweep", "seed-" + path.replace("/", "_"),
        json.dumps(rebased(document, os.path.dirname(path)), indent=1))
# Design files: they live in scenarios/designs/, the folder the design harness resolves their
# base scenarios against, so they are taken as they are.
for path in sorted(glob.glob("scenarios/designs/*.json")):
    with open(path) as f:
        put("design", "seed-" + path.replace("/", "_"), json.dumps(json.load(f), indent=1))
with open("scenarios/fig5_resistive_position.json") as f:
    fig5 = json.load(f)
put("sweep", "seed-inline-scenario", json.dumps({
    "name": "inline", "scenario": fig5,
    "grid": {"combine": "zip", "parameters": {"K": {"values": [100, 200]},
                                               "B": {"values": [10, 20]}}},
    "derived": {"Be": "B/6"}}, indent=1))
put("sweep", "class5-huge-grid", json.dumps({
    "name": "huge", "scenario": "../fig5_resistive_position.json",
    "grid": {"parameters": {"K": {"linspace": [1, 2, 1000000]}, "B": {"linspace": [1, 2, 1000000]}}}}))
