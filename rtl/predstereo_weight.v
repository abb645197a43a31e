// SPDX-License-Identifier: Apache-2.0
// Weighted sum of the three squared channel means, 62 m_r^2 + 177 m_g^2 +
// 17 m_b^2, as shift-and-add: each square is added once per set bit of its
// weight (0.241, 0.691 and 0.068 times 256, rounded: 62, 177, 17; they sum
// to 256, so a white frame gives the full scale). One bit a clock, LSB
// first: the squares arrive a division (over 20 clocks) apart, so eight
// clocks each cost nothing. The 40-bit sum is kept in two 20-bit halves
// with the carry between them in a register (the low half's carry reaches
// the high half a clock later), so no clock holds more than a 20-bit add;
// the result B = floor(sum / 2^20) is the high half plus that carry.
`default_nettype none

module predstereo_weight (
    input  wire        clk,
    input  wire        rst,
    input  wire        load,      // a square to add
    input  wire        restart,   // with load: this square starts a new sum
    input  wire [1:0]  channel,   // 0 red, 1 green, 2 blue
    input  wire [31:0] square,
    output wire        done,      // `scaled` includes the last loaded square
    output wire [19:0] scaled     // floor(sum / 2^20)
);

  // load in clock t: weight bit k is added in clock t + 2 + k, so the sum
  // is final from clock t + 2 + 8.
  localparam integer WEIGHT_BITS = 8;
  localparam integer DONE_DELAY  = WEIGHT_BITS + 2;

  reg [39:0]            shifted_q;   // square << k
  reg [WEIGHT_BITS-1:0] weight_q;    // weight bits not yet added, next at bit 0
  reg [39:0]            addend_q;
  reg [19:0]            low_q;       // sum bits 19:0
  reg [19:0]            high_q;      // sum bits 39:20, less carry_q
  reg                   carry_q;     // the low half's last carry, not yet in high_q
  reg [DONE_DELAY-1:0]  pending_q;

  reg [WEIGHT_BITS-1:0] weight;
  always @(*) begin
    case (channel)
      2'd0:    weight = 8'd62;
      2'd1:    weight = 8'd177;
      2'd2:    weight = 8'd17;
      default: weight = 8'd0;
    endcase
  end

  always @(posedge clk) begin
    if (rst) begin
      weight_q  <= {WEIGHT_BITS{1'b0}};
      pending_q <= {DONE_DELAY{1'b0}};
    end else begin
      pending_q <= {pending_q[DONE_DELAY-2:0], load};
      weight_q  <= load ? weight : (weight_q >> 1);
    end
  end

  // Not reset: weight_q is, so addend_q is 0 from the second clock after
  // a reset, and every sum starts with a restart.
  always @(posedge clk) addend_q <= weight_q[0] ? shifted_q : 40'd0;

  // Clearing is the flops' synchronous reset, so nothing sits between the
  // carry chains and the halves.
  always @(posedge clk) begin
    if (rst || (load && restart)) {carry_q, low_q} <= 21'd0;
    else                          {carry_q, low_q} <= {1'b0, low_q} + {1'b0, addend_q[19:0]};
  end
  always @(posedge clk) begin
    if (rst || (load && restart)) high_q <= 20'd0;
    else                          high_q <= high_q + addend_q[39:20] + {19'd0, carry_q};
  end

  always @(posedge clk) begin
    shifted_q <= load ? {8'd0, square} : (shifted_q << 1);
  end

  assign done = pending_q[DONE_DELAY-1];
  assign scaled = high_q + {19'd0, carry_q};

endmodule

`default_nettype wire
