// SPDX-License-Identifier: Apache-2.0
// Formal model of predstereo_product_rom for the squarer's LUT proof: the
// same ports and registered read, with a * b computed instead of looked up.
// The solver cannot follow a 16-bit address through a 65536-entry table;
// the table itself is checked entry by entry against a * b by the runner
// (predstereo.verify.formal, check "product_table"), so the two together cover
// the LUT squarer with the real table.
`default_nettype none

module predstereo_product_rom #(
    parameter ROM_FILE = "rtl/init/product8x8.mem"  // unused: the model computes the entries
) (
    input  wire        clk,
    input  wire [15:0] addr,
    output wire [15:0] data
);

  reg [15:0] data_q;
  always @(posedge clk) data_q <= addr[15:8] * addr[7:0];
  assign data = data_q;

endmodule

`default_nettype wire
