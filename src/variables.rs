//! The single variable table: value references, names, causality, variability, units.
