// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_line_texture gives, LATENCY clocks after a
// line, SPEC section 8's step sum of that line: the sum over the pairs p,
// p + 1 < count, of |y[p+1] - y[p]| with y = (r + 2g + b) >> 2, written
// here the plain way (a difference both ways round, no folding). LATENCY
// is STEP_PIPE's stages and TREE_PIPE's registered levels. The channel
// bytes are free every clock; the slot mask is any prefix, as the line
// interface decodes it from a count. The line is PIXELS slots wide: the
// generate loops are the same for any width, and at 21 slots the solver
// does not finish the 21 grey levels' arithmetic (the step trees at 21
// slots are formal/adder_tree.sby's steps_* and signs_* tasks).
`default_nettype none

module line_texture_check #(
    parameter integer PIXELS    = 6,
    parameter [1:0]   STEP_PIPE = 2'b11,
    parameter [15:0]  TREE_PIPE = 16'h000E
) (
    input wire                  clk,
    input wire [3*PIXELS*8-1:0] channels,
    input wire [4:0]            count
);

  localparam integer LEVELS    = $clog2(PIXELS - 1);
  localparam integer SUM_WIDTH = 8 + LEVELS;
  function integer registered(input [15:0] mask);
    integer l;
    begin
      registered = 0;
      for (l = 0; l <= LEVELS; l = l + 1) registered = registered + mask[l];
    end
  endfunction
  localparam integer LATENCY = STEP_PIPE[0] + STEP_PIPE[1] + registered(TREE_PIPE);

  // The line interface's mask: slots 0 .. count - 1 (none for a count above PIXELS, as for a rejected line).
  reg [PIXELS-1:0] slot_valid;
  integer s;
  always @* begin
    for (s = 0; s < PIXELS; s = s + 1) slot_valid[s] = (count <= PIXELS) && (s < count);
  end

  wire [SUM_WIDTH-1:0] step_sum;
  predstereo_line_texture #(
      .PIXELS_PER_LINE(PIXELS),
      .STEP_PIPE      (STEP_PIPE),
      .TREE_PIPE      (TREE_PIPE)
  ) dut (
      .clk       (clk),
      .channels  (channels),
      .slot_valid(slot_valid),
      .step_sum  (step_sum)
  );

  function [7:0] grey(input integer slot);
    reg [9:0] weighted;
    begin
      weighted = channels[0*PIXELS*8 + slot*8 +: 8] + 2 * channels[1*PIXELS*8 + slot*8 +: 8] + channels[2*PIXELS*8 + slot*8 +: 8];
      grey = weighted[9:2];
    end
  endfunction

  reg [SUM_WIDTH-1:0] plain_sum;
  reg [7:0]  a, b;
  integer p;
  always @* begin
    plain_sum = {SUM_WIDTH{1'b0}};
    for (p = 0; p + 1 < PIXELS; p = p + 1) begin
      a = grey(p + 1);
      b = grey(p);
      if (slot_valid[p + 1]) plain_sum = plain_sum + ((a > b) ? a - b : b - a);
    end
  end

  reg [SUM_WIDTH-1:0] expected [0:LATENCY];
  reg [7:0]  clocks = 8'd0;
  integer d;
  always @* expected[0] = plain_sum;
  always @(posedge clk) begin
    for (d = 1; d <= LATENCY; d = d + 1) expected[d] <= expected[d-1];
    if (clocks < LATENCY) clocks <= clocks + 8'd1;
  end

  always @* begin
    if (clocks >= LATENCY) assert (step_sum == expected[LATENCY]);
  end

endmodule

`default_nettype wire
