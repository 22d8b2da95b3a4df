# The fields of a scenario's `controller:` block (docs/avoidance.md) that make decisions independent of the
# machine's speed, so that `veer replay-bag` can reproduce a live run: re-plans end on an iteration cap well
# before their wall-clock budget, and the step deadline (a wall-clock check) is off.
plan_max_iterations: 3000
plan_budget: 2.0
deadline: 0
