# Tests of core/model.
