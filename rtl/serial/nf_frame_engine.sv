`default_nettype none
// Frame engine: the frame assemblers of NPorts receive ports in one time-shared scanner. The bytes
// of a serial port arrive hundreds of clocks apart (921600 baud: 1085 clocks at 100 MHz), so one
// scanner serves the ports in turn, one port a clock (slot 0, 1, ..., NPorts - 1, 0, ...), and
// every port's rings share one block RAM. Each port behaves exactly as an nf_frame_asm that sees a
// clock edge only in its slot: the same profile, scan, checksum, counter and overflow rules
// (refmodel/serial/frame_asm.hpp), at 1/NPorts of the rate: a port takes at most one byte and
// sends at most one frame byte every NPorts clocks.
//   - s_ready_o[j] is high only in the clock before port j's edge (and while its ring has room):
//     port j's FIFO pops at that edge, as it would with a stand-alone assembler.
//   - The frame bytes of every port leave on one stream: m_valid_o for one clock per byte, with
//     m_port_o the port (a port's frame: frame_len bytes, one every NPorts clocks). m_port_o is the
//     port of the last edge's slot in every clock; m_data_o, m_first_o, m_last_o and m_time_o hold
//     the last byte sent (of any port) while m_valid_o is low.
//   - Port j's counters change at the edge after its slot's edge (they are added from registered
//     increments, off the scanner's path).
// Two stages, both in every clock:
//   P (prepare) for the next slot's port, from its context (which its last slot left, NPorts - 1
//     edges ago) and its profile: the ring read at s + k, s + k itself, wr - 1, the ring's room,
//     k's flags and the profile's derived values, all registered;
//   E (execute) for this slot's port: nf_frame_asm's decision on these registers, the byte from the
//     ring and the port's input; its new context goes to the end of the rotation.
// The contexts (state, pointers, checksum, frame time: 87 bits) rotate through NPorts registers, so
// the one in slot is always at the head, with no multiplexer; the profile of the port two slots
// ahead is taken into a register (the profile is constant while bytes come in, as for
// nf_frame_asm: it is seen two clocks late). The ring: NPorts x 64 entries of {gap, err, time,
// data}, written by E at {port, wr} and read by P at {next port, s + k}: two ports, never one entry.
// Model: nf::ref::serial::FrameEngine (refmodel/serial/frame_engine.hpp).
module nf_frame_engine #(
  parameter int NPorts     = 6,
  parameter int TimeWidth  = 32,
  parameter int CountWidth = 32
) (
  input  logic                                 clk_i,
  input  logic                                 rst_ni,
  // Bytes in, per port (from its receive FIFO). A vector of per-port fields holds port j's in
  // its j-th slice (Yosys 0.23 takes no packed arrays of vectors in ports).
  input  logic [NPorts-1:0]                    s_valid_i,
  output logic [NPorts-1:0]                    s_ready_o,
  input  logic [NPorts*8-1:0]                  s_data_i,          // port j in bits 8j+7..8j
  input  logic [NPorts*TimeWidth-1:0]          s_time_i,
  input  logic [NPorts-1:0]                    s_err_i,
  input  logic [NPorts-1:0]                    s_gap_i,
  // The profiles, per port (as nf_frame_asm's cfg_*).
  input  logic [NPorts*32-1:0]                 cfg_sync_i,
  input  logic [NPorts*3-1:0]                  cfg_sync_len_i,
  input  logic [NPorts*7-1:0]                  cfg_frame_len_i,
  input  logic [NPorts*3-1:0]                  cfg_checksum_i,
  input  logic [NPorts*6-1:0]                  cfg_checksum_from_i,
  // Good frames out, every port on one stream.
  output logic                                 m_valid_o,
  output logic [$clog2(NPorts)-1:0]            m_port_o,
  output logic [7:0]                           m_data_o,
  output logic                                 m_first_o,
  output logic                                 m_last_o,
  output logic [TimeWidth-1:0]                 m_time_o,
  // Counters per port (wrapping).
  output logic [NPorts*CountWidth-1:0]         cnt_good_o,
  output logic [NPorts*CountWidth-1:0]         cnt_checksum_o,
  output logic [NPorts*CountWidth-1:0]         cnt_skipped_o,
  output logic [NPorts*CountWidth-1:0]         cnt_overrun_o,
  output logic [NPorts*CountWidth-1:0]         cnt_line_err_o
);

  localparam int EntryWidth = TimeWidth + 10;  // {gap, err, time, data}
  localparam int PortW      = $clog2(NPorts);
  localparam int RingAddrW  = PortW + 6;
  localparam logic [PortW-1:0] LastPort = PortW'(NPorts - 1);

  // The checksums (refmodel/serial/checksum.hpp) and k's flags.
`include "nf_frame_scan.svh"

  // ---- The slot and the rotating contexts ---------------------------------------------------------

  typedef struct packed {
    logic                 emit;    // sending a good frame (else scanning)
    logic                 took;    // a byte was taken at the port's last edge
    logic [6:0]           wr;      // write pointer (7 bits: full vs empty)
    logic [6:0]           s;       // candidate frame start
    logic [5:0]           k;       // offset in the candidate (or in the frame being sent)
    logic [31:0]          cs;      // checksum register
    logic                 cs_ok;   // the checksum bytes so far matched
    logic [TimeWidth-1:0] ftime;   // time of the byte at s
  } ctx_t;

  logic [PortW-1:0] slot_q, slot_next, slot_ahead2;  // the port of this clock's edge, of the next, of the one after
  localparam int CtxW = TimeWidth + 55;  // $bits(ctx_t), which Yosys 0.23 does not take (checked below)
  // The contexts as one vector (Yosys 0.23 takes an unpacked array of them for a memory): the
  // context of port slot + i in slice i.
  logic [NPorts*CtxW-1:0] ctx_q;
  ctx_t             ctx_d;                            // E's result for port slot
  ctx_t             c;                                // ctx_q[0]: port slot's
  /* verilator lint_off UNUSEDSIGNAL */
  ctx_t             c1;                               // ctx_q[1]: port slot_next's (P reads wr, s, k)
  /* verilator lint_on UNUSEDSIGNAL */

  // The fields, outside the processes (Icarus 11 takes no member or part selects into an
  // always_comb's sensitivity).
  logic                 c_emit, c_took, c_cs_ok;
  logic [6:0]           c_wr, c_s, n_wr, n_s;
  logic [5:0]           c_k, n_k;
  logic [31:0]          c_cs;
  logic [TimeWidth-1:0] c_ftime;
  // E's new context, field by field.
  logic                 emit_d, cs_ok_d;
  logic [6:0]           wr_d, s_d;
  logic [5:0]           k_d;
  logic [31:0]          cs_d;
  logic [TimeWidth-1:0] ftime_d;

  assign c       = ctx_q[0 +: CtxW];
  assign c1      = ctx_q[CtxW +: CtxW];
  assign c_emit  = c.emit;
  assign c_took  = c.took;
  assign c_wr    = c.wr;
  assign c_s     = c.s;
  assign c_k     = c.k;
  assign c_cs    = c.cs;
  assign c_cs_ok = c.cs_ok;
  assign c_ftime = c.ftime;
  assign n_wr    = c1.wr;
  assign n_s     = c1.s;
  assign n_k     = c1.k;
  assign ctx_d   = {emit_d, take, wr_d, s_d, k_d, cs_d, cs_ok_d, ftime_d};  // ctx_t's field order

  assign slot_next   = (slot_q == LastPort) ? '0 : slot_q + 1'b1;
  assign slot_ahead2 = (slot_next == LastPort) ? '0 : slot_next + 1'b1;

  // ---- The ring: every port's 64 entries in one memory -------------------------------------------

  // Written by E for port slot (the byte it takes), read by P for port slot_next: two ports, so
  // a read never meets the write of its own entry (no_rw_check: no read-first emulation).
  (* no_rw_check *) logic [EntryWidth-1:0] ring_q [2 ** RingAddrW];
  logic                  take;
  logic [EntryWidth-1:0] wr_entry, rd_mem_q;
  logic [6:0]            p_ahead;  // s + k of port slot_next

  assign p_ahead = n_s + {1'b0, n_k};

  always_ff @(posedge clk_i) begin
    if (take) ring_q[{slot_q, c_wr[5:0]}] <= wr_entry;
    rd_mem_q <= ring_q[{slot_next, p_ahead[5:0]}];
  end

  // ---- P: the profile two slots ahead, then the next slot's prepared values ----------------------

  logic [31:0] pf_sync_q;
  logic [2:0]  pf_sync_len_q, pf_checksum_q;
  logic [6:0]  pf_frame_len_q;
  logic [5:0]  pf_from_q;
  logic [2:0]  pf_cs_size;
  logic [6:0]  pf_last_k, pf_cs_start;

  assign pf_cs_size  = (pf_checksum_q == nf_serial_pkg::ChecksumCrc16Ccitt) ? 3'd2
                     : (pf_checksum_q == nf_serial_pkg::ChecksumCrc32Mpeg2) ? 3'd4 : 3'd1;
  assign pf_last_k   = pf_frame_len_q - 7'd1;
  assign pf_cs_start = pf_frame_len_q - {4'd0, pf_cs_size};

  // Prepared for port slot (by P at the last edge).
  logic [6:0]  pr_p_q, pr_wrm1_q, pr_frame_len_q;
  logic        pr_ready_q;
  logic [14:0] pr_kf_q;
  logic [2:0]  pr_kind_q, pr_cs_size_q;
  logic [31:0] pr_cs_init_q;  // two flops after synthesis: 0, 0xFFFF or 0xFFFFFFFF

  // ---- E: nf_frame_asm's step for port slot ----------------------------------------------------------

  logic                 in_valid, in_err, in_gap;
  logic [7:0]           in_data;
  logic [TimeWidth-1:0] in_time;
  logic                 avail, b_err, b_gap, sync_mismatch, at_cs, in_sum, at_last, at_zero, cs_first, cs_match;
  logic [7:0]           b_data, sync_byte, cs_top;
  logic [TimeWidth-1:0] b_time;
  logic [31:0]          cs_in, cs_shifted;

  // Port slot's input byte.
  assign in_valid = s_valid_i[slot_q];
  assign in_data  = s_data_i[slot_q * 8 +: 8];
  assign in_time  = s_time_i[slot_q * TimeWidth +: TimeWidth];
  assign in_err   = s_err_i[slot_q];
  assign in_gap   = s_gap_i[slot_q];
  assign take     = in_valid && pr_ready_q;
  assign wr_entry = {in_gap, in_err, in_time, in_data};

  assign b_data   = rd_mem_q[7:0];
  assign b_time   = rd_mem_q[8 +: TimeWidth];
  assign b_err    = rd_mem_q[TimeWidth + 8];
  assign b_gap    = rd_mem_q[TimeWidth + 9];
  assign avail    = (pr_p_q != c_wr) && !(c_took && (pr_p_q == pr_wrm1_q));
  assign sync_byte     = pr_kf_q[KfByte +: 8];
  assign sync_mismatch = pr_kf_q[KfSync] && (b_data != sync_byte);
  assign at_cs    = pr_kf_q[KfAtCs];
  assign in_sum   = pr_kf_q[KfInSum];
  assign at_last  = pr_kf_q[KfLast];
  assign at_zero  = pr_kf_q[KfZero];
  assign cs_first = pr_kf_q[KfCsFirst];
  assign cs_in    = at_zero ? pr_cs_init_q : c_cs;
  assign cs_top   = (pr_cs_size_q == 3'd4) ? c_cs[31:24] : (pr_cs_size_q == 3'd2) ? c_cs[15:8] : c_cs[7:0];
  assign cs_match = (b_data == cs_top);
  assign cs_shifted = {cs_in[23:0], 8'd0};

  // The shared output stream and the counters' increments (for port slot, added at the next edge).
  logic                 valid_q, valid_d, first_q, first_d, last_q, last_d;
  logic [7:0]           data_q, data_d;
  logic [TimeWidth-1:0] time_q, time_d;
  logic [PortW-1:0]     port_q;
  logic                 inc_good_q, inc_good_d, inc_cks_q, inc_cks_d, inc_ovr_q, inc_ovr_d, inc_lerr_q, inc_lerr_d;
  logic [6:0]           inc_skip_q, inc_skip_d;  // 0 .. 64

  always_comb begin
    emit_d = c_emit;
    wr_d = c_wr;
    s_d = c_s;
    k_d = c_k;
    cs_d = c_cs;
    cs_ok_d = c_cs_ok;
    ftime_d = c_ftime;
    valid_d    = 1'b0;
    first_d    = first_q;
    last_d     = last_q;
    data_d     = data_q;
    time_d     = time_q;
    inc_good_d = 1'b0;
    inc_cks_d  = 1'b0;
    inc_skip_d = 7'd0;

    if (c_emit) begin
      valid_d = 1'b1;
      data_d  = b_data;
      first_d = at_zero;
      last_d  = at_last;
      time_d  = c_ftime;
      if (at_last) begin
        emit_d = 1'b0;
        s_d = c_s + pr_frame_len_q;
        k_d = 6'd0;
        inc_good_d = 1'b1;
      end else begin
        k_d = c_k + 6'd1;
      end
    end else begin
      // The time of the byte at k = 0, whatever becomes of it (as nf_frame_asm).
      if (at_zero) ftime_d = b_time;
      if (avail) begin
        if (b_gap && !at_zero) begin
          inc_skip_d = {1'b0, c_k};        // bytes dropped before this one: restart here
          s_d = pr_p_q;
          k_d = 6'd0;
        end else if (b_err) begin
          inc_skip_d = {1'b0, c_k} + 7'd1; // no frame can hold this byte
          s_d = pr_p_q + 7'd1;
          k_d = 6'd0;
        end else if (sync_mismatch) begin
          inc_skip_d = 7'd1;               // not a header here
          s_d = c_s + 7'd1;
          k_d = 6'd0;
        end else begin
          if (at_cs) begin
            cs_ok_d = ((cs_first || c_cs_ok) && cs_match);
            cs_d = cs_shifted;
          end else if (in_sum) begin
            cs_d = checksum_update(pr_kind_q, cs_in, b_data);
          end else begin
            cs_d = cs_in;
          end
          if (at_last) begin
            if (cs_ok_d) begin
              emit_d = 1'b1;
              k_d = 6'd0;
            end else begin
              inc_cks_d  = 1'b1;
              inc_skip_d = 7'd1;
              s_d = c_s + 7'd1;
              k_d = 6'd0;
            end
          end else begin
            k_d = c_k + 6'd1;
          end
        end
      end
    end

    // The input side: a byte is taken unless the ring is full.
    if (take) wr_d = c_wr + 7'd1;
    inc_ovr_d  = take && in_gap;
    inc_lerr_d = take && in_err;
  end

  // ---- Registers ------------------------------------------------------------------------------------

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      slot_q         <= '0;
      ctx_q          <= '0;
      pf_sync_q      <= '0;
      pf_sync_len_q  <= '0;
      pf_frame_len_q <= '0;
      pf_checksum_q  <= '0;
      pf_from_q      <= '0;
      pr_p_q         <= '0;
      pr_wrm1_q      <= '1;
      pr_ready_q     <= 1'b1;
      pr_kf_q        <= 15'd1 << KfZero;
      pr_frame_len_q <= '0;
      pr_kind_q      <= '0;
      pr_cs_size_q   <= 3'd1;
      pr_cs_init_q   <= '0;
      valid_q        <= 1'b0;
      first_q        <= 1'b0;
      last_q         <= 1'b0;
      data_q         <= 8'd0;
      time_q         <= '0;
      port_q         <= '0;
      inc_good_q     <= 1'b0;
      inc_cks_q      <= 1'b0;
      inc_skip_q     <= 7'd0;
      inc_ovr_q      <= 1'b0;
      inc_lerr_q     <= 1'b0;
    end else begin
      slot_q <= slot_next;
      ctx_q  <= {ctx_d, ctx_q[NPorts*CtxW-1:CtxW]};  // every context a slice down, E's to the end
      // The profile of the port two slots ahead: P uses it at the next edge.
      pf_sync_q      <= cfg_sync_i[slot_ahead2 * 32 +: 32];
      pf_sync_len_q  <= cfg_sync_len_i[slot_ahead2 * 3 +: 3];
      pf_frame_len_q <= cfg_frame_len_i[slot_ahead2 * 7 +: 7];
      pf_checksum_q  <= cfg_checksum_i[slot_ahead2 * 3 +: 3];
      pf_from_q      <= cfg_checksum_from_i[slot_ahead2 * 6 +: 6];
      // P for port slot_next (its context is ctx_q[1], final since its last slot).
      pr_p_q         <= p_ahead;
      pr_wrm1_q      <= n_wr - 7'd1;
      pr_ready_q     <= (n_wr - n_s) != 7'(nf_serial_pkg::RingSize);
      pr_kf_q        <= k_flags(n_k, pf_sync_len_q, pf_sync_q, pf_cs_start, pf_last_k, pf_from_q);
      pr_frame_len_q <= pf_frame_len_q;
      pr_kind_q      <= pf_checksum_q;
      pr_cs_size_q   <= pf_cs_size;
      pr_cs_init_q   <= checksum_initial(pf_checksum_q);
      // E's outputs.
      valid_q    <= valid_d;
      first_q    <= first_d;
      last_q     <= last_d;
      data_q     <= data_d;
      time_q     <= time_d;
      port_q     <= slot_q;
      inc_good_q <= inc_good_d;
      inc_cks_q  <= inc_cks_d;
      inc_skip_q <= inc_skip_d;
      inc_ovr_q  <= inc_ovr_d;
      inc_lerr_q <= inc_lerr_d;
    end
  end

  // The counters: port_q's take last edge's increments.
  for (genvar j = 0; j < NPorts; j++) begin : g_cnt
    logic [CountWidth-1:0] good_q, cks_q, skip_q, ovr_q, lerr_q;
    logic                  mine;
    assign mine = (port_q == PortW'(j));
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        good_q <= '0;
        cks_q  <= '0;
        skip_q <= '0;
        ovr_q  <= '0;
        lerr_q <= '0;
      end else if (mine) begin
        good_q <= good_q + CountWidth'(inc_good_q);
        cks_q  <= cks_q + CountWidth'(inc_cks_q);
        skip_q <= skip_q + CountWidth'(inc_skip_q);
        ovr_q  <= ovr_q + CountWidth'(inc_ovr_q);
        lerr_q <= lerr_q + CountWidth'(inc_lerr_q);
      end
    end
    assign cnt_good_o[j * CountWidth +: CountWidth]     = good_q;
    assign cnt_checksum_o[j * CountWidth +: CountWidth] = cks_q;
    assign cnt_skipped_o[j * CountWidth +: CountWidth]  = skip_q;
    assign cnt_overrun_o[j * CountWidth +: CountWidth]  = ovr_q;
    assign cnt_line_err_o[j * CountWidth +: CountWidth] = lerr_q;
    assign s_ready_o[j]      = (slot_q == PortW'(j)) && pr_ready_q;
  end

  assign m_valid_o = valid_q;
  assign m_port_o  = port_q;
  assign m_data_o  = data_q;
  assign m_first_o = first_q;
  assign m_last_o  = last_q;
  assign m_time_o  = time_q;

`ifndef SYNTHESIS
  initial assert (NPorts >= 2 && NPorts <= 8) else $error("nf_frame_engine: NPorts must be 2 to 8");
  initial assert ($bits(ctx_t) == CtxW) else $error("nf_frame_engine: CtxW is not the context's width");
`endif

endmodule
`default_nettype wire
