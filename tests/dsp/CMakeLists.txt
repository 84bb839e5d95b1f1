nf_add_gtest(test_dsp_math SOURCES math/frames_test.cpp math/units_test.cpp LIBS nf::dsp_math)
