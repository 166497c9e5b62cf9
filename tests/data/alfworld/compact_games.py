#!/usr/bin/env python3
"""Rewrite recorded cases to point at compact scene files instead of full game.tw-pddl files
(each of which repeats the 30 kB domain and grammar): OUT/<dir>/<scenario>.pddl is the game's
PDDL problem with a '; task:' header line, which learnact's loader reads for either grammar.

    python3 compact_games.py IN_TRACES SRC_DIR OUT_TRACES OUT_DIR SUBDIR
"""
import json
import os
import re
import sys

src_traces, src_dir, out_traces, out_dir, sub = sys.argv[1:6]
os.makedirs(os.path.join(out_dir, sub), exist_ok=True)
with open(out_traces, "w") as out:
    for line in open(src_traces):
        case = json.loads(line)
        game = json.load(open(os.path.join(src_dir, case["game_file"])))
        task = re.search(r"Your task is to: (.*?)\.\"", game["grammar"]).group(1)
        rel = "%s/%s.pddl" % (sub, case["scenario"])
        text = "; task: %s\n%s" % (task, game["pddl_problem"])
        path = os.path.join(out_dir, rel)
        if os.path.exists(path):
            assert open(path).read() == text, path
        else:
            open(path, "w").write(text)
        case["game_file"] = rel
        out.write(json.dumps(case, ensure_ascii=False) + "\n")
