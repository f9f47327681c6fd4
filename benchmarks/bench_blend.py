"""Cost of one override-blend step (target: under 20 us) and of the full arbiter step.

Prints one JSON object. Times are medians of repeated timing runs on this
machine; compare them as ratios within one run.
"""
import json
import statistics
import timeit

import numpy as np

from hil.hmi import Arbiter, BlendConfig, JoystickSample, OverrideBlend


def main():
    cfg = BlendConfig(transition_time_s=3.0)
    blend = OverrideBlend(cfg)
    arb = Arbiter(cfg)
    tau_m = np.array([120.0, -40.0, 30.0])
    tau_h = np.array([300.0, 150.0, -200.0])
    n = 20000
    state = {"k": 0}

    def blend_step():
        k = state["k"] = state["k"] + 1
        active = (k // 400) % 2 == 0  # touch / release every 400 steps: all phases visited
        blend.step(k * 0.05, 0.05, {"tau_m": tau_m, "tau_h": tau_h, "joystick_active": active})

    def arbiter_step():
        k = state["k"] = state["k"] + 1
        t = k * 0.05
        s = JoystickSample(t, (300.0, 0.0, 0.0) if (k // 400) % 2 == 0 else (0.0, 0.0, 0.0))
        arb.step(t, 0.05, {"tau_m": tau_m, "sample": s, "alert_active": True})

    res = {}
    for name, fn in (("blend_step_us", blend_step), ("arbiter_step_us", arbiter_step)):
        runs = timeit.repeat(fn, number=n, repeat=5)
        res[name] = round(statistics.median(runs) / n * 1e6, 3)
    res["target_us"] = 20.0
    res["blend_within_target"] = res["blend_step_us"] < 20.0
    res["arbiter_over_blend"] = round(res["arbiter_step_us"] / res["blend_step_us"], 2)
    print(json.dumps(res))


if __name__ == "__main__":
    main()
