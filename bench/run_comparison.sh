#!/usr/bin/env bash
# BAL comparison: `alidade bal` against the Ceres baseline (ceres_bal, the
# same problem, residual function and datum; see ceres_bal.cpp) on the BAL
# files, each run RUNS times with the same invocation (--threads THREADS),
# the solvers taking turns. Per run it records the solve time, final cost,
# iterations, peak resident memory and the whole process's wall time
# (/usr/bin/time -f '%M %e': reading the file, solving, writing), and for alidade
# also the time to reach: the elapsed time (since the adjustment started) of
# the first accepted iteration whose cost is at most Ceres' final cost times
# (1 + 1e-6), read from alidade's per-iteration log (cli/bal_command.hpp).
# Times and memory are medians over the runs; cost and iterations are those
# of the median-time run. Ceres is also run on the free network (--free: no
# datum, Ceres' own bundle_adjuster setting) unless FREE=0.
# The markdown section replaces "## BAL comparison" in bench/README.md.
#
# Usage: bench/run_comparison.sh [BUILD_DIR] [DATA_DIR]   (RUNS, THREADS, FREE from the environment)
# Defaults: BUILD_DIR = build, DATA_DIR = ../shared/data/bal, RUNS = 5, THREADS = 2, FREE = 1.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
data=${2:-$root/../shared/data/bal}
runs=${RUNS:-5}
threads=${THREADS:-2}
free=${FREE:-1}
alidade=$build/cli/alidade
ceres=$build/bench/ceres_bal
for exe in "$alidade" "$ceres"; do
  [ -x "$exe" ] || { echo "run_comparison: $exe not built" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
field() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$2"; }

# once NAME COMMAND...: one run, appends "time cost iterations memory_kB status whole_s read_s"
# to NAME.runs
# and keeps its per-iteration log (stderr) as NAME.K.err.
once() {
  local name=$1 out=$work/$1
  shift
  local status=0 k
  k=1
  [ -f "$out.runs" ] && k=$(($(wc -l < "$out.runs") + 1))
  /usr/bin/time -f '%M %e' -o "$out.mem" "$@" > "$out.out" 2> "$out.$k.err" || status=$?
  echo "$(field time "$out.out") $(field 'final cost' "$out.out") \
$(field iterations "$out.out") $(tail -1 "$out.mem" | awk '{print $1}') $status \
$(tail -1 "$out.mem" | awk '{print $2}') $(field 'read time' "$out.out")" >> "$out.runs"
}

# reach K TARGET: "elapsed iteration" of the first accepted iteration of alidade run K
# with cost <= TARGET ("- -" when none).
reach() {
  awk -v target="$2" '
    / cost / && !/rejected/ {
      for (i = 1; i <= NF; ++i) { if ($i == "cost") c = $(i + 1); if ($i == "at") t = $(i + 1) }
      if (c + 0 <= target + 0) { print t, $1; found = 1; exit }
    }
    END { if (!found) print "-", "-" }' "$work/alidade.$1.err"
}

# summary NAME: "time cost iterations memory_MB status whole_s read_s": median time, memory,
# whole-process and read time; cost, iterations and status of the median-time run.
summary() {
  local runs_file=$work/$1.runs t memory whole read_s
  t=$(awk '{print $1}' "$runs_file" | median)
  memory=$(awk '{print $4}' "$runs_file" | median)
  whole=$(awk '{print $6}' "$runs_file" | median)
  read_s=$(awk '{print $7}' "$runs_file" | median)
  awk -v t="$t" -v m="$memory" -v w="$whole" -v r="$read_s" \
    '$1 == t {printf "%s %s %s %.0f %s %s %s\n", $1, $2, $3, m / 1024, $5, w, r; exit}' "$runs_file"
}

rows=()
for file in "$data"/problem-*.txt.bz2; do
  problem=$(basename "$file" .txt.bz2)
  echo "run_comparison: $problem" >&2
  rm -f "$work"/*.runs "$work"/*.err
  load_before=$(cut -d' ' -f1 /proc/loadavg)
  # Interleaved, so that a change of the machine's load affects all alike.
  for ((k = 1; k <= runs; ++k)); do
    once alidade "$alidade" bal "$file" --threads "$threads"
    once ceres "$ceres" "$file" --threads "$threads"
    if [ "$free" = 1 ]; then once free "$ceres" "$file" --threads "$threads" --free; fi
  done
  load_after=$(cut -d' ' -f1 /proc/loadavg)
  read -r a_time a_cost a_iter a_mem a_status a_whole a_read < <(summary alidade)
  read -r c_time c_cost c_iter c_mem c_status c_whole c_read < <(summary ceres)
  free_cell="-"
  if [ "$free" = 1 ]; then
    read -r f_time f_cost f_iter f_mem f_status f_whole f_read < <(summary free)
    free_cell="$f_time, $f_cost, $f_iter"
  fi
  target=$(awk -v c="$c_cost" 'BEGIN {printf "%.12e", c * (1 + 1e-6)}')
  : > "$work/reach"
  for ((k = 1; k <= runs; ++k)); do reach "$k" "$target" >> "$work/reach"; done
  if grep -q '^-' "$work/reach"; then
    r_time="-"
    r_iter="-"
  else
    r_time=$(awk '{print $1}' "$work/reach" | median)
    r_iter=$(awk -v t="$r_time" '$1 == t {print $2; exit}' "$work/reach")
  fi
  sizes=$({ bzcat "$file" 2> /dev/null || true; } | head -1 | awk '{print $1 " / " $2 " / " $3}')
  ratio() { awk -v a="$1" -v c="$2" 'BEGIN {if (a == "-") print "-"; else printf "%.2f", a / c}'; }
  excess=$(awk -v a="$a_cost" -v c="$c_cost" 'BEGIN {printf "%+.1e", (a - c) / c}')
  # Met: alidade converged (exit 0), reached Ceres' final cost in no more iterations than
  # Ceres took, and its whole process took at most 0.3 of Ceres' whole process.
  verdict=$(awk -v ri="$r_iter" -v ci="$c_iter" -v aw="$a_whole" -v cw="$c_whole" -v st="$a_status" \
    'BEGIN {print (st == 0 && ri != "-" && ri + 0 <= ci + 0 && aw <= 0.3 * cw) ? "yes" : "no"}')
  conv() { [ "$1" = 0 ] && echo "" || echo " (not converged)"; }
  rows+=("| $problem | $sizes | $r_time | $a_time | $c_time | $(ratio "$r_time" "$c_time") \
| $(ratio "$a_time" "$c_time") | $a_read / $c_read | $a_whole | $c_whole | $(ratio "$a_whole" "$c_whole") \
| $a_cost$(conv "$a_status") | $c_cost$(conv "$c_status") | $excess \
| $r_iter / $a_iter / $c_iter | $a_mem / $c_mem | $load_before, $load_after | $free_cell | $verdict |")
done

section=$work/section.md
{
  echo "## BAL comparison"
  echo
  echo "\`bench/run_comparison.sh\` (RUNS=$runs): \`alidade bal FILE --threads $threads\` against"
  echo "\`ceres_bal FILE --threads $threads\` (Ceres $(dpkg-query -W -f='${Version}' libceres-dev 2>/dev/null || echo '?'),"
  echo "SPARSE_SCHUR with SuiteSparse, Levenberg-Marquardt, at most 50 iterations), both on the same"
  echo "problem: alidade's BAL residual function, sigma 1 pixel, the same minimal-constraint datum"
  echo "(io/formats/bal_file.hpp). Stopping rules, the same for both: an accepted step that lowers"
  echo "the cost by less than 1e-6 of it (function tolerance, Ceres' default; \`alidade bal\`'s"
  echo "\`--function-tolerance\`), gradient and parameter tolerances at Ceres' defaults; alidade"
  echo "also stops on its correction rule (docs/command-line.md). Both start damped: Ceres with its"
  echo "initial trust region radius 1e4, alidade with lambda 1e-4 (\`--start-lambda\`)."
  echo
  echo "Times are wall times of the solve alone (reading excluded), medians of $runs runs with the"
  echo "solvers taking turns (A B A B ...), of reading the file and building the problem (*read*:"
  echo "both executables use alidade's reader, io/formats/bal_file.hpp, on the same threads: a"
  echo "bzip2 file is decoded block by block), and of the whole process (*whole*: reading the file,"
  echo "solving, writing; /usr/bin/time); cost (half the sum of squared residuals) and iterations are"
  echo "those of the median-time run, peak resident memory (reading included) the median. *Reach* is the"
  echo "time from the start of alidade's adjustment to its first accepted iteration with cost <="
  echo "Ceres' final cost (1 + 1e-6), from its per-iteration log; *full* is its whole solve up to"
  echo "its own stopping rule. Target: \`alidade bal\` exits 0, reaches Ceres' final cost in no more"
  echo "iterations than Ceres takes, and its whole process takes at most 0.3 of Ceres'. Iterations:"
  echo "alidade's at reach / alidade's total / Ceres' (successful plus unsuccessful steps)."
  echo
  echo "Machine: $(nproc) cores, $(. /etc/os-release && echo "$PRETTY_NAME"); $(date -u '+%Y-%m-%d %H:%M UTC'); the load"
  echo "average (1 min) before and after each problem's runs is in the load column."
  echo
  echo "| problem | cameras / points / observations | alidade reach s | alidade full s | Ceres s \
| reach / Ceres | full / Ceres | read s a / c | whole s a | whole s c | whole a / c | alidade cost | Ceres cost | (a - c) / c | iterations reach / a / c \
| peak MB a / c | load before, after | Ceres free network: s, cost, iterations | target met |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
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
