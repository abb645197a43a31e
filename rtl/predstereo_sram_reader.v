// The ISP-side SRAM reader of SPEC section 7: on `start` it reads `lines`
// lines from each of the two read ports of a dual-ported SRAM, line k from
// left_base + k and right_base + k, and hands them on as the beats of
// SPEC section 2 (left line in bytes 0-63, right in 64-127, tlast on the
// last), one a clock while the sink is ready.
//
// An SRAM answers READ_LATENCY clocks after its enable and cannot be
// stalled, so a read is issued only when the beat it returns has a place:
// `outstanding_q` counts the reads issued and not yet handed on, and never
// exceeds READ_LATENCY. A line that lands while the sink is ready and no
// older line waits goes straight to the output; otherwise it goes into a
// READ_LATENCY-entry skid buffer, which is therefore never full when a line
// lands. So under back-pressure no read is lost or repeated, and at full
// speed a line is read every clock with no buffer in its way.
//
// The frame's bases and length are taken at `start`; the host may set up
// the next frame while this one is read. `start` while busy is ignored and
// reported on `start_ignored` (one clock); `lines` = 0 reads nothing.
`default_nettype none

module predstereo_sram_reader #(
    parameter integer ADDR_WIDTH   = 20,  // line address bits: 20 holds the largest legal frame (2^24 - 1 pixels, 798,916 lines)
    parameter integer READ_LATENCY = 1    // clocks from a read enable to its rdata: 1 or 2
) (
    input  wire                  clk,
    input  wire                  rst,
    // Frame request
    input  wire                  start,
    input  wire [ADDR_WIDTH-1:0] left_base,
    input  wire [ADDR_WIDTH-1:0] right_base,
    input  wire [ADDR_WIDTH-1:0] lines,
    output wire                  busy,
    output wire                  start_ignored,
    // The two SRAM read ports
    output wire                  sram_l_en,
    output wire [ADDR_WIDTH-1:0] sram_l_addr,
    input  wire [511:0]          sram_l_rdata,
    output wire                  sram_r_en,
    output wire [ADDR_WIDTH-1:0] sram_r_addr,
    input  wire [511:0]          sram_r_rdata,
    // Beats (SPEC section 2)
    output wire [1023:0]         m_axis_tdata,
    output wire                  m_axis_tvalid,
    input  wire                  m_axis_tready,
    output wire                  m_axis_tlast
);

  localparam integer BEAT_BITS = 1024;
  localparam integer DEPTH     = READ_LATENCY;  // skid entries: one per read that can be in flight
  localparam [1:0]   MAX_OUT   = READ_LATENCY[1:0];  // reads that may be issued and not yet handed on

  generate
    if (READ_LATENCY < 1 || READ_LATENCY > 2) begin : g_bad_latency
      predstereo_parameter_error_READ_LATENCY_must_be_1_or_2 u_error ();
    end
    if (ADDR_WIDTH < 1 || ADDR_WIDTH > 32) begin : g_bad_addr_width
      predstereo_parameter_error_ADDR_WIDTH_must_be_1_to_32 u_error ();
    end
  endgenerate

  reg                  busy_q;
  reg [ADDR_WIDTH-1:0] to_issue_q;   // lines of the frame not yet read
  reg [ADDR_WIDTH-1:0] addr_l_q, addr_r_q;
  reg [1:0]            outstanding_q;  // reads issued and not yet handed on, 0..READ_LATENCY
  reg [1:0]            held_q;         // lines in the skid buffer, 0..DEPTH

  // --------------------------------------------------------------- output
  // Each read carries its tlast beside it through the SRAM's latency.
  reg [READ_LATENCY-1:0] landing_q;  // [READ_LATENCY-1]: rdata holds a read of this frame now
  reg [READ_LATENCY-1:0] last_q;

  reg  [BEAT_BITS:0] skid_q [0:DEPTH-1];  // {tlast, beat}
  reg                head_q, tail_q;      // skid buffer pointers (DEPTH <= 2)
  wire               landing  = landing_q[READ_LATENCY-1];
  wire [BEAT_BITS:0] landed   = {last_q[READ_LATENCY-1], sram_r_rdata, sram_l_rdata};
  wire               held_any = (held_q != 2'd0);
  wire [BEAT_BITS:0] out_word = held_any ? skid_q[head_q] : landed;

  assign m_axis_tvalid = held_any || landing;
  assign m_axis_tdata  = out_word[BEAT_BITS-1:0];
  assign m_axis_tlast  = out_word[BEAT_BITS];

  wire pop  = m_axis_tvalid && m_axis_tready;
  // A landing line bypasses the buffer only when it is the one on the output.
  wire push = landing && !(!held_any && m_axis_tready);

  // ---------------------------------------------------------------- reads
  wire room  = (outstanding_q < MAX_OUT) || pop;
  wire issue = busy_q && (to_issue_q != {ADDR_WIDTH{1'b0}}) && room;
  wire issue_last = (to_issue_q == {{(ADDR_WIDTH-1){1'b0}}, 1'b1});

  wire accept = start && !busy_q;

  always @(posedge clk) begin
    if (rst) begin
      busy_q        <= 1'b0;
      to_issue_q    <= {ADDR_WIDTH{1'b0}};
      outstanding_q <= 2'd0;
      held_q        <= 2'd0;
      head_q        <= 1'b0;
      tail_q        <= 1'b0;
    end else begin
      if (accept) begin
        busy_q     <= (lines != {ADDR_WIDTH{1'b0}});
        to_issue_q <= lines;
      end else begin
        if (pop && m_axis_tlast) busy_q <= 1'b0;
        if (issue) to_issue_q <= to_issue_q - 1'b1;
      end
      outstanding_q <= outstanding_q + {1'b0, issue} - {1'b0, pop};
      held_q        <= held_q + {1'b0, push} - {1'b0, pop && held_any};
      if (push) tail_q <= (DEPTH == 1) ? 1'b0 : !tail_q;
      if (pop && held_any) head_q <= (DEPTH == 1) ? 1'b0 : !head_q;
    end
  end

  always @(posedge clk) begin
    if (accept) begin
      addr_l_q <= left_base;
      addr_r_q <= right_base;
    end else if (issue) begin
      addr_l_q <= addr_l_q + 1'b1;
      addr_r_q <= addr_r_q + 1'b1;
    end
    if (push) skid_q[tail_q] <= landed;
  end

  // The read's valid and tlast bits, shifted through the SRAM's latency.
  generate
    if (READ_LATENCY == 1) begin : g_latency_1
      always @(posedge clk) begin
        landing_q <= rst ? 1'b0 : issue;
        last_q    <= issue_last;
      end
    end else begin : g_latency_2
      always @(posedge clk) begin
        landing_q <= rst ? 2'b00 : {landing_q[0], issue};
        last_q    <= {last_q[0], issue_last};
      end
    end
  endgenerate

  assign busy          = busy_q;
  assign start_ignored = start && busy_q;
  assign sram_l_en     = issue;
  assign sram_r_en     = issue;
  assign sram_l_addr   = addr_l_q;
  assign sram_r_addr   = addr_r_q;

endmodule

`default_nettype wire
