# Unit tests of the server part (percept_add_test ... LABELS unit).
