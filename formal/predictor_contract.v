// SPDX-License-Identifier: Apache-2.0
// The contract that formal/predictor.sby proves of predstereo_predictor,
// as a module with its ports: `valid` exactly LATENCY clocks after each
// start and never else, `busy` high while one is under way, results free.
// Its precondition, no start while busy, is asserted here, so a proof that
// reads this in place of the real predictor (formal/top_latency.sby) also
// proves that its caller keeps it.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_predictor #(
    parameter [63:0]  TREE     = "PARALLEL",  // as the real module's: it sets the latency
    parameter integer FEATURES = 4            // as the real module's (the bus width)
) (
    input  wire          clk,
    input  wire          rst,
    input  wire          start,
    /* verilator lint_off UNUSEDSIGNAL */
    input  wire [FEATURES*20-1:0] features,
    input  wire [712:0]  sel_nodes,
    input  wire [31:0]   sel_leaves,
    input  wire [712:0]  conf_nodes,
    input  wire [255:0]  conf_leaves,
    input  wire [7:0]    conf_min,
    /* verilator lint_on UNUSEDSIGNAL */
    output wire          busy,
    output wire          valid,
    output wire          label,
    output wire [7:0]    confidence,
    output wire          low_conf
);

  localparam integer LATENCY = (TREE == "WALK") ? `PREDSTEREO_PREDICTOR_CLOCKS_WALK : `PREDSTEREO_PREDICTOR_CLOCKS_PARALLEL;  // start to valid, as formal/predictor.sby proves

  // started_q[p]: a start p + 1 clocks ago.
  reg [LATENCY-1:0] started_q;
  always @(posedge clk) begin
    if (rst) started_q <= {LATENCY{1'b0}};
    else     started_q <= {started_q[LATENCY-2:0], start};
  end
  assign busy  = |started_q[LATENCY-2:0];
  assign valid = started_q[LATENCY-1];

  reg reset_seen = 1'b0;
  always @(posedge clk) if (rst) reset_seen <= 1'b1;
  always @* if (reset_seen && !rst) assert (!(start && busy));

  (* anyseq *) reg       free_label, free_low_conf;
  (* anyseq *) reg [7:0] free_confidence;
  assign label      = free_label;
  assign confidence = free_confidence;
  assign low_conf   = free_low_conf;

endmodule

`default_nettype wire
