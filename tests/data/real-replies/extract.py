#!/usr/bin/env python3
"""Turns a run's events.jsonl into a fixture of real replies, one JSON object per line:
{"kind": ..., "purpose": ..., "reply": ...}. The kind is what the request asked for, read the way
tests/all/real_replies.rs reads it from a request, so the test server can answer by kind.

    extract.py runs/RUN/events.jsonl > tests/data/real-replies/smollm2.jsonl
"""
import json
import sys

HEADINGS = [
    ("## Task: write high-level actions", "create"),
    ("## Task: describe a high-level action", "describe"),
    ("## Task: write a usage example", "usage"),
    ("## Task: improve the high-level actions", "learn"),
]


def kind_of(messages):
    users = [m["content"] for m in messages if m["role"] == "user"]
    first = users[0] if users else ""
    kind = next((k for h, k in HEADINGS if h in first), "agent")
    if kind != "agent" and len(users) > 1:
        kind += "-again"
    return kind


def main(path):
    started = {}
    for line in open(path, encoding="utf-8"):
        try:
            record = json.loads(line)
        except ValueError:
            continue
        event = record.get("event", record)
        if event.get("type") == "model_call_started":
            started[event["call"]] = (kind_of(event["messages"]), event["purpose"])
        elif event.get("type") == "model_call_finished" and event["call"] in started and not event.get("cached"):
            kind, purpose = started.pop(event["call"])
            print(json.dumps({"kind": kind, "purpose": purpose, "reply": event["text"]}, ensure_ascii=False))


if __name__ == "__main__":
    main(sys.argv[1])
