// SPDX-License-Identifier: Apache-2.0
// Per-image line statistics: the three channel sums and the dark-pixel count
// of the valid slots of one 64-byte line, through four adder trees (three
// byte trees and one popcount tree) that share one pipeline schedule.
`default_nettype none

module predstereo_line_stats #(
    parameter integer PIXELS_PER_LINE = 21,       // pixel slots per line
    parameter [15:0]  TREE_PIPE       = 16'h0020  // adder-tree levels to register
) (
    input  wire                                   clk,
    input  wire [3*PIXELS_PER_LINE*8-1:0]         channels,    // R bytes, then G, then B
    input  wire [3*PIXELS_PER_LINE-1:0]           slot_valid,  // the slot mask three times: for R (and the dark test), G, B
    output wire [8+$clog2(PIXELS_PER_LINE)-1:0]   sum_red,
    output wire [8+$clog2(PIXELS_PER_LINE)-1:0]   sum_green,
    output wire [8+$clog2(PIXELS_PER_LINE)-1:0]   sum_blue,
    output wire [1+$clog2(PIXELS_PER_LINE)-1:0]   dark_count
);

  localparam integer CHANNEL_BITS = PIXELS_PER_LINE * 8;
  // The popcount tree keeps the byte trees' latency but takes its first
  // register at the dark bits rather than after its first level: the dark
  // test is two LUT levels deep, and a 1-bit first level is cheap to merge
  // into the second, while registering the bytes instead would cost 504
  // flops per image.
  localparam [15:0] POPCOUNT_PIPE = (TREE_PIPE[1] && !TREE_PIPE[0]) ? ((TREE_PIPE & ~16'h0002) | 16'h0001)
                                                                   : TREE_PIPE;

  // Invalid slots hold whatever the ISP left there: zero them before summing.
  wire [3*CHANNEL_BITS-1:0]    byte_mask;
  wire [PIXELS_PER_LINE*4-1:0] red_upper, green_upper, blue_upper;
  genvar p;
  generate
    for (p = 0; p < PIXELS_PER_LINE; p = p + 1) begin : g_slot
      assign byte_mask[0*CHANNEL_BITS + p*8 +: 8] = {8{slot_valid[0*PIXELS_PER_LINE + p]}};
      assign byte_mask[1*CHANNEL_BITS + p*8 +: 8] = {8{slot_valid[1*PIXELS_PER_LINE + p]}};
      assign byte_mask[2*CHANNEL_BITS + p*8 +: 8] = {8{slot_valid[2*PIXELS_PER_LINE + p]}};
      assign red_upper[p*4 +: 4]   = channels[0*CHANNEL_BITS + p*8 + 4 +: 4];
      assign green_upper[p*4 +: 4] = channels[1*CHANNEL_BITS + p*8 + 4 +: 4];
      assign blue_upper[p*4 +: 4]  = channels[2*CHANNEL_BITS + p*8 + 4 +: 4];
    end
  endgenerate

  wire [3*CHANNEL_BITS-1:0] masked = channels & byte_mask;
  wire [CHANNEL_BITS-1:0] red   = masked[0*CHANNEL_BITS +: CHANNEL_BITS];
  wire [CHANNEL_BITS-1:0] green = masked[1*CHANNEL_BITS +: CHANNEL_BITS];
  wire [CHANNEL_BITS-1:0] blue  = masked[2*CHANNEL_BITS +: CHANNEL_BITS];
  wire [PIXELS_PER_LINE-1:0] dark;

  predstereo_dark_detect #(
      .PIXELS(PIXELS_PER_LINE)
  ) u_dark (
      .red_upper  (red_upper),
      .green_upper(green_upper),
      .blue_upper (blue_upper),
      .slot_valid (slot_valid[0 +: PIXELS_PER_LINE]),
      .dark       (dark)
  );

  predstereo_adder_tree #(
      .N_INPUTS (PIXELS_PER_LINE),
      .IN_WIDTH (8),
      .PIPE_MASK(TREE_PIPE)
  ) u_tree_red (
      .clk     (clk),
      .operands(red),
      .sum     (sum_red)
  );

  predstereo_adder_tree #(
      .N_INPUTS (PIXELS_PER_LINE),
      .IN_WIDTH (8),
      .PIPE_MASK(TREE_PIPE)
  ) u_tree_green (
      .clk     (clk),
      .operands(green),
      .sum     (sum_green)
  );

  predstereo_adder_tree #(
      .N_INPUTS (PIXELS_PER_LINE),
      .IN_WIDTH (8),
      .PIPE_MASK(TREE_PIPE)
  ) u_tree_blue (
      .clk     (clk),
      .operands(blue),
      .sum     (sum_blue)
  );

  predstereo_adder_tree #(
      .N_INPUTS (PIXELS_PER_LINE),
      .IN_WIDTH (1),
      .PIPE_MASK(POPCOUNT_PIPE)
  ) u_popcount (
      .clk     (clk),
      .operands(dark),
      .sum     (dark_count)
  );

endmodule

`default_nettype wire
