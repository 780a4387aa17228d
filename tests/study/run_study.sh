#!/usr/bin/env bash
# Runs `takt study` once on a copy of examples/study.toml with a smaller budget, into OUT (replaced),
# for the checks that share it (study_test.sh, render_test.sh). Its stderr is kept in OUT.log.
#   run_study.sh OUT reduced|smoke
#   reduced: NSGA-II of 24 × 30 and each transfer leg's search 24 × 30 (every step, smaller searches);
#            the frog-leg's legs 8 × 4, the cluster tool's 8 × 1;
#   smoke:   16 × 10 searches, 2 ILC iterations, 2 settling repeats: every code path under the sanitizers
#            (8 × 4 finds no feasible rotation design).
set -u
out=$1 budget=$2
rm -rf "$out" "$out.toml" "${out}_cluster.toml" "$out.log"
mkdir -p "$(dirname "$out")"
# The route on the frog-leg ([cell.linkage]: two designs a leg) at 8 × 4 and the cluster tool's lots
# ([cell.cluster], both sequences) at 8 × 1 in both: their code paths, not their convergence (the
# figures check runs them at their default budgets).
linkage=(-e '/^\[cell.linkage\]/,/^\[/ s/^population = .*/population = 8/'
  -e '/^\[cell.linkage\]/,/^\[/ s/^generations = .*/generations = 4/'
  -e '/^\[cell.cluster\]/,$ s/^population = .*/population = 8/'
  -e '/^\[cell.cluster\]/,$ s/^generations = .*/generations = 1/')
case $budget in
  reduced) edits=(-e 's/^population = .*/population = 24/' -e 's/^generations = .*/generations = 30/' "${linkage[@]}") ;;
  smoke) edits=(-e 's/^population = .*/population = 16/' -e 's/^generations = .*/generations = 10/'
    -e 's/^iterations = .*/iterations = 2/' -e 's/^repeats = .*/repeats = 2/' "${linkage[@]}") ;;
  *) echo "run_study.sh: unknown budget $budget" >&2; exit 2 ;;
esac
# The cluster tool's arm simulated at 1 kHz (its own rate is 10 kHz): the same code, a tenth of the steps.
sed 's/^rate = .*/rate = 1000.0/' "$EXAMPLES/cluster.toml" >"${out}_cluster.toml"
edits+=(-e "/^\[cell.cluster\]/a file = \"$(basename "$out")_cluster.toml\"")
sed "${edits[@]}" "$EXAMPLES/study.toml" >"$out.toml"
"$TAKT" study "$out.toml" --out "$out" 2>"$out.log" || { echo "FAIL: study ($budget): $(tail -n 1 "$out.log")"; exit 1; }
echo "study ($budget) written to $out"
