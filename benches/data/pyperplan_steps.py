"""The reference for the large-state case of benches/pddl_env.rs: pyperplan's model of the
same task applying the same operators. Arguments: the domain file, the problem file, a file of
operator names (one a line, as pyperplan writes them: "(drive truck1 depot1 market1)").

It grounds once, prints "ready", and then for each line on stdin ("apply" or "text") runs the
whole walk from the initial state and prints the number of steps taken: "apply" only applies
each operator, "text" also writes the sorted state as text after every step."""

import sys

from pyperplan.grounding import ground
from pyperplan.pddl.parser import Parser


def main():
    domain_file, problem_file, walk_file = sys.argv[1:4]
    parser = Parser(domain_file, problem_file)
    domain = parser.parse_domain()
    problem = parser.parse_problem(domain)
    task = ground(problem, remove_statics_from_initial_state=False)
    operators = {op.name: op for op in task.operators}
    with open(walk_file) as f:
        walk = [operators[line.strip()] for line in f if line.strip()]
    print("ready", len(task.operators), len(task.initial_state), flush=True)
    for command in sys.stdin:
        state = task.initial_state
        written = 0
        for op in walk:
            state = op.apply(state)
            if command.strip() == "text":
                written += len(" ".join(sorted(state)))
        print(len(walk), written, flush=True)


main()
