# Tests of the bit-accurate reference models (refmodel/).
nf_add_gtest(test_refmodel_serial SOURCES checksum_test.cpp)
target_include_directories(test_refmodel_serial PRIVATE ${PROJECT_SOURCE_DIR})
