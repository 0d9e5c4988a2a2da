#!/usr/bin/python3
"""Checks the include graph of src/ against src/layers.txt (docs/architecture.md).

  tools/check_layers.py [--root DIR]   exit 0 when every #include is allowed, 1 otherwise
  tools/check_layers.py --self-test    checks that an upward include is caught

Each violation is printed as FILE:LINE: LAYER may not include HEADER (layer X).
"""
import argparse
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def read_table(path):
    """The table: {layer: (allowed layers, owned external prefixes)}, in file order."""
    table = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.split('#', 1)[0].strip()
            if not line:
                continue
            if ':' not in line:
                sys.exit(f'{path}:{number}: expected "LAYER: LAYERS | EXTERNAL"')
            layer, rest = line.split(':', 1)
            deps, _, external = rest.partition('|')
            table[layer.strip()] = (set(deps.split()), set(external.split()))
    for layer, (deps, _) in table.items():
        for d in deps:
            if d not in table:
                sys.exit(f'{path}: layer {layer} names unknown layer {d}')
    return table


def layer_of(relative, layers):
    """The layer a path under src/ belongs to (longest matching folder), or None."""
    for layer in sorted(layers, key=len, reverse=True):
        if relative.startswith(layer + '/'):
            return layer
    return None


def check(root):
    """Violations in root/src, as printable lines."""
    src = os.path.join(root, 'src')
    table = read_table(os.path.join(src, 'layers.txt'))
    owners = {}
    for layer, (_, external) in table.items():
        for prefix in external:
            owners.setdefault(prefix, set()).add(layer)
    problems = []
    for folder, _, files in sorted(os.walk(src)):
        for name in sorted(files):
            if not name.endswith(('.h', '.cc', '.cpp')):
                continue
            path = os.path.join(folder, name)
            relative = os.path.relpath(path, src)
            layer = layer_of(relative, table)
            if layer is None:
                problems.append(f'{path}:1: not in any layer of src/layers.txt')
                continue
            allowed = table[layer][0] | {layer}
            with open(path, errors='replace') as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    header = m.group(2)
                    if m.group(1) == '"':
                        target = layer_of(header, table)
                        if target is not None and target not in allowed:
                            problems.append(f'{path}:{number}: {layer} may not include '
                                            f'"{header}" (layer {target})')
                    else:
                        prefix = header.split('/')[0]
                        if prefix in owners and layer not in owners[prefix]:
                            problems.append(
                                f'{path}:{number}: {layer} may not include <{header}> '
                                f'(only {", ".join(sorted(owners[prefix]))})')
    return problems


def self_test():
    """An upward include and a foreign external header in a scratch tree must be caught."""
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, 'src', 'core'))
        os.makedirs(os.path.join(root, 'src', 'gp'))
        with open(os.path.join(root, 'src', 'layers.txt'), 'w') as f:
            f.write('core:\ngp: core | yaml-cpp\n')
        with open(os.path.join(root, 'src', 'gp', 'tree.h'), 'w') as f:
            f.write('#include "core/rng.h"\n#include <yaml-cpp/yaml.h>\n')
        if check(root):
            print('self-test: a clean tree was reported', file=sys.stderr)
            return 1
        with open(os.path.join(root, 'src', 'core', 'rng.h'), 'w') as f:
            f.write('#include <vector>\n#include "gp/tree.h"\n#include <yaml-cpp/yaml.h>\n')
        problems = check(root)
        if len(problems) != 2 or ':2:' not in problems[0] or ':3:' not in problems[1]:
            print('self-test: expected two violations, got', problems, file=sys.stderr)
            return 1
    print('self-test: upward include and foreign external header caught')
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--root', default=os.path.join(os.path.dirname(__file__), '..'))
    parser.add_argument('--self-test', action='store_true')
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    problems = check(args.root)
    for p in problems:
        print(p)
    if problems:
        print(f'{len(problems)} include(s) break the layering of src/layers.txt', file=sys.stderr)
        return 1
    print('layering: every include of src/ is allowed by src/layers.txt')
    return 0


if __name__ == '__main__':
    sys.exit(main())
