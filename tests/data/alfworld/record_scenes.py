#!/usr/bin/env python
"""Record reference traces for our own scene files (envs/alfworld/scenes/*.pddl: an ALFRED-style
problem whose '; task:' header line gives the task sentence) with the real ALFWorld engine, in
the traces.jsonl format of the oracle's make_cases.py: policy, seeded random walk and
explore-then-solve, for both grammars.

    ORACLE/venv/bin/python record_scenes.py ORACLE_DIR OUT scene.pddl [...]

The scene files are copied to OUT/scenes/; cases go to OUT/scene_traces.jsonl.
"""
import json
import os
import re
import shutil
import sys
import zlib

ORACLE, OUT, PATHS = sys.argv[1], sys.argv[2], sys.argv[3:]
sys.argv = sys.argv[:1]
sys.path.insert(0, ORACLE)
import make_cases as mc  # noqa: E402
from play import LOGIC, load_game_data  # noqa: E402

os.makedirs(os.path.join(OUT, "scenes"), exist_ok=True)
cases = []
for path in PATHS:
    name = os.path.splitext(os.path.basename(path))[0]
    text = open(path).read()
    task = re.search(r"^; task: (.*)$", text, re.M).group(1)
    task_type = re.search(r"^; task_type: (.*)$", text, re.M).group(1)
    shutil.copy(path, os.path.join(OUT, "scenes", name + ".pddl"))
    for grammar in ["0.4.2", "0.3.5"]:
        dom, gra = LOGIC[grammar]
        game, _ = load_game_data(path, task=task, domain=dom, grammar=gra)
        seed = zlib.crc32(name.encode()) & 0x7FFFFFFF
        seqs = [("policy",) + mc.gen_policy(game), ("random_walk",) + mc.gen_random(game, grammar, seed, 40),
                ("explore_then_solve",) + mc.gen_explore(game)]
        for kind, cmds, kinds, gen_obs in seqs:
            init, steps = mc.replay(game, cmds)
            assert [s["observation"] for s in steps] == gen_obs
            obs0 = init["observation"]
            cases.append({
                "case_id": "%s/%s/%s" % (name, grammar, kind), "scenario": name, "grammar": grammar,
                "task_type": task_type, "sequence": kind, "seed": seed if kind == "random_walk" else None,
                "game_file": "scenes/%s.pddl" % name, "goal": task,
                "initial_observation": obs0, "header": mc.HEADER,
                "initial_observation_without_header": obs0[len(mc.HEADER):].lstrip("\n"),
                "initial_admissible_commands": init["admissible_commands"], "initial_won": init["won"],
                "steps": steps, "step_kinds": kinds, "final_won": steps[-1]["won"] if steps else init["won"],
            })
        print(name, grammar, flush=True)
cases.sort(key=lambda c: c["case_id"])
with open(os.path.join(OUT, "scene_traces.jsonl"), "w") as f:
    for c in cases:
        f.write(json.dumps(c, ensure_ascii=False) + "\n")
print("%d scene cases" % len(cases))
