# Tests of testbench/common: the scoreboard, the options, the random source.
nf_add_gtest(test_testbench_common SOURCES scoreboard_test.cpp LIBS nf::tb)
