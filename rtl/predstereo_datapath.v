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
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_datapath #(
    parameter [63:0]  SQUARER     = "SERIAL",                  // squarer: "SERIAL" (default: smallest, fastest), "MUL" or "LUT" (product table)
    parameter         ROM_FILE    = "rtl/init/product8x8.mem", // product table for SQUARER "LUT"
    parameter integer PIXEL_WIDTH = 24,                        // width of N; SPEC fixes 24
    parameter [63:0]  PROFILE     = "SPEED",                   // "SPEED": registered beat and line stages, staged accumulators; "AREA": neither
    parameter [15:0]  TREE_PIPE   = `PREDSTEREO_TREE_PIPE(PROFILE)  // adder-tree levels to register (bit l: level l; 0 = masked bytes, 5 = the sums)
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

  predstereo_line_stats #(
      .PIXELS_PER_LINE(PIXELS_PER_LINE),
      .TREE_PIPE      (TREE_PIPE)
  ) u_stats_l (
      .clk       (clk),
      .channels  (line_left),
      .slot_valid(slot_valid_l),
      .sum_red   (l_red),
      .sum_green (l_green),
      .sum_blue  (l_blue),
      .dark_count(l_dark)
  );

  predstereo_line_stats #(
      .PIXELS_PER_LINE(PIXELS_PER_LINE),
      .TREE_PIPE      (TREE_PIPE)
  ) u_stats_r (
      .clk       (clk),
      .channels  (line_right),
      .slot_valid(slot_valid_r),
      .sum_red   (r_red),
      .sum_green (r_green),
      .sum_blue  (r_blue),
      .dark_count(r_dark)
  );

  // Whether a line adds pixels, decided here and carried beside the
  // count: at the accumulators it would be two LUT levels after their
  // carry chain.
  wire line_has_pixels = line_valid && (line_pixels != {STATUS_COUNT_WIDTH{1'b0}});

  // --------------------------------------------------------- accumulators
  wire                   finaliser_busy;
  wire                   finaliser_start;
  localparam integer TOTALS_WIDTH = 3 * PIXEL_WIDTH + 6 * (PIXEL_WIDTH + 8);  // N, then each image's three sums and dark count
  wire [TOTALS_WIDTH-1:0] snap_totals;
  wire                    snap_proto_error, snap_overflow;

  predstereo_frame_acc #(
      .PIXEL_WIDTH (PIXEL_WIDTH),
      .LINE_WIDTH  (SUM_WIDTH),
      .COUNT_WIDTH (COUNT_WIDTH),
      .CLEARING    (1 - STAGED),
      .SUMS_LATENCY(TREE_LATENCY)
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
      .ROM_FILE   (ROM_FILE)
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
      .dark_share_r(feat_dark_r)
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
