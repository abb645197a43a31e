# SPDX-License-Identifier: Apache-2.0
"""When predstereo_top reads its tree registers and gives its result, per build profile.

The figures follow the RTL's own constants (the comments name them), so the
benches derive their clocks from the profile instead of writing numbers in:
the top bench's PassTimingTest sweeps register writes over the clocks given
here, and fails if one of them is off by a clock.

A lag is counted back from the clock result_valid is high: a register
written so that its new value first shows in clock R - lag is what the pass
sees; written one clock later, it is not.
"""

from __future__ import annotations

from dataclasses import dataclass

from .builds import PROFILES

TREE_DEPTH = 5  # SPEC section 4
# rtl/predstereo_tree.v's PIPE_MASK in the predictor: which of the parallel tree's five multiplexer
# levels are registered (bit d: the level that picks depth d's subtrees).
DECISION_PIPE = 0x1F


def decision_tree_latency(pipe_mask: int = DECISION_PIPE) -> int:
    """rtl/predstereo_tree.v: features in to leaf out, the copies and operand stages and each registered level."""
    return 4 + bin(pipe_mask & 0x1F).count("1")


# rtl/predstereo_predictor.v, TREE "PARALLEL": PASS_CLOCKS, tree load to result (the load register first).
PARALLEL_PASS_CLOCKS = 1 + decision_tree_latency()
# rtl/predstereo_tree_walk.v: start to done, one clock a depth, a leaf clock and done.
WALK_PASS_CLOCKS = TREE_DEPTH + 2
# The top registers the predictor's valid once more (valid_q in rtl/predstereo_top.v).
TOP_RESULT_REGISTER = 1
# rtl/predstereo_datapath.v and predstereo_frame_acc.v: last beat's handshake to feat_valid
# of a frame that finds the finaliser idle, outside the beat, line and adder-tree stages:
# the count stage, the handover and its start register, the finaliser's run (two launch
# clocks, 8 division starts 21 clocks apart, one division, the squarer and the weighting)
# and the feature register.
FINALISER_PATH = 224
# rtl/predstereo_finaliser.v: a start taken while idle to `done` (formal/finaliser.sby proves it
# from any state); the count stage and the feature register make up FINALISER_PATH.
FINALISER_RUN = FINALISER_PATH - 2
# The finaliser's divisions: START_GAP clocks apart, QUOTIENT_WIDTH two-clock steps and a done clock each.
START_GAP = 21
DIVISION_CLOCKS = 2 * 20 + 1
# TEXTURE = 1: T_L and T_R are divisions 8 and 9, and T_R's quotient ends the run: the two launch
# clocks, nine gaps, its division, the result register and done.
TEXTURE_FINALISER_RUN = 2 + 9 * START_GAP + DIVISION_CLOCKS + 2
SPEC_TEXTURE_LATENCY = 640  # SPEC section 8: the bound with TEXTURE = 1
# formal/top_latency.sv: clocks a finished frame can wait on an idle finaliser (its free
# register, then the handover), past the run ahead of it.
WAIT_IDLE = 3
SPEC_LATENCY = 512  # SPEC section 6: result_valid at most this long after the last beat


def finaliser_run(texture: int = 0) -> int:
    return TEXTURE_FINALISER_RUN if texture else FINALISER_RUN


def finaliser_path(texture: int = 0) -> int:
    return finaliser_run(texture) + FINALISER_PATH - FINALISER_RUN


def spec_latency(texture: int = 0) -> int:
    return SPEC_TEXTURE_LATENCY if texture else SPEC_LATENCY
# Registers a SPEED build adds on that path: the beat and line registers, and the
# accumulators' gate and addend stages.
SPEED_STAGES = 4


@dataclass(frozen=True)
class TopTiming:
    selection_lags: tuple[int, ...]   # per tree depth 0..4, then the leaf
    confidence_lags: tuple[int, ...]  # the same for the confidence pass
    conf_min_lag: int
    latency: int                      # last beat to result_valid, a lone frame

    @property
    def root_lags(self) -> tuple[int, int]:
        return self.selection_lags[0], self.confidence_lags[0]


