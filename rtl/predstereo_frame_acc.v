// SPDX-License-Identifier: Apache-2.0
// Frame accumulators and the snapshot the finaliser reads (SPEC section 6's
// double buffer): the sums, N and the error flags of each frame, a line a
// clock. A line is taken while N stays within PIXEL_WIDTH bits; the first
// one past it flags the frame's overflow. A finished frame waits here while
// the finaliser is busy with the one before (upstream holds the stream off
// meanwhile), then moves into the snapshot at the handover.
// CLEARING = 0 (speed profile): count, gate and sum stages, running totals
// and a base (the snapshot is end minus base); CLEARING = 1 (area profile):
// one stage, accumulators that restart at the handover. docs/TIMING.md says
// why the speed profile's form looks as it does.
// SIDE_AHEAD = 1 (staged form only): the side band (line_valid,
// line_has_pixels, line_last, line_proto_error, line_pixels) arrives a clock
// before the line's sums, so the count stage decides a line's skip a clock
// early, into one register by the count, and only that register fans out
// to the skip copies. The outputs are the same, clock for clock.
`default_nettype none

module predstereo_frame_acc #(
    parameter integer PIXEL_WIDTH = 24,  // width of N; more pixels is an overflow
    parameter integer LINE_WIDTH  = 13,  // width of one line's channel sum
    parameter integer COUNT_WIDTH = 5,   // width of one line's pixel and dark counts
    parameter integer CLEARING    = 0,   // 0: staged running totals (speed profile); 1: accumulators that clear (area profile)
    parameter integer SIDE_AHEAD  = 0    // 1: the side band comes a clock before the sums (CLEARING 0 only)
) (
    input  wire                      clk,
    input  wire                      rst,
    // One decoded line per clock when line_valid; with SIDE_AHEAD the
    // side band (valid, has_pixels, last, proto_error, pixels) is a clock
    // ahead of the sums and dark counts.
    input  wire                      line_valid,
    input  wire                      line_has_pixels,   // line_valid and line_pixels != 0, a register upstream
    input  wire                      line_last,
    input  wire                      line_proto_error,
    input  wire [COUNT_WIDTH-1:0]    line_pixels,       // 0 for a rejected line
    input  wire [LINE_WIDTH-1:0]     line_l_red,
    input  wire [LINE_WIDTH-1:0]     line_l_green,
    input  wire [LINE_WIDTH-1:0]     line_l_blue,
    input  wire [COUNT_WIDTH-1:0]    line_l_dark,
    input  wire [LINE_WIDTH-1:0]     line_r_red,
    input  wire [LINE_WIDTH-1:0]     line_r_green,
    input  wire [LINE_WIDTH-1:0]     line_r_blue,
    input  wire [COUNT_WIDTH-1:0]    line_r_dark,
    // Hand-over to the finaliser.
    input  wire                      finaliser_busy,
    output wire                      finaliser_free,
    output wire                      finaliser_free_next,  // finaliser_free of the next clock: the datapath computes its registered tready a clock ahead
    output wire                      handover,
    output wire                      finaliser_start,
    // The frame's totals, one packed word, low to high: N, then the left
    // image's red, green, blue sums (PIXEL_WIDTH + 8 bits each) and dark
    // count (PIXEL_WIDTH), then the right image's.
    output wire [3*PIXEL_WIDTH+6*(PIXEL_WIDTH+8)-1:0] snap_totals,
    output wire                      snap_proto_error,
    output wire                      snap_overflow
);

  generate
    if (PIXEL_WIDTH <= COUNT_WIDTH) begin : g_bad_width
      // past_top's split below needs bits between the line count and the top.
      predstereo_parameter_error_PIXEL_WIDTH_must_exceed_COUNT_WIDTH u_error ();
    end
    if (SIDE_AHEAD != 0 && (SIDE_AHEAD != 1 || CLEARING != 0)) begin : g_bad_side
      predstereo_parameter_error_SIDE_AHEAD_must_be_0_or_1_and_0_when_CLEARING u_error ();
    end
  endgenerate

  localparam integer SUM_WIDTH = PIXEL_WIDTH + 8;
  // Field order of the packed accumulator word, low to high:
  // N, L red, L green, L blue, L dark, R red, R green, R blue, R dark.
  localparam integer TOTAL_WIDTH = 3 * PIXEL_WIDTH + 6 * SUM_WIDTH;

  // ---------------------------------------------------------- count stage
  // The raw count runs over every line of the frame, taken or not; the
  // overflow flag is sticky, so a raw count that goes on and wraps cannot
  // clear it. past_top can only rise on a line with pixels (raw_q's top bit
  // was 0 before it), so the flag's update need not look at line_has_pixels.
  reg  [PIXEL_WIDTH:0] raw_q;
  reg                  raw_overflow_q;
  wire [PIXEL_WIDTH:0] raw_next  = raw_q + {{(PIXEL_WIDTH+1-COUNT_WIDTH){1'b0}}, line_pixels};
  // past_top is raw_next's top bit, worked out without the full-width
  // chain: a line adds less than 2^COUNT_WIDTH, so the top bit flips only
  // when the low bits carry out and every bit between is 1. The skip
  // decision then sits behind a COUNT_WIDTH-bit chain, not a 25-bit one.
  wire [COUNT_WIDTH:0] low_sum   = {1'b0, raw_q[COUNT_WIDTH-1:0]} + {1'b0, line_pixels};
  wire                 mid_ones  = &raw_q[PIXEL_WIDTH-1:COUNT_WIDTH];
  wire                 past_top  = raw_q[PIXEL_WIDTH] ^ (low_sum[COUNT_WIDTH] & mid_ones);
  wire                 count_end = rst || (line_valid && line_last);

  always @(posedge clk) begin
    if (count_end)       raw_q <= {(PIXEL_WIDTH+1){1'b0}};
    else if (line_valid) raw_q <= raw_next;
  end
  always @(posedge clk) begin
    if (count_end)                            raw_overflow_q <= 1'b0;
    else if (line_valid && !raw_overflow_q)   raw_overflow_q <= past_top;
  end

  function [SUM_WIDTH-1:0] widen_sum(input [LINE_WIDTH-1:0] value);
    widen_sum = {{(SUM_WIDTH-LINE_WIDTH){1'b0}}, value};
  endfunction
  function [PIXEL_WIDTH-1:0] widen_count(input [COUNT_WIDTH-1:0] value);
    widen_count = {{(PIXEL_WIDTH-COUNT_WIDTH){1'b0}}, value};
  endfunction

  // The side band as it lines up with the sums: with SIDE_AHEAD, the last
  // stage of its delay (reset like the stages before it), else the inputs.
  wire                   sums_valid, sums_has_pixels, sums_last, sums_proto;
  wire [COUNT_WIDTH-1:0] sums_pixels;
  predstereo_delay #(
      .WIDTH(4 + COUNT_WIDTH),
      .DEPTH(SIDE_AHEAD)
  ) u_side_last (
      .clk     (clk),
      .rst     (rst),
      .in_bits ({line_valid, line_has_pixels, line_last, line_proto_error, line_pixels}),
      .out_bits({sums_valid, sums_has_pixels, sums_last, sums_proto, sums_pixels})
  );

  // The line in the accumulators' field layout (its constant-zero upper
  // bits cost no flops).
  wire [TOTAL_WIDTH-1:0] line_in = {
      widen_count(line_r_dark), widen_sum(line_r_blue), widen_sum(line_r_green), widen_sum(line_r_red),
      widen_count(line_l_dark), widen_sum(line_l_blue), widen_sum(line_l_green), widen_sum(line_l_red),
      widen_count(sums_pixels)};

  // Fields of the packed word, low to high (see TOTAL_WIDTH).
  function integer field_lsb(input integer f);
    field_lsb = (f == 0) ? 0 :
                (f <= 4) ? PIXEL_WIDTH + (f - 1) * SUM_WIDTH :
                           2 * PIXEL_WIDTH + (f - 2) * SUM_WIDTH;
  endfunction
  function integer field_width(input integer f);
    field_width = (f == 0 || f == 4 || f == 8) ? PIXEL_WIDTH : SUM_WIDTH;
  endfunction

  localparam integer FIELDS      = 9;
  localparam integer SKIP_COPIES = 3;  // copies of the skip decision, each for three fields' addends

  // What the sum stage takes: a line (gate_*) and its addend, 0 unless the
  // line has pixels and stays in range.
  wire                   gate_valid, gate_last, gate_proto, gate_overflow;
  wire [TOTAL_WIDTH-1:0] addend;
  reg  [TOTAL_WIDTH-1:0] acc_q;
  reg  [TOTAL_WIDTH-1:0] snap_q;
  reg                    handover_q;

  genvar f;
  generate
    if (CLEARING == 0) begin : g_staged
      reg taken_valid_q, taken_last_q, taken_proto_q, taken_has_pixels_q;
      // A line is skipped (adds nothing) unless it has pixels and stays in
      // range; reset skips. The decision is held in copies, each for three
      // fields' addends, rather than one flop driving all 264 addend bits.
      wire                   skip = rst || !line_has_pixels || raw_overflow_q || past_top;
      wire                   skip_in;  // the skip of the line whose sums arrive now
      wire [SKIP_COPIES-1:0] skip_q;
      reg [TOTAL_WIDTH-1:0] line_word_q;
      if (SIDE_AHEAD == 1) begin : g_ahead
        // The count stage's decision lands in one register next to the
        // count; the copies take it a clock later, with the sums. Not
        // reset: its data is, and the clock after a reset skips too.
        reg skip_ahead_q;
        always @(posedge clk) skip_ahead_q <= skip;
        assign skip_in = rst || skip_ahead_q;
      end else begin : g_aligned
        assign skip_in = skip;
      end
      always @(posedge clk) begin
        if (rst) taken_valid_q <= 1'b0;
        else     taken_valid_q <= sums_valid;
      end
      predstereo_copies #(
          .WIDTH (1),
          .COPIES(SKIP_COPIES)
      ) u_skip (
          .clk(clk),
          .d  (skip_in),
          .q  (skip_q)
      );
      always @(posedge clk) begin
        taken_has_pixels_q <= sums_has_pixels;
        taken_last_q  <= sums_last;
        taken_proto_q <= sums_proto;
        line_word_q   <= line_in;
      end

      // ------------------------------------------------------- gate stage
      // skip_q ends the count stage's carry chain; only here, a clock later,
      // do its copies fan out to the 264 addend bits.
      reg [TOTAL_WIDTH-1:0] addend_q;
      reg                   gate_valid_q, gate_last_q, gate_proto_q, gate_overflow_q;
      always @(posedge clk) begin
        if (rst) gate_valid_q <= 1'b0;
        else     gate_valid_q <= taken_valid_q;
      end
      // A line with pixels that is skipped is past the range, or follows
      // one in its frame that was (the sticky raw_overflow_q): either way
      // its frame overflowed, and the frame's flag is the OR of its lines'.
      // Formed here from registers, so the count chain's top bit feeds the
      // skip copies alone.
      always @(posedge clk) begin
        gate_last_q     <= taken_last_q;
        gate_proto_q    <= taken_proto_q;
        gate_overflow_q <= taken_has_pixels_q && skip_q[0];
      end

      // -------------------------------------------------------- sum stage
      // The accumulators never clear and never hold: each clock adds the
      // addend (0 when no line is taken, and none arrives while a finished
      // frame waits), so each field's flops sit right behind their own carry
      // chain with no multiplexer between. A frame's totals are the difference
      // of the running totals at its end and at the end of the frame before
      // (base_q), taken at the handover. Fields wrap modulo their width, which
      // leaves the difference exact: a frame's N stays <= 2^PIXEL_WIDTH - 1
      // and its channel sums <= 255 N < 2^(PIXEL_WIDTH+8).
      reg [TOTAL_WIDTH-1:0] base_q;
      for (f = 0; f < FIELDS; f = f + 1) begin : g_field
        localparam integer LSB   = field_lsb(f);
        localparam integer WIDTH = field_width(f);
        // The reset clears the addends as well as the totals: the skip
        // copies of the reset clock were decided the clock before it, so
        // the line they pass would reach the cleared totals in the clock
        // after the reset and count in the next frame.
        always @(posedge clk) begin
          if (rst || skip_q[f % SKIP_COPIES]) addend_q[LSB +: WIDTH] <= {WIDTH{1'b0}};
          else                                addend_q[LSB +: WIDTH] <= line_word_q[LSB +: WIDTH];
        end
        // Field-wise: no field carries into the next.
        always @(posedge clk) begin
          if (rst) acc_q[LSB +: WIDTH] <= {WIDTH{1'b0}};
          else     acc_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] + addend[LSB +: WIDTH];
        end
        // The handover clock still sees the finished frame's end: the next
        // frame's first line arrives in that clock at the earliest.
        always @(posedge clk) begin
          if (rst)             base_q[LSB +: WIDTH] <= {WIDTH{1'b0}};
          else if (handover_q) base_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH];
        end
        always @(posedge clk) begin
          if (handover_q) snap_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] - base_q[LSB +: WIDTH];
        end
      end
      assign gate_valid    = gate_valid_q;
      assign gate_last     = gate_last_q;
      assign gate_proto    = gate_proto_q;
      assign gate_overflow = gate_overflow_q;
      assign addend        = addend_q;
    end else begin : g_clearing
      // The area profile: the line goes straight from the count stage into
      // accumulators that restart at each handover, and the snapshot copies
      // them. The next frame's first line arrives in the handover clock at
      // the earliest (the datapath holds the stream off while a finished
      // frame waits), and then adds to zero.
      wire skip = !sums_has_pixels || raw_overflow_q || past_top;
      assign gate_valid    = sums_valid;
      assign gate_last     = sums_last;
      assign gate_proto    = sums_proto;
      assign gate_overflow = sums_has_pixels && past_top;
      assign addend        = skip ? {TOTAL_WIDTH{1'b0}} : line_in;
      for (f = 0; f < FIELDS; f = f + 1) begin : g_field
        localparam integer LSB   = field_lsb(f);
        localparam integer WIDTH = field_width(f);
        always @(posedge clk) begin
          if (rst)             acc_q[LSB +: WIDTH] <= {WIDTH{1'b0}};
          else if (handover_q) acc_q[LSB +: WIDTH] <= addend[LSB +: WIDTH];
          else                   acc_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] + addend[LSB +: WIDTH];
        end
      end
      always @(posedge clk) begin
        if (handover_q) snap_q <= acc_q;
      end
    end
  endgenerate

  reg                    proto_q, overflow_q;
  reg                    snap_proto_q, snap_overflow_q;
  reg                    ready_q;   // acc_q ends a finished frame not yet handed over
  reg                    start_q;

  // free_q is the finaliser's state a clock late, and never optimistic: a
  // handover makes it 0 at once, and it turns 1 the clock after the
  // finaliser drops busy. handover is a register, computed a clock ahead
  // from ready_next and free_q.
  reg  free_q;
  wire free_next  = !finaliser_busy && !start_q && !handover_q;
  // A waiting frame keeps its flags (no line arrives then).
  wire hold       = ready_q && !handover_q;
  wire ready_next = hold ? 1'b1 : (gate_valid && gate_last);
  assign finaliser_free      = free_q;
  assign finaliser_free_next = free_next;
  assign handover            = handover_q;


  always @(posedge clk) begin
    if (rst) begin
      proto_q    <= 1'b0;
      overflow_q <= 1'b0;
      ready_q    <= 1'b0;
      start_q    <= 1'b0;
      free_q     <= 1'b1;  // the finaliser is idle after reset
      handover_q <= 1'b0;
    end else begin
      start_q    <= handover_q;
      free_q     <= free_next;
      ready_q    <= ready_next;
      handover_q <= ready_next && free_q && !handover_q;
      if (!hold) begin
        proto_q    <= (proto_q && !ready_q) || (gate_valid && gate_proto);
        overflow_q <= (overflow_q && !ready_q) || (gate_valid && gate_overflow);
      end
    end
  end

  always @(posedge clk) begin
    if (handover_q) begin
      snap_proto_q    <= proto_q;
      snap_overflow_q <= overflow_q;
    end
  end

  assign finaliser_start  = start_q;
  assign snap_totals      = snap_q;
  assign snap_proto_error = snap_proto_q;
  assign snap_overflow    = snap_overflow_q;

endmodule

`default_nettype wire
