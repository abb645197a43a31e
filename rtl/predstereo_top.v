// SPDX-License-Identifier: Apache-2.0
// PredStereo hardware predictor: pixel stream in, APB3 configuration and
// status, one result per frame out.
//
// CTRL.enable = 0 holds tready low, so a frame is never cut in two. A soft
// reset (CTRL bit 2) clears the datapath and the predictor; if it lands in
// the middle of a frame, the rest of that frame is taken and dropped up to
// its tlast, so that no partial frame is ever reported as a clean one.
// Results of frames still inside the block at a soft reset are dropped.
//
// PROFILE chooses the build (docs/ARCHITECTURE.md, docs/TIMING.md): "SPEED"
// registers every wide stage for an FPGA, "AREA" keeps only the registers
// the function needs and walks the tree with one comparator. Both give the
// golden model's results; only their latencies differ.
//
// TEXTURE = 1 adds SPEC section 8's texture features T_L and T_R (tree
// slots 5 and 6, registers FEATURE5, FEATURE6 and CAPS); TEXTURE = 0 is
// the paper's block.
`default_nettype none
`include "predstereo_defs.vh"

module predstereo_top #(
    parameter [63:0]  PROFILE          = "SPEED",                    // "SPEED" (FPGA: 200 MHz on an ECP5-85F) or "AREA" (ASIC: smallest)
    parameter [63:0]  SQUARER          = "SERIAL",                   // "SERIAL" (default: smallest and fastest), "MUL" or "LUT"
    parameter         ROM_FILE         = "rtl/init/product8x8.mem",  // product table for SQUARER "LUT"
    parameter [15:0]  TREE_PIPE        = `PREDSTEREO_TREE_PIPE(PROFILE),  // adder-tree levels to register (default: the sums in AREA, every sum level in SPEED)
    parameter [63:0]  TREE             = `PREDSTEREO_TREE(PROFILE),  // decision tree: "WALK" (one comparator) or "PARALLEL" (the paper's 31, pipelined)
    parameter         SEL_NODES_FILE   = "rtl/init/sel_nodes.mem",   // reset image, selection nodes
    parameter         SEL_LEAVES_FILE  = "rtl/init/sel_leaves.mem",  // reset image, selection leaves
    parameter         CONF_NODES_FILE  = "rtl/init/conf_nodes.mem",  // reset image, confidence nodes
    parameter         CONF_LEAVES_FILE = "rtl/init/conf_leaves.mem", // reset image, confidence leaves
    parameter integer TEXTURE          = 0                           // 1: the texture features T_L, T_R (SPEC section 8); 0: the paper's block
) (
    input  wire          clk,
    input  wire          rst,
    // Pixel stream (SPEC section 2)
    input  wire [`PREDSTEREO_BEAT_WIDTH-1:0] s_axis_tdata,
    input  wire          s_axis_tvalid,
    output wire          s_axis_tready,
    input  wire          s_axis_tlast,
    // APB3 (SPEC section 5), clocked by clk
    input  wire          psel,
    input  wire          penable,
    input  wire          pwrite,
    input  wire [`PREDSTEREO_APB_ADDR_WIDTH-1:0]   paddr,
    input  wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] pwdata,
    output wire [`PREDSTEREO_APB_DATA_WIDTH-1:0] prdata,
    output wire          pready,
    output wire          pslverr,
    // Result (SPEC section 6)
    output wire          result_valid,
    output wire          result_label,
    output wire [`PREDSTEREO_CONF_WIDTH-1:0] result_conf,
    output wire          result_low_conf,
    output wire          result_error,
    output wire          irq
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (TEXTURE < 0 || TEXTURE > 1) begin : g_bad_texture
      predstereo_parameter_error_TEXTURE_must_be_0_or_1 u_error ();
    end
  endgenerate

  wire        soft_reset;
  wire [`PREDSTEREO_CONF_WIDTH-1:0] conf_min;
  wire [`PREDSTEREO_NODES_BUS_WIDTH-1:0] sel_nodes, conf_nodes;
  wire [`PREDSTEREO_TREE_LEAVES-1:0] sel_leaves;
  wire [`PREDSTEREO_CONF_LEAVES_BUS_WIDTH-1:0] conf_leaves;
  // rst or a soft reset, registered once: it fans out to every flop of the
  // datapath and the predictor, and a gate in front would not fit a clock.
  // The block is therefore held one clock past rst and past a soft reset;
  // tready stays low in that clock too, and a result the predictor still
  // gives out then is dropped like every other result in flight.
  reg         block_reset_q;
  always @(posedge clk) block_reset_q <= rst || soft_reset;

  // ------------------------------------------------------- input gating
  // Beats pass to the datapath while enabled and neither resetting nor
  // discarding (pass), and are taken and dropped while discarding (drop).
  // Both conditions are registers, computed a clock ahead from the next
  // state of their inputs, so that only one LUT lies between them and
  // tready: the datapath's tready is registered as well.
  reg  in_frame_q;   // a frame has begun and its tlast is not yet in
  reg  discard_q;    // dropping the rest of a frame cut by a soft reset
  reg  pass_q, drop_q;
  wire dp_tready;
  wire dp_tvalid = s_axis_tvalid && pass_q;
  assign s_axis_tready = drop_q || (pass_q && dp_tready);
  wire handshake = s_axis_tvalid && s_axis_tready;
  // While discarding, pass_q is low, so a beat is taken exactly when drop_q
  // takes it: the discard state needs no path from the datapath's tready.
  wire dropped   = s_axis_tvalid && drop_q;

  wire enable_next, soft_reset_next;
  wire resetting_next = rst || soft_reset || soft_reset_next;  // block_reset_q or soft_reset next clock
  // Outside a reset the discard state holds until the cut frame's tlast
  // is dropped. pass_q and drop_q are 0 while resetting, so they read
  // that branch alone: each is then two 4-input halves (from registers and
  // the stream, and from the reset and enable terms) rather than a chain
  // through discard_next's multiplexers.
  wire discard_kept   = discard_q && !(dropped && s_axis_tlast);
  wire discard_next   = rst        ? 1'b0 :
                        soft_reset ? in_frame_q :
                        discard_kept;
  wire run_next       = enable_next && !resetting_next;

  always @(posedge clk) begin
    if (rst) begin
      in_frame_q <= 1'b0;
    end else if (handshake) begin
      in_frame_q <= !s_axis_tlast;
    end
    discard_q <= discard_next;
    pass_q    <= run_next && !discard_kept;
    drop_q    <= discard_kept && !resetting_next;
  end

  // ------------------------------------------------------------ features
  wire        feat_valid, dp_busy, proto_error, overflow;
  wire [`PREDSTEREO_FEATURE_WIDTH-1:0] brightness_l, dark_l, brightness_r, dark_r, texture_l, texture_r;
  wire [`PREDSTEREO_PIXEL_COUNT_WIDTH-1:0] pixels;

  predstereo_datapath #(
      .PROFILE    (PROFILE),
      .SQUARER    (SQUARER),
      .ROM_FILE   (ROM_FILE),
      .PIXEL_WIDTH(24),
      .TREE_PIPE  (TREE_PIPE),
      .TEXTURE    (TEXTURE)
  ) u_datapath (
      .clk              (clk),
      .rst              (block_reset_q),
      .s_axis_tdata     (s_axis_tdata),
      .s_axis_tvalid    (dp_tvalid),
      .s_axis_tready    (dp_tready),
      .s_axis_tlast     (s_axis_tlast),
      .busy             (dp_busy),
      .feat_valid       (feat_valid),
      .feat_brightness_l(brightness_l),
      .feat_dark_l      (dark_l),
      .feat_brightness_r(brightness_r),
      .feat_dark_r      (dark_r),
      .feat_texture_l   (texture_l),
      .feat_texture_r   (texture_r),
      .feat_pixels      (pixels),
      .feat_proto_error (proto_error),
      .feat_overflow    (overflow)
  );

  // ----------------------------------------------------------- predictor
  localparam integer FEATURES = 4 + 2 * TEXTURE;
  wire [FEATURES*`PREDSTEREO_FEATURE_WIDTH-1:0] features;
  generate
    if (TEXTURE != 0) begin : g_texture_features
      assign features = {texture_r, texture_l, dark_r, brightness_r, dark_l, brightness_l};
    end else begin : g_paper_features
      assign features = {dark_r, brightness_r, dark_l, brightness_l};
      // A TEXTURE = 0 datapath gives 0 for both.
      /* verilator lint_off UNUSEDSIGNAL */
      wire unused_texture = ^{texture_l, texture_r};
      /* verilator lint_on UNUSEDSIGNAL */
    end
  endgenerate
  wire        pred_busy, pred_valid, label, low_conf;
  wire [`PREDSTEREO_CONF_WIDTH-1:0] confidence;

  predstereo_predictor #(
      .TREE    (TREE),
      .FEATURES(FEATURES)
  ) u_predictor (
      .clk        (clk),
      .rst        (block_reset_q),
      .start      (feat_valid),
      .features   (features),
      .sel_nodes  (sel_nodes),
      .sel_leaves (sel_leaves),
      .conf_nodes (conf_nodes),
      .conf_leaves(conf_leaves),
      .conf_min   (conf_min),
      .busy       (pred_busy),
      .valid      (pred_valid),
      .label      (label),
      .confidence (confidence),
      .low_conf   (low_conf)
  );

  // The frame-level fields travel beside the two predictor passes.
  reg        error_q;
  reg        proto_q, overflow_q;
  always @(posedge clk) begin
    if (feat_valid) begin
      proto_q    <= proto_error;
      overflow_q <= overflow;
    end
    if (pred_valid) error_q <= proto_q || overflow_q;
  end

  predstereo_regs #(
      .SEL_NODES_FILE  (SEL_NODES_FILE),
      .SEL_LEAVES_FILE (SEL_LEAVES_FILE),
      .CONF_NODES_FILE (CONF_NODES_FILE),
      .CONF_LEAVES_FILE(CONF_LEAVES_FILE),
      .TEXTURE         (TEXTURE)
  ) u_regs (
      .clk               (clk),
      .rst               (rst),
      .psel              (psel),
      .penable           (penable),
      .pwrite            (pwrite),
      .paddr             (paddr),
      .pwdata            (pwdata),
      .prdata            (prdata),
      .pready            (pready),
      .pslverr           (pslverr),
      .result_valid      (pred_valid && !block_reset_q),
      .result_label      (label),
      .result_conf       (confidence),
      .result_low_conf   (low_conf),
      .result_proto_error(proto_q),
      .result_overflow   (overflow_q),
      .result_pixels     (pixels),
      .result_features   (features),
      .busy              (dp_busy || pred_busy || discard_q),
      .enable_next       (enable_next),
      .irq               (irq),
      .soft_reset        (soft_reset),
      .soft_reset_next   (soft_reset_next),
      .conf_min          (conf_min),
      .sel_nodes         (sel_nodes),
      .sel_leaves        (sel_leaves),
      .conf_nodes        (conf_nodes),
      .conf_leaves       (conf_leaves)
  );

  // rst clears it in its own clock: block_reset_q comes a clock later, and
  // a result the predictor gives out in the rst clock would leave after it.
  reg valid_q;
  always @(posedge clk) begin
    if (rst || block_reset_q || soft_reset) valid_q <= 1'b0;
    else                                    valid_q <= pred_valid;
  end

  assign result_valid    = valid_q;
  assign result_label    = label;
  assign result_conf     = confidence;
  assign result_low_conf = low_conf;
  assign result_error    = error_q;

endmodule

`default_nettype wire
