// The ISP-side SRAM reader of SPEC section 7: on `start` it reads `lines`
// lines from each of the two read ports of a dual-ported SRAM, line k from
// left_base + k and right_base + k, and hands them on as the beats of
// SPEC section 2 (left line in bytes 0-63, right in 64-127, tlast on the
// last), one a clock while the sink is ready.
//
// An SRAM answers READ_LATENCY clocks after its enable and cannot be
// stalled, so a read is issued only when the beat it returns has a place:
// `outstanding_q` counts the reads issued and not yet handed on, and never
// exceeds the skid buffer's DEPTH. A line that lands while the sink is
// ready and no older line waits goes straight to the output; otherwise it
// goes into the buffer, which is therefore never full when a line lands.
// So under back-pressure no read is lost or repeated.
//
// ISSUE_AHEAD picks how a read is issued. At 1 (the FPGA form) the read
// issue is a register, decided a clock ahead on the assumption that the
// sink takes nothing in the clock it issues: the sink's tready then
// reaches only flops' D inputs, never the read enables or the address
// counters. The price is one buffer entry more than the reads in flight
// (DEPTH = READ_LATENCY + 1), 1,025 flip-flops, which keeps one line a
// clock at full speed. At 0 (the ASIC form) a read may also go out in a
// clock that hands one on, so the issue is logic of registers and that
// clock's tready, and DEPTH = READ_LATENCY.
//
// The frame's bases and length are taken at `start`; the host may set up
// the next frame while this one is read. The first read goes out two
// clocks after the start: the clock after it looks at whether the frame
// has any lines, from registers. `start` while busy is ignored and
// reported on `start_ignored` (one clock); `lines` = 0 reads nothing and
// leaves `busy` low.
`default_nettype none

module predstereo_sram_reader #(
    parameter integer ADDR_WIDTH   = 20,  // line address bits: 20 holds the largest legal frame (2^24 - 1 pixels, 798,916 lines)
    parameter integer READ_LATENCY = 1,   // clocks from a read enable to its rdata: 1 or 2
    parameter integer FANOUT_COPIES = 8,  // copies of the skid buffer's steering registers, each for 1/FANOUT_COPIES of its 1,025 bits
    parameter integer ISSUE_AHEAD   = 1   // 1: read issue registered a clock ahead, one skid entry more (FPGA); 0: issue as logic of tready (ASIC)
) (
    input  wire                  clk,
    input  wire                  rst,
    // Frame request
    input  wire                  start,
    input  wire [ADDR_WIDTH-1:0] left_base,
    input  wire [ADDR_WIDTH-1:0] right_base,
    input  wire [ADDR_WIDTH-1:0] lines,
    output wire                  busy,
    output wire                  start_ignored,
    // The two SRAM read ports
    output wire                  sram_l_en,
    output wire [ADDR_WIDTH-1:0] sram_l_addr,
    input  wire [511:0]          sram_l_rdata,
    output wire                  sram_r_en,
    output wire [ADDR_WIDTH-1:0] sram_r_addr,
    input  wire [511:0]          sram_r_rdata,
    // Beats (SPEC section 2)
    output wire [1023:0]         m_axis_tdata,
    output wire                  m_axis_tvalid,
    input  wire                  m_axis_tready,
    output wire                  m_axis_tlast
);

  localparam integer BEAT_BITS  = 1024;
  localparam integer DEPTH      = READ_LATENCY + ISSUE_AHEAD;  // skid entries: the reads in flight, and one for the clock issue runs ahead
  localparam integer HEAD_BITS  = (DEPTH > 2) ? 2 : 1;      // bits of the buffer's head index
  localparam integer STEER_BITS = DEPTH + 1 + HEAD_BITS;    // per copy: each entry takes the landing line, the output is the head, the head
  localparam integer LAST_INDEX = DEPTH - 1;
  localparam [HEAD_BITS-1:0] LAST_ENTRY  = LAST_INDEX[HEAD_BITS-1:0];  // the head index wraps after this
  localparam [1:0]           DEPTH_COUNT = DEPTH[1:0];                 // DEPTH at the counters' width

  generate
    if (READ_LATENCY < 1 || READ_LATENCY > 2) begin : g_bad_latency
      predstereo_parameter_error_READ_LATENCY_must_be_1_or_2 u_error ();
    end
    if (FANOUT_COPIES < 1 || FANOUT_COPIES > 64) begin : g_bad_copies
      predstereo_parameter_error_FANOUT_COPIES_must_be_1_to_64 u_error ();
    end
    if (ISSUE_AHEAD < 0 || ISSUE_AHEAD > 1) begin : g_bad_issue
      predstereo_parameter_error_ISSUE_AHEAD_must_be_0_or_1 u_error ();
    end
    if (ADDR_WIDTH < 2 || ADDR_WIDTH > 32) begin : g_bad_addr_width  // 2: to_issue_q is compared with 2
      predstereo_parameter_error_ADDR_WIDTH_must_be_2_to_32 u_error ();
    end
  endgenerate

  // ---------------------------------------------------------------- start
  // A start is taken in its clock (the counters load the frame's bases and
  // length); in the next, `taken_q`, the frame's length tests, registered
  // from `lines` in every clock, say whether there is anything to read.
  // So the 20-bit zero test ends at a flop instead of running on into the
  // start logic.
  reg busy_q;         // a frame with lines is being read: from the clock after taken_q to its last beat
  reg taken_q;        // a start was taken in the last clock
  reg lines_any_q;    // `lines` of the last clock was not 0
  reg lines_one_q;    // `lines` of the last clock was 1
  wire busy_now = busy_q || (taken_q && lines_any_q);
  wire accept   = start && !busy_now;
  // While idle the counters follow the frame request in every clock, so
  // they hold the start clock's settings when a start is taken, and their
  // load is one LUT of registers rather than the start pin's logic fanned
  // out to 60 clock enables. After a frame of no lines they simply go on
  // following it: nothing reads them until a frame with lines is taken.
  wire idle     = !busy_now;

  reg                  more_q;         // to_issue_q != 0 (from the clock after taken_q)
  reg                  one_q;          // to_issue_q == 1: the next read is the frame's last
  reg [ADDR_WIDTH-1:0] to_issue_q;     // lines of the frame not yet read
  reg [ADDR_WIDTH-1:0] addr_l_q, addr_r_q;
  wire                 issue;          // a read goes out in this clock
  reg                  issue_q;        // ISSUE_AHEAD 1: the next clock issues
  reg [1:0]            outstanding_q;  // reads issued and not yet handed on, 0..DEPTH
  reg [1:0]            held_q;         // lines in the skid buffer, 0..DEPTH
  reg [HEAD_BITS-1:0]  head_q;         // the entry holding the oldest line

  // Each read carries its tlast beside it through the SRAM's latency.
  reg [READ_LATENCY-1:0] landing_q;  // [READ_LATENCY-1]: rdata holds a read of this frame now
  reg [READ_LATENCY-1:0] last_q;

  // --------------------------------------------------------------- output
  // The skid entries and the output multiplexer are 1,025 bits wide. What
  // steers them (which entries take the landing line, whether the output
  // is the buffer's head or the SRAM's data, and which entry is the head)
  // comes from registers in FANOUT_COPIES copies, each for a slice of the
  // bits (the steering for either value of tready and a copy of tready,
  // below): no logic and no single flop drives all 1,025. A free entry
  // takes the landing line in every clock, so no entry's enable waits for
  // tready: the line is kept by the entry becoming busy.
  wire                    landing  = landing_q[READ_LATENCY-1];
  wire [BEAT_BITS:0]      landed   = {last_q[READ_LATENCY-1], sram_r_rdata, sram_l_rdata};
  wire                    held_any = (held_q != 2'd0);
  wire [BEAT_BITS:0]      out_word;
  wire [BEAT_BITS:0]      out_slices;  // the output as the slices multiplex it

  // tvalid is held_any || landing, kept as a register of its own.
  reg  valid_q;
  assign m_axis_tvalid = valid_q;
  assign m_axis_tdata  = out_word[BEAT_BITS-1:0];
  assign m_axis_tlast  = out_word[BEAT_BITS];

  wire pop = m_axis_tvalid && m_axis_tready;

  // The next state of the buffer and of the read issue, worked out for
  // either value of the sink's tready; the registers take the one tready
  // picks, so tready ends one LUT before their D inputs.
  //
  // The buffer's steering is registered for either value too, in copies
  // beside a registered copy of tready itself, and each slice picks
  // between the two in the next clock. So the sink's tready, which comes
  // from beside the datapath while the copies sit by the 1,025-bit
  // slices, ends its route at flops' D inputs with no logic after it.
  function [1:0] widen_head(input [HEAD_BITS-1:0] head);
    integer i;
    begin
      widen_head = 2'b00;
      for (i = 0; i < HEAD_BITS; i = i + 1) widen_head[i] = head[i];
    end
  endfunction

  wire more_next = taken_q ? lines_any_q : (issue ? !one_q : more_q);
  wire [1:0]            held_if_ready, held_if_stall;
  wire [HEAD_BITS-1:0]  head_if_ready, head_if_stall;
  wire                  issue_if_ready, issue_if_stall;
  wire                  issue_now_if_ready, issue_now_if_stall;
  wire [1:0]            outstanding_if_ready, outstanding_if_stall;
  wire [STEER_BITS-1:0] steer_if_ready, steer_if_stall;
  genvar r, e;
  generate
    for (r = 0; r < 2; r = r + 1) begin : g_if_tready
      wire       pops      = valid_q && (r == 1) && held_any;
      // A landing line bypasses the buffer only when it is the one on the output.
      wire       pushes    = landing && !(!held_any && (r == 1));
      wire [1:0] held_then = held_q + {1'b0, pushes} - {1'b0, pops};
      wire [HEAD_BITS-1:0] head_then = !pops ? head_q : (head_q == LAST_ENTRY) ? {HEAD_BITS{1'b0}} : head_q + 1'b1;
      wire [1:0] head_wide = widen_head(head_then);
      // This clock's issue: the register, or (ISSUE_AHEAD 0) room now or a line handed on.
      wire       issue_now  = (ISSUE_AHEAD != 0) ? issue_q : more_q && (outstanding_q < DEPTH_COUNT || (valid_q && (r == 1)));
      wire [1:0] outstanding_then = outstanding_q + {1'b0, issue_now} - {1'b0, valid_q && (r == 1)};
      // The next clock issues if the frame has lines left and, should the
      // sink take nothing then, its line still has a place.
      wire       issue_then = !rst && more_next && (outstanding_then < DEPTH_COUNT);
      wire [DEPTH-1:0] take_then;  // entry e is free: it takes the landing line
      for (e = 0; e < DEPTH; e = e + 1) begin : g_entry
        // Entry e holds the line at position (e - head) of the buffer.
        localparam [1:0] ENTRY = e;
        wire [1:0] position = (ENTRY >= head_wide) ? ENTRY - head_wide : ENTRY + DEPTH_COUNT - head_wide;
        assign take_then[e] = rst || !(position < held_then);
      end
      wire [STEER_BITS-1:0] steering = {take_then, !rst && (held_then != 2'd0), rst ? {HEAD_BITS{1'b0}} : head_then};
      if (r == 1) begin : g_ready
        assign {held_if_ready, head_if_ready, steer_if_ready} = {held_then, head_then, steering};
        assign {issue_if_ready, outstanding_if_ready, issue_now_if_ready} = {issue_then, outstanding_then, issue_now};
      end else begin : g_stall
        assign {held_if_stall, head_if_stall, steer_if_stall} = {held_then, head_then, steering};
        assign {issue_if_stall, outstanding_if_stall, issue_now_if_stall} = {issue_then, outstanding_then, issue_now};
      end
    end
  endgenerate
  wire [1:0]           held_next        = m_axis_tready ? held_if_ready : held_if_stall;
  wire [HEAD_BITS-1:0] head_next        = m_axis_tready ? head_if_ready : head_if_stall;
  wire                 issue_next       = m_axis_tready ? issue_if_ready : issue_if_stall;
  // ISSUE_AHEAD 1: issue_q, taken in the clock before. ISSUE_AHEAD 0: one
  // LUT of registers and tready (`predstereo_top`'s tready is one LUT of
  // its registers).
  assign issue = (ISSUE_AHEAD != 0) ? issue_q : (m_axis_tready ? issue_now_if_ready : issue_now_if_stall);
  wire [1:0]           outstanding_next = m_axis_tready ? outstanding_if_ready : outstanding_if_stall;

  wire [(2*STEER_BITS+1)*FANOUT_COPIES-1:0] steer_choices;  // per copy: tready, steering if it was 1, steering if it was 0
  predstereo_copies #(
      .WIDTH (2 * STEER_BITS + 1),
      .COPIES(FANOUT_COPIES)
  ) u_steer (
      .clk(clk),
      .d  ({m_axis_tready, steer_if_ready, steer_if_stall}),
      .q  (steer_choices)
  );
  wire [STEER_BITS*FANOUT_COPIES-1:0] steer;

  // The entries as words, built from the slices: nothing here reads them,
  // the proof does (formal/sram_reader.sby probes them).
  /* verilator lint_off UNUSEDSIGNAL */
  wire [BEAT_BITS:0] skid_0, skid_1, skid_2;
  /* verilator lint_on UNUSEDSIGNAL */

  genvar c;
  generate
    for (c = 0; c < FANOUT_COPIES; c = c + 1) begin : g_slice
      localparam integer LO = c * (BEAT_BITS + 1) / FANOUT_COPIES;
      localparam integer HI = (c + 1) * (BEAT_BITS + 1) / FANOUT_COPIES - 1;
      wire [2*STEER_BITS:0] choices = steer_choices[(2*STEER_BITS+1)*c +: 2*STEER_BITS+1];
      assign steer[STEER_BITS*c +: STEER_BITS] = choices[2*STEER_BITS] ? choices[2*STEER_BITS-1:STEER_BITS] : choices[STEER_BITS-1:0];
      wire [DEPTH-1:0]     take        = steer[STEER_BITS*c + HEAD_BITS + 1 +: DEPTH];
      wire                 from_buffer = steer[STEER_BITS*c + HEAD_BITS];
      wire [HEAD_BITS-1:0] head        = steer[STEER_BITS*c +: HEAD_BITS];
      wire [HI-LO:0] entry [0:2];
      for (e = 0; e < 3; e = e + 1) begin : g_entry
        if (e < DEPTH) begin : g_kept
          reg [HI-LO:0] entry_q;
          always @(posedge clk) begin
            if (take[e]) entry_q <= landed[HI:LO];
          end
          assign entry[e] = entry_q;
        end else begin : g_absent
          assign entry[e] = {(HI-LO+1){1'b0}};
        end
      end
      assign skid_0[HI:LO]     = entry[0];
      assign skid_1[HI:LO]     = entry[1];
      assign skid_2[HI:LO]     = entry[2];
      wire [1:0] head_wide = widen_head(head);
      assign out_slices[HI:LO] = !from_buffer ? landed[HI:LO] : (head_wide == 2'd0) ? entry[0] : (head_wide == 2'd1) ? entry[1] : entry[2];
    end
  endgenerate

  // The side band (the two status bytes and tlast) is multiplexed apart
  // from the slices, by a steering register of its own that takes its value
  // through the tready choice before the register rather than after it. A
  // sink may decode these bits as they arrive (predstereo_top's line
  // interface does, a clock ahead of its beat register), so they leave the
  // reader one multiplexer from registers; the 17 multiplexers are the
  // register's only load, so it can sit beside them and the sink.
  localparam integer SIDE_BITS = 17;
  localparam integer STATUS_L  = BEAT_BITS / 2 - 8;  // lowest bit of the left line's status byte
  localparam integer STATUS_R  = BEAT_BITS - 8;      // lowest bit of the right line's status byte (tlast above it)
  reg  [HEAD_BITS:0]   side_steer_q;  // {the output is the buffer's head, the head}
  always @(posedge clk) begin
    side_steer_q <= m_axis_tready ? steer_if_ready[HEAD_BITS:0] : steer_if_stall[HEAD_BITS:0];
  end
  wire [SIDE_BITS-1:0] side_landed = {landed[BEAT_BITS:STATUS_R], landed[STATUS_L +: 8]};
  wire [SIDE_BITS-1:0] side_0      = {skid_0[BEAT_BITS:STATUS_R], skid_0[STATUS_L +: 8]};
  wire [SIDE_BITS-1:0] side_1      = {skid_1[BEAT_BITS:STATUS_R], skid_1[STATUS_L +: 8]};
  wire [SIDE_BITS-1:0] side_2      = {skid_2[BEAT_BITS:STATUS_R], skid_2[STATUS_L +: 8]};
  wire [1:0]           side_head   = widen_head(side_steer_q[HEAD_BITS-1:0]);
  wire [SIDE_BITS-1:0] side_out    = !side_steer_q[HEAD_BITS] ? side_landed :
                                     (side_head == 2'd0) ? side_0 : (side_head == 2'd1) ? side_1 : side_2;

  assign out_word = {side_out[SIDE_BITS-1:8], out_slices[STATUS_R-1:STATUS_L+8], side_out[7:0], out_slices[STATUS_L-1:0]};
  // The slices' own multiplexers for the side band go unused.
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused_side_slices = ^{out_slices[BEAT_BITS:STATUS_R], out_slices[STATUS_L +: 8]};
  /* verilator lint_on UNUSEDSIGNAL */

  // ---------------------------------------------------------------- reads
  // The landing pipeline: a read issued now lands READ_LATENCY clocks on.
  wire landing_next = (READ_LATENCY == 1) ? issue : landing_q[0];

  always @(posedge clk) begin
    if (rst) begin
      busy_q        <= 1'b0;
      taken_q       <= 1'b0;
      more_q        <= 1'b0;
      one_q         <= 1'b0;
      to_issue_q    <= {ADDR_WIDTH{1'b0}};
      issue_q       <= 1'b0;
      outstanding_q <= 2'd0;
      held_q        <= 2'd0;
      head_q        <= {HEAD_BITS{1'b0}};
      valid_q       <= 1'b0;
    end else begin
      taken_q <= accept;
      if (taken_q) begin
        busy_q <= lines_any_q;
        one_q  <= lines_one_q;
      end else begin
        if (pop && m_axis_tlast) busy_q <= 1'b0;
        if (issue) one_q <= (to_issue_q == {{(ADDR_WIDTH-2){1'b0}}, 2'b10});
      end
      more_q <= more_next;
      if (idle)         to_issue_q <= lines;
      else if (issue)   to_issue_q <= to_issue_q - 1'b1;
      issue_q       <= (ISSUE_AHEAD != 0) && issue_next;
      outstanding_q <= outstanding_next;
      held_q        <= held_next;
      head_q        <= head_next;
      valid_q       <= (held_next != 2'd0) || landing_next;
    end
  end

  always @(posedge clk) begin
    lines_any_q <= (lines != {ADDR_WIDTH{1'b0}});
    lines_one_q <= (lines == {{(ADDR_WIDTH-1){1'b0}}, 1'b1});
  end

  always @(posedge clk) begin
    if (idle) begin
      addr_l_q <= left_base;
      addr_r_q <= right_base;
    end else if (issue) begin
      addr_l_q <= addr_l_q + 1'b1;
      addr_r_q <= addr_r_q + 1'b1;
    end
  end

  // The read's valid and tlast bits, shifted through the SRAM's latency.
  generate
    if (READ_LATENCY == 1) begin : g_latency_1
      always @(posedge clk) begin
        landing_q <= rst ? 1'b0 : issue;
        last_q    <= one_q;
      end
    end else begin : g_latency_2
      always @(posedge clk) begin
        landing_q <= rst ? 2'b00 : {landing_q[0], issue};
        last_q    <= {last_q[0], one_q};
      end
    end
  endgenerate

  assign busy          = busy_now;
  assign start_ignored = start && busy_now;
  assign sram_l_en     = issue;
  assign sram_r_en     = issue;
  assign sram_l_addr   = addr_l_q;
  assign sram_r_addr   = addr_r_q;

endmodule

`default_nettype wire
