#!/usr/bin/env python3
"""The output directory of `alidade adjust` replaced as one set
(docs/command-line.md, "Output files"), tested from outside the program.

    output_set_test.py ALIDADE WORK_DIR kill|signal|full-disk|unwritable

kill:       a block of a few hundred photos is adjusted into a directory that
            holds the outputs of an earlier run (another block) and a file of
            the user's, and killed with SIGKILL at many points of its writing
            phase: as each file of the set appears, then spread over the
            phase's measured duration. After each kill the directory must hold the
            previous set byte for byte, or the new set complete and
            self-consistent (report.txt's sigma0 equals result.json's, and
            equals that of an uninterrupted run). A final run removes every
            leftover of the killed runs.
signal:     SIGTERM and SIGINT during the adjustment and during the writing:
            the run ends by the signal, says so, and leaves the previous set
            and no partial directory (a run that ends before the signal
            reaches it is run again, up to 5 times).
full-disk:  the outputs go to a small tmpfs that holds the previous set of a
            small block but not the new set beside it: exit status 3, the
            message names a file of the set and "No space left on device",
            the previous set is intact and nothing partial is left (skipped
            with a message when mount is not permitted).
unwritable: --out under a read-only file system, naming a mount point, and
            naming a file:
            exit status 3 before the adjustment runs (no iteration printed).

Exit status 0 when the checks pass, 1 otherwise, 77 when skipped.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

SET = ["result.json", "residuals.csv", "report.txt", "attitude_residuals.svg",
       "block_layout.svg", "checkpoint_differences.svg"]
SKIP = 77


def spec(seed, strips, photos):
    return (f"title = output set test block\nseed = {seed}\nframe = utm\n"
            f"flight = 765, {strips}, {photos}, 1\n"
            "lever_given_m = 0, 0, 1.2\nlever_m = 0.05, -0.02, 1.25\n"
            "boresight_arcsec = 240, -120, 60\nestimate = mount.m1.lever mount.m1.boresight\n")


def simulate(alidade, work, name, seed, strips, photos):
    os.makedirs(work, exist_ok=True)
    spec_file = os.path.join(work, name + ".spec")
    with open(spec_file, "w") as out:
        out.write(spec(seed, strips, photos))
    directory = os.path.join(work, name + ".sim")
    subprocess.run([alidade, "simulate", spec_file, "--out", directory], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(directory, "project.adj")


def adjust(alidade, project, out, **popen):
    return subprocess.Popen([alidade, "adjust", project, "--out", out, "--threads", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **popen)


def run_adjust(alidade, project, out):
    process = adjust(alidade, project, out)
    stdout, stderr = process.communicate()
    return process.returncode, stdout, stderr


def snapshot(directory):
    """Every file of the directory (recursively) with its bytes."""
    files = {}
    for root, _, names in os.walk(directory):
        for name in names:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                files[os.path.relpath(path, directory)] = f.read()
    return files


def sigma0_of_set(files):
    """(result.json's sigma0, report.txt's sigma0) of a set read as bytes."""
    result = json.loads(files["result.json"])
    report = files["report.txt"].decode()
    match = re.search(r"sigma0 a posteriori +([0-9]+\.[0-9]+)", report)
    return result["sigma0"], float(match.group(1)) if match else None


def check_new_set(files, reference_sigma0):
    """Why `files` is not a complete, self-consistent new set ('' when it is)."""
    missing = [name for name in SET if name not in files]
    if missing:
        return f"files missing: {missing}"
    try:
        json_sigma0, report_sigma0 = sigma0_of_set(files)
    except (ValueError, KeyError) as error:
        return f"result.json unreadable: {error}"
    # report.txt prints sigma0 rounded to 4 decimals: equal within half a unit of the last.
    if report_sigma0 is None or abs(report_sigma0 - json_sigma0) > 0.5e-4:
        return f"report sigma0 {report_sigma0} != result.json sigma0 {json_sigma0}"
    # The same project adjusted again gives the same sigma0 to rounding (1e-9 relative).
    if abs(json_sigma0 - reference_sigma0) > 1e-9 * reference_sigma0:
        return f"sigma0 {json_sigma0} is not that of the new run ({reference_sigma0})"
    return ""


def leftovers(out):
    parent, name = os.path.split(out)
    return [entry for entry in os.listdir(parent)
            if entry.startswith("." + name + ".partial-") or entry.startswith("." + name + ".old-")]


def staging_files(out, pid):
    """The number of files in the run's sibling, None while it does not exist."""
    staging = os.path.join(os.path.dirname(out), "." + os.path.basename(out) + f".partial-{pid}")
    try:
        return len(os.listdir(staging))
    except OSError:
        return None


