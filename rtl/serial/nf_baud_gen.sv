`default_nettype none
// Baud generator of the UART receiver and transmitter: a 24-bit phase accumulator adding inc_i
// every clock; its carry is tick_o, the 16x oversampling tick (rate f_clk * inc_i / 2^24).
// clear_i holds the accumulator at 0 (the transmitter while idle, so its bits start on the grid).
// Model: nf::ref::serial::BaudGen (refmodel/serial/baud_gen.hpp).
module nf_baud_gen (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [23:0] inc_i,
  input  logic        clear_i,
  output logic        tick_o
);

  logic [23:0] acc_q, acc_d, sum;
  logic        carry;

  assign {carry, sum} = {1'b0, acc_q} + {1'b0, inc_i};
  assign tick_o = carry;

  always_comb begin
    acc_d = clear_i ? 24'd0 : sum;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      acc_q <= 24'd0;
    end else begin
      acc_q <= acc_d;
    end
  end

endmodule
`default_nettype wire
