#!/usr/bin/python3
"""Shows what a long catkin_make is doing: copies its whole output to a log file and prints a
short line per step on stdout.

    catkin_make ... 2>&1 | scripts/progress.py build LOG     one line per built target, errors
    catkin_make ... run_tests 2>&1 | scripts/progress.py test LOG
                                                              the same, then one line per test
                                                              started, with the time since the start

Compiler errors and CMake errors are printed in full (with a few lines of context), so that a
failed build says why without opening the log. Exits 0; the caller takes catkin_make's status.
"""
import re
import sys
import time

BUILT = re.compile(r"^\[\s*(\d+)%\] Built target (\S+)")
ERROR = re.compile(r"(error:|Error \d+|CMake Error|undefined reference|No such file)", re.I)
ROSTEST = re.compile(r"--package=(\S+) --results-filename (\S+)\.xml")
GTEST = re.compile(r"test_results/(\w+)/(gtest-|roslaunch-)([\w.-]+)\.xml")


def clock(t0):
    s = int(time.time() - t0)
    return "%d:%02d" % (s // 60, s % 60)


def main():
    mode, log_path = sys.argv[1], sys.argv[2]
    t0 = time.time()
    seen = set()
    context = []  # the lines before an error
    with open(log_path, "w") as log:
        for line in sys.stdin:
            log.write(line)
            log.flush()
            text = line.rstrip("\n")
            context = (context + [text])[-4:]
            if ERROR.search(text) and "Werror" not in text and "-- " not in text[:3]:
                print("[%s] %s" % (mode, ("\n[%s] " % mode).join(context)), flush=True)
                context = []
                continue
            m = BUILT.match(text)
            if m:
                print("[build %s %3s%%] %s" % (clock(t0), m.group(1), m.group(2)), flush=True)
            elif mode == "test":
                m = ROSTEST.search(text) or GTEST.search(text)
                if m and (m.group(1), m.group(m.lastindex)) not in seen:
                    seen.add((m.group(1), m.group(m.lastindex)))
                    pkg, name = m.group(1), m.group(m.lastindex)
                    if name.startswith("test_"):
                        name = name[len("test_"):]
                    print("[test %s] %2d %s/%s" % (clock(t0), len(seen), pkg, name), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
