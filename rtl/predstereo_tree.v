// One pass of the depth-5 decision tree (SPEC section 4), as the paper
// builds it: 31 node comparators working in parallel, feeding a
// multiplexer tree that picks one of 32 leaves. Node slots are in heap
// order (children of i at 2i+1 and 2i+2); go left when
// x[feature] <= threshold. Features 5..7 read as 0.
`default_nettype none

module predstereo_tree #(
    parameter integer FEATURE_WIDTH = 20,  // width of features 0..3 and of a threshold
    parameter integer LEAF_WIDTH    = 8    // width of a leaf value
) (
    input  wire [4*FEATURE_WIDTH-1:0]       features,    // B_L, K_L, B_R, K_R
    input  wire                             label,       // feature 4
    input  wire [31*(3+FEATURE_WIDTH)-1:0]  nodes,       // slot i: {feature[2:0], threshold}
    input  wire [32*LEAF_WIDTH-1:0]         leaves,
    output wire [4:0]                       leaf_index,
    output wire [LEAF_WIDTH-1:0]            leaf_value
);

  localparam integer NODE_WIDTH = 3 + FEATURE_WIDTH;

  wire [30:0] go_right;

  genvar i, depth;
  generate
    for (i = 0; i < 31; i = i + 1) begin : g_node
      wire [2:0]               feature   = nodes[i*NODE_WIDTH + FEATURE_WIDTH +: 3];
      wire [FEATURE_WIDTH-1:0] threshold = nodes[i*NODE_WIDTH +: FEATURE_WIDTH];
      reg  [FEATURE_WIDTH-1:0] operand;
      always @(*) begin
        case (feature)
          3'd0:    operand = features[0*FEATURE_WIDTH +: FEATURE_WIDTH];
          3'd1:    operand = features[1*FEATURE_WIDTH +: FEATURE_WIDTH];
          3'd2:    operand = features[2*FEATURE_WIDTH +: FEATURE_WIDTH];
          3'd3:    operand = features[3*FEATURE_WIDTH +: FEATURE_WIDTH];
          3'd4:    operand = {{(FEATURE_WIDTH-1){1'b0}}, label};
          default: operand = {FEATURE_WIDTH{1'b0}};
        endcase
      end
      assign go_right[i] = (operand > threshold);
    end

    // Level d holds the 2^d subtrees rooted at depth d: the leaf value and
    // leaf index each would pick. Level 5 is the leaves themselves.
    for (depth = 5; depth >= 0; depth = depth - 1) begin : g_level
      localparam integer COUNT = 1 << depth;
      wire [COUNT*LEAF_WIDTH-1:0] value;
      wire [COUNT*5-1:0]          index;
      if (depth == 5) begin : g_leaves
        for (i = 0; i < COUNT; i = i + 1) begin : g_leaf
          assign value[i*LEAF_WIDTH +: LEAF_WIDTH] = leaves[i*LEAF_WIDTH +: LEAF_WIDTH];
          assign index[i*5 +: 5] = i[4:0];
        end
      end else begin : g_muxes
        for (i = 0; i < COUNT; i = i + 1) begin : g_mux
          // Node slot of subtree i at this depth: (2^depth - 1) + i.
          wire right = go_right[COUNT - 1 + i];
          assign value[i*LEAF_WIDTH +: LEAF_WIDTH] = right ? g_level[depth+1].value[(2*i+1)*LEAF_WIDTH +: LEAF_WIDTH]
                                                           : g_level[depth+1].value[(2*i)*LEAF_WIDTH +: LEAF_WIDTH];
          assign index[i*5 +: 5] = right ? g_level[depth+1].index[(2*i+1)*5 +: 5]
                                         : g_level[depth+1].index[(2*i)*5 +: 5];
        end
      end
    end
  endgenerate

  assign leaf_value = g_level[0].value;
  assign leaf_index = g_level[0].index;

endmodule

`default_nettype wire
