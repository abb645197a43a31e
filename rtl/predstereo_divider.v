// Restoring divider, one quotient bit per clock.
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
    output wire [QUOTIENT_WIDTH-1:0]               quotient
);

  localparam integer STEP_WIDTH = $clog2(QUOTIENT_WIDTH + 1);

  reg  [DIVISOR_WIDTH-1:0]  remainder_q;
  reg  [QUOTIENT_WIDTH-1:0] shift_q;  // dividend bits shift out as quotient bits shift in
  reg  [DIVISOR_WIDTH-1:0]  divisor_q;
  reg  [STEP_WIDTH-1:0]     steps_q;
  reg                       busy_q;
  reg                       done_q;

  wire [DIVISOR_WIDTH:0] partial = {remainder_q, shift_q[QUOTIENT_WIDTH-1]};
  wire [DIVISOR_WIDTH:0] trial   = partial - {1'b0, divisor_q};
  // partial < 2 * divisor, so the difference lies in [-divisor, divisor)
  // and its top bit is the borrow.
  wire                   fits    = !trial[DIVISOR_WIDTH];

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
    if (start && !busy_q) begin
      remainder_q <= dividend[QUOTIENT_WIDTH +: DIVISOR_WIDTH];
      shift_q     <= dividend[QUOTIENT_WIDTH-1:0];
      divisor_q   <= divisor;
    end else if (busy_q) begin
      remainder_q <= fits ? trial[DIVISOR_WIDTH-1:0] : partial[DIVISOR_WIDTH-1:0];
      shift_q     <= {shift_q[QUOTIENT_WIDTH-2:0], fits};
    end
  end

  assign done     = done_q;
  assign quotient = shift_q;

endmodule

`default_nettype wire
