"""Wording of the contact page: every branch, against hand-written sentences."""
from __future__ import annotations

from trackmodel import reporting as rp
from trackmodel.params import G


def test_crossing_switches_text_with_a_lift_off():
    t = rp.crossing_switches_text(10.0, 30, (1, 0.07431, 0.2064), 1.2201, 0)
    assert t == ("At 10 km/h the crossing has **30 switches**; the first wheel to leave the "
                 "ground is station 1, at t = 0.0743 s, +0.206 m from the foot of the block. The "
                 "wheels are off the ground for 1.220 s in total (summed over the stations); the "
                 "bump stops engage 0 times.")


def test_crossing_switches_text_without_a_lift_off():
    t = rp.crossing_switches_text(25.0, 2, None, 0.0, 1)
    assert t == ("At 25 km/h the crossing has **2 switches**; no wheel leaves the ground. The "
                 "wheels are off the ground for 0.000 s in total (summed over the stations); the "
                 "bump stops engage once.")


def test_crossing_switches_text_negative_position_keeps_its_sign():
    assert "-0.347 m from the foot" in rp.crossing_switches_text(10, 14, (2, 0.1153, -0.3474),
                                                                  1.369, 0)


def test_look_texts_both_branches():
    assert rp.crossing_look_text(0) == "No wheel leaves the ground at this speed."
    assert rp.crossing_look_text(3).startswith("Look at the grey curve going below zero")
    assert rp.landing_look_text(0) == "No wheel lands at this speed."
    assert rp.landing_look_text(2) == "Look at the track-force spikes where a wheel lands."
    assert rp.accel_look_text(0) == "Nothing switches at this speed, so the two models give one curve."
    assert rp.accel_look_text(5) == "Look at where the two curves part: from the first switch on."


def test_peak_pair_text_equal_above_below():
    # 2 g against 2 g: equal; 11 against 10 m/s^2: 10 % above; 9 against 10: 10 % below
    assert rp.peak_pair_text(10, 2 * G, 2 * G) == (
        "at 10 km/h the contact model's peak is 2.00 g, equal (to 0.01 %) to the linear "
        "model's 2.00 g")
    assert rp.peak_pair_text(25, 11.0, 10.0) == (
        "at 25 km/h the contact model's peak is 1.12 g, 10 % above the linear model's 1.02 g")
    assert "10 % below the linear model's 1.02 g" in rp.peak_pair_text(40, 9.0, 10.0)


def test_new_words_exported():
    for name in ("crossing_switches_text", "crossing_look_text", "landing_look_text",
                 "accel_look_text"):
        assert name in rp.__all__
    assert "peak_pair_text" in rp.__all__ and "compare_phrase" in rp.__all__
