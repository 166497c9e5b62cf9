#!/usr/bin/env python3
"""Checks learnact against a planning benchmark suite laid out like Fast Downward's
(aibasel/downward-benchmarks): one folder per domain, each with `domain.pddl` (or a domain file
per problem: `p01-domain.pddl`, `domain_p01.pddl`, `domain-p01.pddl`) and its problems.

For the first problem of every domain folder (by name) it
  1. loads the problem with `learnact play --domain D --problem P` (no actions),
  2. asks Fast Downward for a plan (`--alias lama-first`, a time limit per problem),
  3. replays that plan with `learnact play --domain D --problem P --plan sas_plan`,
and prints a Markdown table (loads / plan found / replays to goal / reason) and the share of
classical domains that load and replay. Domains that need durative actions or numeric fluents
beyond `total-cost` are listed but not counted as classical.

Usage:
  scripts/fd-suite-check.py SUITE_DIR [--learnact BIN] [--fast-downward PATH] [--time-limit S]

Fast Downward comes from the `up-fast-downward` wheel (which bundles the planner):
  python3 -m venv /work/fd-venv && /work/fd-venv/bin/pip install up-fast-downward
  scripts/fd-suite-check.py /work/fd-suite --python /work/fd-venv/bin/python
It needs only the standard library; --fast-downward defaults to the wheel's driver found next
to the given --python.
"""

import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

NOT_CLASSICAL = [":durative-actions", ":duration-inequalities", ":continuous-effects", ":timed-initial-literals", ":time"]


def domain_file(folder, problem):
    stem = problem[: -len(".pddl")]
    for name in (f"{stem}-domain.pddl", f"domain_{stem}.pddl", f"domain-{stem}.pddl", "domain.pddl"):
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    return None


def non_classical(domain_text):
    """Why a domain is outside classical planning with action costs, or None."""
    text = re.sub(r";[^\n]*", "", domain_text).lower()
    for req in NOT_CLASSICAL:
        if re.search(re.escape(req) + r"\b", text):
            return f"needs {req}"
    if ":numeric-fluents" in text or re.search(r":fluents\b", text):
        return "needs numeric fluents"
    # Action costs allow static functions inside (increase (total-cost) ...); anything that
    # changes or compares another function is a numeric fluent.
    for op, fn in re.findall(r"\((increase|decrease|assign|scale-up|scale-down)\s*\(\s*([^\s()]+)", text):
        if fn != "total-cost":
            return f"needs numeric fluents ({op} {fn})"
    if re.search(r"\((<|>|<=|>=)\s", text) or re.search(r"\(=\s*\(", text):
        return "needs numeric fluents (a comparison)"
    return None


def first_line(text):
    for line in text.splitlines():
        if line.strip():
            return line.strip()[:200]
    return ""


def run(cmd, timeout, stdin=b""):
    try:
        p = subprocess.run(cmd, input=stdin, capture_output=True, timeout=timeout)
        return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {timeout} s"


