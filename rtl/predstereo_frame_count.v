// SPDX-License-Identifier: Apache-2.0
// The frame's pixel count on the side band, and from it each line's take
// decision: a line adds to the frame's sums unless it has no pixels or N
// would pass PIXEL_WIDTH bits (SPEC section 6). The count runs over every
// line of the frame, taken or not, and restarts after its last line or a
// reset; once a line passes the range, no later line of the frame is taken.
// `skip` is the decision for the line on the inputs DECISION_LATENCY clocks
// before: with 1 the count's carry chain ends in one register beside it
// instead of fanning out to whatever steers the sums; with 2 the carry and
// the run of ones above it end in registers of their own, and the decision
// is one gate after them (the speed profile, for its ECP5 clock).
`default_nettype none

module predstereo_frame_count #(
    parameter integer PIXEL_WIDTH      = 24,  // width of N; more pixels is an overflow
    parameter integer COUNT_WIDTH      = 5,   // width of one line's pixel count
    parameter integer DECISION_LATENCY = 0    // clocks from a line's side band to its `skip`: 0, 1 or 2
) (
    input  wire                   clk,
    input  wire                   rst,
    input  wire                   line_valid,
    input  wire                   line_has_pixels,  // line_valid and line_pixels != 0, a register upstream
    input  wire                   line_last,
    input  wire [COUNT_WIDTH-1:0] line_pixels,      // 0 for a rejected line; any value without a line
    output wire                   skip              // the line adds nothing; also high in a reset clock
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (PIXEL_WIDTH <= COUNT_WIDTH) begin : g_bad_width
      // past_top's split below needs bits between the line count and the top.
      predstereo_parameter_error_PIXEL_WIDTH_must_exceed_COUNT_WIDTH u_error ();
    end
    if (DECISION_LATENCY < 0 || DECISION_LATENCY > 2) begin : g_bad_latency
      predstereo_parameter_error_DECISION_LATENCY_must_be_0_to_2 u_error ();
    end
  endgenerate

  // The count is PIXEL_WIDTH bits: the line that would carry out of it
  // sets the sticky overflow flag, which skips every later line of the
  // frame, so what the count holds after that does not matter.
  reg  [PIXEL_WIDTH-1:0] count_q;
  reg                    overflow_q;
  // past_top, the carry out of count_q + line_pixels, without the
  // full-width chain: a line adds less than 2^COUNT_WIDTH, so the sum
  // carries out only when its low bits do and every bit above them is 1.
  // The decision then sits behind a COUNT_WIDTH-bit chain.
  wire [COUNT_WIDTH:0] low_sum   = {1'b0, count_q[COUNT_WIDTH-1:0]} + {1'b0, line_pixels};
  wire                 mid_ones  = &count_q[PIXEL_WIDTH-1:COUNT_WIDTH];
  wire                 count_end = rst || (line_valid && line_last);

  always @(posedge clk) begin
    if (count_end)       count_q <= {PIXEL_WIDTH{1'b0}};
    else if (line_valid) count_q <= count_q + {{(PIXEL_WIDTH-COUNT_WIDTH){1'b0}}, line_pixels};
  end
  generate
    if (DECISION_LATENCY == 2) begin : g_split
      // The carry and the ones above it are registered apart, so the
      // overflow flag learns of a line a clock after it. The next line
      // reads the flag as it will be: with the line before it, unless that
      // line ended the frame.
      reg  carry_q, ones_q, seen_q, ended_q, blocked_q, skip_q;
      wire stage_top  = seen_q && carry_q && ones_q;
      wire overflowed = !ended_q && (overflow_q || stage_top);
      always @(posedge clk) begin
        carry_q <= low_sum[COUNT_WIDTH];
        ones_q  <= mid_ones;
        seen_q  <= line_valid && !rst;
        ended_q <= line_valid && line_last;
      end
      always @(posedge clk) begin
        if (rst) overflow_q <= 1'b0;
        else     overflow_q <= overflowed;
      end
      // Neither is reset: each is high in a reset clock, and skip is too.
      always @(posedge clk) begin
        blocked_q <= rst || !line_has_pixels || overflowed;
        skip_q    <= rst || blocked_q || (carry_q && ones_q);
      end
      assign skip = rst || skip_q;
    end else begin : g_joined
      wire past_top = low_sum[COUNT_WIDTH] & mid_ones;
      always @(posedge clk) begin
        if (count_end)                      overflow_q <= 1'b0;
        else if (line_valid && !overflow_q) overflow_q <= past_top;
      end

      wire decision = rst || !line_has_pixels || overflow_q || past_top;
      if (DECISION_LATENCY == 1) begin : g_registered
        // Not reset: its input is high in a reset clock, and the clock after
        // a reset skips too.
        reg decision_q;
        always @(posedge clk) decision_q <= decision;
        assign skip = rst || decision_q;
      end else begin : g_direct
        assign skip = decision;
      end
    end
  endgenerate

endmodule

`default_nettype wire
