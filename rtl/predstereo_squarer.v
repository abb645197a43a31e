// 16-bit squarer with a fixed 4-clock latency.
// MODE "LUT": the paper's scheme, three lookups of the 8x8-bit product
// table, A^2 = AL*AL + 2*(AH*AL)<<8 + (AH*AH)<<16, one lookup a clock.
// MODE "MUL": a plain multiplier, delayed to the same latency so the two
// modes are interchangeable clock for clock.
`default_nettype none

module predstereo_squarer #(
    parameter MODE     = "LUT",                     // "LUT" (product table) or "MUL"
    parameter ROM_FILE = "rtl/init/product8x8.mem"  // product table for MODE "LUT"
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        start,
    input  wire [15:0] operand,
    output wire        done,
    output wire [31:0] square
);

  reg [15:0] operand_q;
  reg [3:0]  phase_q;   // one-hot: which lookup is in flight
  reg [31:0] square_q;
  reg        done_q;

  always @(posedge clk) begin
    if (rst) begin
      phase_q <= 4'd0;
      done_q  <= 1'b0;
    end else begin
      phase_q <= {phase_q[2:0], start};
      done_q  <= phase_q[3];
    end
  end

  always @(posedge clk) begin
    if (start) operand_q <= operand;
  end

  generate
    if (MODE == "LUT") begin : g_lut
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
    end else begin : g_mul
      always @(posedge clk) begin
        if (phase_q[3]) square_q <= operand_q * operand_q;
      end
    end
  endgenerate

  assign done   = done_q;
  assign square = square_q;

endmodule

`default_nettype wire
