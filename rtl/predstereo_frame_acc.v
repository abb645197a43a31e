// Frame accumulators with a snapshot buffer (the "double buffer" of SPEC
// section 6). Lines add into the accumulators; at the frame's last line the
// totals move to the snapshot that the finaliser reads, and the
// accumulators start the next frame on the following clock. If the
// finaliser is still busy with the frame before, the finished totals wait
// here (frame_waiting) and the stream is held off upstream.
`default_nettype none

module predstereo_frame_acc #(
    parameter integer PIXEL_WIDTH = 24,  // width of N; more pixels is an overflow
    parameter integer LINE_WIDTH  = 13,  // width of one line's channel sum
    parameter integer COUNT_WIDTH = 5    // width of one line's pixel and dark counts
) (
    input  wire                      clk,
    input  wire                      rst,
    // One decoded line per clock when line_valid.
    input  wire                      line_valid,
    input  wire                      line_last,
    input  wire                      line_proto_error,
    input  wire [COUNT_WIDTH-1:0]    line_pixels,       // 0 for a rejected line
    input  wire [LINE_WIDTH-1:0]     line_l_red,
    input  wire [LINE_WIDTH-1:0]     line_l_green,
    input  wire [LINE_WIDTH-1:0]     line_l_blue,
    input  wire [COUNT_WIDTH-1:0]    line_l_dark,
    input  wire [LINE_WIDTH-1:0]     line_r_red,
    input  wire [LINE_WIDTH-1:0]     line_r_green,
    input  wire [LINE_WIDTH-1:0]     line_r_blue,
    input  wire [COUNT_WIDTH-1:0]    line_r_dark,
    // Hand-over to the finaliser.
    input  wire                      finaliser_busy,
    output wire                      finaliser_free,
    output wire                      handover,
    output wire                      finaliser_start,
    output wire [PIXEL_WIDTH-1:0]    snap_pixels,
    output wire [PIXEL_WIDTH+7:0]    snap_l_red,
    output wire [PIXEL_WIDTH+7:0]    snap_l_green,
    output wire [PIXEL_WIDTH+7:0]    snap_l_blue,
    output wire [PIXEL_WIDTH-1:0]    snap_l_dark,
    output wire [PIXEL_WIDTH+7:0]    snap_r_red,
    output wire [PIXEL_WIDTH+7:0]    snap_r_green,
    output wire [PIXEL_WIDTH+7:0]    snap_r_blue,
    output wire [PIXEL_WIDTH-1:0]    snap_r_dark,
    output wire                      snap_proto_error,
    output wire                      snap_overflow
);

  localparam integer SUM_WIDTH = PIXEL_WIDTH + 8;
  // Field order of the packed accumulator word, low to high:
  // N, L red, L green, L blue, L dark, R red, R green, R blue, R dark.
  localparam integer TOTAL_WIDTH = 3 * PIXEL_WIDTH + 6 * SUM_WIDTH;

  reg  [TOTAL_WIDTH-1:0] acc_q;
  reg  [TOTAL_WIDTH-1:0] snap_q;
  reg                    proto_q, overflow_q;
  reg                    snap_proto_q, snap_overflow_q;
  reg                    waiting_q;
  reg                    start_q;

  wire [PIXEL_WIDTH-1:0] acc_pixels = acc_q[0 +: PIXEL_WIDTH];
  wire [PIXEL_WIDTH:0]   pixels_next = {1'b0, acc_pixels} + {{(PIXEL_WIDTH+1-COUNT_WIDTH){1'b0}}, line_pixels};

  // Once a frame has overflowed it takes no more pixels (the flag is sticky).
  wire has_pixels    = line_valid && (line_pixels != {COUNT_WIDTH{1'b0}}) && !overflow_q;
  wire line_overflow = has_pixels && pixels_next[PIXEL_WIDTH];
  wire accept        = has_pixels && !pixels_next[PIXEL_WIDTH];

  function [SUM_WIDTH-1:0] widen_sum(input [LINE_WIDTH-1:0] value);
    widen_sum = {{(SUM_WIDTH-LINE_WIDTH){1'b0}}, value};
  endfunction
  function [PIXEL_WIDTH-1:0] widen_count(input [COUNT_WIDTH-1:0] value);
    widen_count = {{(PIXEL_WIDTH-COUNT_WIDTH){1'b0}}, value};
  endfunction

  wire [TOTAL_WIDTH-1:0] line_word = {
      widen_count(line_r_dark), widen_sum(line_r_blue), widen_sum(line_r_green), widen_sum(line_r_red),
      widen_count(line_l_dark), widen_sum(line_l_blue), widen_sum(line_l_green), widen_sum(line_l_red),
      widen_count(line_pixels)};

  // Field-wise addition: no field can carry into the next, N <= 2^PIXEL_WIDTH - 1.
  wire [TOTAL_WIDTH-1:0] sum_word;
  genvar f;
  generate
    for (f = 0; f < 9; f = f + 1) begin : g_field
      localparam integer LSB   = (f == 0) ? 0 :
                                 (f <= 4) ? PIXEL_WIDTH + (f - 1) * SUM_WIDTH :
                                            2 * PIXEL_WIDTH + (f - 2) * SUM_WIDTH;
      localparam integer WIDTH = (f == 0 || f == 4 || f == 8) ? PIXEL_WIDTH : SUM_WIDTH;
      assign sum_word[LSB +: WIDTH] = acc_q[LSB +: WIDTH] + line_word[LSB +: WIDTH];
    end
  endgenerate

  wire [TOTAL_WIDTH-1:0] total       = accept ? sum_word : acc_q;
  wire                   total_proto = proto_q || (line_valid && line_proto_error);
  wire                   total_ovf   = overflow_q || line_overflow;

  assign finaliser_free = !finaliser_busy && !start_q;
  wire   frame_done     = (line_valid && line_last) || waiting_q;
  assign handover       = frame_done && finaliser_free;

  always @(posedge clk) begin
    if (rst) begin
      acc_q      <= {TOTAL_WIDTH{1'b0}};
      proto_q    <= 1'b0;
      overflow_q <= 1'b0;
      waiting_q  <= 1'b0;
      start_q    <= 1'b0;
    end else begin
      start_q <= handover;
      if (handover) begin
        acc_q      <= {TOTAL_WIDTH{1'b0}};
        proto_q    <= 1'b0;
        overflow_q <= 1'b0;
        waiting_q  <= 1'b0;
      end else if (line_valid) begin
        acc_q      <= total;
        proto_q    <= total_proto;
        overflow_q <= total_ovf;
        waiting_q  <= line_last;
      end
    end
  end

  // While waiting no line arrives, so `total` is then the waiting frame itself.
  always @(posedge clk) begin
    if (handover) begin
      snap_q          <= total;
      snap_proto_q    <= total_proto;
      snap_overflow_q <= total_ovf;
    end
  end

  assign finaliser_start  = start_q;
  assign snap_pixels      = snap_q[0 +: PIXEL_WIDTH];
  assign snap_l_red       = snap_q[PIXEL_WIDTH + 0*SUM_WIDTH +: SUM_WIDTH];
  assign snap_l_green     = snap_q[PIXEL_WIDTH + 1*SUM_WIDTH +: SUM_WIDTH];
  assign snap_l_blue      = snap_q[PIXEL_WIDTH + 2*SUM_WIDTH +: SUM_WIDTH];
  assign snap_l_dark      = snap_q[PIXEL_WIDTH + 3*SUM_WIDTH +: PIXEL_WIDTH];
  assign snap_r_red       = snap_q[2*PIXEL_WIDTH + 3*SUM_WIDTH +: SUM_WIDTH];
  assign snap_r_green     = snap_q[2*PIXEL_WIDTH + 4*SUM_WIDTH +: SUM_WIDTH];
  assign snap_r_blue      = snap_q[2*PIXEL_WIDTH + 5*SUM_WIDTH +: SUM_WIDTH];
  assign snap_r_dark      = snap_q[2*PIXEL_WIDTH + 6*SUM_WIDTH +: PIXEL_WIDTH];
  assign snap_proto_error = snap_proto_q;
  assign snap_overflow    = snap_overflow_q;

endmodule

`default_nettype wire
