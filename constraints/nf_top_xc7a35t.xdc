## Core board constraints for nf_board (rtl/top/generated/nf_board.sv) on an xc7a35t (FGG484 package
## assumed). The "BEGIN pins" block is generated from rtl/top/pins.json (docs/fpga-flow.md "The top");
## the timing below it is written by hand, and every port it names must be in the table.
##
## THE PACKAGE PINS BELOW ARE A PLACEHOLDER until the core board's pinout is fixed: they are
## plausible (the clock on a clock-capable MRCC pin, each interface kept within one bank) but were
## chosen without the board schematic, and no vendor tool has run this file (there is none on
## the development machines; the CI checks the RTL with Yosys only). Check every PACKAGE_PIN
## against the schematic and run Vivado's DRC before the first bitstream.
## The I/O standards, the clock, the false paths and the bus timing are the design's and hold
## whatever pins are chosen.

## BEGIN pins: generated from rtl/top/pins.json by scripts/gen_pins.py (target pins_files): do not edit
## ---- Clock (100 MHz oscillator), reset (board supervisor, active low, asynchronous) --------------
set_property -dict {PACKAGE_PIN R4 IOSTANDARD LVCMOS33} [get_ports clk_i]
set_property -dict {PACKAGE_PIN T3 IOSTANDARD LVCMOS33} [get_ports rst_ni]
create_clock -name clk100 -period 10.000 -waveform {0.000 5.000} [get_ports clk_i]

## ---- DSP EMIF (C6748-class EMIFA, asynchronous mode, 16 bits, word addresses) --------------------
set_property -dict {PACKAGE_PIN AA1 IOSTANDARD LVCMOS33} [get_ports emif_ce_ni]
set_property -dict {PACKAGE_PIN AB1 IOSTANDARD LVCMOS33} [get_ports emif_oe_ni]
set_property -dict {PACKAGE_PIN AB2 IOSTANDARD LVCMOS33} [get_ports emif_we_ni]
set_property -dict {PACKAGE_PIN Y3  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[0]}]
set_property -dict {PACKAGE_PIN Y2  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[1]}]
set_property -dict {PACKAGE_PIN W2  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[2]}]
set_property -dict {PACKAGE_PIN W1  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[3]}]
set_property -dict {PACKAGE_PIN V2  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[4]}]
set_property -dict {PACKAGE_PIN U2  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[5]}]
set_property -dict {PACKAGE_PIN U1  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[6]}]
set_property -dict {PACKAGE_PIN T1  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[7]}]
set_property -dict {PACKAGE_PIN R2  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[8]}]
set_property -dict {PACKAGE_PIN R3  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[9]}]
set_property -dict {PACKAGE_PIN P1  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[10]}]
set_property -dict {PACKAGE_PIN N2  IOSTANDARD LVCMOS33} [get_ports {emif_a_i[11]}]
set_property -dict {PACKAGE_PIN AA4 IOSTANDARD LVCMOS33} [get_ports {emif_d_io[0]}]
set_property -dict {PACKAGE_PIN AB5 IOSTANDARD LVCMOS33} [get_ports {emif_d_io[1]}]
set_property -dict {PACKAGE_PIN AA5 IOSTANDARD LVCMOS33} [get_ports {emif_d_io[2]}]
set_property -dict {PACKAGE_PIN AB6 IOSTANDARD LVCMOS33} [get_ports {emif_d_io[3]}]
set_property -dict {PACKAGE_PIN AB7 IOSTANDARD LVCMOS33} [get_ports {emif_d_io[4]}]
set_property -dict {PACKAGE_PIN AA6 IOSTANDARD LVCMOS33} [get_ports {emif_d_io[5]}]
set_property -dict {PACKAGE_PIN Y6  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[6]}]
set_property -dict {PACKAGE_PIN Y4  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[7]}]
set_property -dict {PACKAGE_PIN W5  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[8]}]
set_property -dict {PACKAGE_PIN W6  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[9]}]
set_property -dict {PACKAGE_PIN V4  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[10]}]
set_property -dict {PACKAGE_PIN V5  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[11]}]
set_property -dict {PACKAGE_PIN U5  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[12]}]
set_property -dict {PACKAGE_PIN U6  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[13]}]
set_property -dict {PACKAGE_PIN T5  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[14]}]
set_property -dict {PACKAGE_PIN T6  IOSTANDARD LVCMOS33} [get_ports {emif_d_io[15]}]
set_property -dict {PACKAGE_PIN AA3 IOSTANDARD LVCMOS33} [get_ports emif_wait_o]
set_property -dict {PACKAGE_PIN AB3 IOSTANDARD LVCMOS33} [get_ports irq_o]

