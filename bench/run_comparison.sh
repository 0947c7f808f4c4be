#!/usr/bin/env bash
# BAL comparison: `alidade bal` against the Ceres baseline (ceres_bal, the
# same problem, residual function and datum; see ceres_bal.cpp) on the BAL
# files, each run RUNS times with the same invocation (--threads THREADS),
# the solvers taking turns,
# recording the solve time (median), final cost, iterations and peak
# resident memory (/usr/bin/time -f %M, median). Ceres is also run on the
# free network (--free: no datum, Ceres' own bundle_adjuster setting).
# The markdown table replaces the section "## BAL comparison" of bench/README.md.
#
# Usage: bench/run_comparison.sh [BUILD_DIR] [DATA_DIR]      (RUNS, THREADS from the environment)
# Defaults: BUILD_DIR = build-bal, DATA_DIR = ../shared/data/bal, RUNS = 3, THREADS = 2.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
data=${2:-$root/../shared/data/bal}
runs=${RUNS:-3}
threads=${THREADS:-2}
alidade=$build/cli/alidade
ceres=$build/bench/ceres_bal
for exe in "$alidade" "$ceres"; do
  [ -x "$exe" ] || { echo "run_comparison: $exe not built" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
field() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$2"; }

# once NAME COMMAND...: one run, appends "time cost iterations memory_kB status" to NAME.runs.
once() {
  local out=$work/$1
  shift
  local status=0
  /usr/bin/time -f %M -o "$out.mem" "$@" > "$out.out" 2> "$out.err" || status=$?
  echo "$(field time "$out.out") $(field 'final cost' "$out.out") \
$(field iterations "$out.out") $(tail -1 "$out.mem") $status" >> "$out.runs"
}

# summary NAME: "time cost iterations memory_MB status": median time and memory; cost,
# iterations and status of the median-time run.
summary() {
  local runs_file=$work/$1.runs t memory
  t=$(awk '{print $1}' "$runs_file" | median)
  memory=$(awk '{print $4}' "$runs_file" | median)
  awk -v t="$t" -v m="$memory" '$1 == t {printf "%s %s %s %.0f %s\n", $1, $2, $3, m / 1024, $5; exit}' \
    "$runs_file"
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
rows=()
for file in "$data"/problem-*.txt.bz2; do
  problem=$(basename "$file" .txt.bz2)
  echo "run_comparison: $problem" >&2
  rm -f "$work"/*.runs
  # Interleaved, so that a change of the machine's load affects all alike.
  for ((k = 1; k <= runs; ++k)); do
    once alidade "$alidade" bal "$file" --threads "$threads"
    once ceres "$ceres" "$file" --threads "$threads"
    once free "$ceres" "$file" --threads "$threads" --free
  done
  read -r a_time a_cost a_iter a_mem a_status < <(summary alidade)
  read -r c_time c_cost c_iter c_mem c_status < <(summary ceres)
  read -r f_time f_cost f_iter f_mem f_status < <(summary free)
  ratio=$(awk -v a="$a_time" -v c="$c_time" 'BEGIN {printf "%.2f", a / c}')
  excess=$(awk -v a="$a_cost" -v c="$c_cost" 'BEGIN {printf "%+.1e", (a - c) / c}')
  verdict=$(awk -v a="$a_cost" -v c="$c_cost" -v at="$a_time" -v ct="$c_time" \
    'BEGIN {print (a <= c * (1 + 1e-6) && at <= ct / 2) ? "yes" : "no"}')
  conv() { [ "$1" = 0 ] && echo "" || echo " (not converged)"; }
  rows+=("| $problem | $a_time | $c_time | $ratio | $a_cost$(conv "$a_status") | $c_cost | $excess \
| $a_iter / $c_iter | $a_mem / $c_mem | $f_time, $f_cost, $f_iter | $verdict |")
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

section=$work/section.md
{
  echo "## BAL comparison"
  echo
  echo "\`bench/run_comparison.sh\`: \`alidade bal FILE --threads $threads\` against"
  echo "\`ceres_bal FILE --threads $threads\` (Ceres $(dpkg-query -W -f='${Version}' libceres-dev 2>/dev/null || echo '?'),"
  echo "SPARSE_SCHUR, Levenberg-Marquardt, function tolerance 1e-8, at most 50 iterations), both on the"
  echo "same problem: alidade's BAL residual function, sigma 1 pixel, the same minimal-constraint datum"
  echo "(io/bal_file.hpp). Times are of the solve alone (reading excluded), median of $runs runs (the solvers taking turns); the"
  echo "final cost (half the sum of squared residuals), iterations and peak memory are those of the"
  echo "median run. Target: alidade's cost <= Ceres' (1 + 1e-6) at <= half Ceres' time."
  echo
  echo "Machine: $(nproc) cores, $(. /etc/os-release && echo "$PRETTY_NAME"); $(date)."
  echo "Load average (1, 5, 15 min) before: $load_before; after: $load_after."
  echo
  echo "| problem | alidade s | Ceres s | ratio | alidade cost | Ceres cost | (a - c) / c \
| iterations a / c | peak MB a / c | Ceres free network: s, cost, iterations | target met |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} > "$section"

readme=$root/bench/README.md
if [ ! -f "$readme" ]; then
  printf '# Benchmarks\n\nRun by hand, never by the tests.\n\n' > "$readme"
fi
# Replace the section (up to the next "## " heading) or append it.
awk -v section="$section" '
  /^## BAL comparison$/ { while ((getline line < section) > 0) print line; skip = 1; done = 1; next }
  skip && /^## / { skip = 0; print "" }
  !skip { print }
  END { if (!done) { print ""; while ((getline line < section) > 0) print line } }
' "$readme" > "$work/readme" && cp "$work/readme" "$readme"
cat "$section"
