# Tests of refmodel/: the encoder model against double precision and against independent
# statements of its behaviour; the serial models (checksums, profiles).
nf_add_gtest(test_refmodel_encoder SOURCES encoder_accuracy_test.cpp encoder_model_test.cpp
             LIBS nf::refmodel)
# The PWM model: ideal duty in double precision, safety properties, period model = cycle model.
nf_add_gtest(test_refmodel_pwm SOURCES pwm_model_test.cpp LIBS nf::refmodel)
nf_add_gtest(test_refmodel_serial
             SOURCES checksum_test.cpp uart_rx_test.cpp fifo_test.cpp frame_asm_test.cpp uart_tx_test.cpp
             LIBS nf::refmodel nf::sim)
# The models of the FPGA top's own blocks (refmodel/top/): frame FIFO, watchdog, timebase, ADC.
nf_add_gtest(test_refmodel_top SOURCES top_models_test.cpp LIBS nf::refmodel)
