#!/usr/bin/env bash
# Every file in tests/data/bad/ through the command that reads it: exit status 2, one line on stderr
# beginning 'error:' that names the file (with the key or line and the reason), and no output at the
# target path. Progress lines may come first (design, study, transfer, cycle); the error is the last line. Each case
# states the words its error must contain: a TOML file in its first line, `# expect: A | B` (each
# piece must appear), any other file in a sibling NAME.expect, one piece per line.
set -u
shopt -s nullglob
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
files=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# The pieces of text BAD's error must contain, one per line (bash builtins only: the runs below are
# many, and a fork per check would cost more than the command under test).
expectations() {
  local bad=$1 first
  if [[ $bad == *.toml ]]; then
    IFS= read -r first <"$bad"
    [[ $first == '# expect: '* ]] || return 0
    first=${first#'# expect: '}
    printf '%s\n' "${first// | /$'\n'}"
  elif [ -f "$bad.expect" ]; then
    printf '%s\n' "$(<"$bad.expect")"
  fi
}

# run BAD TARGET COMMAND...: the command must refuse BAD and leave TARGET absent.
run() {
  local bad=$1 target=$2
  shift 2
  files=$((files + 1))
  rm -rf "$target"
  "$@" >"$work/out" 2>"$work/err"
  local status=$?
  local name=${bad##*/} lines errors=0 line last=""
  mapfile -t lines <"$work/err"
  for line in "${lines[@]}"; do
    [[ $line == error:* ]] && errors=$((errors + 1))
  done
  ((${#lines[@]} > 0)) && last=${lines[-1]}
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2 ($*)"
  [[ $errors -eq 1 && $last == "error: "*"$name"* ]] || fail "$name: message '$last'"
  if ((${#lines[@]} != 1)); then
    local progress=0
    for line in "${lines[@]}"; do
      [[ $line == design:* || $line == study:* || $line == transfer:* || $line == cycle:* ]] && progress=1
    done
    ((progress)) || fail "$name: stderr has ${#lines[@]} lines"
  fi
  local expected piece
  expected=$(expectations "$bad")
  [ -n "$expected" ] || fail "$name: states no expected message (# expect: … or $name.expect)"
  while IFS= read -r piece; do
    [[ -z $piece || $last == *"$piece"* ]] || fail "$name: the message '$last' lacks '$piece'"
  done <<<"$expected"
  [ -e "$target" ] && fail "$name: wrote $target"
  [ -s "$work/out" ] && fail "$name: printed output"
  local leftovers=("$work"/*tmp-* "$work"/.*tmp-*)
  [ ${#leftovers[@]} -eq 0 ] || fail "$name: a temporary file was left behind"
}

for bad in "$DATA"/bad/*.toml; do
  run "$bad" "$work/sample.csv" "$TAKT" sample "$bad" --rate 1000 --out "$work/sample.csv"
  run "$bad" "$work/none" "$TAKT" evaluate "$bad"
  # takt export reads profile and move files (a path file is refused before it is read).
  [[ $(basename "$bad") == path_* ]] || run "$bad" "$work/knots.csv" "$TAKT" export "$bad" --format pvt --out "$work/knots.csv"
done
for bad in "$DATA"/bad/design/*.toml; do
  run "$bad" "$work/design" "$TAKT" design "$bad" --out "$work/design"
done
for bad in "$DATA"/bad/cell/*.toml; do
  # A small search: the refusals come before it, or (a window too short) after any search.
  run "$bad" "$work/transfer" "$TAKT" transfer "$bad" --from foup --to aligner --population 12 --generations 10 --out "$work/transfer"
  run "$bad" "$work/cycle" "$TAKT" cycle "$bad" --route foup,aligner,foup --population 12 --generations 10 --out "$work/cycle"
done
for bad in "$DATA"/bad/robot/*.toml; do
  run "$bad" "$work/sim" "$TAKT" simulate "$EXAMPLES/cubic_linear.toml" --robot "$bad" --out "$work/sim"
done
for bad in "$DATA"/bad/study/*.toml; do
  run "$bad" "$work/study" "$TAKT" study "$bad" --out "$work/study" --no-plots
done
for bad in "$DATA"/bad/calibration/*.toml; do
  run "$bad" "$work/calibration" "$TAKT" calibrate "$bad" --out "$work/calibration"
done
for bad in "$DATA"/bad/csv/*.csv; do
  run "$bad" "$work/none" "$TAKT" rsm fit "$bad"
done
for bad in "$DATA"/bad/ilc_step/*.csv; do
  run "$bad" "$work/next.csv" "$TAKT" ilc-step --reference "$DATA/ilc_step/reference.csv" \
    --input "$DATA/ilc_step/input.csv" --measured "$bad" --out "$work/next.csv"
done
for bad in "$DATA"/bad/modal/*.csv; do
  run "$bad" "$work/none" "$TAKT" modal "$bad"
done
# The good logs pass, so the refusals above are the bad files' doing.
"$TAKT" ilc-step --reference "$DATA/ilc_step/reference.csv" --input "$DATA/ilc_step/input.csv" \
  --measured "$DATA/ilc_step/input.csv" --out "$work/next.csv" || fail "ilc-step on good logs"
[ "$(ls "$DATA"/bad/*.toml "$DATA"/bad/*/* | wc -l)" -ge 40 ] || fail "fewer than 40 bad files"

echo "bad inputs: $files runs, $failures failed"
[ "$failures" -eq 0 ]