def wait_for_staging(process, out, files):
    """Seconds from now until the run's sibling holds at least `files` files (None: the run
    ended first). files = 0: the output set is prepared and the adjustment runs."""
    start = time.monotonic()
    while process.poll() is None:
        count = staging_files(out, process.pid)
        if count is not None and count >= files:
            return time.monotonic() - start
        time.sleep(0.0005)
    return None


def wait_for_writing(process, out):
    return wait_for_staging(process, out, 1)


def restore(out, previous):
    shutil.rmtree(out, ignore_errors=True)
    for relative, content in previous.items():
        path = os.path.join(out, relative)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(content)


def prepare_sets(alidade, work):
    """The big project, an output directory with the previous (other block's) set plus a
    file of the user's own, and the new set's sigma0 from an uninterrupted run elsewhere."""
    big = simulate(alidade, work, "big", 7, 12, 26)
    small = simulate(alidade, work, "small", 3, 2, 5)
    out = os.path.join(work, "block.out")
    shutil.rmtree(out, ignore_errors=True)
    status, _, stderr = run_adjust(alidade, small, out)
    assert status == 0, stderr
    with open(os.path.join(out, "notes.txt"), "w") as f:
        f.write("the user's own file\n")
    status, _, stderr = run_adjust(alidade, big, os.path.join(work, "reference.out"))
    assert status == 0, stderr
    reference = snapshot(os.path.join(work, "reference.out"))
    return big, out, snapshot(out), sigma0_of_set(reference)[0]


def kill_test(alidade, work):
    big, out, previous, reference_sigma0 = prepare_sets(alidade, work)
    # The writing phase: from the first file in the sibling to the end of the run.
    process = adjust(alidade, big, out)
    assert wait_for_writing(process, out) is not None, "the run ended before writing"
    start = time.monotonic()
    process.communicate()
    writing = time.monotonic() - start
    assert process.returncode == 0
    assert snapshot(out).get("notes.txt") == previous["notes.txt"], "the user's file is lost"
    print(f"writing phase {writing * 1000:.1f} ms")
    # Kill points: as each file of the set appears in the sibling (1 to 6 entries: a
    # temporary being written, then renamed), then spread in time over 1.4 times the
    # measured phase, so that the last ones fall after the swap.
    points = [(files, 0.0) for files in range(1, len(SET) + 1)]
    points += [(1, writing * 1.4 * k / 8) for k in range(9)]
    outcomes = {"previous": 0, "new": 0}
    failures = []
    for k, (files_seen, delay) in enumerate(points):
        restore(out, previous)
        process = adjust(alidade, big, out)
        if wait_for_staging(process, out, files_seen) is None:
            failures.append(f"kill {k}: the run ended before {files_seen} files were written")
            continue
        time.sleep(delay)
        written = staging_files(out, process.pid)
        process.send_signal(signal.SIGKILL)
        process.communicate()
        files = snapshot(out)
        state = "the run had ended" if written is None else f"{written} files in the sibling"
        print(f"kill {k:2d} at {files_seen} files +{delay * 1000:6.1f} ms: {state}")
        if files == previous:
            outcomes["previous"] += 1
            continue
        why = check_new_set(files, reference_sigma0)
        if why or files.get("notes.txt") != previous["notes.txt"]:
            failures.append(f"kill {k} at +{delay * 1000:.1f} ms: neither set: {why}")
        else:
            outcomes["new"] += 1
    print(f"{len(points)} kills over the writing phase: {outcomes['previous']} left the previous set, "
          f"{outcomes['new']} the new set; leftovers now {leftovers(out)}")
    status, _, stderr = run_adjust(alidade, big, out)
    if status != 0:
        failures.append(f"the final run failed: {stderr}")
    if leftovers(out):
        failures.append(f"leftovers after the final run: {leftovers(out)}")
    why = check_new_set(snapshot(out), reference_sigma0)
    if why:
        failures.append(f"the final run's set: {why}")
    if outcomes["previous"] == 0 or outcomes["new"] == 0:
        failures.append(f"the kills did not cover the writing phase: {outcomes}")
    return failures


ATTEMPTS = 5


