# Tests of sim/.
nf_add_gtest(test_sim_random SOURCES random_test.cpp LIBS nf::sim)
