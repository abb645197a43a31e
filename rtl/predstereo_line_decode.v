// ISP line interface checks (SPEC section 2): decodes the two status bytes
// of a beat, flags protocol errors and says which pixel slots are valid.
// The checks are split around one register: before it, each partial test
// (counts agree, count in range, EOF bits agree, slot masks) is at most two
// LUT levels; after it, one LUT combines them. Outputs follow the inputs
// by one clock.
// A line whose counts are bad (0, above 21, or left and right differ)
// carries no pixels (pixel_count 0, and its slot mask is don't-care); an
// EOF bit that disagrees with tlast only flags the frame, because tlast
// alone ends it and so the block can never hang.
`default_nettype none

module predstereo_line_decode #(
    parameter integer PIXELS_PER_LINE = 21,  // pixel slots per 64-byte line
    parameter integer MASK_COPIES     = 3    // copies of each slot mask (one per channel)
) (
    input  wire                                   clk,
    input  wire [7:0]                             status_l,
    input  wire [7:0]                             status_r,
    input  wire [5*MASK_COPIES-1:0]               mask_count_l,  // status_l[4:0] again, in copies
    input  wire [5*MASK_COPIES-1:0]               mask_count_r,  // status_r[4:0] again, in copies
    input  wire                                   last,
    output wire [4:0]                             pixel_count,
    output wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_l,  // slots below the left count, per copy
    output wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_r,  // slots below the right count, per copy
    output wire                                   proto_error
);

  wire [4:0] count_l = status_l[4:0];
  wire [4:0] count_r = status_r[4:0];
  wire       eof_l   = status_l[7];
  wire       eof_r   = status_r[7];

  // Range tests on a 5-bit count as constant lookups: Yosys would build a
  // carry chain for `<=`, and these are single 5-input LUT functions.
  function [31:0] count_mask(input integer low, input integer high);
    integer v;
    begin
      for (v = 0; v < 32; v = v + 1) count_mask[v] = (v >= low) && (v <= high);
    end
  endfunction
  localparam [31:0] IN_RANGE = count_mask(1, PIXELS_PER_LINE);

  reg [4:0] count_q;
  reg       agree_q, in_range_q, eof_ok_q;
  always @(posedge clk) begin
    count_q    <= count_l;
    agree_q    <= (count_l == count_r);
    in_range_q <= IN_RANGE[count_l];
    eof_ok_q   <= (eof_l == eof_r) && (eof_l == last);
  end
  wire count_ok = agree_q && in_range_q;

  // Bits 6:5 are reserved (SPEC: 0); they are not checked, so a later
  // revision can give them a meaning without breaking this block.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [3:0] unused_reserved = {status_l[6:5], status_r[6:5]};
  /* verilator lint_on UNUSEDSIGNAL */

  assign pixel_count = count_ok ? count_q : 5'd0;
  assign proto_error = !(count_ok && eof_ok_q);

  // Each image's slot mask follows its own count, one 5-input LUT a slot:
  // a line whose counts are bad carries pixel_count 0 and is never
  // accumulated, so what its masks say does not matter. Each mask is built
  // in copies, one per channel, each from its own copy of the count: one
  // mask bit gating all 25 bits of a pixel, or one count bit driving all 42
  // mask LUTs, could not reach them within a clock.
  reg [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_l_q, slot_valid_r_q;
  genvar slot, copy;
  generate
    for (copy = 0; copy < MASK_COPIES; copy = copy + 1) begin : g_copy
      wire [4:0] copy_count_l = mask_count_l[5*copy +: 5];
      wire [4:0] copy_count_r = mask_count_r[5*copy +: 5];
      for (slot = 0; slot < PIXELS_PER_LINE; slot = slot + 1) begin : g_slot
        localparam [31:0] COVERS = count_mask(slot + 1, 31);  // counts that include this slot
        always @(posedge clk) begin
          slot_valid_l_q[copy*PIXELS_PER_LINE + slot] <= COVERS[copy_count_l];
          slot_valid_r_q[copy*PIXELS_PER_LINE + slot] <= COVERS[copy_count_r];
        end
      end
    end
  endgenerate

  assign slot_valid_l = slot_valid_l_q;
  assign slot_valid_r = slot_valid_r_q;

endmodule

`default_nettype wire
