#!/usr/bin/python3
"""The two offline paths of laser_odom on one CARMEN log, side by side: the log read directly
(offline --carmen: the core alone) and the log written into a bag by carmen_to_bag and read as a
robot's recording (offline --bag: the ROS adapter that the live nodelet runs too).

  compare_carmen_paths.py LOG.log [--repeat 5] [--out DIR] [--build LABEL=DEVEL ...] [--json]

--build LABEL=DEVEL runs the offline tool of another catkin devel space (for example a build of an
older commit) with its libraries first on LD_LIBRARY_PATH; without it, the current build
(rosrun laser_odom ...). The bag is made once, by the first build that has carmen_to_bag.

For each build and path it prints: APE (RMSE, max) and RPE over 1 m and 5 m (translation and
heading RMSE) against the reference, the largest step between consecutive poses, ms per scan
(the tool's own wall time per scan, median of --repeat runs, the paths run alternately), the
occupied 5 cm cells of the map drawn from the poses (fewer is crisper; plot_map.py's measure) and
the status counts. The reference is the first build's CARMEN path (the log has no ground truth);
the raw odometry is given against it for scale.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import evaluate  # noqa: E402
import plot_map  # noqa: E402


def tool(devel, name):
    if devel is None:
        return ['rosrun', 'laser_odom', name], dict(os.environ)
    env = dict(os.environ)
    env['LD_LIBRARY_PATH'] = os.path.join(devel, 'lib') + ':' + env.get('LD_LIBRARY_PATH', '')
    return [os.path.join(devel, 'lib', 'laser_odom', name)], env


def run_offline(devel, args):
    cmd, env = tool(devel, 'offline')
    p = subprocess.run(cmd + args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if p.returncode != 0:
        sys.exit('compare_carmen_paths.py: %s failed:\n%s' % (' '.join(cmd + args), p.stdout[-2000:]))
    ms = re.search(r'\(([0-9.eE+-]+) ms per scan\)', p.stdout)
    counts = re.search(r'status counts:(.*)', p.stdout)
    return float(ms.group(1)) if ms else float('nan'), counts.group(1).strip() if counts else ''


def figures(est_path, ref_path, log_scans):
    est = evaluate.load_tum(est_path)
    ref = evaluate.load_tum(ref_path)
    ok, e, g = evaluate.associate(est, ref, 1e-4)
    dt = evaluate.np.hypot(e[:, 0] - g[:, 0], e[:, 1] - g[:, 1])
    out = {'poses': int(len(est[0])), 'associated': int(ok.sum()),
           'ape_rmse_m': float(evaluate.np.sqrt(evaluate.np.mean(dt ** 2))),
           'ape_max_m': float(dt.max())}
    for d in (1.0, 5.0):
        r = evaluate.rpe(e, g, d)
        out['rpe_%gm_m' % d] = r['trans_rmse_m'] if r else float('nan')
        out['rpe_%gm_deg' % d] = r['yaw_rmse_deg'] if r else float('nan')
    out.update(evaluate.largest_step(est))
    poses = plot_map.read_tum(est_path)
    sel = [(s, poses.get(round(s[0], 6))) for s in log_scans]
    sel = [(s, p) for s, p in sel if p is not None]
    out['occupied_cells'] = plot_map.occupied(
        plot_map.points([s for s, _ in sel], [p for _, p in sel], 81.0), 0.05)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('log')
    ap.add_argument('--repeat', type=int, default=5)
    ap.add_argument('--out', default='/tmp/laser_odom_compare')
    ap.add_argument('--build', action='append', default=[])
    ap.add_argument('--json', action='store_true')
    a = ap.parse_args()
    builds = [(b.split('=', 1)[0], os.path.abspath(b.split('=', 1)[1])) for b in a.build] or \
        [('current', None)]
    os.makedirs(a.out, exist_ok=True)
    bag = os.path.join(a.out, 'carmen.bag')
    for _, devel in builds:
        cmd, env = tool(devel, 'carmen_to_bag')
        if devel is None or os.path.exists(cmd[0]):
            p = subprocess.run(cmd + [a.log, bag], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, universal_newlines=True)
            if p.returncode != 0:
                sys.exit('compare_carmen_paths.py: carmen_to_bag failed:\n' + p.stdout)
            conversion = p.stdout.strip()
            break
    else:
        sys.exit('compare_carmen_paths.py: no build has carmen_to_bag')
    log_scans = plot_map.read_carmen(a.log)
    rows = []
    ref = None
    odom = os.path.join(a.out, 'odometry.txt')
    for label, devel in builds:
        tum = {k: os.path.join(a.out, '%s_%s.txt' % (label, k)) for k in ('carmen', 'bag')}
        ms = {'carmen': [], 'bag': []}
        counts = {}
        for _ in range(a.repeat):
            for path in ('carmen', 'bag'):
                args = (['--carmen', a.log, '--odom-tum', odom] if path == 'carmen'
                        else ['--bag', bag]) + ['--out-tum', tum[path]]
                m, c = run_offline(devel, args)
                ms[path].append(m)
                counts[path] = c
        if ref is None:
            ref = tum['carmen']
        for path in ('carmen', 'bag'):
            f = figures(tum[path], ref, log_scans)
            f.update({'build': label, 'path': path, 'ms_per_scan': statistics.median(ms[path]),
                      'ms_runs': ms[path], 'status': counts[path]})
            rows.append(f)
    o = figures(odom, ref, log_scans)
    o.update({'build': '-', 'path': 'raw odometry', 'ms_per_scan': float('nan'), 'status': ''})
    rows.append(o)
    if a.json:
        print(json.dumps({'conversion': conversion, 'rows': rows}))
        return
    print(conversion)
    print('reference: the %s build\'s CARMEN path; %d runs each, alternating' % (builds[0][0],
                                                                                a.repeat))
    print('| build | path | APE RMSE / max [m] | RPE 1 m [m, deg] | RPE 5 m [m, deg] | '
          'largest step [m] (at t, dt) | ms per scan | occupied 5 cm cells | statuses |')
    print('|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        print('| %s | %s | %.6f / %.6f | %.6f, %.5f | %.6f, %.5f | %.4f (%.3f s, %.4f s) | %.3f | '
              '%d | %s |' % (r['build'], r['path'], r['ape_rmse_m'], r['ape_max_m'],
                             r['rpe_1m_m'], r['rpe_1m_deg'], r['rpe_5m_m'], r['rpe_5m_deg'],
                             r['max_step_m'], r['max_step_t'], r['max_step_dt'],
                             r['ms_per_scan'], r['occupied_cells'], r['status']))


if __name__ == '__main__':
    main()
