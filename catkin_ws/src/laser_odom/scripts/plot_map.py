#!/usr/bin/python3
"""Draws the map of a CARMEN log from poses: the corrected trajectory (TUM, from
`rosrun laser_odom offline --carmen LOG --out-tum EST.txt`) against the raw odometry of the log.

  plot_map.py LOG.log EST.txt OUT_DIR [--no-return-range 81.0] [--cell 0.05]

Writes OUT_DIR/map_corrected.png, OUT_DIR/map_odometry.png and OUT_DIR/map_compare.png and prints
two measures for both pose sets:
  - occupied cells: grid cells (--cell m) hit by any scan point; a consistent map draws each wall
    once, so fewer cells is crisper;
  - roughness: RMS residual of each pose from a local quadratic in time (9 scans), position [m]
    and heading [deg]: the jitter that a scan matcher could add to a smooth odometry path.
"""
import argparse
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def read_carmen(path):
    scans = []
    with open(path) as f:
        for line in f:
            v = line.split()
            if not v or v[0] != 'FLASER':
                continue
            n = int(v[1])
            r = np.array([float(x) for x in v[2:2 + n]])
            ox, oy, oth = (float(x) for x in v[2 + n + 3:2 + n + 6])
            t = float(v[-1])
            scans.append((t, r, (ox, oy, oth)))
    scans.sort(key=lambda s: s[0])
    return scans


def read_tum(path):
    d = {}
    for line in open(path):
        v = line.split()
        if len(v) != 8:
            continue
        t, x, y = float(v[0]), float(v[1]), float(v[2])
        d[round(t, 6)] = (x, y, 2.0 * math.atan2(float(v[6]), float(v[7])))
    return d


def points(scans, poses, no_return):
    pts = []
    for (t, r, _), p in zip(scans, poses):
        if p is None:
            continue
        n = len(r)
        a = -math.pi / 2 + np.arange(n) * math.pi / n
        ok = (r > 0) & (r < no_return)
        lx, ly = r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok])
        c, s = math.cos(p[2]), math.sin(p[2])
        pts.append(np.stack([p[0] + c * lx - s * ly, p[1] + s * lx + c * ly], 1))
    return np.concatenate(pts)


def occupied(pts, cell):
    return len(np.unique(np.floor(pts / cell).astype(np.int64), axis=0))


def roughness(times, poses, half=4):
    """Jitter: RMS residual of each pose from a quadratic in time fitted to its 2*half+1
    neighbours (position [m], heading [deg]); a smooth path has small residuals."""
    t = np.asarray(times)
    p = np.array(poses)
    p[:, 2] = np.unwrap(p[:, 2])
    rp, ra = [], []
    for i in range(half, len(p) - half):
        sl = slice(i - half, i + half + 1)
        tt = t[sl] - t[i]
        res = []
        for k in range(3):
            c = np.polyfit(tt, p[sl, k], 2)
            res.append(p[i, k] - c[-1])
        rp.append(res[0] ** 2 + res[1] ** 2)
        ra.append(res[2] ** 2)
    return float(np.sqrt(np.mean(rp))), float(np.degrees(np.sqrt(np.mean(ra))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('log')
    ap.add_argument('estimate')
    ap.add_argument('out_dir')
    ap.add_argument('--no-return-range', type=float, default=81.0)
    ap.add_argument('--cell', type=float, default=0.05)
    a = ap.parse_args()
    scans = read_carmen(a.log)
    est = read_tum(a.estimate)
    corr = [est.get(round(t, 6)) for t, _, _ in scans]
    if sum(p is not None for p in corr) < 2:
        sys.exit('plot_map.py: the estimate has no poses at the log\'s scan times')
    # odometry expressed in the frame of the first scan (as the estimate)
    o0 = scans[0][2]
    c0, s0 = math.cos(o0[2]), math.sin(o0[2])
    odo = []
    for _, _, (x, y, th) in scans:
        dx, dy = x - o0[0], y - o0[1]
        odo.append((c0 * dx + s0 * dy, -s0 * dx + c0 * dy, th - o0[2]))
    os.makedirs(a.out_dir, exist_ok=True)
    # the estimate starts in the log's odometry frame (map = odom at the first scan): draw both
    # relative to their first pose
    first = next(p for p in corr if p is not None)
    cf, sf = math.cos(first[2]), math.sin(first[2])
    corr = [None if p is None else (cf * (p[0] - first[0]) + sf * (p[1] - first[1]),
                                    -sf * (p[0] - first[0]) + cf * (p[1] - first[1]), p[2] - first[2])
            for p in corr]
    keep = [i for i, p in enumerate(corr) if p is not None]
    sc = [scans[i] for i in keep]
    sets = {'corrected': [corr[i] for i in keep], 'odometry': [odo[i] for i in keep]}
    fig_c, axs = plt.subplots(1, 2, figsize=(14, 7))
    for k, (name, poses) in enumerate(sets.items()):
        pts = points(sc, poses, a.no_return_range)
        cells = occupied(pts, a.cell)
        rp, ra = roughness([x[0] for x in sc], poses)
        print('%-10s scans %d  occupied %.0f cm cells %d  roughness %.4f m, %.3f deg'
              % (name, len(poses), a.cell * 100, cells, rp, ra))
        for ax in (None, axs[k]):
            if ax is None:
                fig, ax1 = plt.subplots(figsize=(8, 8))
            else:
                ax1 = ax
            ax1.scatter(pts[:, 0], pts[:, 1], s=0.2, c='k', alpha=0.4, linewidths=0)
            p = np.array(poses)
            ax1.plot(p[:, 0], p[:, 1], 'r-', lw=1.0)
            ax1.set_aspect('equal')
            ax1.set_xlabel('x [m]')
            ax1.set_ylabel('y [m]')
            ax1.set_title('%s poses: %d occupied %.0f cm cells' % (name, cells, a.cell * 100))
            if ax is None:
                fig.savefig(os.path.join(a.out_dir, 'map_%s.png' % name), dpi=120)
                plt.close(fig)
    fig_c.tight_layout()
    fig_c.savefig(os.path.join(a.out_dir, 'map_compare.png'), dpi=110)
    print('plot_map.py: PNGs written to %s' % a.out_dir)


if __name__ == '__main__':
    main()
