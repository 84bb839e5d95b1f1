# The sin/cos encoder interpolator (DESIGN.md "Block contracts", docs/encoder.md).
set(encoder_sources
  ../common/nf_valid_pipe.sv
  nf_cordic_vector.sv
  nf_encoder_correct.sv
  nf_encoder_stats.sv
  nf_encoder_mag.sv
  nf_encoder_track.sv
  nf_encoder_interp.sv
)
# Its constants: the package nf_encoder_pkg, generated from refmodel/encoder/encoder_consts.json.
nf_rtl_block(encoder TOP nf_encoder_interp PACKAGES ${NF_ENCODER_PKG_SV} SOURCES ${encoder_sources})
# The CORDIC core alone in the report (one iterating stage), for comparison with other CORDICs.
nf_rtl_resources(encoder_cordic TOP nf_cordic_vector SOURCES ${NF_ENCODER_PKG_SV} nf_cordic_vector.sv)
# The shared two-flop synchronizer (the FPGA top's index input): lint and compile checks now, its
# resources are negligible.
nf_rtl_block(sync2 TOP nf_sync2 SOURCES ../common/nf_sync2.sv NO_RESOURCES CHECKS_ONLY)
