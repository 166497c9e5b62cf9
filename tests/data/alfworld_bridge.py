#!/usr/bin/env python3
"""The real ALFWorld engine as a learnact external environment (docs/external-env.md).

    ORACLE/venv/bin/python alfworld_bridge.py ORACLE_DIR GAME [--logic 0.3.5|0.4.2]

ORACLE_DIR is ../shared/tools/alfworld-oracle (its play.py builds the engine exactly as
ALFWorld does); GAME a game.tw-pddl, a folder, or a scene .pddl with a '; task:' line.
Basic actions are LearnAct's Python calls; any other line is sent to the engine as a command.
"""
import json
import re
import sys

ORACLE, GAME = sys.argv[1], sys.argv[2]
LOGIC = sys.argv[sys.argv.index("--logic") + 1] if "--logic" in sys.argv else None
sys.argv = sys.argv[:1]  # fast_downward overwrites argv on load
sys.path.insert(0, ORACLE)
from play import LOGIC as FILES, load_game_data, make_env, swap_logic  # noqa: E402

HEADER = "-= Welcome to TextWorld, ALFRED! =-"
TEMPLATES = {"goto": "go to {}", "take": "take {} from {}", "open": "open {}", "close": "close {}",
             "heat": "heat {} with {}", "cool": "cool {} with {}", "clean": "clean {} with {}", "use": "use {}",
             "examine": "examine {}", "inventory": "inventory", "look": "look", "toggle": "toggle {}"}
PARAMS = {"goto": ["recep"], "take": ["obj", "recep"], "put": ["obj", "recep"], "open": ["recep"], "close": ["recep"],
          "heat": ["obj", "recep"], "cool": ["obj", "recep"], "clean": ["obj", "recep"], "use": ["obj"],
          "examine": ["obj_or_recep"], "inventory": [], "look": []}

task = None
if GAME.endswith(".pddl"):
    m = re.search(r"^; task: (.*)$", open(GAME).read(), re.M)
    task = m.group(1) if m else None
dom, gra = FILES[LOGIC or "0.4.2"]
game, _ = load_game_data(GAME, task=task, domain=dom, grammar=gra)
if LOGIC and not GAME.endswith(".pddl"):
    game = swap_logic(game, LOGIC)
grammar = "0.3.5" if '"put {o} in/on {r}"' in game["grammar"] else "0.4.2"
env = make_env()
env.load(game)
state = None


def reply(obj):
    sys.stdout.write(json.dumps(obj) + "\n")
    sys.stdout.flush()


def command(msg):
    call = msg.get("call")
    if not call or call["name"] not in PARAMS:
        return msg["action"]
    args = list(call["args"]) + [call["kwargs"][p] for p in PARAMS[call["name"]][len(call["args"]):] if p in call["kwargs"]]
    if call["name"] == "put":
        tpl = "put {} in/on {}" if grammar == "0.3.5" else "move {} to {}"
    else:
        tpl = TEMPLATES[call["name"]]
    return tpl.format(*args)


for line in sys.stdin:
    msg = json.loads(line)
    op = msg.get("op")
    if op == "hello":
        reply({"name": "alfworld (real engine, %s grammar)" % grammar, "version": 1,
               "actions": [{"name": n, "params": [{"name": p, "kind": "receptacle" if p == "recep" else "object"} for p in ps]}
                           for n, ps in PARAMS.items()]})
    elif op == "reset":
        state = env.reset()
        obs = state["feedback"]
        if obs.startswith(HEADER):
            obs = obs[len(HEADER):].lstrip("\n")
        goal = re.search(r"Your task is to: (.*?)\.?$", obs).group(1)
        reply({"observation": obs, "goal": goal, "valid_actions": list(state["admissible_commands"])})
    elif op == "step":
        cmd = command(msg)
        valid = cmd.strip() in state["admissible_commands"]
        state, _, _ = env.step(cmd)
        won = bool(state["won"])
        reply({"observation": state["feedback"], "valid": valid, "done": won, "success": won,
               "progress": 1.0 if won else 0.0, "valid_actions": list(state["admissible_commands"])})
    elif op == "valid_actions":
        reply({"valid_actions": list(state["admissible_commands"]) if state else []})
    elif op == "close":
        break
    else:
        reply({"error": "unknown op %r" % op})
