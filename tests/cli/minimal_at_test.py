#!/usr/bin/env python3
"""The minimal aerial triangulation of examples/minimal-at (the ICC paper's
figure 7 configuration: tie points in one model at each end of each strip)
against the simulated truth and the full triangulation of the same block:

- every strip's heading offset and rate lies within 3 sigma of its true
  value (minimal-at.truth.json); 3 sigma: 12 parameters, each outside with
  probability 0.27 % if the sigmas are right;
- the camera's c, x0, y0 lie within 2 sigma (of the minimal AT) of the full
  triangulation's (full-at.adj): the paper's "statistically equivalent".

Usage: minimal_at_test.py ALIDADE_BINARY REPOSITORY
"""
import json
import os
import subprocess
import sys
import tempfile


def adjust(alidade, project, out):
    subprocess.run([alidade, "adjust", project, "--out", out], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "result.json"), encoding="utf-8") as f:
        return {p["name"]: p for p in json.load(f)["parameters"]}


def main():
    alidade, repository = sys.argv[1], sys.argv[2]
    example = os.path.join(repository, "examples", "minimal-at")
    with open(os.path.join(example, "minimal-at.truth.json"), encoding="utf-8") as f:
        truth = json.load(f)["parameters"]
    with tempfile.TemporaryDirectory() as work:
        minimal = adjust(alidade, os.path.join(example, "minimal-at.adj"), os.path.join(work, "m"))
        full = adjust(alidade, os.path.join(example, "full-at.adj"), os.path.join(work, "f"))
    failures = 0
    drifts = [n for n in minimal if n.startswith("imu_drift.") and n.endswith(".heading")
              and minimal[n]["state"] == "free"]
    if len(drifts) != 12:
        print(f"expected a heading offset and rate for each of 6 strips, got {drifts}")
        failures += 1
    for name in drifts:
        p = minimal[name]
        z = (p["value"] - truth[name]) / p["sigma"]
        print(f"{name}: {p['value']:.6g} +- {p['sigma']:.3g}, truth {truth[name]:.6g}: {z:+.2f} sigma")
        failures += abs(z) > 3
    for name in ("camera.cam.c", "camera.cam.x0", "camera.cam.y0"):
        d = (minimal[name]["value"] - full[name]["value"]) / minimal[name]["sigma"]
        print(f"{name}: minimal - full = {d:+.2f} sigma")
        failures += abs(d) > 2
    print(f"{failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
