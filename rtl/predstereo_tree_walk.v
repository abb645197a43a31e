// SPDX-License-Identifier: Apache-2.0
// The depth-5 decision tree of SPEC section 4 as a walk, the area
// profile's tree: one comparator visits the root and then one node per
// depth, a clock each, reading each node word straight from the bank
// registers, and finally reads the leaf it reached. The parallel form
// (predstereo_tree) spends 31 comparators and a captured copy of the bank
// on a decision needed once a frame; the walk needs seven clocks a pass,
// well inside SPEC section 6's latency budget.
//
// Node slots are in heap order (children of i at 2i+1 and 2i+2); go left
// when x[feature] <= threshold. Feature 4 is the label; with FEATURES = 6,
// features 5 and 6 are the bus's last two (T_L, T_R); the rest read as 0.
//
// Timing: `start` in clock s (with `bank`) visits depth d in clock
// s + 1 + d, reading that node word as the bank holds it in that clock,
// and the leaf in s + 6; `done`, leaf_index and leaf_value come in s + 7
// (leaf_index and leaf_value then hold until the next pass's done).
// Features and label must hold from s + 1 to s + 5.
`default_nettype none

module predstereo_tree_walk #(
    parameter integer FEATURE_WIDTH = 20,  // width of features 0..3 and of a threshold
    parameter integer LEAF_WIDTH    = 8,   // width of a leaf value
    parameter integer FEATURES      = 4    // features on the bus: 4 (B_L, K_L, B_R, K_R) or 6 (and T_L, T_R as 5, 6)
) (
    input  wire                             clk,
    input  wire                             rst,
    input  wire                             start,       // begin a pass on bank `bank`
    input  wire                             bank,        // 0: nodes_0/leaves_0, 1: nodes_1/leaves_1
    input  wire [31*(3+FEATURE_WIDTH)-1:0]  nodes_0,     // slot i: {feature[2:0], threshold}
    input  wire [32*LEAF_WIDTH-1:0]         leaves_0,
    input  wire [31*(3+FEATURE_WIDTH)-1:0]  nodes_1,
    input  wire [32*LEAF_WIDTH-1:0]         leaves_1,
    input  wire [FEATURES*FEATURE_WIDTH-1:0] features,   // B_L, K_L, B_R, K_R (, T_L, T_R)
    input  wire                             label,       // feature 4
    output wire                             done,
    output wire [4:0]                       leaf_index,
    output wire [LEAF_WIDTH-1:0]            leaf_value
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (FEATURES != 4 && FEATURES != 6) begin : g_bad_features
      predstereo_parameter_error_FEATURES_must_be_4_or_6 u_error ();
    end
  endgenerate

  localparam integer NODE_WIDTH = 3 + FEATURE_WIDTH;
  localparam integer DEPTH      = 5;
  // The bus padded to slots 5 and 6, zero without the texture.
  wire [6*FEATURE_WIDTH-1:0] slot_features;
  generate
    if (FEATURES == 6) begin : g_texture_slots
      assign slot_features = features;
    end else begin : g_paper_slots
      assign slot_features = {{(2*FEATURE_WIDTH){1'b0}}, features[0 +: 4*FEATURE_WIDTH]};
    end
  endgenerate

  reg                  walking_q;
  reg                  done_q;
  reg                  bank_q;
  reg  [2:0]           level_q;   // depth of the node visited this clock; DEPTH: the leaf
  reg  [4:0]           slot_q;    // heap slot of that node
  reg  [4:0]           path_q;    // right turns so far, root first: the leaf slot at the end
  reg  [4:0]           index_q;
  reg  [LEAF_WIDTH-1:0] value_q;

  wire [NODE_WIDTH-1:0] node = bank_q ? nodes_1[slot_q*NODE_WIDTH +: NODE_WIDTH]
                                      : nodes_0[slot_q*NODE_WIDTH +: NODE_WIDTH];
  wire [2:0]               feature   = node[FEATURE_WIDTH +: 3];
  wire [FEATURE_WIDTH-1:0] threshold = node[0 +: FEATURE_WIDTH];

  reg [FEATURE_WIDTH-1:0] operand;
  always @(*) begin
    case (feature)
      3'd0:    operand = slot_features[0*FEATURE_WIDTH +: FEATURE_WIDTH];
      3'd1:    operand = slot_features[1*FEATURE_WIDTH +: FEATURE_WIDTH];
      3'd2:    operand = slot_features[2*FEATURE_WIDTH +: FEATURE_WIDTH];
      3'd3:    operand = slot_features[3*FEATURE_WIDTH +: FEATURE_WIDTH];
      3'd4:    operand = {{(FEATURE_WIDTH-1){1'b0}}, label};
      3'd5:    operand = slot_features[4*FEATURE_WIDTH +: FEATURE_WIDTH];
      3'd6:    operand = slot_features[5*FEATURE_WIDTH +: FEATURE_WIDTH];
      default: operand = {FEATURE_WIDTH{1'b0}};
    endcase
  end
  wire go_right = operand > threshold;

  // Children of slot i are 2i+1 (left) and 2i+2 = 2(i+1) (right). At the
  // last node (depth 4) the child is a leaf, which path_q names; slot_q's
  // overflow then does not matter.
  wire [4:0] child = go_right ? {slot_q[3:0] + 4'd1, 1'b0} : {slot_q[3:0], 1'b1};

  wire [LEAF_WIDTH-1:0] leaf = bank_q ? leaves_1[path_q*LEAF_WIDTH +: LEAF_WIDTH]
                                      : leaves_0[path_q*LEAF_WIDTH +: LEAF_WIDTH];

  always @(posedge clk) begin
    if (rst) begin
      walking_q <= 1'b0;
      done_q    <= 1'b0;
      level_q   <= 3'd0;
    end else begin
      done_q <= walking_q && (level_q == DEPTH[2:0]);
      if (start) begin
        walking_q <= 1'b1;
        level_q   <= 3'd0;
      end else if (walking_q) begin
        if (level_q == DEPTH[2:0]) walking_q <= 1'b0;
        else                       level_q   <= level_q + 3'd1;
      end
    end
  end

  always @(posedge clk) begin
    if (start) begin
      bank_q <= bank;
      slot_q <= 5'd0;
      path_q <= 5'd0;
    end else if (walking_q && level_q != DEPTH[2:0]) begin
      slot_q <= child;
      path_q <= {path_q[3:0], go_right};
    end
    if (walking_q && level_q == DEPTH[2:0]) begin
      index_q <= path_q;
      value_q <= leaf;
    end
  end

  assign done       = done_q;
  assign leaf_index = index_q;
  assign leaf_value = value_q;

endmodule

`default_nettype wire
