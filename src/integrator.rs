//! Embedded Runge–Kutta integration of the trolley and shaft with located mode-switch events.
