// SPDX-License-Identifier: Apache-2.0
// When a finished frame moves into the snapshot: at its last line if the
// finaliser is free, else when it drops busy (the frame waits meanwhile and
// upstream holds the stream off). It also keeps the frame's error flags,
// the OR of its lines', and hands them over with the totals.
// `finaliser_free` is the finaliser's state a clock late and never
// optimistic: a handover makes it 0 at once, and it turns 1 the clock after
// the finaliser drops busy. `handover` is a register, decided a clock ahead.
`default_nettype none

module predstereo_frame_handover (
    input  wire clk,
    input  wire rst,
    // The line whose addend enters the totals in this clock (predstereo_frame_sums' added_*).
    input  wire added_valid,
    input  wire added_last,
    input  wire added_proto_error,
    input  wire added_overflow,
    input  wire finaliser_busy,
    output wire finaliser_free,
    output wire finaliser_free_next,  // finaliser_free of the next clock: the datapath computes its registered tready a clock ahead
    output wire handover,
    output wire finaliser_start,      // the clock after the handover: the snapshot holds the frame
    output wire snap_proto_error,
    output wire snap_overflow
);

  reg  proto_q, overflow_q;
  reg  snap_proto_q, snap_overflow_q;
  reg  ready_q;  // the totals end a finished frame not yet handed over
  reg  start_q, free_q, handover_q;
  wire free_next  = !finaliser_busy && !start_q && !handover_q;
  // A waiting frame keeps its flags (no line arrives then).
  wire hold       = ready_q && !handover_q;
  wire ready_next = hold ? 1'b1 : (added_valid && added_last);

  always @(posedge clk) begin
    if (rst) begin
      proto_q    <= 1'b0;
      overflow_q <= 1'b0;
      ready_q    <= 1'b0;
      start_q    <= 1'b0;
      free_q     <= 1'b1;  // the finaliser is idle after reset
      handover_q <= 1'b0;
    end else begin
      start_q    <= handover_q;
      free_q     <= free_next;
      ready_q    <= ready_next;
      handover_q <= ready_next && free_q && !handover_q;
      if (!hold) begin
        proto_q    <= (proto_q && !ready_q) || (added_valid && added_proto_error);
        overflow_q <= (overflow_q && !ready_q) || (added_valid && added_overflow);
      end
    end
  end

  always @(posedge clk) begin
    if (handover_q) begin
      snap_proto_q    <= proto_q;
      snap_overflow_q <= overflow_q;
    end
  end

  assign {finaliser_free, finaliser_free_next, handover, finaliser_start} = {free_q, free_next, handover_q, start_q};
  assign {snap_proto_error, snap_overflow} = {snap_proto_q, snap_overflow_q};

endmodule

`default_nettype wire
