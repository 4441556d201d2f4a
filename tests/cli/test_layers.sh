#!/usr/bin/env bash
# The folders' dependencies (README, "Architecture"): the engine includes nothing of figures/ or cli/;
# the figure pipeline (figures/) reaches the engine only through plain-data headers (the run-file reader,
# the checkpoint grains, files, the spec's setting declarations, core/), never the simulator: the include
# closure of every figures/ file, followed through engine/, contains no simulator header.
# Usage: test_layers.sh <source dir>
set -u
exec python3 - "$1" <<'PY'
import os, re, sys
root = sys.argv[1]
include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
def sources(folder):
    for d, _, files in os.walk(os.path.join(root, folder)):
        for f in files:
            if f.endswith(('.cpp', '.hpp')):
                yield os.path.join(d, f)
def includes(path):
    with open(path, encoding='utf-8') as fh:
        return include.findall(fh.read())
failures = []
figure_roots = {p.split('/')[0] for p in os.listdir(os.path.join(root, 'figures'))}
# 1. the engine knows nothing of figures/ or cli/
for f in sources('engine'):
    for inc in includes(f):
        top = inc.split('/')[0]
        if top == 'cli' or (top in figure_roots and not os.path.exists(os.path.join(root, 'engine', inc))):
            failures.append(f'{os.path.relpath(f, root)} includes "{inc}" (figures/ or cli/)')
# 2. figures/ reaches only these engine headers, and through them no simulator header
allowed_engine = {'io/run_file_data.hpp', 'io/checkpoint_grains.hpp', 'io/grain_frame.hpp', 'io/text_file.hpp', 'io/atomic_file.hpp',
                  'spec/figure_spec.hpp', 'scene/packing_stats.hpp', 'scene/target_outcome.hpp',
                  'measure/height_profile_result.hpp', 'measure/observable_series.hpp'}
def engine_allowed(inc):
    return inc in allowed_engine or inc.startswith('core/')
for f in sources('figures'):
    for inc in includes(f):
        if inc.startswith('cli/'):
            failures.append(f'{os.path.relpath(f, root)} includes "{inc}" (the application)')
        elif os.path.exists(os.path.join(root, 'engine', inc)):
            if not engine_allowed(inc):
                failures.append(f'{os.path.relpath(f, root)} includes engine header "{inc}" (not a plain-data header)')
            seen, todo = set(), [inc]
            while todo:
                h = todo.pop()
                if h in seen: continue
                seen.add(h)
                p = os.path.join(root, 'engine', h)
                if not os.path.exists(p): continue
                if not engine_allowed(h):
                    failures.append(f'{os.path.relpath(f, root)} reaches "{h}" through "{inc}"')
                todo.extend(includes(p))
for x in sorted(set(failures)): print('layers:', x)
print('layers:', 'ok' if not failures else f'{len(set(failures))} violation(s)')
sys.exit(1 if failures else 0)
PY
