// SPDX-License-Identifier: Apache-2.0
// A DEPTH-stage shift register: carries side-band bits beside a pipeline so
// they arrive with the data they describe. DEPTH 0 is a wire.
`default_nettype none

module predstereo_delay #(
    parameter integer WIDTH = 1,  // bits carried
    parameter integer DEPTH = 1   // clocks of delay
) (
    input  wire             clk,
    input  wire             rst,
    input  wire [WIDTH-1:0] in_bits,
    output wire [WIDTH-1:0] out_bits
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (WIDTH < 1) begin : g_bad_0
      predstereo_parameter_error_WIDTH_must_be_at_least_1 u_error ();
    end
    if (DEPTH < 0) begin : g_bad_1
      predstereo_parameter_error_DEPTH_must_not_be_negative u_error ();
    end
  endgenerate

  generate
    if (DEPTH <= 0) begin : g_wire  // below 0 only to reach the parameter error, not an indexing one
      // No stages: clk and rst go unused.
      /* verilator lint_off UNUSEDSIGNAL */
      wire unused_clock = clk ^ rst;
      /* verilator lint_on UNUSEDSIGNAL */
      assign out_bits = in_bits;
    end else begin : g_stages
      reg [WIDTH-1:0] stage_q [0:DEPTH-1];
      integer s;
      always @(posedge clk) begin
        if (rst) begin
          for (s = 0; s < DEPTH; s = s + 1) stage_q[s] <= {WIDTH{1'b0}};
        end else begin
          stage_q[0] <= in_bits;
          for (s = 1; s < DEPTH; s = s + 1) stage_q[s] <= stage_q[s-1];
        end
      end
      assign out_bits = stage_q[DEPTH-1];
    end
  endgenerate

endmodule

`default_nettype wire
