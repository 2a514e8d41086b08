#!/usr/bin/python3
"""Absolute and relative pose errors (APE, RPE) of a TUM trajectory against a reference.

  evaluate.py EST.txt --gt GT.txt                   reference as a TUM file
  evaluate.py EST.txt --gt-bag IN.bag [--gt-topic /ground_truth/base_link]
  options: --max-dt 0.02 (association [s]), --align (SE(2) Umeyama fit; off by default because
           map is the start pose for both), --rpe 1,5 (RPE over these distances [m]),
           --name label, --json

Each estimated pose is paired with the reference interpolated at its time (linear in position,
shortest arc in heading) when a reference sample lies within --max-dt of it. Prints the RMSE,
mean and max of the translation error [m] and of the heading error [deg]; with --rpe, for each
distance d the RMSE of the relative pose error over every pair of associated poses (i, j), j the
first pose at least d [m] after i along the reference path (as evo_rpe --delta d --delta_unit m);
and the largest step between consecutive estimated poses (with its time and time step).
"""
import argparse
import json
import math
import sys

import numpy as np


def load_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            v = [float(x) for x in line.split()]
            if len(v) != 8:
                sys.exit('evaluate.py: %s: expected 8 columns (t x y z qx qy qz qw), got %d'
                         % (path, len(v)))
            rows.append(v)
    if not rows:
        sys.exit('evaluate.py: %s has no poses' % path)
    a = np.array(rows)
    yaw = 2.0 * np.arctan2(a[:, 6], a[:, 7])  # planar: rotation about z
    return a[:, 0], a[:, 1], a[:, 2], yaw


def load_bag(path, topic):
    import rosbag  # Debian's python3-rosbag
    t, x, y, yaw = [], [], [], []
    with rosbag.Bag(path) as bag:
        for _, msg, _ in bag.read_messages(topics=[topic]):
            p = msg.pose.pose if hasattr(msg.pose, 'pose') else msg.pose
            t.append(msg.header.stamp.to_sec())
            x.append(p.position.x)
            y.append(p.position.y)
            q = p.orientation
            yaw.append(math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)))
    if not t:
        sys.exit('evaluate.py: no messages on %s in %s' % (topic, path))
    return np.array(t), np.array(x), np.array(y), np.array(yaw)


