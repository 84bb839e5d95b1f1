# Tests of refmodel/: the encoder model against double precision and against independent
# statements of its behaviour; the PWM model (ideal duty in double precision, safety properties,
# period model = cycle model); the serial models (checksums, profiles); the models of the FPGA
# top's own blocks (refmodel/top/: frame FIFO, watchdog, timebase, ADC).
# One program for every block's model tests: each block's tests are its *_test.cpp here (a new
# block adds its files, nothing in this list).
file(GLOB refmodel_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
nf_add_gtest(test_refmodel SOURCES ${refmodel_tests} LIBS nf::refmodel nf::sim)
