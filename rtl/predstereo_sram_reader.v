// SPDX-License-Identifier: Apache-2.0
// The ISP-side SRAM reader of SPEC section 7: on `start` it reads `lines`
// lines from each of the two read ports of a dual-ported SRAM, line k from
// left_base + k and right_base + k, and hands them on as the beats of
// SPEC section 2 (left line in bytes 0-63, right in 64-127, tlast on the
// last), one a clock while the sink is ready.
//
// An SRAM answers READ_LATENCY clocks after its enable and cannot be
// stalled, so a read is issued only when its line has a place in the
// predstereo_line_fifo: `credits_q` counts the reads issued and not yet
// handed on, and never exceeds the FIFO's DEPTH. Each read's {landing,
// last} travels beside it through the SRAM's latency in predstereo_delays.
//
// ISSUE_AHEAD picks the form. 1 (FPGA): the issue is a register, decided a
// clock ahead as if the sink took nothing in the clock it issues, and the
// FIFO is REGISTERED (two entries more, the beat from flops): the sink's
// tready reaches only flops' D inputs. 0 (ASIC): a read may also go out in
// a clock that hands one on, and the FIFO is a BYPASS of READ_LATENCY
// entries.
//
// The frame's bases and length are taken at `start`; the first read goes
// out the clock after, which tests the length from registers. `start`
// while busy is ignored and shown on `start_ignored` (one clock); `lines`
// = 0 reads nothing and leaves `busy` low.
`default_nettype none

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
    input  wire [511:0]          sram_l_rdata,
    output wire                  sram_r_en,
    output wire [ADDR_WIDTH-1:0] sram_r_addr,
    input  wire [511:0]          sram_r_rdata,
    output wire [1023:0]         m_axis_tdata,
    output wire                  m_axis_tvalid,
    input  wire                  m_axis_tready,
    output wire                  m_axis_tlast
);

  localparam integer HALF  = 512;                                          // bits of one image's line
  localparam integer DEPTH = (ISSUE_AHEAD != 0) ? READ_LATENCY + 2 : READ_LATENCY;  // + the beat on the output and the clock the issue runs ahead
  localparam [2:0]   ROOM  = DEPTH[2:0];
  localparam [ADDR_WIDTH-1:0] ONE = 1;

  generate
    if (READ_LATENCY < 1 || READ_LATENCY > 2) begin : g_bad_latency
      predstereo_parameter_error_READ_LATENCY_must_be_1_or_2 u_error ();
    end
    if (FANOUT_COPIES < 1 || FANOUT_COPIES > 64) begin : g_bad_copies
      predstereo_parameter_error_FANOUT_COPIES_must_be_1_to_64 u_error ();
    end
    if (ISSUE_AHEAD < 0 || ISSUE_AHEAD > 1) begin : g_bad_issue
      predstereo_parameter_error_ISSUE_AHEAD_must_be_0_or_1 u_error ();
    end
    if (ADDR_WIDTH < 2 || ADDR_WIDTH > 32) begin : g_bad_addr_width  // 2: to_issue_q is compared with 2
      predstereo_parameter_error_ADDR_WIDTH_must_be_2_to_32 u_error ();
    end
  endgenerate

  // A start is taken in its clock; in the next (`taken_q`) the length tests,
  // registered from `lines` in every clock, say whether there is anything to
  // read. While idle the counters follow the request in every clock, so their
  // load is one LUT of registers, not the start pin fanned out.
  reg  busy_q, taken_q, lines_any_q, lines_one_q;
  wire first    = taken_q && lines_any_q;  // the frame's first read goes out in this clock
  wire busy_now = busy_q || first;
  wire idle     = !busy_now;

  reg                  more_q, one_q;  // from the clock after taken_q: to_issue_q != 0, == 1
  reg [ADDR_WIDTH-1:0] to_issue_q, addr_l_q, addr_r_q;
  reg [2:0]            credits_q;      // reads issued and not yet handed on, 0..DEPTH
  reg                  issue_q;        // ISSUE_AHEAD 1: this clock issues
  wire                 issue;
  wire more_now  = first || more_q;
  wire one_now   = taken_q ? lines_one_q : one_q;  // this clock's read is the frame's last
  wire more_next = issue ? !one_now : more_now;

  // The reads after this clock, if the sink's tready is `ready`, from the
  // state as arguments: {credits, issue the next clock, busy, issue now}.
  function [5:0] after(input ready, input valid, input last, input [2:0] credits_now, input ahead_now, input more,
                       input one, input reset, input taken, input lines_any, input busy_was);
    reg       handed, issue_now;
    reg [2:0] credits;
    begin
      handed    = valid && ready;
      issue_now = (ISSUE_AHEAD != 0) ? ahead_now : more && (credits_now < ROOM || handed);
      credits   = credits_now + {2'b00, issue_now} - {2'b00, handed};
      after     = {credits, !reset && (issue_now ? !one : more) && credits < ROOM,
                   taken ? lines_any : busy_was && !(handed && last), issue_now};
    end
  endfunction
  wire [2:0] credits_next;
  wire       issue_next, busy_next, issue_now_picked;
  predstereo_pick #(
      .WIDTH(6)
  ) u_pick_reads (
      .sel    (m_axis_tready),
      .if_one (after(1'b1, m_axis_tvalid, m_axis_tlast, credits_q, issue_q || first, more_now, one_now, rst, taken_q, lines_any_q, busy_q)),
      .if_zero(after(1'b0, m_axis_tvalid, m_axis_tlast, credits_q, issue_q || first, more_now, one_now, rst, taken_q, lines_any_q, busy_q)),
      .picked ({credits_next, issue_next, busy_next, issue_now_picked})
  );
  assign issue = (ISSUE_AHEAD != 0) ? (issue_q || first) : issue_now_picked;

  // {a line lands, it is the frame's last}: one clock before the SRAM's rdata, then with it.
  wire [1:0] landing_next, landing;
  predstereo_delay #(
      .WIDTH(2),
      .DEPTH(READ_LATENCY - 1)
  ) u_in_flight (
      .clk     (clk),
      .rst     (rst),
      .in_bits ({issue, one_now}),
      .out_bits(landing_next)
  );
  predstereo_delay #(
      .WIDTH(2),
      .DEPTH(1)
  ) u_landing (
      .clk     (clk),
      .rst     (rst),
      .in_bits (landing_next),
      .out_bits(landing)
  );

  // The FIFO holds {tlast, the two status bytes} apart from the rest, as its
  // side band: a sink decodes them as they arrive (predstereo_top's line
  // interface does, a clock ahead of its beat register), so they leave from flops.
  wire [2*HALF:0] line_out;
  predstereo_line_fifo #(
      .WIDTH     (2 * HALF + 1),
      .SIDE_WIDTH(17),
      .DEPTH     (DEPTH),
      .BUFFER    ((ISSUE_AHEAD != 0) ? "REGISTERED" : "BYPASS"),
      .COPIES    (FANOUT_COPIES)
  ) u_fifo (
      .clk      (clk),
      .rst      (rst),
      .push_next(landing_next[1]),
      .push     (landing[1]),
      .push_data({landing[0], sram_r_rdata[HALF-1 -: 8], sram_l_rdata[HALF-1 -: 8],
                  sram_r_rdata[HALF-9:0], sram_l_rdata[HALF-9:0]}),
      .m_valid  (m_axis_tvalid),
      .m_data   (line_out),
      .m_ready  (m_axis_tready)
  );
  assign {m_axis_tlast, m_axis_tdata[2*HALF-1 -: 8], m_axis_tdata[HALF-1 -: 8]} = line_out[2*HALF -: 17];
  assign {m_axis_tdata[2*HALF-9:HALF], m_axis_tdata[HALF-9:0]} = line_out[2*HALF-17:0];

  always @(posedge clk) begin
    if (rst) begin
      {busy_q, taken_q, more_q, one_q, issue_q} <= 5'b00000;
      credits_q  <= 3'd0;
      to_issue_q <= {ADDR_WIDTH{1'b0}};
    end else begin
      taken_q   <= start && idle;
      busy_q    <= busy_next;
      more_q    <= more_next;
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

  assign busy          = busy_now;
  assign start_ignored = start && busy_now;
  assign {sram_l_en, sram_r_en}     = {issue, issue};
  assign {sram_l_addr, sram_r_addr} = {addr_l_q, addr_r_q};

endmodule

`default_nettype wire
