// SPDX-License-Identifier: Apache-2.0
// The frame's totals (N, and per image the red, green and blue sums and the
// dark count) and their snapshot, SPEC section 6's double buffer: a line a
// clock is added unless its `skip` says otherwise, and at the handover the
// finished frame's totals move into the snapshot the finaliser reads.
// CLEARING = 0 (speed profile): gate and sum stages, running totals that
// never clear and a base (the snapshot is end minus base); CLEARING = 1
// (area profile): accumulators that restart at the handover, no stage.
// `added_*` is the side band of the line whose addend enters the totals in
// this clock, for the handover's frame end and flags. TEXTURE = 1 adds
// SPEC section 8's sums: each image's step sum E and the pair count Q
// (a counted line of c pixels holds c - 1 pairs).
`default_nettype none

module predstereo_frame_sums #(
    parameter integer PIXEL_WIDTH = 24,  // width of N
    parameter integer LINE_WIDTH  = 13,  // width of one line's channel sum
    parameter integer COUNT_WIDTH = 5,   // width of one line's pixel and dark counts
    parameter integer CLEARING    = 0,   // 0: staged running totals (speed profile); 1: accumulators that clear (area profile)
    parameter integer TEXTURE     = 0    // 1: also E_L, E_R and Q (SPEC section 8)
) (
    input  wire                   clk,
    input  wire                   rst,
    // One line per clock when line_valid, with its take decision.
    input  wire                   line_valid,
    input  wire                   line_has_pixels,
    input  wire                   line_last,
    input  wire                   line_proto_error,
    input  wire [COUNT_WIDTH-1:0] line_pixels,
    input  wire [LINE_WIDTH-1:0]  line_l_red,
    input  wire [LINE_WIDTH-1:0]  line_l_green,
    input  wire [LINE_WIDTH-1:0]  line_l_blue,
    input  wire [COUNT_WIDTH-1:0] line_l_dark,
    input  wire [LINE_WIDTH-1:0]  line_r_red,
    input  wire [LINE_WIDTH-1:0]  line_r_green,
    input  wire [LINE_WIDTH-1:0]  line_r_blue,
    input  wire [COUNT_WIDTH-1:0] line_r_dark,
    input  wire [LINE_WIDTH-1:0]  line_l_steps,      // TEXTURE = 1: each image's step sum
    input  wire [LINE_WIDTH-1:0]  line_r_steps,
    input  wire                   skip,              // predstereo_frame_count's decision for this line
    input  wire                   handover,          // the finished frame's totals move into the snapshot
    output wire                   added_valid,
    output wire                   added_last,
    output wire                   added_proto_error,
    output wire                   added_overflow,    // the line has pixels and was skipped: its frame overflowed
    // Low to high: N, the left image's red, green, blue sums (PIXEL_WIDTH + 8
    // bits each) and dark count (PIXEL_WIDTH), then the right image's; with
    // TEXTURE, then E_L, E_R (PIXEL_WIDTH + 8 bits each) and Q (PIXEL_WIDTH).
    output wire [(3+TEXTURE)*PIXEL_WIDTH+(6+2*TEXTURE)*(PIXEL_WIDTH+8)-1:0] snap_totals
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (PIXEL_WIDTH <= COUNT_WIDTH) begin : g_bad_width
      predstereo_parameter_error_PIXEL_WIDTH_must_exceed_COUNT_WIDTH u_error ();
    end
    if (LINE_WIDTH < 1 || LINE_WIDTH > PIXEL_WIDTH + 8) begin : g_bad_line_width
      predstereo_parameter_error_LINE_WIDTH_must_be_1_to_PIXEL_WIDTH_plus_8 u_error ();
    end
    if (CLEARING < 0 || CLEARING > 1) begin : g_bad_clearing
      predstereo_parameter_error_CLEARING_must_be_0_or_1 u_error ();
    end
    if (TEXTURE < 0 || TEXTURE > 1) begin : g_bad_texture
      predstereo_parameter_error_TEXTURE_must_be_0_or_1 u_error ();
    end
  endgenerate

  localparam integer SUM_WIDTH   = PIXEL_WIDTH + 8;
  localparam integer TOTAL_WIDTH = (3 + TEXTURE) * PIXEL_WIDTH + (6 + 2 * TEXTURE) * SUM_WIDTH;  // snap_totals' fields
  localparam integer FIELDS      = 9 + 3 * TEXTURE;
  localparam integer SKIP_COPIES = FIELDS / 3;  // copies of the skip decision, each for three fields' addends

  function [SUM_WIDTH-1:0] widen_sum(input [LINE_WIDTH-1:0] value);
    widen_sum = {{(SUM_WIDTH-LINE_WIDTH){1'b0}}, value};
  endfunction
  function [PIXEL_WIDTH-1:0] widen_count(input [COUNT_WIDTH-1:0] value);
    widen_count = {{(PIXEL_WIDTH-COUNT_WIDTH){1'b0}}, value};
  endfunction
  // Constant functions run only while elaborating: no line points to cover.
  /* verilator coverage_off */
  // Fields: 0 N; 1-3, 5-7 the channel sums; 4, 8 the dark counts; 9, 10 E_L, E_R; 11 Q.
  function integer field_lsb(input integer f);
    field_lsb = (f == 0)  ? 0 :
                (f <= 4)  ? PIXEL_WIDTH + (f - 1) * SUM_WIDTH :
                (f <= 8)  ? 2 * PIXEL_WIDTH + (f - 2) * SUM_WIDTH :
                            3 * PIXEL_WIDTH + (f - 3) * SUM_WIDTH;
  endfunction
  function integer field_width(input integer f);
    field_width = (f == 0 || f == 4 || f == 8 || f == 11) ? PIXEL_WIDTH : SUM_WIDTH;
  endfunction
  /* verilator coverage_on */

  // The line in the totals' field layout (its constant-zero upper bits cost no flops).
  localparam integer PAPER_WIDTH = 3 * PIXEL_WIDTH + 6 * SUM_WIDTH;
  wire [PAPER_WIDTH-1:0] paper_in = {
      widen_count(line_r_dark), widen_sum(line_r_blue), widen_sum(line_r_green), widen_sum(line_r_red),
      widen_count(line_l_dark), widen_sum(line_l_blue), widen_sum(line_l_green), widen_sum(line_l_red),
      widen_count(line_pixels)};
  wire [TOTAL_WIDTH-1:0] line_in;
  generate
    if (TEXTURE != 0) begin : g_texture_in
      // A line of c pixels holds c - 1 pairs. A line without pixels would
      // give all ones, but the count skips it (predstereo_frame_count), so
      // it adds nothing at all.
      wire [COUNT_WIDTH-1:0] line_pairs = line_pixels - {{(COUNT_WIDTH-1){1'b0}}, 1'b1};
      assign line_in = {widen_count(line_pairs), widen_sum(line_r_steps), widen_sum(line_l_steps), paper_in};
    end else begin : g_paper_in
      // Without the texture the step sums have no field.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [LINE_WIDTH-1:0] unused_steps = line_l_steps ^ line_r_steps;
      /* verilator lint_on UNUSEDSIGNAL */
      assign line_in = paper_in;
    end
  endgenerate

  reg [TOTAL_WIDTH-1:0] acc_q;
  reg [TOTAL_WIDTH-1:0] snap_q;

  genvar f;
  generate
    if (CLEARING == 0) begin : g_staged
      // ------------------------------------------------------- take stage
      // The decision is held in copies, each for three fields' addends,
      // rather than one flop driving all 264 addend bits.
      reg taken_valid_q, taken_last_q, taken_proto_q, taken_has_pixels_q;
      reg [TOTAL_WIDTH-1:0] line_word_q;
      wire [SKIP_COPIES-1:0] skip_q;
      predstereo_copies #(
          .WIDTH (1),
          .COPIES(SKIP_COPIES)
      ) u_skip (
          .clk(clk),
          .d  (skip),
          .q  (skip_q)
      );
      always @(posedge clk) begin
        if (rst) taken_valid_q <= 1'b0;
        else     taken_valid_q <= line_valid;
      end
      always @(posedge clk) begin
        taken_has_pixels_q <= line_has_pixels;
        taken_last_q       <= line_last;
        taken_proto_q      <= line_proto_error;
        line_word_q        <= line_in;
      end

      // ------------------------------------------------------- gate stage
      // skip_q ends the count's carry chain; only here, a clock later, do
      // its copies fan out to the addend bits. The overflow flag is formed
      // from registers too, so the count's top bit feeds the copies alone.
      reg [TOTAL_WIDTH-1:0] addend_q;
      reg                   added_valid_q, added_last_q, added_proto_q, added_overflow_q;
      always @(posedge clk) begin
        if (rst) added_valid_q <= 1'b0;
        else     added_valid_q <= taken_valid_q;
      end
      always @(posedge clk) begin
        added_last_q     <= taken_last_q;
        added_proto_q    <= taken_proto_q;
        added_overflow_q <= taken_has_pixels_q && skip_q[0];
      end

      // -------------------------------------------------------- sum stage
      // The totals never clear and never hold: each clock adds the addend
      // (0 when no line is taken, and none arrives while a finished frame
      // waits), so each field's flops sit right behind their own carry
      // chain with no multiplexer between. A frame's totals are the
      // difference of the running totals at its end and at the end of the
      // frame before (base_q), taken at the handover. Fields wrap modulo
      // their width, which leaves the difference exact: a frame's N stays
      // <= 2^PIXEL_WIDTH - 1 and its channel sums <= 255 N < 2^(PIXEL_WIDTH+8).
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
          else     acc_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] + addend_q[LSB +: WIDTH];
        end
        // The handover clock still sees the finished frame's end: the next
        // frame's first line arrives in that clock at the earliest.
        always @(posedge clk) begin
          if (rst)           base_q[LSB +: WIDTH] <= {WIDTH{1'b0}};
          else if (handover) base_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH];
        end
        always @(posedge clk) begin
          if (handover) snap_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] - base_q[LSB +: WIDTH];
        end
      end
      assign {added_valid, added_last, added_proto_error, added_overflow} =
             {added_valid_q, added_last_q, added_proto_q, added_overflow_q};
    end else begin : g_clearing
      // The line goes straight into accumulators that restart at each
      // handover, and the snapshot copies them. The next frame's first line
      // arrives in the handover clock at the earliest (upstream holds the
      // stream off while a finished frame waits), and then adds to zero.
      wire [TOTAL_WIDTH-1:0] addend = skip ? {TOTAL_WIDTH{1'b0}} : line_in;
      for (f = 0; f < FIELDS; f = f + 1) begin : g_field
        localparam integer LSB   = field_lsb(f);
        localparam integer WIDTH = field_width(f);
        always @(posedge clk) begin
          if (rst)           acc_q[LSB +: WIDTH] <= {WIDTH{1'b0}};
          else if (handover) acc_q[LSB +: WIDTH] <= addend[LSB +: WIDTH];
          else               acc_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] + addend[LSB +: WIDTH];
        end
      end
      always @(posedge clk) begin
        if (handover) snap_q <= acc_q;
      end
      assign {added_valid, added_last, added_proto_error, added_overflow} =
             {line_valid, line_last, line_proto_error, line_has_pixels && skip};
    end
  endgenerate

  assign snap_totals = snap_q;

endmodule

`default_nettype wire
