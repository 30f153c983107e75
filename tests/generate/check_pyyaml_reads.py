#!/usr/bin/env python3
"""Every file deltaseek writes in the reference's schemas reads back, through PyYAML
(yaml.safe_load, YAML 1.1, as every reference tool reads them), to the numbers
deltaseek wrote: no number-like string anywhere, every float field a float, and the
same value a YAML 1.2 core-schema reading gives (a float needs no dot there, as for
yaml-cpp, which deltaseek reads its files with: `4e-06` is 4e-06 to it and the
string "4e-06" to PyYAML).

Files: the storey manifest and scene.yaml of `generate storey` (seeds 1-3), the
scenario of `generate scenario` on storey seed 1 for seeds 1-100 (density 0.2,
unexpected rate 0.05), the ground truth of `generate world` for a few of them, the
ERS scenario (byte-identical to the reference's ers_deviations.yaml) and its ground
truth (read through PyYAML, equal to the reference's ers_d20_s1_ground_truth.yaml), and the manifest `import`
writes for an IFC fixture with an overlay of small and integral values.

usage: check_pyyaml_reads.py DELTASEEK_CLI SOURCE_DIR REFERENCE_DIR WORK_DIR
"""
import filecmp
import math
import os
import re
import shutil
import subprocess
import sys

import yaml

# Fields the reference's schemas give as floats (lists of them or one), and as ints.
FLOAT_FIELDS = {'xyz', 'rpy', 'size', 'rgba', 'gravity', 'origin_offset', 'bounds',
                'z_range', 'translation', 'rotation', 'scale_factors', 'severity',
                'magnitude', 'density', 'unexpected_rate', 'radius', 'length', 'start',
                'budget'}
STRING_FIELDS = {'id', 'name', 'ifc_class', 'type', 'target', 'element_id', 'element_class',
                 'class', 'scenario_id', 'frame_id', 'description', 'units', 'file',
                 'ifc_schema', 'generator', 'geometry_approximation', 'layout', 'notes',
                 'manifest'}
INT_FIELDS = {'schema_version', 'seed', 'skipped_degenerate_products', 'parent_elements',
              'nominal_element_count', 'actual_element_count', 'deviation_count'}


class CoreLoader(yaml.SafeLoader):
    """YAML 1.2's core schema: null, true/false, decimal/octal/hex ints, and floats
    with or without a dot; no yes/no, sexagesimal, timestamps or merge keys."""


CoreLoader.yaml_implicit_resolvers = {}
CoreLoader.add_implicit_resolver(
    'tag:yaml.org,2002:null', re.compile(r'^(?:~|null|Null|NULL|)$'),
    ['~', 'n', 'N', ''])
CoreLoader.add_implicit_resolver(
    'tag:yaml.org,2002:bool', re.compile(r'^(?:true|True|TRUE|false|False|FALSE)$'),
    list('tTfF'))
CoreLoader.add_implicit_resolver(
    'tag:yaml.org,2002:int', re.compile(r'^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$'),
    list('-+0123456789'))
CoreLoader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r'^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?'
               r'|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$'),
    list('-+0123456789.'))


def core_int(loader, node):
    text = loader.construct_scalar(node)
    if text.startswith('0o'):
        return int(text[2:], 8)
    if text.startswith('0x'):
        return int(text[2:], 16)
    return int(text, 10)


CoreLoader.add_constructor('tag:yaml.org,2002:int', core_int)


def number_like(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def same(a, b):
    if type(a) is not type(b):
        return False
    if isinstance(a, float):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)
    return a == b


def compare(path, where, pyyaml, core, key, problems):
    """Walks PyYAML's tree beside the core-schema one; `key` is the nearest map key.
    A number-like string is wrong anywhere but in a text field (an overlay below
    names an element '1200' on purpose: it must stay that string)."""
    if isinstance(pyyaml, dict):
        if not isinstance(core, dict) or list(pyyaml) != list(core):
            problems.append(f'{path}: {where}: keys differ: {list(pyyaml)} / {core!r}')
            return
        for k in pyyaml:
            compare(path, f'{where}.{k}', pyyaml[k], core[k], k, problems)
        return
    if isinstance(pyyaml, list):
        if not isinstance(core, list) or len(pyyaml) != len(core):
            problems.append(f'{path}: {where}: lists differ: {pyyaml!r} / {core!r}')
            return
        for i, (a, b) in enumerate(zip(pyyaml, core)):
            compare(path, f'{where}[{i}]', a, b, key, problems)
        return
    if isinstance(pyyaml, str) and number_like(pyyaml) and key not in STRING_FIELDS:
        problems.append(f'{path}: {where}: PyYAML reads the string {pyyaml!r}')
    elif not same(pyyaml, core):
        problems.append(f'{path}: {where}: PyYAML reads {pyyaml!r} ({type(pyyaml).__name__}),'
                        f' a YAML 1.2 reader {core!r} ({type(core).__name__})')
    elif key in FLOAT_FIELDS and type(pyyaml) is not float:
        problems.append(f'{path}: {where}: {pyyaml!r} is not a float')
    elif key in INT_FIELDS and type(pyyaml) is not int:
        problems.append(f'{path}: {where}: {pyyaml!r} is not an int')
    elif key in STRING_FIELDS and type(pyyaml) is not str:
        problems.append(f'{path}: {where}: {pyyaml!r} is not a string')


