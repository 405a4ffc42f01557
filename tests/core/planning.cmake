# Tests of core/planning.
