# Tests of core/kinematics.
