// Frame finaliser: turns a frame's sums into the four features of SPEC
// section 3 with one shared divider, one squarer and one multiply-free MAC.
//
// Eight divisions run back to back: K_L, then the means of R, G, B of the
// left image, then the same for the right. Each mean goes to the squarer
// and the square into the bit-serial weighting while the divider already
// works on the next division, so the whole frame costs one launch clock,
// 8 divisions, one squarer latency and one weighting whatever the frame
// size.
`default_nettype none

module predstereo_finaliser #(
    parameter integer PIXEL_WIDTH = 24,                         // width of N
    parameter         SQUARER     = "SERIAL",                   // "SERIAL" (default), "MUL" or "LUT"
    parameter         ROM_FILE    = "rtl/init/product8x8.mem"   // product table for "LUT"
) (
    input  wire                     clk,
    input  wire                     rst,
    input  wire                     start,
    input  wire [PIXEL_WIDTH-1:0]   pixels,
    input  wire [PIXEL_WIDTH+7:0]   sum_l_red,
    input  wire [PIXEL_WIDTH+7:0]   sum_l_green,
    input  wire [PIXEL_WIDTH+7:0]   sum_l_blue,
    input  wire [PIXEL_WIDTH-1:0]   dark_l,
    input  wire [PIXEL_WIDTH+7:0]   sum_r_red,
    input  wire [PIXEL_WIDTH+7:0]   sum_r_green,
    input  wire [PIXEL_WIDTH+7:0]   sum_r_blue,
    input  wire [PIXEL_WIDTH-1:0]   dark_r,
    output wire                     busy,
    output wire                     done,
    output wire [19:0]              brightness_l,
    output wire [19:0]              dark_share_l,
    output wire [19:0]              brightness_r,
    output wire [19:0]              dark_share_r
);

  localparam integer QUOTIENT_WIDTH = 20;
  localparam integer DIVIDEND_WIDTH = PIXEL_WIDTH + QUOTIENT_WIDTH;

  reg        running_q;
  reg  [2:0] step_q;       // division in flight: bit 2 image (0 left), bits 1:0 0 = K, 1..3 = R, G, B
  reg        done_q;
  reg        no_pixels_q;
  reg  [19:0] brightness_l_q, dark_share_l_q, brightness_r_q, dark_share_r_q;

  wire        div_done;
  wire [QUOTIENT_WIDTH-1:0] div_quotient;
  wire        div_last_step_next;
  // The divider samples a division's operands in its start clock: the
  // first in the clock after `arm` (its dividend is ready then), each
  // further one in the previous one's last step. div_start_q is that,
  // computed a clock ahead (it steers ~180 flops in the divider).
  reg         div_start_q;
  wire        arm = start && !running_q;  // a frame starts the finaliser

  // A frame of rejected lines only has N = 0: every feature is then 0.
  wire [QUOTIENT_WIDTH-1:0] result = no_pixels_q ? {QUOTIENT_WIDTH{1'b0}} : div_quotient;

  // The next division's dividend is built a division ahead, in a register,
  // so that a start costs no logic: division 0 while idle, k + 1 while k
  // runs (the divider samples it in its start clock). upcoming_q is that
  // division, one-hot, so the choice is an AND-OR of eight sources (two
  // LUT levels) instead of an increment and a mux.
  reg [7:0] upcoming_q;
  localparam integer PAD_MEAN = DIVIDEND_WIDTH - (PIXEL_WIDTH + 8) - 8;
  localparam integer PAD_DARK = DIVIDEND_WIDTH - PIXEL_WIDTH - 19;
  function [DIVIDEND_WIDTH-1:0] mean_dividend(input [PIXEL_WIDTH+7:0] sum, input pick);
    mean_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_MEAN{1'b0}}, sum, 8'd0};    // S * 2^8
  endfunction
  function [DIVIDEND_WIDTH-1:0] dark_dividend(input [PIXEL_WIDTH-1:0] dark, input pick);
    dark_dividend = {DIVIDEND_WIDTH{pick}} & {{PAD_DARK{1'b0}}, dark, 19'd0};  // D * 2^19
  endfunction

  reg [DIVIDEND_WIDTH-1:0] dividend_q;
  always @(posedge clk) begin
    dividend_q <= dark_dividend(dark_l, upcoming_q[0]) | mean_dividend(sum_l_red, upcoming_q[1]) |
                  mean_dividend(sum_l_green, upcoming_q[2]) | mean_dividend(sum_l_blue, upcoming_q[3]) |
                  dark_dividend(dark_r, upcoming_q[4]) | mean_dividend(sum_r_red, upcoming_q[5]) |
                  mean_dividend(sum_r_green, upcoming_q[6]) | mean_dividend(sum_r_blue, upcoming_q[7]);
  end

  // N = 0 in two register steps (N holds for the whole run, and the first
  // quotient is 21 clocks away): a 24-bit zero test in one clock would be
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
      .last_step_next (div_last_step_next),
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
  wire        sq_start = div_done && (step_q[1:0] != 2'd0);

  predstereo_squarer #(
      .MODE    (SQUARER),
      .ROM_FILE(ROM_FILE)
  ) u_squarer (
      .clk    (clk),
      .rst    (rst),
      .start  (sq_start),
      .operand(result[15:0]),
      .done   (sq_done),
      .square (sq_square)
  );

  wire        wt_done;
  // B = floor(sum / 2^20): the low 20 bits only feed carries inside the sum.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [39:0] weighted_sum;
  /* verilator lint_on UNUSEDSIGNAL */
  predstereo_weight u_weight (
      .clk    (clk),
      .rst    (rst),
      .load   (sq_done),
      .restart(sq_step_q[1:0] == 2'd1),
      .channel(sq_step_q[1:0] - 2'd1),
      .square (sq_square),
      .done   (wt_done),
      .sum    (weighted_sum)
  );

  always @(posedge clk) begin
    if (rst) begin
      running_q   <= 1'b0;
      div_start_q <= 1'b0;
      step_q      <= 3'd0;
      done_q      <= 1'b0;
      upcoming_q  <= 8'd1;
    end else begin
      done_q      <= 1'b0;
      div_start_q <= arm || (div_last_step_next && step_q != 3'd7);
      if (arm) begin
        running_q  <= 1'b1;
        step_q     <= 3'd0;
        upcoming_q <= 8'd2;
      end else if (div_done && step_q != 3'd7) begin  // no division is in flight when a frame arms
        step_q     <= step_q + 3'd1;
        upcoming_q <= {upcoming_q[6:0], upcoming_q[7]};  // after division 7 comes 0, as when idle
      end
      if (wt_done && wt_step_q == 3'd7) begin
        running_q <= 1'b0;
        done_q    <= 1'b1;
      end
    end
  end

  always @(posedge clk) begin
    if (sq_start) sq_step_q <= step_q;
    if (sq_done)  wt_step_q <= sq_step_q;
    if (div_done && step_q == 3'd0) dark_share_l_q <= result;
    if (div_done && step_q == 3'd4) dark_share_r_q <= result;
    if (wt_done && wt_step_q == 3'd3) brightness_l_q <= weighted_sum[39:20];
    if (wt_done && wt_step_q == 3'd7) brightness_r_q <= weighted_sum[39:20];
  end

  assign busy         = running_q;
  assign done         = done_q;
  assign brightness_l = brightness_l_q;
  assign dark_share_l = dark_share_l_q;
  assign brightness_r = brightness_r_q;
  assign dark_share_r = dark_share_r_q;

endmodule

`default_nettype wire
