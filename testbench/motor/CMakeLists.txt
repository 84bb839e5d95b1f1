# nf_pwm: RTL against nf::ref::pwm::PwmCycle on every gate every cycle, plus the safety monitor.
# About 0.9 M directed cycles and 2 x 10^7 random cycles (about 8 s).
nf_rtl_testbench(tb_pwm BLOCK pwm SOURCES tb_pwm.cpp LIBS nf::refmodel TIMEOUT 300)
# The safety monitor must be able to fail too: with check 1000 of each scoreboard corrupted, both
# verdicts (the model comparison's and the safety monitor's) report it.
add_test(NAME rtl.tb.tb_pwm.safety_selfcheck COMMAND tb_pwm --inject-mismatch 1000 --samples 2000)
set_tests_properties(rtl.tb.tb_pwm.safety_selfcheck PROPERTIES LABELS "rtl" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "nf_pwm safety: [^\n]*\nFAIL: 1 mismatch in [0-9]+ checks, first at check 1000 [^\n]*\n  inputs: [^\n]*\n[^\n]*\n  \\* a_both_on")