def wrap(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def associate(est, gt, max_dt):
    te, xe, ye, ae = est
    tg, xg, yg, ag = gt
    order = np.argsort(tg)
    tg, xg, yg, ag = tg[order], xg[order], yg[order], np.unwrap(ag[order])
    idx = np.searchsorted(tg, te, side='right')
    ok = (te >= tg[0]) & (te <= tg[-1])
    i1 = np.clip(idx, 1, len(tg) - 1)
    i0 = i1 - 1
    gap = np.minimum(np.abs(te - tg[i0]), np.abs(tg[i1] - te))
    ok &= gap <= max_dt
    s = np.where(tg[i1] > tg[i0], (te - tg[i0]) / np.maximum(tg[i1] - tg[i0], 1e-12), 0.0)
    gx = xg[i0] + s * (xg[i1] - xg[i0])
    gy = yg[i0] + s * (yg[i1] - yg[i0])
    ga = ag[i0] + s * (ag[i1] - ag[i0])
    return ok, np.stack([xe, ye, ae], 1)[ok], np.stack([gx, gy, ga], 1)[ok]


def align_se2(e, g):
    """Rigid 2D fit of e onto g (least squares), returns e transformed."""
    me, mg = e[:, :2].mean(0), g[:, :2].mean(0)
    h = (e[:, :2] - me).T @ (g[:, :2] - mg)
    u, _, vt = np.linalg.svd(h)
    r = vt.T @ u.T
    if np.linalg.det(r) < 0:
        vt[1] *= -1
        r = vt.T @ u.T
    th = math.atan2(r[1, 0], r[0, 0])
    out = e.copy()
    out[:, :2] = (r @ (e[:, :2] - me).T).T + mg
    out[:, 2] = e[:, 2] + th
    return out


def rpe(e, g, delta):
    """RMSE of the relative translation [m] and heading [deg] errors over `delta` [m] of path."""
    seg = np.hypot(np.diff(g[:, 0]), np.diff(g[:, 1]))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    et, ea = [], []
    for i in range(len(g)):
        j = int(np.searchsorted(s, s[i] + delta))
        if j >= len(g):
            break

        def rel(p, a, b):
            c, sn = math.cos(p[a, 2]), math.sin(p[a, 2])
            dx, dy = p[b, 0] - p[a, 0], p[b, 1] - p[a, 1]
            return np.array([c * dx + sn * dy, -sn * dx + c * dy, p[b, 2] - p[a, 2]])
        re_, rg = rel(e, i, j), rel(g, i, j)
        # error = rg^-1 * re_ (translation in the reference's frame at j)
        c, sn = math.cos(rg[2]), math.sin(rg[2])
        dx, dy = re_[0] - rg[0], re_[1] - rg[1]
        et.append(math.hypot(c * dx + sn * dy, -sn * dx + c * dy))
        ea.append(abs(math.degrees(wrap(re_[2] - rg[2]))))
    if not et:
        return None
    et, ea = np.array(et), np.array(ea)
    return {'pairs': int(len(et)), 'trans_rmse_m': float(np.sqrt(np.mean(et ** 2))),
            'trans_max_m': float(et.max()), 'yaw_rmse_deg': float(np.sqrt(np.mean(ea ** 2))),
            'yaw_max_deg': float(ea.max())}


def largest_step(est):
    t, x, y, _ = est
    if len(t) < 2:
        return {'max_step_m': 0.0, 'max_step_t': float(t[0]), 'max_step_dt': 0.0}
    d = np.hypot(np.diff(x), np.diff(y))
    k = int(np.argmax(d))
    return {'max_step_m': float(d[k]), 'max_step_t': float(t[k + 1]),
            'max_step_dt': float(t[k + 1] - t[k])}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('estimate')
    ap.add_argument('--gt')
    ap.add_argument('--gt-bag')
    ap.add_argument('--gt-topic', default='/ground_truth/base_link')
    ap.add_argument('--max-dt', type=float, default=0.02)
    ap.add_argument('--align', action='store_true')
    ap.add_argument('--rpe', default='', help='comma-separated distances [m], e.g. 1,5')
    ap.add_argument('--name', default=None)
    ap.add_argument('--json', action='store_true')
    a = ap.parse_args()
    if bool(a.gt) == bool(a.gt_bag):
        sys.exit('evaluate.py: give exactly one of --gt or --gt-bag')
    est = load_tum(a.estimate)
    gt = load_tum(a.gt) if a.gt else load_bag(a.gt_bag, a.gt_topic)
    ok, e, g = associate(est, gt, a.max_dt)
    if len(e) < 2:
        sys.exit('evaluate.py: fewer than 2 poses associated within %.3f s' % a.max_dt)
    if a.align:
        e = align_se2(e, g)
    dt = np.hypot(e[:, 0] - g[:, 0], e[:, 1] - g[:, 1])
    da = np.degrees(np.abs(wrap(e[:, 2] - g[:, 2])))
    res = {
        'name': a.name or a.estimate,
        'poses': int(len(e)),
        'unmatched': int((~ok).sum()),
        'trans_rmse_m': float(np.sqrt(np.mean(dt ** 2))),
        'trans_mean_m': float(dt.mean()),
        'trans_max_m': float(dt.max()),
        'yaw_rmse_deg': float(np.sqrt(np.mean(da ** 2))),
        'yaw_max_deg': float(da.max()),
    }
    res.update(largest_step(est))
    for d in [float(v) for v in a.rpe.split(',') if v.strip()]:
        r = rpe(e, g, d)
        if r:
            res['rpe_%gm' % d] = r
    if a.json:
        print(json.dumps(res))
    else:
        print('%-28s poses %5d  APE translation RMSE %.4f m (mean %.4f, max %.4f)  '
              'heading RMSE %.3f deg (max %.3f)'
              % (res['name'], res['poses'], res['trans_rmse_m'], res['trans_mean_m'],
                 res['trans_max_m'], res['yaw_rmse_deg'], res['yaw_max_deg']))
        for k in sorted(k for k in res if k.startswith('rpe_')):
            r = res[k]
            print('%-28s RPE over %s: translation RMSE %.4f m (max %.4f), heading RMSE %.3f deg '
                  '(max %.3f), %d pairs' % ('', k[4:], r['trans_rmse_m'], r['trans_max_m'],
                                           r['yaw_rmse_deg'], r['yaw_max_deg'], r['pairs']))
        print('%-28s largest step between consecutive poses %.4f m (at t=%.3f s, %.4f s after '
              'the previous pose)' % ('', res['max_step_m'], res['max_step_t'], res['max_step_dt']))


if __name__ == '__main__':
    main()
