// SPDX-License-Identifier: Apache-2.0
// Frame finaliser: turns a frame's sums into the four features of SPEC
// section 3 with one shared divider, one squarer and one multiply-free MAC.
//
// Eight divisions start QUOTIENT_WIDTH + 1 clocks apart, on the divider's
// two lanes in turn: K_L, then the means of R, G, B of the left image,
// then the same for the right. Each mean goes to the squarer and the
// square into the bit-serial weighting while the divider already works on
// the next divisions, so the whole frame costs two launch clocks, 8
// division starts, one division, one squarer latency and one weighting
// whatever the frame size.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_finaliser #(
    parameter integer PIXEL_WIDTH = 24,                         // width of N
    parameter [63:0]  SQUARER     = "SERIAL",                   // "SERIAL" (default), "MUL" or "LUT"
    parameter         ROM_FILE    = "rtl/init/product8x8.mem"   // product table for "LUT"
) (
    input  wire                     clk,
    input  wire                     rst,
    input  wire                     start,
    // A frame's totals as predstereo_frame_acc packs them, low to high: N,
    // the left image's red, green, blue sums and dark count, the right's.
    input  wire [3*PIXEL_WIDTH+6*(PIXEL_WIDTH+8)-1:0] totals,
    output wire                     busy,
    output wire                     done,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] brightness_l,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] dark_share_l,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] brightness_r,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] dark_share_r
);

  localparam integer SUM_WIDTH = PIXEL_WIDTH + 8;
  wire [PIXEL_WIDTH-1:0] pixels, dark_l, dark_r;
  wire [SUM_WIDTH-1:0]   sum_l_red, sum_l_green, sum_l_blue, sum_r_red, sum_r_green, sum_r_blue;
  assign {dark_r, sum_r_blue, sum_r_green, sum_r_red, dark_l, sum_l_blue, sum_l_green, sum_l_red, pixels} = totals;

  localparam integer QUOTIENT_WIDTH = `PREDSTEREO_FEATURE_WIDTH;
  localparam integer DIVIDEND_WIDTH = PIXEL_WIDTH + QUOTIENT_WIDTH;

  reg        running_q;
  reg  [2:0] step_q;       // division whose quotient comes next: bit 2 image (0 left), bits 1:0 0 = K, 1..3 = R, G, B
  reg        done_q;
  reg        no_pixels_q;
  reg  [QUOTIENT_WIDTH-1:0] brightness_l_q, dark_share_l_q, brightness_r_q, dark_share_r_q;

  localparam integer START_GAP = QUOTIENT_WIDTH + 1;  // clocks from one division's start to the next

  wire        div_done;
  wire [QUOTIENT_WIDTH-1:0] div_quotient;
  // The divider samples a division's operands in its start clock, division
  // k on lane k mod 2: division 0 two clocks after `arm` (its dividend is
  // ready then), each further one START_GAP clocks after the one before.
  // div_start_q is that, computed a clock ahead (each bit steers ~110
  // flops in the divider).
  reg  [1:0]  div_start_q;
  reg         armed_q;                    // the clock after arm
  reg  [3:0]  next_division_q;            // divisions started in this run
  reg  [4:0]  gap_q;                      // clocks until the next start may be decided
  wire        arm        = start && !running_q;  // a frame starts the finaliser
  wire        issue_more = running_q && (gap_q == 5'd1) && !next_division_q[3];

  // A frame of rejected lines only has N = 0: every feature is then 0.
  // Each quotient is registered with what it is for before it moves on:
  // the lane multiplexer, the N = 0 test and the step decode in front of
  // the squarer's and the features' clock enables did not fit a clock.
  reg  [QUOTIENT_WIDTH-1:0] result_q;
  reg  [2:0]                result_step_q;  // the division result_q is from
  reg                       to_squarer_q, to_dark_l_q, to_dark_r_q;
  always @(posedge clk) begin
    result_q      <= no_pixels_q ? {QUOTIENT_WIDTH{1'b0}} : div_quotient;
    result_step_q <= step_q;
    if (rst) begin
      to_squarer_q <= 1'b0;
      to_dark_l_q  <= 1'b0;
      to_dark_r_q  <= 1'b0;
    end else begin
      to_squarer_q <= div_done && (step_q[1:0] != 2'd0);
      to_dark_l_q  <= div_done && (step_q == 3'd0);
      to_dark_r_q  <= div_done && (step_q == 3'd4);
    end
  end

  // The next division's dividend is built a division ahead, in registers,
  // so that a start costs no logic: division 0 while idle, k + 1 from k's
  // start (the divider samples it in its start clock). upcoming_q is that
  // division, one-hot, so the choice is an AND-OR of eight sources instead
  // of an increment and a mux; its two LUT levels, after the 44-way
  // fan-out of each upcoming_q bit, take a register each (pairs_q, then
  // dividend_q): starts are 21 clocks apart, so the choice can take two.
  reg [7:0] upcoming_q;
  localparam integer PAD_MEAN = DIVIDEND_WIDTH - (PIXEL_WIDTH + 8) - 8;
  localparam integer PAD_DARK = DIVIDEND_WIDTH - PIXEL_WIDTH - 19;
  function [DIVIDEND_WIDTH-1:0] mean_dividend(input [PIXEL_WIDTH+7:0] sum, input pick);
    mean_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_MEAN{1'b0}}, sum, 8'd0};    // S * 2^8
  endfunction
  function [DIVIDEND_WIDTH-1:0] dark_dividend(input [PIXEL_WIDTH-1:0] dark, input pick);
    dark_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_DARK{1'b0}}, dark, 19'd0};  // D * 2^19
  endfunction

  reg [4*DIVIDEND_WIDTH-1:0] pairs_q;
  reg [DIVIDEND_WIDTH-1:0]   dividend_q;
  always @(posedge clk) begin
    pairs_q    <= {dark_dividend(dark_r, upcoming_q[4]) | mean_dividend(sum_r_red, upcoming_q[5]),
                   mean_dividend(sum_r_green, upcoming_q[6]) | mean_dividend(sum_r_blue, upcoming_q[7]),
                   dark_dividend(dark_l, upcoming_q[0]) | mean_dividend(sum_l_red, upcoming_q[1]),
                   mean_dividend(sum_l_green, upcoming_q[2]) | mean_dividend(sum_l_blue, upcoming_q[3])};
    dividend_q <= pairs_q[0*DIVIDEND_WIDTH +: DIVIDEND_WIDTH] | pairs_q[1*DIVIDEND_WIDTH +: DIVIDEND_WIDTH] |
                  pairs_q[2*DIVIDEND_WIDTH +: DIVIDEND_WIDTH] | pairs_q[3*DIVIDEND_WIDTH +: DIVIDEND_WIDTH];
  end

  // N = 0 in two register steps (N holds for the whole run, and the first
  // quotient is 42 clocks away): a 24-bit zero test in one clock would be
  // built as a carry chain.
  localparam integer GROUPS = (PIXEL_WIDTH + 3) / 4;
  wire [4*GROUPS-1:0] pixels_padded = {{(4*GROUPS-PIXEL_WIDTH){1'b0}}, pixels};
  reg  [GROUPS-1:0]   nonzero_q;
  integer g;
  always @(posedge clk) begin
    for (g = 0; g < GROUPS; g = g + 1) nonzero_q[g] <= |pixels_padded[4*g +: 4];
    no_pixels_q <= ~|nonzero_q;
  end

  predstereo_divider #(
      .DIVISOR_WIDTH (PIXEL_WIDTH),
      .QUOTIENT_WIDTH(QUOTIENT_WIDTH)
  ) u_divider (
      .clk            (clk),
      .rst            (rst),
      .start          (div_start_q),
      .dividend       (dividend_q),
      .divisor        (pixels),
      .done           (div_done),
      .quotient       (div_quotient)
  );

  // Means are below 2^16 (S <= 255 N), so the squarer takes the low bits.
  wire        sq_done;
  wire [31:0] sq_square;
  reg  [2:0]  sq_step_q;   // which mean the squarer holds
  reg  [2:0]  wt_step_q;   // which square the weighting adds
  wire        sq_start = to_squarer_q;

  predstereo_squarer #(
      .SQUARER (SQUARER),
      .ROM_FILE(ROM_FILE)
  ) u_squarer (
      .clk    (clk),
      .rst    (rst),
      .start  (sq_start),
      .operand(result_q[15:0]),
      .done   (sq_done),
      .square (sq_square)
  );

  wire        wt_done;
  wire [QUOTIENT_WIDTH-1:0] weighted_scaled;  // B = floor(weighted sum / 2^20)
  predstereo_weight u_weight (
      .clk    (clk),
      .rst    (rst),
      .load   (sq_done),
      .restart(sq_step_q[1:0] == 2'd1),
      .channel(sq_step_q[1:0] - 2'd1),
      .square (sq_square),
      .done   (wt_done),
      .scaled (weighted_scaled)
  );

  always @(posedge clk) begin
    if (rst) begin
      running_q       <= 1'b0;
      armed_q         <= 1'b0;
      div_start_q     <= 2'b00;
      next_division_q <= 4'd0;
      gap_q           <= 5'd0;
      step_q          <= 3'd0;
      done_q          <= 1'b0;
      upcoming_q      <= 8'd1;
    end else begin
      done_q      <= 1'b0;
      armed_q     <= arm;
      // Division next_division_q goes to lane next_division_q[0].
      div_start_q <= {issue_more && next_division_q[0], armed_q || (issue_more && !next_division_q[0])};
      if (div_start_q != 2'b00) begin
        gap_q           <= START_GAP[4:0] - 5'd1;
        next_division_q <= next_division_q + 4'd1;
        upcoming_q      <= {upcoming_q[6:0], upcoming_q[7]};  // after division 7 comes 0, as when idle
      end else if (gap_q != 5'd0) begin
        gap_q <= gap_q - 5'd1;
      end
      if (arm) running_q <= 1'b1;
      // The counters restart from armed_q, a register, rather than from
      // arm, two LUT levels after frame_acc's start: their first use is
      // a start later (next_division_q) or a division later (step_q).
      if (armed_q) begin
        step_q          <= 3'd0;
        next_division_q <= 4'd0;
      end else if (div_done && step_q != 3'd7) begin  // no division is in flight when a frame arms
        step_q <= step_q + 3'd1;
      end
      if (wt_done && wt_step_q == 3'd7) begin
        running_q <= 1'b0;
        done_q    <= 1'b1;
      end
    end
  end

  always @(posedge clk) begin
    if (sq_start) sq_step_q <= result_step_q;
    if (sq_done)  wt_step_q <= sq_step_q;
    if (to_dark_l_q) dark_share_l_q <= result_q;
    if (to_dark_r_q) dark_share_r_q <= result_q;
    if (wt_done && wt_step_q == 3'd3) brightness_l_q <= weighted_scaled;
    if (wt_done && wt_step_q == 3'd7) brightness_r_q <= weighted_scaled;
  end

  assign busy         = running_q;
  assign done         = done_q;
  assign brightness_l = brightness_l_q;
  assign dark_share_l = dark_share_l_q;
  assign brightness_r = brightness_r_q;
  assign dark_share_r = dark_share_r_q;

endmodule

`default_nettype wire
