//! Ergometer dynamics (DESIGN §7): bungee, rail friction, ropes, pulleys, return cords,
//! air-brake shaft and freewheel modes.
