# Tests of sim/.
nf_add_gtest(test_sim_random SOURCES random_test.cpp LIBS nf::sim)
nf_add_gtest(test_sim_gyro SOURCES flicker_test.cpp gyro_model_test.cpp noise_theory_test.cpp LIBS nf::sim)
nf_add_gtest(test_sim_encoder_signal SOURCES encoder_signal_test.cpp LIBS nf::sim nf::refmodel)
