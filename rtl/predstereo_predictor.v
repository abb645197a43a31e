// Selection and confidence predictor: one tree, two passes, two banks.
// Pass 1 runs the tree on the selection bank and gives the label; pass 2
// runs the same comparators and multiplexers on the confidence bank, with
// the label as feature 4, and gives the confidence. Sharing the tree is the
// paper's choice: it costs the wait for pass 1 and saves 31 comparators.
//
// Timing, with `start` high in clock s (features must hold until s + 10):
//   s + 1   selection bank captured (tree load)
//   s + 10  label out; confidence bank and CONF_MIN captured
//   s + 19  confidence out
//   s + 20  valid, label, confidence, low_conf
// The tree registers its load and bank inputs itself (in copies, for the
// fan-out), so it captures a bank the clock after `load`.
// In pass 1, feature 4 reads 0 (SPEC: the label means something in the
// confidence bank only), so a selection node that tests it always goes left.
`default_nettype none

module predstereo_predictor (
    input  wire          clk,
    input  wire          rst,
    input  wire          start,        // features valid; they hold at least 11 clocks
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

  // Tree load to result: load register, stage 1 capture ... stage 9 output.
  localparam integer PASS_CLOCKS = 10;
  localparam integer LAST_PHASE  = 2 * PASS_CLOCKS - 2;

  // phase_q[p] is high p + 1 clocks after `start`. Pass 2 loads a clock
  // before pass 1's result: the tree captures the bank a clock after its
  // load, and reads the label (feature4_q) a clock after that.
  reg [LAST_PHASE:0] phase_q;
  wire conf_load   = phase_q[PASS_CLOCKS-2];
  wire sel_result  = phase_q[PASS_CLOCKS-1];
  wire conf_result = phase_q[LAST_PHASE];

  reg       valid_q;
  reg       label_q;
  reg [7:0] confidence_q;
  reg       low_conf_q;
  reg [7:0] conf_min_q;
  // Feature 4: the label in pass 2 only. Each pass reads the label two
  // clocks after its load (its other features a clock earlier), when this
  // register holds the label for pass 2 and 0 for pass 1.
  reg       feature4_q;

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
      .clk       (clk),
      .load      (start || conf_load),
      .bank      (conf_load),
      .nodes_0   (sel_nodes),
      .leaves_0  (sel_leaves_wide),
      .nodes_1   (conf_nodes),
      .leaves_1  (conf_leaves),
      .features  (features),
      .label     (feature4_q),
      .leaf_index(leaf_index),
      .leaf_value(leaf_value)
  );

  always @(posedge clk) begin
    if (rst) begin
      phase_q    <= {(LAST_PHASE+1){1'b0}};
      valid_q    <= 1'b0;
      feature4_q <= 1'b0;
    end else begin
      phase_q    <= {phase_q[LAST_PHASE-1:0], start};
      valid_q    <= conf_result;
      feature4_q <= sel_result && leaf_value[0];
    end
  end

  always @(posedge clk) begin
    if (sel_result) begin
      label_q    <= leaf_value[0];
      conf_min_q <= conf_min;
    end
    if (conf_result) begin
      confidence_q <= leaf_value;
      low_conf_q   <= (leaf_value < conf_min_q);
    end
  end

  assign busy       = |phase_q;
  assign valid      = valid_q;
  assign label      = label_q;
  assign confidence = confidence_q;
  assign low_conf   = low_conf_q;

endmodule

`default_nettype wire
