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
//
// TEXTURE = 1 adds SPEC section 8's T_L and T_R as divisions 8 and 9,
// E * 2^12 / Q on the same divider, with Q as their divisor: they end
// 2 START_GAP clocks after the last mean's division, later than its
// squarer and weighting, so T_R's quotient ends the run.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_finaliser #(
    parameter integer PIXEL_WIDTH = 24,                         // width of N
    parameter [63:0]  SQUARER     = "SERIAL",                   // "SERIAL" (default), "MUL" or "LUT"
    parameter         ROM_FILE    = "rtl/init/product8x8.mem",  // product table for "LUT"
    parameter integer TEXTURE     = 0                           // 1: also T_L and T_R (SPEC section 8)
) (
    input  wire                     clk,
    input  wire                     rst,
    input  wire                     start,
    // A frame's totals as predstereo_frame_acc packs them, low to high: N,
    // the left image's red, green, blue sums and dark count, the right's;
    // with TEXTURE, then E_L, E_R and Q.
    input  wire [(3+TEXTURE)*PIXEL_WIDTH+(6+2*TEXTURE)*(PIXEL_WIDTH+8)-1:0] totals,
    output wire                     busy,
    output wire                     done,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] brightness_l,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] dark_share_l,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] brightness_r,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] dark_share_r,
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] texture_l,      // TEXTURE = 1; else 0
    output wire [`PREDSTEREO_FEATURE_WIDTH-1:0] texture_r
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (TEXTURE < 0 || TEXTURE > 1) begin : g_bad_texture
      predstereo_parameter_error_TEXTURE_must_be_0_or_1 u_error ();
    end
  endgenerate

  localparam integer SUM_WIDTH   = PIXEL_WIDTH + 8;
  localparam integer PAPER_WIDTH = 3 * PIXEL_WIDTH + 6 * SUM_WIDTH;
  wire [PIXEL_WIDTH-1:0] pixels, dark_l, dark_r;
  wire [SUM_WIDTH-1:0]   sum_l_red, sum_l_green, sum_l_blue, sum_r_red, sum_r_green, sum_r_blue;
  assign {dark_r, sum_r_blue, sum_r_green, sum_r_red, dark_l, sum_l_blue, sum_l_green, sum_l_red, pixels} = totals[PAPER_WIDTH-1:0];

  localparam integer QUOTIENT_WIDTH = `PREDSTEREO_FEATURE_WIDTH;
  localparam integer DIVIDEND_WIDTH = PIXEL_WIDTH + QUOTIENT_WIDTH;
  localparam integer DIVISIONS      = 8 + 2 * TEXTURE;
  localparam integer LAST_DIVISION  = DIVISIONS - 1;
  localparam integer STEP_BITS      = 3 + TEXTURE;  // step_q: the paper's 8 divisions fit 3 bits

  reg        running_q;
  // Division whose quotient comes next: 0-7 bit 2 the image (0 left) and
  // bits 1:0 0 = K, 1..3 = R, G, B; with TEXTURE, 8 and 9 T_L and T_R.
  reg  [STEP_BITS-1:0] step_q;
  wire texture_step;  // step_q is T_L's or T_R's division
  localparam [STEP_BITS-1:0] STEP_DARK_L = 0;  // K_L's division
  localparam [STEP_BITS-1:0] STEP_DARK_R = 4;  // K_R's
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
  wire        more_divisions;  // next_division_q has not reached DIVISIONS
  wire        issue_more = running_q && (gap_q == 5'd1) && more_divisions;

  // A frame of rejected lines only has N = 0: every feature is then 0.
  // Each quotient is registered with what it is for before it moves on:
  // the lane multiplexer, the N = 0 test and the step decode in front of
  // the squarer's and the features' clock enables did not fit a clock.
  // With TEXTURE, a frame whose counted lines hold one pixel each has
  // Q = 0 and T = 0 (no_pairs, the same two steps).
  wire                      no_pairs;
  wire                      run_finished;  // the run's last result is in its register next clock
  reg  [QUOTIENT_WIDTH-1:0] result_q;
  reg  [2:0]                result_step_q;  // the division result_q is from (0-7)
  reg                       to_squarer_q, to_dark_l_q, to_dark_r_q, to_texture_l_q, to_texture_r_q;
  always @(posedge clk) begin
    result_q      <= (no_pixels_q || (texture_step && no_pairs)) ? {QUOTIENT_WIDTH{1'b0}} : div_quotient;
    result_step_q <= step_q[2:0];
    if (rst) begin
      to_squarer_q   <= 1'b0;
      to_dark_l_q    <= 1'b0;
      to_dark_r_q    <= 1'b0;
      to_texture_l_q <= 1'b0;
      to_texture_r_q <= 1'b0;
    end else begin
      to_squarer_q   <= div_done && !texture_step && (step_q[1:0] != 2'd0);
      to_dark_l_q    <= div_done && (step_q == STEP_DARK_L);
      to_dark_r_q    <= div_done && (step_q == STEP_DARK_R);
      to_texture_l_q <= div_done && texture_step && !step_q[0];
      to_texture_r_q <= div_done && texture_step && step_q[0];
    end
  end

  // The next division's dividend is built a division ahead, in registers,
  // so that a start costs no logic: division 0 while idle, k + 1 from k's
  // start (the divider samples it in its start clock). upcoming_q is that
  // division, one-hot, so the choice is an AND-OR of eight sources instead
  // of an increment and a mux; its two LUT levels, after the 44-way
  // fan-out of each upcoming_q bit, take a register each (pairs_q, then
  // dividend_q): starts are 21 clocks apart, so the choice can take two.
  reg [DIVISIONS-1:0] upcoming_q;
  localparam integer PAD_MEAN = DIVIDEND_WIDTH - (PIXEL_WIDTH + 8) - 8;
  localparam integer PAD_DARK = DIVIDEND_WIDTH - PIXEL_WIDTH - 19;
  function [DIVIDEND_WIDTH-1:0] mean_dividend(input [PIXEL_WIDTH+7:0] sum, input pick);
    mean_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_MEAN{1'b0}}, sum, 8'd0};    // S * 2^8
  endfunction
  function [DIVIDEND_WIDTH-1:0] dark_dividend(input [PIXEL_WIDTH-1:0] dark, input pick);
    dark_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_DARK{1'b0}}, dark, 19'd0};  // D * 2^19
  endfunction

  // Each further source of the dividend is one more pair of the AND-OR.
  localparam integer PAIRS = 4 + TEXTURE;
  wire [PAIRS*DIVIDEND_WIDTH-1:0] pairs;
  reg  [PAIRS*DIVIDEND_WIDTH-1:0] pairs_q;
  reg  [DIVIDEND_WIDTH-1:0]       dividend_q;
  wire [PIXEL_WIDTH-1:0]          divisor;
  assign pairs[4*DIVIDEND_WIDTH-1:0] = {dark_dividend(dark_r, upcoming_q[4]) | mean_dividend(sum_r_red, upcoming_q[5]),
                                        mean_dividend(sum_r_green, upcoming_q[6]) | mean_dividend(sum_r_blue, upcoming_q[7]),
                                        dark_dividend(dark_l, upcoming_q[0]) | mean_dividend(sum_l_red, upcoming_q[1]),
                                        mean_dividend(sum_l_green, upcoming_q[2]) | mean_dividend(sum_l_blue, upcoming_q[3])};
  reg  [DIVIDEND_WIDTH-1:0]       pairs_or;
  integer k;
  always @(*) begin
    pairs_or = {DIVIDEND_WIDTH{1'b0}};
    for (k = 0; k < PAIRS; k = k + 1) pairs_or = pairs_or | pairs_q[k*DIVIDEND_WIDTH +: DIVIDEND_WIDTH];
  end
  always @(posedge clk) begin
    pairs_q    <= pairs;
    dividend_q <= pairs_or;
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
      .divisor        (divisor),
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

  // ------------------------------------------------------------ texture
  generate
    if (TEXTURE != 0) begin : g_texture
      localparam integer TEXTURE_FRACTION_BITS = 12;  // T in 8.12 fixed point (SPEC section 8)
      localparam integer PAD_TEXTURE = DIVIDEND_WIDTH - SUM_WIDTH - TEXTURE_FRACTION_BITS;
      if (PAD_TEXTURE < 0) begin : g_bad_quotient
        // E * 2^12 must fit the dividend: T's 8.12 needs a 20-bit quotient.
        predstereo_parameter_error_FEATURE_WIDTH_too_narrow_for_T u_error ();
      end
      wire [SUM_WIDTH-1:0]   steps_l, steps_r;
      wire [PIXEL_WIDTH-1:0] pair_count;
      assign {pair_count, steps_r, steps_l} = totals[PAPER_WIDTH +: PIXEL_WIDTH + 2*SUM_WIDTH];
      // E * 2^12 < Q * 2^20 (a step is at most 255), so the divider's precondition holds.
      function [DIVIDEND_WIDTH-1:0] texture_dividend(input [SUM_WIDTH-1:0] steps, input pick);
        texture_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_TEXTURE{1'b0}}, steps, {TEXTURE_FRACTION_BITS{1'b0}}};
      endfunction
      assign pairs[4*DIVIDEND_WIDTH +: DIVIDEND_WIDTH] = texture_dividend(steps_l, upcoming_q[8]) |
                                                         texture_dividend(steps_r, upcoming_q[9]);
      // The divisor is N, or Q for T's two divisions, chosen a division
      // ahead like the dividend.
      reg [PIXEL_WIDTH-1:0] divisor_q;
      always @(posedge clk) divisor_q <= (upcoming_q[8] || upcoming_q[9]) ? pair_count : pixels;
      assign divisor = divisor_q;
      // Q = 0 in two register steps, as N = 0.
      wire [4*GROUPS-1:0] pairs_padded = {{(4*GROUPS-PIXEL_WIDTH){1'b0}}, pair_count};
      reg  [GROUPS-1:0]   pairs_nonzero_q;
      reg                 no_pairs_q;
      integer h;
      always @(posedge clk) begin
        for (h = 0; h < GROUPS; h = h + 1) pairs_nonzero_q[h] <= |pairs_padded[4*h +: 4];
        no_pairs_q <= ~|pairs_nonzero_q;
      end
      assign no_pairs       = no_pairs_q;
      assign texture_step   = step_q[STEP_BITS-1];
      assign more_divisions = (next_division_q != DIVISIONS[3:0]);
      reg [QUOTIENT_WIDTH-1:0] texture_l_q, texture_r_q;
      always @(posedge clk) begin
        if (to_texture_l_q) texture_l_q <= result_q;
        if (to_texture_r_q) texture_r_q <= result_q;
      end
      // T_R's division starts 2 START_GAP clocks after the last mean's, and
      // its quotient comes after that mean's squarer and weighting are done.
      assign run_finished = to_texture_r_q;
      assign texture_l    = texture_l_q;
      assign texture_r    = texture_r_q;
    end else begin : g_paper
      assign divisor      = pixels;
      assign no_pairs       = 1'b0;
      assign texture_step   = 1'b0;
      assign more_divisions = !next_division_q[3];
      assign run_finished = wt_done && (wt_step_q == 3'd7);
      assign texture_l    = {QUOTIENT_WIDTH{1'b0}};
      assign texture_r    = {QUOTIENT_WIDTH{1'b0}};
      // Only T's divisions would read these.
      /* verilator lint_off UNUSEDSIGNAL */
      wire unused_texture = to_texture_l_q ^ to_texture_r_q;
      /* verilator lint_on UNUSEDSIGNAL */
    end
  endgenerate

  always @(posedge clk) begin
    if (rst) begin
      running_q       <= 1'b0;
      armed_q         <= 1'b0;
      div_start_q     <= 2'b00;
      next_division_q <= 4'd0;
      gap_q           <= 5'd0;
      step_q          <= {STEP_BITS{1'b0}};
      done_q          <= 1'b0;
      upcoming_q      <= {{(DIVISIONS-1){1'b0}}, 1'b1};
    end else begin
      done_q      <= 1'b0;
      armed_q     <= arm;
      // Division next_division_q goes to lane next_division_q[0].
      div_start_q <= {issue_more && next_division_q[0], armed_q || (issue_more && !next_division_q[0])};
      if (div_start_q != 2'b00) begin
        gap_q           <= START_GAP[4:0] - 5'd1;
        next_division_q <= next_division_q + 4'd1;
        upcoming_q      <= {upcoming_q[DIVISIONS-2:0], upcoming_q[DIVISIONS-1]};  // after the last comes 0, as when idle
      end else if (gap_q != 5'd0) begin
        gap_q <= gap_q - 5'd1;
      end
      if (arm) running_q <= 1'b1;
      // The counters restart from armed_q, a register, rather than from
      // arm, two LUT levels after frame_acc's start: their first use is
      // a start later (next_division_q) or a division later (step_q).
      if (armed_q) begin
        step_q          <= {STEP_BITS{1'b0}};
        next_division_q <= 4'd0;
      end else if (div_done && step_q != LAST_DIVISION[STEP_BITS-1:0]) begin  // no division is in flight when a frame arms
        step_q <= step_q + {{(STEP_BITS-1){1'b0}}, 1'b1};
      end
      if (run_finished) begin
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
