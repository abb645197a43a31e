// SPDX-License-Identifier: Apache-2.0
// Formal check: end to end, every frame predstereo_top takes gives exactly
// one result_valid, in order, no later than BOUND clocks after its last
// beat's handshake, whatever came before: any stream, any APB traffic
// (enable, soft resets, tree writes), and rst in any clock. Frames still
// inside at a reset or a soft reset are dropped (SPEC section 5) and owe
// no result. The finaliser and the predictor are their proven contracts
// (formal/finaliser_contract.v, formal/predictor_contract.v).
//
// The monitor keeps the age of every frame taken and not yet answered,
// oldest first. Probes, connected by the .sby script, read where the
// block holds its frames; the invariants tie the monitor's frames to
// those places one to one, and bound each frame's age by its place. That
// makes the property inductive in a few clocks instead of the ~480 a
// frame can take.
`default_nettype none
`include "predstereo_defs.vh"

module top_latency_check #(
    parameter [63:0]  PROFILE          = "SPEED",  // the build profile under proof
    parameter integer TEXTURE          = 0         // 1: the texture build (SPEC section 8)
) (
    input wire          clk,
    input wire          rst_in,
    input wire [`PREDSTEREO_BEAT_WIDTH-1:0] s_axis_tdata,
    input wire          s_axis_tvalid,
    input wire          s_axis_tlast,
    input wire          psel,
    input wire          penable,
    input wire          pwrite,
    input wire [11:0]   paddr,
    input wire [31:0]   pwdata
);

  // The profile's figures, from the timing model through the generated header.
  // Clocks from a last beat's handshake to its line at the accumulators'
  // gate: beat and line registers, the registered adder-tree levels, the
  // count and gate stages in SPEED; the one tree level in AREA.
  localparam integer FRONT_CLOCKS     = TEXTURE != 0 ? ((PROFILE == "AREA") ? `PREDSTEREO_FRONT_CLOCKS_AREA_TEXTURE
                                                                            : `PREDSTEREO_FRONT_CLOCKS_SPEED_TEXTURE)
                                                     : ((PROFILE == "AREA") ? `PREDSTEREO_FRONT_CLOCKS_AREA
                                                                            : `PREDSTEREO_FRONT_CLOCKS_SPEED);
  // The profile's tree, start to valid.
  localparam integer PREDICTOR_CLOCKS = (`PREDSTEREO_TREE(PROFILE) == "WALK") ? `PREDSTEREO_PREDICTOR_CLOCKS_WALK
                                                                             : `PREDSTEREO_PREDICTOR_CLOCKS_PARALLEL;
  // Clocks from the last beat's handshake to result_valid, at most.
  // SPEC's bound is 512 clocks, 640 with TEXTURE = 1 (section 8).
  localparam integer BOUND            = TEXTURE != 0 ? ((PROFILE == "AREA") ? `PREDSTEREO_LATENCY_BOUND_AREA_TEXTURE
                                                                            : `PREDSTEREO_LATENCY_BOUND_SPEED_TEXTURE)
                                                     : ((PROFILE == "AREA") ? `PREDSTEREO_LATENCY_BOUND_AREA
                                                                            : `PREDSTEREO_LATENCY_BOUND_SPEED);
  localparam integer RUN   = TEXTURE != 0 ? `PREDSTEREO_FINALISER_RUN_TEXTURE : `PREDSTEREO_FINALISER_RUN;  // the finaliser contract's run
  localparam integer SLOTS = 5;               // frames the monitor can track; the design holds at most 4
  localparam integer AGE_WIDTH = 10;          // ages saturate at 1023, above any bound checked

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first || rst_in;

  wire s_axis_tready, pready, pslverr, result_valid, result_label, result_low_conf, result_error, irq;
  wire [31:0] prdata;
  wire [7:0]  result_conf;

  predstereo_top #(
      .PROFILE(PROFILE),
      .TEXTURE(TEXTURE)
  ) dut (
      .clk            (clk),
      .rst            (rst),
      .s_axis_tdata   (s_axis_tdata),
      .s_axis_tvalid  (s_axis_tvalid),
      .s_axis_tready  (s_axis_tready),
      .s_axis_tlast   (s_axis_tlast),
      .psel           (psel),
      .penable        (penable),
      .pwrite         (pwrite),
      .paddr          (paddr),
      .pwdata         (pwdata),
      .prdata         (prdata),
      .pready         (pready),
      .pslverr        (pslverr),
      .result_valid   (result_valid),
      .result_label   (result_label),
      .result_conf    (result_conf),
      .result_low_conf(result_low_conf),
      .result_error   (result_error),
      .irq            (irq)
  );


  // Probes, driven by `connect` in formal/top_latency.sby.
  wire                        probe_block_reset;  // dut.block_reset_q: the block is being reset
  wire                        probe_soft_reset;   // dut.soft_reset: a soft reset's clock
  wire                        probe_pass;         // dut.pass_q: a beat taken now goes to the datapath
  wire                        probe_in_frame;     // dut.in_frame_q: a frame's beats have begun, its tlast not yet taken
  wire                        probe_discard;      // dut.discard_q: the rest of a frame cut by a soft reset is being dropped
  // Where the frames inside are, for the induction's count invariant.
  wire [1:0]                  probe_pending;      // line interface pending_q: last beat in, not handed to the finaliser
  wire                        probe_start;        // frame_handover start_q: handed over, the finaliser starts
  wire [8:0]                  probe_run;          // the finaliser contract's clocks_q: 0 idle, else in its run
  wire                        probe_features;     // feat_valid: the predictor starts
  wire [PREDICTOR_CLOCKS-1:0] probe_predicting;   // the predictor contract's started_q: one bit a frame in it
  wire                        probe_gate_valid;   // frame_acc added_valid: a line reaches the sums
  wire                        probe_gate_last;    // frame_acc added_last: that line ends its frame
  wire                        probe_ready;        // frame_handover ready_q: a finished frame waits for the handover
  wire                        probe_beat_in;      // line interface beat_in: the datapath takes a beat

  // A reset drops what is inside at the end of the clocks it covers; a
  // result given out in such a clock may still belong to a frame taken
  // before, or be a left-over of power-up (neither is checked).
  wire clearing = probe_block_reset || probe_soft_reset;
  wire quiet    = !(rst || probe_block_reset);
  wire taken    = probe_pass && s_axis_tvalid && s_axis_tready && s_axis_tlast;
  wire answered = result_valid && (count_q != 3'd0);

  // A frame cut by a soft reset: from the soft reset's clock on, while it
  // was open, up to and including its tlast, none of its beats reaches the
  // datapath (they are taken and dropped). `rst` ends the cut (the source
  // is reset with the block).
  wire hs = s_axis_tvalid && s_axis_tready;
  reg  open_q = 1'b0, cut_q = 1'b0;
  always @(posedge clk) begin
    if (rst) begin
      open_q <= 1'b0;
      cut_q  <= 1'b0;
    end else begin
      if (hs) open_q <= !s_axis_tlast;
      if (probe_soft_reset)           cut_q <= open_q;
      else if (hs && s_axis_tlast)    cut_q <= 1'b0;
    end
  end

  reg [2:0]                 count_q = 3'd0;            // frames taken, not yet answered
  reg [SLOTS*AGE_WIDTH-1:0] ages_q;                    // slot 0 the oldest, each its clocks since its handshake
  wire [AGE_WIDTH-1:0]      oldest = ages_q[0 +: AGE_WIDTH];
  wire [2:0]                kept = count_q - {2'd0, answered};

  function [AGE_WIDTH-1:0] older(input [AGE_WIDTH-1:0] age);
    older = (age == {AGE_WIDTH{1'b1}}) ? age : age + 1'b1;
  endfunction

  // front_q[p]: a frame taken p + 1 clocks ago (cleared by the resets
  // that clear the datapath).
  reg [FRONT_CLOCKS-1:0] front_q = {FRONT_CLOCKS{1'b0}};
  always @(posedge clk) begin
    if (rst || probe_block_reset) front_q <= {FRONT_CLOCKS{1'b0}};
    else                          front_q <= {front_q, taken};  // the top bit falls off
  end

  integer s;
  always @(posedge clk) begin
    if (rst || clearing) count_q <= 3'd0;
    else                 count_q <= kept + {2'd0, taken};
    for (s = 0; s < SLOTS; s = s + 1) begin
      if (taken && s == kept)       ages_q[s*AGE_WIDTH +: AGE_WIDTH] <= 1;
      else if (answered)            ages_q[s*AGE_WIDTH +: AGE_WIDTH] <= older(ages_q[((s+1)%SLOTS)*AGE_WIDTH +: AGE_WIDTH]);
      else                          ages_q[s*AGE_WIDTH +: AGE_WIDTH] <= older(ages_q[s*AGE_WIDTH +: AGE_WIDTH]);
    end
  end

  function [4:0] ones(input [31:0] bits);
    integer b;
    begin
      ones = 5'd0;
      for (b = 0; b < 32; b = b + 1) ones = ones + {4'd0, bits[b]};
    end
  endfunction
  wire [4:0] in_front      = ones({{(32-FRONT_CLOCKS){1'b0}}, front_q});
  wire [4:0] in_predictor  = ones({{(32-PREDICTOR_CLOCKS){1'b0}}, probe_predicting});
  wire [4:0] inside = {3'd0, probe_pending} + {4'd0, probe_start} + {4'd0, probe_run != 9'd0} +
                      {4'd0, probe_features} + in_predictor + {4'd0, result_valid};

  // Where each frame is, oldest first, and how old it can be there. A
  // frame waits at the gate only for the run ahead of it: it reached the
  // gate no earlier than that run's handover. After its own handover every
  // clock moves it one place on.
  localparam integer WAIT_IDLE = `PREDSTEREO_WAIT_IDLE;                          // clocks a finished frame can wait on an idle finaliser
  localparam integer START_MAX = FRONT_CLOCKS + RUN + WAIT_IDLE + 2;  // oldest a frame can be when its run starts
  localparam integer ANSWER_MAX = START_MAX + RUN + PREDICTOR_CLOCKS + 2;  // oldest at result_valid
  function [AGE_WIDTH-1:0] age_of(input [2:0] slot);
    age_of = ages_q[slot*AGE_WIDTH +: AGE_WIDTH];
  endfunction
  integer p;
  reg [2:0] slot;
  always @* begin
    if (!first && quiet && !probe_soft_reset) begin
      slot = count_q - 3'd1;  // the youngest
      for (p = 0; p < FRONT_CLOCKS; p = p + 1)
        if (front_q[p]) begin
          assert (age_of(slot) == p + 1);
          slot = slot - 3'd1;
        end
      if (probe_ready) begin
        assert (age_of(slot) <= FRONT_CLOCKS + 1 + ((probe_run != 9'd0) ? probe_run : RUN + WAIT_IDLE));
        slot = slot - 3'd1;
      end
      if (probe_start) begin
        assert (age_of(slot) <= START_MAX);
        slot = slot - 3'd1;
      end
      if (probe_run != 9'd0) begin
        assert (age_of(slot) <= START_MAX + probe_run);
        slot = slot - 3'd1;
      end
      if (probe_features) begin
        assert (age_of(slot) <= START_MAX + RUN + 1);
        slot = slot - 3'd1;
      end
      for (p = 0; p < PREDICTOR_CLOCKS; p = p + 1)
        if (probe_predicting[p]) begin
          assert (age_of(slot) <= START_MAX + RUN + 2 + p);
          slot = slot - 3'd1;
        end
      if (result_valid) assert (age_of(slot) <= ANSWER_MAX);
      // A run starts two clocks after the one before it hands its features
      // on, at the earliest, so it is behind the frame in the predictor.
      assert (!(probe_features && (probe_start || probe_run != 9'd0)));
      for (p = 0; p < PREDICTOR_CLOCKS; p = p + 1)
        if (probe_predicting[p]) assert (!(p == 0 && probe_start) && (probe_run == 9'd0 || probe_run < p));
    end
  end

  integer o;
  always @* begin
    if (!first) begin
      // Induction invariants: the monitor's frames are the block's, oldest first.
      if (quiet && !probe_soft_reset) begin
        assert ({2'd0, count_q} == inside);
        assert ({3'd0, probe_pending} == in_front + {4'd0, probe_ready});
        assert ((probe_gate_valid && probe_gate_last) == front_q[FRONT_CLOCKS-1]);
        assert (in_predictor <= 5'd1);
        assert (probe_run <= RUN);
      end
      for (o = 0; o + 1 < SLOTS; o = o + 1)
        if (o + 1 < count_q) assert (ages_q[o*AGE_WIDTH +: AGE_WIDTH] > ages_q[(o+1)*AGE_WIDTH +: AGE_WIDTH]);
      assert (count_q <= 3'd4);                        // no more frames inside than the design can hold
      // A cut frame's remaining beats never pass; the harness's view of the
      // open and cut frame is the top's own state.
      assert (open_q == probe_in_frame && cut_q == probe_discard);
      if (cut_q) assert (!probe_pass);
      // The datapath takes a beat exactly when one passes the top's handshake.
      assert (probe_beat_in == (probe_pass && s_axis_tvalid && s_axis_tready));
      // No result without a frame, from the first clock after rst on (and
      // after a soft reset, which clears count_q).
      if (!rst) assert (!result_valid || count_q != 3'd0);
      if (count_q != 3'd0) assert (oldest <= BOUND);   // the oldest frame is answered in time
      assert (ANSWER_MAX <= BOUND);                    // the bound the places give is the one claimed
    end
  end

endmodule

`default_nettype wire
