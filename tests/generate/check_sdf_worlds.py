#!/usr/bin/env python3
"""Every world `deltaseek generate world` writes parses as XML (xml.etree) and holds
one <model> per element: the nominal world one per manifest element, the deviated one
one per actual element (the ground truth's summary counts), with unique names and
every mesh uri naming a file beside the world.

usage: check_sdf_worlds.py DELTASEEK_CLI SOURCE_DIR REFERENCE_DIR WORK_DIR
"""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml


def run(cli, *args):
    result = subprocess.run([cli, *args], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"deltaseek {' '.join(args)} failed: {result.stderr}")
    return result.stdout


def check_world(path, expected_models):
    root = ET.parse(path).getroot()
    assert root.tag == 'sdf' and root.get('version') == '1.10', path
    worlds = root.findall('world')
    assert len(worlds) == 1, path
    models = worlds[0].findall('model')
    assert len(models) == expected_models, f'{path}: {len(models)} models, expected {expected_models}'
    names = [m.get('name') for m in models]
    assert len(set(names)) == len(names), f'{path}: model names repeat'
    folder = os.path.dirname(path)
    for uri in worlds[0].iter('uri'):
        mesh = os.path.normpath(os.path.join(folder, uri.text))
        assert os.path.isfile(mesh), f'{path}: mesh {uri.text} not found'
    plugins = [p.get('name') for p in worlds[0].findall('plugin')]
    assert plugins == ['gz::sim::systems::Physics', 'gz::sim::systems::UserCommands',
                       'gz::sim::systems::SceneBroadcaster', 'gz::sim::systems::Sensors',
                       'gz::sim::systems::Imu'], path
    return len(models)


def main():
    cli, source, reference, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    benchmarks = os.path.join(reference, 'ros2_ws/src/deltaseek_gazebo/config/benchmarks')
    runs = [
        ('hall_b', ['--scene', os.path.join(source, 'scenes/hall_b')]),
        ('ers', ['--manifest', os.path.join(reference, 'generated/ers/ers_nominal.yaml'),
                 '--scenario', os.path.join(reference, 'generated/ers/ers_deviations.yaml')]),
        ('demo', ['--manifest', os.path.join(benchmarks, 'demo_nominal.yaml'),
                  '--scenario', os.path.join(benchmarks, 'demo_deviations.yaml')]),
        ('room', ['--manifest', os.path.join(reference, 'generated/room/room_nominal.yaml'),
                  '--scenario', os.path.join(benchmarks, 'hall_b_deviations.yaml')]),
    ]
    # A mesh scene: the wall-with-an-opening fixture imported as a PLY mesh, and a
    # scenario that moves it and adds a cylinder.
    mesh_scene = os.path.join(work, 'mesh_scene')
    run(cli, 'import', '--quiet', '--geometry', 'mesh', '--ifc',
        os.path.join(source, 'scenes/fixtures/ifc/wall_opening.ifc'), '--out', mesh_scene)
    manifest = os.path.join(mesh_scene, 'nominal.yaml')
    wall = yaml.safe_load(open(manifest))['elements'][0]['id']
    scenario = os.path.join(mesh_scene, 'turned.yaml')
    with open(scenario, 'w') as out:
        out.write('scenario: {id: turned}\ndeviations:\n'
                  f'  - {{id: t, type: displaced, target: "{wall}", translation: [0.5, 0, 0]}}\n'
                  '  - id: box\n    type: unexpected\n    element: {id: box, pose: {xyz: [1, 1, 0.5]}, '
                  'geometry: {type: cylinder, radius: 0.3, length: 1}}\n')
    runs.append(('mesh', ['--manifest', manifest, '--scenario', scenario]))
    # A wall turned 30 degrees, resized along its own x: a shear of the world-frame
    # PLY, so the deviated world names a transformed copy written beside it.
    turned_scene = os.path.join(work, 'turned_scene')
    run(cli, 'import', '--quiet', '--geometry', 'mesh', '--ifc',
        os.path.join(source, 'scenes/fixtures/ifc/rotated_placement.ifc'), '--out',
        turned_scene)
    manifest = os.path.join(turned_scene, 'nominal.yaml')
    wall = yaml.safe_load(open(manifest))['elements'][0]['id']
    scenario = os.path.join(turned_scene, 'longer.yaml')
    with open(scenario, 'w') as out:
        out.write('scenario: {id: longer}\ndeviations:\n'
                  f'  - {{id: r, type: resized, target: "{wall}", scale_factors: [1.5, 1, 1]}}\n')
    runs.append(('sheared', ['--manifest', manifest, '--scenario', scenario]))
    checked = 0
    for name, args in runs:
        out = os.path.join(work, name)
        lines = run(cli, 'generate', 'world', *args, '--out', out).splitlines()
        nominal_sdf, deviated_sdf, truth = lines[0], lines[1], lines[2]
        summary = yaml.safe_load(open(truth))['summary']
        check_world(nominal_sdf, summary['nominal_element_count'])
        check_world(deviated_sdf, summary['actual_element_count'])
        checked += 2
    sheared = os.path.join(work, 'sheared')
    copies = os.listdir(os.path.join(sheared, 'longer_deviated_meshes'))
    assert len(copies) == 1 and copies[0].endswith('.ply'), copies
    print(f'{checked} worlds parse with one <model> per element')


if __name__ == '__main__':
    main()
