#!/usr/bin/env python3
"""The layering of the library, checked on its #include lines (docs/architecture.md, "Layout").

Every file under include/slender/<module>/ and src/<module>/ belongs to <module>; every file under
apps/ to the top layer. A file may include a header of its own module or of a module below it:

    core < model < kinematics < statics < {calibration, planning} < control < sim < io < net < apps

(calibration and planning are siblings: neither includes the other). A module's private headers
(src/<module>/detail/, included as "<module>/detail/...") are for that module alone. A folder
under include/slender/ or src/ that is not in the order fails too, so that a new module is given
its place here. Exit 1 and one line per wrong include (file:line), 0 when none.

Usage: scripts/check-layers.py [SOURCE_DIR]   (default: the tree this script is in)
"""
import pathlib
import re
import sys

# Each module's layer; a module may include those of a lower layer and its own.
LAYERS = {
    "core": 0,
    "model": 1,
    "kinematics": 2,
    "statics": 3,
    "calibration": 4,
    "planning": 4,
    "control": 5,
    "sim": 6,
    "io": 7,
    "net": 8,
    "apps": 9,
}
# "slender/<module>/..." (public) or "<module>/detail/..." (private, from src/).
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](?:slender/(?P<public>\w+)/|(?P<private>\w+)/detail/)')
SOURCES = (".hpp", ".cpp", ".h", ".cc")


def files_of(root: pathlib.Path):
    """(module, file) of every source file the check covers."""
    for top in (root / "include" / "slender", root / "src"):
        for folder in sorted(p for p in top.iterdir() if p.is_dir()):
            for path in sorted(folder.rglob("*")):
                if path.suffix in SOURCES:
                    yield folder.name, path
    for path in sorted((root / "apps").rglob("*")):
        if path.suffix in SOURCES:
            yield "apps", path


def check(root: pathlib.Path) -> list[str]:
    problems = []
    unknown = set()
    for module, path in files_of(root):
        if module not in LAYERS:
            unknown.add(module)
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            match = INCLUDE.match(line)
            if not match:
                continue
            where = f"{path.relative_to(root)}:{number}"
            target = match.group("public") or match.group("private")
            if target not in LAYERS:
                problems.append(f"{where}: includes {target}, a module not in the layer order")
            elif match.group("private") and target != module:
                problems.append(f"{where}: {module} includes {target}'s private detail/ header")
            elif target != module and LAYERS[target] >= LAYERS[module]:
                relation = "a sibling" if LAYERS[target] == LAYERS[module] else "a module above it"
                problems.append(f"{where}: {module} includes {target}, {relation}")
    problems += [f"{module}: a module folder not in the layer order (scripts/check-layers.py)"
                 for module in sorted(unknown)]
    return problems


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the layering", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
