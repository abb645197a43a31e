// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_adder_tree, as predstereo_line_stats instantiates
// it (21 operands, 8-bit channel bytes or 1-bit dark flags, a PIPE_MASK),
// gives the plain sum of its operands LATENCY clocks later, LATENCY being
// the number of registered levels. The operands are free every clock.
`default_nettype none

module adder_tree_check #(
    parameter integer N_INPUTS  = 21,
    parameter integer IN_WIDTH  = 8,
    parameter [15:0]  PIPE_MASK = 16'h003E
) (
    input wire                         clk,
    input wire [N_INPUTS*IN_WIDTH-1:0] operands
);

  localparam integer LEVELS    = $clog2(N_INPUTS);
  localparam integer OUT_WIDTH = IN_WIDTH + LEVELS;

  function integer registered_levels(input [15:0] mask);
    integer l;
    begin
      registered_levels = 0;
      for (l = 0; l <= LEVELS; l = l + 1) registered_levels = registered_levels + mask[l];
    end
  endfunction
  localparam integer LATENCY = registered_levels(PIPE_MASK);

  wire [OUT_WIDTH-1:0] sum;

  predstereo_adder_tree #(
      .N_INPUTS (N_INPUTS),
      .IN_WIDTH (IN_WIDTH),
      .PIPE_MASK(PIPE_MASK)
  ) dut (
      .clk     (clk),
      .operands(operands),
      .sum     (sum)
  );

  // The reference: operand 0 + operand 1 + ... in one expression.
  reg [OUT_WIDTH-1:0] plain_sum;
  integer k;
  always @* begin
    plain_sum = {OUT_WIDTH{1'b0}};
    for (k = 0; k < N_INPUTS; k = k + 1) plain_sum = plain_sum + operands[k*IN_WIDTH +: IN_WIDTH];
  end

  // The reference delayed by LATENCY clocks, and how many clocks have run.
  reg [OUT_WIDTH-1:0] expected [0:LATENCY];
  reg [7:0]           clocks = 8'd0;
  integer d;
  always @* expected[0] = plain_sum;
  always @(posedge clk) begin
    for (d = 1; d <= LATENCY; d = d + 1) expected[d] <= expected[d-1];
    if (clocks < LATENCY) clocks <= clocks + 8'd1;
  end

  always @* begin
    if (clocks >= LATENCY) assert (sum == expected[LATENCY]);
  end

endmodule

`default_nettype wire
