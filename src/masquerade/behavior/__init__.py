"""Behaviour selection engine: the behaviour database (a persona's FSM), turn-taking and the engine."""
