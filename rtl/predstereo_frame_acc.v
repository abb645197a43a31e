// Frame accumulators with a snapshot buffer (the "double buffer" of SPEC
// section 6), in two register stages so that each clock holds one carry
// chain:
//   count stage   the frame's raw running pixel count decides, line by
//                 line, whether the line is taken (N stays <= 2^PIXEL_WIDTH-1)
//   sum stage     taken lines add into the accumulators; a frame's last
//                 line leaves its totals there (frame_ready) and the
//                 following clock moves them to the snapshot the finaliser
//                 reads, while the accumulators already take the next frame
// If the finaliser is still busy with the frame before, the finished totals
// wait in the accumulators; the stream is held off upstream, so no line
// arrives meanwhile.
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

  // ---------------------------------------------------------- count stage
  // The raw count runs over every line of the frame, taken or not. A line
  // is taken while it keeps the count within range; the first one past it
  // sets the frame's overflow, and it stops counting (the flag is sticky).
  reg  [PIXEL_WIDTH:0] raw_q;
  reg                  raw_overflow_q;
  wire                 has_pixels = line_valid && (line_pixels != {COUNT_WIDTH{1'b0}});
  wire [PIXEL_WIDTH:0] raw_next   = raw_q + {{(PIXEL_WIDTH+1-COUNT_WIDTH){1'b0}}, line_pixels};
  wire                 too_many   = has_pixels && (raw_overflow_q || raw_next[PIXEL_WIDTH]);

  always @(posedge clk) begin
    if (rst) begin
      raw_q          <= {(PIXEL_WIDTH+1){1'b0}};
      raw_overflow_q <= 1'b0;
    end else if (line_valid) begin
      if (line_last) begin
        raw_q          <= {(PIXEL_WIDTH+1){1'b0}};
        raw_overflow_q <= 1'b0;
      end else begin
        if (!raw_overflow_q) raw_q <= raw_next;
        raw_overflow_q <= raw_overflow_q || too_many;
      end
    end
  end

  function [SUM_WIDTH-1:0] widen_sum(input [LINE_WIDTH-1:0] value);
    widen_sum = {{(SUM_WIDTH-LINE_WIDTH){1'b0}}, value};
  endfunction
  function [PIXEL_WIDTH-1:0] widen_count(input [COUNT_WIDTH-1:0] value);
    widen_count = {{(PIXEL_WIDTH-COUNT_WIDTH){1'b0}}, value};
  endfunction

  // The line in the accumulators' field layout (its constant-zero upper
  // bits cost no flops).
  wire [TOTAL_WIDTH-1:0] line_in = {
      widen_count(line_r_dark), widen_sum(line_r_blue), widen_sum(line_r_green), widen_sum(line_r_red),
      widen_count(line_l_dark), widen_sum(line_l_blue), widen_sum(line_l_green), widen_sum(line_l_red),
      widen_count(line_pixels)};

  reg                   taken_valid_q, taken_last_q, taken_proto_q, taken_overflow_q, taken_q;
  reg [TOTAL_WIDTH-1:0] line_word_q;
  always @(posedge clk) begin
    if (rst) begin
      taken_valid_q <= 1'b0;
      taken_q       <= 1'b0;
    end else begin
      taken_valid_q <= line_valid;
      taken_q       <= has_pixels && !too_many;
    end
  end
  always @(posedge clk) begin
    taken_last_q     <= line_last;
    taken_proto_q    <= line_proto_error;
    taken_overflow_q <= too_many;
    line_word_q      <= line_in;
  end

  // ------------------------------------------------------------ sum stage
  reg  [TOTAL_WIDTH-1:0] acc_q;
  reg  [TOTAL_WIDTH-1:0] snap_q;
  reg                    proto_q, overflow_q;
  reg                    snap_proto_q, snap_overflow_q;
  reg                    ready_q;   // acc_q holds a finished frame not yet handed over
  reg                    start_q;

  // free_q is the finaliser's state a clock late, and never optimistic: a
  // handover makes it 0 at once, and it turns 1 the clock after the
  // finaliser drops busy. It is a register because it gates all 264
  // accumulator bits; the late clock only delays a frame that waits.
  reg free_q;
  assign finaliser_free = free_q;
  assign handover       = ready_q && free_q;

  // The adders see registers only; what to keep is chosen after them, so
  // taken_q and ready_q (each gating all 264 accumulator bits) drive a
  // multiplexer rather than sit in front of a carry chain. A finished
  // frame is the base of nothing: the next frame's first line (at the
  // earliest in the handover clock) starts from zero.
  wire [TOTAL_WIDTH-1:0] sum_word;
  genvar f;
  generate
    for (f = 0; f < 9; f = f + 1) begin : g_field
      localparam integer LSB   = (f == 0) ? 0 :
                                 (f <= 4) ? PIXEL_WIDTH + (f - 1) * SUM_WIDTH :
                                            2 * PIXEL_WIDTH + (f - 2) * SUM_WIDTH;
      localparam integer WIDTH = (f == 0 || f == 4 || f == 8) ? PIXEL_WIDTH : SUM_WIDTH;
      // Field-wise: no field can carry into the next, N <= 2^PIXEL_WIDTH - 1.
      assign sum_word[LSB +: WIDTH] = acc_q[LSB +: WIDTH] + line_word_q[LSB +: WIDTH];
    end
  endgenerate

  reg [TOTAL_WIDTH-1:0] acc_next;
  always @(*) begin
    case ({ready_q, taken_q})
      2'b00:   acc_next = acc_q;
      2'b01:   acc_next = sum_word;
      2'b10:   acc_next = {TOTAL_WIDTH{1'b0}};
      default: acc_next = line_word_q;
    endcase
  end

  // A waiting frame holds (no line arrives then); otherwise every clock
  // takes the next state.
  wire hold = ready_q && !finaliser_free;

  always @(posedge clk) begin
    if (rst) begin
      acc_q      <= {TOTAL_WIDTH{1'b0}};
      proto_q    <= 1'b0;
      overflow_q <= 1'b0;
      ready_q    <= 1'b0;
      start_q    <= 1'b0;
      free_q     <= 1'b1;  // the finaliser is idle after reset
    end else begin
      start_q <= handover;
      free_q  <= !finaliser_busy && !start_q && !handover;
      if (!hold) begin
        acc_q      <= acc_next;
        proto_q    <= (proto_q && !ready_q) || (taken_valid_q && taken_proto_q);
        overflow_q <= (overflow_q && !ready_q) || (taken_valid_q && taken_overflow_q);
        ready_q    <= taken_valid_q && taken_last_q;
      end
    end
  end

  always @(posedge clk) begin
    if (handover) begin
      snap_q          <= acc_q;
      snap_proto_q    <= proto_q;
      snap_overflow_q <= overflow_q;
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
