"""Why a game is lost: the environment's spoiling plays and their causes in the spec's words."""
