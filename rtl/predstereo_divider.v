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
  // the divisor back instead of restoring first. Its sign (a register)
  // chooses between +D and -D before the adder. Each step's result equals
  // the restoring divider's trial difference, so the quotient bits
  // (result >= 0) are the same.
  //
  // Nothing waits on the carry chain: the remainder register always takes
  // the adder's sum (while idle the adder passes the dividend's upper bits
  // through), and the quotient bits shift into a register of their own.
  // The operands load while the divider is idle and freeze when it starts.
  reg  [REM_WIDTH-2:0]      remainder_q;  // in [-D, D), two's complement
  reg  [QUOTIENT_WIDTH-1:0] low_q;        // dividend bits still to bring down, next at the top
  reg  [QUOTIENT_WIDTH-1:0] quotient_q;   // inverted quotient bits
  reg  [REM_WIDTH-1:0]      plus_q, minus_q;  // +D and -D
  reg  [STEP_WIDTH-1:0]     steps_q;
  reg                       busy_q;
  reg                       done_q;

  wire                 negative = remainder_q[REM_WIDTH-2];
  wire [REM_WIDTH-1:0] partial  = busy_q ? {remainder_q, low_q[QUOTIENT_WIDTH-1]}
                                         : {2'b00, dividend[QUOTIENT_WIDTH +: DIVISOR_WIDTH]};
  wire [REM_WIDTH-1:0] addend   = !busy_q  ? {REM_WIDTH{1'b0}} :
                                  negative ? plus_q : minus_q;
  wire [REM_WIDTH-1:0] result   = partial + addend;
  // result lies in [-D, D): REM_WIDTH - 1 bits hold it, and its sign is
  // the inverted quotient bit (stored as is, inverted at the output).
  wire                 borrow   = result[REM_WIDTH-2];

  always @(posedge clk) begin
    if (rst) begin
      busy_q  <= 1'b0;
      done_q  <= 1'b0;
      steps_q <= {STEP_WIDTH{1'b0}};
    end else begin
      done_q <= 1'b0;
      if (start && !busy_q) begin
        busy_q  <= 1'b1;
        steps_q <= QUOTIENT_WIDTH[STEP_WIDTH-1:0];
      end else if (busy_q) begin
        steps_q <= steps_q - 1'b1;
        if (steps_q == 1) begin
          busy_q <= 1'b0;
          done_q <= 1'b1;
        end
      end
    end
  end

  always @(posedge clk) begin
    remainder_q <= result[REM_WIDTH-2:0];
    quotient_q  <= {quotient_q[QUOTIENT_WIDTH-2:0], borrow};
    if (busy_q) begin
      low_q <= {low_q[QUOTIENT_WIDTH-2:0], 1'b0};
    end else begin
      low_q   <= dividend[QUOTIENT_WIDTH-1:0];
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
