"""Budgets the tests plan on: they end on work done, never on the clock (a loaded machine
runs the same budget to the same result), with a time limit that is never the reason."""

UNTIMED = 1e4  # [s] a time limit no test run reaches
BUDGET = 300_000  # configurations a test's planning query may check
NO_CLOCK = {"time_limit": UNTIMED, "max_checks": BUDGET}
