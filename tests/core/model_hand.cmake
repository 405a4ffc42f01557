# Tests of the hand model and profile.
