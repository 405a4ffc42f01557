# Tests of core/maps.
