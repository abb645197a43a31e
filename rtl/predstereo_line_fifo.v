// SPDX-License-Identifier: Apache-2.0
// A small FIFO of wide lines for a source that cannot be stalled (an SRAM
// answering its reads): the writer keeps its own credit count and never
// pushes into a full buffer, and says a clock ahead that a line will land
// (`push_next`), so tvalid and the write enables are registers.
//
// The output handshake is valid/ready. Every next state that the sink's
// `m_ready` reaches is worked out for both of its values, as functions of
// `ready`, and picked in a predstereo_pick, so m_ready ends one LUT before
// each flop; the wide steering is kept in COPIES registered copies, each
// for 1/COPIES of the bits. BUFFER picks the form (as verilog-axis'
// axis_register REG_TYPE and OpenTitan's prim_fifo_sync Pass do):
//  - "REGISTERED": every line is written at the tail of a ring of DEPTH
//    entries and the output is the head entry, so a line leaves from
//    registers through one multiplexer whose select is a register; it costs
//    one clock from push to m_valid. The SIDE_WIDTH top bits of a line (what
//    a sink decodes as it arrives) have a queue of their own, a shift
//    register whose first place is the output: they leave from flops.
//  - "BYPASS": a line pushed while the buffer is empty is on the output in
//    its own clock, straight from push_data, and is stored only if the sink
//    does not take it: DEPTH entries hold the lines not yet taken.
// Writer's contract: push in a clock iff push_next in the clock before,
// and, counting the line on the output, never more than DEPTH lines held
// or, in the BYPASS form, on the way (formal/line_fifo.sv assumes it).
`default_nettype none

module predstereo_line_fifo #(
    parameter integer WIDTH      = 1025,          // bits of a line
    parameter integer SIDE_WIDTH = 17,            // REGISTERED: the top bits of a line that leave from their own queue's flops
    parameter integer DEPTH      = 3,             // entries: REGISTERED 2 to 4, BYPASS 1 or 2
    parameter [79:0]  BUFFER     = "REGISTERED",  // "REGISTERED" (output from registers, a clock more) or "BYPASS"
    parameter integer COPIES     = 8              // copies of the steering registers, each for 1/COPIES of the bits
) (
    input  wire             clk,
    input  wire             rst,
    input  wire             push_next,  // a line is pushed in the next clock
    input  wire             push,
    input  wire [WIDTH-1:0] push_data,
    output wire             m_valid,
    output wire [WIDTH-1:0] m_data,
    input  wire             m_ready
);

  localparam integer RING       = (BUFFER == "REGISTERED") ? 1 : 0;
  localparam integer HEAD_BITS  = (DEPTH > 2) ? 2 : 1;  // an entry index
  localparam integer COUNT_BITS = (DEPTH > 3) ? 3 : 2;  // 0..DEPTH lines held
  localparam integer MAIN_WIDTH = (RING != 0) ? WIDTH - SIDE_WIDTH : WIDTH;  // the bits the sliced entries hold
  localparam integer LAST_INDEX = DEPTH - 1;
  localparam [HEAD_BITS-1:0]  LAST_ENTRY = LAST_INDEX[HEAD_BITS-1:0];  // an entry index wraps after this
  localparam [COUNT_BITS-1:0] NONE       = {COUNT_BITS{1'b0}};
  localparam integer STATE_BITS = 1 + COUNT_BITS + HEAD_BITS;  // {valid, held, head}

  generate
    if (BUFFER != "REGISTERED" && BUFFER != "BYPASS") begin : g_bad_buffer
      predstereo_parameter_error_BUFFER_must_be_REGISTERED_or_BYPASS u_error ();
    end
    if ((RING != 0 && (DEPTH < 2 || DEPTH > 4)) || (RING == 0 && (DEPTH < 1 || DEPTH > 2))) begin : g_bad_depth
      predstereo_parameter_error_DEPTH_must_be_2_to_4_REGISTERED_or_1_to_2_BYPASS u_error ();
    end
    if (SIDE_WIDTH < 1 || SIDE_WIDTH >= WIDTH) begin : g_bad_side
      predstereo_parameter_error_SIDE_WIDTH_must_be_1_to_WIDTH_minus_1 u_error ();
    end
    if (COPIES < 1 || COPIES > 64 || COPIES > MAIN_WIDTH) begin : g_bad_copies
      predstereo_parameter_error_COPIES_must_be_1_to_64_and_at_most_the_sliced_bits u_error ();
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

  reg                  valid_q;
  reg [COUNT_BITS-1:0] held_q;  // lines in the entries
  reg [HEAD_BITS-1:0]  head_q;  // the entry holding the oldest

  // The buffer after this clock, if the sink's ready is `ready`. In the
  // BYPASS form a line pushed into an empty buffer is the one on the
  // output, and is not stored if taken. (Every input is an argument: a
  // continuous assignment is sensitive to its arguments only.)
  function [STATE_BITS-1:0] after(input ready, input valid, input [COUNT_BITS-1:0] held, input [HEAD_BITS-1:0] head,
                                  input pushed, input pushed_next);
    reg                  pops, pushes;
    reg [COUNT_BITS-1:0] held_then;
    begin
      pops      = valid && ready && (held != NONE);
      pushes    = pushed && !(RING == 0 && (held == NONE) && ready);
      held_then = held + {{(COUNT_BITS-1){1'b0}}, pushes} - {{(COUNT_BITS-1){1'b0}}, pops};
      after     = {(held_then != NONE) || (RING == 0 && pushed_next), held_then, pops ? next_entry(head) : head};
    end
  endfunction
  wire [STATE_BITS-1:0] state_if_ready = after(1'b1, valid_q, held_q, head_q, push, push_next);
  wire [STATE_BITS-1:0] state_if_stall = after(1'b0, valid_q, held_q, head_q, push, push_next);
  wire [STATE_BITS-1:0] state_next;
  predstereo_pick #(
      .WIDTH(STATE_BITS)
  ) u_pick_state (
      .sel    (m_ready),
      .if_one (state_if_ready),
      .if_zero(state_if_stall),
      .picked (state_next)
  );
  always @(posedge clk) begin
    if (rst) {valid_q, held_q, head_q} <= {STATE_BITS{1'b0}};
    else     {valid_q, held_q, head_q} <= state_next;
  end
  assign m_valid = valid_q;

  wire [SIDE_WIDTH-1:0] side_pushed = push_data[WIDTH-1 -: SIDE_WIDTH];
  wire [WIDTH-1:0]      out_slices;  // the output as the slices multiplex it; REGISTERED: only its low MAIN_WIDTH bits
  wire [SIDE_WIDTH-1:0] side_out;
`ifdef FORMAL
  localparam [COUNT_BITS-1:0] FULL = DEPTH[COUNT_BITS-1:0];
  wire held_any = (held_q != NONE);
  // For formal/line_fifo.sv's and formal/sram_reader.sv's invariants: the entries, entry e in
  // [WIDTH*e +: WIDTH] (REGISTERED: its side bits zero), and the side queue, place p in
  // [SIDE_WIDTH*p +: SIDE_WIDTH] (REGISTERED only). The FIFO's own invariants are asserted here.
  wire [4*WIDTH-1:0]      formal_entries;
  wire [4*SIDE_WIDTH-1:0] formal_sides;
  wire [1:0] formal_head = head_q;  // widened to the largest DEPTH's
  wire [2:0] formal_held = held_q;
