#!/usr/bin/env bash
# learnact's loading (parse + ground) beside Fast Downward's translator, one Markdown row per
# domain folder: the first problem by name of each folder of DIR (default: the bench's own ten,
# benches/data/translate; a checkout of aibasel/downward-benchmarks gives the whole suite).
# Both are timed by the bench build of benches/pddl_translate.rs; the translator's figure is the
# time it reports itself, without Python's start-up. The table goes to stdout.
#
#   scripts/translate-compare.sh [DIR]
#
# The translator runs in target/bench-venv-fd (made on first use: pip install up-fast-downward)
# or in the interpreter LEARNACT_FD_PYTHON names.
set -euo pipefail
cd "$(dirname "$0")/.."

DIR=${1:-benches/data/translate}
[ -d "$DIR" ] || { echo "no such folder: $DIR" >&2; exit 1; }
DIR=$(cd "$DIR" && pwd)
LEARNACT_TRANSLATE_TABLE="$DIR" cargo bench -q --bench pddl_translate
