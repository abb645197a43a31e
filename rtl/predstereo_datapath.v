// SPDX-License-Identifier: Apache-2.0
// PredStereo feature datapath: an AXI4-Stream of 128-byte beats in, the four
// features of SPEC section 3, N and the error flags out with a valid pulse.
//
// Pipeline: line interface (input register, line checks, flow control) ->
// masking, adder and popcount trees (TREE_PIPE levels registered; the
// default, every sum level, gives one carry chain a clock) -> frame
// accumulators (count, gate and sum stages) -> snapshot -> finaliser. The
// stream runs at one beat per clock; tready falls only when a finished
// frame would have to wait for a finaliser still busy with the frame before
// (a frame shorter than the finaliser's run of about 220 clocks).
//
// PROFILE "AREA" drops the input and line registers: the line checks and
// the trees work on the beat as it is taken, and TREE_PIPE's registers
// (at least one level) are the only stage before accumulators that clear.
//
// TEXTURE = 1 adds SPEC section 8: each image's line texture (grey levels,
// steps and a step tree) beside its line statistics, the step sums and
// the pair count in the accumulators, and T_L, T_R from the finaliser.
// STEP_PIPE's stages lie ahead of the step tree, so the channel sums wait
// as many clocks for the step sums.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_datapath #(
    parameter [63:0]  SQUARER     = "SERIAL",                  // squarer: "SERIAL" (default: smallest, fastest), "MUL" or "LUT" (product table)
    parameter         ROM_FILE    = "rtl/init/product8x8.mem", // product table for SQUARER "LUT"
    parameter integer PIXEL_WIDTH = 24,                        // width of N; SPEC fixes 24
    parameter [63:0]  PROFILE     = "SPEED",                   // "SPEED": registered beat and line stages, staged accumulators; "AREA": neither
    parameter [15:0]  TREE_PIPE   = `PREDSTEREO_TREE_PIPE(PROFILE),  // adder-tree levels to register (bit l: level l; 0 = masked bytes, 5 = the sums)
    parameter integer TEXTURE     = 0,                         // 1: also T_L and T_R (SPEC section 8)
    parameter [1:0]   STEP_PIPE   = `PREDSTEREO_STEP_PIPE(PROFILE)  // TEXTURE = 1: bit 0 registers the grey levels, bit 1 the steps
) (
    input  wire                    clk,
    input  wire                    rst,
    input  wire [`PREDSTEREO_BEAT_WIDTH-1:0] s_axis_tdata,
    input  wire                    s_axis_tvalid,
    output wire                    s_axis_tready,
    input  wire                    s_axis_tlast,
    output wire                    busy,
    output wire                    feat_valid,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] feat_brightness_l,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] feat_dark_l,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] feat_brightness_r,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] feat_dark_r,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] feat_texture_l,  // TEXTURE = 1; else 0
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] feat_texture_r,
    output wire [PIXEL_WIDTH-1:0]  feat_pixels,
    output wire                    feat_proto_error,
    output wire                    feat_overflow
);

  localparam integer PIXELS_PER_LINE = `PREDSTEREO_PIXELS_PER_LINE;
  localparam integer DATA_BITS       = 3 * PIXELS_PER_LINE * 8;
  localparam integer SUM_WIDTH       = 8 + $clog2(PIXELS_PER_LINE);
  localparam integer COUNT_WIDTH     = 1 + $clog2(PIXELS_PER_LINE);
  localparam integer STATUS_COUNT_WIDTH = `PREDSTEREO_STATUS_COUNT_WIDTH;  // a line's count as its status byte gives it

  // Constant functions run only while elaborating: no line points to cover.
  /* verilator coverage_off */
  function integer pipe_depth(input [15:0] mask, input integer levels);
    integer level;
    begin
      pipe_depth = 0;
      for (level = 0; level <= levels; level = level + 1) pipe_depth = pipe_depth + mask[level];
    end
  endfunction
  /* verilator coverage_on */
  localparam integer TREE_LATENCY = pipe_depth(TREE_PIPE, $clog2(PIXELS_PER_LINE));

  localparam integer STAGED = `PREDSTEREO_STAGED(PROFILE);  // input and line registers, and staged accumulators
  // Clocks the step sums trail the channel sums by, ahead of their trees.
  localparam integer STEP_LATENCY = TEXTURE != 0 ? (STEP_PIPE[0] ? 1 : 0) + (STEP_PIPE[1] ? 1 : 0) : 0;

  generate
    if (PROFILE != "SPEED" && PROFILE != "AREA") begin : g_bad_profile
      predstereo_parameter_error_PROFILE_must_be_SPEED_or_AREA u_error ();
    end
    if (STAGED == 0 && TREE_LATENCY == 0) begin : g_bad_pipe
      // A line must reach the accumulators a clock after its beat at the
      // earliest: the handover of a waiting frame happens in that clock.
      predstereo_parameter_error_TREE_PIPE_must_register_a_level_in_AREA u_error ();
    end
    if (PIXEL_WIDTH < 6 || PIXEL_WIDTH > 32) begin : g_bad_width
      predstereo_parameter_error_PIXEL_WIDTH_must_be_6_to_32 u_error ();
    end
    if (TEXTURE < 0 || TEXTURE > 1) begin : g_bad_texture
      predstereo_parameter_error_TEXTURE_must_be_0_or_1 u_error ();
    end
  endgenerate

  // ------------------------------------------------------ line interface
  wire finaliser_free, finaliser_free_next;
  wire handover;

  localparam integer MASK_COPIES = 3;  // slot masks per image, one per channel

  wire [STATUS_COUNT_WIDTH-1:0]          line_pixels;
  wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_l, slot_valid_r;
  wire                                   line_proto_error, line_last, line_valid;
  wire [DATA_BITS-1:0]                   line_left, line_right;
  wire                                   line_busy;

  predstereo_line_interface #(
      .PIXELS_PER_LINE(PIXELS_PER_LINE),
      .MASK_COPIES    (MASK_COPIES),
      .STAGED         (STAGED)
  ) u_line (
      .clk                (clk),
      .rst                (rst),
      .s_axis_tdata       (s_axis_tdata),
      .s_axis_tvalid      (s_axis_tvalid),
      .s_axis_tready      (s_axis_tready),
      .s_axis_tlast       (s_axis_tlast),
      .handover           (handover),
      .finaliser_free_next(finaliser_free_next),
      .line_valid         (line_valid),
      .line_last          (line_last),
      .line_pixels        (line_pixels),
      .slot_valid_l       (slot_valid_l),
      .slot_valid_r       (slot_valid_r),
      .line_proto_error   (line_proto_error),
      .line_left          (line_left),
      .line_right         (line_right),
      .busy               (line_busy)
  );

  // ----------------------------------------------------------- line stats

  wire [SUM_WIDTH-1:0]   l_red, l_green, l_blue, r_red, r_green, r_blue;
  wire [COUNT_WIDTH-1:0] l_dark, r_dark;
  wire [SUM_WIDTH-1:0]   l_red_tree, l_green_tree, l_blue_tree, r_red_tree, r_green_tree, r_blue_tree;
  wire [COUNT_WIDTH-1:0] l_dark_tree, r_dark_tree;

  predstereo_line_stats #(
      .PIXELS_PER_LINE(PIXELS_PER_LINE),
      .TREE_PIPE      (TREE_PIPE)
  ) u_stats_l (
      .clk       (clk),
      .channels  (line_left),
      .slot_valid(slot_valid_l),
      .sum_red   (l_red_tree),
      .sum_green (l_green_tree),
      .sum_blue  (l_blue_tree),
      .dark_count(l_dark_tree)
  );

  predstereo_line_stats #(
      .PIXELS_PER_LINE(PIXELS_PER_LINE),
      .TREE_PIPE      (TREE_PIPE)
  ) u_stats_r (
      .clk       (clk),
      .channels  (line_right),
      .slot_valid(slot_valid_r),
      .sum_red   (r_red_tree),
      .sum_green (r_green_tree),
      .sum_blue  (r_blue_tree),
      .dark_count(r_dark_tree)
  );

  // ------------------------------------------------------- line texture
  localparam integer STEP_SUM_WIDTH = 8 + $clog2(PIXELS_PER_LINE - 1);
  wire [SUM_WIDTH-1:0] l_steps, r_steps;
  generate
    if (TEXTURE != 0) begin : g_texture
      wire [STEP_SUM_WIDTH-1:0] l_step_sum, r_step_sum;
      predstereo_line_texture #(
          .PIXELS_PER_LINE(PIXELS_PER_LINE),
          .STEP_PIPE      (STEP_PIPE),
          .TREE_PIPE      (TREE_PIPE)
      ) u_texture_l (
          .clk       (clk),
          .channels  (line_left),
          .slot_valid(slot_valid_l[0 +: PIXELS_PER_LINE]),
          .step_sum  (l_step_sum)
      );
      predstereo_line_texture #(
          .PIXELS_PER_LINE(PIXELS_PER_LINE),
          .STEP_PIPE      (STEP_PIPE),
          .TREE_PIPE      (TREE_PIPE)
      ) u_texture_r (
          .clk       (clk),
          .channels  (line_right),
          .slot_valid(slot_valid_r[0 +: PIXELS_PER_LINE]),
          .step_sum  (r_step_sum)
      );
      // A line's 20 steps need no wider a sum than its 21 bytes.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [SUM_WIDTH+STEP_SUM_WIDTH-1:0] l_wide = {{SUM_WIDTH{1'b0}}, l_step_sum};
      wire [SUM_WIDTH+STEP_SUM_WIDTH-1:0] r_wide = {{SUM_WIDTH{1'b0}}, r_step_sum};
      /* verilator lint_on UNUSEDSIGNAL */
      assign l_steps = l_wide[SUM_WIDTH-1:0];
      assign r_steps = r_wide[SUM_WIDTH-1:0];
    end else begin : g_paper
      assign l_steps = {SUM_WIDTH{1'b0}};
      assign r_steps = {SUM_WIDTH{1'b0}};
    end
  endgenerate

  // The channel sums and dark counts wait for the step sums.
  predstereo_delay #(
      .WIDTH(6 * SUM_WIDTH + 2 * COUNT_WIDTH),
      .DEPTH(STEP_LATENCY)
  ) u_sums_to_steps (
      .clk     (clk),
      .rst     (1'b0),  // a line's values are whole when they leave: nothing to clear
      .in_bits ({r_dark_tree, r_blue_tree, r_green_tree, r_red_tree, l_dark_tree, l_blue_tree, l_green_tree, l_red_tree}),
      .out_bits({r_dark, r_blue, r_green, r_red, l_dark, l_blue, l_green, l_red})
  );

  // Whether a line adds pixels, decided here and carried beside the
  // count: at the accumulators it would be two LUT levels after their
  // carry chain.
  wire line_has_pixels = line_valid && (line_pixels != {STATUS_COUNT_WIDTH{1'b0}});

  // --------------------------------------------------------- accumulators
  wire                   finaliser_busy;
  wire                   finaliser_start;
  // N, then each image's three sums and dark count; with TEXTURE, E_L, E_R and Q.
  localparam integer TOTALS_WIDTH = (3 + TEXTURE) * PIXEL_WIDTH + (6 + 2 * TEXTURE) * (PIXEL_WIDTH + 8);
  wire [TOTALS_WIDTH-1:0] snap_totals;
  wire                    snap_proto_error, snap_overflow;

  predstereo_frame_acc #(
      .PIXEL_WIDTH (PIXEL_WIDTH),
      .LINE_WIDTH  (SUM_WIDTH),
      .COUNT_WIDTH (COUNT_WIDTH),
      .CLEARING    (1 - STAGED),
      .SUMS_LATENCY(TREE_LATENCY + STEP_LATENCY),
      .TEXTURE     (TEXTURE)
  ) u_acc (
      .clk                (clk),
      .rst                (rst),
      .line_valid         (line_valid),
      .line_has_pixels    (line_has_pixels),
      .line_last          (line_last),
      .line_proto_error   (line_proto_error),
      .line_pixels        ({1'b0, line_pixels}),
      .line_l_red         (l_red),
      .line_l_green       (l_green),
      .line_l_blue        (l_blue),
      .line_l_dark        (l_dark),
      .line_r_red         (r_red),
      .line_r_green       (r_green),
      .line_r_blue        (r_blue),
      .line_r_dark        (r_dark),
      .line_l_steps       (l_steps),
      .line_r_steps       (r_steps),
      .finaliser_busy     (finaliser_busy),
      .finaliser_free     (finaliser_free),
      .finaliser_free_next(finaliser_free_next),
      .handover           (handover),
      .finaliser_start    (finaliser_start),
      .snap_totals        (snap_totals),
      .snap_proto_error   (snap_proto_error),
      .snap_overflow      (snap_overflow)
  );

  // ------------------------------------------------------------ finaliser
  wire finaliser_done;

  predstereo_finaliser #(
      .PIXEL_WIDTH(PIXEL_WIDTH),
      .SQUARER    (SQUARER),
      .ROM_FILE   (ROM_FILE),
      .TEXTURE    (TEXTURE)
  ) u_finaliser (
      .clk         (clk),
      .rst         (rst),
      .start       (finaliser_start),
      .totals      (snap_totals),
      .busy        (finaliser_busy),
      .done        (finaliser_done),
      .brightness_l(feat_brightness_l),
      .dark_share_l(feat_dark_l),
      .brightness_r(feat_brightness_r),
      .dark_share_r(feat_dark_r),
      .texture_l   (feat_texture_l),
      .texture_r   (feat_texture_r)
  );

  // The snapshot can be refilled on the clock after `done`: latch its
  // frame-level fields together with the features.
  reg [PIXEL_WIDTH-1:0] pixels_q;
  reg                   proto_error_q, overflow_q;
  always @(posedge clk) begin
    if (finaliser_done) begin
      pixels_q      <= snap_totals[PIXEL_WIDTH-1:0];
      proto_error_q <= snap_proto_error;
      overflow_q    <= snap_overflow;
    end
  end

  reg valid_q;
  always @(posedge clk) begin
    if (rst) valid_q <= 1'b0;
    else     valid_q <= finaliser_done;
  end

  assign busy             = line_busy || !finaliser_free;
  assign feat_valid       = valid_q;
  assign feat_pixels      = pixels_q;
  assign feat_proto_error = proto_error_q;
  assign feat_overflow    = overflow_q;

endmodule

`default_nettype wire
