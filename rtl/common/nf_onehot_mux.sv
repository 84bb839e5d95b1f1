`default_nettype none
// A multiplexer on a one-hot select: out_o = in_i's slice j (bits W*j+W-1 .. W*j) for the one set
// bit j of sel_i (0 if none is set; the OR of the selected slices if several are). One AND-OR
// level per input, no binary decode or index arithmetic: the select is a register in its users
// (nf_frame_engine's slots), so the choice is one or two LUT levels deep.
module nf_onehot_mux #(
  parameter int N = 2,
  parameter int W = 1
) (
  input  logic [N-1:0]   sel_i,
  input  logic [N*W-1:0] in_i,
  output logic [W-1:0]   out_o
);

  always_comb begin
    out_o = '0;
    for (int j = 0; j < N; j++) out_o = out_o | (in_i[j * W +: W] & {W{sel_i[j]}});
  end

endmodule
`default_nettype wire
