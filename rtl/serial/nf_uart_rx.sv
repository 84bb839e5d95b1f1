`default_nettype none
// UART receiver (contract in DESIGN.md "Block contracts"; the specification is the model
// nf::ref::serial::UartRx, refmodel/serial/uart_rx.hpp, which states the behaviour in full).
// 16x oversampling on the ticks of nf_baud_gen, the line through nf_sync2, start-bit validation
// at mid-bit, majority of the samples at ticks 7, 8 and 9 of every bit, parity none/even/odd, one
// or two stop bits; flags travel with the byte. The byte is delivered at tick 9 of its last stop
// bit and the receiver hunts again at once (after a low last stop bit: once the line is high).
// time_i (extra, harmless at 0) is latched at tick 1 of the start bit and leaves as m_time_o.
module nf_uart_rx #(
  parameter int TimeWidth = 32
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 rxd_i,
  input  logic [23:0]          cfg_baud_inc_i,
  input  logic [1:0]           cfg_parity_i,
  input  logic                 cfg_stop2_i,
  input  logic [TimeWidth-1:0] time_i,
  output logic                 m_valid_o,
  output logic [7:0]           m_data_o,
  output logic                 m_frame_err_o,
  output logic                 m_parity_err_o,
  output logic                 m_break_o,
  output logic                 m_noise_o,
  output logic [TimeWidth-1:0] m_time_o
);

  typedef enum logic [1:0] {
    StIdle     = 2'd0,
    StReceive  = 2'd1,
    StWaitHigh = 2'd2
  } state_e;

  logic line, tick;

  nf_sync2 #(.Width(1), .ResetValue(1'b1)) u_sync (
    .clk_i,
    .rst_ni,
    .d_i (rxd_i),
    .q_o (line)
  );

  nf_baud_gen u_baud (
    .clk_i,
    .rst_ni,
    .inc_i   (cfg_baud_inc_i),
    .clear_i (1'b0),
    .tick_o  (tick)
  );

  state_e               state_q, state_d;
  logic [3:0]           phase_q, phase_d;      // ticks since tick 1 of the bit
  logic [3:0]           bit_q, bit_d;          // 0 start, 1..8 data, parity, stop bits
  logic                 s7_q, s7_d, s8_q, s8_d;  // the tick-7 and tick-8 samples
  logic                 parity_q, parity_d;    // XOR of the data bits and the parity bit
  logic                 stop_low_q, stop_low_d;
  logic                 any_high_q, any_high_d;
  logic                 noise_q, noise_d;
  logic [7:0]           data_q, data_d;
  logic                 valid_q, valid_d;
  logic                 ferr_q, ferr_d, perr_q, perr_d, brk_q, brk_d, noise_out_q, noise_out_d;
  logic [TimeWidth-1:0] time_q, time_d;

  logic       value, disagree, pe, odd;
  logic [3:0] last_bit;
  logic [7:0] data_shifted;

  // The bit's value and the configuration decode, outside the process (Icarus does not take
  // part-selects into an always_comb's sensitivity).
  assign pe           = (cfg_parity_i == 2'd1) || (cfg_parity_i == 2'd2);
  assign odd          = (cfg_parity_i == 2'd2);
  assign last_bit     = 4'd9 + {3'd0, pe} + {3'd0, cfg_stop2_i};
  assign value        = (s7_q & s8_q) | (s7_q & line) | (s8_q & line);
  assign disagree     = !((s7_q == s8_q) && (s8_q == line));
  assign data_shifted = {value, data_q[7:1]};

  always_comb begin
    state_d     = state_q;
    phase_d     = phase_q;
    bit_d       = bit_q;
    s7_d        = s7_q;
    s8_d        = s8_q;
    parity_d    = parity_q;
    stop_low_d  = stop_low_q;
    any_high_d  = any_high_q;
    noise_d     = noise_q;
    data_d      = data_q;
    valid_d     = 1'b0;
    ferr_d      = ferr_q;
    perr_d      = perr_q;
    brk_d       = brk_q;
    noise_out_d = noise_out_q;
    time_d      = time_q;

    if (tick) begin
      // Icarus 11 runs `unique case` as a plain case and prints a "sorry" for the qualifier, which
      // is there for Verilator and synthesis.
`ifdef __ICARUS__
      case (state_q)
