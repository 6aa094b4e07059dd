"""servosizer: servomotor sizing for a serial-parallel manipulator."""

__version__ = "0.1.0"
