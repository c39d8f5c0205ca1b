#!/usr/bin/python3
"""Exploration-rate plots and the Markdown report of a hire_benchmark output directory.

Usage: /usr/bin/python3 scripts/plot_benchmark.py DIR [--solved-coverage 0.95] [--grid-step 1.0]

Reads the episode folders DIR/episodes/<world>/<planner>/seed_<k>/ (run.json, summary.json,
progress.csv) that hire_benchmark leaves and writes
  DIR/exploration_rate_<world>.png  mean coverage vs simulated time with a one-standard-deviation
                                    band per planner (paper Fig. 5); every run is resampled to a
                                    common time grid, holding its last value after it ends;
  DIR/report.md                     paper Table II (trajectory length, exploration time, with
                                    the known-map reference tour and efficiency) and
                                    Table III (planner component times) for our runs beside the
                                    paper's numbers, coverage >= threshold counts, collisions,
                                    and whether HIRE beats every baseline.
Debian's /usr/bin/python3 carries matplotlib; another python3 first on PATH may not.
"""
import argparse
import bisect
import csv
import json
import math
import os
import platform
import sqlite3
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HIRE = "hire"
# HIRE without the heuristic frontier stage, and HIRE as the paper writes it: not baselines.
ABLATIONS = {"hire-uniform": "HIRE without heuristic frontier sampling",
             "hire-paper": "HIRE as the paper writes Alg. 1 and 2, none of our additions"}


def is_ablation(planner):
    """HIRE's named ablations and every variant of a HIRE planner (hire[name=value,...],
    hire-paper[...]): compared with HIRE, not baselines."""
    base = planner.split("[", 1)[0]
    return planner in ABLATIONS or (planner != HIRE and base.startswith(HIRE))


def ablation_meaning(planner):
    base, _, rest = planner.partition("[")
    if not rest:
        return ABLATIONS.get(planner, planner)
    return f"{base} with {rest[:-1].replace(',', ', ')}"


COMPONENTS = ["frontier", "roadmap", "prune_ig", "path_traj"]
COMPONENT_NAMES = {
    "frontier": "Heuristic frontier detection",
    "roadmap": "Incremental roadmap construction",
    "prune_ig": "Node pruning & info. update",
    "path_traj": "Path selection & traj. generation",
}
# Paper Table II: (trajectory length m, std), (exploration time s, std), 10 runs each.
PAPER_TABLE2 = {
    "corridor": {"GBP2": ((265.2, 20.2), (301.2, 14.9)), "TARE": ((233.8, 17.8), (289.6, 23.7)),
                 "HIRE": ((192.8, 16.5), (244.8, 28.5))},
    "office": {"GBP2": ((366.7, 30.6), (486.3, 34.6)), "TARE": ((312.3, 29.9), (406.1, 38.6)),
               "HIRE": ((231.9, 24.9), (310.8, 32.6))},
    "maze": {"GBP2": ((1132.2, 50.5), (1426.8, 70.3)), "TARE": ((701.3, 35.5), (912.8, 52.3)),
             "HIRE": ((427.4, 40.2), (712.3, 46.3))},
}
# Paper Table III, NVIDIA Orin NX (ms).
PAPER_TABLE3 = {"frontier": 3.25, "roadmap": 25.50, "prune_ig": 10.50, "path_traj": 37.75}
MAZE_MARGIN = 0.20  # the brief: HIRE >= 20 % better than the best baseline on the maze
# A run stopped by the time limit is told apart as still exploring or stalled by the coverage it
# gained over the last TAIL_FRACTION of its time; below STALLED_GAIN it had stalled.
TAIL_FRACTION = 0.10
# The coverage at which the report's second Table II stops every planner (one rule for all).
MILESTONE = 0.99
STALLED_GAIN = 0.01


