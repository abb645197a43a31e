// SPDX-License-Identifier: Apache-2.0
// The ISP-side SRAM reader of SPEC section 7: on `start` it reads `lines`
// lines from each of the two read ports of a dual-ported SRAM, line k from
// left_base + k and right_base + k, and hands them on as the beats of
// SPEC section 2 (left line in bytes 0-63, right in 64-127, tlast on the
// last), one a clock while the sink is ready.
//
// An SRAM answers READ_LATENCY clocks after its enable and cannot be
// stalled, so a read is issued only when the beat it returns has a place:
// `outstanding_q` counts the reads issued and not yet handed on, and never
// exceeds the skid buffer's DEPTH. So under back-pressure no read is lost
// or repeated.
//
// ISSUE_AHEAD picks one of two forms.
//  - 1, the FPGA form: the read issue is a register, decided a clock ahead
//    on the assumption that the sink takes nothing in the clock it issues,
//    and every line lands in the buffer, a ring of READ_LATENCY + 2
//    entries, whose head is the output. The beat then leaves from
//    registers through one multiplexer whose select is a register too, and
//    the sink's tready reaches only flops' D inputs: it never drives the
//    read enables, the address counters or the 1,025-bit datapath. The
//    price is two entries more than the reads in flight (2,050 flip-flops)
//    and a clock of latency, which the start logic gives back.
//  - 0, the ASIC form: a read may also go out in a clock that hands one on,
//    so the issue is logic of registers and that clock's tready; a line
//    that lands while the sink is ready and no older line waits goes
//    straight to the output, and the buffer has READ_LATENCY entries.
//
// The frame's bases and length are taken at `start`; the host may set up
// the next frame while this one is read. The first read goes out the clock
// after the start, which looks at whether the frame has any lines, from
// registers. `start` while busy is ignored and reported on
// `start_ignored` (one clock); `lines` = 0 reads nothing and leaves `busy`
// low.
`default_nettype none

module predstereo_sram_reader #(
    parameter integer ADDR_WIDTH    = 20,  // line address bits: 20 holds the largest legal frame (2^24 - 1 pixels, 798,916 lines)
    parameter integer READ_LATENCY  = 1,   // clocks from a read enable to its rdata: 1 or 2
    parameter integer FANOUT_COPIES = 8,   // copies of the buffer's steering registers, each for 1/FANOUT_COPIES of its 1,025 bits
    parameter integer ISSUE_AHEAD   = 1    // 1: issue registered a clock ahead, beats from a ring of registers (FPGA); 0: issue as logic of tready, bypass (ASIC)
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
  localparam integer RING       = (ISSUE_AHEAD != 0) ? 1 : 0;
  // Skid entries. The ring: the reads in flight, the line on the output,
  // and one for the clock the issue runs ahead. The bypass: the reads in flight.
  localparam integer DEPTH      = (RING != 0) ? READ_LATENCY + 2 : READ_LATENCY;
  localparam integer HEAD_BITS  = (DEPTH > 2) ? 2 : 1;  // bits of an entry index
  localparam integer LAST_INDEX = DEPTH - 1;
  localparam [HEAD_BITS-1:0] LAST_ENTRY  = LAST_INDEX[HEAD_BITS-1:0];  // an entry index wraps after this
  localparam [2:0]           DEPTH_COUNT = DEPTH[2:0];                 // DEPTH at the counters' width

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

  function [HEAD_BITS-1:0] next_entry(input [HEAD_BITS-1:0] index);
    next_entry = (index == LAST_ENTRY) ? {HEAD_BITS{1'b0}} : index + 1'b1;
  endfunction
  function [DEPTH-1:0] one_hot(input [HEAD_BITS-1:0] index);
    integer i;
    begin
      for (i = 0; i < DEPTH; i = i + 1) one_hot[i] = ({{(32-HEAD_BITS){1'b0}}, index} == i);
    end
  endfunction
  function [1:0] widen(input [HEAD_BITS-1:0] index);
    integer i;
    begin
      widen = 2'b00;
      for (i = 0; i < HEAD_BITS; i = i + 1) widen[i] = index[i];
    end
  endfunction

  // ---------------------------------------------------------------- start
  // A start is taken in its clock: the counters, which follow the frame
  // request in every idle clock, hold its settings. In the next,
  // `taken_q`, the frame's length tests, registered from `lines` in every
  // clock, say whether there is anything to read, and if there is the
  // first read goes out then. So the 20-bit zero test ends at a flop
  // instead of running on into the start logic and the read issue.
  reg  busy_q;       // a frame with lines is being read: from the clock after taken_q to its last beat
  reg  taken_q;      // a start was taken in the last clock
  reg  lines_any_q;  // `lines` of the last clock was not 0
  reg  lines_one_q;  // `lines` of the last clock was 1
  wire first    = taken_q && lines_any_q;  // the frame's first read goes out in this clock
  wire busy_now = busy_q || first;
  // While idle the counters follow the frame request in every clock, so
  // their load is one LUT of three registers rather than the start pin's
  // logic fanned out to 60 clock enables.
  wire idle     = !busy_now;
  wire accept   = start && idle;

  reg                  more_q;         // to_issue_q != 0 (from the clock after taken_q)
  reg                  one_q;          // to_issue_q == 1: the next read is the frame's last (from the clock after taken_q)
  reg [ADDR_WIDTH-1:0] to_issue_q;     // lines of the frame not yet read
  reg [ADDR_WIDTH-1:0] addr_l_q, addr_r_q;
  wire                 issue;          // a read goes out in this clock
  reg                  issue_q;        // ISSUE_AHEAD 1: the next clock issues
  reg [2:0]            outstanding_q;  // reads issued and not yet handed on, 0..DEPTH
  reg [2:0]            held_q;         // lines in the skid buffer, 0..DEPTH
  reg [HEAD_BITS-1:0]  head_q;         // the entry holding the oldest line

  // Each read carries its tlast beside it through the SRAM's latency.
  reg [READ_LATENCY-1:0] landing_q;  // [READ_LATENCY-1]: rdata holds a read of this frame now
  reg [READ_LATENCY-1:0] last_q;
  wire                   landing      = landing_q[READ_LATENCY-1];
  wire                   landing_next = (READ_LATENCY == 1) ? issue : landing_q[0];
  wire [BEAT_BITS:0]     landed       = {last_q[READ_LATENCY-1], sram_r_rdata, sram_l_rdata};
  wire                   held_any     = (held_q != 3'd0);

  reg  valid_q;  // tvalid, a register of its own
  assign m_axis_tvalid = valid_q;

  // The next state of the buffer and of the read issue, worked out for
  // either value of the sink's tready; the registers take the one tready
  // picks in a predstereo_pick, so tready ends one LUT before their D
  // inputs. Left to itself, synthesis folds tready into the logic that
  // computes the two answers and into the sink's own handshake logic, and
  // tready, which comes from the block, runs through LUTs spread over the
  // die; the FPGA flow keeps each pick as a boundary it cannot fold across.
  wire more_now  = first || more_q;                // more_q is 0 in a taken_q clock
  wire one_now   = taken_q ? lines_one_q : one_q;  // this clock's read is the frame's last
  wire more_next = issue ? !one_now : more_now;
  wire [2:0]           held_if_ready, held_if_stall;
  wire [HEAD_BITS-1:0] head_if_ready, head_if_stall;
  wire                 issue_if_ready, issue_if_stall;
  wire                 issue_now_if_ready, issue_now_if_stall;
  wire [2:0]           outstanding_if_ready, outstanding_if_stall;
  wire                 valid_if_ready, valid_if_stall;
  wire                 busy_if_ready, busy_if_stall;
  genvar r, e;
  generate
    for (r = 0; r < 2; r = r + 1) begin : g_if_tready
      wire       pops   = valid_q && (r == 1) && held_any;
      // In the bypass form a landing line skips the buffer when it is the one on the output.
      wire       pushes = landing && !(RING == 0 && !held_any && (r == 1));
      wire [2:0] held_then = held_q + {2'b00, pushes} - {2'b00, pops};
      wire [HEAD_BITS-1:0] head_then = pops ? next_entry(head_q) : head_q;
      // This clock's issue: the register, or (ISSUE_AHEAD 0) room now or a line handed on.
      wire       issue_now = (RING != 0) ? (issue_q || first) : more_now && (outstanding_q < DEPTH_COUNT || (valid_q && (r == 1)));
      wire [2:0] outstanding_then = outstanding_q + {2'b00, issue_now} - {2'b00, valid_q && (r == 1)};
      // The next clock issues if the frame has lines left and, should the
      // sink take nothing then, its line still has a place.
      wire       issue_then = !rst && more_next && (outstanding_then < DEPTH_COUNT);
      // The ring's output is always the head entry; the bypass's may be the landing line.
      wire       valid_then = (held_then != 3'd0) || (RING == 0 && landing_next);
      // busy falls in the clock its last beat is handed on.
      wire       busy_then  = taken_q ? lines_any_q : busy_q && !(valid_q && (r == 1) && m_axis_tlast);
      if (r == 1) begin : g_ready
        assign {valid_if_ready, busy_if_ready} = {valid_then, busy_then};
        assign {held_if_ready, head_if_ready} = {held_then, head_then};
        assign {issue_if_ready, outstanding_if_ready, issue_now_if_ready} = {issue_then, outstanding_then, issue_now};
      end else begin : g_stall
        assign {valid_if_stall, busy_if_stall} = {valid_then, busy_then};
        assign {held_if_stall, head_if_stall} = {held_then, head_then};
        assign {issue_if_stall, outstanding_if_stall, issue_now_if_stall} = {issue_then, outstanding_then, issue_now};
      end
    end
  endgenerate
  wire [2:0]           held_next, outstanding_next;
  wire [HEAD_BITS-1:0] head_next;
  wire                 issue_next, valid_next, busy_next, issue_now_picked;
  predstereo_pick #(
      .WIDTH(10 + HEAD_BITS)
  ) u_pick_next (
      .sel    (m_axis_tready),
      .if_one ({held_if_ready, outstanding_if_ready, head_if_ready, issue_if_ready, valid_if_ready, busy_if_ready, issue_now_if_ready}),
      .if_zero({held_if_stall, outstanding_if_stall, head_if_stall, issue_if_stall, valid_if_stall, busy_if_stall, issue_now_if_stall}),
      .picked ({held_next, outstanding_next, head_next, issue_next, valid_next, busy_next, issue_now_picked})
  );
  // ISSUE_AHEAD 1: issue_q, taken in the clock before, or a frame's first
  // read. ISSUE_AHEAD 0: one LUT of registers and tready
  // (`predstereo_top`'s tready is one LUT of its registers).
  assign issue = (RING != 0) ? (issue_q || first) : issue_now_picked;

  // The entries as words, built from the slices: nothing here reads them,
  // the proof does (formal/sram_reader.sby probes them).
  /* verilator lint_off UNUSEDSIGNAL */
  wire [BEAT_BITS:0] skid_0, skid_1, skid_2, skid_3;
  /* verilator lint_on UNUSEDSIGNAL */

  // The side band (the two status bytes and tlast) is steered apart from
  // the other 1,008 bits. A sink may decode these bits as they arrive
  // (predstereo_top's line interface does, a clock ahead of its beat
  // register), so they leave the reader from registers or one multiplexer
  // from them.
  localparam integer SIDE_BITS = 17;
  localparam integer STATUS_L  = BEAT_BITS / 2 - 8;  // lowest bit of the left line's status byte
  localparam integer STATUS_R  = BEAT_BITS - 8;      // lowest bit of the right line's status byte (tlast above it)
  wire [SIDE_BITS-1:0] side_landed = {landed[BEAT_BITS:STATUS_R], landed[STATUS_L +: 8]};
  wire [SIDE_BITS-1:0] side_out;
  wire [BEAT_BITS:0]   out_slices;  // the output as the slices multiplex it

  genvar c;
  generate
    if (RING != 0) begin : g_ring
      // ------------------------------------------------------ ring buffer
      // Every line is written at the tail, which moves only with landings,
      // so the write enables are registers of the read pipeline alone. The
      // output is the head's entry; the head moves with pops, and its
      // one-hot copies, each beside a slice, are the only thing tready
      // reaches in the 1,025-bit datapath.
      // The write enables' copies sit by the slices, far from the control,
      // so their D is one LUT of registers: the entry the next clock's line
      // goes to is kept one-hot a clock ahead (`tail_ahead_hot_q`).
      reg  [HEAD_BITS-1:0] tail_q;            // the entry the next landing line goes to: head + held
      reg  [DEPTH-1:0]     tail_ahead_hot_q;  // one-hot, tail_q + landing: where the next clock's line goes
      wire [HEAD_BITS-1:0] tail_next  = landing ? next_entry(tail_q) : tail_q;
      wire [HEAD_BITS-1:0] tail_ahead = landing_next ? next_entry(tail_next) : tail_next;
      wire [DEPTH-1:0] write_hot_next;
      for (e = 0; e < DEPTH; e = e + 1) begin : g_hot
        assign write_hot_next[e] = !rst && landing_next && tail_ahead_hot_q[e];
      end
      always @(posedge clk) begin
        if (rst) begin
          tail_q           <= {HEAD_BITS{1'b0}};
          tail_ahead_hot_q <= {{(DEPTH-1){1'b0}}, 1'b1};
        end else begin
          tail_q <= tail_next;
          tail_ahead_hot_q <= one_hot(tail_ahead);
        end
      end

      wire [DEPTH*FANOUT_COPIES-1:0] write_copies;  // per copy: the entries that take the landing line
      predstereo_copies #(
          .WIDTH (DEPTH),
          .COPIES(FANOUT_COPIES)
      ) u_write (
          .clk(clk),
          .d  (write_hot_next),
          .q  (write_copies)
      );

      // The head, one-hot, in a copy per slice that moves itself on a pop:
      // tready picks between its own bits moved (if a line is on the
      // output) and its own bits, one LUT before the flop.
      wire [DEPTH*FANOUT_COPIES-1:0] head_copies;
      for (c = 0; c < FANOUT_COPIES; c = c + 1) begin : g_head
        (* keep *) reg [DEPTH-1:0] head_hot_q;
        wire [DEPTH-1:0] moved = valid_q ? {head_hot_q[DEPTH-2:0], head_hot_q[DEPTH-1]} : head_hot_q;
        wire [DEPTH-1:0] head_hot_next;
        predstereo_pick #(
            .WIDTH(DEPTH)
        ) u_pick_head (
            .sel    (m_axis_tready),
            .if_one (moved),
            .if_zero(head_hot_q),
            .picked (head_hot_next)
        );
        (* keep *) always @(posedge clk) begin
          if (rst) head_hot_q <= {{(DEPTH-1){1'b0}}, 1'b1};
          else     head_hot_q <= head_hot_next;
        end
        assign head_copies[DEPTH*c +: DEPTH] = head_hot_q;
      end
      /* verilator lint_off UNUSEDSIGNAL */
      wire [2*DEPTH-1:0] hot = {write_copies[DEPTH-1:0], head_copies[DEPTH-1:0]};  // copy 0, for the proof
      /* verilator lint_on UNUSEDSIGNAL */

      for (c = 0; c < FANOUT_COPIES; c = c + 1) begin : g_slice
        localparam integer LO = c * (BEAT_BITS + 1) / FANOUT_COPIES;
        localparam integer HI = (c + 1) * (BEAT_BITS + 1) / FANOUT_COPIES - 1;
        wire [DEPTH-1:0] write_hot = write_copies[DEPTH*c +: DEPTH];
        wire [DEPTH-1:0] head_hot  = head_copies[DEPTH*c +: DEPTH];
        wire [HI-LO:0] entry [0:3];
        wire [HI-LO:0] picked [0:3];  // entry e if it is the head, else 0
        for (e = 0; e < 4; e = e + 1) begin : g_entry
          if (e < DEPTH) begin : g_kept
            reg [HI-LO:0] entry_q;
            always @(posedge clk) begin
              if (write_hot[e]) entry_q <= landed[HI:LO];
            end
            assign entry[e]  = entry_q;
            assign picked[e] = entry_q & {(HI-LO+1){head_hot[e]}};
          end else begin : g_absent
            assign entry[e]  = {(HI-LO+1){1'b0}};
            assign picked[e] = {(HI-LO+1){1'b0}};
          end
        end
        assign skid_0[HI:LO]     = entry[0];
        assign skid_1[HI:LO]     = entry[1];
        assign skid_2[HI:LO]     = entry[2];
        assign skid_3[HI:LO]     = entry[3];
        assign out_slices[HI:LO] = picked[0] | picked[1] | picked[2] | picked[3];
      end

      // The side band has a queue of its own, a shift register whose first
      // place is the head's: the same lines as the ring, in order, so the
      // bits a sink decodes on arrival leave from a register, and each place
      // takes the one behind it (on a pop), itself, or the landing line, two
      // LUTs with tready in the second. A place no line holds takes the
      // landing line whatever it is; only the place at the fill keeps it.
      wire [SIDE_BITS-1:0] side_place [0:DEPTH];
      // Place e holds a line (e < held_q), registered: the fill as a
      // thermometer, so the places' multiplexers read flops, not a compare.
      reg  [DEPTH-1:0] filled_q;
      wire [DEPTH-1:0] filled_if_ready, filled_if_stall, filled_next;
      /* verilator lint_off UNUSEDSIGNAL */
      wire [DEPTH:0]   filled = {1'b0, filled_q};  // no line is behind the last place; [0] has none before it
      wire [DEPTH:0]   filled_before = {filled_q, 1'b1};  // [e]: place e - 1 holds a line (there is always room before the first)
      /* verilator lint_on UNUSEDSIGNAL */
      // The thermometer moves itself: up a place when a line lands and none
      // is taken, down one when one is taken and none lands.
      for (e = 0; e < DEPTH; e = e + 1) begin : g_filled
        assign filled_if_ready[e] = (landing && !valid_q) ? filled_before[e] : (!landing && valid_q) ? filled[e+1] : filled_q[e];
        assign filled_if_stall[e] = landing ? filled_before[e] : filled_q[e];
      end
      predstereo_pick #(
          .WIDTH(DEPTH)
      ) u_pick_filled (
          .sel    (m_axis_tready),
          .if_one (filled_if_ready),
          .if_zero(filled_if_stall),
          .picked (filled_next)
      );
      always @(posedge clk) begin
        if (rst) filled_q <= {DEPTH{1'b0}};
        else     filled_q <= filled_next;
      end
      for (e = 0; e < DEPTH; e = e + 1) begin : g_side
        reg  [SIDE_BITS-1:0] side_q;
        // With no line on the output both are the landing line, so the taken case needs no tvalid.
        wire [SIDE_BITS-1:0] side_if_taken = filled[e+1] ? side_place[e+1] : side_landed;
        wire [SIDE_BITS-1:0] side_if_kept  = filled_q[e] ? side_q : side_landed;
        wire [SIDE_BITS-1:0] side_next;
        predstereo_pick #(
            .WIDTH(SIDE_BITS)
        ) u_pick_side (
            .sel    (m_axis_tready),
            .if_one (side_if_taken),
            .if_zero(side_if_kept),
            .picked (side_next)
        );
        always @(posedge clk) begin
          side_q <= side_next;
        end
        assign side_place[e] = side_q;
      end
      assign side_place[DEPTH] = side_landed;
      /* verilator lint_off UNUSEDSIGNAL */
      wire [4*SIDE_BITS-1:0] side_queue;  // the places, first lowest, for the proof
      /* verilator lint_on UNUSEDSIGNAL */
      for (e = 0; e < 4; e = e + 1) begin : g_side_probe
        assign side_queue[SIDE_BITS*e +: SIDE_BITS] = (e < DEPTH) ? side_place[e] : {SIDE_BITS{1'b0}};
      end
      assign side_out = side_place[0];
    end else begin : g_bypass
      // --------------------------------------------------- bypass buffer
      // What steers the entries and the output multiplexer (which entries
      // take the landing line, whether the output is the buffer's head or
      // the SRAM's data, and which entry is the head) comes from registers
      // in FANOUT_COPIES copies, each for a slice of the bits (the steering
      // for either value of tready and a copy of tready): no logic and no
      // single flop drives all 1,025. A free entry takes the landing line
      // in every clock, so no entry's enable waits for tready: the line is
      // kept by the entry becoming busy.
      localparam integer STEER_BITS = DEPTH + 1 + HEAD_BITS;  // per copy: each entry takes the landing line, the output is the head, the head
      wire [STEER_BITS-1:0] steer_if_ready, steer_if_stall;
      for (r = 0; r < 2; r = r + 1) begin : g_steer_if_tready
        wire [2:0]           held_then = (r == 1) ? held_if_ready : held_if_stall;
        wire [HEAD_BITS-1:0] head_then = (r == 1) ? head_if_ready : head_if_stall;
        wire [1:0]           head_wide = widen(head_then);
        wire [DEPTH-1:0]     take_then;  // entry e is free: it takes the landing line
        for (e = 0; e < DEPTH; e = e + 1) begin : g_entry
          // Entry e holds the line at position (e - head) of the buffer.
          localparam [1:0] ENTRY = e;
          wire [1:0] position = (ENTRY >= head_wide) ? ENTRY - head_wide : ENTRY + DEPTH_COUNT[1:0] - head_wide;
          assign take_then[e] = rst || !({1'b0, position} < held_then);
        end
        wire [STEER_BITS-1:0] steering = {take_then, !rst && (held_then != 3'd0), rst ? {HEAD_BITS{1'b0}} : head_then};
        if (r == 1) begin : g_ready
          assign steer_if_ready = steering;
        end else begin : g_stall
          assign steer_if_stall = steering;
        end
      end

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

      for (c = 0; c < FANOUT_COPIES; c = c + 1) begin : g_slice
        localparam integer LO = c * (BEAT_BITS + 1) / FANOUT_COPIES;
        localparam integer HI = (c + 1) * (BEAT_BITS + 1) / FANOUT_COPIES - 1;
        wire [2*STEER_BITS:0] choices = steer_choices[(2*STEER_BITS+1)*c +: 2*STEER_BITS+1];
        assign steer[STEER_BITS*c +: STEER_BITS] = choices[2*STEER_BITS] ? choices[2*STEER_BITS-1:STEER_BITS] : choices[STEER_BITS-1:0];
        wire [DEPTH-1:0]     take        = steer[STEER_BITS*c + HEAD_BITS + 1 +: DEPTH];
        wire                 from_buffer = steer[STEER_BITS*c + HEAD_BITS];
        wire [HEAD_BITS-1:0] head        = steer[STEER_BITS*c +: HEAD_BITS];
        wire [HI-LO:0] entry [0:1];
        for (e = 0; e < 2; e = e + 1) begin : g_entry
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
        assign out_slices[HI:LO] = !from_buffer ? landed[HI:LO] : (widen(head) == 2'd0) ? entry[0] : entry[1];
      end
      assign skid_2 = {(BEAT_BITS + 1){1'b0}};
      assign skid_3 = {(BEAT_BITS + 1){1'b0}};

      // The side band's steering register takes its value through the
      // tready choice before the register rather than after it; the 17
      // multiplexers are its only load, so it can sit beside them and the sink.
      reg  [HEAD_BITS:0] side_steer_q;  // {the output is the buffer's head, the head}
      wire [HEAD_BITS:0] side_steer_next;
      predstereo_pick #(
          .WIDTH(HEAD_BITS + 1)
      ) u_pick_side (
          .sel    (m_axis_tready),
          .if_one (steer_if_ready[HEAD_BITS:0]),
          .if_zero(steer_if_stall[HEAD_BITS:0]),
          .picked (side_steer_next)
      );
      always @(posedge clk) begin
        side_steer_q <= side_steer_next;
      end
      wire [SIDE_BITS-1:0] side_0 = {skid_0[BEAT_BITS:STATUS_R], skid_0[STATUS_L +: 8]};
      wire [SIDE_BITS-1:0] side_1 = {skid_1[BEAT_BITS:STATUS_R], skid_1[STATUS_L +: 8]};
      assign side_out = !side_steer_q[HEAD_BITS] ? side_landed : (widen(side_steer_q[HEAD_BITS-1:0]) == 2'd0) ? side_0 : side_1;
    end
  endgenerate

  wire [BEAT_BITS:0] out_word = {side_out[SIDE_BITS-1:8], out_slices[STATUS_R-1:STATUS_L+8], side_out[7:0], out_slices[STATUS_L-1:0]};
  assign m_axis_tdata = out_word[BEAT_BITS-1:0];
  assign m_axis_tlast = out_word[BEAT_BITS];
  // The slices' own multiplexers for the side band go unused.
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused_side_slices = ^{out_slices[BEAT_BITS:STATUS_R], out_slices[STATUS_L +: 8]};
  /* verilator lint_on UNUSEDSIGNAL */

  // ---------------------------------------------------------------- reads
  always @(posedge clk) begin
    if (rst) begin
      busy_q        <= 1'b0;
      taken_q       <= 1'b0;
      more_q        <= 1'b0;
      one_q         <= 1'b0;
      to_issue_q    <= {ADDR_WIDTH{1'b0}};
      issue_q       <= 1'b0;
      outstanding_q <= 3'd0;
      held_q        <= 3'd0;
      head_q        <= {HEAD_BITS{1'b0}};
      valid_q       <= 1'b0;
    end else begin
      taken_q <= accept;
      busy_q  <= busy_next;
      if (issue) one_q <= (to_issue_q == {{(ADDR_WIDTH-2){1'b0}}, 2'b10});
      if (idle)         to_issue_q <= lines;
      else if (issue)   to_issue_q <= to_issue_q - 1'b1;
      more_q        <= more_next;
      issue_q       <= (RING != 0) && issue_next;
      outstanding_q <= outstanding_next;
      held_q        <= held_next;
      head_q        <= head_next;
      valid_q       <= valid_next;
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
        last_q    <= one_now;
      end
    end else begin : g_latency_2
      always @(posedge clk) begin
        landing_q <= rst ? 2'b00 : {landing_q[0], issue};
        last_q    <= {last_q[0], one_now};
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
