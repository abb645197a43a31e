// SPDX-License-Identifier: Apache-2.0
// The fan-out copy register: COPIES registered copies of one signal, each
// to drive a share of a wide fan-out that one flop could not reach within
// a clock on an FPGA (docs/TIMING.md). `keep` on the flops' process (on
// the reg alone is not enough) stops Yosys from merging the copies back
// into one flop, which it otherwise does.
// COPIES 1 is a plain register.
`default_nettype none

module predstereo_copies #(
    parameter integer WIDTH  = 1,  // bits of the signal
    parameter integer COPIES = 2   // registered copies of it
) (
    input  wire                    clk,
    input  wire [WIDTH-1:0]        d,
    output wire [COPIES*WIDTH-1:0] q   // copy c in q[c*WIDTH +: WIDTH], all equal
);

  genvar c;
  generate
    if (COPIES < 1 || WIDTH < 1) begin : g_bad_size
      predstereo_parameter_error_COPIES_and_WIDTH_must_be_at_least_1 u_error ();
    end
    for (c = 0; c < COPIES; c = c + 1) begin : g_copy
      (* keep *) reg [WIDTH-1:0] copy_q;
      (* keep *) always @(posedge clk) copy_q <= d;
      assign q[c*WIDTH +: WIDTH] = copy_q;
    end
  endgenerate

endmodule

`default_nettype wire
