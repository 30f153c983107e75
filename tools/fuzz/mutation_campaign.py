#!/usr/bin/env python3
"""Seeded mutation campaign against the deltaseek CLI (issue 9).

Mutates every input kind (IFC fixtures, the ERS IFC truncated, manifest, scenario,
scene.yaml, robot, overlay) and hostile command-line values, runs the command that
reads each input under a timeout and an address-space limit, and classifies the
outcome: crash, hang, out of memory, garbage accepted, message not FILE:LINE, other.
Deterministic for a seed: case N of a kind is made from random.Random("SEED:KIND:N").
The oracle is described in docs/hardening.md.

  python3 tools/fuzz/mutation_campaign.py --cli build/release/deltaseek --seed 9 \
      --cases 3000 --workers 2 --md campaign.md --json campaign.json

Standard library only.
"""

import argparse
import json
import multiprocessing
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join(ROOT, "scenes")
ERS_DEFAULT = os.path.normpath(
    os.path.join(ROOT, "..", "shared", "reference", "deltaseek", "ERS_B_STRUCT.ifc"))
ERS_FALLBACK = "/work/shared/reference/deltaseek/ERS_B_STRUCT.ifc"
TRAILER = "ENDSEC;\nEND-ISO-10303-21;\n"

KINDS = ["ifc", "ifc_ers", "manifest", "scenario", "scene", "robot", "overlay", "cli"]
KIND_LABEL = {
    "ifc": "IFC (small fixtures, mutated)",
    "ifc_ers": "IFC (the ERS file, truncated)",
    "manifest": "manifest",
    "scenario": "scenario",
    "scene": "scene.yaml",
    "robot": "robot",
    "overlay": "overlay",
    "cli": "CLI values",
}
COLUMNS = ["crash", "hang", "oom", "garbage", "message", "other"]
COLUMN_LABEL = {
    "crash": "crash",
    "hang": "hang",
    "oom": "out of memory",
    "garbage": "garbage accepted",
    "message": "message not `FILE:LINE`",
    "other": "other exit",
}

# Fast settings: every command finishes in well under a second on the shipped files.
FAST = ["--spacing", "1.0", "--yaws", "2"]
ROOM_B = ["--room", "2.7", "-6.55", "10.1", "6.5", "--z", "-0.2", "2.55"]

# Scalars in these fields are lengths or positions in metres: beyond 1e6 is an input
# error (issue 9: "absurd coordinates (say beyond 1e6 m) are input errors").
# Not origin_offset: it records how far an IFC model was shifted from its georeferenced
# origin, and a UTM northing is up to 1e7 m (deltaseek bounds it at 1e8 m).
METRE_KEYS = {
    "xyz", "size", "bounds", "z_range", "room", "start", "budget",
    "footprint_half_extents", "circumscribed_radius", "near", "far", "d", "a",
    "min_camera_height", "points", "polygon", "height", "radius",
}
# Fields whose values are text even when they look like numbers.
TEXT_KEYS = {"id", "name", "ifc_class", "type", "class", "file", "description", "notes",
             "model", "frame_id", "units", "ifc_schema", "geometry_approximation",
             "manifest", "scenario", "robot", "mesh", "element_id", "target"}

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
NUMBER_RE = re.compile(r"^" + NUMBER + r"$")
NON_FINITE = [".nan", ".NaN", ".inf", "-.inf", "nan", "inf", "-inf", "1e400", "-1e999"]
HUGE_COORD = ["123456789012", "9007199254740993", "1e300", "-1.8e308", "1e7"]
HUGE_OTHER = ["99999999999999999999", "1e308", "4294967297", "-2147483649", "1e-308",
              "0", "-0", "1e-300"]

# ---------------------------------------------------------------------------------
# YAML mutations (line based; the shipped files use block and one-line flow style)


