// SPDX-License-Identifier: Apache-2.0
// Binary adder tree: sums N_INPUTS unsigned operands in one pass.
// Level l holds ceil(N_INPUTS / 2^l) partial sums, each one bit wider than
// the level below, so no sum can overflow and no bit is wasted. An odd
// operand out at a level passes up unchanged. Any level can be registered
// (PIPE_MASK) to cut the critical path without changing the throughput.
`default_nettype none

module predstereo_adder_tree #(
    parameter integer N_INPUTS  = 21,       // operands summed per clock
    parameter integer IN_WIDTH  = 8,        // width of each unsigned operand
    parameter [15:0]  PIPE_MASK = 16'h0000  // bit l set: register level l (0 = the operands)
) (
    input  wire                                        clk,
    input  wire [N_INPUTS*IN_WIDTH-1:0]                operands,
    output wire [IN_WIDTH+$clog2(N_INPUTS)-1:0]        sum
);

  // Parameter contract: an illegal value names its rule in an unknown module, which stops every tool.
  generate
    if (N_INPUTS < 1 || N_INPUTS > (1 << 15)) begin : g_bad_0
      predstereo_parameter_error_N_INPUTS_must_be_1_to_32768 u_error ();
    end
    if (IN_WIDTH < 1) begin : g_bad_1
      predstereo_parameter_error_IN_WIDTH_must_be_at_least_1 u_error ();
    end
    if ((PIPE_MASK >> ($clog2(N_INPUTS) + 1)) != 16'h0000) begin : g_bad_2
      predstereo_parameter_error_PIPE_MASK_sets_a_level_the_tree_lacks u_error ();
    end
  endgenerate

  localparam integer LEVELS = $clog2(N_INPUTS);

  // With PIPE_MASK = 0 the tree is purely combinational and clk goes unused.
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused_clk = clk;
  /* verilator lint_on UNUSEDSIGNAL */

  genvar lvl;
  generate
    for (lvl = 0; lvl <= LEVELS; lvl = lvl + 1) begin : g_level
      localparam integer COUNT = (N_INPUTS + (1 << lvl) - 1) >> lvl;
      localparam integer WIDTH = IN_WIDTH + lvl;
      wire [COUNT*WIDTH-1:0] node;
      wire [COUNT*WIDTH-1:0] node_out;

      if (lvl == 0) begin : g_operands
        assign node = operands;
      end else begin : g_sums
        localparam integer PREV_COUNT = (N_INPUTS + (1 << (lvl - 1)) - 1) >> (lvl - 1);
        localparam integer PREV_WIDTH = WIDTH - 1;
        wire [PREV_COUNT*PREV_WIDTH-1:0] below = g_level[lvl-1].node_out;
        // One process per level, not one per node: same adders, far fewer
        // events for an event-driven simulator such as Icarus.
        reg  [COUNT*WIDTH-1:0] sums;
        integer k;
        always @(*) begin
          for (k = 0; k < COUNT; k = k + 1) begin
            if (2 * k + 1 < PREV_COUNT)
              sums[k*WIDTH +: WIDTH] = {1'b0, below[(2*k)*PREV_WIDTH +: PREV_WIDTH]} +
                                       {1'b0, below[(2*k+1)*PREV_WIDTH +: PREV_WIDTH]};
            else
              sums[k*WIDTH +: WIDTH] = {1'b0, below[(2*k)*PREV_WIDTH +: PREV_WIDTH]};
          end
        end
        assign node = sums;
      end

      if (PIPE_MASK[lvl]) begin : g_reg
        reg [COUNT*WIDTH-1:0] node_q;
        always @(posedge clk) node_q <= node;
        assign node_out = node_q;
      end else begin : g_wire
        assign node_out = node;
      end
    end
  endgenerate

  assign sum = g_level[LEVELS].node_out;

endmodule

`default_nettype wire
