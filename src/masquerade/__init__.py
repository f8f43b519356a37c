"""masquerade: give a robot a persona people can read from its body language."""

__version__ = "0.1.0"
