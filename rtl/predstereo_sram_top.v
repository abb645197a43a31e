// SPDX-License-Identifier: Apache-2.0
// predstereo_top with the ISP-side SRAM reader in front of its stream input
// (SPEC section 7): for a host whose frames sit in a dual-ported line SRAM,
// the paper's case, rather than arriving as a stream.
//
// A start (CTRL bit 3 or the `frame_start` pin) reads SRAM_LINES lines from
// SRAM_LEFT_BASE and SRAM_RIGHT_BASE and hands them to predstereo_top as the
// beats of SPEC section 2, unchanged, so its protocol checks apply to them.
// Every register and behaviour of predstereo_top is kept; the SRAM
// registers and the new CTRL/STATUS bits come from predstereo_sram_regs on
// the same APB bus, whose read data is ORed in.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_sram_top #(
    parameter integer ADDR_WIDTH       = 20,                         // SRAM line address bits (20 holds the largest legal frame)
    parameter integer READ_LATENCY     = 1,                          // SRAM clocks from read enable to rdata: 1 or 2
    parameter [63:0]  PROFILE          = "SPEED",                    // predstereo_top's build profile: "SPEED" or "AREA"
    parameter [63:0]  SQUARER          = "SERIAL",                   // "SERIAL", "MUL" or "LUT"
    parameter         ROM_FILE         = "rtl/init/product8x8.mem",  // product table for SQUARER "LUT"
    parameter [15:0]  TREE_PIPE        = `PREDSTEREO_TREE_PIPE(PROFILE),  // adder-tree levels to register
    parameter [63:0]  TREE             = `PREDSTEREO_TREE(PROFILE),  // "WALK" or "PARALLEL"
    parameter integer ISSUE_AHEAD      = `PREDSTEREO_ISSUE_AHEAD(PROFILE),  // the reader's form: 1 ring, beats from registers (FPGA), 0 bypass, fewer entries (ASIC)
    parameter         SEL_NODES_FILE   = "rtl/init/sel_nodes.mem",   // reset image, selection nodes
    parameter         SEL_LEAVES_FILE  = "rtl/init/sel_leaves.mem",  // reset image, selection leaves
    parameter         CONF_NODES_FILE  = "rtl/init/conf_nodes.mem",  // reset image, confidence nodes
    parameter         CONF_LEAVES_FILE = "rtl/init/conf_leaves.mem", // reset image, confidence leaves
    parameter integer TEXTURE          = 0                           // 1: the texture features T_L, T_R (SPEC section 8); 0: the paper's block
) (
    input  wire                  clk,
    input  wire                  rst,
    // The SRAM's two read ports (SPEC section 7)
    output wire                  sram_l_en,
    output wire [ADDR_WIDTH-1:0] sram_l_addr,
    input  wire [`PREDSTEREO_LINE_BYTES*8-1:0]          sram_l_rdata,
    output wire                  sram_r_en,
    output wire [ADDR_WIDTH-1:0] sram_r_addr,
    input  wire [`PREDSTEREO_LINE_BYTES*8-1:0]          sram_r_rdata,
    // Frame start without the bus, and the reader's busy (STATUS bit 4)
    input  wire                  frame_start,
    output wire                  frame_busy,
    // APB3 (SPEC sections 5 and 7), clocked by clk
    input  wire                  psel,
    input  wire                  penable,
    input  wire                  pwrite,
    input  wire [`PREDSTEREO_APB_ADDR_WIDTH-1:0]           paddr,
    input  wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] pwdata,
    output wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] prdata,
    output wire                  pready,
    output wire                  pslverr,
    // Result (SPEC section 6)
    output wire                  result_valid,
    output wire                  result_label,
    output wire [`PREDSTEREO_CONF_WIDTH-1:0] result_conf,
    output wire                  result_low_conf,
    output wire                  result_error,
    output wire                  irq
);

  wire                  reg_start, start_ignored, reader_busy;
  wire [ADDR_WIDTH-1:0] left_base, right_base, lines;
  wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] top_prdata, sram_prdata;
  wire                  top_pslverr, sram_owns;

  // The beats between the reader and the predictor.
  wire [`PREDSTEREO_BEAT_WIDTH-1:0] beat_tdata;
  wire          beat_tvalid, beat_tready, beat_tlast;

  predstereo_sram_regs #(
      .ADDR_WIDTH(ADDR_WIDTH)
  ) u_sram_regs (
      .clk          (clk),
      .rst          (rst),
      .psel         (psel),
      .penable      (penable),
      .pwrite       (pwrite),
      .paddr        (paddr),
      .pwdata       (pwdata),
      .prdata       (sram_prdata),
      .owns         (sram_owns),
      .reader_busy  (reader_busy),
      .start_ignored(start_ignored),
      .start        (reg_start),
      .left_base    (left_base),
      .right_base   (right_base),
      .lines        (lines)
  );

  predstereo_sram_reader #(
      .ADDR_WIDTH  (ADDR_WIDTH),
      .READ_LATENCY(READ_LATENCY),
      .ISSUE_AHEAD (ISSUE_AHEAD)
  ) u_reader (
      .clk          (clk),
      .rst          (rst),
      .start        (reg_start || frame_start),
      .left_base    (left_base),
      .right_base   (right_base),
      .lines        (lines),
      .busy         (reader_busy),
      .start_ignored(start_ignored),
      .sram_l_en    (sram_l_en),
      .sram_l_addr  (sram_l_addr),
      .sram_l_rdata (sram_l_rdata),
      .sram_r_en    (sram_r_en),
      .sram_r_addr  (sram_r_addr),
      .sram_r_rdata (sram_r_rdata),
      .m_axis_tdata (beat_tdata),
      .m_axis_tvalid(beat_tvalid),
      .m_axis_tready(beat_tready),
      .m_axis_tlast (beat_tlast)
  );

  predstereo_top #(
      .PROFILE         (PROFILE),
      .SQUARER         (SQUARER),
      .ROM_FILE        (ROM_FILE),
      .TREE_PIPE       (TREE_PIPE),
      .TREE            (TREE),
      .SEL_NODES_FILE  (SEL_NODES_FILE),
      .SEL_LEAVES_FILE (SEL_LEAVES_FILE),
      .CONF_NODES_FILE (CONF_NODES_FILE),
      .CONF_LEAVES_FILE(CONF_LEAVES_FILE),
      .TEXTURE         (TEXTURE)
  ) u_top (
      .clk            (clk),
      .rst            (rst),
      .s_axis_tdata   (beat_tdata),
      .s_axis_tvalid  (beat_tvalid),
      .s_axis_tready  (beat_tready),
      .s_axis_tlast   (beat_tlast),
      .psel           (psel),
      .penable        (penable),
      .pwrite         (pwrite),
      .paddr          (paddr),
      .pwdata         (pwdata),
      .prdata         (top_prdata),
      .pready         (pready),
      .pslverr        (top_pslverr),
      .result_valid   (result_valid),
      .result_label   (result_label),
      .result_conf    (result_conf),
      .result_low_conf(result_low_conf),
      .result_error   (result_error),
      .irq            (irq)
  );

  // predstereo_regs reads 0 at the words it does not map, so the buses OR.
  assign prdata     = top_prdata | sram_prdata;
  assign pslverr    = top_pslverr && !sram_owns;
  assign frame_busy = reader_busy;

endmodule

`default_nettype wire
