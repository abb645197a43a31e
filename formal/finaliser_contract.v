// SPDX-License-Identifier: Apache-2.0
// The contract that formal/finaliser.sby proves of predstereo_finaliser,
// as a module with its ports: a start taken while idle gives `done`
// exactly RUN clocks later and nowhere else, busy high in between, and a
// start while busy is ignored. The features are free in every clock. The
// end-to-end latency proof (formal/top_latency.sby) reads this in place of
// the real finaliser, whose 800 flops of arithmetic would otherwise be
// unrolled 500 times; the substitution is sound because the proof of the
// real one shows it meets this contract from any state.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_finaliser #(
    parameter integer PIXEL_WIDTH = 24,                        // as the real module's
    parameter [63:0]  SQUARER     = "SERIAL",                  // as the real module's (no effect on the run length)
    parameter         ROM_FILE    = "rtl/init/product8x8.mem", // as the real module's (unused)
    parameter integer TEXTURE     = 0                          // as the real module's: it sets the run
) (
    input  wire                     clk,
    input  wire                     rst,
    input  wire                     start,
    /* verilator lint_off UNUSEDSIGNAL */
    input  wire [(3+TEXTURE)*PIXEL_WIDTH+(6+2*TEXTURE)*(PIXEL_WIDTH+8)-1:0] totals,
    /* verilator lint_on UNUSEDSIGNAL */
    output wire                     busy,
    output wire                     done,
    output wire [19:0]              brightness_l,
    output wire [19:0]              dark_share_l,
    output wire [19:0]              brightness_r,
    output wire [19:0]              dark_share_r,
    output wire [19:0]              texture_l,
    output wire [19:0]              texture_r
);

  // Accepted start to done, as formal/finaliser.sby proves (tasks serial and texture).
  localparam integer RUN = TEXTURE != 0 ? `PREDSTEREO_FINALISER_RUN_TEXTURE : `PREDSTEREO_FINALISER_RUN;

  // clocks_q: clocks since the run's start, 0 while idle.
  reg [8:0] clocks_q;
  always @(posedge clk) begin
    if (rst)                        clocks_q <= 9'd0;
    else if (clocks_q == RUN[8:0])  clocks_q <= (start ? 9'd1 : 9'd0);
    else if (clocks_q != 9'd0)      clocks_q <= clocks_q + 9'd1;
    else if (start)                 clocks_q <= 9'd1;
  end

  // After a reset the counter never passes RUN (an induction needs to be
  // told; before the first reset it holds anything).
  reg reset_seen = 1'b0;
  always @(posedge clk) if (rst) reset_seen <= 1'b1;
  always @* if (reset_seen) assert (clocks_q <= RUN[8:0]);

  assign busy = (clocks_q != 9'd0) && (clocks_q != RUN[8:0]);
  assign done = (clocks_q == RUN[8:0]);

  (* anyseq *) reg [19:0] free_brightness_l, free_dark_share_l, free_brightness_r, free_dark_share_r, free_texture_l, free_texture_r;
  assign texture_l    = free_texture_l;
  assign texture_r    = free_texture_r;
  assign brightness_l = free_brightness_l;
  assign dark_share_l = free_dark_share_l;
  assign brightness_r = free_brightness_r;
  assign dark_share_r = free_dark_share_r;

endmodule

`default_nettype wire
