// SPDX-License-Identifier: Apache-2.0
// APB3 register file of SPEC section 5. One-clock accesses (pready is
// always high); unmapped or unaligned addresses read 0 and raise pslverr;
// writes to read-only registers are ignored. Tree registers reset to the
// contents of the four init files. A soft reset (CTRL bit 2) clears the
// status, counters and last-result registers but keeps the configuration
// (CTRL, CONF_MIN, both trees), so a host can recover the stream without
// reprogramming. TEXTURE = 1 maps SPEC section 8's FEATURE5, FEATURE6 and
// CAPS; TEXTURE = 0 leaves them unmapped, as the paper's block has them.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_regs #(
    parameter [31:0] VERSION          = 32'h0001_0000,             // {major, minor, patch[15:0]}: 0.1.0
    parameter        SEL_NODES_FILE   = "rtl/init/sel_nodes.mem",  // 31 words {9'b0, feature, threshold}
    parameter        SEL_LEAVES_FILE  = "rtl/init/sel_leaves.mem", // 32 labels
    parameter        CONF_NODES_FILE  = "rtl/init/conf_nodes.mem", // 31 words
    parameter        CONF_LEAVES_FILE = "rtl/init/conf_leaves.mem", // 32 confidences
    parameter integer TEXTURE         = 0                           // 1: FEATURE5, FEATURE6 and CAPS (SPEC section 8)
) (
    input  wire          clk,
    input  wire          rst,
    // APB3 slave
    input  wire          psel,
    input  wire          penable,
    input  wire          pwrite,
    input  wire [`PREDSTEREO_APB_ADDR_WIDTH-1:0]   paddr,
    input  wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] pwdata,
    output wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] prdata,
    output wire          pready,
    output wire          pslverr,
    // Results of the block
    input  wire          result_valid,
    input  wire          result_label,
    input  wire [`PREDSTEREO_CONF_WIDTH-1:0] result_conf,
    input  wire          result_low_conf,
    input  wire          result_proto_error,
    input  wire          result_overflow,
    input  wire [`PREDSTEREO_PIXEL_COUNT_WIDTH-1:0] result_pixels,
    input  wire [(4+2*TEXTURE)*`PREDSTEREO_FEATURE_WIDTH-1:0] result_features,  // B_L, K_L, B_R, K_R (, T_L, T_R)
    input  wire          busy,
    // Configuration
    output wire          enable_next,      // CTRL.enable of the next clock (the top's stream gating is a register)
    output wire          irq,
    output wire          soft_reset,
    output wire          soft_reset_next,  // soft_reset of the next clock
    output wire [`PREDSTEREO_CONF_WIDTH-1:0] conf_min,
    output wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0]  sel_nodes,
    output wire [`PREDSTEREO_TREE_LEAVES-1:0] sel_leaves,
    output wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0]  conf_nodes,
    output wire [`PREDSTEREO_CONF_LEAVES_BUS_WIDTH-1:0]  conf_leaves
);

  localparam [31:0] ID = 32'h5053_5452;  // "PSTR"

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (TEXTURE < 0 || TEXTURE > 1) begin : g_bad_texture
      predstereo_parameter_error_TEXTURE_must_be_0_or_1 u_error ();
    end
  endgenerate

  // Word addresses (paddr[11:2]) of SPEC section 5.
  // BEGIN regmap: generated from model/predstereo/regmap.py (python -m predstereo.regmap_gen); do not edit
  localparam [9:0] WORD_ID               = 10'd0;  // 0x000 RO
  localparam [9:0] WORD_VERSION          = 10'd1;  // 0x004 RO
  localparam [9:0] WORD_CTRL             = 10'd2;  // 0x008 RW
  localparam [9:0] WORD_STATUS           = 10'd3;  // 0x00c RO / W1C
  localparam [9:0] WORD_CONF_MIN         = 10'd4;  // 0x010 RW
  localparam [9:0] WORD_FRAME_COUNT      = 10'd5;  // 0x014 RO
  localparam [9:0] WORD_RESULT           = 10'd6;  // 0x018 RO
  localparam [9:0] WORD_PIXELS           = 10'd7;  // 0x01c RO
  localparam [9:0] WORD_FEATURE_FIRST    = 10'd8;  // 0x020, 4 words, RO
  localparam [9:0] WORD_FEATURE_LAST     = 10'd11;
  localparam [9:0] WORD_SEL_NODE_FIRST   = 10'd64;  // 0x100, 31 words, RW
  localparam [9:0] WORD_SEL_NODE_LAST    = 10'd94;
  localparam [9:0] WORD_SEL_LEAF_FIRST   = 10'd96;  // 0x180, 32 words, RW
  localparam [9:0] WORD_SEL_LEAF_LAST    = 10'd127;
  localparam [9:0] WORD_CONF_NODE_FIRST  = 10'd128;  // 0x200, 31 words, RW
  localparam [9:0] WORD_CONF_NODE_LAST   = 10'd158;
  localparam [9:0] WORD_CONF_LEAF_FIRST  = 10'd160;  // 0x280, 32 words, RW
  localparam [9:0] WORD_CONF_LEAF_LAST   = 10'd191;
  localparam [9:0] WORD_FEATURE5         = 10'd16;  // 0x040 RO
  localparam [9:0] WORD_FEATURE6         = 10'd17;  // 0x044 RO
  localparam [9:0] WORD_CAPS             = 10'd18;  // 0x048 RO
  // END regmap

  // Reset images of the tree registers, read from the init files.
  reg [31:0] sel_node_init   [0:30];
  reg [7:0]  sel_leaf_init   [0:31];
  reg [31:0] conf_node_init  [0:30];
  reg [7:0]  conf_leaf_init  [0:31];
  initial begin
    $readmemh(SEL_NODES_FILE, sel_node_init);
    $readmemh(SEL_LEAVES_FILE, sel_leaf_init);
    $readmemh(CONF_NODES_FILE, conf_node_init);
    $readmemh(CONF_LEAVES_FILE, conf_leaf_init);
  end

  reg [22:0] sel_node_q  [0:30];
  reg        sel_leaf_q  [0:31];
  reg [22:0] conf_node_q [0:30];
  reg [7:0]  conf_leaf_q [0:31];

  reg        enable_q, irq_enable_q;
  // soft_reset_q resets every register here; the top's stream gating has
  // its own copy, or that wide net would sit in front of its gating logic.
  wire       soft_reset_q, soft_reset_out_q;
  reg        ready_q, proto_q, overflow_q;
  reg [7:0]  conf_min_q;
  reg [31:0] frame_count_q;
  reg [17:0] result_q;
  reg [`PREDSTEREO_PIXEL_COUNT_WIDTH-1:0] pixels_q;
  reg [(4+2*TEXTURE)*`PREDSTEREO_FEATURE_WIDTH-1:0] features_q;

  // ------------------------------------------------------------ decoding
  wire       access  = psel && penable;
  wire       write   = access && pwrite;
  wire [9:0] word    = paddr[11:2];
  wire       aligned = (paddr[1:0] == 2'b00);

  wire in_regs      = aligned && (word <= WORD_FEATURE_LAST);
  wire in_sel_node  = aligned && (word >= WORD_SEL_NODE_FIRST)  && (word <= WORD_SEL_NODE_LAST);
  wire in_sel_leaf  = aligned && (word >= WORD_SEL_LEAF_FIRST)  && (word <= WORD_SEL_LEAF_LAST);
  wire in_conf_node = aligned && (word >= WORD_CONF_NODE_FIRST) && (word <= WORD_CONF_NODE_LAST);
  wire in_conf_leaf = aligned && (word >= WORD_CONF_LEAF_FIRST) && (word <= WORD_CONF_LEAF_LAST);
  wire in_texture   = (TEXTURE != 0) && aligned && (word >= WORD_FEATURE5) && (word <= WORD_CAPS);
  wire mapped       = in_regs || in_sel_node || in_sel_leaf || in_conf_node || in_conf_leaf || in_texture;

  wire [4:0] slot = word[4:0];  // index within a 32-word tree bank

  // No register is wider than 23 bits.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [8:0] unused_pwdata = pwdata[31:23];
  /* verilator lint_on UNUSEDSIGNAL */

  assign pready  = 1'b1;
  assign pslverr = access && !mapped;

  // ------------------------------------------------- control and status
  wire status_write = write && in_regs && (word == WORD_STATUS);
  wire clear_ready  = status_write && pwdata[0];
  wire clear_proto  = status_write && pwdata[2];
  wire clear_ovf    = status_write && pwdata[3];
  wire local_reset  = rst || soft_reset_q;
  // CTRL's next state, for the top's registered stream gating.
  wire ctrl_write = write && in_regs && (word == WORD_CTRL);
  assign soft_reset_next = !rst && ctrl_write && pwdata[2];
  assign enable_next     = rst ? 1'b1 : ctrl_write ? pwdata[0] : enable_q;

  // soft_reset_next is 0 in a reset, so the copies clear with it.
  predstereo_copies #(
      .WIDTH (1),
      .COPIES(2)
  ) u_soft_reset (
      .clk(clk),
      .d  (soft_reset_next),
      .q  ({soft_reset_out_q, soft_reset_q})
  );

  always @(posedge clk) begin
    if (rst) begin
      enable_q         <= 1'b1;
      irq_enable_q     <= 1'b0;
      conf_min_q       <= 8'd50;
    end else begin
      enable_q         <= enable_next;
      if (ctrl_write) irq_enable_q <= pwdata[1];
      if (write && in_regs && word == WORD_CONF_MIN) conf_min_q <= pwdata[7:0];
    end
  end

  // A new result wins over a write-one-to-clear in the same clock.
  always @(posedge clk) begin
    if (local_reset) begin
      ready_q       <= 1'b0;
      proto_q       <= 1'b0;
      overflow_q    <= 1'b0;
      frame_count_q <= 32'd0;
      result_q      <= 18'd0;
      pixels_q      <= 24'd0;
      features_q    <= {((4+2*TEXTURE)*`PREDSTEREO_FEATURE_WIDTH){1'b0}};
    end else begin
      ready_q    <= result_valid || (ready_q && !clear_ready);
      proto_q    <= (result_valid && result_proto_error) || (proto_q && !clear_proto);
      overflow_q <= (result_valid && result_overflow) || (overflow_q && !clear_ovf);
      if (result_valid) begin
        frame_count_q <= frame_count_q + 32'd1;
        result_q      <= {result_proto_error || result_overflow, result_low_conf, result_conf, 7'd0, result_label};
        pixels_q      <= result_pixels;
        features_q    <= result_features;
      end
    end
  end

  // ------------------------------------------------------ tree registers
  integer n;
  always @(posedge clk) begin
    if (rst) begin
      for (n = 0; n < 31; n = n + 1) begin
        sel_node_q[n]  <= sel_node_init[n][22:0];
        conf_node_q[n] <= conf_node_init[n][22:0];
      end
      for (n = 0; n < 32; n = n + 1) begin
        sel_leaf_q[n]  <= sel_leaf_init[n][0];
        conf_leaf_q[n] <= conf_leaf_init[n];
      end
    end else if (write) begin
      if (in_sel_node)  sel_node_q[slot]  <= pwdata[22:0];
      if (in_sel_leaf)  sel_leaf_q[slot]  <= pwdata[0];
      if (in_conf_node) conf_node_q[slot] <= pwdata[22:0];
      if (in_conf_leaf) conf_leaf_q[slot] <= pwdata[7:0];
    end
  end

  genvar g;
  generate
    for (g = 0; g < 31; g = g + 1) begin : g_nodes
      assign sel_nodes[g*23 +: 23]  = sel_node_q[g];
      assign conf_nodes[g*23 +: 23] = conf_node_q[g];
    end
    for (g = 0; g < 32; g = g + 1) begin : g_leaves
      assign sel_leaves[g]          = sel_leaf_q[g];
      assign conf_leaves[g*8 +: 8]  = conf_leaf_q[g];
    end
  endgenerate

  // ---------------------------------------------------------------- reads
  // Section 8's registers are ORed in beside the others, so a TEXTURE = 0
  // build keeps exactly the paper's read multiplexer.
  reg  [`PREDSTEREO_APB_DATA_WIDTH-1:0] section5_rdata;
  wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] texture_rdata;  // FEATURE5, FEATURE6 or CAPS
  generate
    if (TEXTURE != 0) begin : g_texture_read
      assign texture_rdata = !(access && in_texture)   ? 32'd0 :
                             (word == WORD_FEATURE5) ? {12'd0, features_q[4*20 +: 20]} :
                             (word == WORD_FEATURE6) ? {12'd0, features_q[5*20 +: 20]} :
                                                       32'd1;  // CAPS bit 0: TEXTURE
    end else begin : g_paper_read
      assign texture_rdata = 32'd0;
    end
  endgenerate
  assign prdata = section5_rdata | texture_rdata;
  always @(*) begin
    section5_rdata = 32'd0;
    if (access && in_regs) begin
      case (word)
        WORD_ID:                    section5_rdata = ID;
        WORD_VERSION:               section5_rdata = VERSION;
        WORD_CTRL:                  section5_rdata = {30'd0, irq_enable_q, enable_q};
        WORD_STATUS:                section5_rdata = {28'd0, overflow_q, proto_q, busy, ready_q};
        WORD_CONF_MIN:              section5_rdata = {24'd0, conf_min_q};
        WORD_FRAME_COUNT:           section5_rdata = frame_count_q;
        WORD_RESULT:                section5_rdata = {14'd0, result_q};
        WORD_PIXELS:                section5_rdata = {8'd0, pixels_q};
        WORD_FEATURE_FIRST:         section5_rdata = {12'd0, features_q[0*20 +: 20]};
        WORD_FEATURE_FIRST + 10'd1: section5_rdata = {12'd0, features_q[1*20 +: 20]};
        WORD_FEATURE_FIRST + 10'd2: section5_rdata = {12'd0, features_q[2*20 +: 20]};
        default:                    section5_rdata = {12'd0, features_q[3*20 +: 20]};
      endcase
    end else if (access && in_sel_node) begin
      section5_rdata = {9'd0, sel_node_q[slot]};
    end else if (access && in_sel_leaf) begin
      section5_rdata = {31'd0, sel_leaf_q[slot]};
    end else if (access && in_conf_node) begin
      section5_rdata = {9'd0, conf_node_q[slot]};
    end else if (access && in_conf_leaf) begin
      section5_rdata = {24'd0, conf_leaf_q[slot]};
    end
  end

  assign irq        = ready_q && irq_enable_q;
  assign soft_reset = soft_reset_out_q;
  assign conf_min   = conf_min_q;

endmodule

`default_nettype wire
