// SPDX-License-Identifier: Apache-2.0
// Two restoring dividers (lanes), one quotient bit per two clocks each, so
// two divisions overlap. Each divides a (DIVISOR_WIDTH + QUOTIENT_WIDTH)-bit
// dividend whose upper DIVISOR_WIDTH bits are below the divisor, so the
// quotient fits QUOTIENT_WIDTH bits and only QUOTIENT_WIDTH steps are
// needed. The feature divisions of SPEC section 3 all meet that
// precondition, which saves the steps a general divider would spend on
// known-zero bits.
//
// The remainder stays below the divisor, so each step's subtraction is
// DIVISOR_WIDTH + 1 bits wide: the remainder shifted up with the next
// dividend bit, minus the divisor. A step is a trial clock (the
// subtraction, into a register) and a commit clock (the trial's sign picks
// the new remainder: the difference, or the shifted remainder). Two lanes
// started QUOTIENT_WIDTH + 1 clocks apart give a quotient every
// QUOTIENT_WIDTH + 1 clocks, as one divider with one-clock steps would,
// QUOTIENT_WIDTH clocks later. docs/TIMING.md says why a step takes two.
//
// Timing of a lane: `start[l]` in clock s samples the operands (they may
// change from s + 1 on); steps run from s + 1, trial and commit
// alternating, so the last commit is s + 2 QUOTIENT_WIDTH, and `done`,
// with the quotient, comes in s + 2 QUOTIENT_WIDTH + 1. A lane may start
// again in its last commit. Starts of the two lanes must not share a
// clock (the quotient output is shared). Each start[l] steers about 90
// flops: drive it from a register.
`default_nettype none

module predstereo_divider #(
    parameter integer DIVISOR_WIDTH  = 24,  // width of the divisor (N)
    parameter integer QUOTIENT_WIDTH = 20   // quotient bits, one per two clocks in each lane
) (
    input  wire                                    clk,
    input  wire                                    rst,
    input  wire [1:0]                              start,     // start[l]: lane l takes the operands (idle or in its last commit)
    input  wire [DIVISOR_WIDTH+QUOTIENT_WIDTH-1:0] dividend,
    input  wire [DIVISOR_WIDTH-1:0]                divisor,
    output wire                                    done,
    output wire [QUOTIENT_WIDTH-1:0]               quotient   // valid in the clock done is high
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (DIVISOR_WIDTH < 1) begin : g_bad_0
      predstereo_parameter_error_DIVISOR_WIDTH_must_be_at_least_1 u_error ();
    end
    if (QUOTIENT_WIDTH < 2) begin : g_bad_1
      predstereo_parameter_error_QUOTIENT_WIDTH_must_be_at_least_2 u_error ();
    end
  endgenerate

  localparam integer COUNT_WIDTH = $clog2(QUOTIENT_WIDTH);
  localparam integer WIDTH       = DIVISOR_WIDTH + QUOTIENT_WIDTH;  // the dividend's

  wire [1:0]                  lane_done;
  wire [2*QUOTIENT_WIDTH-1:0] lane_quotient;

  // Step k (k = 1 .. QUOTIENT_WIDTH) brings down dividend bit
  // QUOTIENT_WIDTH - k: r' = 2 r + bit, which is below twice the divisor,
  // so r' - D lies in [-D, D) and DIVISOR_WIDTH + 1 bits hold it with its
  // sign on top. The step is taken (its quotient bit is 1) when r' - D is
  // not negative; either way the new remainder is below D and fits
  // DIVISOR_WIDTH bits.
  genvar lane;
  generate
    for (lane = 0; lane < 2; lane = lane + 1) begin : g_lane
      reg  [DIVISOR_WIDTH-1:0]  remainder_q;
      reg  [QUOTIENT_WIDTH-1:0] low_q;        // dividend bits not yet brought down, next on top
      reg  [DIVISOR_WIDTH-1:0]  divisor_q;
      reg  [DIVISOR_WIDTH:0]    trial_q;      // r' - D, sign on top
      reg  [QUOTIENT_WIDTH-1:0] quotient_q;
      reg  [COUNT_WIDTH-1:0]    count_q;      // commits left after this clock's
      reg                       stepping_q;   // the lane's steps are running
      reg                       commit_q;     // this clock is a step's commit clock
      reg                       done_q;

      wire                     lane_start   = start[lane];
      wire                     final_commit = commit_q && (count_q == {COUNT_WIDTH{1'b0}});
      wire                     taken        = !trial_q[DIVISOR_WIDTH];
      wire [DIVISOR_WIDTH:0]   shifted      = {remainder_q, low_q[QUOTIENT_WIDTH-1]};  // r'

      always @(posedge clk) begin
        if (rst) begin
          stepping_q <= 1'b0;
          commit_q   <= 1'b0;
          done_q     <= 1'b0;
          count_q    <= {COUNT_WIDTH{1'b0}};
        end else begin
          done_q <= final_commit;
          if (lane_start) begin
            stepping_q <= 1'b1;
            commit_q   <= 1'b0;
            count_q    <= QUOTIENT_WIDTH[COUNT_WIDTH-1:0] - 1'b1;
          end else if (stepping_q) begin
            commit_q <= !commit_q;
            if (commit_q) begin
              count_q <= count_q - 1'b1;
              if (final_commit) stepping_q <= 1'b0;
            end
          end
        end
      end

      always @(posedge clk) begin
        trial_q <= shifted - {1'b0, divisor_q};
        // A start in the last commit wins over that commit: only the
        // quotient is still wanted from the division that ends there.
        // A step not taken leaves r' below D, so its top bit is 0.
        if (lane_start) begin
          remainder_q <= dividend[WIDTH-1:QUOTIENT_WIDTH];
          low_q       <= dividend[QUOTIENT_WIDTH-1:0];
          divisor_q   <= divisor;
        end else if (commit_q) begin
          remainder_q <= taken ? trial_q[DIVISOR_WIDTH-1:0] : shifted[DIVISOR_WIDTH-1:0];
          low_q       <= {low_q[QUOTIENT_WIDTH-2:0], 1'b0};
        end
        if (commit_q) quotient_q <= {quotient_q[QUOTIENT_WIDTH-2:0], taken};
      end

      assign lane_done[lane]                                      = done_q;
      assign lane_quotient[lane*QUOTIENT_WIDTH +: QUOTIENT_WIDTH] = quotient_q;
    end
  endgenerate

  assign done     = |lane_done;
  assign quotient = lane_done[1] ? lane_quotient[QUOTIENT_WIDTH +: QUOTIENT_WIDTH]
                                 : lane_quotient[0 +: QUOTIENT_WIDTH];

endmodule

`default_nettype wire
