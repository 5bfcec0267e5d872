"""Controllers: the agent's side of the game, handed to a robot's software stack."""
