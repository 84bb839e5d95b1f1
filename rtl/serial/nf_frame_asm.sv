`default_nettype none
// Frame assembler: finds a port's binary frames in the received bytes by a profile held in
// registers (sync bytes, sync_len 1..4, frame_len up to 64, checksum kind, checksum_from), checks
// the checksum and sends the good frames on as a byte stream (m_valid_o for frame_len consecutive
// clocks, m_first_o / m_last_o, m_time_o = the start-bit time of the frame's first byte; no
// back-pressure). A 64-byte ring buffer holds the candidate frame, so on a bad checksum the scan
// restarts at the byte after the false header and a good frame inside the false one is found.
// Counters: good frames, checksum errors, bytes skipped while hunting, overruns (bytes with the
// FIFO's gap bit), line errors (bytes with a framing, parity or break flag).
// The specification is the model nf::ref::serial::FrameAsm (refmodel/serial/frame_asm.hpp); the
// checksums are those of refmodel/serial/checksum.hpp (cfg_checksum_i is its ChecksumKind).
module nf_frame_asm #(
  parameter int TimeWidth  = 32,
  parameter int CountWidth = 32
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  // Bytes in (from the receive FIFO).
  input  logic                  s_valid_i,
  output logic                  s_ready_o,
  input  logic [7:0]            s_data_i,
  input  logic [TimeWidth-1:0]  s_time_i,
  input  logic                  s_err_i,
  input  logic                  s_gap_i,
  // The profile.
  input  logic [31:0]           cfg_sync_i,        // sync byte i in bits 8i+7..8i
  input  logic [2:0]            cfg_sync_len_i,
  input  logic [6:0]            cfg_frame_len_i,
  input  logic [2:0]            cfg_checksum_i,
  input  logic [5:0]            cfg_checksum_from_i,
  // Good frames out.
  output logic                  m_valid_o,
  output logic [7:0]            m_data_o,
  output logic                  m_first_o,
  output logic                  m_last_o,
  output logic [TimeWidth-1:0]  m_time_o,
  // Counters (wrapping).
  output logic [CountWidth-1:0] cnt_good_o,
  output logic [CountWidth-1:0] cnt_checksum_o,
  output logic [CountWidth-1:0] cnt_skipped_o,
  output logic [CountWidth-1:0] cnt_overrun_o,
  output logic [CountWidth-1:0] cnt_line_err_o
);

  localparam int EntryWidth = TimeWidth + 10;  // {gap, err, time, data}

  // The checksums (refmodel/serial/checksum.hpp) and k's flags: nf_frame_scan.svh.
`include "nf_frame_scan.svh"

  // ---- State -------------------------------------------------------------------------------------

  typedef enum logic {
    StScan = 1'b0,
    StEmit = 1'b1
  } state_e;

  state_e                state_q, state_d;
  logic [6:0]            wr_q, wr_d;   // write pointer (7 bits: full vs empty)
  logic [6:0]            s_q, s_d;     // candidate frame start
  logic [5:0]            k_q, k_d;     // offset in the candidate (or the frame being sent)
  logic [31:0]           cs_q, cs_d;
  logic                  cs_ok_q, cs_ok_d;
  logic [TimeWidth-1:0]  ftime_q, ftime_d;
  logic                  valid_q, valid_d, first_q, first_d, last_q, last_d;
  logic [7:0]            data_q, data_d;
  logic [TimeWidth-1:0]  time_q, time_d;
  logic [CountWidth-1:0] good_q, good_d, cks_q, cks_d, skip_q, skip_d, ovr_q, ovr_d, lerr_q, lerr_d;

  // The ring buffer: a memory without reset, read one clock ahead at the next clock's address
  // (block RAM with a registered read, or distributed RAM). The byte taken at the last edge is
  // not in the read register yet: the scanner waits a clock for it (took_q). Its process is the
  // one that is not the reset / q <= d pattern (as in OpenTitan's prim_ram_1p). The scanner reads
  // only entries written since reset.
  // A read at the address being written is never used (avail waits for took_q), so the collision
  // is no one's concern: no_rw_check spares synthesis the emulation of a read-first block RAM (a
  // delayed write, a bypass and an address compare on the scanner's path).
  (* no_rw_check *) logic [EntryWidth-1:0] ring_q [nf_serial_pkg::RingSize];
  logic                  take, took_q, took_d;
  logic [EntryWidth-1:0] wr_entry, rd_entry, rd_mem_q;
  // s + k, a register of its own: the process sets it for each way it moves s and k (from
  // registers: p, p + 1, s, s + 1, s + frame_len), so the ring's next address is a choice, not a
  // sum after the choice.
  logic [6:0]            p_q, p_d;
  logic [5:0]            p_next;    // the ring address of the next clock's s + k
  logic [6:0]            wr_prev_q; // wr_q a clock ago: wr_q - 1 after a take

  always_ff @(posedge clk_i) begin
    if (take) ring_q[wr_q[5:0]] <= wr_entry;
    rd_mem_q <= ring_q[p_next];
  end

  // ---- Decoded profile and the byte under the scanner (outside the process: Icarus does not take
  // part-selects into an always_comb's sensitivity) -------------------------------------------------

  logic [6:0]           p, held;
  logic                 avail, b_err, b_gap, sync_mismatch, at_cs, in_sum, at_last, at_zero, cs_first,
                        at_end, cs_match;
  logic [7:0]           b_data, sync_byte, cs_top;
  logic [TimeWidth-1:0] b_time;
  logic [31:0]          cs_in, cs_shifted;
  logic [CountWidth-1:0] k_count;
  logic [6:0]           last_k_d, cs_start_d;
  logic [2:0]           cs_size_d;

  // The profile's derived values, registered: they take the subtractions off the scanner's path
  // (and the checksum kind's decode off the CRC's: in the top cfg_* are register-map flops).
  // The profile is constant while bytes come in (the model's contract) and no byte is scanned in
  // the first two clocks after a reset, so the clock they lag behind cfg_* is never seen.
  logic [6:0]  last_k_q, cs_start_q;
  logic [2:0]  cs_size_q;  // 1, 2 or 4
  logic [31:0] cs_init_q;  // two flops after synthesis: 0, 0xFFFF or 0xFFFFFFFF

  // What the scanner asks of k (is it in the header, at the checksum, the last byte, ...) as
  // registers beside k: computed for the next clock's k + 1 and 0 from registers only and chosen
  // with k, so the decision waits on no comparison of k. While k stays they stay, but at k = 0
  // they are computed again in the clock after a byte came in, before it can be scanned: that
  // follows a profile set after a reset or between frames (it is constant while bytes come in),
  // and a simulator does not compute them in every idle clock.
  logic [14:0] kf_q, kf_d;
  logic        k_inc, k_zero;  // the process's choice: k + 1, or 0 (else k stays)

  assign take     = s_valid_i && s_ready_o;
  assign wr_entry = {s_gap_i, s_err_i, s_time_i, s_data_i};
  assign p        = p_q;
  assign p_next   = p_d[5:0];
  assign cs_size_d  = (cfg_checksum_i == nf_serial_pkg::ChecksumCrc16Ccitt) ? 3'd2
                    : (cfg_checksum_i == nf_serial_pkg::ChecksumCrc32Mpeg2) ? 3'd4 : 3'd1;
  assign last_k_d   = cfg_frame_len_i - 7'd1;
  assign cs_start_d = cfg_frame_len_i - {4'd0, cs_size_d};
  assign rd_entry = rd_mem_q;
  assign b_data   = rd_entry[7:0];
  assign b_time   = rd_entry[8 +: TimeWidth];
  assign b_err    = rd_entry[TimeWidth + 8];
  assign b_gap    = rd_entry[TimeWidth + 9];
  assign held     = wr_q - s_q;
  assign avail    = (p != wr_q) && !(took_q && (p == wr_prev_q));

  assign sync_byte = kf_q[KfByte +: 8];
  assign sync_mismatch = kf_q[KfSync] && (b_data != sync_byte);
  assign at_cs    = kf_q[KfAtCs];
  assign in_sum   = kf_q[KfInSum];
  assign at_last  = kf_q[KfLast];
  assign at_zero  = kf_q[KfZero];
  assign cs_first = kf_q[KfCsFirst];
  assign at_end   = kf_q[KfEnd];
  assign cs_in    = at_zero ? cs_init_q : cs_q;
  // At the checksum k >= cs_start >= 1 (profile_is_valid: frame_len >= sync_len + size): cs_q.
  assign cs_top   = (cs_size_q == 3'd4) ? cs_q[31:24] : (cs_size_q == 3'd2) ? cs_q[15:8] : cs_q[7:0];
  assign cs_match = (b_data == cs_top);
  assign cs_shifted = {cs_in[23:0], 8'd0};
  assign k_count  = CountWidth'(k_q);

  always_comb begin
    state_d = state_q;
    wr_d    = wr_q;
    s_d     = s_q;
    k_d     = k_q;
    cs_d    = cs_q;
    cs_ok_d = cs_ok_q;
    ftime_d = ftime_q;
    valid_d = 1'b0;
    first_d = first_q;
    last_d  = last_q;
    data_d  = data_q;
    time_d  = time_q;
    good_d  = good_q;
    cks_d   = cks_q;
    skip_d  = skip_q;
    ovr_d   = ovr_q;
    lerr_d  = lerr_q;
    took_d  = take;
    p_d     = p_q;
    k_inc   = 1'b0;
    k_zero  = 1'b0;

`ifdef __ICARUS__
    case (state_q)
`else
    unique case (state_q)  // Icarus 11 ignores `unique` with a "sorry"; it is for Verilator and synthesis
`endif
      StEmit: begin
        valid_d = 1'b1;
        data_d  = b_data;
        first_d = at_zero;
        last_d  = at_last;
        time_d  = ftime_q;
        if (at_last) begin
          state_d = StScan;
          s_d     = s_q + cfg_frame_len_i;
          k_d     = 6'd0;
          k_zero  = 1'b1;
          good_d  = good_q + 1'b1;
          p_d     = s_q + cfg_frame_len_i;
        end else begin
          k_d    = k_q + 6'd1;
          k_inc  = 1'b1;
          p_d    = at_end ? s_q : p_q + 7'd1;  // s + k with k's wrap (a profile not valid)
        end
      end
      StScan: begin
        // The time of the byte at k = 0, whatever becomes of it: a frame is sent only after a
        // scan from k = 0, so the time it leaves with is that of its first byte (and the enable
        // is two flops, not the scanner's decision).
        if (at_zero) ftime_d = b_time;
        if (avail) begin
          if (b_gap && !at_zero) begin
            skip_d = skip_q + k_count;        // bytes dropped before this one: restart here
            s_d    = p;
            k_d    = 6'd0;
            k_zero = 1'b1;
          end else if (b_err) begin
            skip_d = skip_q + k_count + 1'b1; // no frame can hold this byte
            s_d    = p + 7'd1;
            k_d    = 6'd0;
            k_zero = 1'b1;
            p_d    = p_q + 7'd1;
          end else if (sync_mismatch) begin
            skip_d = skip_q + 1'b1;           // not a header here
            s_d    = s_q + 7'd1;
            k_d    = 6'd0;
            k_zero = 1'b1;
            p_d    = s_q + 7'd1;
          end else begin
            if (at_cs) begin
              cs_ok_d = ((cs_first || cs_ok_q) && cs_match);
              cs_d    = cs_shifted;
            end else if (in_sum) begin
              // The CRC's eight steps here, not in a continuous assign: a simulator runs them
              // only for a byte in the sum (the Verilated top evaluates every assign every clock).
              cs_d = checksum_update(cfg_checksum_i, cs_in, b_data);
            end else begin
              cs_d = cs_in;
            end
            if (at_last) begin
              if (cs_ok_d) begin
                state_d = StEmit;
                k_d     = 6'd0;
                k_zero  = 1'b1;
                p_d     = s_q;
              end else begin
                cks_d  = cks_q + 1'b1;
                skip_d = skip_q + 1'b1;
                s_d    = s_q + 7'd1;
                k_d    = 6'd0;
                k_zero = 1'b1;
                p_d    = s_q + 7'd1;
              end
            end else begin
              k_d    = k_q + 6'd1;
              k_inc  = 1'b1;
              p_d    = at_end ? s_q : p_q + 7'd1;  // as above
            end
          end
        end
      end
      default: state_d = StScan;
    endcase

    if (k_inc)
      kf_d = k_flags(k_q + 6'd1, cfg_sync_len_i, cfg_sync_i, cs_start_q, last_k_q, cfg_checksum_from_i);
    else if (k_zero || (at_zero && took_q))
      kf_d = k_flags(6'd0, cfg_sync_len_i, cfg_sync_i, cs_start_q, last_k_q, cfg_checksum_from_i);
    else
      kf_d = kf_q;

    // The input side: a byte is taken unless the ring is full.
    if (take) begin
      wr_d = wr_q + 7'd1;
      if (s_gap_i) ovr_d = ovr_q + 1'b1;
      if (s_err_i) lerr_d = lerr_q + 1'b1;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StScan;
      wr_q    <= 7'd0;
      s_q     <= 7'd0;
      k_q     <= 6'd0;
      cs_q    <= 32'd0;
      cs_ok_q <= 1'b0;
      ftime_q <= '0;
      valid_q <= 1'b0;
      first_q <= 1'b0;
      last_q  <= 1'b0;
      data_q  <= 8'd0;
      time_q  <= '0;
      good_q  <= '0;
      cks_q   <= '0;
      skip_q  <= '0;
      ovr_q   <= '0;
      lerr_q  <= '0;
      took_q  <= 1'b0;
      kf_q       <= 15'd1 << KfZero;
      p_q        <= 7'd0;
      wr_prev_q  <= 7'd0;
      last_k_q   <= 7'd0;
      cs_start_q <= 7'd0;
      cs_size_q  <= 3'd1;
      cs_init_q  <= 32'd0;
    end else begin
      state_q <= state_d;
      wr_q    <= wr_d;
      s_q     <= s_d;
      k_q     <= k_d;
      cs_q    <= cs_d;
      cs_ok_q <= cs_ok_d;
      ftime_q <= ftime_d;
      valid_q <= valid_d;
      first_q <= first_d;
      last_q  <= last_d;
      data_q  <= data_d;
      time_q  <= time_d;
      good_q  <= good_d;
      cks_q   <= cks_d;
      skip_q  <= skip_d;
      ovr_q   <= ovr_d;
      lerr_q  <= lerr_d;
      took_q  <= took_d;
      kf_q       <= kf_d;
      p_q        <= p_d;
      wr_prev_q  <= wr_q;
      last_k_q   <= last_k_d;
      cs_start_q <= cs_start_d;
      cs_size_q  <= cs_size_d;
      cs_init_q  <= checksum_initial(cfg_checksum_i);
    end
  end

  assign s_ready_o      = (held != 7'(nf_serial_pkg::RingSize));
  assign m_valid_o      = valid_q;
  assign m_data_o       = data_q;
  assign m_first_o      = first_q;
  assign m_last_o       = last_q;
  assign m_time_o       = time_q;
  assign cnt_good_o     = good_q;
  assign cnt_checksum_o = cks_q;
  assign cnt_skipped_o  = skip_q;
  assign cnt_overrun_o  = ovr_q;
  assign cnt_line_err_o = lerr_q;

endmodule
`default_nettype wire
