// SPDX-License-Identifier: Apache-2.0
// The 65536 x 16-bit product table of the paper's squarer: entry {a, b}
// holds a * b for two bytes. The read is registered so that FPGA tools map
// it to block RAM and ASIC flows to a ROM macro.
`default_nettype none

module predstereo_product_rom #(
    parameter ROM_FILE = "rtl/init/product8x8.mem"  // $readmemh image, 65536 lines
) (
    input  wire        clk,
    input  wire [15:0] addr,
    output wire [15:0] data
);

  reg [15:0] table_mem [0:65535];
  reg [15:0] data_q;

  initial $readmemh(ROM_FILE, table_mem);

  always @(posedge clk) data_q <= table_mem[addr];

  assign data = data_q;

endmodule

`default_nettype wire
