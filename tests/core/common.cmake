# Tests of core/common.
