#!/usr/bin/python3
"""Every argument a user can set in a launch file has a doc= (shown by `roslaunch --ros-args`).

Checks the *.launch and *.test files under launch/ and test/ of every package below the given
directories: an <arg> declared with default= or with neither default= nor value= (a required
argument) must carry a non-empty doc=. An <arg> with value= is a constant of the file, and an <arg>
inside <include> passes a value to another file: neither is checked. Writes one JUnit test case
per package (naming the file, line and argument of each miss) and one case that checks the
checker on a sample; exits 1 when any case fails.

  check_launch_docs.py [--junit FILE] DIR...
"""
import argparse
import os
import sys
import xml.parsers.expat
from xml.sax.saxutils import escape, quoteattr


def undocumented(text):
    """(line, argument) of each user-settable <arg> of the launch XML `text` without doc=."""
    misses = []
    inside_include = [False]

    def start(tag, attrs):
        if tag == 'arg' and not inside_include[-1] and 'value' not in attrs \
                and not attrs.get('doc', '').strip():
            misses.append((parser.CurrentLineNumber, attrs.get('name', '?')))
        inside_include.append(inside_include[-1] or tag == 'include')

    def end(_tag):
        inside_include.pop()

    parser = xml.parsers.expat.ParserCreate()
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.Parse(text, True)
    return misses


SAMPLE = """<launch>
  <arg name="documented" default="1" doc="a figure"/>
  <arg name="constant" value="2"/>
  <arg name="bare" default="3"/>
  <arg name="required_bare"/>
  <arg name="empty_doc" default="4" doc=" "/>
  <include file="x.launch"><arg name="passed" value="5"/><arg name="passed_default" default="6"/></include>
  <group if="true"><arg name="in_group" default="7"/></group>
</launch>
"""


def launch_files(package_dir):
    for sub in ('launch', 'test'):
        top = os.path.join(package_dir, sub)
        for dirpath, _, names in os.walk(top):
            for n in sorted(names):
                if n.endswith('.launch') or n.endswith('.test'):
                    yield os.path.join(dirpath, n)


def packages(dirs):
    for d in dirs:
        for name in sorted(os.listdir(d)):
            p = os.path.join(d, name)
            if os.path.isfile(os.path.join(p, 'package.xml')):
                yield name, p


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--junit', help='write the JUnit results here')
    ap.add_argument('dirs', nargs='+', help='directories holding packages (catkin_ws/src)')
    a = ap.parse_args()
    cases = []  # (name, failure text or None)
    sample = undocumented(SAMPLE)
    want = [(4, 'bare'), (5, 'required_bare'), (6, 'empty_doc'), (8, 'in_group')]
    cases.append(('checker_finds_the_sample_misses',
                  None if sample == want else 'found %r, expected %r' % (sample, want)))
    for name, path in packages(a.dirs):
        lines, files = [], 0
        for f in launch_files(path):
            files += 1
            try:
                with open(f) as fh:
                    misses = undocumented(fh.read())
            except Exception as e:  # a file that is not XML is a failure too
                lines.append('%s: cannot parse: %s' % (f, e))
                continue
            lines += ['%s:%d: <arg name="%s"> has no doc=' % (f, ln, arg) for ln, arg in misses]
        if files:
            cases.append(('launch_docs_' + name, '\n'.join(lines) if lines else None))
    failed = [c for c in cases if c[1]]
    for n, text in cases:
        print('[launch docs] %s: %s' % (n, 'ok' if not text else 'FAILED\n' + text))
    if a.junit:
        os.makedirs(os.path.dirname(os.path.abspath(a.junit)), exist_ok=True)
        with open(a.junit, 'w') as out:
            out.write('<?xml version="1.0" encoding="utf-8"?>\n')
            out.write('<testsuite name="launch_docs" tests="%d" failures="%d" errors="0">\n'
                      % (len(cases), len(failed)))
            for n, text in cases:
                out.write('  <testcase classname="launch_docs" name=%s' % quoteattr(n))
                if text:
                    out.write('>\n    <failure message=%s>%s</failure>\n  </testcase>\n'
                              % (quoteattr('arguments without doc='), escape(text)))
                else:
                    out.write('/>\n')
            out.write('</testsuite>\n')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
