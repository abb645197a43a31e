// SPDX-License-Identifier: Apache-2.0
// The frame accumulators of SPEC section 6: each line as the line interface
// gives it (its side band) and, SUMS_LATENCY clocks later, its sums and
// dark counts from the line statistics; out, each finished frame's totals
// and error flags in the snapshot the finaliser reads. Three parts:
// predstereo_frame_count (N on the side band, and each line's take
// decision), predstereo_frame_sums (the totals and the snapshot) and
// predstereo_frame_handover (when a frame moves into the snapshot, and its
// flags). This module lines the side band up with each: the count takes it
// a clock before the sums when the staged form leaves room, so that its
// carry chain ends in one register (docs/TIMING.md).
`default_nettype none

module predstereo_frame_acc #(
    parameter integer PIXEL_WIDTH  = 24,  // width of N; more pixels is an overflow
    parameter integer LINE_WIDTH   = 13,  // width of one line's channel sum
    parameter integer COUNT_WIDTH  = 5,   // width of one line's pixel and dark counts
    parameter integer CLEARING     = 0,   // 0: staged running totals (speed profile); 1: accumulators that clear (area profile)
    parameter integer SUMS_LATENCY = 0,   // clocks from a line's side band to its sums (the line statistics' pipeline)
    parameter integer TEXTURE      = 0    // 1: also the step sums and the pair count (SPEC section 8)
) (
    input  wire                      clk,
    input  wire                      rst,
    input  wire                      line_valid,
    input  wire                      line_has_pixels,   // line_valid and line_pixels != 0, a register upstream
    input  wire                      line_last,
    input  wire                      line_proto_error,
    input  wire [COUNT_WIDTH-1:0]    line_pixels,       // 0 for a rejected line; any value without a line
    // SUMS_LATENCY clocks after the line's side band:
    input  wire [LINE_WIDTH-1:0]     line_l_red,
    input  wire [LINE_WIDTH-1:0]     line_l_green,
    input  wire [LINE_WIDTH-1:0]     line_l_blue,
    input  wire [COUNT_WIDTH-1:0]    line_l_dark,
    input  wire [LINE_WIDTH-1:0]     line_r_red,
    input  wire [LINE_WIDTH-1:0]     line_r_green,
    input  wire [LINE_WIDTH-1:0]     line_r_blue,
    input  wire [COUNT_WIDTH-1:0]    line_r_dark,
    input  wire [LINE_WIDTH-1:0]     line_l_steps,      // TEXTURE = 1: each image's step sum
    input  wire [LINE_WIDTH-1:0]     line_r_steps,
    input  wire                      finaliser_busy,
    output wire                      finaliser_free,
    output wire                      finaliser_free_next,  // finaliser_free of the next clock
    output wire                      handover,
    output wire                      finaliser_start,
    // Low to high: N, the left image's red, green, blue sums (PIXEL_WIDTH + 8
    // bits each) and dark count (PIXEL_WIDTH), then the right image's; with
    // TEXTURE, then E_L, E_R (PIXEL_WIDTH + 8 bits each) and Q (PIXEL_WIDTH).
    output wire [(3+TEXTURE)*PIXEL_WIDTH+(6+2*TEXTURE)*(PIXEL_WIDTH+8)-1:0] snap_totals,
    output wire                      snap_proto_error,
    output wire                      snap_overflow
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (SUMS_LATENCY < 0 || SUMS_LATENCY > 16) begin : g_bad_latency
      predstereo_parameter_error_SUMS_LATENCY_must_be_0_to_16 u_error ();
    end
  endgenerate

  // The count decides up to two clocks before the sums arrive, as far as
  // the side band can lead them, so that its carry chain and its decision
  // end in registers; the area profile's accumulators take the decision
  // in the clock of their line.
  localparam integer DECISION_LATENCY = CLEARING != 0 ? 0 : SUMS_LATENCY < 2 ? SUMS_LATENCY : 2;
  localparam integer SIDE_WIDTH       = 4 + COUNT_WIDTH;  // {valid, has_pixels, last, proto_error, pixels}

  wire [SIDE_WIDTH-1:0]  count_side;
  wire                   sums_valid, sums_has_pixels, sums_last, sums_proto;
  wire [COUNT_WIDTH-1:0] sums_pixels;
  predstereo_delay #(
      .WIDTH(SIDE_WIDTH),
      .DEPTH(SUMS_LATENCY - DECISION_LATENCY)
  ) u_side_to_count (
      .clk     (clk),
      .rst     (rst),
      .in_bits ({line_valid, line_has_pixels, line_last, line_proto_error, line_pixels}),
      .out_bits(count_side)
  );
  predstereo_delay #(
      .WIDTH(SIDE_WIDTH),
      .DEPTH(DECISION_LATENCY)
  ) u_side_to_sums (
      .clk     (clk),
      .rst     (rst),
      .in_bits (count_side),
      .out_bits({sums_valid, sums_has_pixels, sums_last, sums_proto, sums_pixels})
  );

  wire skip;
  predstereo_frame_count #(
      .PIXEL_WIDTH     (PIXEL_WIDTH),
      .COUNT_WIDTH     (COUNT_WIDTH),
      .DECISION_LATENCY(DECISION_LATENCY)
  ) u_count (
      .clk            (clk),
      .rst            (rst),
      .line_valid     (count_side[SIDE_WIDTH-1]),
      .line_has_pixels(count_side[SIDE_WIDTH-2]),
      .line_last      (count_side[SIDE_WIDTH-3]),
      .line_pixels    (count_side[COUNT_WIDTH-1:0]),
      .skip           (skip)
  );

  wire added_valid, added_last, added_proto_error, added_overflow;
  predstereo_frame_sums #(
      .PIXEL_WIDTH(PIXEL_WIDTH),
      .LINE_WIDTH (LINE_WIDTH),
      .COUNT_WIDTH(COUNT_WIDTH),
      .CLEARING   (CLEARING),
      .TEXTURE    (TEXTURE)
  ) u_sums (
      .clk              (clk),
      .rst              (rst),
      .line_valid       (sums_valid),
      .line_has_pixels  (sums_has_pixels),
      .line_last        (sums_last),
      .line_proto_error (sums_proto),
      .line_pixels      (sums_pixels),
      .line_l_red       (line_l_red),
      .line_l_green     (line_l_green),
      .line_l_blue      (line_l_blue),
      .line_l_dark      (line_l_dark),
      .line_r_red       (line_r_red),
      .line_r_green     (line_r_green),
      .line_r_blue      (line_r_blue),
      .line_r_dark      (line_r_dark),
      .line_l_steps     (line_l_steps),
      .line_r_steps     (line_r_steps),
      .skip             (skip),
      .handover         (handover),
      .added_valid      (added_valid),
      .added_last       (added_last),
      .added_proto_error(added_proto_error),
      .added_overflow   (added_overflow),
      .snap_totals      (snap_totals)
  );

  predstereo_frame_handover u_handover (
      .clk                (clk),
      .rst                (rst),
      .added_valid        (added_valid),
      .added_last         (added_last),
      .added_proto_error  (added_proto_error),
      .added_overflow     (added_overflow),
      .finaliser_busy     (finaliser_busy),
      .finaliser_free     (finaliser_free),
      .finaliser_free_next(finaliser_free_next),
      .handover           (handover),
      .finaliser_start    (finaliser_start),
      .snap_proto_error   (snap_proto_error),
      .snap_overflow      (snap_overflow)
  );

endmodule

`default_nettype wire
