// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_dark_detect against SPEC section 1.4, written the
// way SPEC states it: a pixel is dark when r, g and b are all <= 15 (here on
// whole bytes; the block only sees the upper nibbles), and an invalid slot
// is never dark. Purely combinational: one step proves it for every input.
`default_nettype none

module dark_detect_check #(
    parameter integer PIXELS = 21
) (
    input wire [PIXELS*8-1:0] red,
    input wire [PIXELS*8-1:0] green,
    input wire [PIXELS*8-1:0] blue,
    input wire [PIXELS-1:0]   slot_valid
);

  wire [PIXELS*4-1:0] red_upper, green_upper, blue_upper;
  wire [PIXELS-1:0]   dark;
  reg  [PIXELS-1:0]   expected;

  genvar p;
  generate
    for (p = 0; p < PIXELS; p = p + 1) begin : g_upper
      assign red_upper[p*4 +: 4]   = red[p*8+4 +: 4];
      assign green_upper[p*4 +: 4] = green[p*8+4 +: 4];
      assign blue_upper[p*4 +: 4]  = blue[p*8+4 +: 4];
    end
  endgenerate

  predstereo_dark_detect #(.PIXELS(PIXELS)) dut (
      .red_upper  (red_upper),
      .green_upper(green_upper),
      .blue_upper (blue_upper),
      .slot_valid (slot_valid),
      .dark       (dark)
  );

  integer k;
  always @* begin
    for (k = 0; k < PIXELS; k = k + 1)
      expected[k] = slot_valid[k] && red[k*8 +: 8] <= 8'd15 && green[k*8 +: 8] <= 8'd15 && blue[k*8 +: 8] <= 8'd15;
    assert (dark == expected);
  end

endmodule

`default_nettype wire
