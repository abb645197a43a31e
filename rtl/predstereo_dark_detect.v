// SPDX-License-Identifier: Apache-2.0
// Dark-pixel detector: a pixel is dark when r, g and b are all <= 15, which
// is exactly "the upper nibbles of the three channels OR to zero" - no
// comparators, and the lower nibbles never reach this block. Invalid slots
// are never dark.
`default_nettype none

module predstereo_dark_detect #(
    parameter integer PIXELS = 21  // pixels examined in parallel
) (
    input  wire [PIXELS*4-1:0] red_upper,    // bits 7:4 of each red byte
    input  wire [PIXELS*4-1:0] green_upper,
    input  wire [PIXELS*4-1:0] blue_upper,
    input  wire [PIXELS-1:0]   slot_valid,
    output wire [PIXELS-1:0]   dark
);

  genvar p;
  generate
    for (p = 0; p < PIXELS; p = p + 1) begin : g_pixel
      wire [3:0] upper_or = red_upper[p*4 +: 4] | green_upper[p*4 +: 4] | blue_upper[p*4 +: 4];
      assign dark[p] = slot_valid[p] && (upper_or == 4'd0);
    end
  endgenerate

endmodule

`default_nettype wire