def tail_note(e):
    """How a run that hit the time limit ended: coverage gained over its last TAIL_FRACTION."""
    prog = e["progress"]
    if len(prog) < 2:
        return ""
    end = prog[-1][0]
    start = end * (1.0 - TAIL_FRACTION)
    before = max((p[1] for p in prog if p[0] <= start), default=prog[0][1])
    gain = prog[-1][1] - before
    state = "stalled" if gain < STALLED_GAIN else "still exploring"
    late = [g for t, g in e.get("goals", []) if t > start]
    goals = (f"; {len(late)} goals then, median predicted gain {float(np.median(late)):.2f} m³"
             if late else "")
    return f" (+{gain:.3f} in the last {TAIL_FRACTION:.0%} of the time: {state}{goals})"


# A contact with a person is robot-led when, over the CLOSING_WINDOW (s) before it, the robot's
# horizontal velocity toward the person exceeds the person's toward the robot; else person-led.
CLOSING_WINDOW = 0.5


def contact_causes(folder, events):
    """(robot-led, person-led) counts of the dynamic contacts in events, from the episode's
    trajectory.csv (the robot) and people.csv (ground-truth rows, tracked = 0)."""
    dynamic = [e for e in events if e.get("kind") == "dynamic"]
    if not dynamic or not (folder / "trajectory.csv").exists() or \
            not (folder / "people.csv").exists():
        return None
    with open(folder / "trajectory.csv") as f:
        robot = [(float(r["t"]), float(r["x"]), float(r["y"]), float(r["vx"]), float(r["vy"]))
                 for r in csv.DictReader(f)]
    people = {}  # id -> [(t, x, y)]
    with open(folder / "people.csv") as f:
        for r in csv.DictReader(f):
            if r["tracked"] == "0":
                people.setdefault(r["id"], []).append((float(r["t"]), float(r["x"]),
                                                       float(r["y"])))

    def at(rows, t):  # the row nearest in time (rows in time order)
        k = bisect.bisect_left(rows, (t,))
        return min(rows[max(k - 1, 0):k + 1], key=lambda r: abs(r[0] - t))

    robot_led = 0
    for e in dynamic:
        _, x, y, vx, vy = at(robot, e["time_s"])
        rows = min(people.values(), key=lambda rs: math.dist(at(rs, e["time_s"])[1:], (x, y)))
        now, before = at(rows, e["time_s"]), at(rows, e["time_s"] - CLOSING_WINDOW)
        dt = max(now[0] - before[0], 1e-9)
        d = math.dist(now[1:], (x, y)) or 1e-9
        nx, ny = (now[1] - x) / d, (now[2] - y) / d  # robot -> person
        by_robot = vx * nx + vy * ny
        by_person = -((now[1] - before[1]) * nx + (now[2] - before[2]) * ny) / dt
        robot_led += by_robot > by_person
    return robot_led, len(dynamic) - robot_led


def load_episodes(root):
    episodes = []
    for run_file in sorted((root / "episodes").glob("*/*/seed_*/run.json")):
        folder = run_file.parent
        run = json.loads(run_file.read_text())
        summary = None
        if (folder / "summary.json").exists():
            summary = json.loads((folder / "summary.json").read_text())
        progress = []
        if (folder / "progress.csv").exists():
            with open(folder / "progress.csv") as f:
                for row in csv.DictReader(f):
                    progress.append((float(row["time_s"]), float(row["coverage"]),
                                     float(row.get("trajectory_length_m") or "nan")))
        goals = []  # (time, predicted gain m^3) of each trajectory started, where recorded
        if (folder / "iterations.csv").exists():
            with open(folder / "iterations.csv") as f:
                for row in csv.DictReader(f):
                    g = float(row.get("goal_gain_m3") or "nan")
                    if math.isfinite(g):
                        goals.append((float(row["time_s"]), g))
        crashed = run["exit_code"] != 0 or run["signal"] != 0 or summary is None
        causes = None if summary is None else \
            contact_causes(folder, summary.get("collision_events", []))
        episodes.append({"tag": run["world_tag"], "world": run["world"],
                         "planner": run["planner"], "seed": run["seed"], "run": run,
                         "summary": summary, "progress": progress, "goals": goals,
                         "causes": causes, "crashed": crashed})
    return episodes


