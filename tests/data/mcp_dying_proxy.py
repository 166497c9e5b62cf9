"""An MCP server that dies mid-episode, for the tests: `mcp_dying_proxy.py COUNT_FILE SERVER...`
starts the real server, passes every JSON-RPC line through both ways, and after as many tool
calls as COUNT_FILE says (counted over the process's life, read at its start) kills the real
server, says so on stderr and exits, as a server killed in the middle of an episode would.
Standard library only."""

import os
import subprocess
import sys
import threading

with open(sys.argv[1]) as f:
    die_after = int(f.read().strip())
server = subprocess.Popen(sys.argv[2:], stdin=subprocess.PIPE, stdout=subprocess.PIPE)


def pump_out():
    for line in server.stdout:
        sys.stdout.buffer.write(line)
        sys.stdout.buffer.flush()


threading.Thread(target=pump_out, daemon=True).start()
calls = 0
for line in sys.stdin.buffer:
    if b'"tools/call"' in line:
        calls += 1
        if calls > die_after:
            server.kill()
            sys.stderr.write(f"proxy: the git server was killed after {die_after} tool calls\n")
            sys.stderr.flush()
            os._exit(1)
    server.stdin.write(line)
    server.stdin.flush()
server.stdin.close()
server.wait()
