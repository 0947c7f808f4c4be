#!/bin/sh
# Flight data files through the command line: a simulated block written as
# an SBET trajectory and an events file adjusts (exit 0, the report names
# the trajectory); each malformed file (truncated or misordered SBET records,
# a NaN, a missing file, an events line without a time, a photo listed
# twice) gives exit status 1, a message naming the file and its record or
# line, and no output directory.
# Usage: trajectory_files.sh ALIDADE SPEC WORKDIR
set -u
alidade=$1 spec=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 2
"$alidade" simulate "$spec" --out "$work/sim" >/dev/null || { echo "simulate failed"; exit 1; }
"$alidade" adjust "$work/sim/project.adj" --out "$work/good.out" --threads 2 >/dev/null ||
  { echo "adjust failed"; exit 1; }
grep -q "trajectory .*trajectory.sbet.*photos interpolated" "$work/good.out/report.txt" ||
  { echo "report lacks the flight data"; exit 1; }
echo "adjusted from the trajectory"

# expect_rejected NAME PATTERN: adjust the project copy NAME; exit 1, PATTERN, no output.
expect_rejected() {
  out="$work/$1.out"
  message=$("$alidade" adjust "$work/$1/project.adj" --out "$out" 2>&1)
  status=$?
  if [ "$status" -ne 1 ] || [ -e "$out" ] || ! printf '%s' "$message" | grep -q -- "$2"; then
    echo "$1: status $status, message: $message"; exit 1
  fi
  echo "$1 rejected: $message"
}
copy() { rm -rf "$work/$1"; cp -r "$work/sim" "$work/$1"; }

copy truncated
head -c 10000 "$work/sim/trajectory.sbet" > "$work/truncated/trajectory.sbet"
expect_rejected truncated "trajectory.sbet: size 10000 bytes .*record 74 is truncated"

copy nan
# Record 3's pitch (value 9, byte 272 + 64) set to a NaN.
cp "$work/sim/trajectory.sbet" "$work/nan/trajectory.sbet"
printf '\000\000\000\000\000\000\370\177' |
  dd of="$work/nan/trajectory.sbet" bs=1 seek=336 conv=notrunc 2>/dev/null
expect_rejected nan "trajectory.sbet: record 3 (byte 272): pitch is not a finite number"

copy disorder
# Records 1 and 2 swapped: record 2 goes back in time.
{ dd if="$work/sim/trajectory.sbet" bs=136 skip=1 count=1 2>/dev/null
  dd if="$work/sim/trajectory.sbet" bs=136 count=1 2>/dev/null
  dd if="$work/sim/trajectory.sbet" bs=136 skip=2 2>/dev/null; } > "$work/disorder/trajectory.sbet"
expect_rejected disorder "trajectory.sbet: record 2 (byte 136): time .* (times out of order)"

copy missing
rm "$work/missing/trajectory.sbet"
expect_rejected missing "trajectory.sbet: cannot open"

copy no_time
sed -i '3s/ .*$//' "$work/no_time/events.txt"
expect_rejected no_time "events.txt:3: expected PHOTO_ID TIME"

copy twice
sed -n '3p' "$work/sim/events.txt" >> "$work/twice/events.txt"
expect_rejected twice "events.txt:[0-9]*: photo listed twice, first at line 3"
echo "all malformed flight data rejected"
