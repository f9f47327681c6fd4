"""Thrust allocation for the four azimuth thrusters of milliAmpere1."""
