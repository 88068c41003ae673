#!/usr/bin/env python3
"""The layer rule of docs/architecture.md, checked on the source tree.

A plugin folder (plugins/<family>/<name>) may include headers from itself, its family's
common/, libs/ and the framework's public headers, and link libraries defined there; never
from or to another plugin folder. Code outside plugins/ (benchmarks, fuzz targets, tools, tests)
reaches a plugin's core only through its public headers (core/include/pnlidar/<family>/, or a
family common/'s include/ and testing/). Exit 0 when the tree keeps the rule, 1 with each breach
(file, what it reaches, whose it is).

  plugin_boundaries.py <source root>
  plugin_boundaries.py --self-test     a made-up tree with one breach of each kind is caught
"""
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
ADD_LIBRARY = re.compile(r'add_library\(\s*([A-Za-z0-9_:]+)')
TARGET_NAME = re.compile(r'[A-Za-z0-9_]+::[A-Za-z0-9_]+|pnlidar_[A-Za-z0-9_]+')


def plugin_folders(root):
    plugins = os.path.join(root, 'plugins')
    for family in sorted(os.listdir(plugins)):
        if not os.path.isdir(os.path.join(plugins, family)):
            continue
        for name in sorted(os.listdir(os.path.join(plugins, family))):
            if os.path.isfile(os.path.join(plugins, family, name, 'CMakeLists.txt')):
                yield family, name


def files_under(folder, suffixes):
    for dirpath, _, names in os.walk(folder):
        for f in names:
            if f.endswith(suffixes):
                yield os.path.join(dirpath, f)


def allowed(folder_key, owner_key):
    """May folder (family, name) use what owner (family, name) holds?"""
    return owner_key == folder_key or owner_key == (folder_key[0], 'common')


def shared_headers(root):
    """The framework's and libs/' headers, which anyone may include."""
    return [h for d in ('framework', 'libs') for h in files_under(os.path.join(root, d), ('.h', '.hpp'))]


def outside_includes(folder, shared):
    """(file, header) for each quoted include under `folder` that is neither beside the file
    nor a framework or libs/ header."""
    for path in files_under(folder, ('.h', '.hpp', '.cpp')):
        with open(path, errors='replace') as text:
            for line in text:
                m = INCLUDE.match(line)
                if not m:
                    continue
                header = m.group(1)
                if os.path.exists(os.path.join(os.path.dirname(path), header)):
                    continue
                if not any(h.endswith('/' + header) for h in shared):
                    yield path, header


def include_breaches(root, folders, headers):
    shared = shared_headers(root)
    for key in folders:
        own = headers[key] + headers.get((key[0], 'common'), [])
        for path, header in outside_includes(os.path.join(root, 'plugins', *key), shared):
            tail = '/' + header
            if any(h.endswith(tail) for h in own):
                continue
            owners = [k for k, hs in headers.items() if not allowed(key, k) and any(h.endswith(tail) for h in hs)]
            if owners:
                yield os.path.relpath(path, root), 'includes "%s"' % header, owners


OUTSIDE = ('bench', 'tests', 'tools', 'examples')


def public(header):
    return '/include/pnlidar/' in header or ('/common/' in header and '/testing/' in header)


def private_header_breaches(root, headers):
    shared = shared_headers(root)
    for top in OUTSIDE:
        for path, header in outside_includes(os.path.join(root, top), shared):
            matches = [(k, h) for k, hs in headers.items() for h in hs if h.endswith('/' + header)]
            if matches and not any(public(h) for _, h in matches):
                yield os.path.relpath(path, root), 'includes private "%s"' % header, sorted({k for k, _ in matches})


def link_breaches(root, folders):
    defined = {}
    lists = {}
    for key in folders:
        folder = os.path.join(root, 'plugins', *key)
        text = ''.join(open(p).read() for p in files_under(folder, ('CMakeLists.txt',)))
        lists[key] = text
        for m in ADD_LIBRARY.finditer(text):
            defined[m.group(1)] = key
    for key, text in lists.items():
        for name in sorted(set(TARGET_NAME.findall(text))):
            owner = defined.get(name)
            if owner and not allowed(key, owner):
                yield 'plugins/%s/%s/CMakeLists.txt' % key, 'links %s' % name, [owner]


def breaches(root):
    folders = list(plugin_folders(root))
    headers = {k: list(files_under(os.path.join(root, 'plugins', *k), ('.h', '.hpp'))) for k in folders}
    return (list(include_breaches(root, folders, headers)) + list(link_breaches(root, folders))
            + list(private_header_breaches(root, headers)))


def report(root):
    found = breaches(root)
    for where, what, owners in found:
        print('%s: %s, which is in %s' % (where, what, ', '.join('plugins/%s/%s' % o for o in owners)))
    if found:
        print('%d breach(es) of the layer rule: a plugin uses only its own folder, its family\'s common/, '
              'libs/ and the framework, and other code uses a plugin\'s core through its public headers '
              '(core/include/pnlidar/<family>/; docs/architecture.md)' % len(found))
    return 1 if found else 0


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(path, text):
            full = os.path.join(root, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, 'w') as f:
                f.write(text)
        write('framework/include/pnlidar/stage.h', '')
        write('libs/maths/include/pnlidar/maths/mean.h', '')
        write('plugins/a/common/CMakeLists.txt', 'add_library(pnlidar_a_common INTERFACE)\n')
        write('plugins/a/common/include/a_common.h', '')
        write('plugins/a/one/CMakeLists.txt', 'add_library(pnlidar_one_core STATIC x.cpp)\n')
        write('plugins/a/one/core/one.h', '')
        write('plugins/a/two/CMakeLists.txt', 'target_link_libraries(t pnlidar_a_common pnlidar_one_core)\n')
        write('plugins/a/two/two.cpp', '#include "pnlidar/stage.h"\n#include "pnlidar/maths/mean.h"\n'
                                       '#include "a_common.h"\n#include "one.h"\n')
        write('plugins/a/one/core/include/pnlidar/a/one_public.h', '')
        write('bench/one_bench.cpp', '#include "pnlidar/a/one_public.h"\n#include "one.h"\n')
        found = breaches(root)
        expected = [('plugins/a/two/two.cpp', 'includes "one.h"', [('a', 'one')]),
                    ('plugins/a/two/CMakeLists.txt', 'links pnlidar_one_core', [('a', 'one')]),
                    ('bench/one_bench.cpp', 'includes private "one.h"', [('a', 'one')])]
        if found != expected:
            print('self-test failed: found %r, expected %r' % (found, expected))
            return 1
        print('self-test: the three breaches found, nothing else')
        return 0


if __name__ == '__main__':
    if len(sys.argv) == 2 and sys.argv[1] == '--self-test':
        sys.exit(self_test())
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(report(sys.argv[1]))