def num(e, *path):
    """summary.json value at path as float; NaN when missing or null (e.g. never reached)."""
    v = e["summary"]
    for k in path:
        if not isinstance(v, dict) or v.get(k) is None:
            return float("nan")
        v = v[k]
    return float(v)


def nanmedian(values):
    a = np.asarray([v for v in values if not math.isnan(v)], dtype=float)
    return float(np.median(a)) if len(a) else float("nan")


def known(values):
    """values without the NaNs (fields missing or null in a summary)."""
    return [v for v in values if not math.isnan(v)]


def paper_world(tag):
    t = tag.lower()
    if "corridor" in t:
        return "corridor"
    if "office" in t or "floorplan" in t:
        return "office"
    if "maze" in t:
        return "maze"
    return None


def mean_std(values):
    if not values:
        return None
    a = np.asarray(values, dtype=float)
    return float(a.mean()), float(a.std(ddof=1)) if len(a) > 1 else 0.0


def fmt(ms, digits=1):
    if ms is None:
        return "n/a"
    return f"{ms[0]:.{digits}f} ± {ms[1]:.{digits}f}"


def planner_order(planners):
    def key(p):
        return (0 if p == HIRE else 1 if is_ablation(p) else 2, p)
    return sorted(planners, key=key)


def first_reach(progress, coverage):
    """(time, trajectory length) at the first progress sample with coverage >= the given one;
    None when the run never reached it."""
    return next(((t, length) for t, c, length in progress if c >= coverage), None)


def resample(progress, grid):
    """Coverage on grid, holding the first value before and the last value after the run."""
    t = np.array([p[0] for p in progress])
    c = np.array([p[1] for p in progress])
    idx = np.searchsorted(t, grid, side="right") - 1
    return c[np.clip(idx, 0, len(c) - 1)]


