# Unit tests of the analysis part (percept_add_test ... LABELS unit).