def check(folder, learnact, python, fast_downward, limit):
    name = os.path.basename(folder.rstrip("/"))
    problems = sorted(f for f in os.listdir(folder) if f.endswith(".pddl") and "domain" not in f)
    row = {"domain": name, "problem": "", "classical": True, "loads": False, "plan": False, "replays": False, "reason": ""}
    if not problems:
        row["reason"] = "no problem file"
        return row
    problem = problems[0]
    row["problem"] = problem
    domain = domain_file(folder, problem)
    if domain is None:
        row["reason"] = "no domain file"
        return row
    problem = os.path.join(folder, problem)
    with open(domain, encoding="utf-8", errors="replace") as f:
        why = non_classical(f.read())
    if why:
        row["classical"] = False
        row["reason"] = why
    code, out, err = run([learnact, "play", "--domain", domain, "--problem", problem, "--json"], 120)
    if code != 0:
        row["reason"] = row["reason"] or first_line(err) or f"exit {code}"
        return row
    row["loads"] = True
    with tempfile.TemporaryDirectory() as tmp:
        plan = os.path.join(tmp, "sas_plan")
        cmd = [python, fast_downward, "--plan-file", plan, "--search-time-limit", f"{limit}s", "--alias", "lama-first", domain, problem]
        code, out, err = subprocess_in(tmp, cmd, limit + 60)
        if not os.path.exists(plan):
            row["reason"] = row["reason"] or f"Fast Downward found no plan (exit {code}): {first_line(err) or last_line(out)}"
            return row
        row["plan"] = True
        code, out, err = run([learnact, "play", "--domain", domain, "--problem", problem, "--plan", plan], 300)
        steps = sum(1 for l in open(plan) if l.strip().startswith("("))
        planner_cost = re.search(r";\s*cost\s*=\s*(\d+)", open(plan).read())
        if code == 0:
            last = json.loads(out.strip().splitlines()[-1])
            cost = f", cost {last['cost']}" if "cost" in last else ""
            # A domain with action costs must add up to the cost the planner reports.
            if "cost" in last and planner_cost and int(planner_cost.group(1)) != last["cost"]:
                row["reason"] = f"replays, but costs {last['cost']} where Fast Downward says {planner_cost.group(1)}"
            else:
                row["replays"] = True
                row["reason"] = row["reason"] or f"{steps} steps{cost}"
        else:
            row["reason"] = row["reason"] or first_line(err) or f"exit {code}"
    return row


def subprocess_in(cwd, cmd, timeout):
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=timeout)
        return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {timeout} s"


def last_line(text):
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[-1].strip()[:200] if lines else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", help="folder with one folder per domain")
    ap.add_argument("--learnact", default=shutil.which("learnact") or "target/debug/learnact")
    ap.add_argument("--python", default=sys.executable, help="the Python that has up-fast-downward")
    ap.add_argument("--fast-downward", help="path of fast-downward.py (default: the up-fast-downward wheel's)")
    ap.add_argument("--time-limit", type=int, default=60, help="seconds of search per problem")
    args = ap.parse_args()
    fd = args.fast_downward
    if fd is None:
        venv = os.path.dirname(os.path.dirname(os.path.abspath(args.python)))
        found = glob.glob(os.path.join(venv, "lib", "python3*", "site-packages", "up_fast_downward", "downward", "fast-downward.py"))
        if not found:
            sys.exit("no fast-downward.py next to --python; install up-fast-downward there or give --fast-downward")
        fd = found[0]
    folders = sorted(p for p in glob.glob(os.path.join(args.suite, "*")) if os.path.isdir(p))
    rows = []
    for folder in folders:
        row = check(folder, os.path.abspath(args.learnact), args.python, fd, args.time_limit)
        rows.append(row)
        print(f"{row['domain']}: loads={row['loads']} plan={row['plan']} replays={row['replays']} {row['reason']}", file=sys.stderr)
    yes = lambda b: "yes" if b else "no"
    print("| domain | problem | loads | plan found | replays to goal | reason |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['domain']}{'' if r['classical'] else ' (not classical)'} | {r['problem']} | {yes(r['loads'])} | {yes(r['plan'])} | {yes(r['replays'])} | {r['reason'].replace('|', '/')} |")
    classical = [r for r in rows if r["classical"]]
    judged = [r for r in classical if r["plan"] or not r["loads"]]
    loads = sum(r["loads"] for r in classical)
    replays = sum(r["replays"] for r in classical)
    pct = lambda n, d: f"{100.0 * n / d:.0f}%" if d else "n/a"
    print()
    print(f"{len(rows)} domains, {len(classical)} classical; {loads} of {len(classical)} load ({pct(loads, len(classical))}); "
          f"{replays} of {len(judged)} with a plan from Fast Downward (or refused) replay it to the goal ({pct(replays, len(judged))}).")


if __name__ == "__main__":
    main()
