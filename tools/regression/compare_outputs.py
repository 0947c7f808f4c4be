#!/usr/bin/env python3
"""compare_outputs.py BEFORE AFTER: compares two output trees of run_blocks.sh.

Every number of each run's result.json and residuals.csv must agree to 1e-9
relative (timing keys aside), report.txt must be identical apart from times
(the seconds column of the iteration table and of the Timing table, every
"N.NNN s" and every date), and the SVG
plots and exit statuses identical. Paths under BEFORE and AFTER are compared
as the same. Prints each difference and "differences: N"; exits 1 when N > 0.
"""
import json, sys, os, re, math
TOL = 1e-9
TIME_KEYS = {"seconds", "time", "wall_seconds", "started_utc"}
bad = 0
def close(a, b):
    if isinstance(a, float) and math.isnan(a) and isinstance(b, float) and math.isnan(b): return True
    return a == b or abs(a - b) <= TOL * max(abs(a), abs(b), 1e-300) or abs(a-b) < 1e-300
def walk(a, b, path):
    global bad
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            print(f"{path}: keys differ {set(a)^set(b)}"); bad += 1
        for k in a.keys() & b.keys():
            if k in TIME_KEYS or 'seconds' in k: continue
            walk(a[k], b[k], path + "." + k)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b): print(f"{path}: lengths {len(a)} {len(b)}"); bad += 1; return
        for i, (x, y) in enumerate(zip(a, b)): walk(x, y, f"{path}[{i}]")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if not close(float(a), float(b)):
            if bad < 20: print(f"{path}: {a} vs {b}")
            bad += 1
    elif isinstance(a, str) and isinstance(b, str) and a.replace(A, "ROOT") == b.replace(B, "ROOT"):
        pass
    elif a != b:
        if bad < 20: print(f"{path}: {a!r} vs {b!r}")
        bad += 1
def num(s):
    try: return float(s)
    except ValueError: return None
def csv(a, b, name):
    global bad
    la, lb = open(a).read().splitlines(), open(b).read().splitlines()
    if len(la) != len(lb): print(f"{name}: {len(la)} vs {len(lb)} lines"); bad += 1; return
    for i, (x, y) in enumerate(zip(la, lb)):
        fx, fy = x.split(","), y.split(",")
        if len(fx) != len(fy): print(f"{name}:{i+1}: fields"); bad += 1; continue
        for u, v in zip(fx, fy):
            nu, nv = num(u), num(v)
            if nu is not None and nv is not None:
                if not close(nu, nv): print(f"{name}:{i+1}: {u} vs {v}"); bad += 1
            elif u != v: print(f"{name}:{i+1}: {u!r} vs {v!r}"); bad += 1
TIME_RE = re.compile(r"\d+\.\d+ s\b|\d+(\.\d+)? ms\b|\b\d{4}-\d\d-\d\dT?[\d:]*Z?")
ITER_RE = re.compile(r"^(\s+\d+\s+\S+\s+\S+\s+\S+\s+\S+\s+)\d+\.\d+(\s+[a-z])")
PHASE_RE = re.compile(r"^(\S.*?\s+(\d+)?\s+)\d+\.\d{3}$")  # a Timing row: phase, times, seconds
def masked(lines, root):
    out, timing = [], False
    for l in lines:
        timing = l == "Timing" or (timing and l != "")
        l = ITER_RE.sub(r"\1T\2", TIME_RE.sub("T", l.replace(root, "ROOT")))
        out.append(PHASE_RE.sub(r"\1T", l) if timing else l)
    return out
def report(a, b, name):
    global bad
    la = masked(open(a).read().splitlines(), A)
    lb = masked(open(b).read().splitlines(), B)
    if la != lb:
        import difflib
        d = list(difflib.unified_diff(la, lb, lineterm="", n=0))
        print(f"{name}: differs\n" + "\n".join(d[:30])); bad += 1
A, B = sys.argv[1].rstrip('/'), sys.argv[2].rstrip('/')
runs = sorted(d for d in os.listdir(A) if os.path.isdir(os.path.join(A, d)) and not d.endswith(".sim"))
for r in runs:
    pa, pb = os.path.join(A, r), os.path.join(B, r)
    before = bad
    walk(json.load(open(pa + "/result.json")), json.load(open(pb + "/result.json")), r + ":result.json")
    csv(pa + "/residuals.csv", pb + "/residuals.csv", r + ":residuals.csv")
    report(pa + "/report.txt", pb + "/report.txt", r + ":report.txt")
    for f in sorted(os.listdir(pa)):
        if f.endswith(".svg") and open(os.path.join(pa, f)).read() != open(os.path.join(pb, f)).read():
            print(f"{r}:{f}: differs"); bad += 1
    print(f"{r}: {'same' if bad == before else 'DIFFERENT'}")
for f in ("rc",):
    if open(os.path.join(A, f)).read() != open(os.path.join(B, f)).read(): print("exit codes differ"); bad += 1
print("differences:", bad); sys.exit(1 if bad else 0)
