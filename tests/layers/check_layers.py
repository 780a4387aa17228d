"""The include order of docs/architecture.md, checked on every #include of the code.

A module may include itself, the shared top-level headers (takt/error.hpp, takt/choice.hpp, takt/version.hpp) and the
modules ranked above it; an include of a module ranked at or below it (other than itself), or of a
module the order does not list, fails. python/ must include nothing from cli/.
usage: python3 check_layers.py REPO_ROOT
"""
import pathlib
import re
import sys

SHARED = {"error.hpp", "choice.hpp", "version.hpp"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def module_ranks(architecture):
    ranks = {}
    for line in architecture.splitlines():
        m = re.match(r"^(\d+)\.\s+(.*)$", line)
        if not m:
            continue
        head = m.group(2).split(" — ")[0]
        for name in re.findall(r"`([a-z_]+)`", head):
            ranks[name] = int(m.group(1))
    return ranks


def module_of(path, root):
    parts = path.relative_to(root).parts
    if parts[0] in ("cli", "python"):
        return parts[0]
    if parts[0] == "src":
        return parts[1] if len(parts) > 2 else None
    if parts[:2] == ("include", "takt"):
        return parts[2] if len(parts) > 3 else None
    return None


def included_module(include, source, root):
    """The module an include names: takt/<module>/…, a relative path, or a sibling file."""
    if include.startswith("takt/"):
        rest = include[len("takt/"):]
        return None if rest in SHARED else rest.split("/")[0]
    target = (source.parent / include).resolve()
    try:
        return module_of(target, root)
    except ValueError:
        return None


def check(root):
    """(files checked, modules listed, failures) of the tree at root."""
    ranks = module_ranks((root / "docs" / "architecture.md").read_text())
    if not ranks:
        return 0, 0, ["docs/architecture.md lists no modules"]
    failures = []
    files = 0
    for folder in ("src", "include", "cli", "python"):
        for source in sorted((root / folder).rglob("*")):
            if source.suffix not in (".cpp", ".hpp", ".h") or not source.is_file():
                continue
            files += 1
            module = module_of(source, root)
            if module is None:
                continue
            if module not in ranks:
                failures.append(f"{source.relative_to(root)}: module '{module}' is not in docs/architecture.md")
                continue
            for include in INCLUDE.findall(source.read_text()):
                other = included_module(include, source, root)
                if other is None or other == module:
                    continue
                if other not in ranks:
                    failures.append(f"{source.relative_to(root)}: includes {include}, of no listed module")
                elif ranks[other] >= ranks[module]:
                    failures.append(
                        f"{source.relative_to(root)}: {module} (rank {ranks[module]}) includes {include}, "
                        f"{other} (rank {ranks[other]})")
    return files, len(ranks), failures


def self_test():
    """The checker on a small tree with known faults: it must find exactly them."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "docs").mkdir()
        (root / "docs" / "architecture.md").write_text("1. `low` — x\n2. `mid`, `side` — y\n3. `cli`, `python`\n")
        files = {
            "src/low/a.cpp": '#include "takt/low/a.hpp"\n#include "takt/error.hpp"\n',
            "src/mid/b.cpp": '#include "takt/low/a.hpp"\n#include "takt/side/c.hpp"\n',  # same rank
            "include/takt/low/a.hpp": '#include "takt/mid/b.hpp"\n',  # upward
            "src/side/c.cpp": '#include "../low/d.hpp"\n',
            "python/m.cpp": '#include "../cli/x.hpp"\n',  # python includes cli
            "src/rogue/e.cpp": "",  # unlisted module
        }
        for name, text in files.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        _, _, failures = check(root)
        expected = ["src/mid/b.cpp", "include/takt/low/a.hpp", "python/m.cpp", "src/rogue/e.cpp"]
        found = sorted(f.split(":")[0] for f in failures)
        if found != sorted(expected):
            print("layers: the self-test found", found, "instead of", sorted(expected))
            return False
    return True


def main():
    if not self_test():
        return 1
    root = pathlib.Path(sys.argv[1]).resolve()
    files, modules, failures = check(root)
    for failure in failures:
        print("layers:", failure)
    print(f"layers: {files} files, {modules} modules, {len(failures)} includes against the order")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
