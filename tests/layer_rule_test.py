#!/usr/bin/env python3
"""The layer rule of src/ (docs/design.md): each folder includes only the folders
below it. Fails, naming the file, the line and the include, on every include of a
project header that the rule does not allow, and on a folder the rule does not
know (a new one must be placed in the rule first).

usage: layer_rule_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

# Each folder of src/ and the folders its files may include (besides its own). The
# order is the layering, bottom first; docs/design.md says why.
ALLOWED = {
    "simplification": set(),
    "system": set(),
    "model": {"simplification"},
    "kinematics": {"model", "simplification"},
    "dynamics": {"kinematics", "model", "simplification"},
    "planning": {"dynamics", "kinematics", "model", "simplification"},
    "emitters": {"planning", "dynamics", "kinematics", "model", "simplification", "system"},
    "simulation": {"emitters", "planning", "dynamics", "kinematics", "model", "simplification", "system"},
    "api": {"eomgen", "simulation", "emitters", "planning", "dynamics", "kinematics", "model", "simplification",
            "system"},
    "cli": {"eomgen", "api", "simulation", "emitters", "planning", "dynamics", "kinematics", "model",
            "simplification", "system"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z_]+)/[^"]+"')


def problems_of(source_dir: str) -> list:
    src = pathlib.Path(source_dir) / "src"
    problems = []
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        if folder.name not in ALLOWED:
            problems.append(f"src/{folder.name}/: a folder the layer rule does not place (docs/design.md)")
            continue
        allowed = ALLOWED[folder.name] | {folder.name}
        for path in sorted(folder.rglob("*.[ch]pp")):
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) not in allowed:
                    problems.append(f"{path.relative_to(source_dir)}:{number}: includes {m.group(1)}/, which "
                                    f"src/{folder.name}/ may not (it may include: "
                                    f"{', '.join(sorted(ALLOWED[folder.name])) or 'nothing of the project'})")
    return problems


def self_test() -> None:
    """The check itself: a tree with a kinematics file that includes dynamics/ and an
    unplaced folder gives exactly those two problems."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        for rel, text in {"src/kinematics/a.cpp": '#include "model/model.hpp"\n#include "dynamics/x.hpp"\n',
                          "src/widgets/b.hpp": "",
                          "src/model/c.hpp": '#include <vector>\n#include "simplification/y.hpp"\n'}.items():
            path = pathlib.Path(d) / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
        found = problems_of(d)
        assert len(found) == 2, found
        assert found[0].startswith("src/kinematics/a.cpp:2: includes dynamics/"), found
        assert "src/widgets/" in found[1], found


if __name__ == "__main__":
    sys.path.insert(0, str(pathlib.Path(__file__).parent))
    from rule_check import run
    sys.exit(run(self_test, problems_of, sys.argv[1], "layer rule: {count} include(s) against docs/design.md", "layer rule: every include of src/ follows docs/design.md"))