def plot_world(root, tag, eps, step):
    runs = [e for e in eps if e["progress"]]
    if not runs:
        return None
    end = max(e["progress"][-1][0] for e in runs)
    grid = np.arange(0.0, end + step, step)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for planner in planner_order({e["planner"] for e in runs}):
        curves = np.array([resample(e["progress"], grid) for e in runs if e["planner"] == planner])
        mean = curves.mean(axis=0)
        std = curves.std(axis=0, ddof=1) if len(curves) > 1 else np.zeros_like(mean)
        line, = ax.plot(grid, 100 * mean, label=f"{planner} (n={len(curves)})")
        ax.fill_between(grid, 100 * np.clip(mean - std, 0, 1), 100 * np.clip(mean + std, 0, 1),
                        color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("coverage of reachable free volume (%)")
    ax.set_title(f"Exploration rate: {tag} (mean ± 1 std)")
    ax.set_ylim(0, 100)
    ax.set_xlim(0, grid[-1])
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    path = root / f"exploration_rate_{tag}.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def machine():
    model, cores = "unknown CPU", 0
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("processor"):
                cores += 1
            elif line.startswith("model name") and model == "unknown CPU":
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return f"{model}, {cores} logical cores, {platform.system()} {platform.release()}"


def db_check(root):
    db = root / "results.db"
    if not db.exists():
        return ["results.db: not built (ompl_benchmark_statistics missing or failed)."]
    con = sqlite3.connect(db)
    lines = []
    for name, runs in con.execute("SELECT e.name, COUNT(r.id) FROM experiments e "
                                  "LEFT JOIN runs r ON r.experimentid = e.id GROUP BY e.id"):
        lines.append(f"results.db: experiment `{name}` holds {runs} runs.")
    best = con.execute("SELECT p.name, b.avg_solved, b.avg_total_time FROM bestPlannerConfigs b "
                       "JOIN plannerConfigs p ON p.id = b.plannerid").fetchall()
    for name, solved, t in best:
        tt = "n/a" if t is None else f"{t:.1f} s"
        lines.append(f"bestPlannerConfigs: `{name}` solved {100 * solved:.0f} %, mean time {tt}.")
    con.close()
    return lines


def time_limited_notes(by_world, worlds):
    """Where most runs of some planner ended at the time limit their times are the limit, and
    time means do not rank the planners: say so, and rank by coverage at the end and by the time
    to 50 % and 90 % coverage instead."""
    out = []
    for w in worlds:
        stats = by_world[w]
        limited = {p: sum(1 for e in s["ok"] if not e["summary"]["completed"])
                   for p, s in stats.items()}
        if not any(2 * n > len(stats[p]["ok"]) for p, n in limited.items() if stats[p]["ok"]):
            continue
        parts = []
        for p, s in stats.items():
            part = f"{p} {limited[p]} of {len(s['ok'])} at the limit, coverage {fmt(s['coverage'], 3)}"
            for level in ("0.5", "0.9"):
                ts = [num(e, "time_to_coverage_s", level) for e in s["ok"]]
                hit = [t for t in ts if not math.isnan(t)]
                part += (f", {float(level):.0%} in {len(hit)} runs"
                         + (f" at {np.mean(hit):.0f} s" if hit else ""))
            parts.append(part)
        out.append(f"{w}: most runs of some planner ended at the time limit, so mean times there "
                   "are the limit, not a ranking; by coverage instead: " + "; ".join(parts) + ".")
    return out


def milestone_table(by_world, worlds):
    """Table II again under one stopping rule for every planner: the time and the trajectory
    length at which coverage first reached MILESTONE (from progress.csv). The planners end by
    different rules (HIRE: no view gains min_information_gain unknown voxels, which includes the
    faces of objects the camera has not yet seen; frontier and tour: no frontier cluster left;
    nbvp: best branch gain below its threshold), so "Expl. time" above compares rules as well as
    exploration; this table does not. Explored volume (known free and occupied voxels at the end,
    summary explored_volume_m3) shows how much of the surfaces each rule had mapped."""
    lines = [f"### Same stopping rule for every planner: {MILESTONE:.0%} coverage", "",
             "Expl. time above is when each planner's own completion rule fired (HIRE's counts "
             "unseen faces of objects, the frontier planners' only free-space frontiers), so it "
             f"compares rules as well as exploration. Here every planner stops at {MILESTONE:.0%} "
             "coverage: mean ± std over the runs that reached it, with the trajectory length flown "
             "by then. Explored volume: known voxels (free and occupied) at the end of the run.", "",
             f"| World | Planner | Reached {MILESTONE:.0%} | Time (s) | Traj. length (m) | "
             "Explored volume at the end (m³) |", "|---|---|---|---|---|---|"]
    for w in worlds:
        for p, s in by_world[w].items():
            m = s["milestone"]
            lines.append(f"| {w} | {p} | {m['runs']} of {s['n']} | {fmt(m['time'])} | "
                         f"{fmt(m['length'])} | {fmt(s['volume'])} |")
    return lines + [""]


def milestone_verdict(by_world, worlds, baselines):
    """The same comparison under one stopping rule (MILESTONE coverage), over the runs that
    reached it; a baseline none of whose runs reached it is not compared."""
    parts = []
    for w in worlds:
        stats = by_world[w]
        if HIRE not in stats or not stats[HIRE]["milestone"]["runs"]:
            parts.append(f"{w}: HIRE never reached it")
            continue
        for b in baselines:
            if b not in stats or not stats[b]["milestone"]["runs"]:
                continue
            for key, unit in (("time", "s"), ("length", "m")):
                h = stats[HIRE]["milestone"][key][0]
                o = stats[b]["milestone"][key][0]
                if not h < o:
                    parts.append(f"{w}: HIRE {key} {h:.1f} {unit} not below {b}'s {o:.1f} {unit}")
    return (f"At {MILESTONE:.0%} coverage (one stopping rule for every planner, means over the runs "
            "that reached it), HIRE's time and length are lower than every baseline's that reached "
            f"it: **{'no' if parts else 'yes'}**" + (": " + "; ".join(parts) if parts else "") + ".")


def verdict(by_world, worlds, solved_cov):
    """Plain statements: is HIRE's mean time and length below every baseline's everywhere?"""
    out = []
    all_planners = {p for w in worlds for p in by_world[w]}
    baselines = sorted(p for p in all_planners - {HIRE} if not is_ablation(p))
    if HIRE not in all_planners:
        return ["HIRE (`hire`) is not in this sweep: no comparison."]
    if not baselines:
        out.append("No baseline planner (e.g. nbvp, frontier, tour) is in this sweep, so whether "
                   "HIRE beats every baseline **cannot be decided from these runs**.")
    ok_all, notes = True, []
    for w in worlds:
        stats = by_world[w]
        if HIRE not in stats:
            ok_all = False
            notes.append(f"{w}: no HIRE runs")
            continue
        for b in baselines:
            if b not in stats:
                ok_all = False
                notes.append(f"{w}: no {b} runs")
                continue
            for key, unit in (("time", "s"), ("length", "m")):
                h, o = stats[HIRE][key], stats[b][key]
                if h is None or o is None:
                    ok_all = False
                    continue
                if not h[0] < o[0]:
                    ok_all = False
                    notes.append(f"{w}: HIRE mean {key} {h[0]:.1f} {unit} is not below "
                                 f"{b}'s {o[0]:.1f} {unit}")
    crashes = [f"{w} {p}: {s['crashed']} of {s['n']}" for w in worlds
               for p, s in by_world[w].items() if s["crashed"]]
    out.append("Means are over the runs that did not crash; runs stopped by the time limit count "
               "with the limit. Crashed runs: " + ("; ".join(crashes) if crashes else "none") + ".")
    if baselines:
        out.append("HIRE's mean exploration time and trajectory length are lower than every "
                   f"baseline's ({', '.join(baselines)}) on every world: "
                   f"**{'yes' if ok_all else 'no'}**." + ("" if not notes else " " + "; ".join(notes) + "."))
        mazes = [w for w in worlds if paper_world(w) == "maze"]
        if not mazes:
            out.append("No maze world in this sweep: the >= 20 % margin on the maze is not tested.")
        for w in mazes:
            stats = by_world[w]
            for key in ("time", "length"):
                vals = [(stats[b][key][0], b) for b in baselines if b in stats and stats[b][key]]
                if HIRE not in stats or not stats[HIRE][key] or not vals:
                    out.append(f"{w}: the maze margin on {key} cannot be computed.")
                    continue
                best, name = min(vals)
                gain = 1 - stats[HIRE][key][0] / best
                # A baseline that stops early (declares completion with most of the world
                # unexplored) is "best" by time and length without exploring better: say so.
                cov = stats[name]["coverage"]
                caveat = ""
                if cov and cov[0] < solved_cov:
                    caveat = (f" ({name}'s mean coverage is {cov[0]:.3f}, below {solved_cov:.2f}: "
                              "it stops sooner, it does not explore faster)")
                out.append(f"{w}: HIRE's mean {key} is {100 * abs(gain):.1f} % "
                           f"{'below' if gain >= 0 else 'above'} the best baseline ({name}){caveat}; "
                           f">= 20 %: **{'yes' if gain >= MAZE_MARGIN else 'no'}**.")
        out.append(milestone_verdict(by_world, worlds, baselines))
    out += time_limited_notes(by_world, worlds)
    for a in sorted(p for p in all_planners if is_ablation(p)):
        parts = []
        for w in worlds:
            s = by_world[w]
            if HIRE in s and a in s and s[HIRE]["time"] and s[a]["time"]:
                parts.append(f"{w}: time {s[HIRE]['time'][0]:.1f} vs {s[a]['time'][0]:.1f} s, "
                             f"length {s[HIRE]['length'][0]:.1f} vs {s[a]['length'][0]:.1f} m")
        out.append(f"Ablation `{a}` ({ablation_meaning(a)}), HIRE vs ablation "
                   "means: " + ("; ".join(parts) if parts else "no common world") + ".")
    return out


def judged_coverage(summary):
    """The coverage a run is judged on: of what the robot can reach and see, where recorded."""
    return summary.get("coverage_viewable", summary["coverage"])


def report(root, episodes, solved_cov, plots):
    worlds = sorted({e["tag"] for e in episodes})
    by_world, lines = {}, []
    first = episodes[0]["run"]["settings"]
    jobs = sorted({e["run"].get("parallel_jobs") for e in episodes if "parallel_jobs" in e["run"]})
    jobs = ", ".join(map(str, jobs)) or "not recorded"
    loads = [e["run"]["load_average_at_start"] for e in episodes
             if e["run"].get("load_average_at_start", -1) >= 0]
    load = f"{min(loads):.1f} to {max(loads):.1f}" if loads else "not recorded"
    hosts = sorted({f'{e["run"].get("host", "?")}: {e["run"].get("cpu", "?")}' for e in episodes})
    hits = [e for e in episodes if e["summary"] and e["summary"].get("budget_hits", 0) > 0]
    budget_note = ("no episode hit a budget, so every run repeats with its seed" if not hits else
                   f"{len(hits)} of {len(episodes)} episodes hit one (" +
                   ", ".join(f'{e["tag"]}/{e["planner"]}/seed {e["seed"]}' for e in hits) + ")")
    lines += ["# HIRE exploration benchmark", "",
              f"Machine running this report: {machine()}.  ",
              "Episodes ran on: " + "; ".join(hosts) + ".  ",
              f"Settings: simulated time limit {first['time_limit_s']} s per episode, planner "
              "budget per iteration " + (f"{first['planner_budget_s']} s" if first['planner_budget_s']
                                         else "hire_explore's default") + ". "
              f"A run is solved when the planner declared exploration complete and coverage "
              f">= {solved_cov}. Times are simulated mission seconds; the simulator does not "
              "wait for the planner, whose wall-clock cost is Table III.", "",
              "Reproducibility: the simulated mission does not depend on wall time; the planner's "
              "and the optimiser's wall-clock budgets are only safety nets, and an episode that "
              "hit one (summary budget_hits > 0) depends on the machine's load: "
              f"{budget_note}. "
              f"Parallel episodes: {jobs}; 1-min load average at episode start: {load}.", ""]
    for w in worlds:
        eps = [e for e in episodes if e["tag"] == w]
        by_world[w] = {}
        for p in planner_order({e["planner"] for e in eps}):
            mine = [e for e in eps if e["planner"] == p]
            ok = [e for e in mine if not e["crashed"]]
            solved = [e for e in ok
                      if e["summary"]["completed"] and judged_coverage(e["summary"]) >= solved_cov]
            by_world[w][p] = {
                "n": len(mine), "ok": ok, "solved": solved, "crashed": len(mine) - len(ok),
                "length": mean_std([e["summary"]["trajectory_length_m"] for e in ok]),
                "time": mean_std([e["summary"]["exploration_time_s"] for e in ok]),
                "coverage": mean_std([e["summary"]["coverage"] for e in ok]),
                "slength": mean_std([e["summary"]["trajectory_length_m"] for e in solved]),
                "stime": mean_std([e["summary"]["exploration_time_s"] for e in solved]),
                "t95": mean_std([num(e, "time_to_coverage_s", "0.95") for e in ok
                                 if not math.isnan(num(e, "time_to_coverage_s", "0.95"))]),
                "volume": mean_std([num(e, "explored_volume_m3") for e in ok]),
                "reference": mean_std(known([num(e, "reference_length_m") for e in ok])),
                "efficiency": mean_std(known([num(e, "efficiency") for e in solved])),
            }
            reached = [r for r in (first_reach(e["progress"], MILESTONE) for e in ok) if r]
            by_world[w][p]["milestone"] = {"runs": len(reached),
                                           "time": mean_std([t for t, _ in reached]),
                                           "length": mean_std([length for _, length in reached])}
    lines += ["## Table II: trajectory length and exploration time (mean ± std)", "",
              "Expl. time is the simulated time at which the planner declared exploration "
              "complete, or the time limit; means over all runs that did not crash, then over "
              "solved runs only. The last column is the mean over runs that reached 95 % coverage "
              "of the time they did (the exploration-rate view of Fig. 5). Reference is the "
              "known-map reference tour (summary `reference_length_m`: views that see 95 % of the "
              "viewable space and a short tour through them, computed from the ground truth; an "
              "approximation, not a bound, docs/benchmarks.md); efficiency is trajectory length "
              "over it (summary `efficiency`; 1 = as long as the reference, more is longer), mean "
              "over solved runs.", "",
              "| World | Planner | Runs | Traj. length (m) | Expl. time (s) | Solved | "
              "Length, solved (m) | Time, solved (s) | Time to 95 % coverage (s) | "
              "Reference (m) | Efficiency, solved |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for w in worlds:
        for p, s in by_world[w].items():
            lines.append(f"| {w} | {p} | {len(s['ok'])} of {s['n']} | {fmt(s['length'])} | "
                         f"{fmt(s['time'])} | {len(s['solved'])} | {fmt(s['slength'])} | "
                         f"{fmt(s['stime'])} | {fmt(s['t95'])} | {fmt(s['reference'])} | "
                         f"{fmt(s['efficiency'], 2)} |")
        pw = paper_world(w)
        if pw:
            for name, (length, time) in PAPER_TABLE2[pw].items():
                lines.append(f"| {w} (paper: {pw}) | {name} (paper, Gazebo) | 10 | {fmt(length)} | "
                             f"{fmt(time)} | | | | | | |")
    lines += ["", "Paper rows are Table II of the paper (their Gazebo worlds, 10 runs each); our "
              "worlds are this project's, comparable in kind and scale, not identical geometry.", ""]
    lines += milestone_table(by_world, worlds)
    lines += ["## Table III: planner component time (ms, median over runs of per-run medians)", "",
              "Wall-clock on the machine above (the paper's numbers: NVIDIA Orin NX). Sum = sum of "
              "the component medians, as the paper's total row.", "",
              "| World | Planner | " + " | ".join(COMPONENT_NAMES[c] for c in COMPONENTS) +
              " | Sum | Iteration median |", "|---" * (len(COMPONENTS) + 4) + "|"]
    for w in worlds:
        for p, s in by_world[w].items():
            meds = [nanmedian([num(e, "component_time_ms", c) for e in s["ok"]])
                    for c in COMPONENTS]
            it = nanmedian([num(e, "planner_time_ms", "median") for e in s["ok"]])
            lines.append(f"| {w} | {p} | " + " | ".join(f"{m:.2f}" for m in meds) +
                         f" | {sum(meds):.2f} | {it:.2f} |")
    lines.append("| paper (Orin NX) | HIRE | " + " | ".join(f"{PAPER_TABLE3[c]:.2f}" for c in COMPONENTS)
                 + f" | {sum(PAPER_TABLE3.values()):.2f} | |")
    lines += ["", f"## Coverage >= {solved_cov}", "",
              "Judged, as the OMPL log's `solved`, on `coverage_viewable` (the free space the "
              "robot can reach and see) where the summaries have it, else on `coverage`; the mean "
              "is of `coverage` (all free voxels).", "",
              "| World | Planner | Coverage >= threshold | Mean coverage | Not reached (seed: why) |",
              "|---|---|---|---|---|"]
    for w in worlds:
        for p, s in by_world[w].items():
            eps = sorted((e for e in episodes if e["tag"] == w and e["planner"] == p),
                         key=lambda e: int(e["seed"]))
            reached, why = 0, []
            for e in eps:
                if e["crashed"]:
                    why.append(f"{e['seed']}: crashed ({e['run'].get('result', '?')})")
                    continue
                c = judged_coverage(e["summary"])
                if c >= solved_cov:
                    reached += 1
                elif e["summary"]["completed"]:
                    why.append(f"{e['seed']}: declared complete at {c:.3f}")
                else:
                    why.append(f"{e['seed']}: time limit at {c:.3f}{tail_note(e)}")
            lines.append(f"| {w} | {p} | {reached} of {len(eps)} | {fmt(s['coverage'], 3)} | "
                         f"{'; '.join(why) or '-'} |")
    lines += ["", "## Collisions", "",
              f"Dynamic contacts are robot-led when, in the {CLOSING_WINDOW:g} s before, the "
              "robot's horizontal velocity toward the person exceeded the person's toward the "
              "robot (person-led otherwise: a walker reaching a slower or hovering robot).", "",
              "| World | Planner | Static | Dynamic | Robot-led / person-led | Runs with any |",
              "|---|---|---|---|---|---|"]
    for w in worlds:
        for p, s in by_world[w].items():
            st = sum(int(e["summary"].get("collisions_static", 0)) for e in s["ok"])
            dy = sum(int(e["summary"].get("collisions_dynamic", 0)) for e in s["ok"])
            led = [e["causes"] for e in s["ok"] if e["causes"]]
            split = f"{sum(c[0] for c in led)} / {sum(c[1] for c in led)}" if dy else "-"
            anyc = sum(1 for e in s["ok"] if e["summary"].get("collisions_static", 0) +
                       e["summary"].get("collisions_dynamic", 0) > 0)
            lines.append(f"| {w} | {p} | {st} | {dy} | {split} | {anyc} of {len(s['ok'])} |")
    lines += ["", "## Verdict", ""] + ["- " + v for v in verdict(by_world, worlds, solved_cov)]
    lines += ["", "## Files", ""] + [f"- ![{p.stem}]({p.name})" for p in plots] + \
             ["- OMPL logs: " + ", ".join(f"`{w}.log`" for w in worlds) +
              "; database `results.db` (Planner Arena: plannerarena.org, or `ompl_benchmark_statistics`).", ""]
    lines += ["- " + l for l in db_check(root)] + [""]
    (root / "report.md").write_text("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", type=Path)
    ap.add_argument("--solved-coverage", type=float, default=0.95)
    ap.add_argument("--grid-step", type=float, default=1.0, help="resampling step (simulated s)")
    a = ap.parse_args()
    if not (0 <= a.solved_coverage <= 1) or not (a.grid_step > 0 and math.isfinite(a.grid_step)):
        sys.exit("plot_benchmark.py: --solved-coverage must be in [0, 1], --grid-step > 0")
    episodes = load_episodes(a.dir)
    if not episodes:
        sys.exit(f"plot_benchmark.py: no episodes under {a.dir}/episodes")
    plots = []
    for w in sorted({e["tag"] for e in episodes}):
        p = plot_world(a.dir, w, [e for e in episodes if e["tag"] == w], a.grid_step)
        if p:
            plots.append(p)
            print(f"wrote {p}")
    report(a.dir, episodes, a.solved_coverage, plots)
    print(f"wrote {a.dir / 'report.md'}")


if __name__ == "__main__":
    main()
