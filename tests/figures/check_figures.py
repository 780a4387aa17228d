"""Compares headline figures against their recorded values (tests/data/figures.toml).

    check_figures.py FIGURES.toml NAME=RESULT.json ...

Each [[figure]] names its run (`run`, one of the NAME=RESULT.json pairs), where the figure is in that
run's JSON (`path`: dot-separated keys; `key[field=value]` picks the list entry whose field is value,
`key[N]` the N-th, from 0, or from the end when negative; an empty key stands for the node itself,
as a JSON file that is a list; a CSV file is the list of its rows, each keyed by the header),
its recorded `value`, a relative `tolerance` and which way is `better` ("lower", "higher" or "equal").
A figure worse than its value by more than its tolerance fails; one better by more than its tolerance
is reported, so that the file is updated in the same change. Exits 1 on a failure or a missing figure.
"""
import csv
import json
import re
import sys
import tomllib

SEGMENT = re.compile(r"^([A-Za-z_]*)(?:\[(?:([A-Za-z_]+)=([^\]]+)|(-?\d+))\])?$")


def lookup(document, path):
    node = document
    for segment in path.split("."):
        match = SEGMENT.match(segment)
        if not match:
            raise KeyError(f"bad path segment '{segment}'")
        key, field, wanted, index = match.groups()
        if key:
            node = node[key]
        if index is not None:
            node = node[int(index)]
        elif field is not None:
            picked = [entry for entry in node if str(entry.get(field)) == wanted]
            if len(picked) != 1:
                raise KeyError(f"{len(picked)} entries of {key} with {field} = {wanted}")
            node = picked[0]
    if isinstance(node, str):  # a CSV cell
        try:
            node = float(node)
        except ValueError:
            pass
    if not isinstance(node, (int, float)) or isinstance(node, bool):
        raise KeyError(f"{path} is not a number ({node!r})")
    return float(node)


def verdict(figure, measured):
    value, tolerance, better = figure["value"], figure["tolerance"], figure["better"]
    change = (measured - value) / abs(value) if value != 0 else measured
    if better == "equal":
        return ("ok" if abs(change) <= tolerance else "WORSE"), change
    worse = change > tolerance if better == "lower" else change < -tolerance
    improved = change < -tolerance if better == "lower" else change > tolerance
    return ("WORSE" if worse else "better: update the file" if improved else "ok"), change


def main(argv):
    with open(argv[1], "rb") as f:
        figures = tomllib.load(f)["figure"]
    runs = {}
    for pair in argv[2:]:
        name, path = pair.split("=", 1)
        with open(path, encoding="utf-8", newline="") as f:
            runs[name] = list(csv.DictReader(f)) if path.endswith(".csv") else json.load(f)
    failures = 0
    for figure in figures:
        if figure["better"] not in ("lower", "higher", "equal"):
            raise SystemExit(f"{argv[1]}: figure {figure['name']}: better must be lower, higher or equal")
        if figure["run"] not in runs:
            print(f"{'not run':>24}  {figure['name']}: no result for run {figure['run']} given")
            continue
        try:
            measured = lookup(runs[figure["run"]], figure["path"])
        except (KeyError, TypeError, IndexError) as e:
            print(f"MISSING {figure['name']}: {e}")
            failures += 1
            continue
        status, change = verdict(figure, measured)
        failures += status == "WORSE"
        print(f"{status:>24}  {figure['name']}: {measured:.6g} (recorded {figure['value']:.6g}, "
              f"{100 * change:+.2f} %, tolerance {100 * figure['tolerance']:.1f} %, {figure['better']} is better)")
    print(f"figures: {failures} worse or missing")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
