#!/usr/bin/env python
"""Random stress scenarios for the ALFWorld fidelity test, recorded with the real engine.

    ORACLE/venv/bin/python record_random.py ORACLE_DIR OUT FIRST_SEED COUNT

Each seed gives one scenario (any ALFRED receptacle and object types, placements the canContain
table may forbid, shared locations, receptacles opened or not openable, a start at a receptacle,
objects held or already hot/cool/clean/sliced/toggled, lamps that can be picked up, and any
goal_library task, including ones that cannot be won). For both grammars it records an 80-step
random walk (a quarter deliberately invalid) and, when Fast Downward finds a plan, the plan.
Writes OUT/scenarios/random_<seed>.json, OUT/games/..., OUT/random_traces.jsonl.
"""
import json
import os
import random
import re
import sys

ORACLE, OUT, FIRST, COUNT = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
SOLVABLE = "--solvable" in sys.argv  # pick tasks the scene can achieve, and record explore_then_solve too
sys.argv = sys.argv[:1]
sys.path.insert(0, ORACLE)
import alfworld.gen.constants as C  # noqa: E402
import alfworld.gen.goal_library as G  # noqa: E402
import alfw_build  # noqa: E402
import make_cases as mc  # noqa: E402

RECEPS = sorted(set(C.RECEPTACLES) - {"Bowl", "Cup", "Mug", "Pan", "Plate", "Pot", "Box"}) + ["Sink"]
OBJECTS = sorted(C.OBJECTS_SET - set(C.RECEPTACLES) - {"Bathtub", "Sink", "Blinds", "Chair", "Curtains", "LightSwitch",
                                                          "Mirror", "Painting", "Poster", "ShowerDoor", "ShowerGlass",
                                                          "StoveKnob", "Television", "Window", "Footstool", "LaundryHamperLid"}) + ["Bowl", "Mug", "Pan", "Cup"]


def scenario(seed):
    rng = random.Random(seed)
    nr = rng.randint(2, 18)
    receps = []
    for i in range(nr):
        r = {"type": rng.choice(RECEPS + ["Cabinet", "Drawer", "CounterTop", "Fridge", "Microwave", "SinkBasin"] * 2)}
        if receps and rng.random() < 0.2:
            r["loc"] = "L%d" % rng.randrange(3)
        if rng.random() < 0.15:
            r["opened"] = True
        if rng.random() < 0.1:
            r["openable"] = rng.random() < 0.5
        receps.append(r)
    objs = []
    for _ in range(rng.randint(1, 20)):
        t = rng.choice(OBJECTS + ["Apple", "Tomato", "Egg", "Knife", "DeskLamp", "Mug", "Potato", "Bread"])
        o = {"type": t, "in": rng.randrange(nr)}
        for st in ("isHot", "isCool", "isClean", "isSliced", "isToggled", "isOn"):
            if rng.random() < 0.06:
                o[st] = True
        if t in ("DeskLamp", "FloorLamp") and rng.random() < 0.3:
            o["pickupable"] = True
        elif rng.random() < 0.05:
            o["pickupable"] = False
        objs.append(o)
    held = [o for o in objs if o.get("pickupable", True)]
    if held and rng.random() < 0.15:
        h = rng.choice(held)
        h["held"] = True
        if rng.random() < 0.3 and len(held) > 1:
            rng.choice(held)["held"] = True
    ttype = rng.choice(sorted(G.gdict))
    obj = rng.choice(objs)["type"]
    parent = rng.choice(receps)["type"]
    if SOLVABLE:
        ttype = rng.choice(["pick_and_place_simple", "look_at_obj_in_light", "pick_clean_then_place_in_recep",
                            "pick_heat_then_place_in_recep", "pick_cool_then_place_in_recep", "pick_two_obj_and_place"])
        need = {"pick_clean_then_place_in_recep": ("Cleanable", "SinkBasin"),
                "pick_heat_then_place_in_recep": ("Heatable", "Microwave"),
                "pick_cool_then_place_in_recep": ("Coolable", "Fridge")}.get(ttype)
        if need:
            receps.append({"type": need[1]})
            objs.append({"type": rng.choice(sorted(C.VAL_ACTION_OBJECTS[need[0]] - {t for t in C.VAL_ACTION_OBJECTS[need[0]] if "Sliced" in t})),
                         "in": rng.randrange(len(receps))})
        if ttype == "look_at_obj_in_light":
            lamp = rng.choice(["DeskLamp", "FloorLamp"])
            objs.append({"type": lamp, "in": rng.randrange(len(receps))})
        movable = [o for o in objs if o.get("pickupable", True) and o["type"] not in ("DeskLamp", "FloorLamp")]
        target = movable[-1] if need else rng.choice(movable)
        obj = target["type"]
        if ttype == "pick_two_obj_and_place":
            objs.append({"type": obj, "in": rng.randrange(len(receps))})
        homes = sorted({r["type"] for r in receps if obj in C.VAL_RECEPTACLE_OBJECTS.get(r["type"], ())})
        if not homes:
            receps.append({"type": "CounterTop"})
            homes = ["CounterTop"]
        parent = rng.choice(homes)
        for o in objs:
            o["in"] = min(o.get("in", 0), len(receps) - 1)
    task = {"type": ttype, "object": obj, "parent": parent,
            "toggle": rng.choice(["DeskLamp", "FloorLamp"]), "mrecep": rng.choice(["Bowl", "Mug", "Pan"]),
            "template": rng.randrange(len(G.gdict[ttype]["templates"]))}
    spec = {"name": "random_%d" % seed, "receptacles": receps, "objects": objs, "task": task}
    if rng.random() < 0.2:
        spec["agent_at"] = rng.randrange(nr)
    return spec


