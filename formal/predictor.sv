// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_predictor's control, either tree. For any start
// pattern its contract allows (no start while busy, none in reset),
// `valid` is high in exactly the clocks LATENCY after a start (20 for the
// parallel tree, 15 for the walk), so each start gives one result and
// nothing else gives any; `busy` is high exactly while a start is under
// way. `rst` is high in the first clock and free after it: a reset drops
// what is under way (the top's block reset). The tree, the banks and the
// features are free: valid and busy do not depend on them, and the proof
// shows it. formal/predictor_contract.v is this, as a module the
// end-to-end proof (formal/top_latency.sby) reads in its place.
`default_nettype none
`include "predstereo_defs.vh"

module predictor_check #(
    parameter [63:0] TREE = "PARALLEL"  // the tree under proof
) (
    input wire         clk,
    input wire         rst_in,          // a reset in any clock (the top's block reset)
    input wire         start,
    input wire [`PREDSTEREO_FEATURES_BUS_WIDTH-1:0] features,
    input wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0] sel_nodes,
    input wire [31:0]  sel_leaves,
    input wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0] conf_nodes,
    input wire [`PREDSTEREO_CONF_LEAVES_BUS_WIDTH-1:0] conf_leaves,
    input wire [7:0]   conf_min
);

  localparam integer LATENCY = (TREE == "WALK") ? `PREDSTEREO_PREDICTOR_CLOCKS_WALK : `PREDSTEREO_PREDICTOR_CLOCKS_PARALLEL;  // start to valid

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first || rst_in;

  wire       busy, valid, label, low_conf;
  wire [7:0] confidence;

  predstereo_predictor #(
      .TREE(TREE)
  ) dut (
      .clk        (clk),
      .rst        (rst),
      .start      (start),
      .features   (features),
      .sel_nodes  (sel_nodes),
      .sel_leaves (sel_leaves),
      .conf_nodes (conf_nodes),
      .conf_leaves(conf_leaves),
      .conf_min   (conf_min),
      .busy       (busy),
      .valid      (valid),
      .label      (label),
      .confidence (confidence),
      .low_conf   (low_conf)
  );

  // started[p]: a start p + 1 clocks ago.
  reg [LATENCY-1:0] started = {LATENCY{1'b0}};
  always @(posedge clk) started <= rst ? {LATENCY{1'b0}} : {started[LATENCY-2:0], start};

  always @* begin
    assume (!(start && busy && !rst));  // a start in a reset clock is dropped with the rest
    if (!first) begin
      assert (valid == started[LATENCY-1]);
      assert (busy == |started[LATENCY-2:0]);
    end
  end

endmodule

`default_nettype wire
