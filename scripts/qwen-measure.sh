#!/usr/bin/env bash
# Measures what learning gives a small local model: the rows of the README's "A small model
# made better" table, on blockworld and gripper, two seeds each, 15 steps an episode, with the
# agent sampling at 0.7. Resumable: a row whose run finished is kept, a row whose run was cut
# off is resumed, the rest are run. Rerun it with the same URL after a kill.
#
#   scripts/qwen-measure.sh URL [ROW …]      # URL of an OpenAI-compatible server, e.g.
#                                            # http://127.0.0.1:8768/v1 (../shared/tools/local-llm/serve.sh)
#
# ROW names (default: all, in this order): act-help reviewed-help act reviewed act-goal
# reviewed-goal learnact-goal learnact-help learnact react-help react act-guard act-grammar
# act-valid reviewed-guard reviewed-grammar reviewed-valid act-goalguard reviewed-goalguard
# act-held reviewed-held (-goal: the goal left shown; -goalguard: that and the repeat guard;
# -held: the line held by the grammar to learned calls, where there is a library, and the goal
# left shown; the goal left is of PDDL worlds, so git-tools takes act, react and learnact
# without switches). ENVS and SEEDS choose environments and seeds (default "blockworld gripper"
# and "0 1"); LEARNACT the binary (default target/debug/learnact); MODEL the served name
# (default qwen). Results: docs/measurements/qwen/<env>/<row>-s<seed>/ and the table in
# docs/measurements/qwen/table.md (scripts/qwen-table.py).
#
# Rows with a library show its usage example instead of the basic one (--usage-example only):
# the one shape that made this model call learned functions at all (docs/qwen-measurement.md).
# The reviewed rows evaluate the committed library docs/measurements/qwen/<env>/reviewed-library.json,
# which a person's review made (--review each); that run is the one row this script cannot
# repeat, and the README gives its commands.
set -euo pipefail
cd "$(dirname "$0")/.."

url="${1:?usage: scripts/qwen-measure.sh URL [ROW …]}"
shift
rows=("$@")
if [ ${#rows[@]} -eq 0 ]; then
  rows=(act-help reviewed-help act reviewed act-goal reviewed-goal learnact-goal learnact-help learnact react-help react act-guard act-grammar act-valid reviewed-guard reviewed-grammar reviewed-valid act-goalguard reviewed-goalguard act-held reviewed-held)
fi
bin="${LEARNACT:-target/debug/learnact}"
model="${MODEL:-qwen}"
envs="${ENVS:-blockworld gripper}"
seeds="${SEEDS:-0 1}"
out=docs/measurements/qwen

test_problems() {
  case "$1" in
    blockworld) echo p01,p02,p03,p05,p06 ;;
    gripper) echo p01,p02,p03,p04,p05 ;;
    # The five test problems whose planner plan fits the 15-step cap (`learnact envs --json`:
    # p02 14, p03 10, p04 4, p10 11, p11 11; the other test problems need 16 to 40).
    tyreworld) echo "${TYREWORLD_TEST:-p02,p03,p04,p10,p11}" ;;
    # The seventeen test tasks of envs/git-tools/env.toml (it trains on p01, p03, p08).
    git-tools) echo "${GIT_TOOLS_TEST:-p02,p04,p05,p06,p07,p09,p10,p11,p12,p13,p14,p15,p16,p17,p18,p19,p20}" ;;
    *) echo "unknown environment $1" >&2; exit 2 ;;
  esac
}

# One training problem of the environment's own split, none of the test problems (git-tools:
# its three, since the agent solves p01 alone at once and learning then has no failure to mend).
train_problem() {
  case "$1" in
    gripper) echo p06 ;;
    tyreworld) echo p05 ;;
    git-tools) echo p01,p03,p08 ;;
    *) echo p04 ;;
  esac
}

# The help switches a row turns on; every row names all three so that run.toml says each.
switches() {
  local guard=off grammar=off valid=off goal=off learned=off
  case "$1" in
    *-help) guard=on grammar=on valid=on ;;
    *-guard) guard=on ;;
    *-grammar) grammar=on ;;
    *-valid) grammar=on valid=on ;;
    *-goal) goal=on ;;
    *-goalguard) goal=on guard=on ;;
    *-held) grammar=on goal=on learned=on ;;
  esac
  echo --repeat-guard "$guard" --action-grammar "$grammar" --valid-actions "$valid" --goal-left "$goal" --learned-only "$learned"
}

run_row() {
  local env="$1" seed="$2" row="$3"
  local dir="$out/$env/$row-s$seed"
  if [ -f "$dir/results.json" ]; then
    echo "== $dir: done, kept"
    return
  fi
  local config="$out/configs/seed$seed.toml"
  mkdir -p "$out/configs" "$out/$env"
  # The agent samples at 0.7 with the seed given to the server, so that seeds differ and a
  # rerun asks the same.
  printf '[agent]\ntemperature = 0.7\nseed = %s\n\n[learner]\nseed = %s\n' "$seed" "$((seed + 100))" > "$config"
  if [ -d "$dir" ]; then
    echo "== $dir: cut off before, resumed"
    "$bin" resume "$dir" --headless
    return
  fi
  local common=(--model "$model" --base-url "$url" --config "$config" --max-steps 15 $(switches "$row"))
  local tests
  tests="$(test_problems "$env")"
  echo "== $dir"
  case "$row" in
    act | act-*) "$bin" train --method act --env "$env" --test "$tests" --seed "$seed" --headless --review auto --run-dir "$dir" "${common[@]}" ;;
    react | react-*) "$bin" train --method react --env "$env" --test "$tests" --seed "$seed" --headless --review auto --run-dir "$dir" "${common[@]}" ;;
    learnact | learnact-*)
      # One training problem and a small K: the learner is the same 1.5B model.
      "$bin" train --method learnact --env "$env" --train "$(train_problem "$env")" --test "$tests" --samples 2 --iterations 1 --seed "$seed" \
        --headless --review auto --run-dir "$dir" --usage-example only "${common[@]}" ;;
    reviewed | reviewed-*)
      "$bin" eval "$out/$env/reviewed-library.json" --env "$env" --problems "$tests" --run-dir "$dir" --usage-example only "${common[@]}" ;;
    *) echo "unknown row $row" >&2; exit 2 ;;
  esac
}

for row in "${rows[@]}"; do
  for env in $envs; do
    for seed in $seeds; do
      run_row "$env" "$seed" "$row" || echo "!! $env $row seed $seed failed; rerun the script to resume it"
    done
  done
done
python3 scripts/qwen-table.py "$out" > "$out/table.md"
echo "table: $out/table.md"
