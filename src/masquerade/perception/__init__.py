"""Perception engine: body poses of the people in front of the robot → observations and curiosity."""
