"""The physics: the tank and its bodies in pymunk (``world``, ``bodies``), the robot's
hydrodynamics (``hydro``), the water that moves (``currents``, ``current_config``), the
obstacles' shapes and the movers' scripts (``shapes``, ``motion``). It steps the world and knows
nothing of what the robots sense."""
