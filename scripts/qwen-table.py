#!/usr/bin/env python3
"""The table of scripts/qwen-measure.sh: one line per environment and row, over its seeds.

    python3 scripts/qwen-table.py docs/measurements/qwen > docs/measurements/qwen/table.md

Reads each run directory's results.json, run.toml and events.jsonl (nothing is taken from the
script's own output), and writes Markdown: success (episodes solved / episodes), progress, step
accuracy, learned calls / actions of the test episodes, model calls, prompt and completion
tokens as the run counted them, and wall time (first to last event). A row with a seed missing
says which.
"""

import json
import re
import sys
import tomllib
from datetime import datetime
from pathlib import Path

ROW_ORDER = [
    "act", "act-guard", "act-grammar", "act-valid", "act-help", "act-goal", "act-goalguard", "act-held",
    "react", "react-help",
    "learnact", "learnact-help", "learnact-goal", "learnact-held",
    "reviewed", "reviewed-guard", "reviewed-grammar", "reviewed-valid", "reviewed-help", "reviewed-goal",
    "reviewed-goalguard", "reviewed-held",
]
BASIC = {
    "blockworld": {"Pickup", "Putdown", "Stack", "Unstack"},
    "gripper": {"move", "pick", "drop"},
    "tyreworld": {"open", "close", "fetch", "put_away", "loosen", "tighten", "jack_up", "jack_down",
                  "undo", "do_up", "remove_wheel", "put_on_wheel", "inflate"},
}


def event_of(line):
    record = json.loads(line)
    return record.get("event", record), record


def stamp(record):
    if "time_ms" in record:
        return datetime.fromtimestamp(record["time_ms"] / 1000)
    for key in ("time", "ts", "at"):
        if key in record:
            try:
                return datetime.fromisoformat(str(record[key]).replace("Z", "+00:00"))
            except ValueError:
                return None
    return None


def read_run(run_dir, env):
    results = json.loads((run_dir / "results.json").read_text())
    settings = tomllib.loads((run_dir / "run.toml").read_text()) if (run_dir / "run.toml").exists() else {}
    test_episodes, learned, actions, calls, prompt, completion = set(), 0, 0, 0, 0, 0
    first = last = None
    events = run_dir / "events.jsonl"
    for line in events.read_text().splitlines() if events.exists() else []:
        if not line.strip():
            continue
        event, record = event_of(line)
        when = stamp(record)
        if when is not None:
            first = first or when
            last = when
        kind = event.get("type")
        if kind == "episode_started" and event.get("stage") == "test":
            test_episodes.add(event["episode"])
        elif kind == "episode_step" and event.get("episode") in test_episodes:
            actions += 1
            name = re.match(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*\(", event.get("action") or "")
            if name and name.group(1) not in BASIC.get(env, set()) and event.get("substeps"):
                learned += 1
        elif kind == "model_call_finished" and not event.get("cached"):
            calls += 1
            prompt += event.get("prompt_tokens", 0)
            completion += event.get("completion_tokens", 0)
    wall = (last - first).total_seconds() if first and last else None
    return {
        "episodes": len(results["problems"]),
        "solved": sum(1 for p in results["problems"] if p["success"]),
        "progress": results["progress_rate"],
        "step_accuracy": results["step_accuracy"],
        "learned": learned,
        "actions": actions,
        "calls": calls,
        "prompt": prompt,
        "completion": completion,
        "wall": wall,
        "help": {k: settings.get(k) for k in ("repeat_guard", "action_grammar", "valid_actions")},
    }


def minutes(seconds):
    if seconds is None:
        return "?"
    return f"{int(seconds // 60)} min {int(seconds % 60)} s"


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/measurements/qwen")
    print("| env | row | seeds | success | progress | step accuracy | learned calls / actions | model calls | prompt / completion tokens | wall time |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for env_dir in sorted(p for p in root.iterdir() if p.is_dir() and p.name != "configs"):
        runs = {}
        for run in sorted(env_dir.iterdir()):
            m = re.fullmatch(r"(.+)-s(\d+)", run.name)
            if m and (run / "results.json").exists():
                runs.setdefault(m.group(1), []).append((int(m.group(2)), read_run(run, env_dir.name)))
        for row in sorted(runs, key=lambda r: (ROW_ORDER.index(r) if r in ROW_ORDER else 99, r)):
            got = runs[row]
            seeds = ",".join(str(s) for s, _ in got)
            n = sum(r["episodes"] for _, r in got)
            solved = sum(r["solved"] for _, r in got)
            mean = lambda key: sum(r[key] * r["episodes"] for _, r in got) / max(n, 1)
            total = lambda key: sum(r[key] for _, r in got)
            wall = sum(r["wall"] or 0 for _, r in got) if all(r["wall"] is not None for _, r in got) else None
            print(
                f"| {env_dir.name} | `{row}` | {seeds} | {solved}/{n} ({100 * solved / max(n, 1):.0f}%) | {100 * mean('progress'):.0f}% "
                f"| {100 * mean('step_accuracy'):.1f}% | {total('learned')} / {total('actions')} | {total('calls')} "
                f"| {total('prompt'):,} / {total('completion'):,} | {minutes(wall)} |"
            )


if __name__ == "__main__":
    main()
