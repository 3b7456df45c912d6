# Unit tests of the analysis part (percept_add_test ... LABELS unit).
percept_add_test(analysis_ranking_test LABELS unit SOURCES ranking_test.cpp LIBS percept_analysis)
