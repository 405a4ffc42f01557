# Tests of the object model and the task file.
