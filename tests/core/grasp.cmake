# Tests of core/grasp.
