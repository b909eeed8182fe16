//! The FMI 2.0 Co-Simulation C ABI: the only module with `unsafe` code.
