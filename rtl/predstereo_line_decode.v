// ISP line interface checks (SPEC section 2): decodes the two status bytes
// of a beat, flags protocol errors and says which pixel slots are valid.
// A line whose counts are bad (0, above 21, or left and right differ)
// carries no pixels; an EOF bit that disagrees with tlast only flags the
// frame, because tlast alone ends it and so the block can never hang.
`default_nettype none

module predstereo_line_decode #(
    parameter integer PIXELS_PER_LINE = 21  // pixel slots per 64-byte line
) (
    input  wire [7:0]                 status_l,
    input  wire [7:0]                 status_r,
    input  wire                       last,
    output wire [4:0]                 pixel_count,
    output wire [PIXELS_PER_LINE-1:0] slot_valid,
    output wire                       proto_error
);

  wire [4:0] count_l = status_l[4:0];
  wire [4:0] count_r = status_r[4:0];
  wire       eof_l   = status_l[7];
  wire       eof_r   = status_r[7];

  localparam [4:0] MAX_COUNT = PIXELS_PER_LINE[4:0];

  wire count_ok = (count_l == count_r) && (count_l != 5'd0) && (count_l <= MAX_COUNT);
  wire eof_ok   = (eof_l == eof_r) && (eof_l == last);

  // Bits 6:5 are reserved (SPEC: 0); they are not checked, so a later
  // revision can give them a meaning without breaking this block.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [3:0] unused_reserved = {status_l[6:5], status_r[6:5]};
  /* verilator lint_on UNUSEDSIGNAL */

  assign pixel_count = count_ok ? count_l : 5'd0;
  assign proto_error = !(count_ok && eof_ok);

  genvar slot;
  generate
    for (slot = 0; slot < PIXELS_PER_LINE; slot = slot + 1) begin : g_slot
      assign slot_valid[slot] = (pixel_count > slot);
    end
  endgenerate

endmodule

`default_nettype wire
