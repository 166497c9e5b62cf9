#!/usr/bin/env python3
"""A tiny environment speaking learnact's external-environment protocol (docs/external-env.md):
a counter that starts at 0 and must reach a target with inc() and dec().

    python3 external_env.py [--target N] [--crash-after K] [--hang-on-step K] [--garble-on-step K]
                            [--die-at-start] [--no-hello] [--no-queries] [--crash-on-query]

The flags make it misbehave on purpose, for the tests: exit with a traceback after K steps,
stop answering at step K, print a non-JSON line at step K, exit before the handshake, or never
answer the handshake. It offers two read-only queries (`shows()`, the counter's value, and
`is_at(n)`), unless --no-queries; --crash-on-query exits in the first query.
"""
import json
import sys
import time

args = sys.argv[1:]


def flag(name, default=None):
    if name in args:
        i = args.index(name)
        return int(args[i + 1]) if i + 1 < len(args) and not args[i + 1].startswith("--") else True
    return default


target = flag("--target", 3)
crash_after = flag("--crash-after")
hang_on = flag("--hang-on-step")
garble_on = flag("--garble-on-step")
if flag("--die-at-start"):
    sys.stderr.write("external_env.py: cannot load the game\n")
    sys.exit(3)

ACTIONS = [
    {"name": "inc", "params": [], "doc": "Add one to the counter."},
    {"name": "dec", "params": [], "doc": "Subtract one from the counter."},
    {"name": "add", "params": [{"name": "n", "kind": "int"}], "doc": "Add n to the counter."},
]
QUERIES = [
    {"name": "shows", "params": [], "doc": "the counter shows a number"},
    {"name": "is_at", "params": [{"name": "n", "kind": "int"}], "doc": "the counter shows n"},
]
value = 0
steps = 0


def reply(obj):
    sys.stdout.write(json.dumps(obj) + "\n")
    sys.stdout.flush()


def valid():
    return ["inc()", "dec()", "add(2)"]


for line in sys.stdin:
    msg = json.loads(line)
    op = msg.get("op")
    if op == "hello":
        if flag("--no-hello"):
            time.sleep(3600)
        hello = {"name": "counter", "version": 1, "actions": ACTIONS}
        if not flag("--no-queries"):
            hello["queries"] = QUERIES
        reply(hello)
    elif op == "reset":
        value, steps = 0, 0
        reply({"observation": "The counter shows 0.", "goal": "make the counter show %d" % target,
               "valid_actions": valid()})
    elif op == "step":
        steps += 1
        if crash_after is not None and steps > crash_after:
            raise RuntimeError("simulated crash in step %d" % steps)
        if hang_on is not None and steps == hang_on:
            time.sleep(3600)
        if garble_on is not None and steps == garble_on:
            sys.stdout.write("Traceback? this is not JSON\n")
            sys.stdout.flush()
            continue
        call = msg.get("call")
        action = msg["action"].strip()
        name = call["name"] if call else action.split("(")[0]
        if name == "inc":
            value += 1
        elif name == "dec":
            value -= 1
        elif name == "add" and call and call["args"] and isinstance(call["args"][0], int):
            value += call["args"][0]
        elif name == "boom":
            reply({"error": "boom is not an action here"})
            continue
        else:
            reply({"observation": "Nothing happens.", "valid": False, "done": False, "progress": 0.0,
                   "valid_actions": valid()})
            continue
        done = value == target
        reply({"observation": "The counter shows %d." % value, "valid": True, "done": done,
               "success": done, "progress": max(0.0, min(1.0, value / target)), "valid_actions": valid()})
    elif op == "query":
        if flag("--crash-on-query"):
            raise RuntimeError("simulated crash in a query")
        name, qargs = msg.get("name"), msg.get("args", [])
        if name == "shows":
            reply({"value": value})
        elif name == "is_at" and len(qargs) == 1 and isinstance(qargs[0], int):
            reply({"value": value == qargs[0]})
        elif name == "is_at":
            reply({"error": "is_at() wants a whole number, not %r" % (qargs[0] if qargs else None,)})
        elif name == "objects":
            reply({"value": []})
        else:
            reply({"error": "no query %r" % name})
    elif op == "valid_actions":
        reply({"valid_actions": valid()})
    elif op == "close":
        break
    else:
        reply({"error": "unknown op %r" % op})
