"""An independent judge of PDDL plans for tests/all/plan_validator.rs: unified-planning's
sequential plan validator (PyPI `unified-planning`, installed by .ci/run into .ci/venv).

Reads one JSON case a line on stdin ({"domain", "problem", "plan"} paths) and writes one JSON
line each: {"valid", "cost", "actions", "reason"}, the cost being the problem's metric (its
total-cost) where it has one and the number of actions otherwise, or {"unreadable": why}
where the validator's reader or engines cannot take the files."""
import json
import sys
import warnings


def judge(case):
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator

    try:
        reader = PDDLReader()
        task = reader.parse_problem(case["domain"], case["problem"])
        plan = reader.parse_plan(task, case["plan"])
        # Named, because the automatic choice refuses problems whose numeric fluents are not
        # all initialised (elevators' total-cost), which this validator handles.
        with PlanValidator(name="sequential_plan_validator") as validator:
            result = validator.validate(task, plan)
    except Exception as e:  # the validator cannot take the files: say how, in one line
        return {"unreadable": f"{type(e).__name__}: {str(e).strip().splitlines()[0][:240] if str(e).strip() else ''}"}
    valid = result.status == ValidationResultStatus.VALID
    cost = None
    for value in (result.metric_evaluations or {}).values():
        cost = float(value.constant_value()) if hasattr(value, "constant_value") else float(value)
    if valid and cost is None:
        cost = float(len(plan.actions))
    return {"valid": valid, "cost": cost, "actions": len(plan.actions), "reason": str(result.reason) if result.reason else None}


def main():
    warnings.simplefilter("ignore")
    try:
        from unified_planning.shortcuts import get_environment
    except ImportError as e:
        print(json.dumps({"missing": f"unified-planning is not installed: {e}"}), flush=True)
        return
    get_environment().credits_stream = None
    for line in sys.stdin:
        if line.strip():
            print(json.dumps(judge(json.loads(line))), flush=True)


if __name__ == "__main__":
    main()
