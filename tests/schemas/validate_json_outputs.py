#!/usr/bin/env python3
"""Validates every JSON output of the deltaseek CLI against docs/schemas/.

Usage: validate_json_outputs.py DELTASEEK_BINARY SCHEMA_DIR [WORK_DIR]

Runs poses, envelope, sweep (both sensors and one; two --shard parts and their
merge), paths, compare (two --shard parts and their merge too, and compare.json of
--out DIR), study (stdout and
study.json of --out) and replay (a trajectory written here; stdout and replay.json of
--out DIR) on the shipped scene, and checks each document against its
schema, header included. Exits 1 on the first document that does not validate,
printing where and why.
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import jsonschema


def load_schemas(schema_dir):
    store = {}
    for path in sorted(schema_dir.glob("*.schema.json")):
        schema = json.loads(path.read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        store[schema["$id"]] = schema
    return store


def validator_for(store, name):
    schema = store[name]
    resolver = jsonschema.RefResolver(base_uri="", referrer=schema, store=store)
    return jsonschema.Draft202012Validator(schema, resolver=resolver)


def run(binary, args):
    result = subprocess.run([binary, *args], capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        sys.exit(f"deltaseek {' '.join(args)}: exit {result.returncode}: {result.stderr}")
    return json.loads(result.stdout)


def check(store, name, document, what):
    errors = sorted(validator_for(store, name).iter_errors(document), key=lambda e: e.path)
    for error in errors[:5]:
        where = "/".join(str(p) for p in error.absolute_path) or "(top)"
        print(f"{what}: {name}: at {where}: {error.message}", file=sys.stderr)
    if errors:
        sys.exit(1)
    print(f"ok  {what} against {name}")


def main():
    binary, schema_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    store = load_schemas(schema_dir)
    cases = [
        ("poses.schema.json", ["poses", "--json"]),
        ("envelope.schema.json", ["envelope", "--json"]),
        ("sweep.schema.json", ["sweep", "--json"]),
        ("sweep.schema.json", ["sweep", "--json", "--sensor", "chassis"]),
        ("paths.schema.json", ["paths", "--json"]),
        ("study.schema.json", ["study", "--json", "--quiet"]),
        ("study.schema.json", ["study", "--json", "--quiet", "--sensing", "continuous"]),
    ]
    hall_b = schema_dir.parent.parent / "scenes" / "hall_b"
    cases.append(("compare.schema.json",
                  ["compare", "--json", "--manifest", str(hall_b / "nominal.yaml"),
                   "--scenario", str(hall_b / "changes.yaml"), "--budget", "15"]))
    for name, args in cases:
        check(store, name, run(binary, args), "deltaseek " + " ".join(args))
    with tempfile.TemporaryDirectory() as work:
        out = pathlib.Path(work) / "report"
        run(binary, ["study", "--json", "--quiet", "--out", str(out)])
        check(store, "study.schema.json", json.loads((out / "study.json").read_text()),
              "study --out DIR: study.json")
        # A trajectory by Hall B's start: a bare camera, then wrist and chassis sensors.
        trajectory = pathlib.Path(work) / "trajectory.yaml"
        trajectory.write_text(
            "schema_version: 1\ntrajectory: {id: schema_check, frame_id: world}\n"
            "viewpoints:\n"
            "  - camera: {xyz: [6.8, 4.7, 1.2], rpy: [0, 0, 3.1416]}\n"
            "  - base: {xyz: [6.8, 3.7, 0], yaw: -1.5708}\n"
            "    camera: {xyz: [6.8, 3.7, 1.2]}\n"
            "    sensors:\n"
            "      wrist: {xyz: [6.8, 3.7, 1.2], rpy: [0, 0, -1.5708]}\n"
            "      chassis: {xyz: [6.8, 3.24, 0.42], rpy: [0, 0.17, -1.5708]}\n")
        for args in [["--trajectory", str(trajectory)],
                     ["--trajectory", str(trajectory), "--distance", "euclidean",
                      "--sensors", "chassis", "--far", "6"]]:
            check(store, "replay.schema.json", run(binary, ["replay", "--json", *args]),
                  "deltaseek replay " + (" ".join(args[2:]) or "(defaults)"))
        replay_out = str(pathlib.Path(work) / "replay") + "/"
        run_text = subprocess.run([binary, "replay", "--quiet", "--trajectory", str(trajectory),
                                   "--out", replay_out], capture_output=True, text=True)
        if run_text.returncode != 0:
            sys.exit(f"deltaseek replay --out DIR: exit {run_text.returncode}: {run_text.stderr}")
        check(store, "replay.schema.json",
              json.loads((pathlib.Path(replay_out) / "replay.json").read_text()),
              "replay --out DIR: replay.json")
        # Shards: each part file against sweep-part.schema.json, their merge against the
        # sweep's.
        part_paths = []
        for k in (1, 2):
            part = run(binary, ["sweep", "--sensor", "both", "--quiet", "--shard", f"{k}/2"])
            check(store, "sweep-part.schema.json", part, f"deltaseek sweep --shard {k}/2")
            part_path = pathlib.Path(work) / f"part-{k}.json"
            part_path.write_text(json.dumps(part))
            part_paths.append(str(part_path))
        check(store, "sweep.schema.json", run(binary, ["merge", "--json", *part_paths]),
              "deltaseek merge --json part-1.json part-2.json")
        compare_args = ["compare", "--storey-seed", "1", "--seeds", "5,6", "--spacing", "3",
                        "--budget", "20", "--tie-break", "random", "--tie-seeds", "2"]
        compare_parts = []
        for k in (1, 2):
            part = run(binary, [*compare_args, "--shard", f"{k}/2"])
            check(store, "compare-part.schema.json", part, f"deltaseek compare --shard {k}/2")
            part_path = pathlib.Path(work) / f"compare-{k}.json"
            part_path.write_text(json.dumps(part))
            compare_parts.append(str(part_path))
        check(store, "compare.schema.json", run(binary, ["merge", "--json", *compare_parts]),
              "deltaseek merge --json compare-1.json compare-2.json")
        # compare --out DIR: compare.json carries the same header as --json.
        compare_out = pathlib.Path(work) / "compare"
        run(binary, [*compare_args, "--json", "--out", str(compare_out)])
        check(store, "compare.schema.json",
              json.loads((compare_out / "compare.json").read_text()),
              "compare --out DIR: compare.json")
        # A generated storey: unreachable pairs, a study with no changes.
        storey = pathlib.Path(work) / "storey"
        subprocess.run([binary, "generate", "storey", "--seed", "1", "--out", str(storey)],
                       check=True, capture_output=True)
        for name, args in [
            ("paths.schema.json", ["paths", "--json", "--scene", str(storey), "--spacing", "1.5"]),
            ("sweep.schema.json", ["sweep", "--json", "--scene", str(storey)]),
            ("study.schema.json", ["study", "--json", "--quiet", "--scene", str(storey)]),
            ("compare.schema.json", ["compare", "--json", "--scene", str(storey), "--seeds",
                                     "5,6", "--spacing", "3", "--budget", "20", "--arm", "both",
                                     "--tie-break", "random", "--tie-seeds", "2"]),
        ]:
            check(store, name, run(binary, args), "deltaseek " + " ".join(args[:2]) + " (storey)")
    # A schema must be able to fail: a document with its header removed does not pass.
    broken = run(binary, ["paths", "--json"])
    del broken["schema_version"]
    if validator_for(store, "paths.schema.json").is_valid(broken):
        sys.exit("paths.schema.json accepts a document without schema_version")
    # compare too: its document once had no provenance header (E7).
    hall_b = schema_dir.parent.parent / "scenes" / "hall_b"
    compare = run(binary, ["compare", "--json", "--manifest", str(hall_b / "nominal.yaml"),
                           "--scenario", str(hall_b / "changes.yaml"), "--budget", "15"])
    for key in ("deltaseek", "command", "inputs"):
        broken = {k: v for k, v in compare.items() if k != key}
        if validator_for(store, "compare.schema.json").is_valid(broken):
            sys.exit(f"compare.schema.json accepts a document without {key}")
    print("ok  a document without its header is rejected")


if __name__ == "__main__":
    main()
