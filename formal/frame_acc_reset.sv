// SPDX-License-Identifier: Apache-2.0
// Formal check: nothing of a frame cut by a reset reaches a later frame.
// predstereo_frame_acc with `rst` high in the first clock and free after
// it, any lines: every snapshot the finaliser is started on holds exactly
// the sums of the lines whose sums arrived after the last reset, up to and
// including the frame's last line. N, left red and left green are checked:
// the three fields that each of the three skip copies gates first.
// The line source keeps the module's input contract: line_has_pixels is
// line_valid with pixels, a line has at most 21 pixels, and no line comes
// while a finished frame waits for its handover (the datapath holds the
// stream off then); the finaliser is never busy, so each frame is handed
// over as soon as it is complete. Narrow widths keep the solver quick: the
// reset logic does not depend on them. PIXEL_WIDTH 6 with at most two
// pixels a line keeps every frame of the bound below the overflow, which
// the benches cover; a line's channel sums are 4 bits (LINE_WIDTH 4).
`default_nettype none

module frame_acc_reset_check #(
    parameter integer CLEARING   = 0,  // the module's forms: staged (speed profile) or clearing (area profile)
    parameter integer SUMS_LATENCY = 0,  // clocks from a line's side band to its sums
    parameter integer PIXEL_WIDTH = 6,  // N's width
    parameter integer LINE_WIDTH  = 4,  // a line's channel sum
    parameter integer COUNT_WIDTH = 5   // a line's pixel count (the module's contract: up to 21)
) (
    input wire        clk,
    input wire        rst_in,
    input wire        line_valid,
    input wire        line_last,
    input wire        line_proto_error,
    input wire [COUNT_WIDTH-1:0] line_pixels,
    input wire [LINE_WIDTH-1:0]  line_l_red,
    input wire [LINE_WIDTH-1:0]  line_l_green,
    input wire [LINE_WIDTH-1:0]  line_l_blue,
    input wire [COUNT_WIDTH-1:0] line_l_dark,
    input wire [LINE_WIDTH-1:0]  line_r_red,
    input wire [LINE_WIDTH-1:0]  line_r_green,
    input wire [LINE_WIDTH-1:0]  line_r_blue,
    input wire [COUNT_WIDTH-1:0] line_r_dark
);

  localparam integer SUM_WIDTH = PIXEL_WIDTH + 8;
  localparam integer MAX_LINE_PIXELS = 2;

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first || rst_in;
  wire line_has_pixels = line_valid && (line_pixels != {COUNT_WIDTH{1'b0}});

  wire                   finaliser_start, handover, finaliser_free, finaliser_free_next, snap_proto_error, snap_overflow;
  wire [3*PIXEL_WIDTH+6*SUM_WIDTH-1:0] snap_totals;
  wire [PIXEL_WIDTH-1:0] snap_pixels  = snap_totals[0 +: PIXEL_WIDTH];
  wire [SUM_WIDTH-1:0]   snap_l_red   = snap_totals[PIXEL_WIDTH +: SUM_WIDTH];
  wire [SUM_WIDTH-1:0]   snap_l_green = snap_totals[PIXEL_WIDTH + SUM_WIDTH +: SUM_WIDTH];

  predstereo_frame_acc #(
      .PIXEL_WIDTH(PIXEL_WIDTH),
      .LINE_WIDTH (LINE_WIDTH),
      .COUNT_WIDTH(COUNT_WIDTH),
      .CLEARING   (CLEARING),
      .SUMS_LATENCY(SUMS_LATENCY)
  ) dut (
      .clk                (clk),
      .rst                (rst),
      .line_valid         (line_valid),
      .line_has_pixels    (line_has_pixels),
      .line_last          (line_last),
      .line_proto_error   (line_proto_error),
      .line_pixels        (line_pixels),
      .line_l_red         (line_l_red),
      .line_l_green       (line_l_green),
      .line_l_blue        (line_l_blue),
      .line_l_dark        (line_l_dark),
      .line_r_red         (line_r_red),
      .line_r_green       (line_r_green),
      .line_r_blue        (line_r_blue),
      .line_r_dark        (line_r_dark),
      .finaliser_busy     (1'b0),
      .finaliser_free     (finaliser_free),
      .finaliser_free_next(finaliser_free_next),
      .handover           (handover),
      .finaliser_start    (finaliser_start),
      .snap_totals        (snap_totals),
      .snap_proto_error   (snap_proto_error),
      .snap_overflow      (snap_overflow)
  );

  // The source's side of the contract: a finished frame is handed over
  // before the next line comes.
  reg waiting_q = 1'b0;  // a frame's last line came and its snapshot has not started yet
  always @(posedge clk) begin
    if (rst)                                waiting_q <= 1'b0;
    else if (line_valid && line_last)       waiting_q <= 1'b1;
    else if (finaliser_start)               waiting_q <= 1'b0;
  end
  always @* begin
    assume (line_pixels <= MAX_LINE_PIXELS);
    if (waiting_q) assume (!line_valid);
  end

  // The side band lined up with the sums, as the module lines it up: a
  // reset in between drops the line.
  wire       side_valid, side_has, side_last;
  wire [COUNT_WIDTH-1:0] side_pixels;
  generate
    if (SUMS_LATENCY > 0) begin : g_later
      reg [SUMS_LATENCY-1:0] valid_q = {SUMS_LATENCY{1'b0}}, has_q = {SUMS_LATENCY{1'b0}}, last_q = {SUMS_LATENCY{1'b0}};
      reg [SUMS_LATENCY*COUNT_WIDTH-1:0] pixels_q = {SUMS_LATENCY*COUNT_WIDTH{1'b0}};
      integer stage;
      always @(posedge clk) begin
        valid_q[0]                <= !rst && line_valid;
        has_q[0]                  <= !rst && line_has_pixels;
        last_q[0]                 <= line_last;
        pixels_q[0 +: COUNT_WIDTH] <= line_pixels;
        for (stage = 1; stage < SUMS_LATENCY; stage = stage + 1) begin
          valid_q[stage]                          <= !rst && valid_q[stage-1];
          has_q[stage]                            <= !rst && has_q[stage-1];
          last_q[stage]                           <= last_q[stage-1];
          pixels_q[stage*COUNT_WIDTH +: COUNT_WIDTH] <= pixels_q[(stage-1)*COUNT_WIDTH +: COUNT_WIDTH];
        end
      end
      assign {side_valid, side_has, side_last} = {valid_q[SUMS_LATENCY-1], has_q[SUMS_LATENCY-1], last_q[SUMS_LATENCY-1]};
      assign side_pixels = pixels_q[(SUMS_LATENCY-1)*COUNT_WIDTH +: COUNT_WIDTH];
    end else begin : g_aligned
      assign {side_valid, side_has, side_last, side_pixels} = {line_valid, line_has_pixels, line_last, line_pixels};
    end
  endgenerate

  // The reference: the sums of the lines since the last reset or frame end.
  reg [PIXEL_WIDTH-1:0] ref_n = 0, exp_n = 0;
  reg [SUM_WIDTH-1:0]   ref_red = 0, ref_green = 0, exp_red = 0, exp_green = 0;
  reg                   owed_q = 1'b0;  // a frame's expected sums wait for its snapshot
  wire [PIXEL_WIDTH-1:0] add_n     = side_has ? {{(PIXEL_WIDTH-COUNT_WIDTH){1'b0}}, side_pixels} : {PIXEL_WIDTH{1'b0}};
  wire [SUM_WIDTH-1:0]   add_red   = side_has ? {{(SUM_WIDTH-LINE_WIDTH){1'b0}}, line_l_red} : {SUM_WIDTH{1'b0}};
  wire [SUM_WIDTH-1:0]   add_green = side_has ? {{(SUM_WIDTH-LINE_WIDTH){1'b0}}, line_l_green} : {SUM_WIDTH{1'b0}};
  always @(posedge clk) begin
    if (rst) begin
      ref_n <= 0; ref_red <= 0; ref_green <= 0; owed_q <= 1'b0;
    end else begin
      if (finaliser_start) owed_q <= 1'b0;
      if (side_valid && side_last) begin
        exp_n <= ref_n + add_n; exp_red <= ref_red + add_red; exp_green <= ref_green + add_green;
        owed_q <= 1'b1;
        ref_n <= 0; ref_red <= 0; ref_green <= 0;
      end else if (side_valid) begin
        ref_n <= ref_n + add_n; ref_red <= ref_red + add_red; ref_green <= ref_green + add_green;
      end
    end
  end

  always @* begin
    if (!rst && finaliser_start) begin
      assert (owed_q);  // no snapshot without a frame taken after the reset
      assert (snap_pixels == exp_n);
      assert (snap_l_red == exp_red);
      assert (snap_l_green == exp_green);
    end
  end

endmodule

`default_nettype wire
