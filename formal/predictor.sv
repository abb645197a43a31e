// Formal check: predstereo_predictor's control. For any start pattern its
// contract allows (no start while busy, none in reset), `valid` is high in
// exactly the clocks 20 after a start, so each start gives one result and
// nothing else gives any; `busy` is high exactly while a start is under
// way. `rst` is high in the first clock only. The tree, the banks and the
// features are free: valid and busy do not depend on them, and the proof
// shows it. With the top's valid_q <= pred_valid and the datapath giving
// one feat_valid per frame (tb/datapath), this is result_valid once per
// frame taken.
`default_nettype none

module predictor_check (
    input wire         clk,
    input wire         start,
    input wire [79:0]  features,
    input wire [712:0] sel_nodes,
    input wire [31:0]  sel_leaves,
    input wire [712:0] conf_nodes,
    input wire [255:0] conf_leaves,
    input wire [7:0]   conf_min
);

  localparam integer LATENCY = 20;  // start to valid (rtl/predstereo_predictor.v)

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;

  wire       busy, valid, label, low_conf;
  wire [7:0] confidence;

  predstereo_predictor dut (
      .clk        (clk),
      .rst        (first),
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
  always @(posedge clk) started <= {started[LATENCY-2:0], start && !first};

  always @* begin
    assume (!(start && (first || busy)));
    if (!first) begin
      assert (valid == started[LATENCY-1]);
      assert (busy == |started[LATENCY-2:0]);
    end
  end

endmodule

`default_nettype wire
