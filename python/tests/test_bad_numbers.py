"""Numeric options that make no sense are refused with a ValueError naming the option, before
anything is translated or run: max_steps and loop_budget of 0, -1, NaN or infinity (and a
fractional loop_budget), set= values that are NaN or infinite (as the CLI's --set), and the
sweep's counts below their least."""
from __future__ import annotations

import math

import numpy as np
import pytest

import csmp

BAD = [0, -1, -1.0, 0.0, math.nan, math.inf, -math.inf, np.float64("nan")]


@pytest.mark.parametrize("value", BAD)
@pytest.mark.parametrize("option", ["max_steps", "loop_budget"])
def test_load_and_translate_refuse(small_decks, option, value):
    with pytest.raises(ValueError, match=rf"^{option} must be a finite number > 0"):
        csmp.load(small_decks["decay"], **{option: value})
    with pytest.raises(ValueError, match=rf"^{option} must be a finite number > 0"):
        csmp.translate("END\n", **{option: value})


@pytest.mark.parametrize("value", BAD + [2.5])
def test_run_refuses_a_bad_loop_budget(small_decks, value):
    m = csmp.load(small_decks["decay"])
    with pytest.raises(ValueError, match=r"^loop_budget must be"):
        m.run(loop_budget=value)


def test_a_fractional_or_huge_loop_budget(small_decks):
    with pytest.raises(ValueError, match="loop_budget must be a whole number"):
        csmp.load(small_decks["decay"], loop_budget=1.5)
    with pytest.raises(ValueError, match=r"loop_budget must be at most 2\*\*63-1"):
        csmp.load(small_decks["decay"], loop_budget=2**63)


@pytest.mark.parametrize("option", ["max_steps", "loop_budget"])
def test_a_limit_that_is_not_a_number(small_decks, option):
    with pytest.raises(TypeError, match=rf"^{option} must be a number, not str"):
        csmp.load(small_decks["decay"], **{option: "1000"})
    with pytest.raises(TypeError, match=rf"^{option} must be a number, not bool"):
        csmp.load(small_decks["decay"], **{option: True})


def test_good_limits_are_taken_and_reach_the_runs(small_decks):
    # The refusals are not of everything: good values pass, and they are the limits used.
    loop = small_decks["loop"]
    assert csmp.load(loop, loop_budget=np.int64(1000), max_steps=1e9).run(set={"N": 0.0}).ok
    m = csmp.load(loop, loop_budget=1000.0)  # an integral float is a whole number
    with pytest.raises(csmp.RunError, match="1000"):
        m.run(set={"N": 1.0})
    # The decay deck takes 8 steps of DELT 0.125 to FINTIM 1, then 16 to FINTIM 2.
    with pytest.raises(csmp.DeckError, match="steps"):
        csmp.load(small_decks["decay"], max_steps=4)
    assert csmp.load(small_decks["decay"], max_steps=16).run().ok


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, "nan"])
def test_overrides_must_be_finite(small_decks, value):
    m = csmp.load(small_decks["decay"])
    with pytest.raises(ValueError, match=r"^set=\{'K': .*\}: an override must be a finite"):
        m.run(set={"K": value})
    with pytest.raises(ValueError, match=r"^set=\{'K': .*\}: an override must be a finite"):
        csmp.load(small_decks["decay"], set={"K": value})


def test_an_override_that_is_not_a_number(small_decks):
    m = csmp.load(small_decks["decay"])
    with pytest.raises(TypeError, match=r"^set=\{'K': None\}: an override must be a number"):
        m.run(set={"K": None})


@pytest.mark.parametrize("option,value,message", [
    ("jobs", -1, "jobs must be at least 0"),
    ("jobs", 1.5, "jobs must be a whole number"),
    ("jobs", math.nan, "jobs must be a whole number"),
    ("samples", -1, "samples must be at least 0"),
    ("seed", -1, "seed must be at least 0"),
    ("max_cases", 0, "max_cases must be at least 1"),
    ("chunks", 0, "chunks must be at least 1"),
])
def test_sweep_counts(small_decks, option, value, message):
    m = csmp.load(small_decks["decay"])
    kwargs = {"distributions": {"K": "U(0.5,1)"}, "samples": 2} if option == "samples" else {}
    kwargs[option] = value
    with pytest.raises(ValueError, match="^" + message):
        csmp.sweep(m, grid={"K": [1.0]}, **kwargs)
