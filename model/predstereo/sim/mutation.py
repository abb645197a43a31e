# SPDX-License-Identifier: Apache-2.0
"""`make mutation`: single-point mutants of the RTL, each of which the regression
or a proof must catch.

    python -m predstereo.sim.mutation [--list] [NAME ...]

Each mutant changes one place in one RTL file (an operator, a compare, a
mask bit, a reset term, a constant) in a copy of rtl/. The benches that
exercise that file run on the copy with Verilator (stopping at the first
failure); if every one passes, the proofs that read the file run on it. A
mutant neither catches is a survivor: a missing test. The kill rate goes to
reports/mutation.md and reports/mutation.json.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from tqdm import tqdm

from ..errors import InputError
from ..paths import BUILD_DIR, REPO_ROOT, RTL_DIR, RTL_DIR_ENV

WORK_DIR = BUILD_DIR / "mutation"
BENCH_TIMEOUT_S = 900
REPORT_DIR = REPO_ROOT / "reports"

TOP = "tb/top/test_top.py::test_top[verilator]"
TOP_OVERFLOW = "tb/top/test_top.py::test_top_overflow"  # slow: run only for a mutant the others miss
DATAPATH = "tb/datapath/test_datapath.py::test_datapath[verilator-SERIAL]"
DATAPATH_LUT = "tb/datapath/test_datapath.py::test_datapath[verilator-LUT]"
TOP_AREA = "tb/top/test_top.py::test_top_area_profile[verilator]"
DATAPATH_AREA = "tb/datapath/test_datapath.py::test_datapath_area_profile[verilator]"
OVERFLOW_AREA = "tb/datapath/test_datapath.py::test_datapath_area_overflow[verilator]"
OVERFLOW = "tb/datapath/test_datapath.py::test_datapath_overflow[verilator]"
# test_sram_reader[READ_LATENCY-ISSUE_AHEAD-simulator]
READER_1 = "tb/sram_reader/test_sram_reader.py::test_sram_reader[1-1-verilator]"
READER_2 = "tb/sram_reader/test_sram_reader.py::test_sram_reader[2-1-verilator]"
READER_1_DIRECT = "tb/sram_reader/test_sram_reader.py::test_sram_reader[1-0-verilator]"
READER_2_DIRECT = "tb/sram_reader/test_sram_reader.py::test_sram_reader[2-0-verilator]"
TOP_SRAM = "tb/top/test_top.py::test_top_sram[verilator-1-SPEED]"
TOP_RESET = "tb/top_reset/test_top_reset.py::test_top_reset[verilator-speed-stream-rst]"
# The benches and proofs that read each RTL file, cheapest first.
CHECKS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "predstereo_dark_detect.v": (("tb/dark_detect/test_dark_detect.py::test_dark_detect[verilator]",), ("dark_detect",)),
    "predstereo_adder_tree.v": (("tb/adder_tree",), ("adder_tree.channel_default", "adder_tree.popcount_default")),
    "predstereo_line_decode.v": (("tb/line_decode/test_line_decode.py::test_line_decode[verilator]", DATAPATH, DATAPATH_AREA), ()),
    "predstereo_line_stats.v": ((DATAPATH,), ()),
    "predstereo_squarer.v": (("tb/squarer",), ("squarer.mul", "squarer.control")),
    "predstereo_divider.v": (("tb/divider",), ("divider.free_d4q4", "divider.control")),
    "predstereo_weight.v": (("tb/weight/test_weight.py::test_weight[verilator]", DATAPATH), ()),
    "predstereo_frame_acc.v": (("tb/frame_acc/test_frame_acc.py::test_frame_acc[10-0-1-verilator]",
                                "tb/frame_acc/test_frame_acc.py::test_frame_acc[10-0-0-verilator]",
                                "tb/frame_acc/test_frame_acc.py::test_frame_acc[10-1-0-verilator]",
                                DATAPATH, OVERFLOW, DATAPATH_AREA, OVERFLOW_AREA),
                               ("frame_acc_reset.staged", "frame_acc_reset.staged_ahead", "frame_acc_reset.clearing",
                                "top_latency.area", "top_latency.speed")),
    "predstereo_finaliser.v": (("tb/finaliser/test_finaliser.py::test_finaliser[SERIAL-verilator]", DATAPATH), ("finaliser.serial",)),
    "predstereo_datapath.v": ((DATAPATH, DATAPATH_LUT, DATAPATH_AREA, TOP), ("top_latency.area", "top_latency.speed")),
    "predstereo_line_interface.v": ((DATAPATH, DATAPATH_LUT, DATAPATH_AREA, TOP), ("top_latency.area", "top_latency.speed")),
    "predstereo_tree.v": (("tb/tree/test_tree.py::test_tree[verilator]", TOP), ("tree",)),
    "predstereo_predictor.v": (("tb/predictor/test_predictor.py::test_predictor[PARALLEL-verilator]",
                                "tb/predictor/test_predictor.py::test_predictor[WALK-verilator]", TOP, TOP_AREA),
                               ("predictor.parallel", "predictor.walk")),
    "predstereo_tree_walk.v": (("tb/tree_walk/test_tree_walk.py::test_tree_walk[verilator]", TOP_AREA), ()),
    "predstereo_regs.v": (("tb/regs/test_regs.py::test_regs[verilator]", TOP), ("top_protocol",)),
    "predstereo_top.v": ((TOP, TOP_OVERFLOW, TOP_RESET), ("top_protocol", "top_latency.area", "top_latency.speed")),
    "predstereo_sram_reader.v": ((READER_1, READER_2, READER_1_DIRECT, READER_2_DIRECT, TOP_SRAM),
                                 ("sram_reader.latency1", "sram_reader.latency2",
                                  "sram_reader.latency1_direct", "sram_reader.latency2_direct")),
    "predstereo_pick.v": ((READER_1, READER_1_DIRECT, TOP_SRAM),
                          ("sram_reader.latency1", "sram_reader.latency1_direct")),
    "predstereo_sram_regs.v": ((TOP_SRAM,), ()),
    "predstereo_sram_top.v": ((TOP_SRAM,), ()),
}


@dataclass(frozen=True)
class Mutant:
    name: str
    file: str  # in rtl/
    old: str  # unique in the file
    new: str
    fault: str  # what a designer could have got wrong


MUTANTS: tuple[Mutant, ...] = (
    Mutant(
        "acc_addend_kept_at_reset",
        "predstereo_frame_acc.v",
        "if (rst || skip_q[f % SKIP_COPIES]) addend_q",
        "if (skip_q[f % SKIP_COPIES]) addend_q",
        "the gate stage's line kept through a reset: it reaches the cleared totals and counts in the next frame",
    ),
    Mutant(
        "dark_or_and",
        "predstereo_dark_detect.v",
        "red_upper[p*4 +: 4] | green_upper",
        "red_upper[p*4 +: 4] & green_upper",
        "operator flipped: | to &",
    ),
    Mutant(
        "dark_ignores_mask",
        "predstereo_dark_detect.v",
        "assign dark[p] = slot_valid[p] && ",
        "assign dark[p] = ",
        "the slot mask dropped from the dark test",
    ),
    Mutant(
        "adder_tree_odd_operand",
        "predstereo_adder_tree.v",
        "sums[k*WIDTH +: WIDTH] = {1'b0, below[(2*k)*PREV_WIDTH +: PREV_WIDTH]};",
        "sums[k*WIDTH +: WIDTH] = {WIDTH{1'b0}};",
        "the odd operand out of a level dropped",
    ),
    Mutant(
        "adder_tree_pipe_bit",
        "predstereo_adder_tree.v",
        "if (PIPE_MASK[lvl]) begin : g_reg",
        "if (PIPE_MASK[lvl] && lvl != 1) begin : g_reg",
        "a pipeline register the latency count relies on left out",
    ),
    Mutant(
        "decode_range_low",
        "predstereo_line_decode.v",
        "(v >= low) && (v <= high)",
        "(v > low) && (v <= high)",
        "`>=` swapped for `>` in the slot mask",
    ),
    Mutant(
        "decode_eof_agree",
        "predstereo_line_decode.v",
        "(eof_l == eof_r) && (eof_l == last)",
        "(eof_l == last)",
        "left/right end-of-frame agreement no longer checked",
    ),
    Mutant(
        "decode_count_agree",
        "predstereo_line_decode.v",
        "wire       agree_d    = (count_l == count_r);",
        "wire       agree_d    = 1'b1;",
        "left/right pixel-count agreement no longer checked",
    ),
    Mutant(
        "stats_green_from_red",
        "predstereo_line_stats.v",
        "assign green_upper[p*4 +: 4] = channels[1*CHANNEL_BITS + p*8 + 4 +: 4];",
        "assign green_upper[p*4 +: 4] = channels[0*CHANNEL_BITS + p*8 + 4 +: 4];",
        "the dark test reads red where green belongs (a channel index wrong)",
    ),
    Mutant(
        "stats_upper_nibble",
        "predstereo_line_stats.v",
        "assign blue_upper[p*4 +: 4]  = channels[2*CHANNEL_BITS + p*8 + 4 +: 4];",
        "assign blue_upper[p*4 +: 4]  = channels[2*CHANNEL_BITS + p*8 + 3 +: 4];",
        "the dark nibble one bit low",
    ),
    Mutant(
        "squarer_mul_operand",
        "predstereo_squarer.v",
        "square_q <= operand_q * operand_q;",
        "square_q <= operand_q * {operand_q[15:1], 1'b0};",
        "a bit of the multiplier operand cleared",
    ),
    Mutant(
        "squarer_serial_carry",
        "predstereo_squarer.v",
        "carry_q    <= low_sum[16];",
        "carry_q    <= 1'b0;",
        "the serial squarer's carry between halves dropped",
    ),
    Mutant(
        "squarer_lut_shift",
        "predstereo_squarer.v",
        "partial_q + {7'd0, product, 9'd0}",
        "partial_q + {8'd0, product, 8'd0}",
        "a partial product shifted one place",
    ),
    Mutant(
        "divider_trial",
        "predstereo_divider.v",
        "trial_q <= shifted - {1'b0, divisor_q};",
        "trial_q <= shifted - {1'b0, divisor_q} - 1'b1;",
        "the trial subtraction off by one",
    ),
    Mutant(
        "divider_no_shift",
        "predstereo_divider.v",
        "remainder_q <= taken ? trial_q[DIVISOR_WIDTH-1:0] : shifted[DIVISOR_WIDTH-1:0];",
        "remainder_q <= taken ? trial_q[DIVISOR_WIDTH-1:0] : remainder_q;",
        "a step not taken does not bring the next dividend bit down",
    ),
    Mutant(
        "divider_count",
        "predstereo_divider.v",
        "count_q    <= QUOTIENT_WIDTH[COUNT_WIDTH-1:0] - 1'b1;",
        "count_q    <= QUOTIENT_WIDTH[COUNT_WIDTH-1:0] - 2'd2;",
        "one quotient bit too few",
    ),
    Mutant(
        "weight_restart",
        "predstereo_weight.v",
        "if (rst || (load && restart)) high_q <= 20'd0;",
        "if (rst) high_q <= 20'd0;",
        "the weighted sum's high half never restarts",
    ),
    Mutant(
        "weight_carry_lost",
        "predstereo_weight.v",
        "high_q <= high_q + addend_q[39:20] + {19'd0, carry_q};",
        "high_q <= high_q + addend_q[39:20];",
        "the low half's carry never reaches the high half",
    ),
    Mutant(
        "weight_final_carry",
        "predstereo_weight.v",
        "assign scaled = high_q + {19'd0, carry_q};",
        "assign scaled = high_q;",
        "the carry of the last add left out of the result (unseen by the finaliser: blue's bit 7 is 0)",
    ),
    Mutant(
        "weight_shift",
        "predstereo_weight.v",
        "weight_q  <= load ? weight : (weight_q >> 1);",
        "weight_q  <= load ? weight : (weight_q >> 2);",
        "the weight shifted two places a clock",
    ),
    Mutant(
        "acc_base",
        "predstereo_frame_acc.v",
        "snap_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] - base_q[LSB +: WIDTH];",
        "snap_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH];",
        "the running total's base not subtracted",
    ),
    Mutant(
        "acc_proto_sticky",
        "predstereo_frame_acc.v",
        "proto_q    <= (proto_q && !ready_q) || (gate_valid && gate_proto);",
        "proto_q    <= (gate_valid && gate_proto);",
        "a protocol error forgotten at the next line",
    ),
    Mutant(
        "acc_skip_misaligned",
        "predstereo_frame_acc.v",
        "assign skip_in = rst || skip_ahead_q;",
        "assign skip_in = skip;",
        "speed profile: the skip decided a clock ahead applied to the line before",
    ),
    Mutant(
        "acc_top_short_and",
        "predstereo_frame_acc.v",
        "wire                 mid_ones  = &raw_q[PIXEL_WIDTH-1:COUNT_WIDTH];",
        "wire                 mid_ones  = &raw_q[PIXEL_WIDTH-2:COUNT_WIDTH];",
        "the overflow test misses the count's top bit below the overflow bit",
    ),
    Mutant(
        "acc_overflow_reset",
        "predstereo_frame_acc.v",
        "if (count_end)                            raw_overflow_q <= 1'b0;",
        "if (1'b0)                                 raw_overflow_q <= 1'b0;",
        "the pixel-count overflow never cleared",
    ),
    Mutant(
        "finaliser_no_pixels",
        "predstereo_finaliser.v",
        "result_q      <= no_pixels_q ? {QUOTIENT_WIDTH{1'b0}} : div_quotient;",
        "result_q      <= div_quotient;",
        "an empty frame's quotient not forced to 0",
    ),
    Mutant(
        "finaliser_dark_right",
        "predstereo_finaliser.v",
        "to_dark_r_q  <= div_done && (step_q == 3'd4);",
        "to_dark_r_q  <= div_done && (step_q == 3'd0);",
        "the right dark share taken from the left division",
    ),
    Mutant(
        "datapath_ready_last",
        "predstereo_line_interface.v",
        "(pending_kept == 2'd0 && finaliser_free_next)",
        "(pending_kept == 2'd0)",
        "tready ignores a busy finaliser",
    ),
    Mutant(
        "datapath_busy",
        "predstereo_line_interface.v",
        "assign busy = frame_open_q || ",
        "assign busy = ",
        "STATUS.busy ignores an open frame",
    ),
    Mutant(
        "tree_compare",
        "predstereo_tree.v",
        "go_right_q[i] <= difference[FEATURE_WIDTH];",
        "go_right_q[i] <= ~difference[FEATURE_WIDTH];",
        "`<=` swapped for `>` in the node compare",
    ),
    Mutant("tree_feature_range", "predstereo_tree.v", "(feature <= 3'd4)", "(feature <= 3'd3)", "feature 4 (the label) read as 0"),
    Mutant(
        "tree_child",
        "predstereo_tree.v",
        "g_level[depth+1].value[(2*n+1)*LEAF_WIDTH +: LEAF_WIDTH];",
        "g_level[depth+1].value[(2*n)*LEAF_WIDTH +: LEAF_WIDTH];",
        "the right child's leaf taken from the left",
    ),
    Mutant(
        "predictor_low_conf",
        "predstereo_predictor.v",
        "if (conf_result) begin\n          confidence_q <= leaf_value;\n          low_conf_q   <= (leaf_value < conf_min_q);",
        "if (conf_result) begin\n          confidence_q <= leaf_value;\n          low_conf_q   <= (leaf_value <= conf_min_q);",
        "`<` swapped for `<=` in the low_conf compare",
    ),
    Mutant(
        "predictor_conf_min_late", "predstereo_predictor.v",
        "if (sel_result) begin\n          label_q    <= leaf_value[0];\n          conf_min_q <= conf_min;",
        "if (sel_result) begin\n          label_q    <= leaf_value[0];\n          conf_min_q <= 8'd50;",
        "CONF_MIN register ignored"
    ),
    Mutant(
        "predictor_label_feature",
        "predstereo_predictor.v",
        "feature4_q <= sel_result && leaf_value[0];",
        "feature4_q <= leaf_value[0];",
        "the label feature leaks into the next selection pass",
    ),
    Mutant(
        "walk_low_conf",
        "predstereo_predictor.v",
        "if (conf_done) begin\n          confidence_q <= leaf_value;\n          low_conf_q   <= (leaf_value < conf_min_q);",
        "if (conf_done) begin\n          confidence_q <= leaf_value;\n          low_conf_q   <= (leaf_value <= conf_min_q);",
        "area profile: `<` swapped for `<=` in the low_conf compare",
    ),
    Mutant(
        "walk_label_feature",
        "predstereo_predictor.v",
        ".label     (second_pass_q && label_q),",
        ".label     (label_q),",
        "area profile: the previous frame's label leaks into the selection pass",
    ),
    Mutant(
        "walk_compare",
        "predstereo_tree_walk.v",
        "wire go_right = operand > threshold;",
        "wire go_right = operand >= threshold;",
        "area profile: `<=` swapped for `<` in the tree compare",
    ),
    Mutant(
        "walk_left_child",
        "predstereo_tree_walk.v",
        ": {slot_q[3:0], 1'b1};",
        ": {slot_q[3:0], 1'b0};",
        "area profile: the left child's slot off by one",
    ),
    Mutant(
        "acc_clearing_no_clear",
        "predstereo_frame_acc.v",
        "else if (handover_q) acc_q[LSB +: WIDTH] <= addend[LSB +: WIDTH];",
        "else if (handover_q) acc_q[LSB +: WIDTH] <= acc_q[LSB +: WIDTH] + addend[LSB +: WIDTH];",
        "area profile: the accumulators do not restart at the handover",
    ),
    Mutant(
        "decode_mask_combinational",
        "predstereo_line_decode.v",
        "slot_valid_l_q[bit_index] = {27'd0, count_l} > bit_index % PIXELS_PER_LINE;",
        "slot_valid_l_q[bit_index] = {27'd0, count_l} >= bit_index % PIXELS_PER_LINE;",
        "area profile: one slot too many in the left mask",
    ),
    Mutant(
        "datapath_tready_early",
        "predstereo_line_interface.v",
        "(pending_kept == 2'd1 && finaliser_free_next);",
        "(pending_kept == 2'd1);",
        "tready lets a third frame in while the finaliser is busy: it waits two runs (latency past the bound)",
    ),
    Mutant(
        "regs_conf_min_reset",
        "predstereo_regs.v",
        "conf_min_q       <= 8'd50;",
        "conf_min_q       <= 8'd51;",
        "CONF_MIN's reset value wrong",
    ),
    Mutant(
        "regs_decode_edge",
        "predstereo_regs.v",
        "(word >= WORD_SEL_LEAF_FIRST)  && (word <= WORD_SEL_LEAF_LAST)",
        "(word >= WORD_SEL_LEAF_FIRST)  && (word <= WORD_SEL_LEAF_LAST - 10'd1)",
        "the last selection leaf unmapped",
    ),
    Mutant(
        "regs_w1c",
        "predstereo_regs.v",
        "proto_q    <= (result_valid && result_proto_error) || (proto_q && !clear_proto);",
        "proto_q    <= (result_valid && result_proto_error) || proto_q;",
        "STATUS.proto_error no longer clears by W1C",
    ),
    Mutant(
        "regs_frame_count_reset",
        "predstereo_regs.v",
        "      frame_count_q <= 32'd0;\n",
        "",
        "a reset term dropped: FRAME_COUNT survives a soft reset",
    ),
    Mutant(
        "top_drop_discard",
        "predstereo_top.v",
        "    drop_q    <= discard_kept && !resetting_next;",
        "    drop_q    <= 1'b0;",
        "the rest of a frame cut by a soft reset is passed on, not dropped",
    ),
    Mutant(
        "top_valid_reset",
        "predstereo_top.v",
        "if (rst || block_reset_q || soft_reset) valid_q <= 1'b0;",
        "if (rst || block_reset_q) valid_q <= 1'b0;",
        "a reset term dropped: a result in flight at a soft reset comes out",
    ),
    Mutant(
        "top_cut_frame_kept",
        "predstereo_top.v",
        "soft_reset ? in_frame_q :",
        "soft_reset ? 1'b0 :",
        "a frame cut by a soft reset not dropped: its remaining beats form a frame of their own",
    ),
    Mutant(
        "top_valid_rst",
        "predstereo_top.v",
        "if (rst || block_reset_q || soft_reset) valid_q <= 1'b0;",
        "if (block_reset_q || soft_reset) valid_q <= 1'b0;",
        "rst left to the registered reset: a result given out in the rst clock leaves in the next",
    ),
    Mutant(
        "top_error_or",
        "predstereo_top.v",
        "if (pred_valid) error_q <= proto_q || overflow_q;",
        "if (pred_valid) error_q <= proto_q;",
        "an overflowed frame not flagged as an error",
    ),
    Mutant(
        "reader_room",
        "predstereo_sram_reader.v",
        "wire       issue_then = !rst && more_next && (outstanding_then < DEPTH_COUNT);",
        "wire       issue_then = !rst && more_next && (outstanding_then <= DEPTH_COUNT);",
        "off by one: a read issued with no place for its line under back-pressure",
    ),
    Mutant(
        "reader_room_direct",
        "predstereo_sram_reader.v",
        "more_now && (outstanding_q < DEPTH_COUNT || (valid_q && (r == 1)));",
        "more_now && (outstanding_q <= DEPTH_COUNT || (valid_q && (r == 1)));",
        "ISSUE_AHEAD 0: a read issued with no place for its line under back-pressure",
    ),
    Mutant(
        "reader_push",
        "predstereo_sram_reader.v",
        "wire       pushes = landing && !(RING == 0 && !held_any && (r == 1));",
        "wire       pushes = landing && !(RING == 0 && (r == 1));",
        "ISSUE_AHEAD 0: a line landing while an older one waits is dropped",
    ),
    Mutant(
        "reader_ring_bypass",
        "predstereo_sram_reader.v",
        "wire       pushes = landing && !(RING == 0 && !held_any && (r == 1));",
        "wire       pushes = landing && !(!held_any && (r == 1));",
        "the ring treats a line landing in an empty buffer as handed on, as the bypass would, and drops it",
    ),
    Mutant(
        "reader_busy_early",
        "predstereo_sram_reader.v",
        "busy_q && !(valid_q && (r == 1) && m_axis_tlast);",
        "busy_q && !(issue && one_now);",
        "busy falls when the last read is issued, before its line is handed on",
    ),
    Mutant(
        "reader_steer_choice",
        "predstereo_sram_reader.v",
        "choices[2*STEER_BITS] ? choices[2*STEER_BITS-1:STEER_BITS] : choices[STEER_BITS-1:0];",
        "choices[2*STEER_BITS-1:STEER_BITS];",
        "the skid steering takes the ready case whatever tready was",
    ),
    Mutant(
        "reader_steer_stall",
        "predstereo_sram_reader.v",
        "wire       pushes = landing && !(RING == 0 && !held_any && (r == 1));",
        "wire       pushes = landing && (r == 1);",
        "the skid steering worked out ahead gets the landing line's push wrong for either value of tready",
    ),
    Mutant(
        "reader_side_steer",
        "predstereo_sram_reader.v",
        ".if_zero(steer_if_stall[HEAD_BITS:0]),",
        ".if_zero(steer_if_ready[HEAD_BITS:0]),",
        "the side band's steering (status bytes, tlast) takes the ready case whatever tready was",
    ),
    Mutant(
        "reader_empty_frame",
        "predstereo_sram_reader.v",
        "wire first    = taken_q && lines_any_q;",
        "wire first    = taken_q;",
        "a frame of no lines still issues a read, and its line count runs under zero",
    ),
    Mutant(
        "reader_taken_busy",
        "predstereo_sram_reader.v",
        "wire busy_now = busy_q || first;",
        "wire busy_now = busy_q;",
        "busy low in the clock after a start, so a second start there restarts the frame",
    ),
    Mutant(
        "reader_head_wrap",
        "predstereo_sram_reader.v",
        "next_entry = (index == LAST_ENTRY) ? {HEAD_BITS{1'b0}} : index + 1'b1;",
        "next_entry = index + 1'b1;",
        "the buffer's head and tail run past its last entry (the 3-entry ring; 2 and 4 entries wrap anyway)",
    ),
    Mutant(
        "reader_restart",
        "predstereo_sram_reader.v",
        "    if (idle) begin\n      addr_l_q <= left_base;",
        "    if (idle || start) begin\n      addr_l_q <= left_base;",
        "a start while busy reloads the address counters instead of being ignored",
    ),
    Mutant(
        "reader_right_address",
        "predstereo_sram_reader.v",
        "      addr_r_q <= addr_r_q + 1'b1;",
        "      addr_r_q <= addr_l_q + 1'b1;",
        "the right port follows the left port's address",
    ),
    Mutant(
        "reader_head_stall",
        "predstereo_sram_reader.v",
        ".if_zero(head_hot_q),",
        ".if_zero(moved),",
        "the ring's head copies move on a line offered but not taken",
    ),
    Mutant(
        "pick_select",
        "predstereo_pick.v",
        "assign picked = sel ? if_one : if_zero;",
        "assign picked = if_one;",
        "the reader's state always takes its next value for tready high",
    ),
    Mutant(
        "reader_tail_hold",
        "predstereo_sram_reader.v",
        "wire [HEAD_BITS-1:0] tail_next  = landing ? next_entry(tail_q) : tail_q;",
        "wire [HEAD_BITS-1:0] tail_next  = next_entry(tail_q);",
        "the ring's tail moves in every clock, not only with a landing line",
    ),
    Mutant(
        "reader_side_behind",
        "predstereo_sram_reader.v",
        "side_if_taken = filled[e+1] ? side_place[e+1] : side_landed;",
        "side_if_taken = filled[e] ? side_place[e+1] : side_landed;",
        "the side band's queue shifts in the place behind when the line due there is the one landing",
    ),
    Mutant(
        "reader_side_hold",
        "predstereo_sram_reader.v",
        "wire [SIDE_BITS-1:0] side_if_kept  = filled_q[e] ? side_q : side_landed;",
        "wire [SIDE_BITS-1:0] side_if_kept  = side_landed;",
        "under back-pressure the ring's side band (status bytes, tlast) follows the SRAM's data",
    ),
    Mutant(
        "reader_ring_valid",
        "predstereo_sram_reader.v",
        "wire       valid_then = (held_then != 3'd0) || (RING == 0 && landing_next);",
        "wire       valid_then = (held_then != 3'd0) || landing_next;",
        "the ring offers a line the clock before it reaches the head register",
    ),
    Mutant(
        "sram_regs_w1c",
        "predstereo_sram_regs.v",
        "(ignored_q && !(write && at_status && pwdata[5]) && !soft_reset)",
        "(ignored_q && !soft_reset)",
        "STATUS bit 5 no longer clears by W1C",
    ),
    Mutant(
        "sram_regs_soft_reset",
        "predstereo_sram_regs.v",
        "(ignored_q && !(write && at_status && pwdata[5]) && !soft_reset)",
        "(ignored_q && !(write && at_status && pwdata[5]))",
        "a soft reset leaves STATUS bit 5 set",
    ),
    Mutant(
        "sram_top_pslverr",
        "predstereo_sram_top.v",
        "assign pslverr    = top_pslverr && !sram_owns;",
        "assign pslverr    = top_pslverr;",
        "the SRAM registers answer with pslverr, as unmapped in predstereo_top",
    ),
)


def mutants() -> list[Mutant]:
    return list(MUTANTS)


def apply(mutant: Mutant, folder: Path) -> Path:
    """A copy of rtl/ in FOLDER/rtl with the mutant applied; raises when its text is not there exactly once."""
    text = (RTL_DIR / mutant.file).read_text()
    if text.count(mutant.old) != 1:
        raise InputError(f"mutant {mutant.name}: its text occurs {text.count(mutant.old)} times in {mutant.file}, not once")
    rtl = folder / "rtl"
    if rtl.exists():
        shutil.rmtree(rtl)
    shutil.copytree(RTL_DIR, rtl)
    (rtl / mutant.file).write_text(text.replace(mutant.old, mutant.new))
    return rtl


@dataclass
class Verdict:
    name: str
    file: str
    fault: str
    killed: bool
    killed_by: str
    seconds: float


def run_benches(rtl: Path, benches: Sequence[str], log: Path) -> str | None:
    """The first bench that fails on the mutant, or None."""
    env = dict(os.environ, **{RTL_DIR_ENV: str(rtl)})
    for bench in benches:
        # A folder runs its Verilator tests; a test id runs as it is (slow ones included).
        selector = [] if "::" in bench else ["-k", "verilator"]
        command = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *selector, bench]
        # Its own session, so that a hang is killed with the simulator pytest started, not pytest alone
        # (an orphaned simulator would run on and take a core from every run after it).
        with subprocess.Popen(command, cwd=REPO_ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              start_new_session=True) as process:
            try:
                stdout, stderr = process.communicate(timeout=BENCH_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                # The benches' own simulated-time limits fail a hang well before this.
                os.killpg(process.pid, signal.SIGKILL)
                process.communicate()
                with log.open("a") as out:
                    out.write(f"==== {bench}: no verdict in {BENCH_TIMEOUT_S} s\n")
                return f"{bench} (hung)"
            except BaseException:  # Ctrl-C or a kill of this run: take the bench's session with it
                os.killpg(process.pid, signal.SIGKILL)
                raise
        done = subprocess.CompletedProcess(command, process.returncode, stdout, stderr)
        with log.open("a") as out:
            out.write(f"==== {bench}: exit {done.returncode}\n{done.stdout[-6000:]}\n{done.stderr[-3000:]}\n")
        if done.returncode not in (0, 5):  # 5: nothing collected (not a kill)
            return bench
    return None


def run_proofs(mutant: Mutant, rtl: Path, proofs: Sequence[str], folder: Path) -> str | None:
    from .. import formal

    if not proofs or formal.missing_tools() is not None:
        return None
    for proof in formal.select(list(proofs), quick=False):
        config = formal.mutated_config(proof.sby, f"rtl/{mutant.file}", rtl / mutant.file, folder / "formal")
        outcome = formal.run_sby(config, proof.task, folder / "formal" / proof.name.replace(".", "_"), proof.name)
        if outcome.status != "PASS":
            return f"proof {proof.name} ({outcome.status})"
    return None


def judge(mutant: Mutant) -> Verdict:
    folder = WORK_DIR / mutant.name
    folder.mkdir(parents=True, exist_ok=True)
    log = folder / "log.txt"
    log.write_text(f"{mutant.file}: {mutant.old!r} -> {mutant.new!r}\n")
    begin = time.monotonic()
    rtl = apply(mutant, folder)
    benches, proofs = CHECKS[mutant.file]
    caught = run_benches(rtl, benches, log)
    caught = f"bench {caught}" if caught else run_proofs(mutant, rtl, proofs, folder)
    return Verdict(mutant.name, mutant.file, mutant.fault, caught is not None, caught or "", round(time.monotonic() - begin, 1))


def with_earlier(verdicts: Sequence[Verdict]) -> list[Verdict]:
    """Verdicts of a partial run merged into the last report's (for mutants still in MUTANTS), in MUTANTS order."""
    report = REPORT_DIR / "mutation.json"
    known = {m.name for m in MUTANTS}
    by_name = {}
    if report.exists():
        by_name = {v["name"]: Verdict(**v) for v in json.loads(report.read_text()).get("mutants", []) if v["name"] in known}
    by_name.update({v.name: v for v in verdicts})
    return [by_name[m.name] for m in MUTANTS if m.name in by_name]