def check(path, problems):
    with open(path) as f:
        text = f.read()
    compare(path, '', yaml.safe_load(text), yaml.load(text, Loader=CoreLoader), None,
            problems)


def run(cli, *args):
    result = subprocess.run([cli, *args], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"deltaseek {' '.join(args)} failed: {result.stderr}")
    return result.stdout


def same_bytes(ours, reference, problems):
    if not filecmp.cmp(ours, reference, shallow=False):
        problems.append(f'{ours} differs from {reference}')


def main():
    cli, source, reference, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    problems = []
    files = 0

    for storey_seed in (1, 2, 3):
        storey = os.path.join(work, f'storey_{storey_seed}')
        run(cli, 'generate', 'storey', '--seed', str(storey_seed), '--out', storey)
        for name in ('nominal.yaml', 'scene.yaml'):
            check(os.path.join(storey, name), problems)
            files += 1

    manifest = os.path.join(work, 'storey_1', 'nominal.yaml')
    for seed in range(1, 101):
        scenario = os.path.join(work, f'storey_1_s{seed}.yaml')
        run(cli, 'generate', 'scenario', '--manifest', manifest, '--seed', str(seed),
            '--density', '0.2', '--unexpected-rate', '0.05', '--id', f's{seed}',
            '--out', scenario)
        check(scenario, problems)
        files += 1
        if seed in (1, 6, 17, 50, 100):
            out = os.path.join(work, f'world_s{seed}')
            run(cli, 'generate', 'world', '--manifest', manifest, '--scenario', scenario,
                '--out', out)
            check(os.path.join(out, f's{seed}_ground_truth.yaml'), problems)
            files += 1

    ers = os.path.join(reference, 'generated', 'ers')
    scenario = os.path.join(work, 'ers_deviations.yaml')
    run(cli, 'generate', 'scenario', '--manifest', os.path.join(ers, 'ers_nominal.yaml'),
        '--seed', '1', '--density', '0.2', '--unexpected-rate', '0.05', '--id',
        'ers_d20_s1', '--out', scenario)
    check(scenario, problems)
    same_bytes(scenario, os.path.join(ers, 'ers_deviations.yaml'), problems)
    out = os.path.join(work, 'world_ers')
    run(cli, 'generate', 'world', '--manifest', os.path.join(ers, 'ers_nominal.yaml'),
        '--scenario', scenario, '--out', out)
    truth = os.path.join(out, 'ers_d20_s1_ground_truth.yaml')
    check(truth, problems)
    # The layout is yaml-cpp's (sequences indented), the values the reference's.
    with open(truth) as ours, open(os.path.join(ers, 'ers_d20_s1_ground_truth.yaml')) as ref:
        if yaml.safe_load(ours) != yaml.safe_load(ref):
            problems.append(f'{truth}: PyYAML reads other values than the reference\'s')
    files += 2

    # import: a turned IFC wall, and an overlay whose values PyYAML's writer puts in
    # exponent form (5e-05 -> 5.0e-05) or writes integral (2 -> 2.0), and whose
    # strings PyYAML would read as an int, a float, a bool or a date unquoted.
    overlay = os.path.join(work, 'overlay.yaml')
    with open(overlay, 'w') as f:
        f.write('elements:\n'
                '  - id: tiny_turn\n'
                '    name: "1200"\n'
                '    ifc_class: "yes"\n'
                '    pose: {xyz: [1, 2, 0.5], rpy: [0, 5e-05, -7e-08]}\n'
                '    geometry: {type: box, size: [2, 0.00002, 1.5e-06]}\n'
                '  - id: "4.5"\n'
                '    name: "2001-12-14"\n'
                '    pose: {xyz: [0.000001, 0, 3]}\n'
                '    geometry: {type: cylinder, radius: 0.00004, length: 4}\n')
    for fixture in ('rotated_placement.ifc', 'wall_opening.ifc'):
        out = os.path.join(work, 'import_' + fixture.split('.')[0])
        run(cli, 'import', '--quiet', '--ifc',
            os.path.join(source, 'scenes', 'fixtures', 'ifc', fixture), '--overlay',
            overlay, '--out', out)
        check(os.path.join(out, 'nominal.yaml'), problems)
        files += 1

    for problem in problems[:40]:
        print(problem)
    if problems:
        sys.exit(f'{len(problems)} problems in {files} files')
    print(f'{files} files read back through PyYAML to the numbers deltaseek wrote')


if __name__ == '__main__':
    main()
