# Unit tests of the metrics part (percept_add_test ... LABELS unit).
