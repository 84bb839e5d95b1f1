`default_nettype none
// Frame engine: the frame assemblers of NPorts receive ports in one time-shared scanner. The bytes
// of a serial port arrive hundreds of clocks apart (921600 baud: 1085 clocks at 100 MHz), so one
// scanner serves the ports in turn, one port a clock (slot 0, 1, ..., NSlots - 1, 0, ...; NPorts
// 1 to 8, NSlots = max(NPorts, 4): with fewer than four ports the slots after the last are empty),
// and every port's rings share one block RAM. Each port behaves exactly as an
// nf_frame_asm that sees a clock edge only in its slot: the same profile, scan, checksum, counter
// and overflow rules (refmodel/serial/frame_asm.hpp), at 1/NSlots of the rate: a port takes at
// most one byte and sends at most one frame byte every NSlots clocks.
//   - s_ready_o[j] is high only in the clock before port j's edge (and while its ring has room):
//     port j's FIFO pops at that edge, as it would with a stand-alone assembler.
//   - The frame bytes of every port leave on one stream: m_valid_o for one clock per byte, with
//     m_port_o the port (a port's frame: frame_len bytes, one every NSlots clocks). m_port_o is the
//     port of the last edge's slot in every clock (an empty slot's number in its low bits: read it
//     with m_valid_o); m_data_o, m_first_o, m_last_o and m_time_o hold the last byte sent (of any
//     port) while m_valid_o is low.
//   - Port j's counters change at the edge after its slot's edge (they are added from registered
//     increments, off the scanner's path).
// A port's context (state, pointers, checksum, frame time: 87 bits) does not change between its
// slots, so its step is computed over the three clocks before its slot, one stage a clock, each
// stage of every clock working for another port:
//   R (3 edges ahead): the ring read at s + k; the port's profile into a register;
//   Q (2 ahead): the ring's output into a register (the block RAM's clock-to-output off the
//     logic); s + k; k's flags; the checksum register or its initial value (k = 0);
//   P (1 ahead): the byte's tests (gap, line error, sync byte, checksum byte), the checksum's
//     next value, the ring's room, and the candidates for s and k;
//   E (its slot): nf_frame_asm's decision on these registers and the port's input byte (taken
//     into the ring at {port, wr}); the new context goes to the end of the rotation.
// The contexts rotate through NSlots registers, so each stage finds its port's at a fixed place
// (E at 0, P at 1, Q at 2, R at 3), with no multiplexer; hence NSlots >= 4 (an empty slot's
// context stays at its reset value: no byte, no profile). The profile is
// taken three clocks before the slot (it is constant while bytes come in, as for nf_frame_asm).
// A port with no work (not sending, no byte from s + k on) is skipped by R, Q and P: E sees no
// byte, and a simulator runs none of their logic for it.
// The ring: NSlots x 64 entries of {gap, err, time, data}, written by E at {port slot, wr} and
// read by R at {port slot + 3, s + k}: two ports, never one entry.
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
  output logic [(NPorts > 1 ? $clog2(NPorts) : 1)-1:0] m_port_o,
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

  localparam int NSlots     = NPorts < 4 ? 4 : NPorts;  // the pipeline needs four (below)
  localparam int PortW      = $clog2(NSlots);
  localparam int PortOutW   = NPorts > 1 ? $clog2(NPorts) : 1;
  localparam int RingAddrW  = PortW + 6;
  localparam logic [PortW-1:0] LastPort = PortW'(NSlots - 1);

  // The per-port inputs with the empty slots' entries (0: no byte), so that every slot has one.
  logic [NSlots-1:0] s_valid;
  assign s_valid = NSlots'(s_valid_i);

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
  localparam int CtxW = TimeWidth + 55;  // $bits(ctx_t), which Yosys 0.23 does not take (checked below)

  // The port of E's next edge (slot_q, also one-hot) and of R's (slot + 3): registers that count
  // in turn, so that no stage decodes or adds to a port number.
  logic [PortW-1:0]  slot_q, slot_r_q;
  logic [NSlots-1:0] e_oh_q, r_oh_q, e_oh_next;
  // The contexts as one vector (Yosys 0.23 takes an unpacked array of them for a memory): the
  // context of port slot + i in slice i.
  logic [NSlots*CtxW-1:0] ctx_q;
  ctx_t                   ctx_d;  // E's result for port slot
  /* verilator lint_off UNUSEDSIGNAL */
  // Slices 0 .. 3: the contexts of E's, P's, Q's and R's port (each stage reads some fields).
  ctx_t                   ce, cp, cq, cr;
  /* verilator lint_on UNUSEDSIGNAL */

  function automatic logic [PortW-1:0] next_port(logic [PortW-1:0] j);
    next_port = (j == LastPort) ? '0 : j + 1'b1;
  endfunction

  assign e_oh_next = {e_oh_q[NSlots-2:0], e_oh_q[NSlots-1]};
  assign ce      = ctx_q[0 +: CtxW];
  assign cp      = ctx_q[CtxW +: CtxW];
  assign cq      = ctx_q[2 * CtxW +: CtxW];
  assign cr      = ctx_q[3 * CtxW +: CtxW];

  // The fields, outside the processes (Icarus 11 takes no member or part selects into an
  // always_comb's sensitivity).
  logic                 c_emit, c_cs_ok;
  logic [6:0]           c_wr, c_s;
  logic [5:0]           c_k;
  logic [31:0]          c_cs;
  logic [TimeWidth-1:0] c_ftime;
  assign c_emit  = ce.emit;
  assign c_cs_ok = ce.cs_ok;
  assign c_wr    = ce.wr;
  assign c_s     = ce.s;
  assign c_k     = ce.k;
  assign c_cs    = ce.cs;
  assign c_ftime = ce.ftime;

  // ---- R: the ring read and the profile, for port slot + 3 ---------------------------------------

  // Port j's slice of a vector of per-port fields of w bits (w <= 32), for the one-hot j in oh (0 to
  // 8 ports, zero-extended): one AND-OR level per port after synthesis, no index arithmetic.
  // Shifts, no part-selects: it is called in the processes (Icarus 11).
  function automatic logic [31:0] pick(logic [8*32-1:0] v, logic [7:0] oh, int w);
    logic [31:0] r;
    r = '0;
    for (int j = 0; j < 8; j++) begin
      if (oh[j]) r = r | 32'(v >> (w * j));
    end
    pick = (w >= 32) ? r : (r & ((32'd1 << w) - 32'd1));
  endfunction

  // A port has work in its slot only while it sends a frame or has bytes from s + k on; without
  // (the ring scanned to its end, most slots) the stages skip it: P makes E see no byte, E takes
  // input only, and a simulator runs none of the stages' logic.
  logic [6:0] r_p;
  logic       r_live;
  assign r_p    = cr.s + {1'b0, cr.k};
  assign r_live = cr.emit || (r_p != cr.wr);

  // Every port's 64 entries in one memory. Written by E for port slot, read by R for port slot + 3:
  // two ports, so a read never meets the write of its own entry (no_rw_check: no read-first
  // emulation). R's port took its last byte at least one edge before (its slot, NPorts >= 4 edges
  // before E's next). Two memories of one address, 32 bits wide each, the times and the rest
  // ({gap, err, data} and 22 zeros): Yosys 0.23's xc7 block-RAM mapping warns of mis-sized ports
  // for a 512-deep memory of any width we tried but 32 and 36, and synth_ice40 drops the zeros
  // (2 SB_RAM40_4K for the byte memory, as for 10 bits).
  (* no_rw_check *) logic [TimeWidth-1:0] ring_time_q [2 ** RingAddrW];
  (* no_rw_check *) logic [31:0]          ring_byte_q [2 ** RingAddrW];
  /* verilator lint_off UNUSEDSIGNAL */
  logic [31:0]           rd_byte_q;  // bits 31:10 are the zeros
  /* verilator lint_on UNUSEDSIGNAL */
  logic [TimeWidth-1:0]  rd_time_q;
  logic                  take;
  logic [RingAddrW-1:0]  wr_addr, rd_addr;
  logic [7:0]            in_data;
  logic [TimeWidth-1:0]  in_time;
  logic                  in_valid, in_err, in_gap;

  assign wr_addr = {slot_q, c_wr[5:0]};
  assign rd_addr = {slot_r_q, r_p[5:0]};

  always_ff @(posedge clk_i) begin
    if (take) ring_time_q[wr_addr] <= in_time;
    if (r_live) rd_time_q <= ring_time_q[rd_addr];
  end
  always_ff @(posedge clk_i) begin
    if (take) ring_byte_q[wr_addr] <= {22'd0, in_gap, in_err, in_data};
    if (r_live) rd_byte_q <= ring_byte_q[rd_addr];
  end

  // The profile of R's port, taken while it has work.
  logic        pf_live_q;
  logic [31:0] pf_sync_q;
  logic [2:0]  pf_sync_len_q, pf_kind_q, pf_cs_size_q;  // the checksum's size: 1, 2 or 4
  logic [6:0]  pf_frame_len_q, pf_last_k_q, pf_cs_start_q;  // frame_len - 1, frame_len - size
  logic [5:0]  pf_from_q;

  // The checksum's size in bytes for a ChecksumKind.
  function automatic logic [2:0] cs_size(logic [2:0] kind);
    cs_size = (kind == nf_serial_pkg::ChecksumCrc16Ccitt) ? 3'd2
            : (kind == nf_serial_pkg::ChecksumCrc32Mpeg2) ? 3'd4 : 3'd1;
  endfunction

  // ---- Q: for port slot + 2 ------------------------------------------------------------------------

  logic [7:0]  q_cs_top;

  logic                  qr_live_q;
  logic [7:0]            qr_data_q;    // the ring's byte at s + k
  logic [TimeWidth-1:0]  qr_time_q;
  logic                  qr_err_q, qr_gap_q;
  logic [6:0]            qr_p_q;       // s + k
  logic [6:0]            qr_p1_q;      // s + k + 1
  logic [14:0]           qr_kf_q;      // k's flags
  logic [31:0]           qr_cs_in_q;   // the checksum before this byte
  logic [7:0]            qr_cs_top_q;  // the checksum byte this byte must match (at the checksum)
  logic [2:0]            qr_kind_q;
  logic [6:0]            qr_frame_len_q;

  // ---- P: for port slot + 1 ------------------------------------------------------------------------

  logic                 p_avail;
  logic [31:0]          p_cs_upd;

  logic                 pr_ready_q;    // the ring has room
  logic                 pr_avail_q;    // the byte at s + k is in the ring, not taken at the last slot
  logic                 pr_gap_q;      // it carries the gap bit and k > 0: restart at it
  logic                 pr_err_q;      // it has a line error
  logic                 pr_mismatch_q; // it is not the sync byte at k
  logic                 pr_at_cs_q, pr_at_last_q, pr_at_zero_q;
  logic                 pr_cs_ok_q;    // at the checksum: every checksum byte so far and this one matched
  logic                 pr_in_sum_q;
  logic [31:0]          pr_cs_in_q, pr_cs_upd_q;  // the checksum before this byte, and updated by it
  logic [31:0]          pr_cs_next;               // after it (shifted, updated or kept)
  logic [7:0]           pr_data_q;
  logic [TimeWidth-1:0] pr_time_q;
  logic [6:0]           pr_p_q, pr_p1_q, pr_s1_q, pr_s_end_q;  // s + k, s + k + 1, s + 1, s + frame_len
  logic [6:0]           pr_k1_q;                                 // k + 1 (1 .. 64)
  logic [5:0]           pr_k1_k;                                 // k's next value (k + 1 mod 64)
  assign pr_k1_k = pr_k1_q[5:0];

  // ---- E: nf_frame_asm's step for port slot ------------------------------------------------------

  // Port slot's input byte (its fields picked only when it is taken).
  always_comb begin
    in_valid = |(s_valid & e_oh_q);
    take     = in_valid && pr_ready_q;
    in_data  = '0;
    in_time  = '0;
    in_err   = 1'b0;
    in_gap   = 1'b0;
    if (take) begin
      in_data = 8'(pick(256'(s_data_i), 8'(e_oh_q), 8));
      in_time = TimeWidth'(pick(256'(s_time_i), 8'(e_oh_q), TimeWidth));
      in_err  = pick(256'(s_err_i), 8'(e_oh_q), 1) != 32'd0;
      in_gap  = pick(256'(s_gap_i), 8'(e_oh_q), 1) != 32'd0;
    end
  end

  // E's new context, field by field.
  logic                 emit_d, cs_ok_d;
  logic [6:0]           wr_d, s_d;
  logic [5:0]           k_d;
  logic [31:0]          cs_d;
  logic [TimeWidth-1:0] ftime_d;
  assign ctx_d = {emit_d, take, wr_d, s_d, k_d, cs_d, cs_ok_d, ftime_d};  // ctx_t's field order

  // The shared output stream and the counters' increments (for port slot, added at the next edge).
  logic                 valid_q, valid_d, first_q, first_d, last_q, last_d;
  logic [7:0]           data_q, data_d;
  logic [TimeWidth-1:0] time_q, time_d;
  logic [PortW-1:0]     port_q;
  logic                 inc_good_q, inc_good_d, inc_cks_q, inc_cks_d;
  logic                 inc_ovr_q, inc_ovr_d, inc_lerr_q, inc_lerr_d;
  logic [6:0]           inc_skip_q, inc_skip_d;  // 0 .. 64

  assign pr_cs_next = pr_at_cs_q  ? {pr_cs_in_q[23:0], 8'd0}
                    : pr_in_sum_q ? pr_cs_upd_q : pr_cs_in_q;

  always_comb begin
    emit_d     = c_emit;
    s_d        = c_s;
    k_d        = c_k;
    cs_d       = c_cs;
    cs_ok_d    = c_cs_ok;
    ftime_d    = c_ftime;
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
      data_d  = pr_data_q;
      first_d = pr_at_zero_q;
      last_d  = pr_at_last_q;
      time_d  = c_ftime;
      if (pr_at_last_q) begin
        emit_d     = 1'b0;
        s_d        = pr_s_end_q;
        k_d        = 6'd0;
        inc_good_d = 1'b1;
      end else begin
        k_d = pr_k1_k;
      end
    end else if (pr_avail_q) begin
      // The time of the byte at k = 0, whatever becomes of it: a frame is sent only after a scan
      // from k = 0, so it leaves with its first byte's time.
      if (pr_at_zero_q) ftime_d = pr_time_q;
      if (pr_gap_q) begin
        inc_skip_d = {1'b0, c_k};      // bytes dropped before this one: restart here
        s_d        = pr_p_q;
        k_d        = 6'd0;
      end else if (pr_err_q) begin
        inc_skip_d = pr_k1_q;          // no frame can hold this byte
        s_d        = pr_p1_q;
        k_d        = 6'd0;
      end else if (pr_mismatch_q) begin
        inc_skip_d = 7'd1;             // not a header here
        s_d        = pr_s1_q;
        k_d        = 6'd0;
      end else begin
        cs_d = pr_cs_next;
        if (pr_at_cs_q) cs_ok_d = pr_cs_ok_q;
        if (pr_at_last_q) begin
          if (cs_ok_d) begin
            emit_d = 1'b1;
            k_d    = 6'd0;
          end else begin
            inc_cks_d  = 1'b1;
            inc_skip_d = 7'd1;
            s_d        = pr_s1_q;
            k_d        = 6'd0;
          end
        end else begin
          k_d = pr_k1_k;
        end
      end
    end
  end

  // The input side: a byte is taken unless the ring is full.
  assign wr_d       = c_wr + {6'd0, take};
  assign inc_ovr_d  = in_gap;  // 0 unless taken
  assign inc_lerr_d = in_err;

  // ---- Registers ------------------------------------------------------------------------------------

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      slot_q         <= '0;
      slot_r_q       <= PortW'(3);
      e_oh_q         <= NSlots'(1);
      r_oh_q         <= NSlots'(1) << 3;
      ctx_q          <= '0;
      pf_live_q      <= 1'b0;
      pf_sync_q      <= '0;
      pf_sync_len_q  <= '0;
      pf_frame_len_q <= '0;
      pf_last_k_q    <= '0;
      pf_cs_start_q  <= '0;
      pf_kind_q      <= '0;
      pf_cs_size_q   <= 3'd1;
      pf_from_q      <= '0;
      qr_live_q      <= 1'b0;
      qr_data_q      <= '0;
      qr_time_q      <= '0;
      qr_err_q       <= 1'b0;
      qr_gap_q       <= 1'b0;
      qr_p_q         <= '0;
      qr_p1_q        <= 7'd1;
      qr_kf_q        <= 15'd1 << KfZero;
      qr_cs_in_q     <= '0;
      qr_cs_top_q    <= '0;
      qr_kind_q      <= '0;
      qr_frame_len_q <= '0;
      pr_ready_q     <= 1'b1;
      pr_avail_q     <= 1'b0;
      pr_gap_q       <= 1'b0;
      pr_err_q       <= 1'b0;
      pr_mismatch_q  <= 1'b0;
      pr_at_cs_q     <= 1'b0;
      pr_at_last_q   <= 1'b0;
      pr_at_zero_q   <= 1'b1;
      pr_cs_ok_q     <= 1'b0;
      pr_in_sum_q    <= 1'b0;
      pr_cs_in_q     <= '0;
      pr_cs_upd_q    <= '0;
      pr_data_q      <= '0;
      pr_time_q      <= '0;
      pr_p_q         <= '0;
      pr_p1_q        <= 7'd1;
      pr_s1_q        <= 7'd1;
      pr_s_end_q     <= '0;
      pr_k1_q        <= 7'd1;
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
      slot_q   <= next_port(slot_q);
      slot_r_q <= next_port(slot_r_q);
      e_oh_q   <= e_oh_next;
      r_oh_q   <= {r_oh_q[NSlots-2:0], r_oh_q[NSlots-1]};
      ctx_q    <= {ctx_d, ctx_q[NSlots*CtxW-1:CtxW]};  // every context a slice down, E's to the end
      // R, for port slot + 3: its profile (the ring read is above).
      pf_live_q <= r_live;
      if (r_live) begin
        pf_sync_q      <= pick(256'(cfg_sync_i), 8'(r_oh_q), 32);
        pf_sync_len_q  <= 3'(pick(256'(cfg_sync_len_i), 8'(r_oh_q), 3));
        // (Each pick written where it is used: synthesis shares them, and a simulator runs them only
        // in this branch.)
        pf_frame_len_q <= 7'(pick(256'(cfg_frame_len_i), 8'(r_oh_q), 7));
        pf_last_k_q    <= 7'(pick(256'(cfg_frame_len_i), 8'(r_oh_q), 7)) - 7'd1;
        pf_cs_start_q  <= 7'(pick(256'(cfg_frame_len_i), 8'(r_oh_q), 7))
                          - {4'd0, cs_size(3'(pick(256'(cfg_checksum_i), 8'(r_oh_q), 3)))};
        pf_kind_q      <= 3'(pick(256'(cfg_checksum_i), 8'(r_oh_q), 3));
        pf_cs_size_q   <= cs_size(3'(pick(256'(cfg_checksum_i), 8'(r_oh_q), 3)));
        pf_from_q      <= 6'(pick(256'(cfg_checksum_from_i), 8'(r_oh_q), 6));
      end
      // Q, for port slot + 2.
      qr_live_q <= pf_live_q;
      if (pf_live_q) begin
        qr_data_q      <= rd_byte_q[7:0];
        qr_time_q      <= rd_time_q;
        qr_err_q       <= rd_byte_q[8];
        qr_gap_q       <= rd_byte_q[9];
        qr_p_q         <= cq.s + {1'b0, cq.k};
        qr_p1_q        <= cq.s + {1'b0, cq.k} + 7'd1;
        qr_kf_q        <= k_flags(cq.k, pf_sync_len_q, pf_sync_q, pf_cs_start_q, pf_last_k_q, pf_from_q);
        qr_cs_in_q     <= (cq.k == 6'd0) ? checksum_initial(pf_kind_q) : cq.cs;
        qr_cs_top_q    <= q_cs_top;
        qr_kind_q      <= pf_kind_q;
        qr_frame_len_q <= pf_frame_len_q;
      end
      // P, for port slot + 1: its room always (E takes its input), the rest while it has work.
      pr_ready_q <= (cp.wr - cp.s) != 7'(nf_serial_pkg::RingSize);
      pr_avail_q <= qr_live_q && p_avail;
      if (qr_live_q) begin
        pr_gap_q      <= qr_gap_q && !qr_kf_q[KfZero];
        pr_err_q      <= qr_err_q;
        pr_mismatch_q <= qr_kf_q[KfSync] && (qr_data_q != qr_kf_q[KfByte +: 8]);
        pr_at_cs_q    <= qr_kf_q[KfAtCs];
        pr_at_last_q  <= qr_kf_q[KfLast];
        pr_at_zero_q  <= qr_kf_q[KfZero];
        pr_cs_ok_q    <= (qr_kf_q[KfCsFirst] || cp.cs_ok) && (qr_data_q == qr_cs_top_q);
        pr_in_sum_q   <= qr_kf_q[KfInSum];
        pr_cs_in_q    <= qr_cs_in_q;
        pr_cs_upd_q   <= p_cs_upd;
        pr_data_q     <= qr_data_q;
        pr_time_q     <= qr_time_q;
        pr_p_q        <= qr_p_q;
        pr_p1_q       <= qr_p1_q;
        pr_s1_q       <= cp.s + 7'd1;
        pr_s_end_q    <= cp.s + qr_frame_len_q;
        pr_k1_q       <= {1'b0, cp.k} + 7'd1;
      end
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

  // Q's profile-derived values (outside the processes: part-selects, Icarus 11).
  // At the checksum k >= cs_start >= 1 (profile_is_valid: frame_len >= sync_len + size): cs itself.
  assign q_cs_top   = (pf_cs_size_q == 3'd4) ? cq.cs[31:24] : (pf_cs_size_q == 3'd2) ? cq.cs[15:8] : cq.cs[7:0];
  // P: the byte is in the ring and was not taken at the port's last slot.
  assign p_avail    = (qr_p_q != cp.wr) && !(cp.took && (qr_p1_q == cp.wr));
  // The checksum updated by this byte (E chooses it in the sum). The CRC's eight steps in the
  // process, for a port with work and a byte in the sum only: a simulator runs them only then
  // (the choice waits on two flops, not on p_avail's compares).
  logic p_scan_in_sum;
  assign p_scan_in_sum = qr_live_q && qr_kf_q[KfInSum];
  always_comb begin
    if (p_scan_in_sum) p_cs_upd = checksum_update(qr_kind_q, qr_cs_in_q, qr_data_q);
    else               p_cs_upd = qr_cs_in_q;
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
  end

  // Port slot's FIFO pops at the edge if its ring has room (an empty slot's bit is dropped).
  /* verilator lint_off UNUSEDSIGNAL */
  logic [NSlots-1:0] ready_oh;  // bits NPorts and up: empty slots (fewer than four ports)
  /* verilator lint_on UNUSEDSIGNAL */
  assign ready_oh  = pr_ready_q ? e_oh_q : '0;
  assign s_ready_o = ready_oh[NPorts-1:0];
  assign m_valid_o = valid_q;
  assign m_port_o  = PortOutW'(port_q);
  assign m_data_o  = data_q;
  assign m_first_o = first_q;
  assign m_last_o  = last_q;
  assign m_time_o  = time_q;

`ifndef SYNTHESIS
  initial assert (NPorts >= 1 && NPorts <= 8) else $error("nf_frame_engine: NPorts must be 1 to 8");
  initial assert ($bits(ctx_t) == CtxW) else $error("nf_frame_engine: CtxW is not the context's width");
  initial assert (TimeWidth <= 32) else $error("nf_frame_engine: TimeWidth above 32 (pick)");
`endif

endmodule
`default_nettype wire
