"""World-fixed paths, LOS path following and DP station keeping."""
