// SPDX-License-Identifier: Apache-2.0
// A 2:1 multiplexer for a select that arrives late: the sink's tready,
// picking between two next values worked out beforehand from registers.
// It is a module of its own so that an FPGA flow can keep it as a
// hierarchy boundary (make fpga does, docs/TIMING.md): then synthesis
// cannot fold the select into the logic that computes the two values or
// share it with the sink's own handshake logic, and the select ends one
// LUT before each flop it reaches. Flattened, it is a plain multiplexer.
`default_nettype none

module predstereo_pick #(
    parameter integer WIDTH = 1  // bits of each value
) (
    input  wire             sel,      // the late select
    input  wire [WIDTH-1:0] if_one,   // the value when sel is 1
    input  wire [WIDTH-1:0] if_zero,  // the value when sel is 0
    output wire [WIDTH-1:0] picked
);

  generate
    if (WIDTH < 1) begin : g_bad_width
      predstereo_parameter_error_WIDTH_must_be_at_least_1 u_error ();
    end
  endgenerate

  assign picked = sel ? if_one : if_zero;

endmodule

`default_nettype wire
