#!/usr/bin/python3
"""Counts test cases in every JUnit XML under a folder and prints 'N passed, N failed'.

Exits non-zero when any case failed or errored, when a result file is unreadable,
or when no test ran at all (a run that tests nothing must not look green).
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def why(case):
    """The first line of a failed case's message (what CI's log tail must show), at most 300 chars."""
    for c in case:
        if c.tag in ("failure", "error"):
            text = (c.get("message") or c.text or "").strip()
            lines = [l.strip() for l in text.splitlines() if l.strip()]
            if not lines:
                return ""
            # a Python traceback ends with the assertion; a gtest failure starts with its place
            return (lines[-1] if lines[0].startswith("Traceback") else lines[0])[:300]
    return ""


def count(path):
    """Returns (passed, failed, skipped, failed_names) for one JUnit file; a failed name says the
    file (which test of which package) and why."""
    root = ET.parse(path).getroot()
    passed = failed = skipped = 0
    names = []
    for case in root.iter("testcase"):
        outcome = [c.tag for c in case if c.tag in ("failure", "error", "skipped")]
        if "failure" in outcome or "error" in outcome:
            failed += 1
            reason = why(case)
            names.append(f"{path.parent.name}/{path.name}: {case.get('classname', '?')}.{case.get('name', '?')}"
                         + (f": {reason}" if reason else ""))
        elif "skipped" in outcome:
            skipped += 1
        else:
            passed += 1
    # rostest reports a test file that never produced results as a suite-level error.
    if passed + failed + skipped == 0 and int(root.get("errors", 0) or 0) + int(root.get("failures", 0) or 0) > 0:
        failed += 1
        names.append(f"{path.name} (suite error, no test cases)")
    return passed, failed, skipped, names


def main():
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "catkin_ws/build/test_results")
    files = sorted(folder.rglob("*.xml"))
    passed = failed = skipped = 0
    failures = []
    for f in files:
        try:
            p, fl, s, names = count(f)
            # rostest writes rostest-X.xml (did the launch run) beside rosunit-X.xml (its test
            # cases): count the wrapper only when it reports a failure, not as extra passes.
            if f.name.startswith("rostest-") and any(f.parent.glob("rosunit-*.xml")):
                p = 0
        except ET.ParseError as e:
            p, fl, s, names = 0, 1, 0, [f"{f}: unreadable JUnit file ({e})"]
        passed += p
        failed += fl
        skipped += s
        failures += names
    for name in failures:
        print(f"FAILED: {name}")
    if not files or passed + failed == 0:
        print(f"no test results found under {folder}")
        failed = max(failed, 1)
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
