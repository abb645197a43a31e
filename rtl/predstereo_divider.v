// Non-restoring divider, one quotient bit per clock.
// It divides a (DIVISOR_WIDTH + QUOTIENT_WIDTH)-bit dividend whose upper
// DIVISOR_WIDTH bits are below the divisor, so the quotient fits
// QUOTIENT_WIDTH bits and only QUOTIENT_WIDTH steps are needed. The
// feature divisions of SPEC section 3 all meet that precondition, which
// saves the steps a general divider would spend on known-zero bits.
`default_nettype none

module predstereo_divider #(
    parameter integer DIVISOR_WIDTH  = 24,  // width of the divisor (N)
    parameter integer QUOTIENT_WIDTH = 20   // quotient bits, one per clock
) (
    input  wire                                    clk,
    input  wire                                    rst,
    input  wire                                    start,
    input  wire [DIVISOR_WIDTH+QUOTIENT_WIDTH-1:0] dividend,
    input  wire [DIVISOR_WIDTH-1:0]                divisor,
    output wire                                    done,
    output wire [QUOTIENT_WIDTH-1:0]               quotient   // valid in the clock done is high
);

  localparam integer STEP_WIDTH = $clog2(QUOTIENT_WIDTH + 1);
  localparam integer REM_WIDTH  = DIVISOR_WIDTH + 2;  // 2r + b in [-2D, 2D), signed

  // Non-restoring: the remainder may go negative, and the next step adds
  // the divisor back instead of restoring first. Each step's result equals
  // the restoring divider's trial difference, so the quotient bits
  // (result >= 0) are the same.
  //
  // The adder sees registers only and feeds registers only: the remainder
  // and the next addend. The addend register holds the dividend's upper
  // bits while idle (the remainder is 0 then, so the first clock of a
  // division loads the remainder through the adder) and then +D or -D as
  // the new remainder's sign asks, chosen after the adder. So the carry
  // chain has no LUT in front of it and none between it and the remainder.
  // The dividend and the divisor must hold from the clock before `start`.
  reg  [REM_WIDTH-2:0]      remainder_q;  // in [-D, D), two's complement
  reg  [QUOTIENT_WIDTH:0]   low_q;        // a 0, then the dividend bits still to bring down, next at the top
  reg  [QUOTIENT_WIDTH-1:0] quotient_q;   // inverted quotient bits
  reg  [REM_WIDTH-1:0]      plus_q, minus_q;  // +D and -D
  reg  [REM_WIDTH-1:0]      addend_q;
  reg  [STEP_WIDTH-1:0]     steps_q;
  reg                       busy_q;
  reg                       done_q;

  wire                 launch    = start && !busy_q;
  wire                 finish    = busy_q && (steps_q == 1);
  wire                 busy_next = launch || (busy_q && !finish);
  wire [REM_WIDTH-1:0] result    = {remainder_q, low_q[QUOTIENT_WIDTH]} + addend_q;
  // result lies in [-D, D): REM_WIDTH - 1 bits hold it, and its sign is
  // the inverted quotient bit (stored as is, inverted at the output).
  wire                 borrow    = result[REM_WIDTH-2];
  // The sign arrives last, so it picks between two candidates built from
  // registers; while idle both are the dividend's upper bits.
  wire [REM_WIDTH-1:0] loaded    = {2'b00, dividend[QUOTIENT_WIDTH +: DIVISOR_WIDTH]};
  wire [REM_WIDTH-1:0] after_negative = busy_next ? plus_q : loaded;
  wire [REM_WIDTH-1:0] after_positive = busy_next ? minus_q : loaded;

  always @(posedge clk) begin
    if (rst) begin
      busy_q  <= 1'b0;
      done_q  <= 1'b0;
      steps_q <= {STEP_WIDTH{1'b0}};
    end else begin
      done_q <= finish;
      if (launch) begin
        busy_q  <= 1'b1;
        steps_q <= QUOTIENT_WIDTH[STEP_WIDTH-1:0];
      end else if (busy_q) begin
        steps_q <= steps_q - 1'b1;
        if (finish) busy_q <= 1'b0;
      end
    end
  end

  always @(posedge clk) begin
    // Cleared (the flops' synchronous reset) whenever the next clock is
    // not a step, so that it is 0 in every launch clock.
    if (!busy_next) remainder_q <= {(REM_WIDTH-1){1'b0}};
    else            remainder_q <= result[REM_WIDTH-2:0];
    quotient_q <= {quotient_q[QUOTIENT_WIDTH-2:0], borrow};
    addend_q   <= borrow ? after_negative : after_positive;
    low_q      <= busy_next ? {low_q[QUOTIENT_WIDTH-1:0], 1'b0} : {1'b0, dividend[QUOTIENT_WIDTH-1:0]};
    if (!busy_next) begin
      plus_q  <= {2'b00, divisor};
      minus_q <= -{2'b00, divisor};
    end
  end

  // The top bit of the sum only repeats the sign.
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused_top = result[REM_WIDTH-1];
  /* verilator lint_on UNUSEDSIGNAL */

  assign done     = done_q;
  assign quotient = ~quotient_q;

endmodule

`default_nettype wire
