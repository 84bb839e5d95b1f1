# The motor PWM generator (DESIGN.md "Block contracts", docs/motor.md). The Verilated model is
# built with its properties (the asserts under `ifdef FORMAL, proven by formal.pwm, docs/formal.md):
# a failed one stops the testbench.
set(pwm_sources
  ../common/nf_sync2.sv
  nf_pwm_leg.sv
  nf_pwm.sv
)
# Its constants: the package nf_pwm_pkg, generated from refmodel/motor/pwm_consts.json.
nf_rtl_block(pwm TOP nf_pwm PACKAGES ${NF_PWM_PKG_SV} SOURCES ${pwm_sources} VERILATOR_ARGS --assert -DFORMAL)
