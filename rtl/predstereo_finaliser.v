// Frame finaliser: turns a frame's sums into the four features of SPEC
// section 3 with one shared divider, one squarer and one multiply-free MAC.
//
// Eight divisions run back to back: K_L, then the means of R, G, B of the
// left image, then the same for the right. Each mean goes to the squarer
// and the weighted square into the MAC while the divider already works on
// the next division, so the whole frame costs 8 divisions plus one squarer
// latency (FINALISE_CLOCKS below) whatever the frame size.
`default_nettype none

module predstereo_finaliser #(
    parameter integer PIXEL_WIDTH = 24,                         // width of N
    parameter         SQUARER     = "MUL",                      // "MUL" (default) or "LUT"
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
  reg  [19:0] brightness_l_q, dark_share_l_q, brightness_r_q, dark_share_r_q;

  wire        div_done;
  wire [QUOTIENT_WIDTH-1:0] div_quotient;
  wire        div_start = (start && !running_q) || (div_done && step_q != 3'd7);
  wire [2:0]  next_step = running_q ? step_q + 3'd1 : 3'd0;

  // A frame of rejected lines only has N = 0: every feature is then 0.
  wire        no_pixels = (pixels == {PIXEL_WIDTH{1'b0}});
  wire [QUOTIENT_WIDTH-1:0] result = no_pixels ? {QUOTIENT_WIDTH{1'b0}} : div_quotient;

  reg [PIXEL_WIDTH+7:0] sum_sel;
  reg [PIXEL_WIDTH-1:0] dark_sel;
  always @(*) begin
    case (next_step)
      3'd1:    sum_sel = sum_l_red;
      3'd2:    sum_sel = sum_l_green;
      3'd3:    sum_sel = sum_l_blue;
      3'd5:    sum_sel = sum_r_red;
      3'd6:    sum_sel = sum_r_green;
      default: sum_sel = sum_r_blue;
    endcase
    dark_sel = next_step[2] ? dark_r : dark_l;
  end

  // m = S * 2^8 / N and K = D * 2^19 / N, both padded to the divider's width.
  wire [DIVIDEND_WIDTH-1:0] mean_dividend = {4'd0, sum_sel, 8'd0};
  wire [DIVIDEND_WIDTH-1:0] dark_dividend = {1'b0, dark_sel, 19'd0};
  wire [DIVIDEND_WIDTH-1:0] dividend = (next_step[1:0] == 2'd0) ? dark_dividend : mean_dividend;

  predstereo_divider #(
      .DIVISOR_WIDTH (PIXEL_WIDTH),
      .QUOTIENT_WIDTH(QUOTIENT_WIDTH)
  ) u_divider (
      .clk     (clk),
      .rst     (rst),
      .start   (div_start),
      .dividend(dividend),
      .divisor (pixels),
      .done    (div_done),
      .quotient(div_quotient)
  );

  // Means are below 2^16 (S <= 255 N), so the squarer takes the low bits.
  wire        sq_done;
  wire [31:0] sq_square;
  reg  [2:0]  sq_step_q;   // which mean the squarer holds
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

  wire [39:0] weighted;
  predstereo_weight u_weight (
      .channel (sq_step_q[1:0] - 2'd1),
      .square  (sq_square),
      .weighted(weighted)
  );

  reg  [39:0] mac_q;
  wire [39:0] mac_sum = mac_q + weighted;

  always @(posedge clk) begin
    if (rst) begin
      running_q <= 1'b0;
      step_q    <= 3'd0;
      done_q    <= 1'b0;
      mac_q     <= 40'd0;
    end else begin
      done_q <= 1'b0;
      if (div_start) step_q <= next_step;
      if (start && !running_q) begin
        running_q <= 1'b1;
        mac_q     <= 40'd0;
      end
      if (sq_done) begin
        mac_q <= (sq_step_q[1:0] == 2'd3) ? 40'd0 : mac_sum;
        if (sq_step_q == 3'd7) begin
          running_q <= 1'b0;
          done_q    <= 1'b1;
        end
      end
    end
  end

  always @(posedge clk) begin
    if (sq_start) sq_step_q <= step_q;
    if (div_done && step_q == 3'd0) dark_share_l_q <= result;
    if (div_done && step_q == 3'd4) dark_share_r_q <= result;
    if (sq_done && sq_step_q == 3'd3) brightness_l_q <= mac_sum[39:20];
    if (sq_done && sq_step_q == 3'd7) brightness_r_q <= mac_sum[39:20];
  end

  assign busy         = running_q;
  assign done         = done_q;
  assign brightness_l = brightness_l_q;
  assign dark_share_l = dark_share_l_q;
  assign brightness_r = brightness_r_q;
  assign dark_share_r = dark_share_r_q;

endmodule

`default_nettype wire