## ---- Serial lines (3.3 V UART transceivers) ------------------------------------------------------
set_property -dict {PACKAGE_PIN H13 IOSTANDARD LVCMOS33} [get_ports fog_rxd_i]
set_property -dict {PACKAGE_PIN G13 IOSTANDARD LVCMOS33} [get_ports incl_rxd_i]
set_property -dict {PACKAGE_PIN J14 IOSTANDARD LVCMOS33} [get_ports compass_rxd_i]
set_property -dict {PACKAGE_PIN H14 IOSTANDARD LVCMOS33} [get_ports gps_rxd_i]
set_property -dict {PACKAGE_PIN J15 IOSTANDARD LVCMOS33} [get_ports spare_rxd_i]
set_property -dict {PACKAGE_PIN H15 IOSTANDARD LVCMOS33} [get_ports host_rxd_i]
set_property -dict {PACKAGE_PIN G15 IOSTANDARD LVCMOS33} [get_ports host_txd_o]
## An idle UART line is high: keep an unconnected receiver quiet.
set_property PULLUP true [get_ports {fog_rxd_i incl_rxd_i compass_rxd_i gps_rxd_i spare_rxd_i host_rxd_i}]

## ---- Encoder: dual SPI ADC and the index mark ----------------------------------------------------
set_property -dict {PACKAGE_PIN K13 IOSTANDARD LVCMOS33} [get_ports adc_cs_no]
set_property -dict {PACKAGE_PIN K14 IOSTANDARD LVCMOS33} [get_ports adc_sclk_o]
set_property -dict {PACKAGE_PIN L13 IOSTANDARD LVCMOS33} [get_ports adc_sdo_a_i]
set_property -dict {PACKAGE_PIN L14 IOSTANDARD LVCMOS33} [get_ports adc_sdo_b_i]
set_property -dict {PACKAGE_PIN M13 IOSTANDARD LVCMOS33} [get_ports enc_index_i]

## ---- H-bridge gates, over-current comparator -----------------------------------------------------
set_property -dict {PACKAGE_PIN M15 IOSTANDARD LVCMOS33} [get_ports pwm_ah_o]
set_property -dict {PACKAGE_PIN M16 IOSTANDARD LVCMOS33} [get_ports pwm_al_o]
set_property -dict {PACKAGE_PIN N13 IOSTANDARD LVCMOS33} [get_ports pwm_bh_o]
set_property -dict {PACKAGE_PIN N14 IOSTANDARD LVCMOS33} [get_ports pwm_bl_o]
set_property -dict {PACKAGE_PIN P14 IOSTANDARD LVCMOS33} [get_ports motor_fault_ni]
## Gate drivers must see "off" while the FPGA is unconfigured: the board has pull-downs on the gate
## lines; the comparator's open-drain output needs a pull-up (a missing one reads as a fault).
set_property PULLUP true [get_ports motor_fault_ni]
set_property PULLDOWN true [get_ports {pwm_ah_o pwm_al_o pwm_bh_o pwm_bl_o}]

## ---- Watchdog ------------------------------------------------------------------------------------
set_property -dict {PACKAGE_PIN P15 IOSTANDARD LVCMOS33} [get_ports wdog_expired_o]

