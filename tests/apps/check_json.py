#!/usr/bin/env python3
"""CLI contract check on numbers parsed from JSON (not on string prefixes).

check_json.py EXIT [--stream stdout|stderr] CHECK... -- PROGRAM ARGS...
A CHECK is PATH=VALUE[:TOL] (a number within TOL, default 0), PATH==TEXT (a string, or true/false
/null as JSON), or PATH? (present). PATH is dot-separated keys and list indices: center.0.
"""
import json
import math
import subprocess
import sys


def lookup(doc, path):
    node = doc
    for key in path.split("."):
        node = node[int(key)] if isinstance(node, list) else node[key]
    return node


def main(argv):
    split = argv.index("--")
    spec, command = argv[1:split], argv[split + 1:]
    expected_exit, checks, stream = int(spec[0]), spec[1:], "stdout"
    if checks[:1] == ["--stream"]:
        stream, checks = checks[1], checks[2:]
    run = subprocess.run(command, capture_output=True, text=True)
    text = run.stdout if stream == "stdout" else run.stderr
    if run.returncode != expected_exit:
        sys.exit(f"exit code {run.returncode}, expected {expected_exit}\n{run.stdout}\n{run.stderr}")
    doc = json.loads(text)
    failures = []
    for check in checks:
        try:
            if check.endswith("?"):
                lookup(doc, check[:-1])
            elif "==" in check:
                path, want = check.split("==", 1)
                got = lookup(doc, path)
                if json.dumps(got) != want and got != want:
                    failures.append(f"{path} = {json.dumps(got)}, expected {want}")
            else:
                path, want = check.split("=", 1)
                value, _, tol = want.partition(":")
                got = lookup(doc, path)
                if not isinstance(got, (int, float)) or isinstance(got, bool):
                    failures.append(f"{path} = {json.dumps(got)} is not a number")
                elif not math.isfinite(got) or abs(got - float(value)) > float(tol or 0):
                    failures.append(f"{path} = {got!r}, expected {value} ± {tol or 0}")
        except (KeyError, IndexError, TypeError, ValueError) as e:
            failures.append(f"{check}: {type(e).__name__} {e}")
    if failures:
        sys.exit("\n".join(failures) + "\n" + text)
    print("json contract: ok")


if __name__ == "__main__":
    main(sys.argv)
