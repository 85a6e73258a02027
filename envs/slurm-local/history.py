"""The SLURM job history of Snakemake calls on the local cluster, checked against the workflow.

    /usr/bin/python3 envs/slurm-local/history.py --state DIR --configfile F [F ...] \\
        --log SNAKEMAKE.log [--log ...] [--warned TREE] [--timed-out TREE]

Reads, for every job the Snakemake logs say they submitted ("Job J has been submitted with SLURM
jobid N"), its rule, wildcards and the runtime it asked for (the rule's block printed before the
submission), its record in the jobcomp file (DIR/log/jobcomp.txt: the history without an
accounting database) and what slurmctld logged about it (DIR/log/slurmctld.log: the warning signal,
the time limit). Prints one line per job and checks:
  - only the simulation rules were submitted (SIMULATIONS of the Snakefile); the rest ran locally;
  - each job's time limit is the runtime its rule asked for, and that is what rules/cluster.py
    gives for the run and attempt under the configuration files given (in Snakemake's order);
  - every job finished COMPLETED at its first attempt, but the runs of the trees of --warned (an
    attempt stopped by the profile's --signal: FAILED after slurmctld's "warning signal") and
    --timed-out (an attempt cancelled at its time limit: TIMEOUT after "Time limit exhausted"),
    which must have such an attempt and end COMPLETED.
Exits 1 when a check fails.
"""
import argparse
import collections
import datetime
import pathlib
import re
import sys

import yaml

from rules import cluster, scales  # the repository root on PYTHONPATH (check.sh sets it)

ROOT = pathlib.Path(__file__).resolve().parents[2]

SIMULATIONS = {"run", "run_paper", "accuracy_warm", "accuracy_run"}  # as in the Snakefile
BLOCK = re.compile(r"^(local)?rule (\w+):$")
FIELD = re.compile(r"^    (\w+): (.*)$")
SUBMITTED = re.compile(r"^Job (\d+) has been submitted with SLURM jobid (\d+) \(log: (.*)\)")


def merged_config(files):
    """config/config.yaml updated by each file in turn, recursively (as snakemake.utils
    update_config does)."""

    def update(old, new):
        for k, v in new.items():
            if isinstance(v, dict):
                update(old.setdefault(k, {}), v)
            else:
                old[k] = v

    cfg = scales.load()
    for f in files:
        with open(f) as fh:
            update(cfg, yaml.safe_load(fh) or {})
    return cfg


def submissions(log):
    """(rule, fields of its block, SLURM job id, SLURM log) of each submission, in order; and the
    rules that ran locally."""
    blocks, out, local = {}, [], collections.Counter()
    rule = fields = None
    for line in pathlib.Path(log).read_text().splitlines():
        m = BLOCK.match(line)
        if m:
            rule, fields = m.group(2), {}
            if m.group(1):
                local[rule] += 1
            continue
        m = FIELD.match(line)
        if m and fields is not None:
            fields[m.group(1)] = m.group(2)
            if m.group(1) == "jobid":
                blocks[m.group(2)] = (rule, fields)
            continue
        m = SUBMITTED.match(line)
        if m:
            rule_j, fields_j = blocks[m.group(1)]
            out.append((rule_j, fields_j, m.group(2), m.group(3)))
    return out, local


def key_values(text):
    return dict(re.findall(r"(\w+)=(\S*)", text))


def jobcomp(state):
    path = pathlib.Path(state) / "log" / "jobcomp.txt"
    recs = {}
    if path.exists():
        for line in path.read_text().splitlines():
            kv = key_values(line)
            if "JobId" in kv:
                recs[kv["JobId"]] = dict(kv, line=line.strip())
    return recs


def ctld_lines(state, jobid):
    """What slurmctld logged about a job (its warning signal, time limit, end)."""
    path = pathlib.Path(state) / "log" / "slurmctld.log"
    pat = re.compile(rf"JobId={jobid}(\D|$)")
    keep = ("warning signal", "Time limit exhausted", "Allocate", "Started", "WEXITSTATUS")
    return [
        line
        for line in path.read_text().splitlines()
        if pat.search(line) and any(k in line for k in keep)
    ]


