#!/usr/bin/env python3
"""`alidade explain RESULT.json calibration` on a run that carried a
calibration from the command line (`adjust --calibration ... --use mount
--weighted`): explain carries it again into the project it re-reads, and
prints the carried prior's rows.

Checked against the calibration's own result.json, read here: each row's
observed value is the calibration's estimate, its sigma is sigma0 times the
square root of the calibration's cofactor, the design-matrix row is the unit
row of its parameter, and residual = computed - observed.

Usage: explain_calibration_test.py ALIDADE SOURCE_DIR SCRATCH_DIR
"""
import json
import math
import pathlib
import subprocess
import sys

MOUNT = ["mount.m1.lever.x", "mount.m1.lever.y", "mount.m1.lever.z",
         "mount.m1.boresight.omega", "mount.m1.boresight.phi", "mount.m1.boresight.kappa"]


def run(*command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
    return done.stdout


def statistics_rows(text):
    """The statistics table: component -> observed, computed, residual, sigma."""
    rows, in_table = {}, False
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["row"]:
            in_table = True
            continue
        if in_table and not words:
            break
        if in_table:
            rows[words[0]] = [float(x) for x in words[1:5]]
    return rows


def design_rows(text):
    """The design-matrix table: parameter -> its derivatives, one per row of the observation."""
    rows, in_table = {}, False
    for line in text.splitlines():
        if line.startswith("design-matrix row"):
            in_table = True
            continue
        words = line.split()
        if in_table and not words:
            break
        if in_table and words[0] != "parameter":
            rows[words[0]] = [float(x) for x in words[2:2 + len(MOUNT)]]
    return rows


def main():
    alidade, source, scratch = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    calibration_out, production_out = scratch / "calibration.out", scratch / "production.out"
    run(alidade, "adjust", str(source / "examples/calibration/calibration.adj"),
        "--out", str(calibration_out))
    run(alidade, "adjust", str(source / "examples/minimal-at/minimal-at.adj"),
        "--out", str(production_out), "--calibration", str(calibration_out / "result.json"),
        "--use", "mount", "--weighted")
    text = run(alidade, "explain", str(production_out / "result.json"), "calibration")

    calibration = json.loads((calibration_out / "result.json").read_text())
    value = {p["name"]: p["value"] for p in calibration["parameters"]}
    names = calibration["auxiliary_cofactors"]["names"]
    matrix = calibration["auxiliary_cofactors"]["matrix"]
    sigma0 = calibration["sigma0"]
    rows, design = statistics_rows(text), design_rows(text)
    failures = []
    if sorted(rows) != sorted(MOUNT):
        failures.append(f"rows {sorted(rows)}, expected the mount's {MOUNT}")
    for name in MOUNT:
        if name not in rows:
            continue
        observed, computed, residual, sigma = rows[name]
        k = names.index(name)
        carried_sigma = sigma0 * math.sqrt(matrix[k][k])
        # Printed with 12 significant digits (observed, computed) and 9
        # (residual, sigma): agreement to 1e-10 and 1e-7 relative.
        if abs(observed - value[name]) > 1e-10 * max(abs(value[name]), 1e-3):
            failures.append(f"{name}: observed {observed}, the calibration's estimate {value[name]}")
        if abs(sigma - carried_sigma) > 1e-7 * carried_sigma:
            failures.append(f"{name}: sigma {sigma}, the calibration's {carried_sigma}")
        if abs(residual - (computed - observed)) > 1e-7 * sigma:
            failures.append(f"{name}: residual {residual} is not computed - observed")
        unit = [1.0 if other == name else 0.0 for other in MOUNT]
        if design.get(name) != unit:
            failures.append(f"{name}: design row {design.get(name)}, expected {unit}")
    if failures:
        sys.exit("\n".join(failures) + "\n" + text)
    print(f"{len(MOUNT)} carried rows explained")


if __name__ == "__main__":
    main()
