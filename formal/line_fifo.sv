// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_line_fifo, either form, every depth, against its
// writer's contract (push the clock after push_next, never a line past
// DEPTH, nothing the clock after a reset). The writer pushes line k of the
// stream as the word k; with `rst` high in the first clock and free after
// it, and push_next, m_ready and the data of every clock without a push
// free:
//   - the k-th line taken is word k: none lost, doubled or reordered;
//   - REGISTERED: m_valid exactly when a line is held, a clock after its
//     push; BYPASS: also in the clock of a push into an empty buffer;
//   - a line offered and not taken stays, unchanged, to the next clock.
// The FIFO's own invariants (its copies, tail, thermometer and steering
// against its count and head) are asserted inside it under `FORMAL`; with
// the harness's counts they make the proof inductive.
`default_nettype none

module line_fifo_check #(
    parameter [79:0]  BUFFER = "REGISTERED",  // the form under test
    parameter integer DEPTH  = 3              // its entries
) (
    input wire             clk,
    input wire             rst_in,
    input wire             push_next,
    input wire             m_ready,
    input wire [WIDTH-1:0] garbage
);

  localparam integer WIDTH = 8;  // a line: word k is k; SIDE_WIDTH 3 of them in the side queue
  localparam integer BYPASS = (BUFFER == "BYPASS") ? 1 : 0;

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first || rst_in;

  reg             push_q;      // the writer's push, registered from push_next
  reg [WIDTH-1:0] pushed_q;    // lines pushed since the reset
  reg [WIDTH-1:0] taken_q;     // lines taken since the reset
  wire            m_valid;
  wire [WIDTH-1:0] m_data;
  wire            handshake = m_valid && m_ready;
  always @(posedge clk) begin
    push_q <= !rst && push_next;
    if (rst) begin
      pushed_q <= 0;
      taken_q  <= 0;
    end else begin
      pushed_q <= pushed_q + push_q;
      taken_q  <= taken_q + handshake;
    end
  end

  predstereo_line_fifo #(
      .WIDTH     (WIDTH),
      .SIDE_WIDTH(3),
      .DEPTH     (DEPTH),
      .BUFFER    (BUFFER),
      .COPIES    (2)
  ) dut (
      .clk      (clk),
      .rst      (rst),
      .push_next(push_next),
      .push     (push_q),
      .push_data(push_q ? pushed_q : garbage),
      .m_valid  (m_valid),
      .m_data   (m_data),
      .m_ready  (m_ready)
  );

  wire [WIDTH-1:0] held = pushed_q - taken_q;
  // The writer's credit: the lines held, pushed now and pushed next, less the one taken now.
  always @(*) if (!rst) assume (held + push_q + push_next - handshake <= DEPTH);

  // Probes of the FIFO (line_fifo.sby connects them after flattening).
  wire [1:0]         probe_head_raw;  // dut.formal_head, padded below
  wire [2:0]         probe_held_raw;  // dut.formal_held
  wire [4*WIDTH-1:0] probe_entries;   // dut.formal_entries
  wire [4*3-1:0]     probe_sides;     // dut.formal_sides
  localparam [WIDTH-1:0] MAIN = (BYPASS != 0) ? {WIDTH{1'b1}} : {3'b000, {(WIDTH-3){1'b1}}};  // the bits an entry holds
  integer i;
  always @(*) begin : p_check
    if (!rst) begin
      assert (probe_held_raw == held);
      for (i = 0; i < DEPTH; i = i + 1)
        if (i < held) begin
          assert (probe_entries[WIDTH*((probe_head_raw + i) % DEPTH) +: WIDTH] == ((taken_q + i) & MAIN));
          if (BYPASS == 0) assert (probe_sides[3*i +: 3] == (((taken_q + i) >> (WIDTH - 3)) & 7));
          else             assert (probe_sides == 0);
        end
      if (BYPASS == 0) assert (m_valid == (held != 0));
      else             assert (m_valid == (held != 0 || push_q));
      if (m_valid) assert (m_data == taken_q);
    end
  end

  reg past_valid = 1'b0;
  always @(posedge clk) past_valid <= 1'b1;
  always @(posedge clk) begin
    if (past_valid && !rst && $past(m_valid && !m_ready && !rst)) assert (m_valid && m_data == $past(m_data));
  end

endmodule

`default_nettype wire
