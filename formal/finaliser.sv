// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_finaliser's run takes the same RUN clocks
// whatever came before. A start taken while idle gives `done` exactly RUN
// clocks later and in no other clock; `busy` is high exactly in the clocks
// between; a start while busy changes nothing. The sums and N are free in
// every clock, so the data cannot stretch or cut a run. `rst` is high in
// the first clock only: a reset later (the datapath's block reset) gives
// the same state, since every register that steers a run is reset and the
// others start free here (docs/VERIFICATION.md).
// formal/finaliser_contract.v is this, as a module the end-to-end proof
// (formal/top_latency.sby) reads in place of the real finaliser.
`default_nettype none
`include "predstereo_defs.vh"

module finaliser_check #(
    parameter [63:0]  SQUARER = "SERIAL",
    parameter integer TEXTURE = 0  // 1: with T_L and T_R's two divisions (SPEC section 8)
) (
    input wire        clk,
    input wire        start,
    // Any frame's totals (N, sums, dark counts, and E_L, E_R, Q with TEXTURE; packed as predstereo_frame_acc packs them).
    input wire [(3+TEXTURE)*24+(6+2*TEXTURE)*32-1:0] totals
);

  // Accepted start to done.
  localparam integer RUN = TEXTURE != 0 ? `PREDSTEREO_FINALISER_RUN_TEXTURE : `PREDSTEREO_FINALISER_RUN;

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first;

  wire        busy, done;
  wire [`PREDSTEREO_FEATURE_WIDTH-1:0] brightness_l, dark_share_l, brightness_r, dark_share_r, texture_l, texture_r;

  predstereo_finaliser #(
      .PIXEL_WIDTH(24),
      .SQUARER    (SQUARER),
      .ROM_FILE   ("rtl/init/product8x8.mem"),
      .TEXTURE    (TEXTURE)
  ) dut (
      .clk         (clk),
      .rst         (rst),
      .start       (start),
      .totals      (totals),
      .busy        (busy),
      .done        (done),
      .brightness_l(brightness_l),
      .dark_share_l(dark_share_l),
      .brightness_r(brightness_r),
      .dark_share_r(dark_share_r),
      .texture_l   (texture_l),
      .texture_r   (texture_r)
  );

  // Probes, connected by the .sby script. An idle finaliser has no
  // division in flight and none to report: true from reset, since a run
  // ends at its last division's quotient or later, and the induction
  // needs to be told (from an arbitrary state a stray quotient could land
  // in the next run).
  wire probe_running;                 // dut.running_q
  wire [1:0] probe_stepping, probe_lane_done;  // each divider lane's stepping_q and done_q
  always @* begin
    if (!first && !probe_running) assert (probe_stepping == 2'b00 && probe_lane_done == 2'b00);
  end

  // accepted[p]: a start was taken p + 1 clocks ago.
  reg [RUN-1:0] accepted = {RUN{1'b0}};
  always @(posedge clk) accepted <= rst ? {RUN{1'b0}} : {accepted[RUN-2:0], start && !busy};

  always @* begin
    if (!first) begin
      assert (done == accepted[RUN-1]);
      assert (busy == |accepted[RUN-2:0]);
    end
  end

endmodule

`default_nettype wire
