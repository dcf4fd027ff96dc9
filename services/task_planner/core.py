"""The task planner's one entry point: a `PlanRequest` in, a `PlanReply` out."""

from __future__ import annotations

import time

from proto.messages import Action, PlanReply, PlanRequest
from services.task_planner import downward
from services.task_planner.problem import PddlProblem, build_problem

# Action names as the domain files spell them; a domain may rename its own
# (`DomainSpec.renamed`) into the shared vocabulary.
ACTIONS = frozenset({"pick", "place", "stack", "unstack", "navigate", "approach", "redock",
                     "load", "unload"})


def _to_action(step: downward.PlanStep, problem: PddlProblem) -> Action:
    if step.name not in ACTIONS:
        raise downward.DownwardError(f"plan step {step.name!r} is not an action of the domains")
    kept = problem.spec.kept_args.get(step.name, tuple(range(len(step.args))))
    try:
        args = [problem.ids[step.args[k]] for k in kept]
    except IndexError:
        raise downward.DownwardError(
            f"plan step {step.name} has {len(step.args)} arguments, fewer than the domain's"
        ) from None
    except KeyError as exc:
        raise downward.DownwardError(
            f"plan step {step.name} names {exc.args[0]!r}, which the request does not"
        ) from None
    return Action(name=problem.spec.renamed.get(step.name, step.name), args=args)


def solve(request: PlanRequest) -> PlanReply:
    """Plan with Fast Downward (FF configuration) within `request.timeout_s`.

    Raises ValueError (naming the field) for a request that cannot be turned into a
    PDDL problem, and `downward.DownwardError` if Fast Downward fails without an answer.
    """
    start = time.perf_counter()
    problem = build_problem(request)
    result = downward.run(problem.domain, problem.problem, request.timeout_s, problem.spec.search)
    plan = [_to_action(step, problem) for step in result.plan]
    return PlanReply(status=result.status, plan=plan, elapsed_s=time.perf_counter() - start)
