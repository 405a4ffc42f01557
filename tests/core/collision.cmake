# Tests of core/collision.
