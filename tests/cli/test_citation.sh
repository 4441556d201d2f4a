#!/usr/bin/env bash
# CITATION.cff: well-formed (block YAML of the shapes CFF uses; with PyYAML, parsed too), the keys CFF 1.2.0
# requires, the version of project() in CMakeLists.txt, the licence of LICENSE, and the paper reproduced
# among its references (its DOI, its 8 authors), the software itself being what is cited.
# Usage: test_citation.sh SOURCE_DIR
set -u
python3 - "$1" <<'PY'
import re, sys, pathlib
src = pathlib.Path(sys.argv[1])
text = (src / "CITATION.cff").read_text(encoding="utf-8")
fails = []
top, current, authors, cited = {}, None, 0, {}
for n, line in enumerate(text.splitlines(), 1):
    if not line.strip() or line.lstrip().startswith("#"):
        continue
    if "\t" in line:
        fails.append(f"line {n}: tab")
    m = re.fullmatch(r"([a-z-]+):(?: (.*))?", line)
    if m:
        current = m.group(1)
        if current in top:
            fails.append(f"line {n}: {current} twice")
        top[current] = (m.group(2) or "").strip().strip('"')
        continue
    m = re.fullmatch(r"( +)(- )?([a-z-]+):(?: (.+))?", line)
    if not m or current is None:
        fails.append(f"line {n}: not a 'key: value' line: {line!r}")
        continue
    if current == "references":
        if len(m.group(1)) + len(m.group(2) or "") == 4:  # the first reference's own keys
            cited.setdefault(m.group(3), (m.group(4) or "").strip('"'))
        if m.group(3) == "family-names":
            authors += 1
for key in ("cff-version", "message", "title", "version", "authors", "license", "references"):
    if key not in top:
        fails.append(f"missing key {key}")
cmake = (src / "CMakeLists.txt").read_text()
version = re.search(r"project\(shear3d VERSION ([0-9.]+)", cmake).group(1)
expect = {"cff-version": "1.2.0", "title": "shear3d", "version": version,
          "license": (src / "LICENSE").read_text().split()[0]}
for key, want in expect.items():
    if top.get(key) != want:
        fails.append(f"{key} is {top.get(key)!r}, expected {want!r}")
if cited.get("doi") != "10.1103/PhysRevLett.96.038001":
    fails.append(f"references doi {cited.get('doi')!r}")
if authors != 8:
    fails.append(f"references: {authors} authors, the paper has 8")
try:
    import yaml
except ImportError:
    yaml = None
if yaml:
    data = yaml.safe_load(text)
    if str(data.get("version")) != version:
        fails.append("PyYAML reads another version")
for f in fails:
    print("FAIL", f)
print(f"CITATION.cff: version {top.get('version')}, {len(fails)} failures" + ("" if yaml else " (no PyYAML: line checks only)"))
sys.exit(1 if fails else 0)
PY