def split_comment(line):
    """Returns (code, comment) with the comment starting at an unquoted #."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i], line[i:]
    return line, ""


def numeric_scalars(lines):
    """Every plain numeric scalar: (line index, start, end, key)."""
    found = []
    key_stack = []  # (indent, key) of block keys, for "- [a, b]" items under a key
    for li, line in enumerate(lines):
        code, _ = split_comment(line)
        if not code.strip():
            continue
        indent = len(code) - len(code.lstrip(" "))
        while key_stack and key_stack[-1][0] >= indent and not code.lstrip().startswith("-"):
            key_stack.pop()
        m = re.match(r"^(\s*(?:-\s+)*)([A-Za-z_][\w-]*):(\s*)(.*)$", code)
        if m and not m.group(4).strip():
            key_stack = [k for k in key_stack if k[0] < indent] + [(indent, m.group(2))]
        # Scalars: after "key: " or "- ", inside [ ] or { } separated by , : [ {
        for sm in re.finditer(r"(?:(?<=[\[,{])\s*|(?<=: )|(?<=- ))(" + NUMBER + r")\s*(?=[,\]}]|$)",
                              code):
            start, end = sm.start(1), sm.end(1)
            before = code[:start]
            if before.count("'") % 2 or before.count('"') % 2:
                continue
            km = list(re.finditer(r"([A-Za-z_][\w-]*):\s", before))
            key = km[-1].group(1) if km else (key_stack[-1][1] if key_stack else "")
            if key in TEXT_KEYS:
                continue
            found.append((li, start, end, key))
    return found


def replace_span(lines, li, start, end, text):
    lines = list(lines)
    lines[li] = lines[li][:start] + text + lines[li][end:]
    return lines


def block_end(lines, li, indent):
    j = li + 1
    while j < len(lines):
        code, _ = split_comment(lines[j])
        if code.strip() and len(code) - len(code.lstrip(" ")) <= indent:
            break
        j += 1
    return j


def mutate_duplicate_key(rng, lines):
    """A key repeated in the same mapping: a block key (with its block) or a key of a
    one-line flow mapping. Returns None when the file has no key to repeat."""
    choices = []
    for li, line in enumerate(lines):
        code, _ = split_comment(line)
        m = re.match(r"^(\s*)((?:-\s+)?)([A-Za-z_][\w-]*):(\s.*|)$", code)
        if m:
            choices.append(("block", li, m))
        for fm in re.finditer(r"(?<=[{,]) ?([A-Za-z_][\w-]*): (\[[^\[\]]*\]|[^,{}\[\]]+?)(?=[,}])",
                              code):
            if "{" in code[:fm.start()]:
                choices.append(("flow", li, fm))
    if not choices:
        return None
    how, li, m = rng.choice(choices)
    lines = list(lines)
    if how == "flow":
        text = ", " + m.group(1) + ": " + m.group(2)
        lines[li] = lines[li][:m.end()] + text + lines[li][m.end():]
        return lines
    indent = len(m.group(1)) + len(m.group(2))
    end = block_end(lines, li, indent) if not m.group(4).strip() else li + 1
    if m.group(4).strip().startswith((">", "|")):
        end = block_end(lines, li, indent)
    first = " " * indent + lines[li][len(m.group(1)) + len(m.group(2)):]
    copy = [first] + lines[li + 1:end]
    return lines[:end] + copy + lines[end:]


def deep_nesting(rng):
    depth = rng.choice([1000, 10000, 100000])
    opener, closer = rng.choice([("[", "]"), ("{a: ", "}")])
    return opener * depth + "1" + closer * depth



def flip_bytes(rng, text):
    """One to four bytes of `text` replaced by a random byte or with one bit flipped."""
    data = bytearray(text.encode())
    for _ in range(rng.randint(1, 4)):
        pos = rng.randrange(len(data))
        data[pos] = rng.randrange(256) if rng.random() < 0.5 else data[pos] ^ (1 << rng.randrange(8))
    return bytes(data)

def mutate_yaml(rng, text):
    """Returns (mutated text, mutation name, must_reject)."""
    lines = text.split("\n")
    kinds = ["byte_flip", "truncate", "delete_lines", "duplicate_lines", "duplicate_key",
             "non_finite", "huge_coordinate", "huge_number", "deep_nesting"]
    kind = rng.choice(kinds)
    if kind == "byte_flip":
        return flip_bytes(rng, text), kind, False
    if kind == "truncate":
        data = text.encode()
        return data[:rng.randrange(len(data))], kind, False
    if kind == "delete_lines":
        i = rng.randrange(len(lines))
        n = rng.choice([1, 1, 2, 5])
        return "\n".join(lines[:i] + lines[i + n:]).encode(), kind, False
    if kind == "duplicate_lines":
        i = rng.randrange(len(lines))
        n = rng.choice([1, 1, 2, 5])
        return "\n".join(lines[:i + n] + lines[i:i + n] + lines[i + n:]).encode(), kind, False
    if kind == "duplicate_key":
        out = mutate_duplicate_key(rng, lines)
        if out is not None:
            return "\n".join(out).encode(), kind, True
        return text.encode(), "none", False
    scalars = numeric_scalars(lines)
    if kind == "deep_nesting":
        if scalars:
            li, start, end, _ = rng.choice(scalars)
            return "\n".join(replace_span(lines, li, start, end, deep_nesting(rng))).encode(), kind, False
        return (text + "\n" + deep_nesting(rng) + "\n").encode(), kind, False
    if kind == "huge_coordinate":
        metric = [s for s in scalars if s[3] in METRE_KEYS]
        if metric:
            li, start, end, _ = rng.choice(metric)
            return "\n".join(replace_span(lines, li, start, end, rng.choice(HUGE_COORD))).encode(), kind, True
        kind = "huge_number"
    if not scalars:
        return text.encode(), "none", False
    li, start, end, key = rng.choice(scalars)
    if kind == "non_finite":
        return "\n".join(replace_span(lines, li, start, end, rng.choice(NON_FINITE))).encode(), kind, True
    value = rng.choice(HUGE_OTHER + HUGE_COORD)
    must = key in METRE_KEYS and abs(float(value)) > 1e6
    return "\n".join(replace_span(lines, li, start, end, value)).encode(), kind, must


# ---------------------------------------------------------------------------------
# IFC mutations


def mutate_ifc(rng, text):
    lines = text.split("\n")
    kind = rng.choice(["byte_flip", "truncate", "delete_lines", "duplicate_lines",
                       "huge_number", "deep_nesting"])
    must = False
    if kind == "byte_flip":
        return flip_bytes(rng, text), kind, False
    if kind == "truncate":
        end = text.rfind("END-ISO-10303-21;")
        cut = rng.randrange(max(1, end))
        return text.encode()[:cut], kind, True
    if kind == "delete_lines":
        i = rng.randrange(len(lines))
        n = rng.choice([1, 1, 3])
        return "\n".join(lines[:i] + lines[i + n:]).encode(), kind, must
    if kind == "duplicate_lines":
        i = rng.randrange(len(lines))
        n = rng.choice([1, 1, 3])
        return "\n".join(lines[:i + n] + lines[i:i + n] + lines[i + n:]).encode(), kind, must
    reals = [(li, m.start(), m.end()) for li, line in enumerate(lines)
             if line.startswith("#") for m in re.finditer(r"(?<=[(,])-?\d+\.\d*(?:E[-+]?\d+)?(?=[,)])", line)]
    if kind == "huge_number" and reals:
        li, s, e = rng.choice(reals)
        value = rng.choice(["1.E308", "-1.E308", "1.E400", "123456789012.", "1.E-320"])
        lines[li] = lines[li][:s] + value + lines[li][e:]
        return "\n".join(lines).encode(), kind, False
    entity = [li for li, line in enumerate(lines) if line.startswith("#") and "(" in line]
    depth = rng.choice([1000, 10000, 100000])
    if not entity:  # not_ifc.ifc: no entities, nest at the start of a line
        li = rng.randrange(len(lines))
        lines[li] = "(" * depth + ")" * depth + lines[li]
        return "\n".join(lines).encode(), "deep_nesting", False
    li = rng.choice(entity)
    pos = lines[li].index("(") + 1
    lines[li] = lines[li][:pos] + "(" * depth + ")" * depth + "," + lines[li][pos:]
    return "\n".join(lines).encode(), "deep_nesting", False


def ers_lines_starts(text):
    starts = [0]
    for m in re.finditer("\n", text):
        starts.append(m.end())
    return starts


def references_defined(text):
    defined = set(re.findall(r"(?m)^#(\d+)\s*=", text))
    used = set(re.findall(r"#(\d+)", text))
    return used <= defined


def mutate_ers(rng, text, starts):
    data_end = text.rfind("ENDSEC;", 0, text.rfind("END-ISO-10303-21;"))
    candidates = [s for s in starts if s <= data_end]
    cut = rng.choice(candidates)
    body = text[:cut]
    if rng.random() < 0.5:
        return body.encode(), "truncate", True
    out = body + TRAILER
    # Cut after the last entity whose references all remain: the file is complete.
    must = not (("\nDATA;" in body) and references_defined(body))
    return out.encode(), "truncate_trailer", must


# ---------------------------------------------------------------------------------
# CLI values

CLI_VALUES = ["nan", "-nan", "inf", "-inf", "-0", "0", "1e-300", "1e308", "1e400",
              "9007199254740993", "99999999999999999999", "-1", "", "abc", "0x10", "1e6",
              "123456789012", "0.001"]
REJECT_ALWAYS = {"nan", "-nan", "inf", "-inf", "1e400", "", "abc"}


def cli_cases():
    """Every (name, command tail, must_reject) of the hostile-value list."""
    fixture = os.path.join(SCENES, "fixtures", "ifc", "wall_opening.ifc")
    commands = {
        "poses": (["poses"] + FAST, [("--spacing", 1, "step"), ("--yaws", 1, "int"),
                                     ("--room", 4, "coord")]),
        "paths": (["paths", "--resolution", "0.2", "--threads", "1"] + FAST,
                  [("--spacing", 1, "step"), ("--yaws", 1, "int"), ("--room", 4, "coord"),
                   ("--resolution", 1, "step"), ("--threads", 1, "int")]),
        "sweep": (["sweep", "--threads", "1"] + FAST,
                  [("--spacing", 1, "step"), ("--yaws", 1, "int"), ("--room", 4, "coord"),
                   ("--threads", 1, "int")]),
        "study": (["study", "--threads", "1", "--quiet", "--json"] + FAST,
                  [("--spacing", 1, "step"), ("--yaws", 1, "int"), ("--room", 4, "coord"),
                   ("--budget", 1, "length"), ("--start", 2, "coord"),
                   ("--threads", 1, "int")]),
        "envelope": (["envelope"], [("--far", 1, "far")]),
        "import": (["import", "--ifc", fixture, "--out", "@OUT@", "--quiet"] + ROOM_B,
                   [("--room", 4, "coord"), ("--z", 2, "coord"),
                    ("--min-cut-extent", 1, "length")]),
    }
    normal = {"--room": ["2.9", "-6.2", "9.9", "6.3"], "--start": ["6.4", "4.5"],
              "--z": ["-0.2", "2.55"]}
    cases = []
    for command, (base, options) in commands.items():
        for option, count, sort in options:
            tail = strip_option(base, option, count)
            good = normal.get(option, ["1"] * count)
            for value in CLI_VALUES:
                variants = [[value] * count]
                if count > 1:
                    variants.append([value] + good[1:])
                for values in variants:
                    cases.append((command + " " + option + " " + " ".join(repr(v) for v in values),
                                  tail + [option] + values, cli_must_reject(sort, values)))
            for n in (count - 1, count + 1):
                if n < 0:
                    continue
                values = (good * 2)[:n]
                cases.append(("%s %s with %d values" % (command, option, n),
                              tail + [option] + values, True))
    # Legal but heavy requests (issue 19 section 3): each must finish within the heavy
    # address-space limit (--heavy-mem-gb, 1 GB) and the timeout, or be refused at once
    # with one line and exit 2. Never "must reject": they are valid requests.
    for tail in HEAVY:
        cases.append(("heavy: " + " ".join(tail), list(tail), False))
    return cases


# The heavy requests: the candidate grid at its densest (--spacing 0.01), many yaws at a
# fine grid, and the finest occupancy grid, for every command that grows with them.
HEAVY = [
    ["poses", "--yaws", "360", "--spacing", "0.05"],
    ["poses", "--spacing", "0.01"],
    ["poses", "--yaws", "360", "--spacing", "0.05", "--json", "--out", "@OUT@.json"],
    ["poses", "--spacing", "0.01", "--json", "--out", "@OUT@.json"],
    ["paths", "--spacing", "0.01"],
    ["paths", "--yaws", "360", "--spacing", "0.05"],
    ["paths", "--spacing", "0.05"],
    ["paths", "--resolution", "0.01"],
    ["study", "--spacing", "0.01", "--quiet", "--json"],
    ["study", "--yaws", "360", "--spacing", "0.05", "--quiet", "--json"],
    ["study", "--spacing", "0.1", "--quiet", "--json"],
    ["study", "--yaws", "360", "--quiet", "--json"],
    ["study", "--spacing", "0.25", "--yaws", "360", "--quiet", "--json"],
]


def strip_option(base, option, count):
    out = []
    i = 0
    while i < len(base):
        if base[i] == option:
            i += 1 + count
            continue
        out.append(base[i])
        i += 1
    return out


def cli_must_reject(sort, values):
    for v in values:
        if v in REJECT_ALWAYS:
            return True
        try:
            x = float(v) if sort != "int" else None
        except ValueError:
            x = None
        if sort == "int":
            if re.match(r"^0x[0-9a-fA-F]+$", v):  # hexadecimal: CLI11 may read it
                continue
            if not re.match(r"^-?\d+$", v) or int(v) < 1 or int(v) > 360:
                return True
            continue
        if x is None:
            continue
        if abs(x) > 1e6:
            return True
        if sort == "step" and x <= 0:
            return True
        if sort == "step" and 0 < x < 1e-6:
            return True
        if sort == "far" and x < 0.3:  # inside the near plane (0.3 m) of the robot
            return True
        if sort == "length" and x < 0:
            return True
    return False


# ---------------------------------------------------------------------------------
# Running and classifying

_STATE = {}


def worker_init(cli, timeout, mem_bytes, ers_path, heavy_mem_bytes=0):
    _STATE.update(cli=cli, timeout=timeout, mem=mem_bytes, ers_path=ers_path,
                  heavy_mem=heavy_mem_bytes)
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def limit_memory():
    mem = _STATE.get("case_mem") or _STATE.get("mem")
    if mem:
        resource.setrlimit(resource.RLIMIT_AS, (mem, mem))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def read(path):
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        return f.read()


def shipped(kind):
    key = "text:" + kind
    if key not in _STATE:
        path = {
            "manifest": os.path.join(SCENES, "hall_b", "nominal.yaml"),
            "scenario": os.path.join(SCENES, "hall_b", "changes.yaml"),
            "scene": os.path.join(SCENES, "hall_b", "scene.yaml"),
            "robot": os.path.join(SCENES, "robots", "husky_a300_ur5e.yaml"),
            "overlay": os.path.join(SCENES, "overlays", "hall_b_fitout.yaml"),
        }[kind]
        _STATE[key] = read(path)
    return _STATE[key]


def fixtures():
    if "fixtures" not in _STATE:
        folder = os.path.join(SCENES, "fixtures", "ifc")
        _STATE["fixtures"] = [(n, read(os.path.join(folder, n)))
                              for n in sorted(os.listdir(folder)) if n.endswith(".ifc")]
    return _STATE["fixtures"]


def make_case(kind, seed, index, work):
    """Writes the case's input under work/ and returns (command, files, mutation, must)."""
    rng = random.Random("%s:%s:%d" % (seed, kind, index))
    out = os.path.join(work, "out")
    if kind == "cli":
        name, tail, must = _STATE.setdefault("cli_cases", cli_cases())[index]
        return [a.replace("@OUT@", out) for a in tail], [], name, must
    if kind == "ifc":
        name, text = rng.choice(fixtures())
        data, mutation, must = mutate_ifc(rng, text)
        path = os.path.join(work, name)
        write(path, data)
        return ["import", "--ifc", path, "--out", out, "--quiet"], [path], name + " " + mutation, must
    if kind == "ifc_ers":
        if "ers" not in _STATE:
            _STATE["ers"] = read(_STATE["ers_path"])
            _STATE["ers_starts"] = ers_lines_starts(_STATE["ers"])
        data, mutation, must = mutate_ers(rng, _STATE["ers"], _STATE["ers_starts"])
        path = os.path.join(work, "ERS_B_STRUCT.ifc")
        write(path, data)
        return (["import", "--ifc", path, "--out", out, "--quiet"] + ROOM_B, [path],
                mutation, must)
    data, mutation, must = mutate_yaml(rng, shipped(kind))
    if kind == "manifest":
        path = os.path.join(work, "nominal.yaml")
        write(path, data)
        cmd = ["paths", "--manifest", path, "--resolution", "0.2", "--threads", "1"] + FAST
    elif kind == "scenario":
        path = os.path.join(work, "changes.yaml")
        write(path, data)
        cmd = ["study", "--manifest", os.path.join(SCENES, "hall_b", "nominal.yaml"),
               "--scenario", path, "--threads", "1", "--quiet", "--json"] + FAST
    elif kind == "scene":
        folder = os.path.join(work, "hall_b")
        os.makedirs(folder)
        os.makedirs(os.path.join(work, "robots"))
        for name in ("nominal.yaml", "changes.yaml"):
            shutil.copy(os.path.join(SCENES, "hall_b", name), folder)
        shutil.copy(os.path.join(SCENES, "robots", "husky_a300_ur5e.yaml"),
                    os.path.join(work, "robots"))
        path = os.path.join(folder, "scene.yaml")
        write(path, data)
        cmd = ["study", "--scene", folder, "--threads", "1", "--quiet", "--json"] + FAST
    elif kind == "robot":
        path = os.path.join(work, "robot.yaml")
        write(path, data)
        cmd = ["sweep", "--robot", path, "--sensor", "both", "--threads", "1"] + FAST
    elif kind == "overlay":
        path = os.path.join(work, "overlay.yaml")
        write(path, data)
        cmd = ["import", "--ifc", os.path.join(SCENES, "fixtures", "ifc", "wall_opening.ifc"),
               "--out", out, "--overlay", path, "--quiet"]
    return cmd, [path], mutation, must


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def run(cli, args, timeout):
    start = time.monotonic()
    proc = subprocess.Popen([cli] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            stdin=subprocess.DEVNULL, preexec_fn=limit_memory,
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        hung = False
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        hung = True
    return {"rc": proc.returncode, "out": out.decode("utf-8", "replace"),
            "err": err.decode("utf-8", "replace"), "hung": hung,
            "seconds": round(time.monotonic() - start, 2)}


# PATH is the path as the user gave it: any bytes but blanks and line breaks (a mutated
# file name can hold control characters, which Python's \S would refuse).
ONE_LINE = [
    re.compile(r"^[^ \t\r\n]*[/.][^ \t\r\n]*:\d+(?::\d+)?: \S.*$"),  # PATH:LINE: what
    re.compile(r"^[^ \t\r\n]*[/.][^ \t\r\n]*: \S.*$"),  # PATH: what
    re.compile(r"^--[A-Za-z0-9][A-Za-z0-9-]*: \S.*$"),  # --option: what
    # a command-line error that belongs to no file or option (an extra argument)
    re.compile(r"^deltaseek(?: [a-z]+)?: \S.*$"),
]
STD_EXCEPTION = re.compile(
    r"std::|basic_string|vector::|_M_|\bsto[difl]l?\b|map::at|bad_optional|bad_variant|"
    r"yaml-cpp|terminate called|bad_array_new_length|out_of_range|invalid_argument|"
    r"json\.exception")
OOM = re.compile(r"bad_alloc|out of memory|Cannot allocate memory|std::length_error|"
                 r"larger than max_size")
NON_FINITE_OUT = re.compile(r"(?i)(?<![\w.])-?(nan|inf|infinity)(?![\w])")


def message_ok(err):
    text = err.rstrip("\n")
    if not text or "\n" in text:
        return False
    return any(p.match(text) for p in ONE_LINE)


def classify(result, must_reject, produced):
    rc, err = result["rc"], result["err"]
    if result["hung"]:
        return "hang"
    if OOM.search(err) and rc != 0 and rc != 2:
        return "oom"
    if rc < 0 or rc >= 128:
        return "crash"
    if rc == 1:
        return "crash" if STD_EXCEPTION.search(err) else "other"
    if rc == 0:
        if must_reject or NON_FINITE_OUT.search(result["out"] + produced):
            return "garbage"
        return None
    if rc == 2:
        return None if message_ok(err) else "message"
    return "other"


def run_case(job):
    kind, seed, index = job
    work = tempfile.mkdtemp(prefix="ds-campaign-")
    try:
        args, files, mutation, must = make_case(kind, seed, index, work)
        # A heavy request runs under the bound every command keeps (1 GB): a command
        # that needs more runs out of address space there (the oom column).
        heavy = kind == "cli" and mutation.startswith("heavy:")
        _STATE["case_mem"] = _STATE.get("heavy_mem") if heavy else None
        try:
            result = run(_STATE["cli"], args, _STATE["timeout"])
        finally:
            _STATE["case_mem"] = None
        produced = ""
        reread = None
        out = os.path.join(work, "out")
        if kind in ("ifc", "ifc_ers", "overlay") and result["rc"] == 0 and not result["hung"]:
            manifest = os.path.join(out, "nominal.yaml")
            if os.path.exists(manifest):
                produced = read(manifest)
                # An import that writes a manifest deltaseek then rejects accepted garbage.
                reread = run(_STATE["cli"], ["poses", "--manifest", manifest, "--spacing", "1.0",
                                             "--yaws", "1"], _STATE["timeout"])
        column = classify(result, must, produced)
        if column is None and reread is not None and reread["rc"] != 0:
            column = "garbage"
            result["err"] += "[written manifest rejected: exit %s: %s]" % (
                reread["rc"], reread["err"].strip()[:300])
        inputs = {}
        if column:
            for path in files:
                with open(path, "rb") as f:
                    inputs[os.path.basename(path)] = f.read()
        return {"kind": kind, "index": index, "mutation": mutation, "must_reject": must,
                "args": [a.replace(work, "@WORK@") for a in args], "rc": result["rc"],
                "hung": result["hung"], "seconds": result["seconds"], "column": column,
                "err": result["err"][-2000:], "inputs": inputs}
    finally:
        shutil.rmtree(work, ignore_errors=True)


def save_example(folder, rec):
    name = "%s-%s-%05d" % (rec["kind"], rec["column"], rec["index"])
    case_dir = os.path.join(folder, name)
    os.makedirs(case_dir, exist_ok=True)
    for base, data in rec["inputs"].items():
        if rec["kind"] == "scene":
            target = os.path.join(case_dir, "hall_b")
            os.makedirs(target, exist_ok=True)
            os.makedirs(os.path.join(case_dir, "robots"), exist_ok=True)
            for n in ("nominal.yaml", "changes.yaml"):
                shutil.copy(os.path.join(SCENES, "hall_b", n), target)
            shutil.copy(os.path.join(SCENES, "robots", "husky_a300_ur5e.yaml"),
                        os.path.join(case_dir, "robots"))
            write(os.path.join(target, base), data)
        else:
            write(os.path.join(case_dir, base), data)
    args = []
    for a in rec["args"]:
        a = a.replace("@WORK@/out", "/tmp/ds-out").replace("@WORK@", case_dir)
        a = a.replace(ROOT + "/", "")
        args.append(a)
    rec["saved"] = case_dir
    rec["command"] = "deltaseek " + " ".join(shell_quote(a) for a in args)
    with open(os.path.join(case_dir, "case.txt"), "w") as f:
        f.write("kind: %s\ncase: %d\nmutation: %s\nmust_reject: %s\ncolumn: %s\n"
                "command (from the repository root): %s\nexit: %s%s (%.2f s)\nstderr:\n%s\n" % (
                    rec["kind"], rec["index"], rec["mutation"], rec["must_reject"],
                    rec["column"], rec["command"], rec["rc"], " (timeout)" if rec["hung"] else "",
                    rec["seconds"], rec["err"]))


def shell_quote(a):
    if a and re.match(r"^[\w@%+=:,./-]+$", a):
        return a
    return "'" + a.replace("'", "'\"'\"'") + "'"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", required=True, help="the built deltaseek binary")
    parser.add_argument("--seed", type=int, default=9)
    parser.add_argument("--cases", type=int, default=3000, help="cases per input kind")
    parser.add_argument("--first", type=int, default=0,
                        help="number of the first case (to split a campaign into runs)")
    parser.add_argument("--ers-cases", type=int, default=None,
                        help="cases of the ERS kind (default: --cases)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--kinds", default=",".join(KINDS), help="comma-separated subset")
    parser.add_argument("--timeout", type=float, default=20.0, help="seconds per case")
    parser.add_argument("--mem-gb", type=float, default=4.0,
                        help="address-space limit per case (0: none; use 0 under ASan)")
    parser.add_argument("--heavy-mem-gb", type=float, default=1.0,
                        help="address-space limit of the heavy requests of the CLI kind "
                             "(the bound of issue 19; 0: as --mem-gb)")
    parser.add_argument("--ers", default=None, help="ERS_B_STRUCT.ifc")
    parser.add_argument("--md", default=None, help="write the Markdown table here")
    parser.add_argument("--json", default=None, help="write the JSON summary here")
    parser.add_argument("--examples", default=None,
                        help="folder for example failing inputs (a few per kind and column)")
    parser.add_argument("--examples-per-column", type=int, default=3)
    parser.add_argument("--case", action="append", default=[], metavar="KIND:N",
                        help="run only case N of KIND (repeatable; for checking a fix)")
    parser.add_argument("--quiet", action="store_true")
    opts = parser.parse_args()

    cli = os.path.abspath(opts.cli)
    kinds = [k for k in opts.kinds.split(",") if k]
    for k in kinds:
        if k not in KINDS:
            parser.error("unknown kind %s (known: %s)" % (k, ", ".join(KINDS)))
    ers = opts.ers or (ERS_DEFAULT if os.path.exists(ERS_DEFAULT) else ERS_FALLBACK)
    if "ifc_ers" in kinds and not os.path.exists(ers):
        print("campaign: %s missing; skipping the ERS kind" % ers, file=sys.stderr)
        kinds.remove("ifc_ers")
    jobs = []
    counts = {}
    for spec in opts.case:
        kind, _, number = spec.partition(":")
        if kind not in KINDS or not number.isdigit():
            parser.error("--case needs KIND:N, got %s" % spec)
        jobs.append((kind, opts.seed, int(number)))
    if jobs:
        kinds = [k for k in KINDS if any(j[0] == k for j in jobs)]
    for kind in kinds if not jobs else []:
        n = opts.cases
        if kind == "cli":
            n = len(cli_cases()) if opts.cases >= len(cli_cases()) else opts.cases
        if kind == "ifc_ers" and opts.ers_cases is not None:
            n = opts.ers_cases
        counts[kind] = n
        if kind == "cli":
            # Fewer cases than the list: spread them over it, so every command is tried.
            total = len(cli_cases())
            jobs += [(kind, opts.seed, i * total // n) for i in range(n)]
        else:
            jobs += [(kind, opts.seed, i) for i in range(opts.first, opts.first + n)]

    table = {k: {c: 0 for c in COLUMNS} for k in kinds}
    done = {k: 0 for k in kinds}
    examples = []
    detail = []
    kept = {}
    began = time.monotonic()
    mem = int(opts.mem_gb * (1 << 30)) if opts.mem_gb > 0 else 0
    heavy_mem = int(opts.heavy_mem_gb * (1 << 30)) if opts.heavy_mem_gb > 0 else mem
    if mem == 0:
        heavy_mem = 0  # an ASan build: no address-space limit at all
    with multiprocessing.Pool(opts.workers, worker_init,
                              (cli, opts.timeout, mem, ers, heavy_mem)) as pool:
        for n, rec in enumerate(pool.imap(run_case, jobs, chunksize=1), 1):
            done[rec["kind"]] += 1
            detail.append([rec["kind"], rec["index"], rec["mutation"], rec["rc"],
                           rec["seconds"], rec["column"]])
            if rec["column"]:
                table[rec["kind"]][rec["column"]] += 1
                key = (rec["kind"], rec["column"])
                if opts.examples and (opts.case or kept.get(key, 0) < opts.examples_per_column):
                    kept[key] = kept.get(key, 0) + 1
                    save_example(opts.examples, rec)
                    examples.append({k: v for k, v in rec.items() if k != "inputs"})
            if not opts.quiet and (n % 50 == 0 or n == len(jobs)):
                print("campaign: %d/%d cases, %.0f s" % (n, len(jobs), time.monotonic() - began),
                      file=sys.stderr, flush=True)

    rows = ["| input | cases | " + " | ".join(COLUMN_LABEL[c] for c in COLUMNS) + " |",
            "|---|---|" + "---|" * len(COLUMNS)]
    for k in kinds:
        rows.append("| %s | %d | " % (KIND_LABEL[k], done[k]) +
                    " | ".join(str(table[k][c]) for c in COLUMNS) + " |")
    md = "\n".join(rows) + "\n"
    summary = {
        "seed": opts.seed, "cli": cli, "cases": done, "timeout_s": opts.timeout,
        "mem_gb": opts.mem_gb, "heavy_mem_gb": opts.heavy_mem_gb, "workers": opts.workers,
        "elapsed_s": round(time.monotonic() - began, 1),
        "table": table, "failures": sum(sum(v.values()) for v in table.values()),
        "examples": examples,
        "cases_detail": {"columns": ["kind", "index", "mutation", "exit", "seconds", "column"],
                         "rows": detail},
    }
    if opts.md:
        with open(opts.md, "w") as f:
            f.write(md)
    if opts.json:
        with open(opts.json, "w") as f:
            json.dump(summary, f, indent=1)
    sys.stdout.write(md)
    return 1 if summary["failures"] else 0


if __name__ == "__main__":
    sys.exit(main())
