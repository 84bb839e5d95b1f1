`default_nettype none
// A pipeline's valid bit and a side bit that travels with the data (the encoder's index mark),
// delayed one clock per stage: bit k of the outputs holds what entered k + 1 clocks ago. The valid
// bits are reset (no false output after reset); the side bits are data and are not.
module nf_valid_pipe #(
  parameter int Depth = 2
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  input  logic             side_i,
  output logic [Depth-1:0] valid_o,
  output logic [Depth-1:0] side_o
);

  logic [Depth-1:0] valid_d, valid_q, side_d, side_q;

  always_comb begin
    valid_d    = valid_q << 1;
    side_d     = side_q << 1;
    valid_d[0] = valid_i;
    side_d[0]  = side_i;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else begin
      valid_q <= valid_d;
    end
  end

  always_ff @(posedge clk_i) begin
    side_q <= side_d;
  end

  assign valid_o = valid_q;
  assign side_o  = side_q;

endmodule
`default_nettype wire
