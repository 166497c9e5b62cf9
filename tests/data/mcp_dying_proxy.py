"""An MCP server that dies mid-episode, for the tests: it starts the real server given on its
command line, passes every JSON-RPC line through both ways, and after the tool calls that
`MCP_DIE_AFTER` names (counted over the process's life) kills the real server, says so on
stderr and exits, as a server killed in the middle of an episode would. Standard library only."""

import os
import subprocess
import sys
import threading

die_after = int(os.environ.get("MCP_DIE_AFTER", "2"))
server = subprocess.Popen(sys.argv[1:], stdin=subprocess.PIPE, stdout=subprocess.PIPE)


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
