// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_sram_reader (SPEC section 7) against an SRAM
// whose two ports answer READ_LATENCY clocks after an enable with the line
// {zeros, address} and with free bits in every other clock. From any state,
// with `rst` high in the first clock and free after it, and the start, the
// frame settings and the sink's tready free in every clock:
//   - a start while idle begins a frame (busy high until its last beat is
//     handed on, or not at all for lines = 0); a start while busy is
//     ignored and shows on start_ignored in its clock, and only then;
//   - the reads of a frame are line k = 0, 1, ... of both images in order,
//     from base + k (wrapping), each once, both ports together, never past
//     the frame and never while idle;
//   - the k-th beat handed on is {right line k, left line k}, tlast exactly
//     on k = lines - 1: none lost, doubled or reordered, whatever tready does;
//   - a beat offered and not taken stays, unchanged, to the next clock.
// The harness counts a frame's reads and beats; with probes of the reader's
// counters (connected in formal/sram_reader.sby) the counts are inductive.
`default_nettype none
`include "predstereo_defs.vh"

module sram_reader_check #(
    parameter integer READ_LATENCY = 1,  // the SRAM under the reader: 1 or 2
    parameter integer ISSUE_AHEAD  = 1   // the reader's form: 1 read issue registered ahead, 0 issue as logic of tready
) (
    input wire                  clk,
    input wire                  rst_in,
    input wire                  start,
    input wire [AW-1:0]         left_base,
    input wire [AW-1:0]         right_base,
    input wire [AW-1:0]         lines,
    input wire                  m_axis_tready,
    input wire [`PREDSTEREO_LINE_BYTES*8-1:0] garbage_l,
    input wire [`PREDSTEREO_LINE_BYTES*8-1:0] garbage_r
);

  localparam integer AW = 4;  // 16 lines: every length and the wrap within reach

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first || rst_in;

  wire          busy, start_ignored, sram_l_en, sram_r_en, tvalid, tlast;
  wire [AW-1:0] sram_l_addr, sram_r_addr;
  wire [1023:0] tdata;

  // The SRAM: a read's address, READ_LATENCY clocks on, as the line's contents.
  reg [AW-1:0] due_l_q [0:1];
  reg [AW-1:0] due_r_q [0:1];
  reg [1:0]    due_q;
  always @(posedge clk) begin
    due_q      <= {due_q[0], sram_l_en};
    due_l_q[0] <= sram_l_addr;
    due_l_q[1] <= due_l_q[0];
    due_r_q[0] <= sram_r_addr;
    due_r_q[1] <= due_r_q[0];
  end
  wire [511:0] rdata_l = due_q[READ_LATENCY-1] ? {{(512-AW){1'b0}}, due_l_q[READ_LATENCY-1]} : garbage_l;
  wire [511:0] rdata_r = due_q[READ_LATENCY-1] ? {{(512-AW){1'b0}}, due_r_q[READ_LATENCY-1]} : garbage_r;

  predstereo_sram_reader #(
      .ADDR_WIDTH   (AW),
      .READ_LATENCY (READ_LATENCY),
      .FANOUT_COPIES(1),
      .ISSUE_AHEAD  (ISSUE_AHEAD)
  ) dut (
      .clk          (clk),
      .rst          (rst),
      .start        (start),
      .left_base    (left_base),
      .right_base   (right_base),
      .lines        (lines),
      .busy         (busy),
      .start_ignored(start_ignored),
      .sram_l_en    (sram_l_en),
      .sram_l_addr  (sram_l_addr),
      .sram_l_rdata (rdata_l),
      .sram_r_en    (sram_r_en),
      .sram_r_addr  (sram_r_addr),
      .sram_r_rdata (rdata_r),
      .m_axis_tdata (tdata),
      .m_axis_tvalid(tvalid),
      .m_axis_tready(m_axis_tready),
      .m_axis_tlast (tlast)
  );

  // Probes of the reader's state (formal/sram_reader.sby connects them after flattening); the
  // FIFO's own invariants are asserted inside it (rtl/predstereo_line_fifo.v under FORMAL).
  localparam integer RING  = (ISSUE_AHEAD != 0) ? 1 : 0;
  localparam integer DEPTH = (RING != 0) ? READ_LATENCY + 2 : READ_LATENCY;  // the FIFO's entries
  localparam integer CREDIT_BITS = $clog2(DEPTH + 1);  // as the reader sizes credits_q
  wire [CREDIT_BITS-1:0] probe_outstanding;  // dut.credits_q
  wire [2:0]    probe_held;         // dut.u_fifo.formal_held
  wire [1:0]    probe_head;         // dut.u_fifo.formal_head
  wire [4*1025-1:0] probe_entries;  // dut.u_fifo.formal_entries: entry e in [1025*e +: 1025] (the ring: side bits zero)
  wire [4*17-1:0]   probe_sides;    // dut.u_fifo.formal_sides: the ring's side queue, place p in [17*p +: 17]
  wire [AW-1:0] probe_to_issue;     // dut.to_issue_q
  wire          probe_more;         // dut.more_q
  wire          probe_one;          // dut.one_q
  wire          probe_issue;        // dut.issue (issue_q at ISSUE_AHEAD 1)
  wire          probe_taken;        // dut.taken_q
  wire          probe_busy_q;       // dut.busy_q
  wire          probe_lines_any;    // dut.lines_any_q
  wire          probe_lines_one;    // dut.lines_one_q
  wire [1:0]    probe_next;         // dut.landing_next: {a read lands in the next clock, it is the last}
  wire [1:0]    probe_now;          // dut.landing: {a read lands now, it is the last}
  // [1]: lands now, [0]: lands in the next clock (READ_LATENCY 2: already issued)
  wire [1:0]    probe_landing = {probe_now[1], READ_LATENCY == 2 && probe_next[1]};
  wire [1:0]    probe_last    = {probe_now[0], READ_LATENCY == 2 && probe_next[0]};

  // What the frame should be: settings at its start, reads issued, beats handed on.
  reg          active_q;
  reg          accepted_q;  // a start was taken in the last clock
  reg [AW-1:0] base_l_q, base_r_q, lines_q;
  reg [AW:0]   issued_q, handed_q;
  wire         accept    = start && !busy;
  wire         handshake = tvalid && m_axis_tready;
  always @(posedge clk) accepted_q <= !rst && accept;
  always @(posedge clk) begin
    if (rst) begin
      active_q <= 1'b0;
      issued_q <= 0;
      handed_q <= 0;
    end else if (accept) begin
      active_q <= (lines != 0);
      base_l_q <= left_base;
      base_r_q <= right_base;
      lines_q  <= lines;
      issued_q <= 0;
      handed_q <= 0;
    end else begin
      if (sram_l_en) issued_q <= issued_q + 1'b1;
      if (handshake) handed_q <= handed_q + 1'b1;
      if (handshake && tlast) active_q <= 1'b0;
    end
  end

  wire [AW-1:0] line_in  = handed_q[AW-1:0];
  wire [AW-1:0] read_at  = issued_q[AW-1:0];
  // The landing line's index and the index of the line behind the head of the buffer.
  wire [AW:0]   landing_index = handed_q + probe_held;

  // A buffer position, the entry at it, and the beat line k must give.
  function [1:0] wrap(input [2:0] position);
    wrap = (position >= DEPTH) ? position - DEPTH : position;
  endfunction
  function [1024:0] entry(input [1:0] index);
    entry = (index == 0) ? probe_entries[0 +: 1025] : (index == 1) ? probe_entries[1025 +: 1025]
          : (index == 2) ? probe_entries[2050 +: 1025] : probe_entries[3075 +: 1025];
  endfunction
  function [1024:0] line_word(input [AW:0] k);
    line_word = {k + 1'b1 == lines_q, {(512-AW){1'b0}}, base_r_q + k[AW-1:0], {(512-AW){1'b0}}, base_l_q + k[AW-1:0]};
  endfunction
  function [16:0] side_band(input [1024:0] word);
    side_band = {word[1024:1016], word[504 +: 8]};
  endfunction
  // A line as the FIFO holds it: the side band on top, and the ring's entries without it.
  function [1024:0] as_held(input [1024:0] word);
    as_held = {RING != 0 ? 17'd0 : side_band(word), word[1015:512], word[503:0]};
  endfunction
  integer i;

  reg past_valid = 1'b0;
  always @(posedge clk) past_valid <= 1'b1;

  always @(*) begin
    if (!first) begin
      assert (busy == active_q);
      assert (start_ignored == (start && busy));
      assert (sram_l_en == sram_r_en);
      if (sram_l_en) assert (active_q && issued_q < lines_q);
      if (active_q) assert (sram_l_addr == base_l_q + read_at && sram_r_addr == base_r_q + read_at);
      if (tvalid) assert (active_q && handed_q < issued_q);
      if (handshake) begin
        assert (tdata[511:0]    == {{(512-AW){1'b0}}, base_l_q + line_in});
        assert (tdata[1023:512] == {{(512-AW){1'b0}}, base_r_q + line_in});
        assert (tlast == (handed_q + 1'b1 == lines_q));
      end
      // Inductive strengthening: the reader's counters against the harness's.
      assert (probe_outstanding == issued_q - handed_q && probe_outstanding <= DEPTH);
      assert (probe_held <= DEPTH && probe_head < DEPTH);
      assert (probe_outstanding == probe_held + probe_landing[0] + probe_landing[1]);
      if (probe_issue) assert (probe_outstanding < DEPTH || (ISSUE_AHEAD == 0 && handshake));
      assert (issued_q <= lines_q || !active_q);
      if (active_q) assert (probe_to_issue == lines_q - issued_q[AW-1:0] && handed_q <= lines_q);
      if (!active_q) assert (probe_outstanding == 0);
      // The clock after a start: the length tests hold the frame's, and the first read goes out if it has lines.
      assert (probe_taken == accepted_q);
      if (probe_taken) assert (probe_lines_any == (lines_q != 0) && probe_lines_one == (lines_q == 1)
                               && issued_q == 0 && handed_q == 0 && !probe_more && !probe_busy_q
                               && probe_issue == (lines_q != 0));
      else if (active_q) assert (probe_busy_q && probe_more == (probe_to_issue != 0) && probe_one == (probe_to_issue == 1));
      else assert (!probe_busy_q && !probe_more && !probe_issue);
      // Every line in the buffer, oldest at the head, and the reads in flight behind them.
      for (i = 0; i < DEPTH; i = i + 1) begin
        if (i < probe_held) begin
          assert (entry(wrap(probe_head + i)) == as_held(line_word(handed_q + i)));
          if (RING != 0) assert (probe_sides[17*i +: 17] == side_band(line_word(handed_q + i)));
        end
      end
      if (RING == 0) assert (probe_sides == 0);
      if (probe_landing[1])
        assert (probe_last[1] == (landing_index + 1'b1 == lines_q) && due_q[READ_LATENCY-1]
                && due_l_q[READ_LATENCY-1] == base_l_q + landing_index[AW-1:0]
                && due_r_q[READ_LATENCY-1] == base_r_q + landing_index[AW-1:0]);
      if (probe_landing[0])
        assert (probe_last[0] == (landing_index + probe_landing[1] + 1'b1 == lines_q) && due_q[0]
                && due_l_q[0] == base_l_q + landing_index[AW-1:0] + probe_landing[1]
                && due_r_q[0] == base_r_q + landing_index[AW-1:0] + probe_landing[1]);
      // While a frame runs, the SRAM answers exactly the reads the reader waits for.
      if (READ_LATENCY == 1 && active_q) assert (due_q[0] == probe_landing[1]);
      if (READ_LATENCY == 1) assert (probe_next[1] == probe_issue);  // at latency 1 the next clock's landing is this clock's read
    end
  end

  // A beat offered and not taken stays, unchanged.
  always @(posedge clk) begin
    if (past_valid && !first && !rst && $past(tvalid && !m_axis_tready && !rst && !first)) begin
      assert (tvalid && tdata == $past(tdata) && tlast == $past(tlast));
    end
  end

endmodule

`default_nettype wire
