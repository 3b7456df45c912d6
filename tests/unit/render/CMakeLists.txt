# Unit tests of the render part (percept_add_test ... LABELS unit).
