// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_squarer gives operand * operand, for every
// 16-bit operand, in the clock `done` rises, LATENCY + 1 = 20 clocks after
// the start; `done` rises then and only then; the square holds until the
// next start. `rst` is high in the first clock only.
//   FIXED_SCHEDULE = 1: starts in clock 1 and again in clock 21, the
//     earliest restart, each with a free operand (the value check: the
//     solver cannot follow a 16-bit square through free start times).
//   FIXED_SCHEDULE = 0: starts whenever the contract allows (at least
//     LATENCY + 1 clocks apart), for the timing of `done` (CHECK_SQUARE = 0).
`default_nettype none

module squarer_check #(
    parameter [63:0]  SQUARER           = "SERIAL",
    parameter         ROM_FILE       = "rtl/init/product8x8.mem",
    parameter integer FIXED_SCHEDULE = 1,
    parameter integer CHECK_SQUARE   = 1
) (
    input wire        clk,
    input wire        free_start,
    input wire [15:0] operand
);

  localparam integer LATENCY = 19;  // the module's: edges from the start to the final square

  reg first = 1'b1;  // the first clock: reset
  always @(posedge clk) first <= 1'b0;
  wire rst = first;

  reg [7:0] clocks = 8'd0;
  always @(posedge clk) if (clocks != 8'hff) clocks <= clocks + 8'd1;
  wire start = FIXED_SCHEDULE != 0 ? (clocks == 8'd1 || clocks == 8'd2 + LATENCY) : free_start;

  wire        done;
  wire [31:0] square;

  predstereo_squarer #(
      .SQUARER    (SQUARER),
      .ROM_FILE(ROM_FILE)
  ) dut (
      .clk    (clk),
      .rst    (rst),
      .start  (start),
      .operand(operand),
      .done   (done),
      .square (square)
  );

  // started[p]: a start p + 1 clocks ago; the operand of the last start.
  reg [LATENCY:0] started = {(LATENCY+1){1'b0}};
  reg [15:0]      last_operand;
  reg             squared = 1'b0;  // done has come since the last start
  always @(posedge clk) begin
    started <= {started[LATENCY-1:0], start && !rst};
    if (start) last_operand <= operand;
    if (start) squared <= 1'b0;
    else if (done && !first) squared <= 1'b1;
  end

  wire [31:0] expected = last_operand * last_operand;

  always @* begin
    // The module's contract: no start while one is under way, none in reset.
    if (FIXED_SCHEDULE != 0) assert (!(start && (rst || |started[LATENCY-1:0])));
    else                     assume (!(start && (rst || |started[LATENCY-1:0])));
    if (!first) begin
      assert (done == started[LATENCY]);
      if (CHECK_SQUARE != 0 && (done || squared)) assert (square == expected);
    end
  end

endmodule

`default_nettype wire
