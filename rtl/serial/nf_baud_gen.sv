`default_nettype none
// Baud generator of the UART receiver and transmitter: a 24-bit phase accumulator adding inc_i
// every clock; its carry, registered, is tick_o, the 16x oversampling tick (rate f_clk * inc_i /
// 2^24; the register keeps the carry chain out of the users' paths). clear_i holds the tick at 0
// and the accumulator at inc_i, one step ahead, which the tick register takes back (the
// transmitter while idle: its first tick comes ceil(2^24 / inc) clocks after the start bit begins).
// Model: nf::ref::serial::BaudGen (refmodel/serial/baud_gen.hpp).
module nf_baud_gen (
  input  logic                                  clk_i,
  input  logic                                  rst_ni,
  input  logic [nf_serial_pkg::BaudAccBits-1:0] inc_i,  // nf_serial_pkg (serial_consts.json)
  input  logic                                  clear_i,
  output logic                                  tick_o
);

  logic [nf_serial_pkg::BaudAccBits-1:0] acc_q, acc_d, sum;
  logic        carry, tick_q, tick_d;

  assign {carry, sum} = {1'b0, acc_q} + {1'b0, inc_i};

  always_comb begin
    acc_d  = clear_i ? inc_i : sum;
    tick_d = !clear_i && carry;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      acc_q  <= '0;
      tick_q <= 1'b0;
    end else begin
      acc_q  <= acc_d;
      tick_q <= tick_d;
    end
  end

  assign tick_o = tick_q;

endmodule
`default_nettype wire
