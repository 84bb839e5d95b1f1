# Formal proofs of the FPGA blocks' safety properties (docs/formal.md): the asserts under
# `ifdef FORMAL in the RTL files, proven for all time by k-induction (nf_rtl_formal in
# cmake/NfRtl.cmake, formal/nf_formal.py). Every proof here runs in CI (label formal): each is
# sized to close in a few seconds; REPORT_ONLY ones are run by `formal-report` only.
set(rtl ${PROJECT_SOURCE_DIR}/rtl)

# nf_pwm with its legs: never both switches of a leg on, dead time, fault/enable/watchdog turn-off,
# duty clamp.
nf_rtl_formal(pwm TOP nf_pwm MAXSTEPS 12
              SOURCES ${rtl}/common/nf_sync2.sv ${rtl}/motor/nf_pwm_leg.sv ${rtl}/motor/nf_pwm.sv
              SELFCHECKS NF_SELFCHECK_PWM NF_SELFCHECK_PWM_LEG)