def seconds(a, b):
    def t(x):
        return datetime.datetime.strptime(x, "%Y-%m-%dT%H:%M:%S")

    return int((t(b) - t(a)).total_seconds())


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--state", required=True)
    ap.add_argument("--configfile", nargs="+", required=True)
    ap.add_argument("--log", action="append", required=True)
    ap.add_argument("--warned", action="append", default=[])
    ap.add_argument("--timed-out", action="append", default=[])
    a = ap.parse_args(argv[1:])

    cfg = merged_config(a.configfile)
    scales.use(cfg)
    recs = jobcomp(a.state)
    problems = []
    jobs = []  # (tree, run, seed, attempt, rule, asked, jobid, slurm log)
    for log in a.log:
        subs, local = submissions(log)
        per_rule = collections.Counter(s[0] for s in subs)
        print(
            f"{log}: {len(subs)} jobs submitted to SLURM "
            f"({', '.join(f'{n} {r}' for r, n in per_rule.items())}); "
            f"{sum(local.values())} jobs ran locally ({', '.join(sorted(local))})"
        )
        wrong = sorted({r for r, *_ in subs} - SIMULATIONS)
        if wrong:
            problems.append(f"{log}: rules other than the simulations were submitted: {wrong}")
        if set(local) & SIMULATIONS:
            problems.append(f"{log}: simulations ran locally: {sorted(set(local) & SIMULATIONS)}")
        attempts = collections.Counter()
        for rule, fields, jobid, slurm_log in subs:
            w = key_values(fields.get("wildcards", "").replace(",", " "))
            attempts[fields["jobid"]] += 1
            asked = int(key_values(fields.get("resources", "").replace(",", " "))["runtime"])
            jobs.append(
                (
                    w["tree"],
                    w["run"],
                    w["seed"],
                    attempts[fields["jobid"]],
                    rule,
                    asked,
                    jobid,
                    slurm_log,
                )
            )

    print(
        f"{'job':>4}  {'rule':<4} {'run':<46} {'try':>3}  {'limit (asked, cost model)':<26} "
        f"{'state':<10} {'start':<8} {'end':<8} {'took':>6}"
    )
    by_run = collections.defaultdict(list)
    for tree, run, seed, attempt, rule, asked, jobid, slurm_log in jobs:
        expected = cluster.runtime(cfg, run, tree, seed, attempt)
        r = recs.get(jobid)
        if r is None:
            problems.append(f"job {jobid} ({tree}/{run}_s{seed}) has no record in the jobcomp file")
            continue
        took = seconds(r["StartTime"], r["EndTime"])
        limit = int(r["TimeLimit"])
        print(
            f"{jobid:>4}  {rule:<4} {tree + '/' + run + '_s' + seed:<46} {attempt:>3}  "
            f"{f'{limit} min ({asked}, {expected})':<26} {r['JobState']:<10} "
            f"{r['StartTime'][11:]:<8} {r['EndTime'][11:]:<8} {took:>4} s"
        )
        if not limit == asked == expected:
            problems.append(
                f"job {jobid}: time limit {limit} min, asked {asked}, cost model "
                f"(rules/cluster.py) {expected}"
            )
        by_run[(tree, run, seed)].append((attempt, jobid, r, slurm_log))

    for (tree, run, seed), tries in sorted(by_run.items()):
        name = f"{tree}/{run}_s{seed}"
        *before, (_, last_id, last, _) = sorted(tries)
        if last["JobState"] != "COMPLETED":
            problems.append(f"{name}: its last attempt (job {last_id}) ended {last['JobState']}")
        if tree not in a.warned + a.timed_out:
            if before:
                problems.append(f"{name}: {len(tries)} attempts, expected one")
            continue
        print(f"\n{name}: {len(tries)} attempts")
        for attempt, jobid, r, slurm_log in sorted(tries):
            print(
                f"  attempt {attempt}, job {jobid}: {r['JobState']}, time limit "
                f"{r['TimeLimit']} min, {r['StartTime'][11:]} to {r['EndTime'][11:]}, "
                f"ExitCode {r['ExitCode']}"
            )
            print(f"    jobcomp.txt {r['line']}")
            for line in ctld_lines(a.state, jobid):
                print(f"    slurmctld.log {line}")
            log = ROOT / slurm_log
            if log.exists():
                for line in log.read_text().splitlines():
                    if "CANCELLED AT" in line:
                        print(f"    {slurm_log}: {line}")
        want, mark = (
            ("FAILED", "warning signal")
            if tree in a.warned
            else ("TIMEOUT", "Time limit exhausted")
        )
        stopped = [
            j
            for _, j, r, _ in before
            if r["JobState"] == want and any(mark in line for line in ctld_lines(a.state, j))
        ]
        if not stopped:
            problems.append(
                f"{name}: no attempt ended {want} after slurmctld's '{mark}' (the run "
                "finished before its time limit: is the machine faster than the run "
                "is long?)"
            )
        others = [j for _, j, r, _ in before if r["JobState"] not in ("FAILED", "TIMEOUT")]
        if others:
            problems.append(f"{name}: attempts before the last ended otherwise: {others}")

    print()
    for p in problems:
        print(f"history.py: {p}")
    print("history.py: " + ("FAILED" if problems else "all checks passed"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