## ---- Asynchronous inputs: each goes into a 2-flop synchronizer (nf_sync2) or the reset synchronizer;
## there is no timing relation to clk100 to meet.
set_false_path -from [get_ports rst_ni]
set_false_path -from [get_ports {emif_ce_ni emif_oe_ni emif_we_ni}]
set_false_path -from [get_ports {fog_rxd_i incl_rxd_i compass_rxd_i gps_rxd_i spare_rxd_i host_rxd_i}]
set_false_path -from [get_ports enc_index_i]
set_false_path -from [get_ports motor_fault_ni]
## END pins
## The synchronizer flops carry (* ASYNC_REG = "TRUE" *) in the RTL (nf_sync2, nf_reset_sync), which
## keeps each pair together and out of SRLs.

## ---- EMIF bus timing --------------------------------------------------------------------------------
## The assumed protocol (docs/fpga-flow.md "The top"): the DSP drives address (and write data)
## before it pulls ce_n and its strobe low and holds them until after the strobe ends; the FPGA
## samples them in the clock where the synchronized strobe is first seen, i.e. 2 to 3 clocks
## (20-30 ns) after they settled. So the address and data inputs are not captured on a known edge
## but are stable for two clocks before capture: it is enough that the pad-to-flop path is shorter
## than one clock. Written as an input delay of 5 ns on clk100 (5 ns left for the pad and routing)
## so that the tool keeps the path short; it is a budget, not a datasheet figure.
set_input_delay -clock clk100 -max 5.000 [get_ports {emif_a_i[*] emif_d_io[*]}]
set_input_delay -clock clk100 -min 0.000 [get_ports {emif_a_i[*] emif_d_io[*]}]
## Read data: the bridge loads d from a register one clock before it lowers wait, and the DSP
## (asynchronous mode with extended wait) ends its strobe, and latches d, only several EMIF cycles
## after it has seen wait low (C6748: 4 EMIF cycles from wait deasserted to the strobe's end).
## So d and wait need only leave the FPGA within a clock: an output delay of 2 ns (8 ns for the
## clock-to-pad path).
set_output_delay -clock clk100 -max 2.000 [get_ports {emif_d_io[*] emif_wait_o irq_o}]
set_output_delay -clock clk100 -min 0.000 [get_ports {emif_d_io[*] emif_wait_o irq_o}]
## The data bus output enable follows the raw oe_n and ce_n pins through one gate (the FPGA lets go
## of the bus as soon as the DSP ends its read, not two synchronizer clocks later): a pin-to-pin
## path, bounded so the bus turns around within the DSP's read hold / turnaround time.
set_max_delay -datapath_only -from [get_ports {emif_oe_ni emif_ce_ni}] -to [get_ports {emif_d_io[*]}] 12.000

## ---- Other outputs: registered, with no timing relation the far end relies on at this scale
## (UART at <= 921600 baud, gates at 20 kHz with dead time in clocks, SPI at 25 MHz: the ADC's
## sdo is sampled two clocks after the falling sclk edge that shifts it, so the round trip has
## 20 ns).
set_false_path -to [get_ports {host_txd_o pwm_ah_o pwm_al_o pwm_bh_o pwm_bl_o wdog_expired_o}]
set_output_delay -clock clk100 -max 2.000 [get_ports {adc_cs_no adc_sclk_o}]
set_output_delay -clock clk100 -min 0.000 [get_ports {adc_cs_no adc_sclk_o}]
set_input_delay -clock clk100 -max 5.000 [get_ports {adc_sdo_a_i adc_sdo_b_i}]
set_input_delay -clock clk100 -min 0.000 [get_ports {adc_sdo_a_i adc_sdo_b_i}]

## ---- Configuration ----------------------------------------------------------------------------------
set_property CFGBVS VCCO [current_design]
set_property CONFIG_VOLTAGE 3.3 [current_design]
set_property BITSTREAM.GENERAL.COMPRESS TRUE [current_design]
