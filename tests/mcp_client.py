"""A real MCP client (the Python `mcp` SDK) against `learnact mcp`, for tests/all/mcp_server.rs.

    python mcp_client.py stdio LEARNACT ARGS...      # starts `LEARNACT ARGS...` and talks over stdio
    python mcp_client.py http URL [TOKEN]            # streamable HTTP, with a bearer token if given

It lists the tools, plays blockworld p01 to the goal with the fixture's learned functions,
makes a hostile call (a function that loops forever) and carries on, and checks the MCP
errors for a call before reset, an unknown tool and wrong arguments. It prints one JSON line
of what it saw and exits 0 only if every check held; a failed check prints why and exits 1.
"""

import asyncio
import json
import os
import sys

from mcp import Client, MCPError, StdioServerParameters
from mcp.types import Implementation

CLIENT = Implementation(name="learnact-test-client", version="1.0")
seen = {"checks": 0}


def check(cond, what):
    if not cond:
        print(f"CHECK FAILED: {what}", file=sys.stderr)
        sys.exit(1)
    seen["checks"] += 1


def text_of(result):
    return "\n".join(c.text for c in result.content if getattr(c, "type", "") == "text")


async def refused(call, what, words):
    try:
        await call
    except MCPError as e:
        check(words in str(e.error.message), f"{what}: the error says {words!r}: {e.error.message!r}")
        return e.error.message
    check(False, f"{what} was not refused with an MCP error")


async def play(client):
    tools = {t.name: t for t in (await client.list_tools()).tools}
    seen["tools"] = sorted(tools)
    for name in ["reset", "observe", "Pickup", "Putdown", "Stack", "Unstack", "clear_off", "move_onto", "spin", "reset_function", "clear", "objects"]:
        check(name in tools, f"tool {name} is listed (tools: {sorted(tools)})")
    check(tools["clear"].annotations.read_only_hint is True, "a state query is read-only")
    check(tools["observe"].annotations.read_only_hint is True, "observe is read-only")
    check(not tools["Stack"].annotations.read_only_hint, "a basic action is not read-only")
    schema = tools["clear_off"].input_schema
    check(schema["required"] == ["block", "below"], f"clear_off's parameters: {schema}")
    check(schema["properties"]["below"]["x-pddl-type"] == "object", f"clear_off's types (blockworld's PDDL is untyped): {schema}")
    check("renamed because `reset`" in tools["reset_function"].description, tools["reset_function"].description)
    check("The arm must be empty." in tools["clear_off"].description, "a note is in the description")

    seen["before_reset"] = await refused(client.call_tool("Pickup", {"block": "b1"}), "a call before reset", "call reset")
    seen["unknown_tool"] = await refused(client.call_tool("fly", {}), "an unknown tool", "there is no tool 'fly'")

    r = await client.call_tool("reset", {"problem": "p01"})
    check(not r.is_error, f"reset works: {text_of(r)}")
    check(r.structured_content["objects"] == ["b1", "b2", "b3"], f"reset names the objects: {r.structured_content}")
    check("Goal:" in text_of(r), "reset's text has the goal")
    seen["goal"] = r.structured_content["goal"]

    seen["wrong_args"] = await refused(client.call_tool("clear_off", {"block": "b3"}), "a missing argument", "needs the argument below")
    await refused(client.call_tool("clear_off", {"block": 3, "below": "b2"}), "a number for an object", "must be an object name")
    await refused(client.call_tool("clear_off", {"block": "b3", "below": "b2", "x": "y"}), "an extra argument", "no parameter 'x'")

    q = await client.call_tool("clear", {"x": "b3"})
    check(not q.is_error and q.structured_content["answer"] is True and text_of(q) == "True", f"the query clear('b3'): {q.structured_content}")

    step = await client.call_tool("clear_off", {"block": "b3", "below": "b2"})
    check(not step.is_error and step.structured_content["valid"], f"clear_off: {text_of(step)}")
    check(len(step.structured_content["substeps"]) == 2, f"clear_off took two basic steps: {step.structured_content}")

    hostile = await client.call_tool("spin", {"block": "b1"})
    check(hostile.is_error, f"a function that loops forever is a tool error: {text_of(hostile)}")
    check("TimeoutError" in text_of(hostile), f"and says why: {text_of(hostile)}")
    seen["hostile"] = text_of(hostile)

    bad = await client.call_tool("Stack", {"block1": "b1", "block2": "b3"})
    check(not bad.is_error and bad.structured_content["valid"] is False, f"an invalid basic step is a result, not an error: {text_of(bad)}")

    o = await client.call_tool("observe", {})
    check(not o.is_error and o.structured_content["done"] is False, "the server carries on after the hostile call")

    await client.call_tool("move_onto", {"block": "b2", "target": "b1"})
    last = await client.call_tool("move_onto", {"block": "b3", "target": "b2"})
    check(last.structured_content["done"] is True and "Done: yes" in text_of(last), f"the goal is reached: {text_of(last)}")
    seen["steps"] = last.structured_content["steps"]
    await refused(client.call_tool("Pickup", {"block": "b1"}), "a step after the goal", "call reset")

    resources = {r.uri: r for r in (await client.list_resources()).resources}
    check(len(resources) == 3, f"three resources: {sorted(resources)}")
    module = await client.read_resource("learnact://library/actions.py")
    check("def clear_off(block, below):" in module.contents[0].text, "the module resource is the library's source")
    prompt = await client.get_prompt("agent", {"problem": "p01"})
    ptext = prompt.messages[0].content.text
    check("clear_off(block, below)" in ptext and "Goal:" in ptext, f"the prompt shows the library and the goal: {ptext[:200]}")


async def main():
    mode, rest = sys.argv[1], sys.argv[2:]
    if mode == "stdio":
        server = StdioServerParameters(command=rest[0], args=rest[1:], env=dict(os.environ))
        client = Client(server, client_info=CLIENT)
    else:
        auth = None
        if len(rest) > 1:
            from mcp.client.oauth import BearerAuth

            auth = BearerAuth(rest[1])
        client = Client(rest[0], client_info=CLIENT, auth=auth)
    async with client:
        seen["protocol"] = client.protocol_version
        await play(client)
    print(json.dumps(seen))


asyncio.run(main())
