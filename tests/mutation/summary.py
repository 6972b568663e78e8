"""Prints a Stryker JSON report's score per file and every mutant that was not killed (survived, no coverage)."""
import json
import os
import sys

report = json.load(open(sys.argv[1]))
root = sys.argv[2] if len(sys.argv) > 2 else ""
killed_states = {"Killed", "Timeout"}
counted = killed_states | {"Survived", "NoCoverage"}
total_killed = total = 0
survivors = []
for path, f in sorted(report["files"].items()):
    states = [m["status"] for m in f["mutants"]]
    k = sum(s in killed_states for s in states)
    n = sum(s in counted for s in states)
    total_killed += k
    total += n
    rel = os.path.relpath(path, root) if root and os.path.isabs(path) else path
    score = f"{100 * k / n:.1f} %" if n else "n/a"
    print(f"{rel}: {score} ({k} of {n} detected; {len(states) - n} not counted: compile errors, ignored)")
    src = f.get("source", "").splitlines()
    for m in f["mutants"]:
        if m["status"] in ("Survived", "NoCoverage"):
            line = m["location"]["start"]["line"]
            code = src[line - 1].strip() if 0 < line <= len(src) else ""
            survivors.append(f"  {m['status']}: {rel}:{line} {m['mutatorName']}: {m.get('replacement', '')!r}\n      {code}")
print(f"total: {100 * total_killed / total:.2f} % ({total_killed} of {total})" if total else "total: no mutants")
for s in survivors:
    print(s)