def tree_latency(tree_pipe: int, levels: int = 5) -> int:
    """Adder-tree levels registered (rtl/predstereo_datapath.v, TREE_LATENCY)."""
    return sum((tree_pipe >> level) & 1 for level in range(levels + 1))


def default_tree_pipe(profile: str) -> int:
    """TREE_PIPE's default in rtl/predstereo_top.v."""
    return 0x0020 if profile == "AREA" else 0x003E


def default_step_pipe(profile: str) -> int:
    """STEP_PIPE's default in rtl/predstereo_datapath.v: the speed profile registers the grey levels and the steps."""
    return 0b00 if profile == "AREA" else 0b11


def step_latency(profile: str, texture: int) -> int:
    """Clocks the step trees' stages add ahead of the accumulators in a TEXTURE = 1 build."""
    return bin(default_step_pipe(profile)).count("1") if texture else 0


def default_tree(profile: str) -> str:
    """TREE's default in rtl/predstereo_top.v."""
    return "WALK" if profile == "AREA" else "PARALLEL"


def predictor_clocks(tree: str) -> int:
    """`start` to `valid` of predstereo_predictor."""
    return 2 * WALK_PASS_CLOCKS + 1 if tree == "WALK" else 2 * PARALLEL_PASS_CLOCKS


def top_timing(profile: str = "SPEED", tree: str | None = None, tree_pipe: int | None = None, texture: int = 0) -> TopTiming:
    if profile not in PROFILES:
        raise ValueError(f"unknown profile {profile!r}")
    tree = tree or default_tree(profile)
    tree_pipe = default_tree_pipe(profile) if tree_pipe is None else tree_pipe
    if tree == "WALK":
        # Pass 1 starts with the predictor (clock 0), pass 2 at pass 1's done; depth d of a
        # pass started in p is read in p + 1 + d, its leaf in p + 1 + TREE_DEPTH; valid is
        # registered from pass 2's done.
        valid = predictor_clocks(tree) + TOP_RESULT_REGISTER
        def lags(start: int) -> tuple[int, ...]:
            return tuple(valid - (start + 1 + d) - 1 for d in range(TREE_DEPTH + 1))
        selection, confidence = lags(0), lags(WALK_PASS_CLOCKS)
        conf_min = valid - WALK_PASS_CLOCKS - 1
    else:
        # Each pass captures its bank whole, a clock after its load: pass 1 loads in 0,
        # pass 2 a clock before pass 1's result, and valid follows pass 2's result.
        valid = predictor_clocks(tree) + TOP_RESULT_REGISTER
        sel_capture, conf_capture = 1, PARALLEL_PASS_CLOCKS
        selection = (valid - sel_capture - 1,) * (TREE_DEPTH + 1)
        confidence = (valid - conf_capture - 1,) * (TREE_DEPTH + 1)
        conf_min = confidence[0]
    latency = front_clocks(profile, tree_pipe, texture) + finaliser_path(texture) + valid
    return TopTiming(selection, confidence, conf_min, latency)


def front_clocks(profile: str = "SPEED", tree_pipe: int | None = None, texture: int = 0) -> int:
    """Last beat's handshake to its line at the accumulators' gate (formal/top_latency.sv FRONT_CLOCKS)."""
    tree_pipe = default_tree_pipe(profile) if tree_pipe is None else tree_pipe
    return (SPEED_STAGES if profile == "SPEED" else 0) + tree_latency(tree_pipe) + step_latency(profile, texture)


def latency_bound(profile: str = "SPEED", texture: int = 0) -> int:
    """The worst latency formal/top_latency.sby proves: a lone frame's, plus a whole run of the
    frame ahead and the wait after it (WAIT_IDLE, and the handover clock)."""
    return top_timing(profile, texture=texture).latency + finaliser_run(texture) + WAIT_IDLE + 1