`endif

  genvar c, e;
  generate
    if (RING != 0) begin : g_ring
      // The tail moves only with pushes, so the write enables are registers
      // of the writer's own pipeline: the entry the next clock's line goes
      // to is kept one-hot a clock ahead, and registered in COPIES copies
      // beside the slices.
      reg  [HEAD_BITS-1:0] tail_q;            // the entry the next pushed line goes to: head + held
      reg  [DEPTH-1:0]     tail_ahead_hot_q;  // one-hot, tail_q + push: where the next clock's line goes
      wire [HEAD_BITS-1:0] tail_next  = push ? next_entry(tail_q) : tail_q;
      wire [HEAD_BITS-1:0] tail_ahead = push_next ? next_entry(tail_next) : tail_next;
      always @(posedge clk) begin
        if (rst) begin
          tail_q           <= {HEAD_BITS{1'b0}};
          tail_ahead_hot_q <= {{(DEPTH-1){1'b0}}, 1'b1};
        end else begin
          tail_q           <= tail_next;
          tail_ahead_hot_q <= one_hot(tail_ahead);
        end
      end
      wire [DEPTH*COPIES-1:0] write_copies;  // per copy: the entries that take the pushed line
      predstereo_copies #(
          .WIDTH (DEPTH),
          .COPIES(COPIES)
      ) u_write (
          .clk(clk),
          .d  ({DEPTH{!rst && push_next}} & tail_ahead_hot_q),
          .q  (write_copies)
      );

      // The head, one-hot, in a copy per slice that moves itself on a pop.
      wire [DEPTH*COPIES-1:0] head_copies;
      for (c = 0; c < COPIES; c = c + 1) begin : g_head
        (* keep *) reg [DEPTH-1:0] head_hot_q;
        wire [DEPTH-1:0] moved = valid_q ? {head_hot_q[DEPTH-2:0], head_hot_q[DEPTH-1]} : head_hot_q;
        wire [DEPTH-1:0] head_hot_next;
        predstereo_pick #(
            .WIDTH(DEPTH)
        ) u_pick_head (
            .sel    (m_ready),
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

      for (c = 0; c < COPIES; c = c + 1) begin : g_slice
        localparam integer LO = c * MAIN_WIDTH / COPIES;
        localparam integer HI = (c + 1) * MAIN_WIDTH / COPIES - 1;
        wire [DEPTH-1:0] write_hot = write_copies[DEPTH*c +: DEPTH];
        wire [DEPTH-1:0] head_hot  = head_copies[DEPTH*c +: DEPTH];
        wire [HI-LO:0] picked [0:DEPTH];  // [e]: the OR of entries below e, each masked by its head bit
        assign picked[0] = {(HI-LO+1){1'b0}};
        for (e = 0; e < DEPTH; e = e + 1) begin : g_entry
          reg [HI-LO:0] entry_q;
          always @(posedge clk) begin
            if (write_hot[e]) entry_q <= push_data[HI:LO];
          end
          assign picked[e+1] = picked[e] | (entry_q & {(HI-LO+1){head_hot[e]}});
        end
        assign out_slices[HI:LO] = picked[DEPTH];
      end
      assign out_slices[WIDTH-1:MAIN_WIDTH] = {SIDE_WIDTH{1'b0}};

      // The side queue: place e holds the line e behind the head, and takes
      // the place behind it (on a pop), itself, or the pushed line; two
      // LUTs with ready in the second. A place no line holds takes the
      // pushed line whatever it is; only the place at the fill keeps it.
      wire [SIDE_WIDTH*(DEPTH+1)-1:0] side_places;  // place e in [SIDE_WIDTH*e +: SIDE_WIDTH]; place DEPTH is the pushed line
      // Place e holds a line (e < held_q), as a thermometer, so the places'
      // multiplexers read flops, not a compare.
      reg  [DEPTH-1:0] filled_q;
      wire [DEPTH-1:0] filled_behind = {1'b0, filled_q[DEPTH-1:1]};  // [e]: place e + 1 holds a line
      function [DEPTH-1:0] filled_after(input ready, input valid, input pushed, input [DEPTH-1:0] filled_now);
        reg [DEPTH:0] thermometer_up, thermometer;
        integer i;
        begin
          thermometer    = {1'b0, filled_now};  // no line is behind the last place
          thermometer_up = {filled_now, 1'b1};  // [e]: place e - 1 holds a line (always room before the first)
          for (i = 0; i < DEPTH; i = i + 1)
            filled_after[i] = (pushed && !(valid && ready)) ? thermometer_up[i] : (!pushed && valid && ready) ? thermometer[i+1] : filled_now[i];
        end
      endfunction
      wire [DEPTH-1:0] filled_next;
      predstereo_pick #(
          .WIDTH(DEPTH)
      ) u_pick_filled (
          .sel    (m_ready),
          .if_one (filled_after(1'b1, valid_q, push, filled_q)),
          .if_zero(filled_after(1'b0, valid_q, push, filled_q)),
          .picked (filled_next)
      );
      always @(posedge clk) begin
        if (rst) filled_q <= {DEPTH{1'b0}};
        else     filled_q <= filled_next;
      end
      for (e = 0; e < DEPTH; e = e + 1) begin : g_side
        reg  [SIDE_WIDTH-1:0] side_q;
        wire [SIDE_WIDTH-1:0] side_next;
        // With no line on the output both are the pushed line, so the taken case needs no m_valid.
        predstereo_pick #(
            .WIDTH(SIDE_WIDTH)
        ) u_pick_side (
            .sel    (m_ready),
            .if_one (filled_behind[e] ? side_places[SIDE_WIDTH*(e+1) +: SIDE_WIDTH] : side_pushed),
            .if_zero(filled_q[e] ? side_q : side_pushed),
            .picked (side_next)
        );
        always @(posedge clk) begin
          side_q <= side_next;
        end
        assign side_places[SIDE_WIDTH*e +: SIDE_WIDTH] = side_q;
      end
      assign side_places[SIDE_WIDTH*DEPTH +: SIDE_WIDTH] = side_pushed;
      assign side_out = side_places[SIDE_WIDTH-1:0];
`ifdef FORMAL
      for (e = 0; e < 4; e = e + 1) begin : g_formal
        if (e < DEPTH) begin : g_kept
          wire [MAIN_WIDTH-1:0] main;
          for (c = 0; c < COPIES; c = c + 1) begin : g_slice_word
            assign main[c * MAIN_WIDTH / COPIES +: (c + 1) * MAIN_WIDTH / COPIES - c * MAIN_WIDTH / COPIES] = g_slice[c].g_entry[e].entry_q;
          end
          assign formal_entries[WIDTH*e +: WIDTH] = {{SIDE_WIDTH{1'b0}}, main};
          assign formal_sides[SIDE_WIDTH*e +: SIDE_WIDTH] = side_places[SIDE_WIDTH*e +: SIDE_WIDTH];
        end else begin : g_absent
          assign formal_entries[WIDTH*e +: WIDTH] = {WIDTH{1'b0}};
          assign formal_sides[SIDE_WIDTH*e +: SIDE_WIDTH] = {SIDE_WIDTH{1'b0}};
        end
      end
      // The ring's own invariants: the tail is head + held, the thermometer
      // is held, the copies are one-hot and agree with head, tail and push.
      always @(*) begin : p_ring
        integer i, j;
        if (!rst) begin
          assert (held_q <= FULL && head_q <= LAST_ENTRY && tail_q <= LAST_ENTRY);
          assert (valid_q == held_any);
          assert (tail_q == ((head_q + held_q > LAST_INDEX) ? head_q + held_q - DEPTH : head_q + held_q));
          for (i = 0; i < DEPTH; i = i + 1) begin
            assert (filled_q[i] == (i < held_q));
            assert (tail_ahead_hot_q[i] == (((push && tail_q == LAST_ENTRY) ? 0 : tail_q + push) == i));
            for (j = 0; j < COPIES; j = j + 1) begin
              assert (head_copies[DEPTH*j + i] == (head_q == i));
              assert (write_copies[DEPTH*j + i] == (push && tail_q == i));
            end
          end
        end
      end
`endif
    end else begin : g_bypass
      // What steers the entries and the output multiplexer (which entries
      // take the pushed line, whether the output is the head or push_data,
      // and which entry is the head) comes from registers in COPIES copies,
      // each for a slice of the bits: the steering for either value of
      // ready and a copy of ready. A free entry takes the pushed line in
      // every clock, so no entry's enable waits for ready: the line is kept
      // by the entry becoming busy.
      localparam integer STEER_BITS = DEPTH + 1 + HEAD_BITS;  // {each entry takes the pushed line, the output is the head, the head}
      function [STEER_BITS-1:0] steering(input reset, input [COUNT_BITS-1:0] held, input [HEAD_BITS-1:0] head);
        integer i;
        begin
          for (i = 0; i < DEPTH; i = i + 1)  // entry i holds the line (i - head) behind the output
            steering[HEAD_BITS + 1 + i] = reset || !(((i >= head) ? i - head : i + DEPTH - head) < held);
          steering[HEAD_BITS] = !reset && (held != NONE);
          steering[HEAD_BITS-1:0] = reset ? {HEAD_BITS{1'b0}} : head;
        end
      endfunction
      wire [STEER_BITS-1:0] steer_if_ready = steering(rst, state_if_ready[HEAD_BITS +: COUNT_BITS], state_if_ready[HEAD_BITS-1:0]);
      wire [STEER_BITS-1:0] steer_if_stall = steering(rst, state_if_stall[HEAD_BITS +: COUNT_BITS], state_if_stall[HEAD_BITS-1:0]);
      wire [(2*STEER_BITS+1)*COPIES-1:0] steer_choices;  // per copy: ready, steering if it was 1, steering if it was 0
      predstereo_copies #(
          .WIDTH (2 * STEER_BITS + 1),
          .COPIES(COPIES)
      ) u_steer (
          .clk(clk),
          .d  ({m_ready, steer_if_ready, steer_if_stall}),
          .q  (steer_choices)
      );
      wire [WIDTH-1:0] entry_word [0:1];
      for (c = 0; c < COPIES; c = c + 1) begin : g_slice
        localparam integer LO = c * WIDTH / COPIES;
        localparam integer HI = (c + 1) * WIDTH / COPIES - 1;
        wire [2*STEER_BITS:0]  choices = steer_choices[(2*STEER_BITS+1)*c +: 2*STEER_BITS+1];
        wire [STEER_BITS-1:0]  steer   = choices[2*STEER_BITS] ? choices[2*STEER_BITS-1:STEER_BITS] : choices[STEER_BITS-1:0];
        wire [HI-LO:0] entry [0:1];
        for (e = 0; e < 2; e = e + 1) begin : g_entry
          if (e < DEPTH) begin : g_kept
            reg [HI-LO:0] entry_q;
            always @(posedge clk) begin
              if (steer[HEAD_BITS + 1 + e]) entry_q <= push_data[HI:LO];
            end
            assign entry[e] = entry_q;
          end else begin : g_absent
            assign entry[e] = {(HI-LO+1){1'b0}};
          end
          assign entry_word[e][HI:LO] = entry[e];
        end
        assign out_slices[HI:LO] = !steer[HEAD_BITS] ? push_data[HI:LO] : (steer[0] == 1'b0 || DEPTH == 1) ? entry[0] : entry[1];
      end

      // The side band's steering register takes its value through the
      // ready choice before the register rather than after it; the side
      // multiplexers are its only load, so it can sit beside them and the sink.
      reg  [HEAD_BITS:0] side_steer_q;  // {the output is the head, the head}
      wire [HEAD_BITS:0] side_steer_next;
      predstereo_pick #(
          .WIDTH(HEAD_BITS + 1)
      ) u_pick_side (
          .sel    (m_ready),
          .if_one (steer_if_ready[HEAD_BITS:0]),
          .if_zero(steer_if_stall[HEAD_BITS:0]),
          .picked (side_steer_next)
      );
      always @(posedge clk) begin
        side_steer_q <= side_steer_next;
      end
      assign side_out = !side_steer_q[HEAD_BITS] ? side_pushed
                      : (side_steer_q[0] == 1'b0 || DEPTH == 1) ? entry_word[0][WIDTH-1 -: SIDE_WIDTH] : entry_word[1][WIDTH-1 -: SIDE_WIDTH];
`ifdef FORMAL
      assign formal_entries = {{(2*WIDTH){1'b0}}, entry_word[1], entry_word[0]};
      assign formal_sides   = {(4*SIDE_WIDTH){1'b0}};
      // The bypass's own invariants: m_valid and the steering registers follow held and head.
      always @(*) begin : p_bypass
        integer i;
        if (!rst) begin
          assert (held_q <= FULL && head_q <= LAST_ENTRY);
          assert (valid_q == (held_any || push));
          assert (g_slice[0].steer[HEAD_BITS] == held_any && side_steer_q[HEAD_BITS] == held_any);
          assert (g_slice[0].steer[HEAD_BITS-1:0] == head_q && side_steer_q[HEAD_BITS-1:0] == head_q);
          for (i = 0; i < DEPTH; i = i + 1)
            assert (g_slice[0].steer[HEAD_BITS + 1 + i] == !(((i >= head_q) ? i - head_q : i + DEPTH - head_q) < held_q));
        end
      end
`endif
    end
  endgenerate

  assign m_data = {side_out, out_slices[WIDTH-SIDE_WIDTH-1:0]};
  // REGISTERED: the side bits come from their queue; the slices' own are zero.
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused_side_slices = ^out_slices[WIDTH-1:WIDTH-SIDE_WIDTH];
  /* verilator lint_on UNUSEDSIGNAL */

endmodule

`default_nettype wire
