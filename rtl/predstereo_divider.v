// Restoring divider with a shifting divisor, one quotient bit per clock.
// It divides a (DIVISOR_WIDTH + QUOTIENT_WIDTH)-bit dividend whose upper
// DIVISOR_WIDTH bits are below the divisor, so the quotient fits
// QUOTIENT_WIDTH bits and only QUOTIENT_WIDTH steps are needed. The
// feature divisions of SPEC section 3 all meet that precondition, which
// saves the steps a general divider would spend on known-zero bits.
//
// Timing: `start` in clock s samples the operands (they may change from
// s + 1 on); `last_step_next` is high in s + QUOTIENT_WIDTH, the division's
// last step is s + QUOTIENT_WIDTH + 1, and `done`, with the quotient,
// comes in s + QUOTIENT_WIDTH + 2. The next `start` may come in that last
// step, so divisions run back to back, QUOTIENT_WIDTH + 1 clocks apart.
// `start` steers about 180 flops: drive it from a register
// (last_step_next tells a clock ahead when the last step comes).
`default_nettype none

module predstereo_divider #(
    parameter integer DIVISOR_WIDTH  = 24,  // width of the divisor (N)
    parameter integer QUOTIENT_WIDTH = 20   // quotient bits, one per clock
) (
    input  wire                                    clk,
    input  wire                                    rst,
    input  wire                                    start,     // idle or in the last step only
    input  wire [DIVISOR_WIDTH+QUOTIENT_WIDTH-1:0] dividend,
    input  wire [DIVISOR_WIDTH-1:0]                divisor,
    output wire                                    last_step_next,  // the next clock is a division's last step
    output wire                                    done,
    output wire [QUOTIENT_WIDTH-1:0]               quotient   // valid in the clock done is high
);

  localparam integer COUNT_WIDTH = $clog2(QUOTIENT_WIDTH);
  localparam integer WIDTH       = DIVISOR_WIDTH + QUOTIENT_WIDTH;  // the remainder's, as the dividend's

  // The remainder stays in place and the divisor moves: step k (k = 1 ..
  // QUOTIENT_WIDTH) tries r - D 2^(QUOTIENT_WIDTH - k). A trial that does
  // not go negative becomes the remainder; one that does is simply not
  // taken (the flops' clock enable is the trial's inverted sign), so no
  // multiplexer follows the adder: the loop is one carry chain, and its
  // sign drives the enables and the quotient bit. The shifted divisor is a
  // register (inverted, so the adder adds it with a carry in of 1).
  //
  // A division's first clock loads the dividend through the same adder:
  // the remainder was cleared (the flops' synchronous reset, which wins
  // over the enable) in the start clock, and the operand register holds
  // the dividend with no carry in.
  reg  [WIDTH-1:0]          remainder_q;
  reg  [WIDTH:0]            operand_q;    // ~(D 2^p) with carry in 1, or the dividend with carry in 0
  reg                       carry_in_q;
  reg  [WIDTH:0]            first_operand_q;  // ~(D 2^(QUOTIENT_WIDTH-1)), for the first step
  reg  [QUOTIENT_WIDTH-1:0] quotient_q;   // inverted quotient bits
  reg  [COUNT_WIDTH-1:0]    count_q;      // steps left after this clock's
  reg                       stepping_q;   // this clock is a division's first clock or a step before its last
  reg                       loading_q;    // this clock is a division's first clock
  reg                       busy_q;       // the clock before was a step (drives done)
  reg                       done_q;

  wire             final_step = stepping_q && (count_q == {COUNT_WIDTH{1'b0}});
  wire [WIDTH:0]   trial      = {1'b0, remainder_q} + operand_q + {{WIDTH{1'b0}}, carry_in_q};
  wire             negative   = trial[WIDTH];

  always @(posedge clk) begin
    if (rst) begin
      stepping_q <= 1'b0;
      loading_q  <= 1'b0;
      busy_q     <= 1'b0;
      done_q     <= 1'b0;
      count_q    <= {COUNT_WIDTH{1'b0}};
    end else begin
      stepping_q <= start || (stepping_q && !final_step);
      loading_q  <= start;
      busy_q     <= stepping_q;
      done_q     <= busy_q && !stepping_q;
      // The first clock plus QUOTIENT_WIDTH - 1 steps; the last step is
      // the clock after them (the one last_step_next announces).
      if (start)           count_q <= QUOTIENT_WIDTH[COUNT_WIDTH-1:0] - 1'b1;
      else if (stepping_q) count_q <= count_q - 1'b1;
    end
  end

  always @(posedge clk) begin
    if (rst || start)   remainder_q <= {WIDTH{1'b0}};
    else if (!negative) remainder_q <= trial[WIDTH-1:0];
  end

  always @(posedge clk) begin
    quotient_q <= {quotient_q[QUOTIENT_WIDTH-2:0], negative};
    carry_in_q <= !start;
    if (start) begin
      operand_q       <= {1'b0, dividend};
      first_operand_q <= ~({{(QUOTIENT_WIDTH+1){1'b0}}, divisor} << (QUOTIENT_WIDTH - 1));
    end else if (loading_q) begin
      operand_q <= first_operand_q;
    end else begin
      operand_q <= {1'b1, operand_q[WIDTH:1]};  // ~(D 2^(p-1)) from ~(D 2^p)
    end
  end

  assign last_step_next = final_step;
  assign done           = done_q;
  assign quotient       = ~quotient_q;

endmodule

`default_nettype wire
