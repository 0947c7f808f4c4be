#!/usr/bin/env python3
"""Runs the commands quoted in one chapter of docs/course/ and checks that the
program still prints what the chapter says.

A chapter quotes a number only inside a fenced block of type `console`:

    ```console
    $ alidade adjust examples/course/blunder/plain.adj --out blunder.out
    sigma0 1.3474, redundancy 1234, 4 iterations; written to blunder.out
    ```

Each `$ ` line is a command (run with `sh -c`, so pipes work); the lines
after it, up to the next command or the end of the block, are its expected
output. Every expected line must occur, in order, in the command's stdout,
each within one output line after runs of blanks are collapsed (so column
alignment does not matter); a line `...` stands for lines left out and is
skipped. Text must match exactly; a decimal number (one with a point or an
exponent) matches a printed number that differs from it by at most one
unit of its last quoted digit or 1e-8 of its value, whichever is larger:
a number's eighth and later significant digits are rounding (the last of
the 9 digits of a GPS residual is the rounding of six-digit coordinates)
and may differ between machines. Every command must exit with status 0.

The commands of one chapter run one after the other in one fresh directory
holding a symbolic link `examples` to the repository's examples, with
`alidade` on the PATH, so a chapter's later commands read the outputs of its
earlier ones (`blunder.out/result.json`).

Usage: course_examples.py ALIDADE_BINARY REPOSITORY CHAPTER.md
"""
import os
import re
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```console\s*$")
CODE_PATH = re.compile(r"`([A-Za-z0-9_./-]+/[A-Za-z0-9_.-]+\.(?:cpp|hpp|py|md|spec|adj))`")


def console_blocks(text):
    """The console blocks of a Markdown text: lists of (line number, line)."""
    blocks, current = [], None
    for number, line in enumerate(text.splitlines(), start=1):
        if current is None:
            if FENCE.match(line):
                current = []
        elif line.startswith("```"):
            blocks.append(current)
            current = None
        else:
            current.append((number, line))
    if current is not None:
        raise SystemExit("unterminated ```console block")
    return blocks


def commands(block):
    """(line number, command, expected lines) of one console block."""
    out = []
    for number, line in block:
        if line.startswith("$ "):
            out.append((number, line[2:], []))
        elif out:
            if line.strip() and line.strip() != "...":
                out[-1][2].append(line)
        elif line.strip():
            raise SystemExit(f"line {number}: output before the first command: {line}")
    return out


def collapse(line):
    return " ".join(line.split())


DECIMAL = re.compile(r"[-+]?(?:\d+\.\d+(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)")


def last_digit_unit(text):
    """The value of one unit in the last digit of a decimal as written: 1e-4 for 1.0300."""
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** (int(exponent or 0) - decimals)


def line_pattern(expected):
    """A regular expression for an expected line (its decimals captured), and
    each decimal with its tolerance."""
    parts, numbers, position = [], [], 0
    for match in DECIMAL.finditer(expected):
        parts.append(re.escape(expected[position:match.start()]))
        parts.append(r"([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?)")
        value = float(match.group())
        numbers.append((value, max(last_digit_unit(match.group()), 1e-8 * abs(value))))
        position = match.end()
    parts.append(re.escape(expected[position:]))
    return re.compile("".join(parts)), numbers


def line_matches(pattern, numbers, line):
    for match in pattern.finditer(line):
        try:
            printed = [float(group) for group in match.groups()]
        except ValueError:
            continue
        if all(abs(value - b) <= tolerance
               for (value, tolerance), b in zip(numbers, printed)):
            return True
    return False


def check_output(chapter, number, command, expected, stdout):
    lines = [collapse(line) for line in stdout.splitlines()]
    position = 0
    for wanted in expected:
        pattern, numbers = line_pattern(collapse(wanted))
        while position < len(lines) and not line_matches(pattern, numbers, lines[position]):
            position += 1
        if position == len(lines):
            print(f"{chapter}:{number}: `{command}` no longer prints (in this order):\n"
                  f"  {wanted}\n--- its output was:\n{stdout}", file=sys.stderr)
            return False
        position += 1
    return True


def missing_paths(text, repository):
    """The file paths quoted in backticks that the repository does not hold."""
    return sorted({path for path in CODE_PATH.findall(text)
                   if not os.path.exists(os.path.join(repository, path))})


def main():
    binary, repository, chapter = sys.argv[1:4]
    with open(chapter, encoding="utf-8") as f:
        text = f.read()
    blocks = console_blocks(text)
    missing = missing_paths(text, repository)
    for path in missing:
        print(f"{chapter}: names `{path}`, which the repository does not hold", file=sys.stderr)
    quoted = [c for block in blocks for c in commands(block)]
    if not quoted:
        raise SystemExit(f"{chapter}: no console block to check")
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(os.path.abspath(binary)) + os.pathsep + env.get("PATH", "")
    failures = len(missing)
    with tempfile.TemporaryDirectory(prefix="alidade-course-") as work:
        os.symlink(os.path.join(os.path.abspath(repository), "examples"),
                   os.path.join(work, "examples"))
        for number, command, expected in quoted:
            run = subprocess.run(["sh", "-c", command], cwd=work, env=env,
                                 capture_output=True, text=True)
            if run.returncode != 0:
                print(f"{chapter}:{number}: `{command}` exited with {run.returncode}:\n"
                      f"{run.stderr}", file=sys.stderr)
                failures += 1
            elif not check_output(chapter, number, command, expected, run.stdout):
                failures += 1
    checked = sum(len(e) for _, _, e in quoted)
    print(f"{chapter}: {len(quoted)} commands, {checked} quoted lines, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
