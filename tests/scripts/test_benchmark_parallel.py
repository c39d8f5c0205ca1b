#!/usr/bin/env python3
"""A sweep run through GNU parallel (hire_benchmark --list, one --episode per task, --merge)
gives the same results.db rows as the same sweep run by hire_benchmark itself: every episode is
the same hire_explore command, and the report is built from the episode folders alone.

Usage: test_benchmark_parallel.py HIRE_BENCHMARK"""
import os
import sqlite3
import subprocess
import sys
import tempfile

# Wall-clock fields differ between any two runs of the same episode.
TIMING = {"memory", "wall_time_s", "process_wall_time_s", "real_time_factor",
          "reference_time_s", "budget_hits", "peak_rss_mb"}


def rows(db):
    con = sqlite3.connect(db)
    cols = [c[1] for c in con.execute("pragma table_info(runs)")]
    keep = [c for c in cols if c not in TIMING and c not in ("id", "experimentid", "plannerid")
            and not c.startswith(("planner_time_ms", "component_time_ms", "mapping_time_ms"))]
    q = ("select p.name, " + ", ".join("r." + c for c in keep) +
         " from runs r join plannerConfigs p on r.plannerid = p.id")
    out = sorted(con.execute(q).fetchall(), key=repr)
    con.close()
    return keep, out


def main():
    bench = sys.argv[1]
    sweep = ["--worlds", "corridor", "--planners", "hire,hire[tour_local_radius=0],tour",
             "--runs", "2", "--time-limit", "12"]
    with tempfile.TemporaryDirectory(prefix="hire_parallel_") as tmp:
        local, farm = os.path.join(tmp, "local"), os.path.join(tmp, "parallel")
        subprocess.run([bench, *sweep, "--out", local, "--jobs", "2"], check=True,
                       stdout=subprocess.DEVNULL)
        listing = subprocess.run([bench, *sweep, "--out", farm, "--list"], check=True,
                                 capture_output=True, text=True).stdout.splitlines()
        assert len(listing) == 3 * 2, listing
        ordinals = [line.split("\t")[0] for line in listing]
        assert ordinals == [str(k) for k in range(6)], ordinals
        joblog = os.path.join(tmp, "joblog")
        # One task per episode; a resumed run (--resume-failed) would skip the finished ones.
        subprocess.run(["parallel", "--will-cite", "--jobs", "2", "--joblog", joblog,
                        "--resume-failed", bench, *sweep, "--out", farm, "--episode", "{}",
                        "--no-report", ":::", *ordinals], check=True, stdout=subprocess.DEVNULL)
        with open(joblog) as f:
            assert len(f.read().splitlines()) == 1 + 6  # header + one line per task
        subprocess.run([bench, "--merge", "--out", farm], check=True, stdout=subprocess.DEVNULL)
        cols_a, a = rows(os.path.join(local, "results.db"))
        cols_b, b = rows(os.path.join(farm, "results.db"))
        assert cols_a == cols_b
        assert len(a) == 6, len(a)
        names = {r[0] for r in a}
        assert len(names) == 3, names  # each variant its own planner configuration
        if a != b:
            for x, y in zip(a, b):
                if x != y:
                    diff = [c for c, u, v in zip(["name"] + cols_a, x, y) if u != v]
                    print("differ:", x[0], diff)
            sys.exit(1)
    print("parallel sweep: %d rows identical to the local sweep's" % len(a))


if __name__ == "__main__":
    main()
