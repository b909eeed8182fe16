"""Python tools around the KayakErgometer FMU: the default-scenario run with its figure,
animation and summary (`scripts/simulate`), the Dask parameter study (`scripts/sweep`) and the
biorbd export (`kayak.bioMod` + generalized-coordinate trajectory)."""
