// SPDX-License-Identifier: Apache-2.0
// Per-image line texture of SPEC section 8: the grey level
// y = (r + 2g + b) >> 2 of every slot, the step |y[p+1] - y[p]| of every
// pair of neighbouring slots, and the sum of the steps whose pair lies in
// the line's valid slots. Valid slots are a prefix of the line (the line
// interface decodes them from its count), so pair p counts exactly when
// slot p + 1 is valid, and no pair spans two lines.
//
// STEP_PIPE registers the grey levels and the steps ahead of the step
// tree, whose levels TREE_PIPE registers as in predstereo_line_stats: the
// grey level is two carry chains and a step a third, more than one clock
// in the speed profile. The datapath delays the channel sums to match.
`default_nettype none

module predstereo_line_texture #(
    parameter integer PIXELS_PER_LINE = 21,       // pixel slots per line
    parameter [1:0]   STEP_PIPE       = 2'b00,    // bit 0: register the grey levels; bit 1: register the steps
    parameter [15:0]  TREE_PIPE       = 16'h0020  // step-tree levels to register (bit l: level l; 0 = the steps)
) (
    input  wire                                       clk,
    input  wire [3*PIXELS_PER_LINE*8-1:0]             channels,    // R bytes, then G, then B
    input  wire [PIXELS_PER_LINE-1:0]                 slot_valid,  // a prefix: slots 0 .. count - 1
    output wire [8+$clog2(PIXELS_PER_LINE-1)-1:0]     step_sum
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (PIXELS_PER_LINE < 3) begin : g_bad_pixels
      predstereo_parameter_error_PIXELS_PER_LINE_must_be_at_least_3 u_error ();
    end
  endgenerate

  localparam integer PAIRS        = PIXELS_PER_LINE - 1;
  localparam integer CHANNEL_BITS = PIXELS_PER_LINE * 8;

  // One process for all slots, as in the adder tree: far fewer events for Icarus.
  reg [CHANNEL_BITS-1:0] grey;
  /* verilator lint_off UNUSEDSIGNAL */
  reg [9:0]              weighted;  // r + 2g + b <= 1020; the shift drops bits 1:0
  // Pair p asks whether slot p + 1 is valid: slot 0 ends no pair.
  wire                   unused_first_slot = slot_valid[0];
  /* verilator lint_on UNUSEDSIGNAL */
  integer p;
  always @(*) begin
    for (p = 0; p < PIXELS_PER_LINE; p = p + 1) begin
      weighted        = {2'b00, channels[0*CHANNEL_BITS + p*8 +: 8]} + {1'b0, channels[1*CHANNEL_BITS + p*8 +: 8], 1'b0} +
                        {2'b00, channels[2*CHANNEL_BITS + p*8 +: 8]};
      grey[p*8 +: 8]  = weighted[9:2];
    end
  end

  // Pair p counts when its second slot is valid; the bits travel with the grey levels.
  wire [CHANNEL_BITS-1:0] grey_staged;
  wire [PAIRS-1:0]        pair_valid;
  predstereo_delay #(
      .WIDTH(CHANNEL_BITS + PAIRS),
      .DEPTH(STEP_PIPE[0] ? 1 : 0)
  ) u_grey_stage (
      .clk     (clk),
      .rst     (1'b0),  // a line's values are whole when they leave: nothing to clear
      .in_bits ({slot_valid[PIXELS_PER_LINE-1:1], grey}),
      .out_bits({pair_valid, grey_staged})
  );

  // |d| = (d XOR sign) + sign, d = y[p+1] - y[p]: one subtractor a pair,
  // the XOR here, and the signs counted by a tree of their own and added
  // to the folded steps' sum at the end (20 subtractors fewer than taking
  // the difference both ways round).
  reg [PAIRS*8-1:0] folded;
  reg [PAIRS-1:0]   signs;
  reg [8:0]         difference;  // its top bit is the sign
  integer q;
  always @(*) begin
    for (q = 0; q < PAIRS; q = q + 1) begin
      difference       = {1'b0, grey_staged[(q+1)*8 +: 8]} - {1'b0, grey_staged[q*8 +: 8]};
      folded[q*8 +: 8] = {8{pair_valid[q]}} & (difference[7:0] ^ {8{difference[8]}});
      signs[q]         = pair_valid[q] & difference[8];
    end
  end

  wire [PAIRS*8-1:0] folded_staged;
  wire [PAIRS-1:0]   signs_staged;
  predstereo_delay #(
      .WIDTH(PAIRS * 9),
      .DEPTH(STEP_PIPE[1] ? 1 : 0)
  ) u_step_stage (
      .clk     (clk),
      .rst     (1'b0),
      .in_bits ({signs, folded}),
      .out_bits({signs_staged, folded_staged})
  );

  localparam integer SUM_WIDTH  = 8 + $clog2(PAIRS);
  localparam integer SIGN_WIDTH = 1 + $clog2(PAIRS);
  wire [SUM_WIDTH-1:0]  folded_sum;
  wire [SIGN_WIDTH-1:0] sign_count;
  predstereo_adder_tree #(
      .N_INPUTS (PAIRS),
      .IN_WIDTH (8),
      .PIPE_MASK(TREE_PIPE)
  ) u_step_tree (
      .clk     (clk),
      .operands(folded_staged),
      .sum     (folded_sum)
  );
  predstereo_adder_tree #(
      .N_INPUTS (PAIRS),
      .IN_WIDTH (1),
      .PIPE_MASK(TREE_PIPE)
  ) u_sign_tree (
      .clk     (clk),
      .operands(signs_staged),
      .sum     (sign_count)
  );
  // The true sum, at most 255 a pair, fits SUM_WIDTH bits.
  assign step_sum = folded_sum + {{(SUM_WIDTH-SIGN_WIDTH){1'b0}}, sign_count};

endmodule

`default_nettype wire
