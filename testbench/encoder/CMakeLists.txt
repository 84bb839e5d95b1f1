# nf_encoder_interp: RTL against nf::ref::encoder::EncoderInterpCycle, every output every cycle.
# About 1.3 M cycles (directed cases, a spin through the 32-bit position wrap, 10^6 random samples).
nf_rtl_testbench(tb_encoder BLOCK encoder SOURCES tb_encoder.cpp LIBS nf::refmodel TIMEOUT 300)
