// SPDX-License-Identifier: Apache-2.0
// Formal check: predstereo_divider. Each lane's quotient is
// floor(dividend / divisor) and `done` is high exactly 2 QUOTIENT_WIDTH + 1
// clocks after its start, whatever the other lane does, for every
// operand pair that meets the module's precondition (the dividend's upper
// DIVISOR_WIDTH bits below the divisor). Starts follow the module's
// contract and are free otherwise: a lane starts when idle or in its last
// commit, the lanes never start in one clock, none during reset; `rst` is
// high in the first clock only. CHECK_QUOTIENT = 0 keeps the timing
// assertions only (for the real widths, where the reference division is
// too big for the solver). FIXED_SCHEDULE = 1 replaces the free starts by
// the finaliser's pattern, which lets the solver reach wider operands:
// lane 0, lane 1 QUOTIENT_WIDTH + 1 clocks later, then each lane again in
// its last commit (the earliest restart); the contract is then asserted.
`default_nettype none

module divider_check #(
    parameter integer DIVISOR_WIDTH  = 6,
    parameter integer QUOTIENT_WIDTH = 5,
    parameter integer CHECK_QUOTIENT = 1,
    parameter integer FIXED_SCHEDULE = 0
) (
    input wire                                    clk,
    input wire [1:0]                              free_start,
    input wire [DIVISOR_WIDTH+QUOTIENT_WIDTH-1:0] dividend,
    input wire [DIVISOR_WIDTH-1:0]                divisor
);

  localparam integer WIDTH = DIVISOR_WIDTH + QUOTIENT_WIDTH;
  localparam integer LAST  = 2 * QUOTIENT_WIDTH;  // history index of the done clock

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first;

  localparam integer Q = QUOTIENT_WIDTH;
  reg [7:0] clocks = 8'd0;
  always @(posedge clk) if (clocks != 8'hff) clocks <= clocks + 8'd1;
  wire [1:0] schedule = {clocks == 2 + Q || clocks == 2 + 3 * Q, clocks == 1 || clocks == 1 + 2 * Q};
  wire [1:0] start    = FIXED_SCHEDULE != 0 ? schedule : free_start;

  wire                      done;
  wire [QUOTIENT_WIDTH-1:0] quotient;

  predstereo_divider #(
      .DIVISOR_WIDTH (DIVISOR_WIDTH),
      .QUOTIENT_WIDTH(QUOTIENT_WIDTH)
  ) dut (
      .clk     (clk),
      .rst     (rst),
      .start   (start),
      .dividend(dividend),
      .divisor (divisor),
      .done    (done),
      .quotient(quotient)
  );

  // The reference: SPEC's floor division, on the operands of each start.
  wire [WIDTH-1:0]          full_quotient = dividend / {{QUOTIENT_WIDTH{1'b0}}, divisor};
  wire [QUOTIENT_WIDTH-1:0] reference     = full_quotient[QUOTIENT_WIDTH-1:0];

  // Per lane: started[p], a start p + 1 clocks ago, and its reference quotient.
  genvar lane;
  generate
    for (lane = 0; lane < 2; lane = lane + 1) begin : g_lane
      reg [LAST:0]              started = {(LAST+1){1'b0}};
      reg [QUOTIENT_WIDTH-1:0]  expected [0:LAST];
      integer p;
      always @(posedge clk) begin
        started     <= {started[LAST-1:0], start[lane]};
        expected[0] <= reference;
        for (p = 1; p <= LAST; p = p + 1) expected[p] <= expected[p-1];
      end
      // Busy from the clock after a start to the one before its last commit.
      wire busy = |started[LAST-2:0];
      always @* begin
        if (FIXED_SCHEDULE != 0) assert (!(start[lane] && (rst || busy)));
        else                     assume (!(start[lane] && (rst || busy)));
        if (start[lane]) assume (dividend[WIDTH-1:QUOTIENT_WIDTH] < divisor);
        if (!first && started[LAST] && CHECK_QUOTIENT != 0) assert (quotient == expected[LAST]);
      end
    end
  endgenerate

  always @* begin
    if (FIXED_SCHEDULE != 0) assert (!(start[0] && start[1]));
    else                     assume (!(start[0] && start[1]));
    if (!first) assert (done == (g_lane[0].started[LAST] || g_lane[1].started[LAST]));
  end

endmodule

`default_nettype wire
