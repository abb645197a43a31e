// SPDX-License-Identifier: Apache-2.0
// The ISP line interface (the paper's block 1, SPEC section 2): the stream
// of 128-byte beats in, one decoded line a clock out (the two images' pixel
// bytes, the slot masks, the valid-pixel count, the protocol-error flag),
// and the flow control that holds the stream off when no place is left for
// a finished frame.
//
// Flow control: two finished frames can be held downstream (in the
// pipeline or the accumulators, and in the snapshot); a third waits here.
// `pending_q` counts frames whose tlast has been taken and that the
// accumulators have not yet handed to the finaliser, and tready is
// (pending == 0) || (pending == 1 && finaliser free). tready is a register,
// computed a clock ahead from the next pending count and the next
// `finaliser_free`, so no logic lies between it and the upstream
// handshake; the handshake only chooses between two precomputed answers.
//
// STAGED = 1 (speed profile) registers the beat and the decoded line (the
// status checks take a clock of their own inside line_decode, the pixel
// bytes wait beside them); STAGED = 0 (area profile) decodes the beat as it
// is taken.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_line_interface #(
    parameter integer PIXELS_PER_LINE = 21,  // pixel slots per 64-byte line (SPEC 2)
    parameter integer MASK_COPIES     = 3,   // copies of each slot mask (one per channel)
    parameter integer STAGED          = 1    // 1: beat and line registers (speed profile); 0: none (area profile)
) (
    input  wire                                   clk,
    input  wire                                   rst,
    // Pixel stream (SPEC section 2)
    input  wire [`PREDSTEREO_BEAT_WIDTH-1:0]      s_axis_tdata,
    input  wire                                   s_axis_tvalid,
    output wire                                   s_axis_tready,
    input  wire                                   s_axis_tlast,
    // From the accumulators, for the flow control
    input  wire                                   handover,             // a finished frame moves into the snapshot
    input  wire                                   finaliser_free_next,  // the finaliser is free in the next clock
    // One decoded line per clock when line_valid
    output wire                                   line_valid,
    output wire                                   line_last,
    output wire [4:0]                             line_pixels,
    output wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_l,
    output wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_r,
    output wire                                   line_proto_error,
    output wire [3*PIXELS_PER_LINE*8-1:0]         line_left,   // R, G, B bytes of the left line's slots
    output wire [3*PIXELS_PER_LINE*8-1:0]         line_right,
    // For STATUS.busy: a frame is open, waiting, or on its way through here
    output wire                                   busy
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (PIXELS_PER_LINE != 21) begin : g_bad_0
      predstereo_parameter_error_PIXELS_PER_LINE_must_be_21 u_error ();
    end
    if (MASK_COPIES < 1) begin : g_bad_1
      predstereo_parameter_error_MASK_COPIES_must_be_at_least_1 u_error ();
    end
    if (STAGED < 0 || STAGED > 1) begin : g_bad_2
      predstereo_parameter_error_STAGED_must_be_0_or_1 u_error ();
    end
  endgenerate

  localparam integer LINE_BITS = 512;
  localparam integer DATA_BITS = 3 * PIXELS_PER_LINE * 8;

  // --------------------------------------------------------- flow control
  reg  [1:0] pending_q;     // frames whose tlast is in but not yet handed to the finaliser
  reg        frame_open_q;  // a frame has begun and its tlast is not yet in
  reg        tready_q;
  wire       beat_in       = s_axis_tvalid && tready_q;
  wire       last_in       = beat_in && s_axis_tlast;
  wire [1:0] pending_kept  = pending_q - {1'b0, handover};   // pending_next without a new tlast
  wire [1:0] pending_next  = pending_kept + {1'b0, last_in};
  wire       ready_if_none = (pending_kept == 2'd0) || (pending_kept == 2'd1 && finaliser_free_next);
  wire       ready_if_last = (pending_kept == 2'd3) || (pending_kept == 2'd0 && finaliser_free_next);
  assign s_axis_tready = tready_q;

  always @(posedge clk) begin
    if (rst) begin
      pending_q    <= 2'd0;
      tready_q     <= 1'b1;
      frame_open_q <= 1'b0;
    end else begin
      pending_q    <= pending_next;
      tready_q     <= last_in ? ready_if_last : ready_if_none;
      if (beat_in) frame_open_q <= !s_axis_tlast;
    end
  end

  // ---------------------------------------------------------------- beat
  // The data register takes every clock: beat_valid says whether it holds
  // a beat, and an enable would fan one handshake out to 1024 flops.
  wire [`PREDSTEREO_BEAT_WIDTH-1:0] beat_data;
  wire          beat_valid, beat_last;
  predstereo_delay #(
      .WIDTH(1024),
      .DEPTH(STAGED)
  ) u_beat_data (
      .clk     (clk),
      .rst     (1'b0),
      .in_bits (s_axis_tdata),
      .out_bits(beat_data)
  );
  predstereo_delay #(
      .WIDTH(2),
      .DEPTH(STAGED)
  ) u_beat_flags (
      .clk     (clk),
      .rst     (rst),
      .in_bits ({beat_in, s_axis_tlast}),
      .out_bits({beat_valid, beat_last})
  );

  // --------------------------------------------------------------- decode
  predstereo_line_decode #(
      .PIXELS_PER_LINE(PIXELS_PER_LINE),
      .MASK_COPIES    (MASK_COPIES),
      .REGISTERED     (STAGED)
  ) u_decode (
      .clk         (clk),
      .status_l    (beat_data[LINE_BITS-1 -: 8]),
      .status_r    (beat_data[2*LINE_BITS-1 -: 8]),
      .next_count_l(s_axis_tdata[LINE_BITS-8 +: 5]),
      .next_count_r(s_axis_tdata[2*LINE_BITS-8 +: 5]),
      .last        (beat_last),
      .pixel_count (line_pixels),
      .slot_valid_l(slot_valid_l),
      .slot_valid_r(slot_valid_r),
      .proto_error (line_proto_error)
  );

  // The pixel bytes and the side-band wait beside the status checks.
  predstereo_delay #(
      .WIDTH(2 * DATA_BITS),
      .DEPTH(STAGED)
  ) u_line_data (
      .clk     (clk),
      .rst     (1'b0),
      .in_bits ({beat_data[LINE_BITS +: DATA_BITS], beat_data[0 +: DATA_BITS]}),
      .out_bits({line_right, line_left})
  );
  predstereo_delay #(
      .WIDTH(2),
      .DEPTH(STAGED)
  ) u_line_flags (
      .clk     (clk),
      .rst     (rst),
      .in_bits ({beat_valid, beat_last}),
      .out_bits({line_valid, line_last})
  );

  assign busy = frame_open_q || (pending_q != 2'd0) || beat_valid || line_valid;

endmodule

`default_nettype wire