os.makedirs(os.path.join(OUT, "scenarios"), exist_ok=True)
cases = []
partial = open(os.path.join(OUT, "partial_traces.jsonl"), "a")
for seed in range(FIRST, FIRST + COUNT):
    spec = scenario(seed)
    name = spec["name"]
    json.dump(spec, open(os.path.join(OUT, "scenarios", name + ".json"), "w"), indent=1)
    try:  # some goal_library goals (forall/or) make the engine itself fail to load
        mc.Live(alfw_build.build(dict(spec, logic="0.4.2")))
    except BaseException:  # noqa: B036 (Fast Downward calls sys.exit on some inputs)
        # An unreachable goal makes Fast Downward emit a dummy task the engine cannot load: fall
        # back to a goal that already holds (an object's type and the type it lies in).
        o = next((o for o in spec["objects"] if not o.get("held")), None)
        if o is None:
            continue
        spec["task"] = {"type": "pick_and_place_simple", "object": o["type"],
                        "parent": spec["receptacles"][o["in"]]["type"], "template": 0}
    json.dump(spec, open(os.path.join(OUT, "scenarios", name + ".json"), "w"), indent=1)
    for grammar in ["0.4.2", "0.3.5"]:
        rel = "games/%s/%s/game.tw-pddl" % (name, grammar)
        gp = alfw_build.write_game(spec, os.path.join(OUT, "games", name, grammar), logic=grammar)
        game = json.load(open(gp))
        seqs = [("random_walk",) + mc.gen_random(game, grammar, seed, 80)]
        plan = mc.gen_policy(game)
        if plan[0]:
            seqs.append(("policy",) + plan)
            if SOLVABLE:
                seqs.append(("explore_then_solve",) + mc.gen_explore(game))
        for kind, cmds, kinds, gen_obs in seqs:
            init, steps = mc.replay(game, cmds)
            assert [s["observation"] for s in steps] == gen_obs
            obs0 = init["observation"]
            m = re.search(r"Your task is to: (.*?)\.?$", obs0)
            cases.append({
                "case_id": "%s/%s/%s" % (name, grammar, kind), "scenario": name, "grammar": grammar,
                "task_type": spec["task"]["type"], "sequence": kind, "seed": seed, "game_file": rel,
                "goal": m.group(1) if m else None, "initial_observation": obs0, "header": mc.HEADER,
                "initial_observation_without_header": obs0[len(mc.HEADER):].lstrip("\n"),
                "initial_admissible_commands": init["admissible_commands"], "initial_won": init["won"],
                "steps": steps, "step_kinds": kinds, "final_won": steps[-1]["won"] if steps else init["won"],
            })
            partial.write(json.dumps(cases[-1], ensure_ascii=False) + "\n")
            partial.flush()
    print(name, flush=True)
cases.sort(key=lambda c: c["case_id"])
with open(os.path.join(OUT, "random_traces.jsonl"), "w") as f:
    for c in cases:
        f.write(json.dumps(c, ensure_ascii=False) + "\n")
print("%d random cases" % len(cases))
