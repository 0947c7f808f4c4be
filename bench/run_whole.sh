#!/bin/sh
# The whole run: `alidade adjust` end to end on the 2000-photo aerial block
# (bench/aerial.spec with `flight = 765, 36, 52, 2`), reliability and every
# output included, against its own solve; and the floor the outputs set on
# this machine. Writes the rows of bench/README.md, "Whole run".
#
# Each run: wall, user and system seconds and peak memory (/usr/bin/time),
# the phases of result.json's run record (summed over the rounds), and
# wall / solve. Then the output floor: the bytes of one run's output set
# written again with dd and flushed to the disk (conv=fsync, as the output
# set is: docs/command-line.md, "Output directory"), and without the flush;
# with the solve's median, the least a whole run could take is the solve
# plus that floor.
#
# Usage: bench/run_whole.sh [EXTRA ADJUST OPTIONS...]   e.g. --no-detail image
# Environment: BUILD (build directory, default build), RUNS (default 3),
# OUT (the block and the outputs, default a fresh /tmp dir; an OUT that
# already holds the simulated block is reused).
set -eu
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
RUNS=${RUNS:-3}
OUT=${OUT:-$(mktemp -d /tmp/whole.XXXXXX)}
ALIDADE=$BUILD/cli/alidade
[ -x "$ALIDADE" ] || { echo "run_whole.sh: $ALIDADE not built" >&2; exit 1; }
mkdir -p "$OUT"
if [ ! -f "$OUT/sim/project.adj" ]; then
  { cat bench/aerial.spec; echo "flight = 765, 36, 52, 2"; } > "$OUT/aerial_2000.spec"
  "$ALIDADE" simulate "$OUT/aerial_2000.spec" --out "$OUT/sim" > /dev/null
fi

phases() {
  python3 - "$1" <<'EOF'
import json, sys
run = json.load(open(sys.argv[1]))["run"]
total = {}
for phase in run["phases"]:
    total[phase["name"]] = total.get(phase["name"], 0) + phase["seconds"]
print(" ".join(f"{name.replace(' ', '_')}={s:.3f}" for name, s in total.items()))
print(f"solve={total.get('solve', 0):.3f}")
EOF
}

k=1
while [ "$k" -le "$RUNS" ]; do
  out=$OUT/run.$k
  rm -rf "$out"
  load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -o "$OUT/time.$k" -f "%e %U %S %M" \
    "$ALIDADE" adjust "$OUT/sim/project.adj" --threads 2 --out "$out" "$@" > /dev/null 2>&1
  read -r wall user system rss < "$OUT/time.$k"
  solve=$(phases "$out/result.json" | sed -n 's/^solve=//p')
  ratio=$(python3 -c "print(f'{$wall / $solve:.2f}')")
  echo "run $k (load $load): wall $wall s, user $user s, system $system s, peak ${rss} KB," \
    "result.json $(stat -c %s "$out/result.json") B, wall / solve $ratio"
  echo "  phases: $(phases "$out/result.json" | head -1)"
  k=$((k + 1))
done

floor=$OUT/floor
for flush in fsync none; do
  rm -rf "$floor"
  mkdir "$floor"
  sync
  start=$(date +%s.%N)
  for file in "$OUT/run.1"/*; do
    if [ "$flush" = fsync ]; then
      dd if="$file" of="$floor/$(basename "$file")" bs=4M conv=fsync status=none
    else
      dd if="$file" of="$floor/$(basename "$file")" bs=4M status=none
    fi
  done
  end=$(date +%s.%N)
  echo "output floor ($flush): $(du -cb "$OUT/run.1"/* | tail -1 | cut -f1) B written in" \
    "$(python3 -c "print(f'{$end - $start:.2f}')") s"
done
rm -rf "$floor"
