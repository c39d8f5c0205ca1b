#!/usr/bin/python3
"""Tests of scripts/plot_benchmark.py on synthetic episode folders: the report's tables and its
verdict lines must follow the numbers (run by CTest with Debian's /usr/bin/python3)."""
import importlib.util
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "plot_benchmark.py"
spec = importlib.util.spec_from_file_location("plot_benchmark", SCRIPT)
pb = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pb)


def write_episode(root, tag, planner, seed, progress, completed, end_volume=500.0, goals=(),
                  reference=None):
    """An episode folder as hire_benchmark leaves it; progress rows are (t, coverage, length),
    goals (t, predicted gain m^3) the iterations that started a trajectory; reference the
    known-map reference tour's length (None: a summary from before it existed)."""
    d = root / "episodes" / tag / planner / f"seed_{seed}"
    d.mkdir(parents=True)
    t_end, cov_end, len_end = progress[-1]
    (d / "run.json").write_text(json.dumps({
        "world_tag": tag, "world": tag, "planner": planner, "seed": seed, "exit_code": 0,
        "signal": 0, "settings": {"time_limit_s": 1800.0, "planner_budget_s": 0}}))
    ttc = {k: next((t for t, c, _ in progress if c >= float(k)), None)
           for k in ("0.5", "0.9", "0.95", "0.99")}
    summary = {
        "completed": completed, "coverage": cov_end, "exploration_time_s": t_end,
        "trajectory_length_m": len_end, "explored_volume_m3": end_volume,
        "time_to_coverage_s": ttc, "collisions_static": 0, "collisions_dynamic": 0,
        "planner_time_ms": {"median": 10.0}, "component_time_ms": {}}
    if reference is not None:
        summary["reference_length_m"] = reference
        summary["efficiency"] = len_end / reference if reference > 0 else None
    (d / "summary.json").write_text(json.dumps(summary))
    with open(d / "progress.csv", "w") as f:
        f.write("time_s,coverage,explored_volume_m3,trajectory_length_m\n")
        for t, c, length in progress:
            f.write(f"{t},{c},{c * end_volume},{length}\n")
    with open(d / "iterations.csv", "w") as f:
        f.write("time_s,reason,status,planner_ms,trajectory_ms,spline,reselections,goal_x,goal_y,"
                "goal_z,goal_gain_m3\n")
        f.write("0,take-off,spin,0,0,0,0,nan,nan,nan,nan\n")
        for t, g in goals:
            f.write(f"{t},goal reached,Exact solution,1,1,1,0,1,2,1,{g}\n")


class FirstReach(unittest.TestCase):
    def test_time_and_length_of_the_first_sample_at_or_above_the_coverage(self):
        prog = [(0, 0.1, 0.0), (10, 0.5, 5.0), (20, 0.99, 12.0), (30, 1.0, 20.0)]
        self.assertEqual(pb.first_reach(prog, 0.99), (20, 12.0))
        self.assertEqual(pb.first_reach(prog, 0.5), (10, 5.0))
        self.assertIsNone(pb.first_reach(prog, 1.01))


