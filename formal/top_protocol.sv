// SPDX-License-Identifier: Apache-2.0
// Formal check: protocol properties of predstereo_top that hold clock by
// clock, from any state: `rst` is high in the first clock and free after
// that, every other input is free every clock (formal/top_protocol.sby also
// checks, structurally, that s_axis_tready has no combinational path from
// s_axis_tvalid).
//   APB3 (SPEC 5): pready is always high (no wait states); pslverr only in
//     an access phase (psel and penable), and exactly when the address is
//     unmapped or unaligned, which then reads 0; ID reads "PSTR".
//   Reset: in the clock after rst, the registers read their SPEC reset
//     values (CTRL enable 1, irq_enable 0; STATUS ready, error and overflow
//     0, busy 0 a clock later; CONF_MIN 50; FRAME_COUNT 0) and tready is
//     low (the block is held a clock past rst);
//     from the first clock after rst on, no irq and no result come for the
//     whole bound, whatever the stream does (no frame can finish that
//     fast), so no state machine is left with a result in flight.
`default_nettype none

module top_protocol_check (
    input wire          clk,
    input wire          rst_in,
    input wire [1023:0] s_axis_tdata,
    input wire          s_axis_tvalid,
    input wire          s_axis_tlast,
    input wire          psel,
    input wire          penable,
    input wire          pwrite,
    input wire [11:0]   paddr,
    input wire [31:0]   pwdata
);

  reg first = 1'b1;
  always @(posedge clk) first <= 1'b0;
  wire rst = first || rst_in;

  wire        s_axis_tready;
  wire [31:0] prdata;
  wire        pready, pslverr;
  wire        result_valid, result_label, result_low_conf, result_error, irq;
  wire [7:0]  result_conf;

  predstereo_top dut (
      .clk            (clk),
      .rst            (rst),
      .s_axis_tdata   (s_axis_tdata),
      .s_axis_tvalid  (s_axis_tvalid),
      .s_axis_tready  (s_axis_tready),
      .s_axis_tlast   (s_axis_tlast),
      .psel           (psel),
      .penable        (penable),
      .pwrite         (pwrite),
      .paddr          (paddr),
      .pwdata         (pwdata),
      .prdata         (prdata),
      .pready         (pready),
      .pslverr        (pslverr),
      .result_valid   (result_valid),
      .result_label   (result_label),
      .result_conf    (result_conf),
      .result_low_conf(result_low_conf),
      .result_error   (result_error),
      .irq            (irq)
  );

  // SPEC section 5's map: 0x000-0x02C, then the four tree banks of 31 or 32 words.
  wire access  = psel && penable;
  wire aligned = paddr[1:0] == 2'b00;
  wire mapped  = aligned && (paddr <= 12'h02C || (paddr >= 12'h100 && paddr <= 12'h178) ||
                             (paddr >= 12'h180 && paddr <= 12'h1FC) || (paddr >= 12'h200 && paddr <= 12'h278) ||
                             (paddr >= 12'h280 && paddr <= 12'h2FC));

  reg after_reset   = 1'b0;  // rst was high in the clock before
  reg after_reset_2 = 1'b0;  // and low in this one's predecessor: two clocks after
  always @(posedge clk) begin
    after_reset   <= rst;
    after_reset_2 <= after_reset && !rst;
  end

  always @* begin
    assert (pready);
    assert (pslverr == (access && !mapped));
    if (access && !mapped) assert (prdata == 32'd0);
    if (access && paddr == 12'h000) assert (prdata == 32'h5053_5452);
    // From the first clock after rst on, no result and no irq for the whole
    // bound, whatever the stream does: rst clears result_valid's flop in
    // its own clock, and no frame taken after it can finish this soon.
    if (!first) begin
      assert (!irq);
      assert (!result_valid);
    end
    if (after_reset) begin
      assert (!s_axis_tready);
      if (access && paddr == 12'h008) assert (prdata[1:0] == 2'b01);
      if (access && paddr == 12'h00C) assert ({prdata[3:2], prdata[0]} == 3'd0);
      if (access && paddr == 12'h010) assert (prdata == 32'd50);
      if (access && paddr == 12'h014) assert (prdata == 32'd0);
    end
    // STATUS.busy comes from the datapath, reset by the registered reset:
    // idle from the second clock on (no beat can be taken in the first).
    if (after_reset_2 && access && paddr == 12'h00C) assert (!prdata[1]);
  end

endmodule

`default_nettype wire
