"""Human in the loop and co-simulation: override blend, operator inputs, supervisory block, FMU master, CLI."""
