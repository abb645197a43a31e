// Brightness weights as shift-and-add constants: 0.241, 0.691 and 0.068
// times 256, rounded, are 62 = 64 - 2, 177 = 128 + 32 + 16 + 1 and
// 17 = 16 + 1. They sum to 256, so a white frame gives the full scale.
`default_nettype none

module predstereo_weight (
    input  wire [1:0]  channel,   // 0 red, 1 green, 2 blue
    input  wire [31:0] square,
    output reg  [39:0] weighted
);

  wire [39:0] x = {8'd0, square};

  always @(*) begin
    case (channel)
      2'd0:    weighted = (x << 6) - (x << 1);
      2'd1:    weighted = (x << 7) + (x << 5) + (x << 4) + x;
      2'd2:    weighted = (x << 4) + x;
      default: weighted = 40'd0;
    endcase
  end

endmodule

`default_nettype wire
