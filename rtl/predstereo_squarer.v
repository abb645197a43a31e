// SPDX-License-Identifier: Apache-2.0
// 16-bit squarer, the same latency in every mode so that builds are
// interchangeable clock for clock:
//   "LUT"    the paper's scheme: three lookups of the 8x8-bit product table,
//            A^2 = AL*AL + 2*(AH*AL)<<8 + (AH*AH)<<16, one lookup a clock.
//   "MUL"    a plain multiplier (on an FPGA, a DSP block).
//   "SERIAL" shift-and-add, one operand bit a clock: one 32-bit adder, no
//            multiplier and no table, and every clock holds a single carry
//            chain. The finaliser needs a square only every division (21
//            clocks), so the 19-clock latency costs nothing.
// The square is taken LATENCY clocks after the operand and holds until the
// next start; starts must be at least LATENCY + 1 clocks apart.
`default_nettype none

module predstereo_squarer #(
    parameter [63:0] SQUARER  = "LUT",                       // "LUT" (product table), "MUL" or "SERIAL"
    parameter ROM_FILE = "rtl/init/product8x8.mem"    // product table for SQUARER "LUT"
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        start,
    input  wire [15:0] operand,
    output wire        done,
    output wire [31:0] square
);

  // Edges from the one that takes the operand to the one after which
  // `square` is final: SERIAL's set-up, its 16 partial products, its
  // addend register and the last carry between its halves.
  localparam integer LATENCY = 19;

  reg [15:0]      operand_q;
  reg [LATENCY:0] phase_q;   // phase_q[p]: p clocks since the operand was taken
  reg [31:0]      square_q;

  always @(posedge clk) begin
    if (rst) phase_q <= {(LATENCY+1){1'b0}};
    else     phase_q <= {phase_q[LATENCY-1:0], start};
  end

  always @(posedge clk) begin
    if (start) operand_q <= operand;
  end

  generate
    if (SQUARER != "LUT" && SQUARER != "MUL" && SQUARER != "SERIAL") begin : g_bad_squarer
      predstereo_parameter_error_SQUARER_must_be_SERIAL_MUL_or_LUT u_error ();
    end
    if (SQUARER == "LUT") begin : g_lut
      wire [7:0]  high = operand_q[15:8];
      wire [7:0]  low  = operand_q[7:0];
      wire [15:0] product;
      reg  [31:0] partial_q;
      wire [15:0] rom_addr = phase_q[0] ? {low, low} : phase_q[1] ? {high, low} : {high, high};

      predstereo_product_rom #(
          .ROM_FILE(ROM_FILE)
      ) u_rom (
          .clk (clk),
          .addr(rom_addr),
          .data(product)
      );

      always @(posedge clk) begin
        if (phase_q[1]) partial_q <= {16'd0, product};
        if (phase_q[2]) partial_q <= partial_q + {7'd0, product, 9'd0};
        if (phase_q[3]) square_q  <= partial_q + {product, 16'd0};
      end
    end else if (SQUARER == "MUL") begin : g_mul
      always @(posedge clk) begin
        if (phase_q[3]) square_q <= operand_q * operand_q;
      end
    end else begin : g_serial
      // Partial product k (operand bit k times operand << k) is formed in
      // clock k + 1 after the operand and added in clock k + 2.
      // The sum is kept in two 16-bit halves, the low half's carry
      // registered into the next clock's high half: two 16-bit chains
      // instead of one 32-bit chain a clock, and one clock more at the
      // end for the last carry (the addend is 0 by then).
      reg [15:0] bits_q;        // operand bits not yet used, next at bit 0
      reg [31:0] multiple_q;    // operand << k
      reg [31:0] addend_q;
      reg [15:0] low_q, high_q;
      reg        carry_q;       // the low half's carry, owed to the high half
      wire [16:0] low_sum  = {1'b0, low_q} + {1'b0, addend_q[15:0]};
      // The owed carry enters as the carry into an extra bottom bit (1 + 1
      // carries, 1 + 0 does not), so the high half stays one chain.
      /* verilator lint_off UNUSEDSIGNAL */
      wire [16:0] high_sum = {high_q, 1'b1} + {addend_q[31:16], carry_q};  // bit 0 only makes the carry
      /* verilator lint_on UNUSEDSIGNAL */
      always @(posedge clk) begin
        if (phase_q[0]) begin
          bits_q     <= operand_q;
          multiple_q <= {16'd0, operand_q};
          addend_q   <= 32'd0;
          low_q      <= 16'd0;
          high_q     <= 16'd0;
          carry_q    <= 1'b0;
        end else begin
          bits_q     <= bits_q >> 1;
          multiple_q <= multiple_q << 1;
          addend_q   <= bits_q[0] ? multiple_q : 32'd0;
          low_q      <= low_sum[15:0];
          carry_q    <= low_sum[16];
          high_q     <= high_sum[16:1];
        end
      end
      always @(*) square_q = {high_q, low_q};  // the halves are the square's flops
    end
  endgenerate

  assign done   = phase_q[LATENCY];
  assign square = square_q;

endmodule

`default_nettype wire
