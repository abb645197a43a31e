// SPDX-License-Identifier: Apache-2.0
// The ISP-side SRAM reader of SPEC section 7: on `start` it reads `lines`
// lines from both ports of a dual-ported SRAM, line k from left_base + k
// and right_base + k, and hands them on as SPEC section 2's beats, one a
// clock while the sink is ready. An SRAM cannot be stalled, so a read is
// issued only when its line has a place in the predstereo_line_fifo:
// `credits_q` (reads issued, not yet handed on) never exceeds its DEPTH.
// ISSUE_AHEAD 1 (FPGA): the issue is a register decided a clock ahead, as
// if the sink took nothing then, and the FIFO is REGISTERED; 0 (ASIC): a
// read may go out in a clock that hands one on, and the FIFO is a BYPASS.
// `start` while busy is ignored and shown on `start_ignored`.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_sram_reader #(
    parameter integer ADDR_WIDTH    = 20,  // line address bits: 20 holds the largest legal frame (2^24 - 1 pixels, 798,916 lines)
    parameter integer READ_LATENCY  = 1,   // clocks from a read enable to its rdata: 1 or 2
    parameter integer FANOUT_COPIES = 8,   // copies of the FIFO's steering registers
    parameter integer ISSUE_AHEAD   = 1    // 1: issue registered a clock ahead, REGISTERED FIFO (FPGA); 0: issue as logic of tready, BYPASS (ASIC)
) (
    input  wire                  clk,
    input  wire                  rst,
    input  wire                  start,
    input  wire [ADDR_WIDTH-1:0] left_base,
    input  wire [ADDR_WIDTH-1:0] right_base,
    input  wire [ADDR_WIDTH-1:0] lines,
    output wire                  busy,
    output wire                  start_ignored,
    output wire                  sram_l_en,
    output wire [ADDR_WIDTH-1:0] sram_l_addr,
    input  wire [`PREDSTEREO_LINE_BYTES*8-1:0] sram_l_rdata,
    output wire                  sram_r_en,
    output wire [ADDR_WIDTH-1:0] sram_r_addr,
    input  wire [`PREDSTEREO_LINE_BYTES*8-1:0] sram_r_rdata,
    output wire [`PREDSTEREO_BEAT_WIDTH-1:0]   m_axis_tdata,
    output wire                  m_axis_tvalid,
    input  wire                  m_axis_tready,
    output wire                  m_axis_tlast
);

  localparam integer HALF  = `PREDSTEREO_LINE_BYTES * 8;  // bits of one image's line (SPEC 2), as the ports have it
  localparam integer SIDE  = 17;   // {tlast, both status bytes}: what a sink decodes as it arrives
  localparam integer DEPTH = (ISSUE_AHEAD != 0) ? READ_LATENCY + 2 : READ_LATENCY;  // + the beat on the output and the clock the issue runs ahead
  localparam integer CREDIT_BITS = $clog2(DEPTH + 1);
  localparam [CREDIT_BITS-1:0] ROOM = DEPTH[CREDIT_BITS-1:0];
  localparam [CREDIT_BITS-1:0] ONE_CREDIT = 1;
  localparam [ADDR_WIDTH-1:0]  ONE = 1;

  generate
    if (READ_LATENCY < 1 || READ_LATENCY > 2) begin : g_bad_latency predstereo_parameter_error_READ_LATENCY_must_be_1_or_2 u_error (); end
    if (FANOUT_COPIES < 1 || FANOUT_COPIES > 64) begin : g_bad_copies predstereo_parameter_error_FANOUT_COPIES_must_be_1_to_64 u_error (); end
    if (ISSUE_AHEAD < 0 || ISSUE_AHEAD > 1) begin : g_bad_issue predstereo_parameter_error_ISSUE_AHEAD_must_be_0_or_1 u_error (); end
    if (ADDR_WIDTH < 2 || ADDR_WIDTH > 32) begin : g_bad_addr_width predstereo_parameter_error_ADDR_WIDTH_must_be_2_to_32 u_error (); end  // 2: to_issue_q is compared with 2
  endgenerate

  // While idle the counters follow the request in every clock (their load is
  // one LUT of registers, not the start pin fanned out); the clock after a
  // start (`taken_q`) tests the length from registers of `lines`.
  reg  busy_q, taken_q, lines_any_q, lines_one_q, more_q, one_q, issue_q;
  reg  [ADDR_WIDTH-1:0]  to_issue_q, addr_l_q, addr_r_q;
  reg  [CREDIT_BITS-1:0] credits_q;
  wire first    = taken_q && lines_any_q;  // the frame's first read goes out in this clock
  wire busy_now = busy_q || first;
  wire idle     = !busy_now;
  wire more_now = first || more_q;                 // the frame has lines left to read
  wire one_now  = taken_q ? lines_one_q : one_q;   // this clock's read is the frame's last
  wire issue;

  // {credits, issue in the next clock, busy, issue now} after this clock if
  // the sink's tready is `ready` (every input an argument: a continuous
  // assignment is sensitive to its arguments only).
  function [CREDIT_BITS+2:0] after(input ready, input valid, input last, input [CREDIT_BITS-1:0] credits_now,
                                   input ahead, input more, input one, input reset, input was_busy);
    reg                   handed, issue_now;
    reg [CREDIT_BITS-1:0] credits;
    begin
      handed    = valid && ready;
      issue_now = (ISSUE_AHEAD != 0) ? ahead : more && (credits_now < ROOM || handed);
      credits   = credits_now + (issue_now ? ONE_CREDIT : 0) - (handed ? ONE_CREDIT : 0);
      after     = {credits, !reset && (issue_now ? !one : more) && credits < ROOM,
                   was_busy && !(handed && last), issue_now};
    end
  endfunction
  wire [CREDIT_BITS-1:0] credits_next;
  wire                   issue_next, busy_next, issue_now;
  predstereo_pick #(
      .WIDTH(CREDIT_BITS + 3)
  ) u_pick_reads (
      .sel    (m_axis_tready),
      .if_one (after(1'b1, m_axis_tvalid, m_axis_tlast, credits_q, issue_q || first, more_now, one_now, rst, busy_q)),
      .if_zero(after(1'b0, m_axis_tvalid, m_axis_tlast, credits_q, issue_q || first, more_now, one_now, rst, busy_q)),
      .picked ({credits_next, issue_next, busy_next, issue_now})
  );
  // Ahead, the pick's issue_now is this same register value: taking it from the registers keeps the
  // SRAM enables off the tready path through the kept pick hierarchy.
  assign issue = (ISSUE_AHEAD != 0) ? (issue_q || first) : issue_now;

  // {a line lands, it is the frame's last}: a clock before the SRAM's rdata, then with it.
  wire [1:0] landing_next, landing;
  predstereo_delay #(.WIDTH(2), .DEPTH(READ_LATENCY - 1)) u_in_flight (.clk(clk), .rst(rst), .in_bits({issue, one_now}), .out_bits(landing_next));
  predstereo_delay #(.WIDTH(2), .DEPTH(1)) u_landing (.clk(clk), .rst(rst), .in_bits(landing_next), .out_bits(landing));

  // The side band leaves the FIFO from flops: predstereo_top's line interface decodes it a clock ahead of its beat register.
  wire [2*HALF:0] line_out;
  predstereo_line_fifo #(
      .WIDTH     (2 * HALF + 1),
      .SIDE_WIDTH(SIDE),
      .DEPTH     (DEPTH),
      .BUFFER    ((ISSUE_AHEAD != 0) ? "REGISTERED" : "BYPASS"),
      .COPIES    (FANOUT_COPIES)
  ) u_fifo (
      .clk      (clk),
      .rst      (rst),
      .push_next(landing_next[1]),
      .push     (landing[1]),
      .push_data({landing[0], sram_r_rdata[HALF-1 -: 8], sram_l_rdata[HALF-1 -: 8], sram_r_rdata[HALF-9:0], sram_l_rdata[HALF-9:0]}),
      .m_valid  (m_axis_tvalid),
      .m_data   (line_out),
      .m_ready  (m_axis_tready)
  );
  assign {m_axis_tlast, m_axis_tdata[2*HALF-1 -: 8], m_axis_tdata[HALF-1 -: 8]} = line_out[2*HALF -: SIDE];
  assign {m_axis_tdata[2*HALF-9:HALF], m_axis_tdata[HALF-9:0]} = line_out[2*HALF-SIDE:0];

  always @(posedge clk) begin
    if (rst) begin
      {busy_q, taken_q, more_q, one_q, issue_q} <= 5'b00000;
      credits_q  <= {CREDIT_BITS{1'b0}};
      to_issue_q <= {ADDR_WIDTH{1'b0}};
    end else begin
      taken_q   <= start && idle;
      busy_q    <= taken_q ? lines_any_q : busy_next;
      more_q    <= issue ? !one_now : more_now;
      issue_q   <= (ISSUE_AHEAD != 0) && issue_next;
      credits_q <= credits_next;
      if (issue) one_q <= (to_issue_q == ONE + ONE);
      if (idle)       to_issue_q <= lines;
      else if (issue) to_issue_q <= to_issue_q - ONE;
    end
  end
  always @(posedge clk) begin
    lines_any_q <= (lines != {ADDR_WIDTH{1'b0}});
    lines_one_q <= (lines == ONE);
    if (idle) begin
      addr_l_q <= left_base;
      addr_r_q <= right_base;
    end else if (issue) begin
      addr_l_q <= addr_l_q + ONE;
      addr_r_q <= addr_r_q + ONE;
    end
  end

  assign {busy, start_ignored}      = {busy_now, start && busy_now};
  assign {sram_l_en, sram_r_en}     = {issue, issue};
  assign {sram_l_addr, sram_r_addr} = {addr_l_q, addr_r_q};

endmodule

`default_nettype wire
