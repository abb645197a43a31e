// SPDX-License-Identifier: Apache-2.0
// The depth-5 decision tree of SPEC section 4, as the paper builds it: 31
// node comparators working in parallel feed a multiplexer tree that picks
// one of 32 leaves. Node slots are in heap order (children of i at 2i+1 and
// 2i+2); go left when x[feature] <= threshold. Feature 4 is the label;
// with FEATURES = 6, features 5 and 6 are the bus's last two (T_L, T_R);
// the rest read as 0.
//
// It holds two banks and runs one pass on either, as a pipeline of
// LATENCY = 4 + (levels PIPE_MASK registers) stages, 9 by default (the
// speed profile's tree; docs/TIMING.md lists the stages and why): a
// feature vector presented in clock c (one a clock if wanted) comes out in
// clock c + LATENCY, together with the label presented in c + 1. A pass
// started by `load` in clock c captures the bank at the end of c + 1,
// reads its features in c + 1 and its label in c + 2, and has its result
// in c + LATENCY + 1. The captured bank holds until the next load.
`default_nettype none

module predstereo_tree #(
    parameter integer FEATURE_WIDTH = 20,  // width of features 0..3 and of a threshold
    parameter integer LEAF_WIDTH    = 8,   // width of a leaf value
    parameter [15:0]  PIPE_MASK     = 16'h001F,  // bit d set: register the multiplexer level that picks depth d's subtrees (0 = the root)
    parameter integer FEATURES      = 4          // features on the bus: 4 (B_L, K_L, B_R, K_R) or 6 (and T_L, T_R as 5, 6)
) (
    input  wire                             clk,
    input  wire                             load,        // capture, in the next clock, the bank `bank` selects
    input  wire                             bank,        // 0: nodes_0/leaves_0, 1: nodes_1/leaves_1
    input  wire [31*(3+FEATURE_WIDTH)-1:0]  nodes_0,     // slot i: {feature[2:0], threshold}
    input  wire [32*LEAF_WIDTH-1:0]         leaves_0,
    input  wire [31*(3+FEATURE_WIDTH)-1:0]  nodes_1,
    input  wire [32*LEAF_WIDTH-1:0]         leaves_1,
    input  wire [FEATURES*FEATURE_WIDTH-1:0] features,   // B_L, K_L, B_R, K_R (, T_L, T_R)
    input  wire                             label,       // feature 4
    output wire [4:0]                       leaf_index,
    output wire [LEAF_WIDTH-1:0]            leaf_value
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (FEATURE_WIDTH < 1 || FEATURE_WIDTH > 29) begin : g_bad_0
      predstereo_parameter_error_FEATURE_WIDTH_must_be_1_to_29 u_error ();
    end
    if (LEAF_WIDTH < 1) begin : g_bad_1
      predstereo_parameter_error_LEAF_WIDTH_must_be_at_least_1 u_error ();
    end
    if ((PIPE_MASK >> 5) != 16'h0000) begin : g_bad_2
      // The tree has five multiplexer levels, depths 0 to 4.
      predstereo_parameter_error_PIPE_MASK_must_name_levels_0_to_4 u_error ();
    end
    if (FEATURES != 4 && FEATURES != 6) begin : g_bad_3
      predstereo_parameter_error_FEATURES_must_be_4_or_6 u_error ();
    end
  endgenerate

  localparam integer NODE_WIDTH = 3 + FEATURE_WIDTH;

  // ------------------------------------------------ stage 1: bank capture
  // Each node's feature number is captured decoded, one-hot over the
  // SELECTS slots that read something (all zero for the rest, which read
  // as 0): stage 2 is then an AND-OR of those sources, two LUT levels,
  // and the decoders sit before the bank multiplexer, on the quiet
  // register side.
  localparam integer SELECTS = FEATURES + 1;  // the features and the label
  function [SELECTS-1:0] one_hot(input [2:0] feature);
    one_hot = ({29'd0, feature} < SELECTS) ? ({{(SELECTS-1){1'b0}}, 1'b1} << feature) : {SELECTS{1'b0}};
  endfunction

  // `load` and `bank` are registered here in COPIES copies, each steering
  // a share of the ~1030 capture flops: one register could not reach them
  // all within a clock.
  localparam integer NODE_COPIES = 4;                          // one per 8 node words (~200 flops each)
  localparam integer LEAF_COPIES = 8;                          // one per 4 leaves (32 flops each, beside the far register file)
  localparam integer COPIES      = NODE_COPIES + LEAF_COPIES;  // node copies first
  localparam integer NODES_PER_COPY  = 32 / NODE_COPIES;        // slots, the 32nd unused
  localparam integer LEAVES_PER_COPY = 32 / LEAF_COPIES;
  wire [COPIES-1:0]   load_q, bank_q;
  wire [2*COPIES-1:0] load_bank_copies;
  predstereo_copies #(
      .WIDTH (2),
      .COPIES(COPIES)
  ) u_load_copies (
      .clk(clk),
      .d  ({bank, load}),
      .q  (load_bank_copies)
  );
  genvar c;
  generate
    for (c = 0; c < COPIES; c = c + 1) begin : g_copy
      assign load_q[c] = load_bank_copies[2*c];
      assign bank_q[c] = load_bank_copies[2*c + 1];
    end
  endgenerate

  reg [31*FEATURE_WIDTH-1:0] thresholds_q;
  reg [31*SELECTS-1:0]       selects_q;
  reg [32*LEAF_WIDTH-1:0]    leaves_q;
  integer j;
  always @(posedge clk) begin
    for (j = 0; j < 32; j = j + 1) begin
      if (load_q[NODE_COPIES + j/LEAVES_PER_COPY])
        leaves_q[j*LEAF_WIDTH +: LEAF_WIDTH] <= bank_q[NODE_COPIES + j/LEAVES_PER_COPY]
                                                    ? leaves_1[j*LEAF_WIDTH +: LEAF_WIDTH]
                                                    : leaves_0[j*LEAF_WIDTH +: LEAF_WIDTH];
    end
  end

  // ---------------------------- stages 2 to 4: operands, comparators
  localparam integer FEATURE_COPIES = 4;  // one per 8 nodes
  wire [FEATURE_COPIES*FEATURES*FEATURE_WIDTH-1:0] features_q;
  predstereo_copies #(
      .WIDTH (FEATURES * FEATURE_WIDTH),
      .COPIES(FEATURE_COPIES)
  ) u_feature_copies (
      .clk(clk),
      .d  (features),
      .q  (features_q)
  );

  reg [30:0] go_right_q;

  genvar i;
  generate
    for (i = 0; i < 31; i = i + 1) begin : g_node
      wire [SELECTS-1:0] select_0 = one_hot(nodes_0[i*NODE_WIDTH + FEATURE_WIDTH +: 3]);
      wire [SELECTS-1:0] select_1 = one_hot(nodes_1[i*NODE_WIDTH + FEATURE_WIDTH +: 3]);
      always @(posedge clk) begin
        if (load_q[i/NODES_PER_COPY]) begin
          selects_q[i*SELECTS +: SELECTS] <= bank_q[i/NODES_PER_COPY] ? select_1 : select_0;
          thresholds_q[i*FEATURE_WIDTH +: FEATURE_WIDTH] <= bank_q[i/NODES_PER_COPY] ? nodes_1[i*NODE_WIDTH +: FEATURE_WIDTH]
                                                                        : nodes_0[i*NODE_WIDTH +: FEATURE_WIDTH];
        end
      end

      wire [SELECTS-1:0]       select    = selects_q[i*SELECTS +: SELECTS];
      wire [FEATURE_WIDTH-1:0] threshold = thresholds_q[i*FEATURE_WIDTH +: FEATURE_WIDTH];
      wire [FEATURES*FEATURE_WIDTH-1:0] node_features = features_q[(i/8)*FEATURES*FEATURE_WIDTH +: FEATURES*FEATURE_WIDTH];
      // The five-way AND-OR is ten inputs a bit: two LUT levels with a
      // route between them, after the 20-way fan-out of each select bit,
      // did not fit a clock. Each half is one 4-input LUT (the label side
      // five inputs, on bit 0 only), and the OR one LUT more.
      reg  [FEATURE_WIDTH-1:0] low_half_q, high_half_q, operand_q;
      // FEATURES = 6: T_L and T_R are a third half, one 4-input LUT a bit
      // as well, and the OR takes three inputs.
      wire [FEATURE_WIDTH-1:0] texture_half;
      if (FEATURES == 6) begin : g_texture_half
        reg [FEATURE_WIDTH-1:0] texture_half_q;
        always @(posedge clk) begin
          texture_half_q <= ({FEATURE_WIDTH{select[5]}} & node_features[4*FEATURE_WIDTH +: FEATURE_WIDTH]) |
                            ({FEATURE_WIDTH{select[6]}} & node_features[5*FEATURE_WIDTH +: FEATURE_WIDTH]);
        end
        assign texture_half = texture_half_q;
      end else begin : g_paper_half
        assign texture_half = {FEATURE_WIDTH{1'b0}};
      end
      // operand > threshold is the borrow of threshold - operand: taking it
      // straight from the carry chain's last sum bit spares a LUT level.
      wire [FEATURE_WIDTH:0]   difference = {1'b0, threshold} - {1'b0, operand_q};
      always @(posedge clk) begin
        low_half_q  <= ({FEATURE_WIDTH{select[0]}} & node_features[0*FEATURE_WIDTH +: FEATURE_WIDTH]) |
                       ({FEATURE_WIDTH{select[1]}} & node_features[1*FEATURE_WIDTH +: FEATURE_WIDTH]);
        high_half_q <= ({FEATURE_WIDTH{select[2]}} & node_features[2*FEATURE_WIDTH +: FEATURE_WIDTH]) |
                       ({FEATURE_WIDTH{select[3]}} & node_features[3*FEATURE_WIDTH +: FEATURE_WIDTH]) |
                       {{(FEATURE_WIDTH-1){1'b0}}, select[4] & label};
        operand_q     <= low_half_q | high_half_q | texture_half;
        go_right_q[i] <= difference[FEATURE_WIDTH];
      end
    end
  endgenerate

  // ------------------------- stages 5 to 9: one tree depth each, by PIPE_MASK
  // Level d holds the 2^d subtrees rooted at depth d: the leaf value and the
  // leaf slot each picks, plus the comparator results of the nodes above,
  // carried along. One 2:1 multiplexer level a clock keeps every path to a
  // single LUT after a short route; a level PIPE_MASK leaves out is a wire.
  genvar depth;
  generate
    for (depth = 5; depth >= 0; depth = depth - 1) begin : g_level
      localparam integer COUNT = 1 << depth;
      localparam integer ABOVE = (COUNT > 1) ? COUNT - 1 : 1;  // nodes above depth d (at least 1 bit wide)
      wire [COUNT*LEAF_WIDTH-1:0] value;
      wire [COUNT*5-1:0]          index;
      // The root has no node above it: its 1-bit upper_right is a placeholder.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [ABOVE-1:0]            upper_right;
      /* verilator lint_on UNUSEDSIGNAL */
      if (depth == 5) begin : g_leaves
        assign value       = leaves_q;
        assign upper_right = go_right_q;
        for (i = 0; i < COUNT; i = i + 1) begin : g_leaf
          assign index[i*5 +: 5] = i[4:0];
        end
      end else begin : g_muxes
        localparam integer BELOW = 2 * COUNT - 1;  // nodes above depth d + 1
        // Below the root the comparator results of the nodes above travel
        // with the subtrees; the root's placeholder stays out of the stage.
        localparam integer CARRIED = (depth > 0) ? ABOVE : 0;
        localparam integer STAGE_WIDTH = COUNT * (LEAF_WIDTH + 5) + CARRIED;
        wire [BELOW-1:0]            right_in = g_level[depth+1].upper_right;
        wire [COUNT*LEAF_WIDTH-1:0] picked_value;
        wire [COUNT*5-1:0]          picked_index;
        for (i = 0; i < COUNT; i = i + 1) begin : g_pick
          // Node slot of subtree i at this depth: 2^depth - 1 + i.
          wire right = right_in[COUNT-1+i];
          assign picked_value[i*LEAF_WIDTH +: LEAF_WIDTH] = right ? g_level[depth+1].value[(2*i+1)*LEAF_WIDTH +: LEAF_WIDTH]
                                                                  : g_level[depth+1].value[(2*i)*LEAF_WIDTH +: LEAF_WIDTH];
          assign picked_index[i*5 +: 5] = right ? g_level[depth+1].index[(2*i+1)*5 +: 5]
                                                : g_level[depth+1].index[(2*i)*5 +: 5];
        end
        wire [STAGE_WIDTH-1:0] stage_in, stage_out;
        predstereo_delay #(
            .WIDTH(STAGE_WIDTH),
            .DEPTH(PIPE_MASK[depth] ? 1 : 0)
        ) u_stage (
            .clk     (clk),
            .rst     (1'b0),  // a pass's values are whole when they leave: nothing to clear
            .in_bits (stage_in),
            .out_bits(stage_out)
        );
        assign value = stage_out[0 +: COUNT*LEAF_WIDTH];
        assign index = stage_out[COUNT*LEAF_WIDTH +: COUNT*5];
        if (depth > 0) begin : g_carry
          assign stage_in    = {right_in[ABOVE-1:0], picked_index, picked_value};
          assign upper_right = stage_out[STAGE_WIDTH-1 -: ABOVE];
        end else begin : g_root
          assign stage_in    = {picked_index, picked_value};
          assign upper_right = 1'b0;
        end
      end
    end
  endgenerate

  assign leaf_value = g_level[0].value;
  assign leaf_index = g_level[0].index;

endmodule

`default_nettype wire
