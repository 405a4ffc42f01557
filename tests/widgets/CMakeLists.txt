# Tests of the widgets library.
