// Selection and confidence predictor: one tree, two passes, two banks.
// Pass 1 runs the tree on the selection bank and gives the label; pass 2
// runs the same comparators and multiplexers on the confidence bank, with
// the label as feature 4, and gives the confidence. Sharing the tree is the
// paper's choice: it costs one clock and saves 31 comparators.
`default_nettype none

module predstereo_predictor (
    input  wire          clk,
    input  wire          rst,
    input  wire          start,        // features valid; they hold until the next start
    input  wire [79:0]   features,     // B_L, K_L, B_R, K_R, 20 bits each
    input  wire [712:0]  sel_nodes,    // 31 x {feature[2:0], threshold[19:0]}
    input  wire [31:0]   sel_leaves,   // 32 labels
    input  wire [712:0]  conf_nodes,
    input  wire [255:0]  conf_leaves,  // 32 x confidence[7:0]
    input  wire [7:0]    conf_min,
    output wire          busy,
    output wire          valid,
    output wire          label,
    output wire [7:0]    confidence,
    output wire          low_conf
);

  reg       second_pass_q;
  reg       valid_q;
  reg       label_q;
  reg [7:0] confidence_q;
  reg       low_conf_q;

  wire [255:0] sel_leaves_wide;
  genvar j;
  generate
    for (j = 0; j < 32; j = j + 1) begin : g_widen
      assign sel_leaves_wide[j*8 +: 8] = {7'd0, sel_leaves[j]};
    end
  endgenerate

  // The leaf slot reached is only for the tree's own bench.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [4:0] leaf_index;
  /* verilator lint_on UNUSEDSIGNAL */
  wire [7:0] leaf_value;

  predstereo_tree #(
      .FEATURE_WIDTH(20),
      .LEAF_WIDTH   (8)
  ) u_tree (
      .features  (features),
      .label     (label_q),
      .nodes     (second_pass_q ? conf_nodes : sel_nodes),
      .leaves    (second_pass_q ? conf_leaves : sel_leaves_wide),
      .leaf_index(leaf_index),
      .leaf_value(leaf_value)
  );

  always @(posedge clk) begin
    if (rst) begin
      second_pass_q <= 1'b0;
      valid_q       <= 1'b0;
    end else begin
      valid_q       <= second_pass_q;
      second_pass_q <= start && !second_pass_q;
    end
  end

  always @(posedge clk) begin
    if (start && !second_pass_q) begin
      label_q    <= leaf_value[0];
    end
    if (second_pass_q) begin
      confidence_q <= leaf_value;
      low_conf_q   <= (leaf_value < conf_min);
    end
  end

  assign busy       = second_pass_q;
  assign valid      = valid_q;
  assign label      = label_q;
  assign confidence = confidence_q;
  assign low_conf   = low_conf_q;

endmodule

`default_nettype wire