def signal_during(alidade, project, out, previous, phase, signal_number):
    """A run sent `signal_number` once it is in `phase`, and its stderr; again when the run
    ended before the signal reached it (a short writing phase on a fast disk), up to
    ATTEMPTS times. (None, "") when no attempt caught the run."""
    for _ in range(ATTEMPTS):
        restore(out, previous)
        process = adjust(alidade, project, out)
        if wait_for_staging(process, out, 1 if phase == "writing" else 0) is not None:
            process.send_signal(signal_number)
        _, stderr = process.communicate()
        if process.returncode != 0:
            return process, stderr
    return None, ""


def signal_test(alidade, work):
    big, out, previous, _ = prepare_sets(alidade, work)
    failures = []
    for signal_number, name in ((signal.SIGTERM, "SIGTERM"), (signal.SIGINT, "SIGINT")):
        for phase in ("adjustment", "writing"):
            what = f"{name} during the {phase}"
            process, stderr = signal_during(alidade, big, out, previous, phase, signal_number)
            if process is None:
                failures.append(f"{what}: the run ended before the signal in {ATTEMPTS} attempts")
                continue
            if process.returncode != -signal_number:
                failures.append(f"{what}: status {process.returncode}, not ended by the signal")
            if snapshot(out) != previous:
                failures.append(f"{what}: the previous set changed")
            if leftovers(out):
                failures.append(f"{what}: leftovers {leftovers(out)}")
            if f"interrupted by {name}: nothing written" not in stderr:
                failures.append(f"{what}: no message on stderr: {stderr[-300:]}")
    return failures


def full_disk_test(alidade, work):
    mount_point = os.path.join(work, "small-fs")
    os.makedirs(mount_point, exist_ok=True)
    small = simulate(alidade, work, "small", 3, 2, 5)
    big = simulate(alidade, work, "big", 7, 12, 26)
    # 600 kB: room for the small block's set (430 kB), not for the big one's (9.6 MB) beside it.
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=600k", "tmpfs", mount_point],
                             capture_output=True, text=True)
    if mounted.returncode != 0:
        print(f"skipped: cannot mount a tmpfs ({mounted.stderr.strip()})")
        return None
    failures = []
    try:
        out = os.path.join(mount_point, "block.out")
        status, _, stderr = run_adjust(alidade, small, out)
        assert status == 0, stderr
        previous = snapshot(out)
        status, _, stderr = run_adjust(alidade, big, out)
        print(stderr.strip().splitlines()[-1] if stderr.strip() else "(no message)")
        if status != 3:
            failures.append(f"exit status {status}, not 3")
        if not re.search(r"block\.out/[a-z_]+\.(json|csv|txt|svg): cannot be written: No space left "
                         r"on device \(nothing written, .*block\.out is as it was\)", stderr):
            failures.append(f"the message does not name the file and the reason: {stderr[-400:]}")
        if snapshot(out) != previous:
            failures.append("the previous set changed")
        if leftovers(out):
            failures.append(f"leftovers {leftovers(out)}")
    finally:
        subprocess.run(["umount", mount_point])
    return failures


def unwritable_test(alidade, work):
    small = simulate(alidade, work, "small", 3, 2, 5)
    failures = []
    a_file = os.path.join(work, "a-file")
    with open(a_file, "w") as f:
        f.write("not a directory\n")
    cases = [(a_file, "it exists and is not a directory")]
    read_only = os.path.join(work, "read-only")
    os.makedirs(read_only, exist_ok=True)
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k,ro", "tmpfs", read_only],
                             capture_output=True, text=True)
    if mounted.returncode == 0:
        cases.append((os.path.join(read_only, "block.out"), "Read-only file system"))
        cases.append((read_only, "it is a mount point"))
    else:
        print(f"read-only case skipped: cannot mount a tmpfs ({mounted.stderr.strip()})")
    try:
        for out, reason in cases:
            status, stdout, stderr = run_adjust(alidade, small, out)
            if status != 3:
                failures.append(f"--out {out}: exit status {status}, not 3")
            if f"{out}: cannot be written: {reason}" not in stderr:
                failures.append(f"--out {out}: message {stderr[-300:]}")
            if "sigma0" in stderr:
                failures.append(f"--out {out}: the adjustment ran before the check")
    finally:
        if mounted.returncode == 0:
            subprocess.run(["umount", read_only])
    return failures


def main():
    alidade, work, mode = sys.argv[1], sys.argv[2], sys.argv[3]
    tests = {"kill": kill_test, "signal": signal_test, "full-disk": full_disk_test,
             "unwritable": unwritable_test}
    failures = tests[mode](alidade, os.path.join(work, mode))
    if failures is None:
        return SKIP
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
