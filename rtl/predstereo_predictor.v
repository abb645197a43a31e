// SPDX-License-Identifier: Apache-2.0
// Selection and confidence predictor: one tree, two passes, two banks.
// Pass 1 runs the tree on the selection bank and gives the label; pass 2
// runs the same tree on the confidence bank, with the label as feature 4,
// and gives the confidence. Sharing the tree is the paper's choice: it
// costs the wait for pass 1 and saves a second tree. In pass 1, feature 4
// reads 0 (SPEC: the label means something in the confidence bank only),
// so a selection node that tests it always goes left.
//
// TREE picks the tree's form; `start` high in clock s, features held
// until the result:
//   "PARALLEL" (predstereo_tree, 31 comparators, pipelined): the selection
//      bank is captured in s + 1, the label comes in s + 10 with the
//      confidence bank and CONF_MIN captured then, valid in s + 20.
//   "WALK" (predstereo_tree_walk, one comparator): pass 1 reads depth d of
//      the selection bank in s + 1 + d and its leaf in s + 6; CONF_MIN is
//      taken in s + 7, where pass 2 starts and reads depth d of the
//      confidence bank in s + 8 + d and its leaf in s + 13; valid in s + 15.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_predictor #(
    parameter [63:0]  TREE     = "PARALLEL",  // "PARALLEL" (pipelined, the speed profile) or "WALK" (one comparator, the area profile)
    parameter integer FEATURES = 4            // features on the bus: 4, or 6 with T_L, T_R (SPEC section 8)
) (
    input  wire          clk,
    input  wire          rst,
    input  wire          start,        // features valid; they hold at least 11 clocks
    input  wire [FEATURES*`PREDSTEREO_FEATURE_WIDTH-1:0] features,   // B_L, K_L, B_R, K_R (, T_L, T_R), 20 bits each
    input  wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0]  sel_nodes,    // 31 x {feature[2:0], threshold[19:0]}
    input  wire [`PREDSTEREO_TREE_LEAVES-1:0] sel_leaves,   // 32 labels
    input  wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0]  conf_nodes,
    input  wire [`PREDSTEREO_CONF_LEAVES_BUS_WIDTH-1:0]  conf_leaves,  // 32 x confidence[7:0]
    input  wire [`PREDSTEREO_CONF_WIDTH-1:0] conf_min,
    output wire          busy,
    output wire          valid,
    output wire          label,
    output wire [`PREDSTEREO_CONF_WIDTH-1:0] confidence,
    output wire          low_conf
);


  reg       valid_q;
  reg       label_q;
  reg [7:0] confidence_q;
  reg       low_conf_q;
  reg       busy_q;

  // Constant functions run only while elaborating: no line points to cover.
  /* verilator coverage_off */
  function integer ones(input [4:0] mask);
    integer b;
    begin
      ones = 0;
      for (b = 0; b < 5; b = b + 1) ones = ones + mask[b];
    end
  endfunction
  /* verilator coverage_on */

  wire [`PREDSTEREO_CONF_LEAVES_BUS_WIDTH-1:0] sel_leaves_wide;
  genvar j;
  generate
    for (j = 0; j < 32; j = j + 1) begin : g_widen
      assign sel_leaves_wide[j*8 +: 8] = {7'd0, sel_leaves[j]};
    end
  endgenerate

  generate
    if (TREE != "WALK" && TREE != "PARALLEL") begin : g_bad_tree
      predstereo_parameter_error_TREE_must_be_WALK_or_PARALLEL u_error ();
    end
    if (TREE == "WALK") begin : g_walk
      reg        second_pass_q;  // the pass running is the confidence pass
      reg  [7:0] conf_min_q;
      wire       tree_done;
      wire [7:0] leaf_value;
      // The leaf slot reached is only for the tree's own bench.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [4:0] leaf_index;
      /* verilator lint_on UNUSEDSIGNAL */
      wire       sel_done  = tree_done && !second_pass_q;
      wire       conf_done = tree_done && second_pass_q;

      predstereo_tree_walk #(
          .FEATURE_WIDTH(20),
          .LEAF_WIDTH   (8),
          .FEATURES     (FEATURES)
      ) u_tree (
          .clk       (clk),
          .rst       (rst),
          .start     (start || sel_done),
          .bank      (sel_done),
          .nodes_0   (sel_nodes),
          .leaves_0  (sel_leaves_wide),
          .nodes_1   (conf_nodes),
          .leaves_1  (conf_leaves),
          .features  (features),
          .label     (second_pass_q && label_q),
          .done      (tree_done),
          .leaf_index(leaf_index),
          .leaf_value(leaf_value)
      );

      always @(posedge clk) begin
        if (rst) begin
          second_pass_q <= 1'b0;
          valid_q       <= 1'b0;
          busy_q        <= 1'b0;
        end else begin
          valid_q <= conf_done;
          if (start)          busy_q <= 1'b1;
          else if (conf_done) busy_q <= 1'b0;
          if (start || conf_done) second_pass_q <= 1'b0;
          else if (sel_done)      second_pass_q <= 1'b1;
        end
      end

      always @(posedge clk) begin
        if (sel_done) begin
          label_q    <= leaf_value[0];
          conf_min_q <= conf_min;
        end
        if (conf_done) begin
          confidence_q <= leaf_value;
          low_conf_q   <= (leaf_value < conf_min_q);
        end
      end
    end else begin : g_parallel
      // Tree load to result: the load register, then the tree's stages
      // (the copies, the operand and comparator stages, each registered
      // multiplexer level).
      localparam [15:0]  PIPE_MASK   = `PREDSTEREO_DECISION_PIPE;
      localparam integer PASS_CLOCKS = 1 + 4 + ones(PIPE_MASK[4:0]);
      localparam integer LAST_PHASE  = 2 * PASS_CLOCKS - 2;

      // phase_q[p] is high p + 1 clocks after `start`. Pass 2 loads a clock
      // before pass 1's result: the tree captures the bank a clock after its
      // load, and reads the label (feature4_q) a clock after that.
      reg [LAST_PHASE:0] phase_q;
      wire conf_load   = phase_q[PASS_CLOCKS-2];
      wire sel_result  = phase_q[PASS_CLOCKS-1];
      wire conf_result = phase_q[LAST_PHASE];

      reg [7:0] conf_min_q;
      // Feature 4: the label in pass 2 only. Each pass reads the label two
      // clocks after its load (its other features a clock earlier), when this
      // register holds the label for pass 2 and 0 for pass 1.
      reg       feature4_q;

      // The leaf slot reached is only for the tree's own bench.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [4:0] leaf_index;
      /* verilator lint_on UNUSEDSIGNAL */
      wire [7:0] leaf_value;

      predstereo_tree #(
          .FEATURE_WIDTH(`PREDSTEREO_FEATURE_WIDTH),
          .LEAF_WIDTH   (`PREDSTEREO_CONF_WIDTH),
          .PIPE_MASK    (PIPE_MASK),
          .FEATURES     (FEATURES)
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

      always @(*) busy_q = |phase_q;
    end
  endgenerate

  assign busy       = busy_q;
  assign valid      = valid_q;
  assign label      = label_q;
  assign confidence = confidence_q;
  assign low_conf   = low_conf_q;

endmodule

`default_nettype wire