def write_reports(verdicts: Sequence[Verdict]) -> None:
    killed = sum(v.killed for v in verdicts)
    REPORT_DIR.mkdir(exist_ok=True)
    data = {
        "total": len(verdicts),
        "killed": killed,
        "survivors": [v.name for v in verdicts if not v.killed],
        "mutants": [asdict(v) for v in verdicts],
    }
    (REPORT_DIR / "mutation.json").write_text(json.dumps(data, indent=2) + "\n")
    lines = [
        "# Mutation check",
        "",
        "Generated by `make mutation` (model/predstereo/sim/mutation.py): one single-point change of the RTL",
        "per mutant, run through the Verilator benches that read the file, then the proofs that read it.",
        "",
        f"**{killed} of {len(verdicts)} killed** ({100.0 * killed / max(1, len(verdicts)):.0f} %).",
        "",
        "| mutant | file | fault | caught by | seconds |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {v.name} | {v.file} | {v.fault} | {v.killed_by or '**survived**'} | {v.seconds:.0f} |" for v in verdicts]
    (REPORT_DIR / "mutation.md").write_text("\n".join(lines) + "\n")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m predstereo.sim.mutation", description="Single-point RTL mutants against the regression and the proofs."
    )
    parser.add_argument("names", nargs="*", help="mutants to run (all by default)")
    parser.add_argument("--list", action="store_true", help="list the mutants")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        chosen = [m for m in mutants() if not args.names or m.name in args.names]
        unknown = set(args.names) - {m.name for m in chosen}
        if unknown:
            raise InputError(f"no such mutant: {', '.join(sorted(unknown))} (see --list)")
        if args.list:
            for m in chosen:
                print(f"{m.name:26} {m.file:28} {m.fault}")
            return 0
        verdicts = []
        for mutant in tqdm(chosen, desc="mutants", unit="mutant"):
            verdict = judge(mutant)
            tqdm.write(f"{mutant.name}: {'killed by ' + verdict.killed_by if verdict.killed else 'SURVIVED'} ({verdict.seconds:.0f} s)")
            verdicts.append(verdict)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    write_reports(with_earlier(verdicts))
    killed = sum(v.killed for v in verdicts)
    print(f"{killed} of {len(verdicts)} mutants killed")
    return 0 if killed == len(verdicts) else 1


if __name__ == "__main__":
    raise SystemExit(main())