class Report(unittest.TestCase):
    def run_report(self, root):
        out = subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True,
                             text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        return (root / "report.md").read_text()

    def test_one_stopping_rule_table_and_verdict_follow_the_progress(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            for seed in (1, 2):
                # HIRE reaches 99 % first (100 s, 80 m) but declares completion last (400 s).
                write_episode(root, "maze", "hire", seed,
                              [(0, 0.1, 0), (100, 0.99, 80), (400, 1.0, 300)], True, 510.0)
                # tour reaches 99 % at 200 s with a shorter path (60 m) and completes at 250 s.
                write_episode(root, "maze", "tour", seed,
                              [(0, 0.1, 0), (200, 0.99, 60), (250, 1.0, 70)], True, 505.0)
                # nbvp declares completion at 40 % coverage: never reaches 99 %.
                write_episode(root, "maze", "nbvp", seed, [(0, 0.1, 0), (90, 0.4, 30)], True)
                # frontier runs to the time limit, its last goals small (the tail note says so).
                write_episode(root, "maze", "frontier", seed,
                              [(0, 0.1, 0), (1000, 0.79, 300), (1800, 0.795, 600)], False,
                              goals=[(500, 5.0), (1700, 0.1), (1750, 0.3), (1790, 0.2)])
            report = self.run_report(root)
            self.assertIn("| maze | hire | 2 of 2 | 100.0 ± 0.0 | 80.0 ± 0.0 | 510.0 ± 0.0 |",
                          report)
            self.assertIn("| maze | tour | 2 of 2 | 200.0 ± 0.0 | 60.0 ± 0.0 | 505.0 ± 0.0 |",
                          report)
            self.assertIn("| maze | nbvp | 0 of 2 | n/a | n/a |", report)
            # Completion times: HIRE is slower than tour; at 99 % only its length loses.
            self.assertIn("on every world: **no**", report)
            self.assertIn("HIRE mean time 400.0 s is not below tour's 250.0 s", report)
            self.assertIn("reached it: **no**: maze: HIRE length 80.0 m not below tour's 60.0 m.",
                          report)
            self.assertNotIn("HIRE time 100.0 s not below", report)
            # The baseline that stopped early is best by time, and the report says why.
            self.assertIn("(nbvp's mean coverage is 0.400, below 0.95: it stops sooner", report)
            self.assertIn("1: declared complete at 0.400; 2: declared complete at 0.400", report)
            self.assertIn("1: time limit at 0.795 (+0.005 in the last 10% of the time: stalled; "
                          "3 goals then, median predicted gain 0.20 m³)", report)

    def test_hire_ahead_at_one_rule_is_a_yes(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            write_episode(root, "corridor", "hire", 1, [(0, 0.1, 0), (100, 0.995, 50)], True)
            write_episode(root, "corridor", "tour", 1, [(0, 0.1, 0), (200, 0.995, 60)], True)
            report = self.run_report(root)
            self.assertIn("that reached it: **yes**.", report)
            self.assertIn("on every world: **yes**.", report)


    def test_a_variant_of_hire_is_an_ablation_not_a_baseline(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            write_episode(root, "corridor", "hire", 1, [(0, 0.1, 0), (100, 0.995, 50)], True)
            # Faster than HIRE: as a baseline it would make HIRE's lead a "no".
            write_episode(root, "corridor", "hire[tour_order=0]", 1,
                          [(0, 0.1, 0), (50, 0.995, 40)], True)
            write_episode(root, "corridor", "tour", 1, [(0, 0.1, 0), (200, 0.995, 60)], True)
            report = self.run_report(root)
            self.assertIn("on every world: **yes**.", report)
            self.assertIn("Ablation `hire[tour_order=0]` (hire with tour_order=0)", report)

    def test_efficiency_is_the_mean_over_solved_runs(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            # Reference 50 m: solved runs of 100 m and 150 m have efficiency 2 and 3 (mean 2.5,
            # std 0.71); the unsolved run (time limit, 400 m) counts for the reference column
            # only.
            write_episode(root, "office", "hire", 1, [(0, 0.1, 0), (100, 0.99, 100)], True,
                          reference=50.0)
            write_episode(root, "office", "hire", 2, [(0, 0.1, 0), (100, 0.99, 150)], True,
                          reference=50.0)
            write_episode(root, "office", "hire", 3, [(0, 0.1, 0), (1800, 0.5, 400)], False,
                          reference=50.0)
            # Summaries without the reference (older runs) show n/a.
            write_episode(root, "office", "tour", 1, [(0, 0.1, 0), (100, 0.99, 80)], True)
            report = self.run_report(root)
            row = next(l for l in report.splitlines() if l.startswith("| office | hire | 3 of 3"))
            self.assertTrue(row.endswith("| 50.0 ± 0.0 | 2.50 ± 0.71 |"), row)
            row = next(l for l in report.splitlines() if l.startswith("| office | tour | 1 of 1"))
            self.assertTrue(row.endswith("| n/a | n/a |"), row)


def write_contact(folder, robot, person, t_contact):
    """trajectory.csv and people.csv over 0..2 s (20 Hz) for robot(t) and person(t), (x, y)
    each, and one dynamic contact at t_contact in summary.json."""
    with open(folder / "trajectory.csv", "w") as f:
        f.write("t,x,y,z,yaw,vx,vy,vz\n")
        for k in range(41):
            t = 0.05 * k
            (x, y), (x1, y1) = robot(t), robot(t + 1e-3)
            f.write(f"{t},{x},{y},1,0,{(x1 - x) / 1e-3},{(y1 - y) / 1e-3},0\n")
    with open(folder / "people.csv", "w") as f:
        f.write("t,id,x,y,z,tracked\n")
        for k in range(41):
            t = 0.05 * k
            x, y = person(t)
            f.write(f"{t},0,{x},{y},0.9,0\n{t},1,{x + 30},{y},0.9,0\n{t},0,0,0,0.9,1\n")
    summary = json.loads((folder / "summary.json").read_text())
    summary["collisions_dynamic"] = 1
    summary["collision_events"] = [{"kind": "dynamic", "time_s": t_contact,
                                    "position": [0, 0, 1], "velocity": [0, 0, 0]}]
    (folder / "summary.json").write_text(json.dumps(summary))


class ContactCauses(unittest.TestCase):
    def test_who_closed_the_gap_leads_the_contact(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            prog = [(0, 0.1, 0), (100, 0.99, 50)]
            # seed 1: the robot flies +x at 1 m/s into a person standing at x = 2.
            # seed 2: a person walks -x at 0.5 m/s into the robot hovering at the origin.
            # seed 3: both close, the robot at 0.3 m/s, the person at 0.6 m/s: person-led.
            cases = {1: (lambda t: (t, 0.0), lambda t: (2.0, 0.0)),
                     2: (lambda t: (0.0, 0.0), lambda t: (1.5 - 0.5 * t, 0.0)),
                     3: (lambda t: (0.3 * t, 0.0), lambda t: (2.0 - 0.6 * t, 0.0))}
            for seed, (robot, person) in cases.items():
                write_episode(root, "people", "hire", seed, prog, True)
                folder = root / "episodes" / "people" / "hire" / f"seed_{seed}"
                write_contact(folder, robot, person, 1.5)
            expected = {1: (1, 0), 2: (0, 1), 3: (0, 1)}
            for seed, want in expected.items():
                folder = root / "episodes" / "people" / "hire" / f"seed_{seed}"
                events = json.loads((folder / "summary.json").read_text())["collision_events"]
                self.assertEqual(pb.contact_causes(folder, events), want, f"seed {seed}")
            self.assertIsNone(pb.contact_causes(root, [{"kind": "static", "time_s": 1.0}]))
            report = Report.run_report(self, root)
            self.assertIn("| people | hire | 0 | 3 | 1 / 2 | 3 of 3 |", report)


if __name__ == "__main__":
    unittest.main()
