// SPDX-License-Identifier: Apache-2.0
// ISP line interface checks (SPEC section 2): decodes the two status bytes
// of a beat, flags protocol errors and says which pixel slots are valid.
// The checks are split around one register: before it, each partial test
// (counts agree, count in range, EOF bits agree, slot masks) is at most two
// LUT levels; after it, one LUT combines them. Outputs follow the inputs
// by one clock.
// With REGISTERED = 0 (the area profile) the checks and the masks are
// combinational from the beat itself: outputs follow the inputs in the
// same clock, and next_count_* are not used.
// A line whose counts are bad (0, above 21, or left and right differ)
// carries no pixels (pixel_count 0, and its slot mask is don't-care); an
// EOF bit that disagrees with tlast only flags the frame, because tlast
// alone ends it and so the block can never hang.
`default_nettype none

module predstereo_line_decode #(
    parameter integer PIXELS_PER_LINE = 21,  // pixel slots per 64-byte line
    parameter integer MASK_COPIES     = 3,   // copies of each slot mask (one per channel)
    parameter integer REGISTERED      = 1    // 1: outputs a clock after the inputs (speed profile); 0: combinational (area profile)
) (
    input  wire                                   clk,
    input  wire [7:0]                             status_l,
    input  wire [7:0]                             status_r,
    input  wire [4:0]                             next_count_l,  // status_l[4:0] of the next beat, a clock early
    input  wire [4:0]                             next_count_r,  // status_r[4:0] of the next beat, a clock early
    input  wire                                   last,
    output wire [4:0]                             pixel_count,
    output wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_l,  // slots below the left count, per copy
    output wire [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_r,  // slots below the right count, per copy
    output wire                                   proto_error
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (PIXELS_PER_LINE != 21) begin : g_bad_0
      predstereo_parameter_error_PIXELS_PER_LINE_must_be_21 u_error ();
    end
    if (MASK_COPIES < 1) begin : g_bad_1
      predstereo_parameter_error_MASK_COPIES_must_be_at_least_1 u_error ();
    end
    if (REGISTERED < 0 || REGISTERED > 1) begin : g_bad_2
      predstereo_parameter_error_REGISTERED_must_be_0_or_1 u_error ();
    end
  endgenerate

  wire [4:0] count_l = status_l[4:0];
  wire [4:0] count_r = status_r[4:0];
  wire       eof_l   = status_l[7];
  wire       eof_r   = status_r[7];

  // Range tests on a 5-bit count as constant lookups: Yosys would build a
  // carry chain for `<=`, and these are single 5-input LUT functions.
  // Constant functions run only while elaborating: no line points to cover.
  /* verilator coverage_off */
  function [31:0] count_mask(input integer low, input integer high);
    integer v;
    begin
      for (v = 0; v < 32; v = v + 1) count_mask[v] = (v >= low) && (v <= high);
    end
  endfunction
  /* verilator coverage_on */
  localparam [31:0] IN_RANGE = count_mask(1, PIXELS_PER_LINE);

  wire [4:0] count_d    = count_l;
  wire       agree_d    = (count_l == count_r);
  wire       in_range_d = IN_RANGE[count_l];
  wire       eof_ok_d   = (eof_l == eof_r) && (eof_l == last);
  wire [4:0] count_q;
  wire       agree_q, in_range_q, eof_ok_q;
  predstereo_delay #(
      .WIDTH(8),
      .DEPTH(REGISTERED)
  ) u_checks (
      .clk     (clk),
      .rst     (1'b0),
      .in_bits ({count_d, agree_d, in_range_d, eof_ok_d}),
      .out_bits({count_q, agree_q, in_range_q, eof_ok_q})
  );
  wire count_ok = agree_q && in_range_q;

  // Bits 6:5 are reserved (SPEC: 0); they are not checked, so a later
  // revision can give them a meaning without breaking this block.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [3:0] unused_reserved = {status_l[6:5], status_r[6:5]};
  /* verilator lint_on UNUSEDSIGNAL */

  assign pixel_count = count_ok ? count_q : 5'd0;
  assign proto_error = !(count_ok && eof_ok_q);

  // Slot s of a mask is (count > s). The registered form builds it from
  // terms of the next beat's count, registered in copies, one per channel
  // (docs/TIMING.md says why). A line whose counts are bad carries
  // pixel_count 0 and is never accumulated, so what its masks say does not
  // matter.
  localparam integer OCTETS    = (PIXELS_PER_LINE + 7) / 8;  // groups of 8 slots (h takes 0..3)
  localparam integer TERM_BITS = 2 * OCTETS + 7;               // h > k, h == k per octet; l > j for j < 7

  function [TERM_BITS-1:0] count_terms(input [4:0] count);
    integer k, j;
    begin
      for (k = 0; k < OCTETS; k = k + 1) begin
        count_terms[k]          = {30'd0, count[4:3]} > k;
        count_terms[OCTETS + k] = {30'd0, count[4:3]} == k;
      end
      for (j = 0; j < 7; j = j + 1) count_terms[2 * OCTETS + j] = {29'd0, count[2:0]} > j;
    end
  endfunction

  function slot_covered(input [TERM_BITS-1:0] terms, input integer slot);
    begin
      if (slot % 8 == 7) slot_covered = terms[slot / 8];
      else slot_covered = terms[slot / 8] || (terms[OCTETS + slot / 8] && terms[2 * OCTETS + slot % 8]);
    end
  endfunction

  reg [MASK_COPIES*PIXELS_PER_LINE-1:0] slot_valid_l_q, slot_valid_r_q;
  genvar slot, copy;
  generate
    if (REGISTERED != 0) begin : g_registered
      wire [MASK_COPIES*2*TERM_BITS-1:0] terms_q;
      predstereo_copies #(
          .WIDTH (2 * TERM_BITS),
          .COPIES(MASK_COPIES)
      ) u_terms (
          .clk(clk),
          .d  ({count_terms(next_count_r), count_terms(next_count_l)}),
          .q  (terms_q)
      );
      for (copy = 0; copy < MASK_COPIES; copy = copy + 1) begin : g_copy
        wire [TERM_BITS-1:0] terms_l = terms_q[copy*2*TERM_BITS +: TERM_BITS];
        wire [TERM_BITS-1:0] terms_r = terms_q[copy*2*TERM_BITS + TERM_BITS +: TERM_BITS];
        for (slot = 0; slot < PIXELS_PER_LINE; slot = slot + 1) begin : g_slot
          always @(posedge clk) begin
            slot_valid_l_q[copy*PIXELS_PER_LINE + slot] <= slot_covered(terms_l, slot);
            slot_valid_r_q[copy*PIXELS_PER_LINE + slot] <= slot_covered(terms_r, slot);
          end
        end
      end
    end else begin : g_combinational
      integer bit_index;
      // next_count_* lead the beat by a clock: only the registered form needs them.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [9:0] unused_next_count = {next_count_l, next_count_r};
      /* verilator lint_on UNUSEDSIGNAL */
      always @(*) begin
        for (bit_index = 0; bit_index < MASK_COPIES * PIXELS_PER_LINE; bit_index = bit_index + 1) begin
          slot_valid_l_q[bit_index] = {27'd0, count_l} > bit_index % PIXELS_PER_LINE;
          slot_valid_r_q[bit_index] = {27'd0, count_r} > bit_index % PIXELS_PER_LINE;
        end
      end
    end
  endgenerate

  assign slot_valid_l = slot_valid_l_q;
  assign slot_valid_r = slot_valid_r_q;

endmodule

`default_nettype wire
