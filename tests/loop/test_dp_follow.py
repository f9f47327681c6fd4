"""hil.loop.closed_loop.dp_follow: which DP demands take the allocator's follow_idle_pull_weight."""
from guidance.motion import MotionMode
from hil.loop.closed_loop import dp_follow


def test_dp_follow_flags_joystick_and_path_following():
    assert dp_follow({"control": {"mode": MotionMode.PATH_FOLLOWING, "alloc_mode": "dp"}})
    assert dp_follow({"joystick": True, "control": {"mode": MotionMode.STATION_KEEPING, "alloc_mode": "dp"}})
    assert not dp_follow({"control": {"mode": MotionMode.STATION_KEEPING, "alloc_mode": "dp"}})
