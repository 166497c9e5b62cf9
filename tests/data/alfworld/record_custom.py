#!/usr/bin/env python
"""Record hand-written command sequences with the real ALFWorld engine, in the traces.jsonl format
of the oracle's make_cases.py (one case per scenario, grammar and sequence).

    ORACLE/venv/bin/python record_custom.py ORACLE_DIR OUT scenario.json [...]

A scenario may carry "sequences": {"<name>": [command, ...]}. A command "@put OBJ|RECEP" becomes
"put OBJ in/on RECEP" (0.3.5) or "move OBJ to RECEP" (0.4.2). Games are written with the oracle's
alfw_build.py to OUT/games/<scenario>/<grammar>/ and cases appended to OUT/custom_traces.jsonl.
"""
import json
import os
import re
import sys

ORACLE, OUT, PATHS = sys.argv[1], sys.argv[2], sys.argv[3:]
sys.argv = sys.argv[:1]
sys.path.insert(0, ORACLE)
import alfw_build  # noqa: E402
from play import make_env, state_record  # noqa: E402

HEADER = "-= Welcome to TextWorld, ALFRED! =-"


def expand(cmd, grammar):
    if cmd.startswith("@put "):
        o, r = cmd[5:].split("|")
        return ("put %s in/on %s" if grammar == "0.3.5" else "move %s to %s") % (o, r)
    return cmd


cases = []
for path in PATHS:
    spec = json.load(open(path))
    name = spec.get("name") or os.path.splitext(os.path.basename(path))[0]
    for grammar in spec.get("grammars", ["0.4.2", "0.3.5"]):
        rel = "games/%s/%s/game.tw-pddl" % (name, grammar)
        gp = alfw_build.write_game(spec, os.path.join(OUT, "games", name, grammar), logic=grammar)
        game = json.load(open(gp))
        for seq_name, cmds in sorted(spec.get("sequences", {}).items()):
            cmds = [expand(c, grammar) for c in cmds]
            env = make_env()
            env.load(game)
            st = env.reset()
            init = state_record(0, None, st)
            steps = []
            for c in cmds:
                st, _, _ = env.step(c)
                r = state_record(0, c, st)
                steps.append({"command": c, "observation": r["observation"],
                              "admissible_commands": r["admissible_commands"], "won": r["won"]})
            obs0 = init["observation"]
            m = re.search(r"Your task is to: (.*?)\.?$", obs0)
            cases.append({
                "case_id": "%s/%s/custom_%s" % (name, grammar, seq_name),
                "scenario": name, "grammar": grammar, "task_type": spec["task"]["type"],
                "sequence": "custom_" + seq_name, "seed": None, "game_file": rel,
                "goal": m.group(1) if m else None,
                "initial_observation": obs0,
                "header": HEADER if obs0.startswith(HEADER) else None,
                "initial_observation_without_header": obs0[len(HEADER):].lstrip("\n") if obs0.startswith(HEADER) else obs0,
                "initial_admissible_commands": init["admissible_commands"], "initial_won": init["won"],
                "steps": steps, "step_kinds": ["custom"] * len(steps),
                "final_won": steps[-1]["won"] if steps else init["won"],
                "n_receptacles": len(spec["receptacles"]), "n_objects": len(spec["objects"]),
            })
cases.sort(key=lambda c: c["case_id"])
with open(os.path.join(OUT, "custom_traces.jsonl"), "w") as f:
    for c in cases:
        f.write(json.dumps(c, ensure_ascii=False) + "\n")
print("%d custom cases" % len(cases))
