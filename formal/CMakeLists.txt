# Formal proofs of the FPGA blocks' safety properties (docs/formal.md): the asserts under
# `ifdef FORMAL in the RTL files, proven for all time by k-induction (nf_rtl_formal in
# cmake/NfRtl.cmake, formal/nf_formal.py). Every proof here runs in CI (label formal): each is
# sized to close in a few seconds; REPORT_ONLY ones are run by `formal-report` only.
set(rtl ${PROJECT_SOURCE_DIR}/rtl)

# nf_pwm with its legs: never both switches of a leg on, dead time, fault/enable/watchdog turn-off,
# duty clamp.
nf_rtl_formal(pwm TOP nf_pwm MAXSTEPS 12
              SOURCES ${NF_PWM_PKG_SV} ${rtl}/common/nf_sync2.sv ${rtl}/motor/nf_pwm_leg.sv ${rtl}/motor/nf_pwm.sv
              SELFCHECKS NF_SELFCHECK_PWM NF_SELFCHECK_PWM_LEG)
# nf_fifo with its default parameters (8-bit words, 16 deep; the properties do not look at the data,
# and the frame FIFO's proof has it 64 deep): occupancy, no read from empty, losses flagged.
nf_rtl_formal(fifo TOP nf_fifo MAXSTEPS 24 SOURCES ${rtl}/serial/nf_fifo.sv SELFCHECKS NF_SELFCHECK_FIFO)
# The frame FIFO with its two nf_fifo (64 words, 8 times): the same for both, frames dropped whole.
nf_rtl_formal(frame_fifo TOP nf_frame_fifo MAXSTEPS 8
              SOURCES ${NF_TOP_PKG_SV} ${rtl}/serial/nf_fifo.sv ${rtl}/top/nf_frame_fifo.sv SELFCHECKS NF_SELFCHECK_FRAME_FIFO)
# The watchdog: a prescaler of 4 us per ms in CI (the same logic; the 1000 of the board in the
# report-only proof below, about 40 s).
nf_rtl_formal(watchdog TOP nf_watchdog PARAMS UsPerMs=4 MAXSTEPS 16
              SOURCES ${NF_TOP_PKG_SV} ${rtl}/top/nf_watchdog.sv SELFCHECKS NF_SELFCHECK_WATCHDOG)
nf_rtl_formal(watchdog_1000 TOP nf_watchdog MAXSTEPS 4 SOURCES ${NF_TOP_PKG_SV} ${rtl}/top/nf_watchdog.sv REPORT_ONLY)
# Interrupts: the events and edges that set the status bits, irq_o; the w1c bits in nf_regs.
nf_rtl_formal(irq TOP nf_irq MAXSTEPS 6 SOURCES ${rtl}/top/nf_irq.sv SELFCHECKS NF_SELFCHECK_IRQ)
nf_rtl_formal(regs TOP nf_regs MAXSTEPS 6 SOURCES ${NF_REGS_SV} SELFCHECKS NF_SELFCHECK_REGS)
# The UART receiver with its synchronizer and baud generator: no byte from an idle line, a byte
# only at its last stop bit's sample.
nf_rtl_formal(uart_rx TOP nf_uart_rx MAXSTEPS 24
              SOURCES ${NF_SERIAL_PKG_SV} ${rtl}/common/nf_sync2.sv ${rtl}/serial/nf_baud_gen.sv ${rtl}/serial/nf_uart_rx.sv
              SELFCHECKS NF_SELFCHECK_UART_RX)
# The EMIF bridge: under the pin contract (the harness's assumptions), exactly one register strobe
# per bus access, of its kind, with its address and data, and a read's data on the pins; with no
# assumption at all, never a strobe without an access and never two in one.
nf_rtl_formal(emif_bridge TOP nf_emif_bridge_fv MAXSTEPS 16
              SOURCES ${rtl}/common/nf_sync2.sv ${rtl}/top/nf_emif_bridge.sv nf_emif_bridge_fv.sv
              SELFCHECKS NF_SELFCHECK_EMIF_BRIDGE)
nf_rtl_formal(emif_bridge_pins TOP nf_emif_bridge MAXSTEPS 16
              SOURCES ${rtl}/common/nf_sync2.sv ${rtl}/top/nf_emif_bridge.sv SELFCHECKS NF_SELFCHECK_EMIF_PINS)
# The same irq proof by the second engine, yosys-smtbmc with z3: a cross-check of the flow on a
# block small enough for it (z3 4.8.12 did not finish step 0 of nf_fifo, nf_watchdog, nf_regs or
# nf_pwm within 100 s, which sat proves in a second or two: docs/formal.md).
nf_rtl_formal(irq_smtbmc TOP nf_irq ENGINE smtbmc MAXSTEPS 6 SOURCES ${rtl}/top/nf_irq.sv
              SELFCHECKS NF_SELFCHECK_IRQ)
# The timebase: time_o moves by one every ClkPerUs clocks, the 32-bit wrap included (4.3x10^11
# clocks, out of any simulation's reach: docs/coverage.md). With the board's 100 and, for the
# selfcheck's counterexample to be shallow, with 4.
nf_rtl_formal(timebase TOP nf_timebase MAXSTEPS 8 SOURCES ${NF_TOP_PKG_SV} ${rtl}/top/nf_timebase.sv)
nf_rtl_formal(timebase_4 TOP nf_timebase PARAMS ClkPerUs=4 MAXSTEPS 12 SOURCES ${NF_TOP_PKG_SV} ${rtl}/top/nf_timebase.sv
              SELFCHECKS NF_SELFCHECK_TIMEBASE)
