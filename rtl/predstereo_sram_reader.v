// The ISP-side SRAM reader of SPEC section 7: on `start` it reads `lines`
// lines from each of the two read ports of a dual-ported SRAM, line k from
// left_base + k and right_base + k, and hands them on as the beats of
// SPEC section 2 (left line in bytes 0-63, right in 64-127, tlast on the
// last), one a clock while the sink is ready.
//
// An SRAM answers READ_LATENCY clocks after its enable and cannot be
// stalled, so a read is issued only when the beat it returns has a place:
// `outstanding_q` counts the reads issued and not yet handed on, and never
// exceeds READ_LATENCY. A line that lands while the sink is ready and no
// older line waits goes straight to the output; otherwise it goes into a
// READ_LATENCY-entry skid buffer, which is therefore never full when a line
// lands. So under back-pressure no read is lost or repeated, and at full
// speed a line is read every clock with no buffer in its way.
//
// The frame's bases and length are taken at `start`; the host may set up
// the next frame while this one is read. `start` while busy is ignored and
// reported on `start_ignored` (one clock); `lines` = 0 reads nothing.
`default_nettype none

module predstereo_sram_reader #(
    parameter integer ADDR_WIDTH   = 20,  // line address bits: 20 holds the largest legal frame (2^24 - 1 pixels, 798,916 lines)
    parameter integer READ_LATENCY = 1,   // clocks from a read enable to its rdata: 1 or 2
    parameter integer FANOUT_COPIES = 8   // copies of the skid buffer's steering registers, each for 1/FANOUT_COPIES of its 1,025 bits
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

  localparam integer BEAT_BITS = 1024;
  localparam integer DEPTH     = READ_LATENCY;  // skid entries: one per read that can be in flight
  localparam [1:0]   MAX_OUT   = READ_LATENCY[1:0];  // reads that may be issued and not yet handed on

  generate
    if (READ_LATENCY < 1 || READ_LATENCY > 2) begin : g_bad_latency
      predstereo_parameter_error_READ_LATENCY_must_be_1_or_2 u_error ();
    end
    if (FANOUT_COPIES < 1 || FANOUT_COPIES > 64) begin : g_bad_copies
      predstereo_parameter_error_FANOUT_COPIES_must_be_1_to_64 u_error ();
    end
    if (ADDR_WIDTH < 2 || ADDR_WIDTH > 32) begin : g_bad_addr_width  // 2: to_issue_q is compared with 2
      predstereo_parameter_error_ADDR_WIDTH_must_be_2_to_32 u_error ();
    end
  endgenerate

  reg                  busy_q;
  reg [ADDR_WIDTH-1:0] to_issue_q;     // lines of the frame not yet read
  reg                  more_q;         // to_issue_q != 0
  reg                  one_q;          // to_issue_q == 1: the next read is the frame's last
  reg [ADDR_WIDTH-1:0] addr_l_q, addr_r_q;
  reg [1:0]            outstanding_q;  // reads issued and not yet handed on, 0..READ_LATENCY
  reg                  room_q;         // outstanding_q < READ_LATENCY
  reg [1:0]            held_q;         // lines in the skid buffer, 0..DEPTH

  // Each read carries its tlast beside it through the SRAM's latency.
  reg [READ_LATENCY-1:0] landing_q;  // [READ_LATENCY-1]: rdata holds a read of this frame now
  reg [READ_LATENCY-1:0] last_q;

  // --------------------------------------------------------------- output
  // The skid entries and the output multiplexer are 1,025 bits wide. What
  // steers them (which entries take the landing line, whether the output
  // is the buffer's head or the SRAM's data, and which entry is the head)
  // come from registers in FANOUT_COPIES copies, each for a slice of the
  // bits (the steering for either value of tready and a copy of tready,
  // below): no logic and no single flop drives all 1,025.
  reg                     head_q;              // the older entry, when two are held (DEPTH 2)
  wire                    landing  = landing_q[READ_LATENCY-1];
  wire [BEAT_BITS:0]      landed   = {last_q[READ_LATENCY-1], sram_r_rdata, sram_l_rdata};
  wire                    held_any = (held_q != 2'd0);
  wire [FANOUT_COPIES-1:0] take_0, take_1;     // entry 0 / 1 is free: it takes the line on rdata
  wire [FANOUT_COPIES-1:0] from_buffer, from_1;  // the output is the buffer's head; the head is entry 1
  wire [BEAT_BITS:0]      out_word;

  // tvalid is held_any || landing, kept as a register of its own so that
  // pop, and so issue, is one LUT from registers and the sink's tready.
  reg  valid_q;
  assign m_axis_tvalid = valid_q;
  assign m_axis_tdata  = out_word[BEAT_BITS-1:0];
  assign m_axis_tlast  = out_word[BEAT_BITS];

  wire pop  = m_axis_tvalid && m_axis_tready;

  // The buffer's next state, worked out for either value of the sink's
  // tready; the buffer's own registers take the one tready picks.
  //
  // The steering is registered for either value too, in copies beside a
  // registered copy of tready itself, and each slice picks between the two
  // in the next clock. So the sink's tready, which comes from beside the
  // datapath while the copies sit by the 1,025-bit slices, ends its route
  // at flops' D inputs with no logic after it; through the buffer
  // arithmetic that route was the wrapped block's critical path
  // (docs/TIMING.md).
  wire [1:0] held_if_ready, held_if_stall;
  wire       head_if_ready, head_if_stall;
  wire [3:0] steer_if_ready, steer_if_stall;
  genvar r;
  generate
    for (r = 0; r < 2; r = r + 1) begin : g_if_tready
      wire       pops      = valid_q && (r == 1) && held_any;
      // A landing line bypasses the buffer only when it is the one on the output.
      wire       pushes    = landing && !(!held_any && (r == 1));
      wire [1:0] held_then = held_q + {1'b0, pushes} - {1'b0, pops};
      wire       head_then = (DEPTH == 2) && (head_q ^ pops);
      wire       busy_0    = (DEPTH == 1) ? (held_then != 2'd0) : (held_then == 2'd2 || (held_then == 2'd1 && !head_then));
      wire       busy_1    = (DEPTH == 2) && (held_then == 2'd2 || (held_then == 2'd1 && head_then));
      wire [3:0] steering  = {rst || !busy_0, rst || !busy_1, !rst && (held_then != 2'd0), !rst && head_then};
      if (r == 1) begin : g_ready
        assign {held_if_ready, head_if_ready, steer_if_ready} = {held_then, head_then, steering};
      end else begin : g_stall
        assign {held_if_stall, head_if_stall, steer_if_stall} = {held_then, head_then, steering};
      end
    end
  endgenerate
  wire [1:0] held_next = m_axis_tready ? held_if_ready : held_if_stall;
  wire       head_next = m_axis_tready ? head_if_ready : head_if_stall;

  wire [9*FANOUT_COPIES-1:0] steer_choices;  // per copy: tready, steering if it was 1, steering if it was 0
  predstereo_copies #(
      .WIDTH (9),
      .COPIES(FANOUT_COPIES)
  ) u_steer (
      .clk(clk),
      .d  ({m_axis_tready, steer_if_ready, steer_if_stall}),
      .q  (steer_choices)
  );
  wire [4*FANOUT_COPIES-1:0] steer;

  // The two entries as words, built from the slices: nothing here reads
  // them, the proof does (formal/sram_reader.sby probes them).
  /* verilator lint_off UNUSEDSIGNAL */
  wire [BEAT_BITS:0] skid_0, skid_1;
  /* verilator lint_on UNUSEDSIGNAL */

  genvar c;
  generate
    for (c = 0; c < FANOUT_COPIES; c = c + 1) begin : g_slice
      localparam integer LO = c * (BEAT_BITS + 1) / FANOUT_COPIES;
      localparam integer HI = (c + 1) * (BEAT_BITS + 1) / FANOUT_COPIES - 1;
      reg [HI-LO:0] entry_0_q;
      wire [8:0] choices = steer_choices[9*c +: 9];
      assign steer[4*c +: 4] = choices[8] ? choices[7:4] : choices[3:0];
      assign {take_0[c], take_1[c], from_buffer[c], from_1[c]} = steer[4*c +: 4];
      always @(posedge clk) begin
        if (take_0[c]) entry_0_q <= landed[HI:LO];
      end
      assign skid_0[HI:LO] = entry_0_q;
      if (DEPTH == 2) begin : g_second
        reg [HI-LO:0] entry_1_q;
        always @(posedge clk) begin
          if (take_1[c]) entry_1_q <= landed[HI:LO];
        end
        assign skid_1[HI:LO]   = entry_1_q;
        assign out_word[HI:LO] = !from_buffer[c] ? landed[HI:LO] : from_1[c] ? entry_1_q : entry_0_q;
      end else begin : g_one
        // One entry: the second one's steering bits go unused.
        /* verilator lint_off UNUSEDSIGNAL */
        wire unused_steering = take_1[c] ^ from_1[c];
        /* verilator lint_on UNUSEDSIGNAL */
        assign skid_1[HI:LO]   = {(HI-LO+1){1'b0}};
        assign out_word[HI:LO] = from_buffer[c] ? entry_0_q : landed[HI:LO];
      end
    end
  endgenerate

  // ---------------------------------------------------------------- reads
  // issue is one LUT from registers (more_q, room_q, valid_q) and the sink's
  // tready, and what follows it is registers' enables.
  wire issue = more_q && (room_q || pop);
  wire [1:0] outstanding_next = outstanding_q + {1'b0, issue} - {1'b0, pop};
  wire landing_next = (READ_LATENCY == 1) ? issue : landing_q[0];

  wire accept = start && !busy_q;

  always @(posedge clk) begin
    if (rst) begin
      busy_q        <= 1'b0;
      more_q        <= 1'b0;
      one_q         <= 1'b0;
      to_issue_q    <= {ADDR_WIDTH{1'b0}};
      outstanding_q <= 2'd0;
      room_q        <= 1'b1;
      held_q        <= 2'd0;
      head_q        <= 1'b0;
      valid_q       <= 1'b0;
    end else begin
      if (accept) begin
        busy_q     <= (lines != {ADDR_WIDTH{1'b0}});
        more_q     <= (lines != {ADDR_WIDTH{1'b0}});
        one_q      <= (lines == {{(ADDR_WIDTH-1){1'b0}}, 1'b1});
        to_issue_q <= lines;
      end else begin
        if (pop && m_axis_tlast) busy_q <= 1'b0;
        if (issue) begin
          more_q     <= !one_q;
          one_q      <= (to_issue_q == {{(ADDR_WIDTH-2){1'b0}}, 2'b10});
          to_issue_q <= to_issue_q - 1'b1;
        end
      end
      outstanding_q <= outstanding_next;
      room_q        <= (outstanding_next < MAX_OUT);
      held_q        <= held_next;
      head_q        <= head_next;
      valid_q       <= (held_next != 2'd0) || landing_next;
    end
  end

  always @(posedge clk) begin
    if (accept) begin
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

  assign busy          = busy_q;
  assign start_ignored = start && busy_q;
  assign sram_l_en     = issue;
  assign sram_r_en     = issue;
  assign sram_l_addr   = addr_l_q;
  assign sram_r_addr   = addr_r_q;

endmodule

`default_nettype wire
