// SPDX-License-Identifier: Apache-2.0
// The registers predstereo_sram_top adds to SPEC section 5's map (SPEC
// section 7): the frame's SRAM bases and length, CTRL bit 3 (start) and
// STATUS bits 4 (reader busy) and 5 (start ignored while busy).
//
// It sits on the same APB bus as predstereo_regs and answers only for its
// own bits: `prdata` is 0 outside them, so the wrapper ORs the two read
// buses, and `owns` tells it which accesses are this block's (predstereo_regs
// answers those with pslverr, as unmapped). Like section 5's registers, the
// bases and length are configuration, kept by a soft reset (CTRL bit 2);
// the sticky STATUS bit 5 is status, cleared by it.
`default_nettype none

module predstereo_sram_regs #(
    parameter integer ADDR_WIDTH = 20  // bits of SRAM_LEFT_BASE, SRAM_RIGHT_BASE and SRAM_LINES
) (
    input  wire                  clk,
    input  wire                  rst,
    // APB3 slave, beside predstereo_regs
    input  wire                  psel,
    input  wire                  penable,
    input  wire                  pwrite,
    input  wire [11:0]           paddr,
    input  wire [31:0]           pwdata,
    output reg  [31:0]           prdata,
    output wire                  owns,           // SRAM_LEFT_BASE..SRAM_LINES: this block answers, not predstereo_regs
    // The reader
    input  wire                  reader_busy,
    input  wire                  start_ignored,
    output wire                  start,          // CTRL bit 3 written, one clock later
    output wire [ADDR_WIDTH-1:0] left_base,
    output wire [ADDR_WIDTH-1:0] right_base,
    output wire [ADDR_WIDTH-1:0] lines
);

  // Word addresses (paddr[11:2]) of SPEC section 7.
  // BEGIN regmap: generated from model/predstereo/regmap.py (python -m predstereo.regmap_gen); do not edit
  localparam [9:0] WORD_SRAM_LEFT_BASE   = 10'd12;  // 0x030 RW
  localparam [9:0] WORD_SRAM_RIGHT_BASE  = 10'd13;  // 0x034 RW
  localparam [9:0] WORD_SRAM_LINES       = 10'd14;  // 0x038 RW
  localparam [9:0] WORD_CTRL             = 10'd2;  // 0x008 RW
  localparam [9:0] WORD_STATUS           = 10'd3;  // 0x00c RO / W1C
  // END regmap

  wire       access  = psel && penable;
  wire       write   = access && pwrite;
  wire [9:0] word    = paddr[11:2];
  wire       aligned = (paddr[1:0] == 2'b00);

  wire at_left   = aligned && (word == WORD_SRAM_LEFT_BASE);
  wire at_right  = aligned && (word == WORD_SRAM_RIGHT_BASE);
  wire at_lines  = aligned && (word == WORD_SRAM_LINES);
  wire at_ctrl   = aligned && (word == WORD_CTRL);
  wire at_status = aligned && (word == WORD_STATUS);
  assign owns = access && (at_left || at_right || at_lines);

  reg [ADDR_WIDTH-1:0] left_base_q, right_base_q, lines_q;
  reg                  start_q, ignored_q;

  wire soft_reset = write && at_ctrl && pwdata[2];

  always @(posedge clk) begin
    if (rst) begin
      left_base_q  <= {ADDR_WIDTH{1'b0}};
      right_base_q <= {ADDR_WIDTH{1'b0}};
      lines_q      <= {ADDR_WIDTH{1'b0}};
      start_q      <= 1'b0;
      ignored_q    <= 1'b0;
    end else begin
      if (write && at_left)  left_base_q  <= pwdata[ADDR_WIDTH-1:0];
      if (write && at_right) right_base_q <= pwdata[ADDR_WIDTH-1:0];
      if (write && at_lines) lines_q      <= pwdata[ADDR_WIDTH-1:0];
      start_q <= write && at_ctrl && pwdata[3];
      // A start ignored in the same clock as a write-one-to-clear wins, as results do.
      ignored_q <= start_ignored || (ignored_q && !(write && at_status && pwdata[5]) && !soft_reset);
    end
  end

  // Bits above ADDR_WIDTH are not stored.
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused_pwdata = ^pwdata;
  /* verilator lint_on UNUSEDSIGNAL */

  always @(*) begin
    prdata = 32'd0;
    if (access) begin
      if (at_left)   prdata[ADDR_WIDTH-1:0] = left_base_q;
      if (at_right)  prdata[ADDR_WIDTH-1:0] = right_base_q;
      if (at_lines)  prdata[ADDR_WIDTH-1:0] = lines_q;
      if (at_status) prdata[5:4] = {ignored_q, reader_busy};
    end
  end

  assign start      = start_q;
  assign left_base  = left_base_q;
  assign right_base = right_base_q;
  assign lines      = lines_q;

endmodule

`default_nettype wire
