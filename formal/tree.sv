// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_tree against a reference walk of SPEC section 4,
// for any contents of both banks (free constants), any features and label
// (free every clock) and any load pattern that keeps a captured bank for
// its pass: a pass loaded in clock c reads the bank's node words up to
// clock c + 4 and its leaves in c + 5, so loads are at least 4 clocks
// apart (the predictor loads 8 apart). The pass loaded in clock c, with
// the features presented in c + 1 and the label in c + 2, must give the
// walk's leaf slot and leaf value in clock c + 10.
//
// The walk: start at node 0; at node i read x = feature f of the node word
// (0..3 the features, 4 the label, 5..7 zero), go to 2i + 1 when
// x <= threshold, else to 2i + 2; after five nodes the leaf slot is i - 31.
`default_nettype none

module tree_check #(
    parameter integer FEATURE_WIDTH = 20,
    parameter integer LEAF_WIDTH    = 8
) (
    input wire                        clk,
    input wire                        load,
    input wire                        bank,
    input wire [4*FEATURE_WIDTH-1:0]  features,
    input wire                        label
);

  localparam integer NODE_WIDTH = 3 + FEATURE_WIDTH;

  (* anyconst *) reg [31*NODE_WIDTH-1:0] nodes_0;
  (* anyconst *) reg [32*LEAF_WIDTH-1:0] leaves_0;
  (* anyconst *) reg [31*NODE_WIDTH-1:0] nodes_1;
  (* anyconst *) reg [32*LEAF_WIDTH-1:0] leaves_1;

  wire [4:0]            leaf_index;
  wire [LEAF_WIDTH-1:0] leaf_value;

  predstereo_tree #(
      .FEATURE_WIDTH(FEATURE_WIDTH),
      .LEAF_WIDTH   (LEAF_WIDTH)
  ) dut (
      .clk       (clk),
      .load      (load),
      .bank      (bank),
      .nodes_0   (nodes_0),
      .leaves_0  (leaves_0),
      .nodes_1   (nodes_1),
      .leaves_1  (leaves_1),
      .features  (features),
      .label     (label),
      .leaf_index(leaf_index),
      .leaf_value(leaf_value)
  );

  // History: loaded[p] / bank_at[p], a load p + 1 clocks ago and its bank;
  // features_at[p] and label_at[p] as presented p + 1 clocks ago.
  reg [9:0]                 loaded = 10'd0;
  reg [9:0]                 bank_at;
  reg [4*FEATURE_WIDTH-1:0] features_at [0:8];
  reg                       label_at    [0:7];
  integer p;
  always @(posedge clk) begin
    loaded         <= {loaded[8:0], load};
    bank_at        <= {bank_at[8:0], bank};
    features_at[0] <= features;
    for (p = 1; p <= 8; p = p + 1) features_at[p] <= features_at[p-1];
    label_at[0] <= label;
    for (p = 1; p <= 7; p = p + 1) label_at[p] <= label_at[p-1];
  end

  // The reference walk, on the pass now due: loaded 10 clocks ago,
  // features from 9 clocks ago, label from 8.
  wire [31*NODE_WIDTH-1:0]  nodes    = bank_at[9] ? nodes_1 : nodes_0;
  wire [32*LEAF_WIDTH-1:0]  leaves   = bank_at[9] ? leaves_1 : leaves_0;
  wire [4*FEATURE_WIDTH-1:0] x_vector = features_at[8];
  wire                       x_label  = label_at[7];

  reg [5:0]               node;
  reg [2:0]               feature;
  reg [FEATURE_WIDTH-1:0] threshold, x;
  reg [4:0]               expected_index;
  integer step;
  always @* begin
    node = 6'd0;
    for (step = 0; step < 5; step = step + 1) begin
      feature   = nodes[node*NODE_WIDTH + FEATURE_WIDTH +: 3];
      threshold = nodes[node*NODE_WIDTH +: FEATURE_WIDTH];
      case (feature)
        3'd0, 3'd1, 3'd2, 3'd3: x = x_vector[feature*FEATURE_WIDTH +: FEATURE_WIDTH];
        3'd4:                   x = {{(FEATURE_WIDTH-1){1'b0}}, x_label};
        default:                x = {FEATURE_WIDTH{1'b0}};
      endcase
      node = (x <= threshold) ? 2 * node + 1 : 2 * node + 2;
    end
    expected_index = node - 6'd31;
  end
  wire [LEAF_WIDTH-1:0] expected_value = leaves[expected_index*LEAF_WIDTH +: LEAF_WIDTH];

  always @* begin
    assume (!(load && |loaded[2:0]));
    if (loaded[9]) begin
      assert (leaf_index == expected_index);
      assert (leaf_value == expected_value);
    end
  end

endmodule

`default_nettype wire