`else
      unique case (state_q)
`endif
        StIdle: begin
          if (!line) begin
            state_d    = StReceive;
            phase_d    = 4'd0;
            bit_d      = 4'd0;
            parity_d   = 1'b0;
            stop_low_d = 1'b0;
            any_high_d = 1'b0;
            noise_d    = 1'b0;
            time_d     = time_i;
          end
        end
        StWaitHigh: begin
          if (line) state_d = StIdle;
        end
        StReceive: begin
          phase_d = phase_q + 4'd1;
          if (phase_d == 4'd0) bit_d = bit_q + 4'd1;
          if (phase_d == 4'd6) s7_d = line;
          if (phase_d == 4'd7) s8_d = line;
          if (phase_d == 4'd8) begin
            noise_d = noise_q | disagree;
            if (bit_q == 4'd0) begin
`ifndef NF_SELFCHECK_UART_RX  // formal.uart_rx's selfcheck: a receiver that never sees a false start
              if (value) state_d = StIdle;  // false start
`endif
            end else if (bit_q <= 4'd8) begin
              data_d     = data_shifted;
              parity_d   = parity_q ^ value;
              any_high_d = any_high_q | value;
            end else if (pe && (bit_q == 4'd9)) begin
              parity_d   = parity_q ^ value;
              any_high_d = any_high_q | value;
            end else begin  // a stop bit
              stop_low_d = stop_low_q | !value;
              any_high_d = any_high_q | value;
              if (bit_q == last_bit) begin
                valid_d     = 1'b1;
                ferr_d      = stop_low_d;
                perr_d      = pe && (parity_q != odd);
                brk_d       = !any_high_d;
                noise_out_d = noise_d;
                if (value) begin
                  state_d = StIdle;
                end else begin
                  state_d = StWaitHigh;  // last stop bit low: wait for the line to go high
                end
              end
            end
          end
        end
        default: state_d = StIdle;
      endcase
    end
  end

  // valid_q every clock; the rest changes only on a tick (the process above assigns them under
  // `if (tick)`): a clock enable, which a simulator skips between ticks.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) valid_q <= 1'b0;
    else         valid_q <= valid_d;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q     <= StIdle;
      phase_q     <= 4'd0;
      bit_q       <= 4'd0;
      s7_q        <= 1'b0;
      s8_q        <= 1'b0;
      parity_q    <= 1'b0;
      stop_low_q  <= 1'b0;
      any_high_q  <= 1'b0;
      noise_q     <= 1'b0;
      data_q      <= 8'd0;
      ferr_q      <= 1'b0;
      perr_q      <= 1'b0;
      brk_q       <= 1'b0;
      noise_out_q <= 1'b0;
      time_q      <= '0;
    end else if (tick) begin
      state_q     <= state_d;
      phase_q     <= phase_d;
      bit_q       <= bit_d;
      s7_q        <= s7_d;
      s8_q        <= s8_d;
      parity_q    <= parity_d;
      stop_low_q  <= stop_low_d;
      any_high_q  <= any_high_d;
      noise_q     <= noise_d;
      data_q      <= data_d;
      ferr_q      <= ferr_d;
      perr_q      <= perr_d;
      brk_q       <= brk_d;
      noise_out_q <= noise_out_d;
      time_q      <= time_d;
    end
  end

  assign m_valid_o      = valid_q;
  assign m_data_o       = data_q;
  assign m_frame_err_o  = ferr_q;
  assign m_parity_err_o = perr_q;
  assign m_break_o      = brk_q;
  assign m_noise_o      = noise_out_q;
  assign m_time_o       = time_q;

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.uart_rx (Yosys, k-induction), and
  // checked every clock by tb_uart_rx (Verilator --assert). f_low_q: the line (after its
  // synchronizer) was low in some clock since the last byte out (or reset); f_ticks_q: 16x ticks
  // since the start bit was detected (8 bits, wrapping), f_last_q: the stop bit the frame ends
  // with (the configuration of the last clock), f_pe_q: parity on in the last clock.
  // NF_SELFCHECK_UART_RX breaks the receiver (no start-bit check: a glitch on an idle line starts a
  // byte), which the proof must catch.
  logic       f_low_q, f_pe_q;
  logic [7:0] f_ticks_q;
  logic [3:0] f_last_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_low_q <= 1'b0;
      f_ticks_q <= 8'd0;
      f_last_q <= 4'd9;
      f_pe_q <= 1'b0;
    end else begin
      f_low_q <= !m_valid_o && (f_low_q || !line);
      if (tick && state_q == StIdle && !line) f_ticks_q <= 8'd0;
      else if (tick) f_ticks_q <= f_ticks_q + 8'd1;
      f_last_q <= last_bit;
      f_pe_q <= pe;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // No byte out while the line stays idle: every byte follows a low line since the last one.
      if (m_valid_o) assert (f_low_q);
      // A byte out only after the sample of its last stop bit: tick 9 of bit 9 + parity + stop2
      // (bit 0 the start bit), counted in ticks from the start bit's detection.
      if (m_valid_o) assert (f_ticks_q == {f_last_q, 4'd8} && f_last_q >= 4'd9);
      // A parity error only with parity on.
      if (m_valid_o && m_parity_err_o) assert (f_pe_q);
      // Induction strengthening: the state is one of the three; receiving, the bit and phase
      // counters are the monitor's tick count; a byte out leaves the receiver not receiving; past
      // the start bit's check (and from a low tick-7 or tick-8 sample on) the line was low; a
      // start bit that passed its check had a low tick-7 or tick-8 sample.
      assert (state_q != 2'd3);
      if (state_q == StReceive) assert (f_ticks_q == {bit_q, phase_q});
      if (m_valid_o) assert (state_q != StReceive);
      if (state_q == StReceive && (bit_q != 4'd0 || phase_q >= 4'd9)) assert (f_low_q);
      if (state_q == StReceive && bit_q == 4'd0 && phase_q >= 4'd6 && !s7_q) assert (f_low_q);
      if (state_q == StReceive && bit_q == 4'd0 && phase_q >= 4'd7 && !s8_q) assert (f_low_q);
      if (state_q == StReceive && bit_q == 4'd0 && phase_q >= 4'd8) assert (!(s7_q && s8_q));
    end
  end
`endif

endmodule
`default_nettype wire
