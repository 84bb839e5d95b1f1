`default_nettype none
// UART transmitter for the output port: 8 data bits LSB first, parity none/even/odd
// (cfg_parity_i as nf_uart_rx), one or two stop bits, the 16x ticks of nf_baud_gen (cleared while
// idle, so every bit lasts 16 ticks from the start bit on), a valid/ready byte input.
// s_ready_o is high while idle; a byte taken at an edge starts its start bit after that edge.
// Model: nf::ref::serial::UartTx (refmodel/serial/uart_tx.hpp).
module nf_uart_tx (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [23:0] cfg_baud_inc_i,
  input  logic [1:0]  cfg_parity_i,
  input  logic        cfg_stop2_i,
  input  logic        s_valid_i,
  input  logic [7:0]  s_data_i,
  output logic        s_ready_o,
  output logic        txd_o,
  output logic        busy_o
);

  logic tick;
  logic busy_q, busy_d;

  nf_baud_gen u_baud (
    .clk_i,
    .rst_ni,
    .inc_i   (cfg_baud_inc_i),
    .clear_i (!busy_q),
    .tick_o  (tick)
  );

  logic [3:0]  phase_q, phase_d;  // ticks into the bit
  logic [3:0]  bit_q, bit_d;      // the bit on the line: 0 start, 1..8 data, parity, stops
  logic [10:0] shift_q, shift_d;  // the bits after the current one, next in bit 0
  logic        txd_q, txd_d;

  logic        pe, parity_bit, next_bit;
  logic [3:0]  last_bit;
  logic [10:0] load, shifted;

  // Outside the process (Icarus does not take part-selects into an always_comb's sensitivity).
  assign pe         = (cfg_parity_i == 2'd1) || (cfg_parity_i == 2'd2);
  assign parity_bit = (^s_data_i) ^ (cfg_parity_i == 2'd2);
  assign last_bit   = 4'd9 + {3'd0, pe} + {3'd0, cfg_stop2_i};
  assign load       = {2'b11, pe ? parity_bit : 1'b1, s_data_i};
  assign shifted    = {1'b1, shift_q[10:1]};
  assign next_bit   = shift_q[0];

  always_comb begin
    busy_d  = busy_q;
    phase_d = phase_q;
    bit_d   = bit_q;
    shift_d = shift_q;
    txd_d   = txd_q;
    if (!busy_q) begin
      if (s_valid_i) begin
        busy_d  = 1'b1;
        phase_d = 4'd0;
        bit_d   = 4'd0;
        shift_d = load;
        txd_d   = 1'b0;  // the start bit
      end
    end else if (tick) begin
      phase_d = phase_q + 4'd1;
      if (phase_q == 4'd15) begin
        if (bit_q == last_bit) begin
          busy_d = 1'b0;
          txd_d  = 1'b1;
        end else begin
          bit_d   = bit_q + 4'd1;
          txd_d   = next_bit;
          shift_d = shifted;
        end
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q  <= 1'b0;
      phase_q <= 4'd0;
      bit_q   <= 4'd0;
      shift_q <= 11'd0;
      txd_q   <= 1'b1;
    end else begin
      busy_q  <= busy_d;
      phase_q <= phase_d;
      bit_q   <= bit_d;
      shift_q <= shift_d;
      txd_q   <= txd_d;
    end
  end

  assign s_ready_o = !busy_q;
  assign txd_o     = txd_q;
  assign busy_o    = busy_q;

endmodule
`default_nettype wire
