#!/usr/bin/python3
"""The small validation campaign (part of `make test`; no roscore).

`campaign --small` (50 short drives of every kind: shipped and random vehicles, lane-following,
aggressive and noisy drivers, both directions, assisted and unaided, plant mismatch) runs end to
end through a Dask LocalCluster of two workers and writes its files; the same drives are then run
again in one campaign_drive process, in another grouping. Checked:
  - every drive ran its simulation to its end (its duration, or the event that ends it);
  - the same drives give the same results, whatever the cluster and the batches;
  - the summary counts what the results say; each hitch-limit outcome is a true contact;
  - the calm lane-following driver keeps both Auriga configurations off their hitch limits,
    unaided reversing jackknifes, the aggressive driver swings the wheel far faster than the limit
    tool's 240 deg/s where nothing holds it;
  - no assisted drive (the shipped adas.yaml: the safety envelope on) reaches a hitch limit.
"""
import importlib.machinery
import importlib.util
import json
import os
import shutil
import sys
import tempfile
import unittest

import rosunit

HERE = os.path.dirname(os.path.realpath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "campaign")
TIMING = ("cpu_time",)  # the only field allowed to differ between two runs of one drive


def load_campaign():
    loader = importlib.machinery.SourceFileLoader("campaign_script", SCRIPT)
    spec = importlib.util.spec_from_loader("campaign_script", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def deterministic(r):
    return {k: v for k, v in r.items() if k not in TIMING}


class SmallCampaign(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.campaign = load_campaign()
        cls.out = tempfile.mkdtemp(prefix="campaign_small_")
        cls.summary = cls.campaign.main(["--small", "--out", cls.out, "--workers", "2",
                                         "--worst", "3"])
        with open(os.path.join(cls.out, "drives.jsonl")) as f:
            cls.drives = [json.loads(line) for line in f]
        with open(os.path.join(cls.out, "results.jsonl")) as f:
            cls.results = [json.loads(line) for line in f]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_files_are_written(self):
        for name in ("drives.jsonl", "results.jsonl", "summary.json", "table.md",
                     "margin_hist.png", "worst_drives.png"):
            path = os.path.join(self.out, name)
            self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 0, name)
        self.assertEqual(self.summary["workers"], 2)
        self.assertEqual(self.summary["scheduler"], "LocalCluster")

    def test_the_mix_covers_every_kind_of_drive(self):
        d = self.drives
        self.assertEqual(len(d), 50)
        for key, values in (("driver_group", {"aggressive", "lane", "noisy"}),
                            ("direction", {"reverse", "forward"}), ("assist", {True, False}),
                            ("vehicle_group", {"shipped", "random"}), ("mismatch", {True, False})):
            self.assertEqual({x[key] for x in d}, values, key)

    def test_every_drive_ran_to_its_end(self):
        ends = {"hitch_limit", "left_lane", "safety_stop", "completed", "timeout", "no_limit"}
        for d, r in zip(self.drives, self.results):
            self.assertEqual(r["id"], d["id"])
            self.assertTrue(r["ok"], "%s: %s" % (r["id"], r.get("error")))
            self.assertIn(r["outcome"], ends, r["id"])
            if r["outcome"] == "no_limit":
                continue
            self.assertGreater(r["steps"], 0, r["id"])
            self.assertAlmostEqual(r["steps"] * 0.001, r["sim_time"], places=6, msg=r["id"])
            lane_end = r["outcome"] == "completed" and d["driver_group"] != "aggressive"
            if r["outcome"] == "timeout" or (r["outcome"] == "completed" and not lane_end):
                # ran its whole duration
                self.assertAlmostEqual(r["sim_time"], d["duration"], places=6, msg=r["id"])
            else:
                # ended early by an event it names
                self.assertLessEqual(r["sim_time"], d["duration"] + 1e-6, r["id"])
            if r["outcome"] != "completed" or lane_end:
                self.assertTrue(r["detail"], "%s ended (%s) without saying why" % (r["id"],
                                                                                  r["outcome"]))

    def test_same_drives_same_results_whatever_the_batches(self):
        exe = self.campaign.find_executable()
        again = self.campaign.run_batch(exe, [self.campaign.spec_of(d) for d in self.drives],
                                        timing=False)
        self.assertEqual(len(again), len(self.results))
        for a, b in zip(self.results, again):
            self.assertEqual(deterministic(a), deterministic(b), a["id"])
        self.assertTrue(self.summary["rerun_identical"])
        # and the seed matters: another seed, another drive
        d = dict(self.campaign.spec_of(self.drives[0]), seed=self.drives[0]["seed"] + 1)
        other = self.campaign.run_batch(exe, [d], timing=False)[0]
        self.assertNotEqual(deterministic(other), deterministic(self.results[0]))

    def test_the_summary_counts_the_results(self):
        rows = self.results
        s = self.summary
        viol_a = sum(1 for r in rows if r["assist"] and r["outcome"] == "hitch_limit")
        viol_u = sum(1 for r in rows if not r["assist"] and r["outcome"] == "hitch_limit")
        self.assertEqual(s["assisted"]["hitch_limit"], viol_a)
        self.assertEqual(s["unaided"]["hitch_limit"], viol_u)
        self.assertEqual(s["assisted"]["drives"] + s["unaided"]["drives"], len(rows))
        self.assertEqual(s["assisted"]["errors"] + s["unaided"]["errors"], 0)
        with open(os.path.join(self.out, "table.md")) as f:
            table = f.read()
        self.assertIn("**%d reached a hitch limit**" % viol_a, table)

    def test_a_hitch_limit_outcome_is_a_true_contact(self):
        for r in self.results:
            if not r["ok"] or r["outcome"] == "no_limit":
                continue
            contact = r["outcome"] == "hitch_limit"
            self.assertEqual(contact, r["time_to_violation"] is not None, r["id"])
            if contact:
                self.assertEqual(r["min_margin_deg"][r["violation_hitch"] - 1], 0.0, r["id"])
                self.assertAlmostEqual(r["time_to_violation"], r["sim_time"], places=6)
            else:
                self.assertGreater(r["min_margin_all_deg"], 0.0, r["id"])

    def test_what_holds_with_and_without_assistance(self):
        rows = [r for r in self.results if r["ok"] and r["outcome"] != "no_limit"]
        by_id = {d["id"]: d for d in self.drives}
        # The paper's result: the calm lane-following driver, assisted, keeps both Auriga
        # configurations off their hitch limits (with plant mismatch and slip).
        calm = [r for r in rows if r["assist"] and r["driver"] == "sim"
                and r["vehicle"] in ("auriga_off_off", "auriga_off_on")]
        self.assertGreater(len(calm), 0)
        for r in calm:
            self.assertNotEqual(r["outcome"], "hitch_limit", r["id"])
        # Unaided reversing ends in a jackknife (the paper: always).
        unaided = [r for r in rows if not r["assist"] and r["direction"] == "reverse"]
        self.assertGreater(len(unaided), 0)
        rate = sum(r["outcome"] == "hitch_limit" for r in unaided) / len(unaided)
        self.assertGreaterEqual(rate, 0.5, "unaided reverse jackknife rate %.2f" % rate)
        # The aggressive driver swings the wheel far faster than the limit tool's 240 deg/s where
        # nothing holds it (assisted, the envelope's end stops may hold it at a lock).
        aggressive = [r for r in rows if by_id[r["id"]]["driver_group"] == "aggressive"
                      and not r["assist"] and r["sim_time"] > 1.0]
        self.assertGreater(len(aggressive), 0)
        for r in aggressive:
            self.assertGreater(r["max_wheel_rate_deg_s"], 4 * 240.0, r["id"])
        # Mismatch drawn where asked, none where not.
        for r in rows:
            p = r["perturbation"]
            nominal = (all(x == 1.0 for x in p["length_scale"]) and
                       all(x == 0.0 for x in p["hitch_sensor_bias_deg"]) and
                       p["motor_time_constant_factor"] == [1.0])
            self.assertEqual(nominal, not by_id[r["id"]]["mismatch"], r["id"])

    def test_no_assisted_drive_reaches_a_hitch_limit(self):
        assisted = self.summary["assisted"]
        print("[campaign-small] assisted: %d drives, %d reached a hitch limit, worst margin %s deg"
              % (assisted["ran"], assisted["hitch_limit"], assisted["worst_margin_deg"]),
              file=sys.stderr)
        self.assertEqual(assisted["hitch_limit"], 0)


if __name__ == "__main__":
    rosunit.unitrun("auriga_bringup", "campaign_small", SmallCampaign, sysargs=sys.argv)
