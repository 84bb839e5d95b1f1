// The frame scanner's functions, for nf_frame_engine (nf_frame_asm is that engine on one port;
// included inside the module: the checksum step is called inside its processes, so that a
// simulator runs the CRC's eight steps only for a byte in the sum; a module of its own would be
// evaluated every clock).
// The specification: refmodel/serial/checksum.hpp and refmodel/serial/frame_asm.hpp.

  // Kinds, polynomials and initial values: nf_serial_pkg (refmodel/serial/serial_consts.json).
  function automatic logic [31:0] checksum_initial(logic [2:0] kind);
    checksum_initial = (kind == nf_serial_pkg::ChecksumCrc16Ccitt) ? 32'(nf_serial_pkg::Crc16Init)
                     : (kind == nf_serial_pkg::ChecksumCrc32Mpeg2) ? nf_serial_pkg::Crc32Init : 32'd0;
  endfunction

  function automatic logic [31:0] checksum_update(logic [2:0] kind, logic [31:0] state, logic [7:0] b);
    logic [31:0] v;
    logic [7:0]  sum;
    logic [8:0]  sum1;
    logic [15:0] c16;
    logic [31:0] c32;
    // Casts and masks, no constant part-selects: the call is inside the always_comb (Icarus
    // does not take part-selects in an always_* process).
    // Sum mod 255 without a compare after the add: the sum is >= 255 exactly when sum + 1 carries
    // out of 8 bits, and then sum - 255 is sum + 1's low byte.
    sum  = 8'(state & 32'h0000_00FF) + b;
    sum1 = 9'(state & 32'h0000_00FF) + 9'(b) + 9'd1;
    c16 = 16'(state) ^ (16'(b) << 8);
    c32 = state ^ (32'(b) << 24);
    for (int i = 0; i < 8; i++) begin
      c16 = ((c16 & 16'h8000) != 16'd0) ? ((c16 << 1) ^ nf_serial_pkg::Crc16Poly) : (c16 << 1);
      c32 = ((c32 & 32'h8000_0000) != 32'd0) ? ((c32 << 1) ^ nf_serial_pkg::Crc32Poly) : (c32 << 1);
    end
    case (kind)
      nf_serial_pkg::ChecksumSum256:     v = 32'(sum);                                    // mod 256
      nf_serial_pkg::ChecksumSum255:     v = {24'd0, (sum1 >= 9'd256) ? 8'(sum1) : sum};  // mod 255
      nf_serial_pkg::ChecksumXor8:       v = state ^ 32'(b);                              // XOR
      nf_serial_pkg::ChecksumCrc16Ccitt: v = 32'(c16);                                    // CRC-16/CCITT-FALSE
      nf_serial_pkg::ChecksumCrc32Mpeg2: v = c32;                                         // CRC-32/MPEG-2
      default:                           v = state;
    endcase
    checksum_update = v;
  endfunction

  // What the scanner asks of an offset k in the candidate frame, as one word of flags.
  localparam int KfSync = 0, KfAtCs = 1, KfCsFirst = 2, KfLast = 3, KfInSum = 4, KfZero = 5;
  localparam int KfEnd  = 6;  // k = 63: k + 1 wraps to 0 (only with a profile that is not valid)
  localparam int KfByte = 7;  // bits 14:7: the sync byte at k (0 beyond the fourth)
  // Shifts, no constant selects: it is called in the process (Icarus 11), so that a simulator
  // computes k + 1's flags only in a clock that moves k there.
  function automatic logic [14:0] k_flags(logic [5:0] k, logic [2:0] sync_len, logic [31:0] sync,
                                          logic [6:0] cs_start, logic [6:0] last_k, logic [5:0] from);
    k_flags = (15'(k < {3'd0, sync_len}) << KfSync) | (15'({1'b0, k} >= cs_start) << KfAtCs) |
              (15'({1'b0, k} == cs_start) << KfCsFirst) | (15'({1'b0, k} == last_k) << KfLast) |
              (15'(k >= from) << KfInSum) | (15'(k == 6'd0) << KfZero) | (15'(k == 6'd63) << KfEnd) |
              ((k >= 6'd4) ? 15'd0 : (15'(8'(sync >> {k, 3'b000})) << KfByte));
  endfunction
