# Tests of hls/: the portable integer types against plain integer arithmetic.
nf_add_gtest(test_hls_int SOURCES int_exhaustive_test.cpp int_property_test.cpp
             LIBS nf::hls_types rapidcheck LABELS hls unit)
