#!/bin/sh
# Aerial-block comparison: alidade (aerial_block) against Ceres (ceres_aerial)
# on simulated ISO blocks of about 500, 2000 and 8000 photos
# (bench/aerial.spec plus one flight line each), 2 threads each, in rounds
# of one run of every size, the solvers taking turns: alidade with its
# tree-parallel factorisation, alidade with CHOLMOD's numeric factorisation
# (aerial_block --factorization cholmod), Ceres; then Ceres'
# iterative solver on every size (ceres_aerial --iterative: ITERATIVE_SCHUR,
# SCHUR_JACOBI), for the scaling comparison; then the reliability cost on
# the 2000-photo block (aerial_block --reliability). Writes the tables of the
# "Aerial blocks" and "Reliability cost" sections of bench/README.md
# (bench/aerial_tables.py).
#
# Usage: bench/run_aerial.sh [SIZE...]      SIZE: 500, 2000, 8000, 30000
#   (default: 500 2000 8000; 30000 photos, about 3.5 million tie points and
#   24 million observation components, only when named, RUNS_LARGE runs)
# Environment: BUILD (build directory, default build), RUNS (runs of the
# 500- and 2000-photo blocks, default 3), RUNS_LARGE (8000, default 1),
# RELIABILITY_RUNS (default 3), ITERATIVE_RUNS (Ceres' iterative solver,
# default 1; 0 skips it, about 4 minutes on 2 cores), OUT (raw outputs,
# default a fresh /tmp dir).
set -eu
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
RUNS=${RUNS:-3}
RUNS_LARGE=${RUNS_LARGE:-1}
RELIABILITY_RUNS=${RELIABILITY_RUNS:-3}
ITERATIVE_RUNS=${ITERATIVE_RUNS:-1}
OUT=${OUT:-$(mktemp -d /tmp/aerial.XXXXXX)}
SIZES=${*:-500 2000 8000}
ALIDADE=$BUILD/bench/aerial_block
CERES=$BUILD/bench/ceres_aerial
[ -x "$ALIDADE" ] || { echo "run_aerial.sh: $ALIDADE not built" >&2; exit 1; }
if [ ! -x "$CERES" ]; then
  echo "run_aerial.sh: $CERES not built (libceres-dev missing?): alidade only" >&2
  CERES=
fi

# Flight line per block: 1:5000 (765 m), strips, photos per strip, 2 cross strips.
flight_of() {
  case $1 in
    500) echo "765, 18, 25, 2" ;;
    2000) echo "765, 36, 52, 2" ;;
    8000) echo "765, 72, 108, 2" ;;
    30000) echo "765, 140, 210, 2" ;;
    *) echo "run_aerial.sh: unknown size $1" >&2; exit 1 ;;
  esac
}

spec_of() {
  spec=$OUT/aerial_$1.spec
  { cat bench/aerial.spec; echo "flight = $(flight_of "$1")"; } > "$spec"
  echo "$spec"
}

# run SOLVER-LABEL OUTPUT-FILE COMMAND...: one run with the load average around it.
run() {
  label=$1 file=$2
  shift 2
  echo "load before: $(cat /proc/loadavg)" > "$file"
  "$@" >> "$file" 2> "$file.log" || echo "exit status: $?" >> "$file"
  echo "load after: $(cat /proc/loadavg)" >> "$file"
  echo "$label: $(grep -E '^(time|final cost|iterations):' "$file" | tr '\n' ' ')"
}

mkdir -p "$OUT"
echo "outputs in $OUT"
# Rounds: each round runs every size once (the solvers taking turns), so
# that the sizes meet the same machine conditions and the growth across the
# series is not that of the machine's load between them.
rounds=$RUNS
[ "$RUNS_LARGE" -gt "$rounds" ] && rounds=$RUNS_LARGE
k=1
while [ "$k" -le "$rounds" ]; do
  for size in $SIZES; do
    runs=$RUNS
    [ "$size" = 8000 ] || [ "$size" = 30000 ] && runs=$RUNS_LARGE
    [ "$k" -le "$runs" ] || continue
    spec=$(spec_of "$size")
    run "alidade $size #$k" "$OUT/alidade_${size}_$k.txt" "$ALIDADE" "$spec" --threads 2
    run "alidade cholmod $size #$k" "$OUT/cholmod_${size}_$k.txt" "$ALIDADE" "$spec" --threads 2 \
      --factorization cholmod
    [ -n "$CERES" ] && run "ceres $size #$k" "$OUT/ceres_${size}_$k.txt" "$CERES" "$spec" --threads 2
  done
  k=$((k + 1))
done
if [ -n "$CERES" ]; then
  k=1
  while [ "$k" -le "$ITERATIVE_RUNS" ]; do
    for size in $SIZES; do
      run "ceres iterative $size #$k" "$OUT/iterative_${size}_$k.txt" "$CERES" "$(spec_of "$size")" \
        --threads 2 --iterative
    done
    k=$((k + 1))
  done
fi
case " $SIZES " in
  *" 2000 "*)
    spec=$(spec_of 2000)
    k=1
    while [ "$k" -le "$RELIABILITY_RUNS" ]; do
      run "reliability 2000 #$k" "$OUT/reliability_2000_$k.txt" "$ALIDADE" "$spec" --threads 2 \
        --reliability
      k=$((k + 1))
    done
    ;;
esac
python3 bench/aerial_tables.py "$OUT" bench/README.md
