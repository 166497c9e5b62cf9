#!/usr/bin/env bash
# Installs the reference git MCP server (`mcp-server-git`, PyPI, pinned) into .ci/venv-git, once:
# the server whose tools are the basic actions of `--env git-tools`. `.ci/run` calls it, and a
# person runs it once before playing or training there. Prints the server's path.
set -euo pipefail
cd "$(dirname "$0")/.."

VERSION="2026.10.19"
VENV=".ci/venv-git"
SERVER="$VENV/bin/mcp-server-git"

if [ -x "$SERVER" ] && "$VENV/bin/pip" show mcp-server-git 2>/dev/null | grep -qx "Version: $VERSION"; then
  echo "$SERVER"
  exit 0
fi
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/pip" install -q "mcp-server-git==$VERSION"
echo "$SERVER"
